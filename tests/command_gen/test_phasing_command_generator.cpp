// Acceptance tests of the coupled command generator (Foster et al., Planet, "Command Generator", Algorithm 3,
// station keeping), on Planet-like fleets (numbers and their derivation: tests/allocator/planet_like_fleet.hpp).
// References:
//  - the slots and the control box: |theta - theta_slot| < 0.1 deg and |theta_dot| < 0.01 deg/day, checked on
//    trajectories recomputed in this file by an independent step-by-step integration of Eq. 6;
//  - the flip-flop lower bound (the exact allocator's largest phasing time, Planet Appendix B): within 15 % where
//    the coupling through the reference allows it;
//  - the coupled lower bound (command_gen/coupled_reachability.hpp), certified by
//    CoupledReachability.RelaxedBoundNeverExceedsTheBinaryOptimumOfTinyFleets: no schedule is faster, so where it
//    exceeds 1.15 x the flip-flop bound the 15 % criterion is unattainable and the generator is held to the
//    coupled bound instead.
#include "command_gen/phasing_command_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "allocator/allocate.hpp"
#include "allocator/slot_vector.hpp"
#include "astro/core/errors.hpp"
#include "tests/allocator/planet_like_fleet.hpp"

namespace dragfleet::command_gen {
namespace {

using testing::kDay;
using testing::kDeg;
using testing::kDegPerDay;
using testing::kDegPerDay2;

struct Scenario {
  PhasingProblem problem;
  double allocator_max_s = 0.0;  // the exact allocator's largest flip-flop time
};

Scenario make_scenario(const testing::PlanetLikeFleet& fleet, const std::vector<double>& slots) {
  allocator::AllocationProblem ap;
  ap.reference = {"ref", fleet.reference_authority_rad_s2, {}};
  for (const auto& s : fleet.satellites) {
    ap.satellites.push_back({s.id, s.theta_rad, s.theta_dot_rad_s, s.authority_rad_s2, {}});
  }
  ap.slots_rad = slots;
  std::mt19937_64 rng(1);
  const allocator::AllocationResult ar = allocator::allocate(ap, allocator::AllocationOptions{}, rng);
  EXPECT_EQ(ar.status, allocator::AllocationStatus::kAssigned);
  Scenario sc;
  sc.allocator_max_s = ar.max_phasing_time_s;
  sc.problem.reference = {"ref", {fleet.reference_authority_rad_s2}, {}};
  for (std::size_t i = 0; i < fleet.satellites.size(); ++i) {
    const auto& s = fleet.satellites[i];
    sc.problem.satellites.push_back({s.id, s.theta_rad, s.theta_dot_rad_s, ar.assignments[i].target_theta_rad,
                                     {s.authority_rad_s2}, {}, {}});
  }
  return sc;
}

// Independent integration of Eq. 6 (exact zero-order hold) of the plan's commands; checks every satellite is
// inside its box from its phasing time to the horizon, and that the predicted trajectories agree.
// With a (constant) drift per satellite, the integration adds it: the plan must account for it.
void check_plan(const Scenario& sc, const PhasingPlan& plan, std::size_t horizon,
                const std::vector<double>& drift = {}) {
  const auto& sats = sc.problem.satellites;
  const double r = sc.problem.reference.theta_ddot_rad_s2[0];
  for (std::size_t i = 0; i < sats.size(); ++i) {
    const SatellitePlan& sp = plan.satellites[i];
    ASSERT_TRUE(sp.reached) << sp.id;
    double th = sats[i].theta_rad;
    double v = sats[i].theta_dot_rad_s;
    const double a = sats[i].theta_ddot_rad_s2[0];
    const double d = drift.empty() ? 0.0 : drift[i];
    for (std::size_t k = 0; k <= horizon; ++k) {
      EXPECT_NEAR(sp.theta_rad[k], th, 1e-9) << sp.id << " step " << k;
      if (static_cast<double>(k) * kDay >= sp.phasing_time_s) {
        ASSERT_LT(std::abs(th - sp.target_theta_rad), 0.1 * kDeg) << sp.id << " step " << k;
        ASSERT_LT(std::abs(v), 0.01 * kDegPerDay) << sp.id << " step " << k;
      }
      if (k < horizon) {
        const double g = d + a * plan.commands.satellites[i][k] - r * plan.commands.reference[k];
        th += v * kDay + 0.5 * g * kDay * kDay;
        v += g * kDay;
      }
    }
    EXPECT_LE(sp.phasing_time_s, plan.fleet_phasing_time_s);
  }
  EXPECT_GE(plan.coupled_lower_bound_s, plan.lower_bound_s - 1e-6);
  EXPECT_NEAR(plan.lower_bound_s, sc.allocator_max_s, 1e-6 * sc.allocator_max_s);
}

CommandGenOptions options(std::size_t horizon) {
  CommandGenOptions o;
  o.horizon_steps = horizon;
  return o;
}

// Fractional duties in phasing and in station keeping.
CommandGenOptions fractional_options(std::size_t horizon) {
  CommandGenOptions o = options(horizon);
  o.fractional_duty = true;
  o.station_keeping.fractional_duty = true;
  return o;
}

TEST(PhasingCommandGenerator, TwelveSatelliteLineScannerWithin15PercentOfFlipFlopBound) {
  // Flock 2p deployment (0.5 m/s spread), line-scanner slots 5 deg apart behind the reference.
  const auto fleet = testing::deployed_fleet(12, 0.5, 5.0, 1);
  const Scenario sc = make_scenario(fleet, allocator::fixed_spacing_slots(12, -5.0 * kDeg));
  std::mt19937_64 rng(7);
  const std::size_t horizon = 300;
  const PhasingPlan plan = generate_phasing_plan(sc.problem, options(horizon), rng);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  check_plan(sc, plan, horizon);
  EXPECT_LE(plan.fleet_phasing_time_s, 1.15 * sc.allocator_max_s);
  RecordProperty("ratio_to_flip_flop_bound", std::to_string(plan.fleet_phasing_time_s / sc.allocator_max_s));
}

TEST(PhasingCommandGenerator, EightyEightSatelliteLineScannerWithin15PercentOfFlipFlopBound) {
  // Flock 3p-sized fleet (88), 0.5 m/s spread, line-scanner slots 1 deg apart behind the reference.
  for (std::uint64_t seed : {1u, 2u}) {
    const auto fleet = testing::deployed_fleet(88, 0.5, 5.0, seed);
    const Scenario sc = make_scenario(fleet, allocator::fixed_spacing_slots(88, -1.0 * kDeg));
    std::mt19937_64 rng(seed);
    const std::size_t horizon = 400;
    const PhasingPlan plan = generate_phasing_plan(sc.problem, options(horizon), rng);
    ASSERT_EQ(plan.status, PlanStatus::kConverged);
    check_plan(sc, plan, horizon);
    EXPECT_LE(plan.fleet_phasing_time_s, 1.15 * sc.allocator_max_s) << seed;
  }
}

TEST(PhasingCommandGenerator, Flock2pPlanReachesTheCoupledBound) {
  // Planet's Flock 2p plan (equally spaced, one pair 3.6 deg apart) from a fresh deployment: every satellite
  // drifts back from the reference and slots lie all around the orbit, so the pairs need the reference's high drag
  // at different times. The coupled bound then exceeds 1.15 x the flip-flop bound (the 15 % criterion cannot be
  // met by any schedule); the generator reaches the coupled bound within 2 steps.
  const auto fleet = testing::deployed_fleet(12, 0.5, 5.0, 1);
  const Scenario sc = make_scenario(fleet, allocator::flock_2p_slots(12, 3.6 * kDeg));
  std::mt19937_64 rng(3);
  const std::size_t horizon = 450;
  const PhasingPlan plan = generate_phasing_plan(sc.problem, options(horizon), rng);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  check_plan(sc, plan, horizon);
  EXPECT_GT(plan.coupled_lower_bound_s, 1.15 * sc.allocator_max_s);
  EXPECT_LE(plan.fleet_phasing_time_s, plan.coupled_lower_bound_s + 2.0 * kDay);
  RecordProperty("coupled_over_flip_flop", std::to_string(plan.coupled_lower_bound_s / sc.allocator_max_s));
}

TEST(PhasingCommandGenerator, EightyEightEquallySpacedReachesTheCoupledBound) {
  const auto fleet = testing::deployed_fleet(88, 0.5, 5.0, 1);
  const Scenario sc = make_scenario(fleet, allocator::equally_spaced_slots(88));
  std::mt19937_64 rng(5);
  const std::size_t horizon = 450;
  const PhasingPlan plan = generate_phasing_plan(sc.problem, options(horizon), rng);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  check_plan(sc, plan, horizon);
  EXPECT_LE(plan.fleet_phasing_time_s, 1.02 * plan.coupled_lower_bound_s);
}

// Fractional duties: the same 88-satellite fleet, and a sin-105-like spread whose authority (0.2 deg/day^2) moves the
// rate by 20 times the 0.01 deg/day box in one step of high drag, which no whole-step schedule can resolve. With
// fractional commands every pair is inside its box from N* = the coupled lower bound on, by the independent Eq. 6
// integration of check_plan (station keeping at fractional 25 % duty included), with no annealing at all.
TEST(PhasingCommandGenerator, FractionalDutiesArriveAtTheCoupledBoundItself) {
  for (const bool strong : {false, true}) {
    const auto fleet = strong ? testing::deployed_fleet(105, 0.0, 0.0, 2, 0.0, 23.0)
                              : testing::deployed_fleet(88, 0.5, 5.0, 1);
    const Scenario sc = make_scenario(fleet, allocator::equally_spaced_slots(fleet.satellites.size() + 1));
    std::mt19937_64 rng(5);
    const std::size_t horizon = strong ? 160 : 450;
    CommandGenOptions o = fractional_options(horizon);
    const PhasingPlan plan = generate_phasing_plan(sc.problem, o, rng);
    ASSERT_EQ(plan.status, PlanStatus::kConverged) << strong;
    EXPECT_EQ(plan.iterations, 0u);
    EXPECT_EQ(static_cast<double>(plan.phasing_steps) * kDay, plan.coupled_lower_bound_s);
    check_plan(sc, plan, horizon);
    EXPECT_LE(plan.fleet_phasing_time_s, plan.coupled_lower_bound_s + 1e-6);
    RecordProperty(strong ? "spread_coupled_over_flip_flop" : "flock_coupled_over_flip_flop",
                   std::to_string(plan.coupled_lower_bound_s / sc.allocator_max_s));
  }
  // Near the slots (0.3 deg off, a strong authority) the partial mode alone reaches every slot within one
  // station-keeping segment: the plan hands over to station keeping at once (N* = 0) and is inside the box by the
  // segment's end (20 steps), where a full-authority phasing segment could have arrived in 2.
  const auto fleet = testing::deployed_fleet(4, 0.0, 0.0, 2, 0.0, 23.0);
  Scenario sc = make_scenario(fleet, allocator::fixed_spacing_slots(4, 5.0 * kDeg));
  for (std::size_t i = 0; i < sc.problem.satellites.size(); ++i) {
    sc.problem.satellites[i].theta_rad = sc.problem.satellites[i].target_theta_rad + 0.3 * kDeg;
  }
  sc.allocator_max_s = 0.0;
  CommandGenOptions o = fractional_options(60);
  std::mt19937_64 rng(1);
  const PhasingPlan plan = generate_phasing_plan(sc.problem, o, rng);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  EXPECT_LT(plan.coupled_lower_bound_s, 10.0 * kDay);
  EXPECT_EQ(plan.phasing_steps, 0u);
  for (std::size_t i = 0; i < plan.satellites.size(); ++i) {
    EXPECT_LE(plan.satellites[i].phasing_time_s, 20.0 * kDay) << i;
  }
}

// Free drift (each pair's low-drag BC difference, command_gen/coupled_dynamics.hpp): flock3p's truth gives a
// 1-sigma drift of 5 % of the high-drag authority (measured from the closed-loop runs, docs/HISTORY.md). A
// fractional plan given the drift rows arrives exactly (checked by the independent integration WITH the drift);
// the same fleet planned without them and flown with the drift misses its slots by degrees.
TEST(PhasingCommandGenerator, FractionalPlanWithLowDragDriftArrivesUnderThatDrift) {
  const auto fleet = testing::deployed_fleet(24, 0.5, 5.0, 1);
  Scenario sc = make_scenario(fleet, allocator::equally_spaced_slots(fleet.satellites.size() + 1));
  std::mt19937_64 gen(11);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<double> drift;
  for (const auto& s : sc.problem.satellites) drift.push_back(0.05 * s.theta_ddot_rad_s2[0] * unit(gen));
  const std::size_t horizon = 450;
  Scenario blind = sc;
  for (std::size_t i = 0; i < drift.size(); ++i) sc.problem.satellites[i].drift_theta_ddot_rad_s2 = {drift[i]};
  std::mt19937_64 rng(3);
  const PhasingPlan plan = generate_phasing_plan(sc.problem, fractional_options(horizon), rng);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  check_plan(sc, plan, horizon, drift);
  // The blind plan, flown with the drift: the largest final slot error.
  std::mt19937_64 rng2(3);
  const PhasingPlan p0 = generate_phasing_plan(blind.problem, fractional_options(horizon), rng2);
  ASSERT_EQ(p0.status, PlanStatus::kConverged);
  const double r = sc.problem.reference.theta_ddot_rad_s2[0];
  double worst = 0.0;
  for (std::size_t i = 0; i < drift.size(); ++i) {
    double th = sc.problem.satellites[i].theta_rad, v = sc.problem.satellites[i].theta_dot_rad_s;
    const double a = sc.problem.satellites[i].theta_ddot_rad_s2[0];
    for (std::size_t k = 0; k < horizon; ++k) {
      const double g = drift[i] + a * p0.commands.satellites[i][k] - r * p0.commands.reference[k];
      th += v * kDay + 0.5 * g * kDay * kDay;
      v += g * kDay;
    }
    worst = std::max(worst, std::abs(th - p0.satellites[i].target_theta_rad));
  }
  EXPECT_GT(worst, 1.0 * kDeg);
  RecordProperty("blind_plan_worst_slot_error_deg", std::to_string(worst / kDeg));
  // A non-finite drift is refused naming the field.
  sc.problem.satellites[2].drift_theta_ddot_rad_s2 = {std::nan("")};
  try {
    (void)generate_phasing_plan(sc.problem, fractional_options(horizon), rng);
    FAIL() << "non-finite drift accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("satellites[2].drift_theta_ddot_rad_s2"), std::string::npos) << e.what();
  }
}

// A coupled bound beyond the horizon (a rate spread that takes longer to kill than the plan is long, flock3p): the
// fractional plan is the time-optimal plan of a longer window cut at the horizon - the same commands, step for step,
// as the plan whose horizon holds the bound. With the search clamped to the horizon (factor 1) the plan is a best
// effort towards an arrival that cannot happen, and its first steps are not those of any time-optimal plan.
TEST(PhasingCommandGenerator, FractionalPlanBeyondTheHorizonIsTheTimeOptimalPlanCut) {
  const auto fleet = testing::deployed_fleet(88, 0.5, 5.0, 1);
  const Scenario sc = make_scenario(fleet, allocator::equally_spaced_slots(88));
  CommandGenOptions o = fractional_options(450);
  std::mt19937_64 rng(5);
  const PhasingPlan full = generate_phasing_plan(sc.problem, o, rng);
  ASSERT_EQ(full.status, PlanStatus::kConverged);
  const std::size_t short_horizon = full.phasing_steps / 3;
  ASSERT_GT(short_horizon, 20u);
  auto worst_gap = [&](const PhasingPlan& p) {  // largest duty difference to the full plan inside the short window
    double gap = 0.0;
    for (std::size_t k = 0; k < short_horizon; ++k) {
      gap = std::max(gap, std::abs(p.commands.reference[k] - full.commands.reference[k]));
      for (std::size_t i = 0; i < sc.problem.satellites.size(); ++i) {
        gap = std::max(gap, std::abs(p.commands.satellites[i][k] - full.commands.satellites[i][k]));
      }
    }
    return gap;
  };
  o.horizon_steps = short_horizon;
  const PhasingPlan cut = generate_phasing_plan(sc.problem, o, rng);
  EXPECT_EQ(cut.status, PlanStatus::kHorizonTooShort);
  EXPECT_EQ(cut.phasing_steps, full.phasing_steps);
  EXPECT_DOUBLE_EQ(cut.coupled_lower_bound_s, full.coupled_lower_bound_s);
  ASSERT_EQ(cut.commands.reference.size(), short_horizon);
  EXPECT_LT(worst_gap(cut), 1e-9);
  o.fractional_horizon_factor = 1.0;
  const PhasingPlan clamped = generate_phasing_plan(sc.problem, o, rng);
  EXPECT_EQ(clamped.status, PlanStatus::kHorizonTooShort);
  EXPECT_EQ(clamped.phasing_steps, short_horizon);
  EXPECT_GT(worst_gap(clamped), 0.5);
  // The cut search is bounded: a bound beyond factor x horizon falls back to the clamped best effort.
  o.fractional_horizon_factor = 1.5;
  const PhasingPlan too_far = generate_phasing_plan(sc.problem, o, rng);
  EXPECT_EQ(too_far.phasing_steps, short_horizon);
  EXPECT_EQ(too_far.coupled_lower_bound_s, std::numeric_limits<double>::infinity());
}

// A 12-satellite fleet that falls behind its reference (-0.05 .. -1.15 deg/day), assigned to 13 equal slots with
// the reference's time costed (allocator reference_time_weight 100), so every pair can drift and brake by itself.
// rng is the caller's: the allocation draws from it first.
void held_reference_fleet(std::mt19937_64& rng, Scenario& sc) {
  const auto fleet = testing::deployed_fleet(12, 0.5, 5.0, 4);
  allocator::AllocationProblem ap;
  ap.reference = {"ref", fleet.reference_authority_rad_s2, {}};
  for (std::size_t i = 0; i < fleet.satellites.size(); ++i) {
    const auto& s = fleet.satellites[i];
    ap.satellites.push_back({s.id, s.theta_rad, -(0.05 + 0.1 * static_cast<double>(i)) * kDegPerDay,
                             s.authority_rad_s2, {}});
  }
  ap.slots_rad = allocator::equally_spaced_slots(13);
  allocator::AllocationOptions ao;
  ao.reference_time_weight = 100.0;
  const allocator::AllocationResult ar = allocator::allocate(ap, ao, rng);
  ASSERT_EQ(ar.status, allocator::AllocationStatus::kAssigned);
  sc.problem.reference = {"ref", {fleet.reference_authority_rad_s2}, {}};
  for (std::size_t i = 0; i < ap.satellites.size(); ++i) {
    const auto& s = ap.satellites[i];
    sc.problem.satellites.push_back(
        {s.id, s.theta_rad, s.theta_dot_rad_s, ar.assignments[i].target_theta_rad, {s.theta_ddot_rad_s2}, {}, {}});
  }
}

// hold_reference (the controller sets it while part of the fleet is not under control): a fleet that falls behind
// its reference, assigned with the reference's time costed (allocator reference_time_weight), so every pair can
// drift and brake by itself. The fractional plan then never fires the reference, and every pair is still inside its
// box from its phasing time on by the independent Eq. 6 integration of check_plan; without it the time-optimal
// plan does fire the reference (it is faster), which is what the satellites that are not under control pay for.
TEST(PhasingCommandGenerator, HeldReferenceStaysInLowDragAndEveryPairStillArrives) {
  std::mt19937_64 rng(1);
  Scenario sc;
  ASSERT_NO_FATAL_FAILURE(held_reference_fleet(rng, sc));
  const std::size_t horizon = 700;
  CommandGenOptions o = fractional_options(horizon);
  const PhasingPlan free = generate_phasing_plan(sc.problem, o, rng);
  o.hold_reference = true;
  const PhasingPlan held = generate_phasing_plan(sc.problem, o, rng);
  ASSERT_EQ(held.status, PlanStatus::kConverged);
  double free_ref = 0.0, held_ref = 0.0;
  for (std::size_t k = 0; k < held.phasing_steps; ++k) held_ref += held.commands.reference[k];
  for (std::size_t k = 0; k < free.phasing_steps; ++k) free_ref += free.commands.reference[k];
  EXPECT_LT(held_ref, 1e-9);
  EXPECT_GT(free_ref, 1.0);  // duty-days: the time-optimal plan uses the reference
  EXPECT_GE(held.phasing_steps, free.phasing_steps);
  RecordProperty("free_days", std::to_string(free.phasing_steps));
  RecordProperty("held_days", std::to_string(held.phasing_steps));
  sc.allocator_max_s = held.lower_bound_s;  // check_plan compares the bound with itself here
  check_plan(sc, held, horizon);
}

TEST(PhasingCommandGenerator, FractionalPerPairArrivalBringsPairsOffTheCriticalPathInEarly) {
  // The fleet of the held-reference test, planned with fractional duties once with one fleet arrival and once with
  // per-pair arrival: the fleet arrival step is the same, every pair is inside its box from its own phasing time to
  // the horizon (independent Eq. 6 integration, check_plan), no pair arrives later, and pairs that drifted to the
  // fleet's arrival step arrive early (the step-exact property is CoupledReachability.
  // AdvancedArrivalsAreEachPairsOwnCoastThenBrakeTime).
  std::mt19937_64 rng(1);
  Scenario sc;
  ASSERT_NO_FATAL_FAILURE(held_reference_fleet(rng, sc));
  const std::size_t horizon = 700;
  CommandGenOptions o = fractional_options(horizon);
  const PhasingPlan fleet_arrival = generate_phasing_plan(sc.problem, o, rng);
  o.per_pair_arrival = true;
  const PhasingPlan per_pair = generate_phasing_plan(sc.problem, o, rng);
  ASSERT_EQ(fleet_arrival.status, PlanStatus::kConverged);
  ASSERT_EQ(per_pair.status, PlanStatus::kConverged);
  EXPECT_EQ(per_pair.phasing_steps, fleet_arrival.phasing_steps);
  std::size_t earlier = 0;
  for (std::size_t i = 0; i < per_pair.satellites.size(); ++i) {
    EXPECT_LE(per_pair.satellites[i].phasing_time_s, fleet_arrival.satellites[i].phasing_time_s + kDay) << i;
    earlier += per_pair.satellites[i].phasing_time_s + 20.0 * kDay < fleet_arrival.satellites[i].phasing_time_s;
  }
  EXPECT_GE(earlier, 2U);  // measured: 3 of 11 (by 42, 86, 47 days); the others arrive before N* either way
  RecordProperty("pairs_20_days_earlier", std::to_string(earlier));
  sc.allocator_max_s = per_pair.lower_bound_s;  // check_plan compares the bound with itself here
  check_plan(sc, per_pair, horizon);
}

TEST(PhasingCommandGenerator, BenchmarkScenarioFitsA200DayHorizon) {
  // The benchmark case: 88 satellites, 200 days at 1-day steps, line scanner 1 deg behind, authority x 1.5
  // (rho ~ 9e-14 kg/m^3 at 505 km).
  const auto fleet = testing::deployed_fleet(88, 0.5, 5.0, 1, 0.0, 1.5);
  const Scenario sc = make_scenario(fleet, allocator::fixed_spacing_slots(88, -1.0 * kDeg));
  std::mt19937_64 rng(11);
  const PhasingPlan plan = generate_phasing_plan(sc.problem, options(200), rng);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  check_plan(sc, plan, 200);
  EXPECT_LE(plan.fleet_phasing_time_s, 1.02 * plan.coupled_lower_bound_s);
}

TEST(PhasingCommandGenerator, PublishedFlipFlopInitialScheduleWithAnnealingConverges) {
  // Planet's pipeline: superposed flip-flop solutions, then Algorithm 3 (annealing) with the N* search.
  const auto fleet = testing::deployed_fleet(12, 0.5, 5.0, 1);
  const Scenario sc = make_scenario(fleet, allocator::fixed_spacing_slots(12, -5.0 * kDeg));
  CommandGenOptions o = options(300);
  o.initial = InitialSchedule::kFlipFlop;
  o.annealing.k_max = 1000000;
  std::mt19937_64 rng(2);
  const PhasingPlan plan = generate_phasing_plan(sc.problem, o, rng);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  EXPECT_GT(plan.iterations, 0u);
  check_plan(sc, plan, 300);
  EXPECT_LE(plan.fleet_phasing_time_s, 1.3 * sc.allocator_max_s);
}

TEST(PhasingCommandGenerator, TimeVaryingAuthorityAndPreviousPlanWarmStart) {
  // theta_ddot_k grows 30 % over the horizon (all satellites and the reference); then the next day's run starts
  // from the previous plan shifted by one step.
  const auto fleet = testing::deployed_fleet(12, 0.5, 5.0, 4);
  Scenario sc = make_scenario(fleet, allocator::fixed_spacing_slots(12, -5.0 * kDeg));
  const std::size_t horizon = 300;
  auto grow = [&](double a) {
    std::vector<double> v(horizon);
    for (std::size_t k = 0; k < horizon; ++k) {
      v[k] = a * (1.0 + 0.3 * static_cast<double>(k) / static_cast<double>(horizon - 1));
    }
    return v;
  };
  sc.problem.reference.theta_ddot_rad_s2 = grow(sc.problem.reference.theta_ddot_rad_s2[0]);
  for (auto& s : sc.problem.satellites) {
    s.theta_ddot_rad_s2 = grow(s.theta_ddot_rad_s2[0]);
  }
  std::mt19937_64 rng(9);
  const PhasingPlan plan = generate_phasing_plan(sc.problem, options(horizon), rng);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  // Check against an independent integration with the growing authorities.
  for (std::size_t i = 0; i < sc.problem.satellites.size(); ++i) {
    const auto& s = sc.problem.satellites[i];
    double th = s.theta_rad;
    double v = s.theta_dot_rad_s;
    for (std::size_t k = 0; k < horizon; ++k) {
      const double g = s.theta_ddot_rad_s2[k] * plan.commands.satellites[i][k] -
                       sc.problem.reference.theta_ddot_rad_s2[k] * plan.commands.reference[k];
      th += v * kDay + 0.5 * g * kDay * kDay;
      v += g * kDay;
      if (static_cast<double>(k + 1) * kDay >= plan.satellites[i].phasing_time_s) {
        ASSERT_LT(std::abs(th - s.target_theta_rad), 0.1 * kDeg) << i << " " << k;
        ASSERT_LT(std::abs(v), 0.01 * kDegPerDay) << i << " " << k;
      }
    }
  }
  // Next cycle: one day later, from the previous plan shifted by one step.
  PhasingProblem next = sc.problem;
  for (std::size_t i = 0; i < next.satellites.size(); ++i) {
    next.satellites[i].theta_rad = plan.satellites[i].theta_rad[1];
    next.satellites[i].theta_dot_rad_s = plan.satellites[i].theta_dot_rad_s[1];
    next.satellites[i].theta_ddot_rad_s2.erase(next.satellites[i].theta_ddot_rad_s2.begin());
  }
  next.reference.theta_ddot_rad_s2.erase(next.reference.theta_ddot_rad_s2.begin());
  CommandGenOptions o = options(horizon - 1);
  o.initial = InitialSchedule::kPreviousPlan;
  o.previous.reference.assign(plan.commands.reference.begin() + 1, plan.commands.reference.end());
  for (const auto& row : plan.commands.satellites) {
    o.previous.satellites.emplace_back(row.begin() + 1, row.end());
  }
  const PhasingPlan again = generate_phasing_plan(next, o, rng);
  EXPECT_EQ(again.status, PlanStatus::kConverged);
  EXPECT_LE(again.fleet_phasing_time_s, plan.fleet_phasing_time_s);  // a day closer to the goal
}

// Per-pair arrival on a 12-satellite deployment: whatever the annealer reaches (open loop it often ends best effort:
// the per-pair boxes are harder to meet than one common N*), the predicted trajectories are those of the commands,
// by an independent step-by-step integration of Eq. 6. Its benefit is a closed-loop one (flock2p phased only with
// it, docs/HISTORY.md); the mean predicted phasing time with and without is recorded, not asserted.
TEST(PhasingCommandGenerator, PerPairArrivalPredictionsAreThoseOfItsCommands) {
  const auto fleet = testing::deployed_fleet(12, 0.5, 5.0, 4);
  const Scenario sc = make_scenario(fleet, allocator::fixed_spacing_slots(12, -5.0 * kDeg));
  const std::size_t horizon = 450;
  CommandGenOptions o = options(horizon);
  o.annealing.k_max = 300000;
  o.per_pair_arrival = true;
  std::mt19937_64 rng(11);
  const PhasingPlan own = generate_phasing_plan(sc.problem, o, rng);
  const double r = sc.problem.reference.theta_ddot_rad_s2[0];
  double mean_days = 0.0;
  for (std::size_t i = 0; i < sc.problem.satellites.size(); ++i) {
    double th = sc.problem.satellites[i].theta_rad, v = sc.problem.satellites[i].theta_dot_rad_s;
    const double a = sc.problem.satellites[i].theta_ddot_rad_s2[0];
    for (std::size_t k = 0; k < horizon; ++k) {
      const double g = a * own.commands.satellites[i][k] - r * own.commands.reference[k];
      th += v * kDay + 0.5 * g * kDay * kDay;
      v += g * kDay;
      ASSERT_NEAR(own.satellites[i].theta_rad[k + 1], th, 1e-9) << i << " " << k;
    }
    mean_days += std::min(own.satellites[i].phasing_time_s, 450.0 * kDay) / kDay / 12.0;
  }
  EXPECT_GE(own.phasing_steps, static_cast<std::size_t>(std::ceil(own.lower_bound_s / kDay - 1e-9)));
  RecordProperty("mean_predicted_phasing_days", std::to_string(mean_days));
}

TEST(PhasingCommandGenerator, OutputsWindowsAndDecay) {
  const auto fleet = testing::deployed_fleet(6, 0.5, 5.0, 2);
  Scenario sc = make_scenario(fleet, allocator::fixed_spacing_slots(6, -5.0 * kDeg));
  // da/dt: -25 m/day in low drag, -75 m/day in high drag (BC ratio 3:1, Planet "Results").
  for (auto& s : sc.problem.satellites) {
    s.decay = {-25.0 / kDay, -75.0 / kDay};
  }
  std::mt19937_64 rng(1);
  const std::size_t horizon = 250;
  const PhasingPlan plan = generate_phasing_plan(sc.problem, options(horizon), rng);
  ASSERT_EQ(plan.status, PlanStatus::kConverged);
  for (std::size_t i = 0; i < plan.satellites.size(); ++i) {
    const SatellitePlan& sp = plan.satellites[i];
    double from_windows = 0.0;
    for (const auto& w : sp.windows) {
      EXPECT_LT(w.start_s, w.end_s);
      EXPECT_TRUE(w.duty == 1.0 || w.duty == 0.25);
      from_windows += (w.end_s - w.start_s) * w.duty;
    }
    EXPECT_NEAR(sp.decay.high_drag_time_s, from_windows, 1e-6);
    const double t_total = horizon * kDay;
    EXPECT_NEAR(sp.decay.altitude_lost_m,
                25.0 / kDay * (t_total - sp.decay.high_drag_time_s) + 75.0 / kDay * sp.decay.high_drag_time_s, 1e-6);
    EXPECT_NEAR(sp.decay.altitude_lost_to_control_m, 50.0 / kDay * sp.decay.high_drag_time_s, 1e-6);
    EXPECT_EQ(sp.theta_rad.size(), horizon + 1);
  }
  EXPECT_EQ(plan.reference.id, "ref");
}

TEST(PhasingCommandGenerator, ValidationAndDegenerateCases) {
  const auto fleet = testing::deployed_fleet(4, 0.5, 5.0, 2);
  const Scenario sc = make_scenario(fleet, allocator::equally_spaced_slots(4));
  std::mt19937_64 rng(1);
  auto bad = sc.problem;
  bad.satellites[1].id = bad.satellites[0].id;
  EXPECT_THROW(generate_phasing_plan(bad, options(100), rng), InvalidArgument);
  bad = sc.problem;
  bad.satellites[2].theta_ddot_rad_s2 = {0.0};
  EXPECT_THROW(generate_phasing_plan(bad, options(100), rng), InvalidArgument);
  bad = sc.problem;
  bad.satellites[0].target_theta_rad = std::nan("");
  EXPECT_THROW(generate_phasing_plan(bad, options(100), rng), InvalidArgument);
  bad = sc.problem;
  bad.satellites[0].decay = {1.0, 0.0};
  EXPECT_THROW(generate_phasing_plan(bad, options(100), rng), InvalidArgument);
  // Horizon far too short: reported, not thrown.
  CommandGenOptions quick = options(20);
  quick.annealing.k_max = 10000;
  const PhasingPlan shortp = generate_phasing_plan(sc.problem, quick, rng);
  EXPECT_EQ(shortp.status, PlanStatus::kHorizonTooShort);
  // Already in the slots at rest: nothing to do, station keeping only.
  PhasingProblem done = sc.problem;
  for (auto& s : done.satellites) {
    s.theta_rad = s.target_theta_rad;
    s.theta_dot_rad_s = 0.0;
  }
  const PhasingPlan idle = generate_phasing_plan(done, options(50), rng);
  EXPECT_EQ(idle.status, PlanStatus::kConverged);
  EXPECT_EQ(idle.fleet_phasing_time_s, 0.0);
}

}  // namespace
}  // namespace dragfleet::command_gen
