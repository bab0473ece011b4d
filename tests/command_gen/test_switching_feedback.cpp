// Tests of the decoupled switching-curve feedback (command_gen/switching_feedback.hpp).
// References:
//  - Eq. 6 (Foster et al.) with the reference at its base duty d0, for the pair's two accelerations;
//  - the time-optimal two-phase manoeuvre with the same two accelerations (allocator::solve_flip_flop_closed_form,
//    Planet Appendix B; an independent closed form): no feedback law can be faster, and with an exact model this
//    one must come close;
//  - the open-loop time-optimal coast-then-brake plan (allocator::solve_coast_then_brake_to_slot) flown under a
//    brake 10 % weaker than planned: it ends past the slot, which is the failure the feedback is built to avoid.
// Trajectories are integrated here step by step (exact zero-order hold of Eq. 6), independently of
// feedback_schedule's own stepping.
#include "command_gen/switching_feedback.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "allocator/flip_flop.hpp"
#include "astro/core/errors.hpp"
#include "command_gen/phasing_command_generator.hpp"
#include "tests/allocator/planet_like_fleet.hpp"

namespace dragfleet::command_gen {
namespace {

using testing::kDay;
using testing::kDeg;
using testing::kDegPerDay;
using testing::kDegPerDay2;

constexpr double kA = 0.015 * kDegPerDay2;  // a Dove's high-drag authority at ~500 km (flock3p truth: 0.013-0.020)

struct LoopRun {
  std::size_t arrival = 0;     // first step from which the pair stays inside the box to the end (steps + 1: never)
  double max_past_rad = 0.0;   // largest excursion past the target, on the side the pair came from the other one
  PairState final;
};

// Closed loop of the law against a "truth" whose authorities are truth_factor x the law's model: every step the
// law sees the true state and the model's authorities; the truth moves with its own.
LoopRun fly(PairState x, double target, double a_model, double r_model, double truth_factor, std::size_t steps,
        const SwitchingFeedbackOptions& o, double box_theta, double box_rate) {
  LoopRun run;
  run.arrival = steps + 1;
  const double side = x.theta_rad >= target ? 1.0 : -1.0;  // the pair starts on this side of the target
  for (std::size_t k = 0; k < steps; ++k) {
    const double u = feedback_duty(x, target, a_model, r_model, 0.0, kDay, o);
    EXPECT_GE(u, 0.0);
    EXPECT_LE(u, 1.0);
    const double g = truth_factor * (a_model * u - r_model * o.reference_duty);
    x.theta_rad += x.theta_dot_rad_s * kDay + 0.5 * g * kDay * kDay;
    x.theta_dot_rad_s += g * kDay;
    run.max_past_rad = std::max(run.max_past_rad, -side * (x.theta_rad - target));
    const bool inside = std::abs(x.theta_rad - target) < box_theta && std::abs(x.theta_dot_rad_s) < box_rate;
    if (!inside) {
      run.arrival = steps + 1;
    } else if (run.arrival > steps) {
      run.arrival = k + 1;
    }
  }
  run.final = x;
  return run;
}

TEST(SwitchingFeedback, PairAuthorityIsEq6WithTheReferenceAtItsBaseDuty) {
  SwitchingFeedbackOptions o;
  o.reference_duty = 0.2;
  const PairAuthority p = pair_authority(kA, 1.1 * kA, 0.01 * kA, o);
  EXPECT_NEAR(p.forward_rad_s2, kA - 0.2 * 1.1 * kA + 0.01 * kA, 1e-12 * kA);
  EXPECT_NEAR(p.backward_rad_s2, 0.2 * 1.1 * kA - 0.01 * kA, 1e-12 * kA);
  // A pair drifting ahead faster than the base duty pulls it back keeps a slow brake, not none.
  const PairAuthority q = pair_authority(kA, kA, 0.3 * kA, o);
  EXPECT_NEAR(q.backward_rad_s2, 0.05 * q.forward_rad_s2, 1e-12 * kA);
  // Far from the slot and moving away the law commands the extremes; at the slot at rest it holds the base duty.
  EXPECT_DOUBLE_EQ(feedback_duty({-90.0 * kDeg, -1.0 * kDegPerDay}, 0.0, kA, kA, 0.0, kDay, o), 1.0);
  EXPECT_DOUBLE_EQ(feedback_duty({90.0 * kDeg, 1.0 * kDegPerDay}, 0.0, kA, kA, 0.0, kDay, o), 0.0);
  EXPECT_NEAR(feedback_duty({0.0, 0.0}, 0.0, kA, kA, 0.0, kDay, o), 0.2, 1e-12);
  // No forward acceleration left (the reference's base duty eats all of it): still a finite duty, in [0, 1].
  const double none = feedback_duty({10.0 * kDeg, -0.1 * kDegPerDay}, 0.0, 0.2 * kA, kA, 0.0, kDay, o);
  EXPECT_TRUE(std::isfinite(none));
  EXPECT_GE(none, 0.0);
  EXPECT_LE(none, 1.0);
  o.curve_factor = 0.0;
  EXPECT_THROW(validate(o), InvalidArgument);
  o.curve_factor = 0.8;
  o.reference_duty = 1.0;
  EXPECT_THROW(validate(o), InvalidArgument);
}

TEST(SwitchingFeedback, ExactModelArrivesCloseToTheTwoPhaseOptimumAndNeverBeforeIt) {
  // Flock3p's slowest Dove: -4.3 deg/day behind a reference at 15 % duty, its slot 800 deg (plus whole turns) away.
  SwitchingFeedbackOptions o;
  o.curve_factor = 1.0;
  const double d0 = o.reference_duty;
  const double box_theta = 0.5 * kDeg, box_rate = 0.05 * kDegPerDay;
  struct Case {
    double theta0_deg, rate0_deg_day;
  };
  for (const Case c : {Case{800.0, -4.3}, Case{300.0, -2.0}, Case{-40.0, 0.0}, Case{25.0, 0.4}}) {
    const PairState x0{c.theta0_deg * kDeg, c.rate0_deg_day * kDegPerDay};
    const allocator::FlipFlopSolution ff =
        allocator::solve_flip_flop_closed_form({x0.theta_rad, x0.theta_dot_rad_s, 0.0, 0.0}, kA - d0 * kA, d0 * kA);
    ASSERT_EQ(ff.status, allocator::FlipFlopStatus::kSolved);
    const auto steps = static_cast<std::size_t>(std::ceil(2.0 * ff.total_s / kDay)) + 60;
    const LoopRun run = fly(x0, 0.0, kA, kA, 1.0, steps, o, box_theta, box_rate);
    ASSERT_LE(run.arrival, steps) << c.theta0_deg;
    const double t = static_cast<double>(run.arrival) * kDay;
    // Inside a 0.5 deg box the optimum could be a little earlier than at the exact target: a day's slack.
    EXPECT_GE(t, ff.total_s - std::sqrt(2.0 * box_theta / (d0 * kA)) - kDay) << c.theta0_deg;
    // The linear approach zone (tau = 10 days) costs a few tau at the end; the rest is the optimum's.
    EXPECT_LE(t, ff.total_s + 4.0 * o.approach_time_constant_s) << c.theta0_deg << " optimum " << ff.total_s / kDay;
  }
}

TEST(SwitchingFeedback, ABrakeWeakerThanModelledIsTakenBackWithoutAFullTurn) {
  // A pair 4 deg/day behind a reference at the base duty; its slot 20 deg beyond the angle where braking on the
  // law's curve (curve_factor x the forward acceleration) at once would leave it.
  SwitchingFeedbackOptions o;
  const double f = kA - o.reference_duty * kA;  // the pair's forward acceleration in the model
  const double rate0 = -4.0 * kDegPerDay;
  const PairState x0{0.0, rate0};
  const double target = -rate0 * rate0 / (2.0 * o.curve_factor * f) - 20.0 * kDeg;
  // Open loop: the model's time-optimal plan (coast, then brake at the last moment) flown with a brake 10 % weaker.
  const allocator::FlipFlopSolution ctb = allocator::solve_coast_then_brake_to_slot(
      x0.theta_rad, x0.theta_dot_rad_s, target, allocator::AuthorityProfile(kDay, {f}));
  ASSERT_EQ(ctb.status, allocator::FlipFlopStatus::kSolved);
  const double weak = 0.9;
  const double t1 = ctb.t_first_s, t2 = ctb.t_second_s;
  const double v_end = rate0 + weak * f * t2;
  const double theta_end = x0.theta_rad + rate0 * (t1 + t2) + 0.5 * weak * f * t2 * t2;
  // It ends past the slot, still moving away from it: only a full turn would bring it back with its own brake.
  EXPECT_LT(theta_end - target, -10.0 * kDeg);
  EXPECT_LT(v_end, -0.2 * kDegPerDay);

  // Closed loop: the feedback with the same model, the truth's authorities 10 % and 15 % below it or 30 % above.
  const double box_theta = 0.5 * kDeg, box_rate = 0.05 * kDegPerDay;
  for (const double truth : {0.9, 0.85, 1.3}) {
    const LoopRun run = fly(x0, target, kA, kA, truth, 700, o, box_theta, box_rate);
    EXPECT_LE(run.arrival, 700u) << truth;
    // Never more than a few degrees past the slot (a full turn would be 360).
    EXPECT_LT(run.max_past_rad, 2.0 * kDeg) << truth;
    EXPECT_LT(std::abs(run.final.theta_rad - target), box_theta) << truth;
    // And not much slower than the open-loop optimum of the model: the curve's 20 % costs about 20 % of the brake.
    EXPECT_LT(static_cast<double>(run.arrival) * kDay, 1.4 * (t1 + t2) / std::min(1.0, truth)) << truth;
  }
}

TEST(SwitchingFeedback, ALongBrakeUnderAFallingAuthorityUsesTheMeanAheadAndStillStops) {
  // Authority falling linearly by 45 % over 400 days (the solar cycle's decline under a 300-day brake), a pair
  // 4 deg/day behind with its slot 40 deg beyond the point where braking at once would stop it. No curve margin (curve_factor 1),
  // which is what a sliding brake has left when the model is exact: the fall alone must be anticipated.
  SwitchingFeedbackOptions o;
  o.curve_factor = 1.0;
  const std::size_t steps = 700;
  std::vector<double> a(steps);
  for (std::size_t k = 0; k < steps; ++k) a[k] = kA * std::max(0.55, 1.0 - 0.45 * static_cast<double>(k) / 400.0);
  const CoupledDynamics dyn(kDay, steps, {a}, a);
  const PairState x0{0.0, -4.0 * kDegPerDay};
  // Where braking at once with full duty would leave it under the falling authority (integrated here).
  PairState stop = x0;
  for (std::size_t k = 0; k < steps && stop.theta_dot_rad_s < 0.0; ++k) {
    const double g = a[k] * (1.0 - o.reference_duty);
    stop.theta_rad += stop.theta_dot_rad_s * kDay + 0.5 * g * kDay * kDay;
    stop.theta_dot_rad_s += g * kDay;
  }
  ASSERT_GE(stop.theta_dot_rad_s, 0.0);
  const double target = stop.theta_rad - 40.0 * kDeg;
  // The curve drawn from each step's own authority brakes too late: integrated here, it ends far past the slot.
  PairState x = x0;
  double past_instant = 0.0;
  for (std::size_t k = 0; k < steps; ++k) {
    const double u = feedback_duty(x, target, a[k], a[k], 0.0, kDay, o);
    const double g = a[k] * u - a[k] * o.reference_duty;
    x.theta_rad += x.theta_dot_rad_s * kDay + 0.5 * g * kDay * kDay;
    x.theta_dot_rad_s += g * kDay;
    past_instant = std::max(past_instant, target - x.theta_rad);
  }
  EXPECT_GT(past_instant, 20.0 * kDeg);
  // feedback_schedule's curve assumes the mean authority over the stop: it stops within a degree of the slot.
  const CommandSchedule u = feedback_schedule(dyn, {x0}, {target}, o);
  const FleetTrajectory traj = dyn.propagate({x0}, u);
  double past = 0.0;
  for (const PairState& st : traj.pairs[0]) past = std::max(past, target - st.theta_rad);
  EXPECT_LT(past, 1.0 * kDeg);
  EXPECT_LT(std::abs(traj.pairs[0].back().theta_rad - target), 0.5 * kDeg);
  EXPECT_LT(std::abs(traj.pairs[0].back().theta_dot_rad_s), 0.05 * kDegPerDay);
}

// forward_curve_scale: a brake whose authority the closed loop has not measured is drawn at that factor of the forward
// acceleration. Reference: the same law and truth with the factor 1, which overshoots; the stopping distance of the
// truth's brake v^2 / (2 f_true), which the scaled curve stays inside.
TEST(SwitchingFeedback, AForwardCurveScaleBrakesEarlyEnoughForAWeakerTruth) {
  SwitchingFeedbackOptions o;
  const std::size_t steps = 900;
  const CoupledDynamics model(kDay, steps, {std::vector<double>(steps, kA)}, std::vector<double>(steps, kA));
  const double truth = 0.55;  // the truth's authorities over the model's (flock2p: 40 % below the prior)
  const CoupledDynamics flown = model.with_authority_scale(truth);
  const PairState x0{0.0, -4.0 * kDegPerDay};
  // Far enough for the truth's brake from 4 deg/day: v^2 / (2 x 0.55 (1 - d0) a) = 1140 deg.
  const double target = -1500.0 * kDeg;
  auto past_target = [&](const std::vector<double>* scale) {
    const CommandSchedule u = feedback_schedule(model, {x0}, {target}, o, &flown, scale);
    const FleetTrajectory traj = flown.propagate({x0}, u);
    double past = 0.0;
    for (const PairState& st : traj.pairs[0]) past = std::max(past, target - st.theta_rad);
    return std::make_pair(past, traj.pairs[0].back());
  };
  // The curve at curve_factor 0.8 of the model's forward acceleration assumes more than the truth's 0.55.
  EXPECT_GT(past_target(nullptr).first, 10.0 * kDeg);
  // At 0.6 of it (0.48 of the model's), the truth's brake is the stronger: it slides down the curve and stops.
  const std::vector<double> scale{0.6};
  const auto [past, end] = past_target(&scale);
  EXPECT_LT(past, 1.0 * kDeg);
  EXPECT_LT(std::abs(end.theta_rad - target), 0.5 * kDeg);
  EXPECT_LT(std::abs(end.theta_dot_rad_s), 0.05 * kDegPerDay);
  // A factor of 1 is the law without it, to the bit; one factor per pair.
  const std::vector<double> one{1.0};
  EXPECT_EQ(feedback_schedule(model, {x0}, {target}, o, nullptr, &one).satellites,
            feedback_schedule(model, {x0}, {target}, o).satellites);
  const std::vector<double> two{1.0, 1.0};
  EXPECT_THROW(feedback_schedule(model, {x0}, {target}, o, nullptr, &two), InvalidArgument);
  const std::vector<double> bad{1.2};
  EXPECT_THROW(feedback_schedule(model, {x0}, {target}, o, nullptr, &bad), InvalidArgument);
}

TEST(SwitchingFeedback, GeneratorPlanHoldsTheReferenceAtTheBaseDutyAndPredictsEveryArrival) {
  PhasingProblem p;
  p.reference = {"ref", {kA}, {}};
  const double rates[] = {-4.3, -2.5, -0.6, 0.3, 0.0};
  const double thetas[] = {1000.0, 400.0, 40.0, -30.0, 12.0};
  for (int i = 0; i < 5; ++i) {
    p.satellites.push_back({"s" + std::to_string(i), thetas[i] * kDeg, rates[i] * kDegPerDay, 0.0,
                            {(1.0 + 0.05 * i) * kA}, {}, {}});
  }
  CommandGenOptions o;
  o.horizon_steps = 700;
  o.switching_feedback = true;
  o.station_keeping.box_half_width_rad = 0.5 * kDeg;
  o.station_keeping.box_rate_rad_s = 0.05 * kDegPerDay;
  std::mt19937_64 rng(3);
  // A forward curve scale is one factor in (0, 1] per satellite, and only for this planner.
  for (const std::vector<double>& bad : {std::vector<double>(4, 1.0), std::vector<double>(5, 0.0)}) {
    PhasingProblem q = p;
    q.forward_curve_scale = bad;
    std::mt19937_64 r(3);
    EXPECT_THROW(generate_phasing_plan(q, o, r), InvalidArgument);
  }
  {
    PhasingProblem q = p;
    q.forward_curve_scale.assign(5, 1.0);
    CommandGenOptions coupled = o;
    coupled.switching_feedback = false;
    std::mt19937_64 r(3);
    EXPECT_THROW(generate_phasing_plan(q, coupled, r), InvalidArgument);
  }
  const PhasingPlan plan = generate_phasing_plan(p, o, rng);
  EXPECT_EQ(plan.status, PlanStatus::kConverged);
  const double slack = std::sqrt(2.0 * 0.5 * kDeg / (o.feedback.reference_duty * kA)) + kDay;
  for (double u : plan.commands.reference) EXPECT_DOUBLE_EQ(u, o.feedback.reference_duty);
  for (std::size_t i = 0; i < p.satellites.size(); ++i) {
    const SatellitePlan& sp = plan.satellites[i];
    ASSERT_TRUE(sp.reached) << sp.id;
    // Independent Eq. 6 pass of the commands (ZOH): the predictions are those of the commands.
    double th = p.satellites[i].theta_rad, v = p.satellites[i].theta_dot_rad_s;
    const double a = p.satellites[i].theta_ddot_rad_s2[0];
    for (std::size_t k = 0; k <= o.horizon_steps; ++k) {
      ASSERT_NEAR(sp.theta_rad[k], th, 1e-9) << sp.id << " step " << k;
      if (static_cast<double>(k) * kDay >= sp.phasing_time_s) {
        ASSERT_LT(std::abs(th - sp.target_theta_rad), 0.5 * kDeg) << sp.id << " step " << k;
      }
      if (k < o.horizon_steps) {
        const double g = a * plan.commands.satellites[i][k] - kA * plan.commands.reference[k];
        th += v * kDay + 0.5 * g * kDay * kDay;
        v += g * kDay;
      }
    }
    // Never faster than its own two-phase optimum with the law's accelerations, to the time the slower brake
    // (the base duty's) takes over the last half degree of the box.
    EXPECT_GE(sp.phasing_time_s, sp.flip_flop_time_s - slack) << sp.id;
  }
  EXPECT_GE(plan.fleet_phasing_time_s, plan.lower_bound_s - slack);
  EXPECT_EQ(plan.phasing_steps, static_cast<std::size_t>(std::lround(plan.fleet_phasing_time_s / kDay)));
}


// keep_order_gap_rad (issue 24, close approaches): two satellites of a deployment cluster drifting back with nearly
// the same rate, the one a little behind bound for the farther slot but with the weaker brake, so it starts braking
// first and the other, still accelerating back, overtakes it (and has to pass it again to reach its own slot).
// Reference: the plan's own predictions, checked step by step against an independent Eq. 6 pass of its commands.
TEST(SwitchingFeedback, KeepOrderStopsANeighbourOvertakingOnTheWayAndBothStillArrive) {
  auto plan_of = [](double gap_rad) {
    PhasingProblem p;
    p.reference = {"ref", {0.00686 * kDegPerDay2}, {}};
    p.satellites.push_back({"near", -0.4950 * kDeg, -0.9899 * kDegPerDay, -294.55 * kDeg, {0.00816 * kDegPerDay2}, {}, {}});
    p.satellites.push_back({"far", -0.4984 * kDeg, -0.9967 * kDegPerDay, -327.27 * kDeg, {0.00630 * kDegPerDay2}, {}, {}});
    CommandGenOptions o;
    o.horizon_steps = 900;
    o.switching_feedback = true;
    o.feedback.reference_duty = 0.3;
    o.feedback.keep_order_gap_rad = gap_rad;
    o.station_keeping.box_half_width_rad = 0.5 * kDeg;
    o.station_keeping.box_rate_rad_s = 0.05 * kDegPerDay;
    std::mt19937_64 rng(3);
    return std::make_pair(p, generate_phasing_plan(p, o, rng));
  };
  // Steps at which "far" is ahead of "near" by more than `gap` after having been behind it by more than `gap`.
  auto overtakes = [](const PhasingPlan& plan, double gap) {
    int n = 0, side = 0;
    for (std::size_t k = 0; k < plan.satellites[0].theta_rad.size(); ++k) {
      const double d = plan.satellites[1].theta_rad[k] - plan.satellites[0].theta_rad[k];
      if (std::abs(d) < gap) continue;
      const int s = d > 0 ? 1 : -1;
      if (side != 0 && s != side) ++n;
      side = s;
    }
    return n;
  };
  const double gap = 2000.0 / testing::kRefSemiMajorAxis;
  const auto [p0, free_plan] = plan_of(0.0);
  EXPECT_GT(overtakes(free_plan, 0.5 * gap), 0);  // the decoupled law lets them cross: the check can fail
  const auto [p, plan] = plan_of(gap);
  EXPECT_EQ(overtakes(plan, 0.5 * gap), 0);
  EXPECT_EQ(plan.status, PlanStatus::kConverged);
  for (std::size_t i = 0; i < 2; ++i) {
    const SatellitePlan& sp = plan.satellites[i];
    EXPECT_TRUE(sp.reached) << sp.id;
    double th = p.satellites[i].theta_rad, v = p.satellites[i].theta_dot_rad_s;
    const double a = p.satellites[i].theta_ddot_rad_s2[0], r = p.reference.theta_ddot_rad_s2[0];
    for (std::size_t k = 0; k + 1 < sp.theta_rad.size(); ++k) {
      ASSERT_NEAR(sp.theta_rad[k], th, 1e-9) << sp.id << " step " << k;
      const double g = a * plan.commands.satellites[i][k] - r * plan.commands.reference[k];
      th += v * kDay + 0.5 * g * kDay * kDay;
      v += g * kDay;
    }
    EXPECT_LT(std::abs(sp.theta_rad.back() - sp.target_theta_rad), 0.5 * kDeg) << sp.id;
  }
  // Keeping the order does not cost a turn (here it is even a week faster: the law is not time-optimal).
  EXPECT_LT(plan.fleet_phasing_time_s, 1.2 * free_plan.fleet_phasing_time_s);
  std::printf("keep order: %.1f days (free law %.1f days)\n", plan.fleet_phasing_time_s / kDay,
              free_plan.fleet_phasing_time_s / kDay);
}

}  // namespace
}  // namespace dragfleet::command_gen
