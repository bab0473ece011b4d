// Tests of the allocate() API (Foster et al., Planet, "Slot Allocator"): validation of inputs, exact vs annealing,
// hysteresis, reproducibility. References: the phasing-time matrix recomputed through the flip-flop solver
// (independent call path), brute force for a small fleet, the definitions of the hysteresis rule.
#include "allocator/allocate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <numeric>
#include <string>

#include "allocator/slot_vector.hpp"
#include "astro/core/errors.hpp"
#include "tests/allocator/planet_like_fleet.hpp"

namespace dragfleet::allocator {
namespace {

using testing::kDay;
using testing::kDeg;
using testing::kDegPerDay;
using testing::kDegPerDay2;

AllocationProblem planet_problem(std::size_t fleet_size, std::uint64_t seed) {
  const auto fleet = testing::deployed_fleet(fleet_size, 0.5, 5.0, seed);
  AllocationProblem p;
  p.reference = {"ref", fleet.reference_authority_rad_s2, {}};
  for (const auto& s : fleet.satellites) {
    p.satellites.push_back({s.id, s.theta_rad, s.theta_dot_rad_s, s.authority_rad_s2, {}});
  }
  p.slots_rad = equally_spaced_slots(fleet_size);
  return p;
}

// Expects InvalidArgument whose message contains `field`.
template <class F>
void expect_invalid(F&& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no InvalidArgument for " << field;
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(Allocate, ValidationNamesTheField) {
  std::mt19937_64 rng(1);
  const AllocationOptions opt;
  auto base = planet_problem(6, 1);
  {
    auto p = base;
    p.satellites[3].id = p.satellites[1].id;
    expect_invalid([&] { allocate(p, opt, rng); }, "satellites[3].id");
  }
  {
    auto p = base;
    p.slots_rad.resize(3);
    expect_invalid([&] { allocate(p, opt, rng); }, "slots_rad");
  }
  {
    auto p = base;
    p.satellites[2].theta_rad = std::nan("");
    expect_invalid([&] { allocate(p, opt, rng); }, "satellites[2].theta_rad");
  }
  {
    auto p = base;
    p.slots_rad[1] = std::nan("");
    expect_invalid([&] { allocate(p, opt, rng); }, "slots_rad[1]");
  }
  {
    auto p = base;
    p.satellites[4].theta_ddot_rad_s2 = 0.0;
    expect_invalid([&] { allocate(p, opt, rng); }, "satellites[4].theta_ddot_rad_s2");
  }
  {
    auto p = base;
    p.reference.theta_ddot_rad_s2 = -1e-14;
    expect_invalid([&] { allocate(p, opt, rng); }, "reference.theta_ddot_rad_s2");
  }
  {
    auto p = base;
    p.satellites[0].theta_ddot_profile_rad_s2 = {0.0, 0.0};
    expect_invalid([&] { allocate(p, opt, rng); }, "satellites[0].theta_ddot_profile_rad_s2");
  }
  {
    auto p = base;
    p.satellites[0].id = "ref";
    expect_invalid([&] { allocate(p, opt, rng); }, "satellites[0].id");
  }
  {
    AllocationOptions o;
    o.hysteresis.previous = {{"sat1", 99}};
    expect_invalid([&] { allocate(base, o, rng); }, "hysteresis.previous[0].slot_index");
  }
  {
    AllocationOptions o;
    o.method = AllocationMethod::kSimulatedAnnealing;
    o.annealing.t0 = 0.0;
    expect_invalid([&] { allocate(base, o, rng); }, "annealing.t0");
  }
}

TEST(Allocate, ExactResultIsConsistentAndCertified) {
  std::mt19937_64 rng(2);
  const auto p = planet_problem(12, 7);
  const AllocationResult r = allocate(p, AllocationOptions{}, rng);
  ASSERT_EQ(r.status, AllocationStatus::kAssigned);
  EXPECT_TRUE(r.certified_optimal);
  ASSERT_EQ(r.assignments.size(), p.satellites.size());
  std::vector<std::size_t> used;
  double max_t = 0.0;
  for (std::size_t i = 0; i < r.assignments.size(); ++i) {
    const auto& a = r.assignments[i];
    EXPECT_EQ(a.satellite_id, p.satellites[i].id);
    used.push_back(a.slot_index);
    EXPECT_NEAR(a.target_theta_rad, a.slot_rad + 2.0 * M_PI * a.flip_flop.offset_turns, 1e-12);
    // Independent call path: the flip-flop solver on this pair directly.
    const auto ff = solve_flip_flop_to_slot(p.satellites[i].theta_rad, p.satellites[i].theta_dot_rad_s, a.slot_rad,
                                            AuthorityProfile::constant(p.satellites[i].theta_ddot_rad_s2),
                                            AuthorityProfile::constant(p.reference.theta_ddot_rad_s2));
    EXPECT_DOUBLE_EQ(a.phasing_time_s, ff.total_s);
    max_t = std::max(max_t, a.phasing_time_s);
  }
  std::sort(used.begin(), used.end());
  EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end());
  EXPECT_DOUBLE_EQ(r.max_phasing_time_s, max_t);
  EXPECT_DOUBLE_EQ(r.sorted_phasing_times_s.front(), max_t);
}

TEST(Allocate, ExactEqualsBruteForceOnAPlanetLikeFleetOfEight) {
  // Brute force over the 7! assignments of the 7 non-reference satellites (reference: exhaustive search).
  std::mt19937_64 rng(3);
  const auto p = planet_problem(8, 11);
  const PhasingTimeMatrix m = phasing_time_matrix(p, AllocationOptions{});
  std::vector<std::size_t> perm(7);
  std::iota(perm.begin(), perm.end(), 0);
  std::vector<double> best;
  do {
    std::vector<double> v;
    for (std::size_t i = 0; i < 7; ++i) {
      v.push_back(m.times_s.at(i, perm[i]));
    }
    std::sort(v.begin(), v.end(), std::greater<>());
    if (best.empty() || compare_lexicographic(v, best) < 0) {
      best = v;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  const AllocationResult r = allocate(p, AllocationOptions{}, rng);
  EXPECT_EQ(r.sorted_phasing_times_s, best);
}

TEST(Allocate, AnnealingLogsItsSeedAndReplays) {
  const auto p = planet_problem(30, 5);
  AllocationOptions o;
  o.method = AllocationMethod::kSimulatedAnnealing;
  o.annealing.k_max = 100000;
  std::mt19937_64 rng(99);
  const AllocationResult a = allocate(p, o, rng);
  EXPECT_EQ(a.method, AllocationMethod::kSimulatedAnnealing);
  EXPECT_FALSE(a.certified_optimal);
  EXPECT_GT(a.sa_iterations, 0u);
  std::mt19937_64 rng2(99);
  const AllocationResult b = allocate(p, o, rng2);
  EXPECT_EQ(a.seed, b.seed);
  for (std::size_t i = 0; i < a.assignments.size(); ++i) {
    EXPECT_EQ(a.assignments[i].slot_index, b.assignments[i].slot_index);
  }
  std::mt19937_64 rng3(1);
  const AllocationResult exact = allocate(p, AllocationOptions{}, rng3);
  EXPECT_LE(compare_lexicographic(exact.sorted_phasing_times_s, a.sorted_phasing_times_s), 0);
}

TEST(Allocate, HysteresisKeepsAGoodEnoughPreviousAssignment) {
  std::mt19937_64 rng(4);
  const auto p = planet_problem(12, 9);
  const AllocationResult opt = allocate(p, AllocationOptions{}, rng);
  // Previous = the optimum with two satellites swapped: slightly worse (or equal).
  AllocationOptions o;
  for (const auto& a : opt.assignments) {
    o.hysteresis.previous.push_back({a.satellite_id, a.slot_index});
  }
  std::swap(o.hysteresis.previous[0].slot_index, o.hysteresis.previous[1].slot_index);
  const PhasingTimeMatrix m = phasing_time_matrix(p, o);
  std::vector<std::size_t> prev_cols;
  for (const auto& q : o.hysteresis.previous) {
    prev_cols.push_back(q.slot_index);
  }
  const double prev_max = sorted_assignment_costs(m.times_s, prev_cols).front();
  const double improvement = prev_max - opt.max_phasing_time_s;
  // Threshold above the improvement: keep the previous assignment.
  o.hysteresis.min_relative_improvement = 0.0;
  o.hysteresis.min_absolute_improvement_s = improvement + 0.5 * kDay;
  const AllocationResult kept = allocate(p, o, rng);
  EXPECT_EQ(kept.status, AllocationStatus::kKeptPrevious);
  EXPECT_TRUE(kept.previous_complete);
  EXPECT_DOUBLE_EQ(kept.previous_max_phasing_time_s, prev_max);
  EXPECT_EQ(kept.assignments[0].slot_index, o.hysteresis.previous[0].slot_index);
  // A previous assignment far worse than the optimum is replaced (threshold 5 %).
  AllocationOptions bad;
  for (std::size_t i = 0; i < opt.assignments.size(); ++i) {
    bad.hysteresis.previous.push_back({opt.assignments[i].satellite_id, (opt.assignments[i].slot_index + 5) % 11});
  }
  const AllocationResult replaced = allocate(p, bad, rng);
  if (replaced.previous_max_phasing_time_s > 1.05 * opt.max_phasing_time_s) {
    EXPECT_EQ(replaced.status, AllocationStatus::kAssigned);
    EXPECT_DOUBLE_EQ(replaced.max_phasing_time_s, opt.max_phasing_time_s);
  }
  // An incomplete previous assignment (a satellite joined the fleet) is ignored.
  AllocationOptions partial;
  partial.hysteresis.previous = {{opt.assignments[0].satellite_id, opt.assignments[0].slot_index}};
  const AllocationResult fresh = allocate(p, partial, rng);
  EXPECT_FALSE(fresh.previous_complete);
  EXPECT_EQ(fresh.status, AllocationStatus::kAssigned);
}

TEST(Allocate, DegenerateAtTargetAndProfiles) {
  std::mt19937_64 rng(5);
  AllocationProblem p;
  p.reference = {"ref", 6e-3 * kDegPerDay2, {}};
  // Satellite A already sits in slot 0 at rest; B must move.
  p.satellites = {{"A", 90.0 * kDeg, 0.0, 7e-3 * kDegPerDay2, {}}, {"B", 10.0 * kDeg, -0.2 * kDegPerDay, 7e-3 * kDegPerDay2, {}}};
  p.slots_rad = {90.0 * kDeg, 180.0 * kDeg, 270.0 * kDeg};
  const AllocationResult r = allocate(p, AllocationOptions{}, rng);
  EXPECT_EQ(r.assignments[0].slot_index, 0u);
  EXPECT_EQ(r.assignments[0].flip_flop.status, FlipFlopStatus::kAtTarget);
  EXPECT_EQ(r.assignments[0].phasing_time_s, 0.0);
  // Step-wise profiles (theta_ddot_k) take the line search and give the same times for a flat profile.
  AllocationProblem q = p;
  q.profile_step_s = kDay;
  q.reference.theta_ddot_profile_rad_s2.assign(400, p.reference.theta_ddot_rad_s2);
  for (auto& s : q.satellites) {
    s.theta_ddot_profile_rad_s2.assign(400, s.theta_ddot_rad_s2);
  }
  const AllocationResult rq = allocate(q, AllocationOptions{}, rng);
  EXPECT_NEAR(rq.max_phasing_time_s, r.max_phasing_time_s, 1e-6 * r.max_phasing_time_s);
}

// A fleet that falls behind its reference (every rate < 0, as when the reference is the fastest satellite of a
// deployment spread): with a large reference_time_weight no assigned manoeuvre fires the reference, every reported
// time is the manoeuvre's own (recomputed here through the solvers), and the weight 0 default is Planet's matrix.
TEST(Allocate, ReferenceTimeWeightKeepsTheReferenceInLowDrag) {
  AllocationProblem p = planet_problem(12, 4);
  for (std::size_t i = 0; i < p.satellites.size(); ++i) {
    p.satellites[i].theta_dot_rad_s = -(0.05 + 0.3 * static_cast<double>(i)) * kDegPerDay;
  }
  std::mt19937_64 rng(1);
  const AllocationResult planet = allocate(p, AllocationOptions{}, rng);
  AllocationOptions o;
  o.reference_time_weight = 100.0;
  const AllocationResult fleet = allocate(p, o, rng);
  ASSERT_EQ(fleet.status, AllocationStatus::kAssigned);
  double planet_reference_s = 0.0;
  for (const auto& a : planet.assignments) {
    planet_reference_s += a.flip_flop.order == FlipFlopOrder::kReferenceFirst ? a.flip_flop.t_first_s
                                                                                : a.flip_flop.t_second_s;
  }
  EXPECT_GT(planet_reference_s, 10.0 * kDay);  // Planet's pairwise optimum does use the reference
  for (std::size_t i = 0; i < fleet.assignments.size(); ++i) {
    const auto& a = fleet.assignments[i];
    const auto& s = p.satellites[i];
    const AuthorityProfile own = AuthorityProfile::constant(s.theta_ddot_rad_s2);
    if (a.flip_flop.order == FlipFlopOrder::kCoastFirst) {
      const FlipFlopSolution check = solve_coast_then_brake_to_slot(s.theta_rad, s.theta_dot_rad_s, a.slot_rad, own);
      EXPECT_NEAR(a.phasing_time_s, check.total_s, 1e-9 * check.total_s) << a.satellite_id;
    } else {
      EXPECT_EQ(a.flip_flop.order == FlipFlopOrder::kReferenceFirst ? a.flip_flop.t_first_s : a.flip_flop.t_second_s,
                0.0)
          << a.satellite_id;
    }
    EXPECT_NEAR(a.target_theta_rad, a.slot_rad + 2.0 * M_PI * a.flip_flop.offset_turns, 1e-12);
  }
  expect_invalid(
      [&] {
        AllocationOptions bad;
        bad.reference_time_weight = -1.0;
        (void)allocate(p, bad, rng);
      },
      "reference_time_weight");
}

}  // namespace
}  // namespace dragfleet::allocator
