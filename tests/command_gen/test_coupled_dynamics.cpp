// Tests of the coupled Eq. 6 dynamics (Foster et al., Planet, Eq. 6a-6c).
// References: the closed-form kinematics of a constant acceleration (theta = theta0 + v0 t + a t^2 / 2), and the
// linearity of Eq. 6 (superposition of per-step command effects).
#include "command_gen/coupled_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "astro/core/errors.hpp"

namespace dragfleet::command_gen {
namespace {

constexpr double kDay = 86400.0;

TEST(CoupledDynamics, ZeroOrderHoldMatchesConstantAccelerationKinematics) {
  // Satellite high for 10 days with a = 1e-14 rad/s^2, reference low: theta = v0 t + a t^2/2 exactly.
  const double a = 1e-14;
  const std::size_t n = 10;
  CoupledDynamics dyn(kDay, n, {std::vector<double>(n, a)}, std::vector<double>(n, 2e-14));
  CommandSchedule cmd{std::vector<double>(n, 0.0), {std::vector<double>(n, 1.0)}};
  const PairState x0{0.1, 1e-8};
  const auto traj = dyn.propagate({x0}, cmd);
  const double t = n * kDay;
  EXPECT_NEAR(traj.pairs[0][n].theta_rad, 0.1 + 1e-8 * t + 0.5 * a * t * t, 1e-15);
  EXPECT_NEAR(traj.pairs[0][n].theta_dot_rad_s, 1e-8 + a * t, 1e-22);
}

TEST(CoupledDynamics, LowDragDriftIsConstantAccelerationKinematics) {
  // A constant free drift d (the pair's low-drag BC difference): free_state and propagate with no command are the
  // closed form theta0 + v0 t + d t^2 / 2 (ZOH, exact) and, for the printed Euler map, theta0 + v0 t +
  // d dt^2 N (N - 1) / 2. The drift adds to the commands' effect (superposition).
  const std::size_t n = 30;
  const double d = -4e-15, a = 1e-14;
  for (auto disc : {Discretisation::kZeroOrderHold, Discretisation::kPaperEuler}) {
    CoupledDynamics dyn(kDay, n, {std::vector<double>(n, a), std::vector<double>(n, a)}, std::vector<double>(n, 2e-14),
                        disc, {std::vector<double>(n, d), std::vector<double>(n, 0.0)});
    ASSERT_TRUE(dyn.has_drift());
    const PairState x0{0.2, 3e-9};
    const double t = n * kDay;
    const double lever = disc == Discretisation::kZeroOrderHold ? 0.5 * t * t : 0.5 * kDay * kDay * n * (n - 1);
    for (std::size_t m : {std::size_t{1}, std::size_t{17}, n}) {
      const double tm = m * kDay;
      const double lm = disc == Discretisation::kZeroOrderHold ? 0.5 * tm * tm : 0.5 * kDay * kDay * m * (m - 1);
      const PairState f = dyn.free_state(0, x0, m);
      EXPECT_NEAR(f.theta_rad, 0.2 + 3e-9 * tm + d * lm, 1e-15) << m;
      EXPECT_NEAR(f.theta_dot_rad_s, 3e-9 + d * tm, 1e-22) << m;
      const PairState g = dyn.free_state(1, x0, m);  // no drift on the second pair
      EXPECT_NEAR(g.theta_rad, 0.2 + 3e-9 * tm, 1e-15) << m;
    }
    CommandSchedule none{std::vector<double>(n, 0.0), {std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)}};
    EXPECT_NEAR(dyn.propagate({x0, x0}, none).pairs[0][n].theta_rad, 0.2 + 3e-9 * t + d * lever, 1e-15);
    CommandSchedule high{std::vector<double>(n, 0.0), {std::vector<double>(n, 1.0), std::vector<double>(n, 0.0)}};
    const auto traj = dyn.propagate({x0, x0}, high);
    EXPECT_NEAR(traj.pairs[0][n].theta_rad, 0.2 + 3e-9 * t + (a + d) * lever, 1e-15);
    EXPECT_NEAR(traj.pairs[0][n].theta_dot_rad_s, 3e-9 + (a + d) * t, 1e-22);
    // A window of the horizon carries the same drift.
    const auto w = dyn.drift_window(5, 10);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_EQ(w[0].size(), 10u);
    EXPECT_EQ(w[0][3], d);
  }
  EXPECT_THROW(CoupledDynamics(kDay, 3, {std::vector<double>(3, 1e-14)}, std::vector<double>(3, 1e-14),
                               Discretisation::kZeroOrderHold, {std::vector<double>(2, 0.0)}),
               InvalidArgument);
  EXPECT_THROW(CoupledDynamics(kDay, 3, {std::vector<double>(3, 1e-14)}, std::vector<double>(3, 1e-14),
                               Discretisation::kZeroOrderHold,
                               {std::vector<double>(3, 0.0), std::vector<double>(3, 0.0)}),
               InvalidArgument);
}

TEST(CoupledDynamics, ReferenceHighDragPullsEveryPairBack) {
  // Planet Eq. 6b: B_k = -r_k u_ref,k dt for every pair when only the reference is in high drag.
  const std::size_t n = 4;
  const double r = 3e-14;
  CoupledDynamics dyn(kDay, n, {std::vector<double>(n, 1e-14), std::vector<double>(n, 2e-14)},
                      std::vector<double>(n, r));
  CommandSchedule cmd{std::vector<double>(n, 1.0), {std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)}};
  const auto traj = dyn.propagate({{0.0, 0.0}, {1.0, 0.0}}, cmd);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(traj.pairs[i][n].theta_dot_rad_s, -r * n * kDay, 1e-22);
  }
}

TEST(CoupledDynamics, FinalStateIsSuperpositionOfPerStepGains) {
  // Linearity of Eq. 6: the final state equals the free drift plus sum_k g_k * (position_gain, rate_gain).
  for (auto disc : {Discretisation::kZeroOrderHold, Discretisation::kPaperEuler}) {
    const std::size_t n = 7;
    std::vector<double> a{1.0e-14, 1.1e-14, 1.2e-14, 0.9e-14, 1.3e-14, 1.0e-14, 1.05e-14};
    std::vector<double> r{2.0e-14, 1.8e-14, 2.2e-14, 2.1e-14, 1.9e-14, 2.0e-14, 2.05e-14};
    CoupledDynamics dyn(kDay, n, {a}, r, disc);
    CommandSchedule cmd{{1, 0, 0.25, 1, 0, 0, 1}, {{0, 1, 1, 0.25, 0, 1, 1}}};
    const PairState x0{0.3, -2e-8};
    const auto traj = dyn.propagate({x0}, cmd);
    PairState expect = dyn.free_state(0, x0, n);
    for (std::size_t k = 0; k < n; ++k) {
      const double g = a[k] * cmd.satellites[0][k] - r[k] * cmd.reference[k];
      expect.theta_rad += g * dyn.position_gain(k, n);
      expect.theta_dot_rad_s += g * dyn.rate_gain();
    }
    EXPECT_NEAR(traj.pairs[0][n].theta_rad, expect.theta_rad, 1e-14);
    EXPECT_NEAR(traj.pairs[0][n].theta_dot_rad_s, expect.theta_dot_rad_s, 1e-22);
  }
}

TEST(CoupledDynamics, RejectsNegativeAuthorityAndBadDuty) {
  EXPECT_THROW(CoupledDynamics(kDay, 2, {{1e-14, -1e-14}}, {1e-14, 1e-14}), InvalidArgument);
  EXPECT_THROW(CoupledDynamics(kDay, 3, {{1e-14, 1e-14}}, {1e-14, 1e-14, 1e-14}), InvalidArgument);
  EXPECT_THROW(CoupledDynamics(0.0, 1, {{1e-14}}, {1e-14}), InvalidArgument);
  CoupledDynamics dyn(kDay, 1, {{1e-14}}, {1e-14});
  EXPECT_THROW((void)dyn.propagate({{0, 0}}, CommandSchedule{{1.5}, {{0.0}}}), InvalidArgument);
}

}  // namespace
}  // namespace dragfleet::command_gen
