// The gravity field evaluated in ITRF (IERS 2010 chain with the bundled EOP) against the frame of earlier
// versions (Earth-fixed = R3(GMST82(UTC)) of GCRF: no precession, nutation, polar motion or UT1-UTC), an
// independent code path written here: a 1-day 10x10 propagation of a 500 km orbit. The expected difference is
// dominated by the pole: the true pole of 2016 is theta_A ~ 2004.19" T (IAU 2006 precession in declination)
// ~ 330" = 1.6e-3 rad from the GCRF z axis, so the orbit plane regresses about an axis tilted by that angle; the
// plane's orientation then drifts apart at |dOmega/dt| * delta, a cross-track offset of
// ~ r |dOmega/dt| delta sin(i) t after t seconds (plus the periodic J2 response to the tilted field).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "astro/core/constants.hpp"
#include "astro/frames/earth_orientation.hpp"
#include "astro/gravity/egm96.hpp"
#include "astro/gravity/spherical_harmonic_gravity.hpp"
#include "astro/propagation/propagator.hpp"
#include "astro/time/earth_rotation.hpp"
#include "orbit_test_helpers.hpp"

using namespace dragfleet;
using namespace dragfleet::astro;

namespace {

/// The earlier frame: r_ecef = R3(GMST82 with UT1 = UTC) r_eci.
class GmstFrameGravity final : public GravityModel {
 public:
  explicit GmstFrameGravity(std::shared_ptr<const SphericalHarmonicGravity> field) : field_(std::move(field)) {}
  Vec3 acceleration_eci(const Epoch& epoch, const Vec3& r_eci_m) const override {
    const double g = gmst_iau82(epoch);
    Mat3 r3;
    r3 << std::cos(g), std::sin(g), 0.0, -std::sin(g), std::cos(g), 0.0, 0.0, 0.0, 1.0;
    return r3.transpose() * field_->acceleration_ecef(r3 * r_eci_m);
  }
  double mu() const override { return field_->mu(); }

 private:
  std::shared_ptr<const SphericalHarmonicGravity> field_;
};

std::shared_ptr<const EarthOrientation> bundled_eop() {
  std::ifstream in(std::string(DRAGFLEET_DATA_DIR) + "/iers/finals.all.iau2000.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  return std::make_shared<const EarthOrientation>(
      std::make_shared<const EopTable>(EopTable::parse_iers_finals(ss.str(), "finals.all.iau2000.txt")));
}

TEST(GravityInItrf, OneDayOf10x10DiffersFromTheGmstFrameByThePolesTilt) {
  EarthOrientation::install_standard(bundled_eop());
  const auto itrf_field = std::make_shared<const SphericalHarmonicGravity>(egm96(), 10, 10);
  ASSERT_TRUE(itrf_field->earth_orientation().table() != nullptr);
  const Epoch t0 = Epoch::from_utc(2016, 6, 22);
  const double a = constants::kEarthRadiusEgm96 + 500e3, inc = 97.4 * constants::kDegToRad;
  const CartesianState s0 =
      test::to_cartesian({a, 0.001, inc, 30 * constants::kDegToRad, 0.0, 0.0}, t0, constants::kMuEarth);
  PropagatorOptions o;
  o.method = IntegrationMethod::kRungeKuttaFehlberg78;
  o.rel_tolerance = 1e-12;
  o.abs_tolerance = 1e-6;
  const Epoch t1 = t0 + 86400.0;
  const auto new_frame = propagate(ForceModel(itrf_field), s0, t1, o);
  const auto old_frame = propagate(ForceModel(std::make_shared<const GmstFrameGravity>(itrf_field)), s0, t1, o);
  ASSERT_TRUE(new_frame.ok() && old_frame.ok());
  const Vec3 d = new_frame.final_state.r_eci_m - old_frame.final_state.r_eci_m;
  const Vec3 h = new_frame.final_state.r_eci_m.cross(new_frame.final_state.v_eci_m_s).normalized();
  const double cross_track = std::abs(d.dot(h));
  // Order of magnitude from the pole's tilt (header): node rate of J2 at this orbit, 1.6e-3 rad, one day.
  // dOmega/dt = -3/2 n J2 (R/p)^2 cos(i) (Vallado Eq. 9-41).
  const double n = std::sqrt(constants::kMuEarth / (a * a * a));
  const double node_rate = std::abs(1.5 * n * constants::kJ2 * std::pow(constants::kEarthRadius / a, 2) * std::cos(inc));
  const double tilt = 2004.19 * (t0.julian_centuries_tt()) / 206264.806;
  const double estimate = a * node_rate * tilt * std::sin(inc) * 86400.0;
  std::cout << "1-day 10x10 at 500 km: |dr| = " << d.norm() << " m, cross-track " << cross_track
            << " m, estimate from the pole's tilt " << estimate << " m\n";
  RecordProperty("position_difference_m", std::to_string(d.norm()));
  RecordProperty("cross_track_m", std::to_string(cross_track));
  RecordProperty("estimate_m", std::to_string(estimate));
  EXPECT_GT(d.norm(), 0.3 * estimate);
  EXPECT_LT(d.norm(), 3.0 * estimate + 100.0);
  EarthOrientation::install_standard(EarthOrientation::without_eop());
}

}  // namespace
