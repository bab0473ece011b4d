// Tests of the fleet's anchor for the switching feedback (command_gen/feedback_anchor.hpp) and of the linear zone
// derived from the tolerance (SwitchingFeedbackOptions::approach_distance_rad).
// References:
//  - the two-satellite time optimum (Foster et al. Appendix B closed form, allocator::solve_flip_flop_closed_form):
//    for a line of satellites to be sent D, 2D, 3D ahead of a reference at equal authorities +-a, the min-max
//    over the anchor is the closed form 2 sqrt(1.5 D / a) at the reference moved 1.5 D back;
//  - an independent brute-force grid over the anchor (no coordinate search) may not beat the chosen one;
//  - Eq. 6 twice: the physical relative state of a pair equals its state in the anchor frame minus the
//    reference's there, at every step (independent propagation with the anchor's constant duty);
//  - the braking curve and the line meet at the approach distance: tau = sqrt(D / (2 b)).
#include "command_gen/feedback_anchor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "astro/core/errors.hpp"
#include "command_gen/phasing_command_generator.hpp"
#include "tests/allocator/planet_like_fleet.hpp"

namespace dragfleet::command_gen {
namespace {

using testing::kDay;
using testing::kDeg;
using testing::kDegPerDay2;

constexpr double kA = 0.05 * kDegPerDay2;  // a Dove's authority at ~400 km

// The bottleneck of an anchor, evaluated here pair by pair with the closed form; with `turns` > 0 every member's
// target (the reference's too) at its best of the 2 turns + 1 around the given one.
double bottleneck(const std::vector<PairState>& x, const std::vector<double>& t, const std::vector<PairAuthority>& p,
                  const PairAuthority& ref, const FeedbackAnchor& a, int turns = 0) {
  auto best = [&](double e, double v, const PairAuthority& pa) {
    double w = std::numeric_limits<double>::infinity();
    for (int k = -turns; k <= turns; ++k) w = std::min(w, pair_time_optimum_s(e + k * 2.0 * M_PI, v, pa));
    return w;
  };
  double worst = best(a.reference_error_rad, a.reference_rate_rad_s, ref);
  for (std::size_t i = 0; i < x.size(); ++i) {
    worst = std::max(worst, best(x[i].theta_rad - t[i] + a.reference_error_rad,
                                 x[i].theta_dot_rad_s + a.reference_rate_rad_s, p[i]));
  }
  return worst;
}

TEST(FeedbackAnchor, ALineSentAheadIsCentredOnTheAnchorAtTheClosedFormOptimum) {
  const double d = 5.0 * kDeg;
  const std::vector<PairState> x(3, PairState{0.0, 0.0});
  const std::vector<double> targets{d, 2 * d, 3 * d};
  const PairAuthority sym{kA, kA};
  const std::vector<PairAuthority> pairs(3, sym);
  const FeedbackAnchor a = choose_feedback_anchor(x, targets, pairs, sym);
  // The reference moves back 1.5 D and the last satellite ahead 1.5 D: both at the closed form for 1.5 D.
  EXPECT_NEAR(a.reference_error_rad, 1.5 * d, 1e-3 * d);
  EXPECT_NEAR(a.reference_rate_rad_s, 0.0, 1e-6 * std::sqrt(kA * d));
  const double expected = 2.0 * std::sqrt(1.5 * d / kA);
  EXPECT_NEAR(bottleneck(x, targets, pairs, sym, a), expected, 1e-4 * expected);
  // Against the reference fixed (the anchor at {0, 0}): the last satellite's 3 D alone, sqrt(2) slower.
  EXPECT_NEAR(bottleneck(x, targets, pairs, sym, {}) / expected, std::sqrt(2.0), 1e-9);
}

TEST(FeedbackAnchor, NoAnchorOfAnIndependentGridBeatsTheChosenOne) {
  // A Planet-like deployment: spread rates, targets all around, asymmetric law accelerations (d0 = 0.3).
  const testing::PlanetLikeFleet fleet = testing::deployed_fleet(12, 0.5, 10.0, 7);
  SwitchingFeedbackOptions o;
  o.reference_duty = 0.3;
  std::vector<PairState> x;
  std::vector<double> targets;
  std::vector<PairAuthority> pairs;
  const double r = fleet.reference_authority_rad_s2;
  for (std::size_t i = 0; i < fleet.satellites.size(); ++i) {
    const auto& s = fleet.satellites[i];
    const double theta = std::remainder(s.theta_rad, 2.0 * M_PI);
    x.push_back({theta, s.theta_dot_rad_s});
    targets.push_back(static_cast<double>(i + 1) * 30.0 * kDeg - (i >= 6 ? 360.0 * kDeg : 0.0));
    pairs.push_back(pair_authority(s.authority_rad_s2, r, 0.0, o));
  }
  const PairAuthority ref = pair_authority(r, r, 0.0, o);
  const FeedbackAnchor chosen = choose_feedback_anchor(x, targets, pairs, ref);
  const double best = bottleneck(x, targets, pairs, ref, chosen);
  double grid_best = bottleneck(x, targets, pairs, ref, {});
  // The grid spans +-180 deg and +-2 x the spread's rate (3 dv / a, Planet Eq. 4) in 0.5 deg and 1/60 steps.
  const double rate_span = 2.0 * 3.0 * 0.5 / testing::kRefSemiMajorAxis;
  for (int a = -360; a <= 360; ++a) {
    for (int b = -60; b <= 60; ++b) {
      grid_best = std::min(grid_best, bottleneck(x, targets, pairs, ref, {a * 0.5 * kDeg, b * rate_span / 60.0}));
    }
  }
  EXPECT_LE(best, grid_best * (1.0 + 1e-3));
  EXPECT_LT(best, bottleneck(x, targets, pairs, ref, {}));  // better than the reference fixed
}

TEST(FeedbackAnchor, WithTheTurnsFreeTheAnchorAndTheTurnsAreChosenTogether) {
  // Two groups as flock3p's: three satellites near the reference, three drifting back at 1.5-2.5 deg/day, every
  // target several turns from where the pair could stop (as turns chosen in another frame are). The law's
  // accelerations of d0 = 0.35 and c = 0.8 (forward 0.52 a, backward 0.28 a). References: an independent grid
  // over the anchor (1 deg x 1/100 of the rate box) of the bottleneck with every turn free (13 turns each) may not
  // beat the chosen frame; every returned target is its slot at the turn its pair reaches first there; and the
  // fixed-target optimum (choose_feedback_anchor on the given turns) is no better.
  SwitchingFeedbackOptions o;
  o.reference_duty = 0.35;
  o.curve_factor = 0.8;
  const double a = 0.0105 * kDegPerDay2;
  auto law = [&](double sat) {
    PairAuthority pa = pair_authority(sat, a, 0.0, o);
    pa.forward_rad_s2 *= o.curve_factor;
    pa.backward_rad_s2 *= o.curve_factor;
    return pa;
  };
  const PairAuthority ref = law(a);
  const std::vector<PairState> x{{10.0 * kDeg, 0.0},
                                 {20.0 * kDeg, -0.05 * kDeg / kDay},
                                 {30.0 * kDeg, 0.02 * kDeg / kDay},
                                 {100.0 * kDeg, -1.5 * kDeg / kDay},
                                 {150.0 * kDeg, -2.0 * kDeg / kDay},
                                 {200.0 * kDeg, -2.5 * kDeg / kDay}};
  std::vector<double> targets;
  std::vector<double> slots;
  for (std::size_t i = 0; i < x.size(); ++i) {
    slots.push_back(static_cast<double>(i + 1) * 60.0 * kDeg);
    targets.push_back(slots.back() + (i < 3 ? 0.0 : -4.0 * 2.0 * M_PI));  // the drifting group's four turns back
  }
  const std::vector<PairAuthority> pairs{law(a), law(0.95 * a), law(1.05 * a), law(a), law(0.9 * a), law(1.1 * a)};
  const FeedbackAnchor fixed = choose_feedback_anchor(x, targets, pairs, ref);
  std::vector<double> turned = targets;
  const FeedbackAnchor joint = choose_feedback_anchor_and_turns(x, turned, pairs, ref);
  const double got = bottleneck(x, turned, pairs, ref, joint);
  EXPECT_NEAR(got / bottleneck(x, turned, pairs, ref, joint, 6), 1.0, 1e-12);
  double v_lo = 0.0, v_hi = 0.0;
  for (const auto& s : x) {
    v_lo = std::min(v_lo, -s.theta_dot_rad_s);
    v_hi = std::max(v_hi, -s.theta_dot_rad_s);
  }
  double grid_best = std::numeric_limits<double>::infinity();
  for (int e = -180; e <= 180; ++e) {
    for (int v = 0; v <= 100; ++v) {
      grid_best = std::min(grid_best, bottleneck(x, targets, pairs, ref, {e * kDeg, v_lo + v * (v_hi - v_lo) / 100.0}, 6));
    }
  }
  EXPECT_LE(got, grid_best * (1.0 + 1e-3));
  EXPECT_LT(got, 0.8 * bottleneck(x, targets, pairs, ref, fixed));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double turns = (turned[i] - slots[i]) / (2.0 * M_PI);
    EXPECT_NEAR(turns, std::round(turns), 1e-9) << i;  // the slot, at some turn
    for (int k = -6; k <= 6; ++k) {
      EXPECT_LE(anchored_time_optimum_s(x[i], turned[i], joint, pairs[i]),
                anchored_time_optimum_s(x[i], turned[i] + k * 2.0 * M_PI, joint, pairs[i]) * (1.0 + 1e-12))
          << i << " " << k;
    }
  }
  RecordProperty("joint_vs_fixed_days", std::to_string(got / kDay) + " " +
                                            std::to_string(bottleneck(x, targets, pairs, ref, fixed) / kDay));
}

TEST(FeedbackAnchor, PhysicalStatesAreTheFrameStatesLessTheReferencesAndEveryPairArrives) {
  const std::size_t steps = 120;
  const std::size_t n = 3;
  const std::vector<std::vector<double>> a(n, std::vector<double>(steps, kA));
  const std::vector<double> r(steps, kA);
  const CoupledDynamics dyn(kDay, steps, a, r);
  const std::vector<PairState> x0(n, PairState{0.0, 0.0});
  const std::vector<double> targets{5 * kDeg, 10 * kDeg, 15 * kDeg};
  SwitchingFeedbackOptions o;
  o.reference_duty = 0.5;
  o.approach_distance_rad = 0.5 * kDeg;
  const FeedbackAnchor anchor = choose_feedback_anchor(
      x0, targets, std::vector<PairAuthority>(n, pair_authority(kA, kA, 0.0, o)), pair_authority(kA, kA, 0.0, o));
  std::vector<PairState> track;
  const CommandSchedule u = anchored_feedback_schedule(dyn, x0, targets, anchor, o, &track);
  ASSERT_EQ(track.size(), steps + 1);
  // The frame, propagated here: the satellites' rows against the anchor's constant duty.
  CommandSchedule frame_u = u;
  frame_u.reference.assign(steps, o.reference_duty);
  std::vector<PairState> frame_x0;
  for (const PairState& s : x0) frame_x0.push_back({s.theta_rad + anchor.reference_error_rad, s.theta_dot_rad_s + anchor.reference_rate_rad_s});
  const FleetTrajectory frame = dyn.propagate(frame_x0, frame_u);
  const FleetTrajectory physical = dyn.propagate(x0, u);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k <= steps; ++k) {
      EXPECT_NEAR(physical.pairs[i][k].theta_rad, frame.pairs[i][k].theta_rad - track[k].theta_rad, 1e-12);
      EXPECT_NEAR(physical.pairs[i][k].theta_dot_rad_s, frame.pairs[i][k].theta_dot_rad_s - track[k].theta_dot_rad_s,
                  1e-17);
    }
    // Arrived: inside 0.25 deg of the slot with the reference, and staying, well before the horizon.
    for (std::size_t k = 80; k <= steps; ++k) {
      EXPECT_NEAR(physical.pairs[i][k].theta_rad, targets[i], 0.25 * kDeg) << i << " at " << k;
    }
  }
  // The reference moved: its duty is not the base duty throughout.
  EXPECT_TRUE(std::any_of(u.reference.begin(), u.reference.end(), [&](double d) { return std::abs(d - 0.5) > 0.1; }));
}

/// smoke's geometry in the model: three satellites at rest sent 5, 10, 15 deg ahead, every authority kA.
struct SmokeLine {
  explicit SmokeLine(std::size_t horizon)
      : steps(horizon),
        dyn(kDay, horizon, std::vector<std::vector<double>>(n, std::vector<double>(horizon, kA)),
            std::vector<double>(horizon, kA)) {}
  /// One step past the last at which some pair is more than 0.25 deg from its target [days].
  [[nodiscard]] double arrival(const FleetTrajectory& t) const {
    std::size_t last_out = 0;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k <= steps; ++k) {
        if (std::abs(t.pairs[i][k].theta_rad - targets[i]) > 0.25 * kDeg) last_out = std::max(last_out, k + 1);
      }
    }
    return static_cast<double>(last_out);
  }
  static constexpr std::size_t n = 3;
  std::size_t steps;
  CoupledDynamics dyn;
  std::vector<PairState> x0 = std::vector<PairState>(n, PairState{0.0, 0.0});
  std::vector<double> targets{5 * kDeg, 10 * kDeg, 15 * kDeg};
};

TEST(FeedbackAnchor, TheAnchoredLineArrivesFasterThanTheReferenceFixed) {
  const SmokeLine line(150);
  SwitchingFeedbackOptions o;
  o.reference_duty = 0.5;
  o.approach_distance_rad = 0.5 * kDeg;
  const PairAuthority law = pair_authority(kA, kA, 0.0, o);
  const FeedbackAnchor anchor =
      choose_feedback_anchor(line.x0, line.targets, std::vector<PairAuthority>(SmokeLine::n, law), law);
  const double anchored =
      line.arrival(line.dyn.propagate(line.x0, anchored_feedback_schedule(line.dyn, line.x0, line.targets, anchor, o)));
  const double fixed = line.arrival(line.dyn.propagate(line.x0, feedback_schedule(line.dyn, line.x0, line.targets, o)));
  // The optimum with the full authority (the flip-flop oracle of the farthest pair): 2 sqrt(15 deg / a).
  const double oracle_days = 2.0 * std::sqrt(15 * kDeg / kA) / kDay;
  EXPECT_LT(anchored, 0.8 * fixed) << anchored << " vs " << fixed;
  EXPECT_LT(anchored, 1.5 * oracle_days) << anchored << " vs the oracle " << oracle_days;
}

TEST(FeedbackAnchor, TheRolloutOnAnotherAuthorityIsThePlanAtOneAndSlowerBelowTheCurvesShare) {
  // The law's rollout (feedback_schedule / anchored_feedback_schedule with `flown`): its curve and duties drawn
  // from the planning dynamics, the fleet stepped on g times their authority. References: at g = 1 it is the plan
  // itself, to the bit, with and without the anchor; a stronger truth (g = 1.25: the planning margin's) only slides
  // along the same curve, so the fleet arrives no later; one weaker than the curve assumes (g = 0.7 < c = 0.8)
  // cannot follow the curve, and the pairs overshoot and come back, so it arrives later - but still arrives.
  const SmokeLine line(200);
  const auto& [steps, dyn, x0, targets] = std::tie(line.steps, line.dyn, line.x0, line.targets);
  SwitchingFeedbackOptions o;
  o.reference_duty = 0.35;
  o.approach_distance_rad = 0.5 * kDeg;
  const PairAuthority law = pair_authority(kA, kA, 0.0, o);
  const FeedbackAnchor anchor = choose_feedback_anchor(x0, targets, std::vector<PairAuthority>(SmokeLine::n, law), law);
  const CoupledDynamics same = dyn.with_authority_scale(1.0);
  EXPECT_EQ(anchored_feedback_schedule(dyn, x0, targets, anchor, o, nullptr, &same).satellites,
            anchored_feedback_schedule(dyn, x0, targets, anchor, o).satellites);
  EXPECT_EQ(feedback_schedule(dyn, x0, targets, o, &same).satellites, feedback_schedule(dyn, x0, targets, o).satellites);
  auto arrival = [&](double g) {
    const CoupledDynamics flown = dyn.with_authority_scale(g);
    return line.arrival(flown.propagate(x0, anchored_feedback_schedule(dyn, x0, targets, anchor, o, nullptr, &flown)));
  };
  const double nominal = arrival(1.0), strong = arrival(1.25), weak = arrival(0.7);
  EXPECT_LE(strong, nominal);
  EXPECT_GT(weak, nominal);
  EXPECT_LT(weak, static_cast<double>(steps)) << "the weak fleet must still arrive within the horizon";
  EXPECT_THROW(dyn.with_authority_scale(0.0), InvalidArgument);
}

TEST(SwitchingFeedbackApproach, TheLineMeetsTheCurveAtTheApproachDistance) {
  SwitchingFeedbackOptions o;
  o.reference_duty = 0.5;
  o.curve_factor = 0.8;
  o.approach_distance_rad = 1.0 * kDeg;
  o.rate_time_constant_s = 0.5 * kDay;
  const double brake = o.curve_factor * 0.5 * kA;  // backward: d0 r, times the curve factor
  // On the curve outside the distance (e < 0: coming up from behind, braking backward), the desired rate is
  // sqrt(2 b |e|) and a pair moving at it is held there: its duty is the curve's feed-forward.
  for (const double e_deg : {-4.0, -2.0, -1.01}) {
    const double e = e_deg * kDeg;
    const PairState on_curve{e, std::sqrt(2.0 * brake * -e)};
    const double u = feedback_duty(on_curve, 0.0, kA, kA, 0.0, kDay, o);
    // Feed-forward of the curve: slope x rate = -b, i.e. accel = -b -> duty (-b + d0 r) / a.
    EXPECT_NEAR(u, (-brake + 0.5 * kA) / kA, 1e-9) << e_deg;
  }
  // Inside it, the line theta_dot = -e / tau with tau = sqrt(D / (2 b)): a pair on the line is held on it (where
  // the line's deceleration e / tau^2 = 2 b e / D is within the authority: at the junction it is 2 b).
  const double tau = std::sqrt(o.approach_distance_rad / (2.0 * brake));
  for (const double e_deg : {-0.5, -0.3, -0.1}) {
    const double e = e_deg * kDeg;
    const PairState on_line{e, -e / tau};
    const double u = feedback_duty(on_line, 0.0, kA, kA, 0.0, kDay, o);
    // accel = slope x rate = (-1 / tau) (-e / tau) = e / tau^2 (< 0).
    EXPECT_NEAR(u, (e / (tau * tau) + 0.5 * kA) / kA, 1e-9) << e_deg;
  }
}

}  // namespace
}  // namespace dragfleet::command_gen
