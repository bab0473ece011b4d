// Tests of the two-satellite flip-flop (Foster et al., Planet, Fig. 7, Algorithm 1, Appendix B Eq. 8-11).
// References: the constant-acceleration kinematics of Eq. 8-9 (recomputed here independently), the closed form of
// Appendix B versus the line search of Algorithm 1 (two independent code paths), and an independent step-by-step
// simulation of Eq. 6 in this file for the time-varying case.
#include "allocator/flip_flop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "astro/core/errors.hpp"
#include "tests/allocator/planet_like_fleet.hpp"

namespace dragfleet::allocator {
namespace {

using testing::kDay;
using testing::kDeg;
using testing::kDegPerDay;
using testing::kDegPerDay2;

// Eq. 8-9 evaluated directly: end state of phase A (acc_a for ta) then phase B (acc_b for tb).
void eq8_eq9(const FlipFlopProblem& p, const FlipFlopSolution& s, double a_sat, double a_ref, double& theta,
             double& rate) {
  const bool sat_first = s.order == FlipFlopOrder::kSatelliteFirst;
  const double acc_a = sat_first ? a_sat : -a_ref;
  const double acc_b = sat_first ? -a_ref : a_sat;
  const double theta_m = p.theta0_rad + p.theta_dot0_rad_s * s.t_first_s + 0.5 * acc_a * s.t_first_s * s.t_first_s;
  const double rate_m = p.theta_dot0_rad_s + acc_a * s.t_first_s;
  theta = theta_m + rate_m * s.t_second_s + 0.5 * acc_b * s.t_second_s * s.t_second_s;
  rate = rate_m + acc_b * s.t_second_s;
}

TEST(FlipFlopClosedForm, ReachesTargetForRandomProblems) {
  // Appendix B: the selected (Delta t_A, Delta t_B) couple satisfies Eq. 8-9 with both durations >= 0.
  std::mt19937_64 rng(20170214);
  std::uniform_real_distribution<double> ang(-200.0, 200.0), rate(-1.5, 1.5), auth(3e-3, 1e-2);
  for (int trial = 0; trial < 2000; ++trial) {
    const FlipFlopProblem p{ang(rng) * kDeg, rate(rng) * kDegPerDay, ang(rng) * kDeg, 0.3 * rate(rng) * kDegPerDay};
    const double a = auth(rng) * kDegPerDay2;
    const double r = auth(rng) * kDegPerDay2;
    const FlipFlopSolution s = solve_flip_flop_closed_form(p, a, r);
    ASSERT_EQ(s.status, FlipFlopStatus::kSolved);
    EXPECT_GE(s.t_first_s, 0.0);
    EXPECT_GE(s.t_second_s, 0.0);
    double theta = 0.0;
    double rate_f = 0.0;
    eq8_eq9(p, s, a, r, theta, rate_f);
    const double scale = std::abs(p.theta_target_rad - p.theta0_rad) + 1e-3;
    EXPECT_NEAR(theta, p.theta_target_rad, 1e-9 * scale) << trial;
    EXPECT_NEAR(rate_f, p.theta_dot_target_rad_s, 1e-9 * 1.5 * kDegPerDay) << trial;
  }
}

TEST(FlipFlopClosedForm, KnownSymmetricCase) {
  // From rest to rest over Delta theta with equal authorities: t_A = t_B = sqrt(Delta theta / a), satellite first
  // for a target ahead (it must move ahead, so it high-drags first).
  const double a = 6e-3 * kDegPerDay2;
  const FlipFlopProblem p{0.0, 0.0, 30.0 * kDeg, 0.0};
  const FlipFlopSolution s = solve_flip_flop_closed_form(p, a, a);
  EXPECT_EQ(s.order, FlipFlopOrder::kSatelliteFirst);
  const double expect = std::sqrt(30.0 * kDeg / a);
  EXPECT_NEAR(s.t_first_s, expect, 1e-9 * expect);
  EXPECT_NEAR(s.t_second_s, expect, 1e-9 * expect);
  // Target behind: the reference high-drags first.
  const FlipFlopSolution back = solve_flip_flop_closed_form({0.0, 0.0, -30.0 * kDeg, 0.0}, a, a);
  EXPECT_EQ(back.order, FlipFlopOrder::kReferenceFirst);
  EXPECT_NEAR(back.total_s, 2.0 * expect, 1e-9 * expect);
}

TEST(FlipFlopClosedForm, DegenerateCases) {
  const double a = 6e-3 * kDegPerDay2;
  // Already at the target with zero relative rate.
  const FlipFlopSolution at = solve_flip_flop_closed_form({0.5, 0.0, 0.5, 0.0}, a, a);
  EXPECT_EQ(at.status, FlipFlopStatus::kAtTarget);
  EXPECT_EQ(at.total_s, 0.0);
  // At the target angle but drifting: must leave and come back (two phases, total > 0).
  const FlipFlopSolution drift = solve_flip_flop_closed_form({0.5, 0.1 * kDegPerDay, 0.5, 0.0}, a, a);
  EXPECT_EQ(drift.status, FlipFlopStatus::kSolved);
  EXPECT_GT(drift.total_s, 0.1 * kDegPerDay / a);
  // On the switching curve: a single braking phase reaches the target exactly.
  const double v0 = 0.5 * kDegPerDay;
  const double stop = v0 * v0 / (2.0 * a);
  const FlipFlopSolution one = solve_flip_flop_closed_form({0.0, v0, stop, 0.0}, a, a);
  EXPECT_NEAR(one.total_s, v0 / a, 1e-7 * v0 / a);
  // Zero or negative authority is a broken contract.
  EXPECT_THROW(solve_flip_flop_closed_form({0, 0, 1, 0}, 0.0, a), InvalidArgument);
  EXPECT_THROW(solve_flip_flop_closed_form({0, 0, 1, 0}, a, -a), InvalidArgument);
  EXPECT_THROW(solve_flip_flop_closed_form({std::nan(""), 0, 1, 0}, a, a), InvalidArgument);
}

TEST(FlipFlopLineSearch, AgreesWithClosedFormForConstantAuthority) {
  // Algorithm 1 on a constant 1-day step profile (exact sub-step switching) vs Appendix B: 1e-6 relative.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> ang(-180.0, 180.0), rate(-1.1, 1.1), auth(3e-3, 1e-2);
  double worst = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    const FlipFlopProblem p{0.0, rate(rng) * kDegPerDay, ang(rng) * kDeg, 0.0};
    const double a = auth(rng) * kDegPerDay2;
    const double r = auth(rng) * kDegPerDay2;
    const FlipFlopSolution cf = solve_flip_flop_closed_form(p, a, r);
    const AuthorityProfile pa(kDay, std::vector<double>(300, a));
    const AuthorityProfile pr(kDay, std::vector<double>(300, r));
    const FlipFlopSolution ls = solve_flip_flop_line_search(p, pa, pr);
    ASSERT_EQ(ls.status, FlipFlopStatus::kSolved);
    EXPECT_EQ(ls.order, cf.order) << trial;
    const double rel_total = std::abs(ls.total_s - cf.total_s) / cf.total_s;
    worst = std::max(worst, rel_total);
    EXPECT_LT(rel_total, 1e-6) << trial;
    EXPECT_NEAR(ls.t_first_s, cf.t_first_s, 1e-6 * cf.total_s) << trial;
    EXPECT_NEAR(ls.t_second_s, cf.t_second_s, 1e-6 * cf.total_s) << trial;
  }
  std::ostringstream os;
  os << std::scientific << worst;
  RecordProperty("worst_relative_difference", os.str());
  // Constant (step-less) profiles take the same line-search path.
  const FlipFlopProblem p{0.1, -0.4 * kDegPerDay, 1.3, 0.0};
  const double a = 6e-3 * kDegPerDay2;
  const FlipFlopSolution ls = solve_flip_flop_line_search(p, AuthorityProfile::constant(a), AuthorityProfile::constant(a));
  const FlipFlopSolution cf = solve_flip_flop_closed_form(p, a, a);
  EXPECT_NEAR(ls.total_s, cf.total_s, 1e-9 * cf.total_s);
}

// Independent simulation of Eq. 6 (exact zero-order hold per step, commands switching inside a step split the step)
// with the found switch times; returns the end state at t_end.
void simulate_eq6(const FlipFlopProblem& p, const FlipFlopSolution& s, const std::vector<double>& a_sat,
                  const std::vector<double>& a_ref, double dt, double t_end, double& theta, double& rate) {
  theta = p.theta0_rad;
  rate = p.theta_dot0_rad_s;
  const bool sat_first = s.order == FlipFlopOrder::kSatelliteFirst;
  const double switches[3] = {s.t_first_s, s.total_s, t_end};
  double t = 0.0;
  for (int phase = 0; phase < 3; ++phase) {
    while (t < switches[phase]) {
      const auto k = static_cast<std::size_t>(t / dt);
      const double step_end = std::min(static_cast<double>(k + 1) * dt, switches[phase]);
      const double h = step_end - t;
      double acc = 0.0;
      if (phase == 0) {
        acc = sat_first ? a_sat[k] : -a_ref[k];
      } else if (phase == 1) {
        acc = sat_first ? -a_ref[k] : a_sat[k];
      }
      theta += rate * h + 0.5 * acc * h * h;
      rate += acc * h;
      t = step_end;
    }
  }
}

TEST(FlipFlopLineSearch, HandlesAuthorityGrowing30PercentOverHorizon) {
  // theta_ddot_k grows linearly by 30 % over a 600-day horizon (e.g. a rising solar flux, Planet Fig. 4b); the
  // found switch times, simulated through Eq. 6 step by step, reach the target.
  const std::size_t steps = 600;
  std::vector<double> a_sat(steps), a_ref(steps);
  for (std::size_t k = 0; k < steps; ++k) {
    const double growth = 1.0 + 0.3 * static_cast<double>(k) / static_cast<double>(steps - 1);
    a_sat[k] = 7e-3 * kDegPerDay2 * growth;
    a_ref[k] = 6e-3 * kDegPerDay2 * growth;
  }
  const AuthorityProfile pa(kDay, a_sat);
  const AuthorityProfile pr(kDay, a_ref);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ang(-170.0, 170.0), rate(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const FlipFlopProblem p{0.0, rate(rng) * kDegPerDay, ang(rng) * kDeg, 0.0};
    const FlipFlopSolution s = solve_flip_flop_line_search(p, pa, pr);
    ASSERT_EQ(s.status, FlipFlopStatus::kSolved);
    ASSERT_LT(s.total_s, steps * kDay) << "keep the test inside the tabulated horizon";
    EXPECT_FALSE(s.extrapolated);
    double theta = 0.0;
    double rate_f = 0.0;
    simulate_eq6(p, s, a_sat, a_ref, kDay, s.total_s + 5.0 * kDay, theta, rate_f);
    EXPECT_NEAR(theta, p.theta_target_rad, 1e-9) << trial;  // 1e-9 rad = 7 mm along-track
    EXPECT_NEAR(rate_f, 0.0, 1e-9 * kDegPerDay) << trial;
    // The growing authority makes the solution faster than with the initial authority held constant.
    const FlipFlopSolution slow = solve_flip_flop_closed_form(p, a_sat[0], a_ref[0]);
    EXPECT_LE(s.total_s, slow.total_s * (1.0 + 1e-12));
  }
}

TEST(FlipFlopLineSearch, ZeroAuthorityBeforeCommissioningAndUnreachable) {
  // Satellite cannot high-drag for the first 30 days (Planet: commissioning staggered over 80 days).
  std::vector<double> a_sat(200, 7e-3 * kDegPerDay2);
  for (std::size_t k = 0; k < 30; ++k) {
    a_sat[k] = 0.0;
  }
  const AuthorityProfile pa(kDay, a_sat);
  const AuthorityProfile pr = AuthorityProfile::constant(6e-3 * kDegPerDay2);
  const FlipFlopProblem p{0.0, 0.0, 20.0 * kDeg, 0.0};
  const FlipFlopSolution s = solve_flip_flop_line_search(p, pa, pr);
  ASSERT_EQ(s.status, FlipFlopStatus::kSolved);
  EXPECT_GT(s.t_first_s, 30.0 * kDay);  // nothing happens before commissioning
  const auto end = flip_flop_state_at(p, s, pa, pr, s.total_s);
  EXPECT_NEAR(end.theta_rad, p.theta_target_rad, 1e-9);
  // A satellite whose authority is zero for good can never move ahead.
  const AuthorityProfile dead(kDay, std::vector<double>(10, 0.0));
  const FlipFlopSolution u = solve_flip_flop_line_search(p, dead, pr);
  EXPECT_EQ(u.status, FlipFlopStatus::kUnreachable);
  EXPECT_TRUE(std::isinf(u.total_s));
}

TEST(FlipFlopToSlot, PicksFastestTwoPiOffset) {
  // The best offset is the one the brute-force scan over many 2 pi multiples finds.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ang(0.0, 360.0), rate(-4.0, 4.0);
  const double a = 6e-3 * kDegPerDay2;
  const AuthorityProfile pa = AuthorityProfile::constant(a);
  const AuthorityProfile pr = AuthorityProfile::constant(0.8 * a);
  for (int trial = 0; trial < 300; ++trial) {
    const double th0 = ang(rng) * kDeg;
    const double v0 = rate(rng) * kDegPerDay;
    const double slot = ang(rng) * kDeg;
    const FlipFlopSolution best = solve_flip_flop_to_slot(th0, v0, slot, pa, pr);
    double brute = std::numeric_limits<double>::infinity();
    for (int m = -60; m <= 60; ++m) {
      brute = std::min(brute, solve_flip_flop_closed_form({th0, v0, slot + 2.0 * M_PI * m, 0.0}, a, 0.8 * a).total_s);
    }
    EXPECT_NEAR(best.total_s, brute, 1e-12 * brute) << trial;
    EXPECT_NEAR(best.theta_target_rad, slot + 2.0 * M_PI * best.offset_turns, 1e-12);
  }
}

// Drift, then brake with the satellite's own authority (the reference never fires). Reference: the constant-
// acceleration kinematics, theta_end = theta0 + v0 t_c - v0^2 / (2 a), t_brake = |v0| / a, recomputed here; for a
// profile, the independent step-by-step Eq. 6 simulation of this file (coast = no command, then satellite).
TEST(CoastThenBrake, ClosedFormKinematicsAndTheNearestTurnBehind) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> ang(0.0, 360.0), rate(-4.5, -0.05);
  const double a = 1.2e-2 * kDegPerDay2;
  const AuthorityProfile pa = AuthorityProfile::constant(a);
  for (int trial = 0; trial < 300; ++trial) {
    const double th0 = ang(rng) * kDeg, v0 = rate(rng) * kDegPerDay, slot = ang(rng) * kDeg;
    const FlipFlopSolution s = solve_coast_then_brake_to_slot(th0, v0, slot, pa);
    ASSERT_EQ(s.status, FlipFlopStatus::kSolved) << trial;
    EXPECT_EQ(s.order, FlipFlopOrder::kCoastFirst);
    const double rest = th0 - v0 * v0 / (2.0 * a);
    EXPECT_LE(s.theta_target_rad, rest + 1e-12);
    EXPECT_GT(s.theta_target_rad, rest - 2.0 * M_PI);  // the nearest 2 pi multiple behind the rest angle
    EXPECT_NEAR(s.theta_target_rad, slot + 2.0 * M_PI * s.offset_turns, 1e-12);
    EXPECT_NEAR(s.t_second_s, -v0 / a, 1e-9 * s.t_second_s) << trial;
    EXPECT_NEAR(th0 + v0 * s.t_first_s - v0 * v0 / (2.0 * a), s.theta_target_rad, 1e-9) << trial;
    const PairKinematics end = flip_flop_state_at({th0, v0, s.theta_target_rad, 0.0}, s, pa, pa, s.total_s + kDay);
    EXPECT_NEAR(end.theta_rad, s.theta_target_rad, 1e-9);
    EXPECT_NEAR(end.theta_dot_rad_s, 0.0, 1e-9 * kDegPerDay);
  }
  // A satellite at or ahead of the reference's rate cannot brake itself.
  EXPECT_EQ(solve_coast_then_brake_to_slot(0.0, 0.1 * kDegPerDay, 1.0, pa).status, FlipFlopStatus::kUnreachable);
  EXPECT_EQ(solve_coast_then_brake_to_slot(0.0, 0.0, 1.0, pa).status, FlipFlopStatus::kUnreachable);
  EXPECT_THROW(solve_coast_then_brake_to_slot(NAN, -0.1 * kDegPerDay, 1.0, pa), InvalidArgument);
}

TEST(CoastThenBrake, StepwiseProfileAgreesWithAnIndependentSimulation) {
  const double dt = kDay;
  std::vector<double> prof(800);  // longer than the manoeuvre (~430 days): simulate_eq6 indexes it directly
  for (std::size_t k = 0; k < prof.size(); ++k) {
    prof[k] = (8e-3 + 4e-3 * std::sin(2.0 * M_PI * static_cast<double>(k) / 26.0)) * kDegPerDay2;
  }
  const AuthorityProfile pa(dt, prof, "prof");
  const FlipFlopProblem p0{10.0 * kDeg, -2.2 * kDegPerDay, 0.0, 0.0};
  const FlipFlopSolution s = solve_coast_then_brake_to_slot(p0.theta0_rad, p0.theta_dot0_rad_s, 100.0 * kDeg, pa);
  ASSERT_EQ(s.status, FlipFlopStatus::kSolved);
  EXPECT_GT(s.t_first_s, 0.0);
  // simulate_eq6 flies phase A as the reference's high drag: a zero reference profile makes it a drift.
  const std::vector<double> zero(prof.size(), 0.0);
  FlipFlopSolution as_ref_first = s;
  as_ref_first.order = FlipFlopOrder::kReferenceFirst;
  double theta = 0.0, rate = 0.0;
  simulate_eq6(p0, as_ref_first, prof, zero, dt, s.total_s + 3.0 * kDay, theta, rate);
  EXPECT_NEAR(theta, s.theta_target_rad, 1e-7);
  EXPECT_NEAR(rate, 0.0, 1e-9 * kDegPerDay);
}

}  // namespace
}  // namespace dragfleet::allocator
