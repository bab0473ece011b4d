// Control authority (Planet Eq. 2-5) against closed forms: in a constant-density atmosphere the mean dynamic
// pressure of a circular orbit is q = rho/2 mean|v - omega_E x r|^2, theta_ddot = 3 q / a (1/BC_H - 1/BC_L), and the
// reference's mean a decays by sqrt(mu a) rho / BC_L per second (to the co-rotation correction).
#include <gtest/gtest.h>

#include <cmath>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "estimator/control_authority.hpp"

using namespace dragfleet;
using namespace dragfleet::estimator;

namespace {
class ConstantDensity : public astro::Atmosphere {
 public:
  astro::AtmosphereSample sample(const astro::Epoch&, const astro::Vec3&) const override {
    astro::AtmosphereSample s;
    s.density_kg_m3 = 1.0e-12;
    return s;
  }
};

astro::MeanKeplerian reference_510km() {
  astro::MeanKeplerian m;
  m.epoch = astro::Epoch::from_utc(2016, 6, 22);
  m.a_m = astro::constants::kEarthRadius + 510e3;
  m.e = 0.0;
  m.i_rad = 97.4 * astro::constants::kDegToRad;
  return m;
}
}  // namespace

TEST(ControlAuthority, ConstantDensityClosedForm) {
  const ConstantDensity atm;
  ControlAuthorityOptions opt;
  opt.steps = 5;
  const auto prof = compute_control_authority(reference_510km(), 60.0, atm, {{"s1", 60.0, 20.0}}, opt);
  const double a = reference_510km().a_m;
  const double v = std::sqrt(astro::constants::kMuEarth / a);
  // Circular orbit in a rigidly co-rotating atmosphere: mean |v - w x r|^2 = v^2 - 2 v w r cos i + w^2 r^2 (1 -
  // sin^2 i / 2) (the last term is w^2 r^2 mean(cos^2 latitude)); the retrograde SSO raises it by ~1.7 %. The
  // remaining 1e-3 is the J2 short-period motion of the osculating orbit that Brouwer's map puts back.
  const double wr = astro::constants::kEarthRotationRate * a, ci = std::cos(reference_510km().i_rad);
  const double si = std::sin(reference_510km().i_rad);
  const double q_closed = 0.5e-12 * (v * v - 2.0 * v * wr * ci + wr * wr * (1.0 - 0.5 * si * si));
  EXPECT_NEAR(prof.q_ref_pa[0] / q_closed, 1.0, 2e-3);
  EXPECT_NEAR(prof.theta_ddot_rad_s2[0][0], 3.0 * prof.q_ref_pa[0] / a * (1.0 / 20.0 - 1.0 / 60.0), 1e-25);
  EXPECT_GT(prof.theta_ddot_rad_s2[0][0], 0.0);  // high drag moves ahead (Planet Eq. 5 sign)
  const double decay_per_day = std::sqrt(astro::constants::kMuEarth * a) * 1e-12 / 60.0 * 86400.0;
  EXPECT_NEAR((prof.reference_a_m[0] - prof.reference_a_m[1]) / decay_per_day, 1.0, 0.02);
  // Planet Fig. 5 magnitude check at 510 km with rho ~ 1e-12: theta_ddot ~ 1e-3 deg/day^2 order.
  const double deg_per_day2 = prof.theta_ddot_rad_s2[0][0] * astro::constants::kRadToDeg * 86400.0 * 86400.0;
  EXPECT_GT(deg_per_day2, 1e-3);
  EXPECT_LT(deg_per_day2, 1.0);
}

TEST(ControlAuthority, RefusesSatellitesWithoutAuthority) {
  const ConstantDensity atm;
  EXPECT_THROW(compute_control_authority(reference_510km(), 60.0, atm, {{"s1", 20.0, 20.0}}), InvalidArgument);
  EXPECT_THROW(compute_control_authority(reference_510km(), 60.0, atm, {{"s1", -1.0, 20.0}}), InvalidArgument);
  ControlAuthorityOptions opt;
  opt.steps = 0;
  EXPECT_THROW(compute_control_authority(reference_510km(), 60.0, atm, {{"s1", 60.0, 20.0}}, opt), InvalidArgument);
}

TEST(ControlAuthority, AReferenceThatReEntersWithinTheHorizonHoldsItsLastAltitude) {
  // Issue 21, "decay is an outcome": at 1e-12 kg/m^3 the 510 km reference loses ~75 m a day (the closed form of
  // ConstantDensityClosedForm); with the floor 300 m below its start it crosses it during step 3 or 4. From the step
  // it would start below the floor, its mean a is held at the last value above it (and with it q and theta_ddot, the
  // density being constant) instead of the profile failing the cycle.
  const ConstantDensity atm;
  ControlAuthorityOptions opt;
  opt.steps = 10;
  const astro::MeanKeplerian ref = reference_510km();
  const double h0 = ref.a_m - astro::constants::kEarthRadius;
  const auto free = compute_control_authority(ref, 60.0, atm, {{"s1", 60.0, 20.0}}, opt);
  EXPECT_EQ(free.reentry_step, -1);
  opt.floor_altitude_m = h0 - 300.0;
  const auto prof = compute_control_authority(ref, 60.0, atm, {{"s1", 60.0, 20.0}}, opt);
  ASSERT_GE(prof.reentry_step, 1);
  const auto k = static_cast<std::size_t>(prof.reentry_step);
  // Until the floor the two profiles are the same computation.
  for (std::size_t j = 0; j < k; ++j) EXPECT_EQ(prof.reference_a_m[j], free.reference_a_m[j]) << j;
  // The step it would start below: the free profile is below the floor there, the held one is not.
  EXPECT_LE(free.reference_a_m[k] - astro::constants::kEarthRadius, opt.floor_altitude_m);
  for (std::size_t j = k; j < prof.reference_a_m.size(); ++j) {
    EXPECT_EQ(prof.reference_a_m[j], prof.reference_a_m[k - 1]) << j;
    EXPECT_GT(prof.reference_a_m[j] - astro::constants::kEarthRadius, opt.floor_altitude_m) << j;
    EXPECT_NEAR(prof.theta_ddot_rad_s2[0][j] / prof.theta_ddot_rad_s2[0][k - 1], 1.0, 1e-3) << j;
  }
  opt.floor_altitude_m = 0.0;
  EXPECT_THROW(compute_control_authority(ref, 60.0, atm, {{"s1", 60.0, 20.0}}, opt), InvalidArgument);
}
