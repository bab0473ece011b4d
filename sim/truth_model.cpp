#include "sim/truth_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::sim {

void TruthMismatch::validate() const {
  if (!(authority_factor > 0.0 && authority_factor <= 2.0)) {
    throw InvalidArgument("truth.authority_factor must be in (0, 2], got " + std::to_string(authority_factor));
  }
  if (!(bc_scatter >= 0.0 && bc_scatter < 0.5)) {
    throw InvalidArgument("truth.bc_scatter must be in [0, 0.5), got " + std::to_string(bc_scatter));
  }
  if (!(density_fluctuation_amplitude >= 0.0 && density_fluctuation_amplitude < 1.0)) {
    throw InvalidArgument("truth.density_fluctuation_amplitude must be in [0, 1)");
  }
  if (!(density_fluctuation_period_s > 0.0)) throw InvalidArgument("truth.density_fluctuation_period_days must be > 0");
}

astro::ModeBallisticCoefficients draw_true_ballistics(double nominal_bc_low_kg_m2, double nominal_bc_high_kg_m2,
                                                      const TruthMismatch& mismatch, std::mt19937_64& rng) {
  mismatch.validate();
  if (!(nominal_bc_low_kg_m2 > nominal_bc_high_kg_m2) || !(nominal_bc_high_kg_m2 > 0.0)) {
    throw InvalidArgument("nominal BCs need BC_L > BC_H > 0");
  }
  std::normal_distribution<double> n01(0.0, 1.0);
  // Scatter multiplies each BC by (1 + s z), z clipped to +-3 sigma so that no draw is non-physical.
  auto scatter = [&]() { return 1.0 + mismatch.bc_scatter * std::clamp(n01(rng), -3.0, 3.0); };
  const double inv_low = 1.0 / (nominal_bc_low_kg_m2 * scatter());
  const double nominal_delta = 1.0 / nominal_bc_high_kg_m2 - 1.0 / nominal_bc_low_kg_m2;
  const double inv_high = inv_low + mismatch.authority_factor * nominal_delta * scatter();
  astro::ModeBallisticCoefficients c;
  c.low_drag_kg_m2 = 1.0 / inv_low;
  c.high_drag_kg_m2 = 1.0 / inv_high;
  c.neither_kg_m2 = 2.0 / (inv_low + inv_high);
  c.validate();
  return c;
}

FluctuatingAtmosphere::FluctuatingAtmosphere(std::shared_ptr<const astro::Atmosphere> base, double amplitude,
                                             double period_s, double phase_rad, astro::Epoch t0)
    : base_(std::move(base)), amplitude_(amplitude), period_s_(period_s), phase_rad_(phase_rad), t0_(t0) {
  if (!base_) throw InvalidArgument("FluctuatingAtmosphere: null base model");
  if (!(amplitude_ >= 0.0 && amplitude_ < 1.0) || !(period_s_ > 0.0)) {
    throw InvalidArgument("FluctuatingAtmosphere: amplitude in [0, 1) and period > 0 required");
  }
}

double FluctuatingAtmosphere::factor(const astro::Epoch& epoch) const {
  return 1.0 + amplitude_ * std::sin(astro::constants::kTwoPi * (epoch - t0_) / period_s_ + phase_rad_);
}

astro::AtmosphereSample FluctuatingAtmosphere::sample(const astro::Epoch& epoch, const astro::Vec3& r_eci_m) const {
  astro::AtmosphereSample s = base_->sample(epoch, r_eci_m);
  s.density_kg_m3 *= factor(epoch);
  return s;
}

double FluctuatingAtmosphere::density(const astro::Epoch& epoch, const astro::Vec3& r_eci_m) const {
  return base_->density(epoch, r_eci_m) * factor(epoch);
}

astro::CartesianState noisy_od(const astro::CartesianState& truth, double position_sigma_m, double velocity_sigma_m_s,
                               std::mt19937_64& rng) {
  if (!(position_sigma_m >= 0.0) || !(velocity_sigma_m_s >= 0.0)) {
    throw InvalidArgument("OD noise sigmas must be >= 0");
  }
  std::normal_distribution<double> n01(0.0, 1.0);
  astro::CartesianState od = truth;
  for (int k = 0; k < 3; ++k) od.r_eci_m(k) += position_sigma_m * n01(rng);
  for (int k = 0; k < 3; ++k) od.v_eci_m_s(k) += velocity_sigma_m_s * n01(rng);
  return od;
}

void TleLikeError::validate() const {
  for (double x : {radial_m, along_track_m, cross_track_m, semi_major_axis_m}) {
    if (!(x >= 0.0 && x < 1e6)) throw InvalidArgument("TLE-like OD error sigmas must be in [0, 1e6) m");
  }
}

astro::CartesianState tle_like_od(const astro::CartesianState& truth, const TleLikeError& error,
                                  std::mt19937_64& rng) {
  error.validate();
  std::normal_distribution<double> n01(0.0, 1.0);
  const double da = error.semi_major_axis_m * n01(rng);
  const double c1 = error.radial_m * n01(rng), c2 = error.radial_m * n01(rng);
  const double y0 = error.along_track_m * n01(rng);
  const double d1 = error.cross_track_m * n01(rng), d2 = error.cross_track_m * n01(rng);
  const astro::Vec3 radial = truth.r_eci_m.normalized();
  const astro::Vec3 normal = truth.r_eci_m.cross(truth.v_eci_m_s).normalized();
  const astro::Vec3 along = normal.cross(radial);
  const double r = truth.r_eci_m.norm();
  const double n = std::sqrt(astro::constants::kMuEarth / (r * r * r));
  const double x = da + c1, y = y0 - 2.0 * c2, z = d1;
  const double xd = -n * c2, yd = -1.5 * n * da - 2.0 * n * c1, zd = -n * d2;
  astro::CartesianState od = truth;
  od.r_eci_m += x * radial + y * along + z * normal;
  od.v_eci_m_s += (xd - n * y) * radial + (yd + n * x) * along + zd * normal;
  return od;
}

}  // namespace dragfleet::sim
