#include "astro/frames/earth_orientation.hpp"

#include <atomic>
#include <cmath>
#include <mutex>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/cip_series.hpp"
#include "astro/frames/elementary_rotations.hpp"
#include "astro/frames/iau76_fk5.hpp"
#include "astro/time/earth_rotation.hpp"

namespace dragfleet::astro {

namespace {

constexpr double kArcsecToRad = constants::kPi / (180.0 * 3600.0);
// Nominal Earth rotation rate of the ERA definition [rad/s] (IERS Conventions 2010 Eq. 5.15 derivative;
// Vallado Eq. 3-40: 7.292115146706979e-5 (1 - LOD/86400)).
constexpr double kNominalRotationRate = 7.292115146706979e-5;

struct StandardSlot {
  std::mutex mutex;
  std::shared_ptr<const EarthOrientation> model;
};

StandardSlot& standard_slot() {
  static StandardSlot slot;
  return slot;
}

const char* theory_name(EarthOrientationTheory t) {
  return t == EarthOrientationTheory::kIers2010Cio ? "IERS 2010 CIO (IAU 2006/2000A)" : "IAU-76/FK5";
}

std::uint64_t next_model_id() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

}  // namespace

EarthOrientation::EarthOrientation(std::shared_ptr<const EopTable> table, EopFallback fallback,
                                   EarthOrientationTheory theory)
    : table_(std::move(table)), id_(next_model_id()), fallback_(fallback), theory_(theory) {}

EarthOrientation EarthOrientation::with_constant_values(const EarthOrientationValues& values,
                                                        EarthOrientationTheory theory) {
  EarthOrientation model(nullptr, EopFallback::kZero, theory);
  model.constant_ = values;
  model.constant_->from_data = true;
  return model;
}

std::shared_ptr<const EarthOrientation> EarthOrientation::without_eop() {
  static const auto model = std::make_shared<const EarthOrientation>(nullptr, EopFallback::kZero);
  return model;
}

std::shared_ptr<const EarthOrientation> EarthOrientation::standard() {
  StandardSlot& slot = standard_slot();
  std::lock_guard lock(slot.mutex);
  return slot.model ? slot.model : without_eop();
}

void EarthOrientation::install_standard(std::shared_ptr<const EarthOrientation> model) {
  if (!model) throw InvalidArgument("EarthOrientation::install_standard: null model");
  StandardSlot& slot = standard_slot();
  std::lock_guard lock(slot.mutex);
  slot.model = std::move(model);
}

EarthOrientationValues EarthOrientation::values_at(const Epoch& epoch) const {
  if (constant_) return *constant_;
  if (table_) return table_->at(epoch, fallback_);
  if (fallback_ == EopFallback::kThrow) {
    throw DataUnavailable("Earth orientation at " + epoch.to_iso8601_utc() + ": no EOP table is loaded");
  }
  return {};
}

std::string EarthOrientation::description() const {
  std::string d = theory_name(theory_);
  if (constant_) return d + ", constant EOP";
  if (!table_) return d + ", no EOP";
  return d + ", EOP " + table_->source_name() + " (" + table_->first_epoch().to_iso8601_utc(0) + " .. " +
         table_->last_epoch().to_iso8601_utc(0) + ")";
}

double EarthOrientation::rotation_rate(const Epoch& epoch) const { return rotation_rate_of(values_at(epoch)); }

Mat3 EarthOrientation::polar_motion(const EarthOrientationValues& v, double t_tt) const {
  // IERS 2010 Eq. 5.3 and 5.13; the FK5 reduction has no TIO locator (Vallado Eq. 3-77).
  const double s_prime = theory_ == EarthOrientationTheory::kIers2010Cio ? -47.0e-6 * kArcsecToRad * t_tt : 0.0;
  return rot3(-s_prime) * rot2(v.x_pole_rad) * rot1(v.y_pole_rad);
}

Mat3 EarthOrientation::celestial_to_intermediate(const Epoch& epoch, const EarthOrientationValues& v) const {
  const double t = epoch.julian_centuries_tt();
  if (theory_ == EarthOrientationTheory::kIau76Fk5) {
    const NutationIau1980 n = nutation_iau1980(t, v.dpsi_rad, v.deps_rad);
    return precession_iau76(t) * nutation_matrix(n.mean_obliquity_rad, n.dpsi_rad, n.deps_rad);
  }
  const CipCoordinates cip = cip_coordinates(epoch);
  const double x = cip.x_rad + v.dx_rad, y = cip.y_rad + v.dy_rad;
  const double r2 = x * x + y * y;
  const double a = 1.0 / (1.0 + std::sqrt(1.0 - r2));  // 1/(1 + cos d), IERS 2010 Eq. 5.10
  Mat3 m;
  m << 1.0 - a * x * x, -a * x * y, x, -a * x * y, 1.0 - a * y * y, y, -x, -y, 1.0 - a * r2;
  return m * rot3(cip.s_rad);
}

Mat3 EarthOrientation::celestial_to_terrestrial_intermediate(const Epoch& epoch,
                                                              const EarthOrientationValues& v) const {
  const double du = ut1_days_since_j2000(epoch, v.ut1_minus_utc_s);
  if (theory_ == EarthOrientationTheory::kIers2010Cio) {
    return celestial_to_intermediate(epoch, v) * rot3(-earth_rotation_angle(du));
  }
  // P N R3(-GAST), GAST = GMST82 + equation of the equinoxes with the kinematic terms (in force since 1997-02-27);
  // the nutation is evaluated once for both.
  const double t = epoch.julian_centuries_tt();
  const NutationIau1980 n = nutation_iau1980(t, v.dpsi_rad, v.deps_rad);
  return precession_iau76(t) * nutation_matrix(n.mean_obliquity_rad, n.dpsi_rad, n.deps_rad) *
         rot3(-(gmst_iau82(du) + equation_of_equinoxes(n, true)));
}

double EarthOrientation::rotation_rate_of(const EarthOrientationValues& v) {
  return kNominalRotationRate * (1.0 - v.lod_s / constants::kSecondsPerDay);
}

StateTransform EarthOrientation::tirs_to_gcrf(const Epoch& epoch, const EarthOrientationValues& v) const {
  const Mat3 qr = celestial_to_terrestrial_intermediate(epoch, v);
  // r_GCRS = Q R r_T, v_GCRS = Q R (v_T + omega x r_T).
  return {qr, qr * skew(Vec3(0.0, 0.0, rotation_rate_of(v)))};
}

StateTransform EarthOrientation::tirs_to_gcrf(const Epoch& epoch) const { return tirs_to_gcrf(epoch, values_at(epoch)); }

StateTransform EarthOrientation::itrf_to_gcrf(const Epoch& epoch) const {
  const EarthOrientationValues v = values_at(epoch);
  return tirs_to_gcrf(epoch, v).after(StateTransform::fixed(polar_motion(v, epoch.julian_centuries_tt())));
}

Mat3 EarthOrientation::dcm_itrf_gcrf(const Epoch& epoch) const {
  // The gravity field and the atmosphere ask for the same epoch in each right-hand side evaluation: the last
  // answer of this thread is kept (keyed by the model's id, so that a new model at the same address never hits).
  thread_local std::uint64_t memo_id = 0;
  thread_local Epoch memo_epoch;
  thread_local Mat3 memo_dcm;
  if (memo_id == id_ && memo_epoch == epoch) return memo_dcm;
  const EarthOrientationValues v = values_at(epoch);
  const Mat3 m = celestial_to_terrestrial_intermediate(epoch, v) * polar_motion(v, epoch.julian_centuries_tt());
  memo_id = id_;
  memo_epoch = epoch;
  memo_dcm = m.transpose();
  return memo_dcm;
}

Mat3 EarthOrientation::dcm_cirs_gcrf(const Epoch& epoch) const {
  return celestial_to_intermediate(epoch, values_at(epoch)).transpose();
}

StateTransform EarthOrientation::teme_to_itrf(const Epoch& epoch) const {
  const EarthOrientationValues v = values_at(epoch);
  const double gmst = gmst_iau82(ut1_days_since_j2000(epoch, v.ut1_minus_utc_s));
  const double omega = rotation_rate_of(v);
  const Mat3 r = rot3(gmst);
  // r_PEF = R3(gmst) r_TEME, v_PEF = R3(gmst) v_TEME - omega x r_PEF; r_ITRF = W0^T r_PEF (no s').
  const StateTransform teme_to_pef{r, -skew(Vec3(0.0, 0.0, omega)) * r};
  const Mat3 w0 = rot2(v.x_pole_rad) * rot1(v.y_pole_rad);
  return StateTransform::fixed(w0.transpose()).after(teme_to_pef);
}

StateTransform EarthOrientation::mod_to_gcrf(const Epoch& epoch) const {
  return StateTransform::fixed(precession_iau76(epoch.julian_centuries_tt()));
}

StateTransform EarthOrientation::tod_to_gcrf(const Epoch& epoch) const {
  const EarthOrientationValues v = values_at(epoch);
  const double t = epoch.julian_centuries_tt();
  const NutationIau1980 n = nutation_iau1980(t, v.dpsi_rad, v.deps_rad);
  return StateTransform::fixed(precession_iau76(t) * nutation_matrix(n.mean_obliquity_rad, n.dpsi_rad, n.deps_rad));
}

StateTransform EarthOrientation::eme2000_to_gcrf() {
  const double mas = 1.0e-3 * kArcsecToRad;
  const Mat3 b = rot1(6.8192 * mas) * rot2(-16.617 * mas) * rot3(-14.6 * mas);  // R1(-eta0) R2(xi0) R3(dalpha0)
  return StateTransform::fixed(b.transpose());
}

}  // namespace dragfleet::astro
