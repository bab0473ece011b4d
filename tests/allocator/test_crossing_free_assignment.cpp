// Tests of the crossing-free slot assignment (allocator/crossing_free_assignment.hpp, issue 24). References: brute
// force over every order-preserving injection (the dynamic programme), the flip-flop kinematics of the assigned
// pairs sampled every 6 hours (flip_flop_state_at, an independent evaluation of the motion: no pair passes another
// nor the reference, which the unconstrained optimum does on the same fleet), and each candidate reference solved
// on its own (the reference search).
#include "allocator/crossing_free_assignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <cstdio>
#include <random>

#include "allocator/allocate.hpp"
#include "allocator/slot_vector.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "tests/allocator/planet_like_fleet.hpp"

namespace dragfleet::allocator {
namespace {

using testing::kDay;
using testing::kDeg;
using testing::kDegPerDay;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = astro::constants::kTwoPi;

// Every order-preserving injection: rows in row_order into an increasing subsequence of col_order.
void brute_force(const CostMatrix& m, const std::vector<std::size_t>& rows, const std::vector<std::size_t>& cols,
                 std::size_t r, std::size_t c0, double max_so_far, double sum_so_far, double& best_max,
                 double& best_sum) {
  if (r == rows.size()) {
    if (max_so_far < best_max || (max_so_far == best_max && sum_so_far < best_sum)) {
      best_max = max_so_far;
      best_sum = sum_so_far;
    }
    return;
  }
  for (std::size_t c = c0; c < cols.size(); ++c) {
    const double x = m.at(rows[r], cols[c]);
    if (!std::isfinite(x)) continue;
    brute_force(m, rows, cols, r + 1, c + 1, std::max(max_so_far, x), sum_so_far + x, best_max, best_sum);
  }
}

TEST(OrderPreservingBottleneck, EqualsBruteForceOverEveryOrderPreservingInjection) {
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t rows = 1 + trial % 5;
    const std::size_t cols = rows + (trial / 5) % 3;
    CostMatrix m{rows, cols, {}};
    for (std::size_t k = 0; k < rows * cols; ++k) m.values.push_back(trial % 7 == 0 && k % 4 == 1 ? kInf : std::round(u(rng)));
    std::vector<std::size_t> ro(rows), co(cols);
    std::iota(ro.begin(), ro.end(), std::size_t{0});
    std::iota(co.begin(), co.end(), std::size_t{0});
    std::shuffle(ro.begin(), ro.end(), rng);
    std::shuffle(co.begin(), co.end(), rng);
    double best_max = kInf, best_sum = kInf;
    brute_force(m, ro, co, 0, 0, 0.0, 0.0, best_max, best_sum);
    const AssignmentSolution s = solve_order_preserving_bottleneck(m, ro, co);
    ASSERT_EQ(s.feasible, std::isfinite(best_max)) << trial;
    if (!s.feasible) continue;
    double sum = 0.0;
    for (double x : s.sorted_costs) sum += x;
    EXPECT_EQ(s.max_cost(), best_max) << trial;
    EXPECT_EQ(sum, best_sum) << trial;
    // The solution is order preserving: column positions increase along row_order.
    std::vector<std::size_t> pos(cols);
    for (std::size_t k = 0; k < cols; ++k) pos[co[k]] = k;
    for (std::size_t k = 1; k < rows; ++k) EXPECT_LT(pos[s.col_of_row[ro[k - 1]]], pos[s.col_of_row[ro[k]]]) << trial;
  }
}

TEST(OrderPreservingBottleneck, RefusesAnOrderThatIsNotAPermutation) {
  const CostMatrix m{2, 2, {1, 2, 3, 4}};
  EXPECT_THROW(solve_order_preserving_bottleneck(m, {0, 0}, {0, 1}), InvalidArgument);
  EXPECT_THROW(solve_order_preserving_bottleneck(m, {0, 1}, {0, 1, 2}), InvalidArgument);
}

TEST(CrossingFreeTarget, AheadReachedForwardBehindBackwardContinuousWithTheWrappedAngle) {
  // A satellite 1 deg behind the reference, reported wrapped at 359 deg.
  const PairStart behind{kTwoPi - 1.0 * kDeg, 0.0};
  EXPECT_NEAR(crossing_free_target(behind, false, 90.0 * kDeg), kTwoPi - 1.0 * kDeg - 269.0 * kDeg, 1e-12);
  EXPECT_NEAR(crossing_free_target(behind, true, 90.0 * kDeg), kTwoPi - 1.0 * kDeg + 91.0 * kDeg, 1e-12);
  const PairStart ahead{2.0 * kDeg, 0.0};
  EXPECT_NEAR(crossing_free_target(ahead, true, 300.0 * kDeg), 300.0 * kDeg, 1e-12);
  EXPECT_NEAR(crossing_free_target(ahead, false, 300.0 * kDeg), -60.0 * kDeg, 1e-12);
  // The side: near the reference a given one wins over the key's sign; 0 leaves it to the key.
  EXPECT_EQ(ahead_of_reference({-0.1, 0.2, -0.3, 0.0}, {1, -1, 0, 0}), (std::vector<bool>{true, false, false, true}));
  EXPECT_EQ(ahead_of_reference({-0.1, 0.2}, {}), (std::vector<bool>{false, true}));
  // On the far half of the orbit the key's sign decides (a satellite past 180 deg ahead is behind the other way).
  EXPECT_EQ(ahead_of_reference({2.0, -2.0}, {-1, 1}), (std::vector<bool>{true, false}));
  EXPECT_THROW(ahead_of_reference({-0.1, 0.2}, {1}), InvalidArgument);
}

// A satellite that drifts with the reference has a key in the noise about zero: with its side given (the
// campaign's first assignment) its target stays on that side whatever the key's sign, and the others keep theirs.
TEST(CrossingFreeAssignment, AGivenSideHoldsASatelliteWhoseKeyCrossesZero) {
  AllocationProblem p;
  p.reference = {"ref", 2e-14, {}};
  p.slots_rad = fixed_spacing_slots(4, 5.0 * kDeg);  // 5, 10, 15 deg
  p.satellites = {{"slow", kTwoPi - 1e-5, -1e-3 * kDegPerDay, 2e-14, {}, 0},
                  {"mid", 0.02 * kDeg, 0.05 * kDegPerDay, 2e-14, {}, 0},
                  {"fast", 0.05 * kDeg, 0.1 * kDegPerDay, 2e-14, {}, 0}};
  AllocationOptions o;
  o.crossing_free = true;
  std::mt19937_64 rng(1);
  const AllocationResult free_side = allocate(p, o, rng);
  // By its key "slow" is behind: it takes the far slot 15 deg round the back (-345 deg), the others 5 and 10.
  EXPECT_NEAR(free_side.assignments[0].target_theta_rad - kTwoPi, -345.0 * kDeg, 1e-3 * kDeg);
  p.satellites[0].crossing_free_side = +1;
  const AllocationResult held = allocate(p, o, rng);
  EXPECT_NEAR(held.assignments[0].target_theta_rad - kTwoPi, 5.0 * kDeg, 1e-3 * kDeg);
  EXPECT_NEAR(held.assignments[1].target_theta_rad, 10.0 * kDeg, 1e-9);
  EXPECT_NEAR(held.assignments[2].target_theta_rad, 15.0 * kDeg, 1e-9);
}

struct Trajectory {
  std::vector<double> x;  // unwrapped angle ahead of the reference at each sample [rad]
};

// The flip-flop motion of every assigned pair (independent evaluation: flip_flop_state_at), every 6 hours.
std::vector<Trajectory> assigned_motion(const AllocationProblem& p, const AllocationResult& r, double span_s) {
  std::vector<Trajectory> out;
  const AuthorityProfile ref = AuthorityProfile::constant(p.reference.theta_ddot_rad_s2);
  for (std::size_t i = 0; i < p.satellites.size(); ++i) {
    const auto& s = p.satellites[i];
    const double x0 = std::remainder(s.theta_rad, kTwoPi);
    const FlipFlopProblem fp{x0, s.theta_dot_rad_s, x0 + (r.assignments[i].target_theta_rad - s.theta_rad), 0.0};
    const FlipFlopSolution sol = solve_flip_flop(fp, AuthorityProfile::constant(s.theta_ddot_rad_s2), ref);
    EXPECT_EQ(sol.status, FlipFlopStatus::kSolved);

    Trajectory t;
    for (double time = 0.0; time <= span_s; time += 6 * 3600.0) {
      t.x.push_back(flip_flop_state_at(fp, sol, AuthorityProfile::constant(s.theta_ddot_rad_s2), ref, time).theta_rad);
    }
    out.push_back(std::move(t));
  }
  return out;
}

// Pairs (the reference at x = 0 included) whose angular order changes after they were first 0.01 deg apart
// (~1.2 km at 505 km), counted on the circle: the difference is unwrapped from its first sample.
int crossings(const std::vector<Trajectory>& m) {
  std::vector<Trajectory> all = m;
  all.push_back({std::vector<double>(m.front().x.size(), 0.0)});
  int n = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      int sign = 0;
      for (std::size_t k = 0; k < all[i].x.size(); ++k) {
        const double d = all[i].x[k] - all[j].x[k];
        if (std::abs(d) < 0.01 * kDeg) continue;
        const int s = d > 0 ? 1 : -1;
        if (sign != 0 && s != sign) {
          ++n;
          break;
        }
        sign = s;
      }
    }
  }
  return n;
}

// Flock 2p's deployment (planet_like_fleet.hpp: 0.5 m/s of spread) from one point half a day ago: each satellite
// where its drift rate took it (theta = theta_dot x 0.5 day, wrapped).
AllocationProblem cluster_problem(std::size_t n, std::uint64_t seed, double reference_quantile) {
  const auto fleet = testing::deployed_fleet(n, 0.5, 0.5, seed, reference_quantile);
  AllocationProblem p;
  p.reference = {"ref", fleet.reference_authority_rad_s2, {}};
  for (const auto& s : fleet.satellites) {
    const double theta = std::fmod(s.theta_dot_rad_s * 0.5 * kDay + kTwoPi, kTwoPi);
    p.satellites.push_back({s.id, theta, s.theta_dot_rad_s, s.authority_rad_s2, {}});
  }
  p.slots_rad = flock_2p_slots(n, 3.6 * kDeg);
  return p;
}

TEST(CrossingFreeAssignment, TargetsKeepTheFleetsOrderAndMostFlipFlopCrossingsGo) {
  int unconstrained_crossings = 0, constrained_crossings = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    for (double q : {0.0, 0.5}) {
      const AllocationProblem p = cluster_problem(12, seed, q);
      std::mt19937_64 rng(seed);
      AllocationOptions o;
      o.crossing_free = true;
      const AllocationResult r = allocate(p, o, rng);
      ASSERT_EQ(r.status, AllocationStatus::kAssigned);
      EXPECT_FALSE(r.certified_optimal);
      const AllocationResult exact = allocate(p, AllocationOptions{}, rng);
      // Optimal over a subset: never faster than the unconstrained optimum.
      EXPECT_GE(r.max_phasing_time_s, exact.max_phasing_time_s * (1 - 1e-12));
      const double span = 1.05 * std::max(r.max_phasing_time_s, exact.max_phasing_time_s);
      constrained_crossings += crossings(assigned_motion(p, r, span));
      unconstrained_crossings += crossings(assigned_motion(p, exact, span));
      // Every target on the side of its key, less than a turn away, and the targets in the keys' order.
      std::vector<PairStart> starts;
      for (const auto& s : p.satellites) starts.push_back({s.theta_rad, s.theta_dot_rad_s});
      const auto keys = along_track_keys(starts, o.crossing_free_lookahead_s);
      const auto ahead = ahead_of_reference(keys, {});
      auto target_x = [&](std::size_t i) {
        return std::remainder(starts[i].theta_rad, kTwoPi) + r.assignments[i].target_theta_rad - starts[i].theta_rad;
      };
      for (std::size_t i = 0; i < keys.size(); ++i) {
        EXPECT_EQ(target_x(i) > 0, static_cast<bool>(ahead[i])) << i;
        EXPECT_LT(std::abs(target_x(i)), kTwoPi);
        for (std::size_t j = 0; j < keys.size(); ++j) {
          if (keys[i] < keys[j]) {
            EXPECT_LT(target_x(i), target_x(j)) << i << " " << j;
          }
        }
      }
    }
  }
  // Ordered targets remove most crossings; what is left are overtakes on the way, where a satellite with a weaker
  // brake must start braking before a neighbour bound for a nearer slot (the flip-flops are per pair): the
  // switching-feedback law's keep_order guard handles those (command_gen/test_switching_feedback.cpp).
  EXPECT_LT(4 * constrained_crossings, unconstrained_crossings);
  std::printf("open-loop flip-flop crossings over 16 fleets: %d crossing-free, %d unconstrained\n", constrained_crossings,
              unconstrained_crossings);
}

TEST(CrossingFreeAssignment, TheChosenReferenceIsTheCheapestCandidate) {
  const AllocationProblem p = cluster_problem(8, 3, 0.5);
  std::vector<FleetMember> fleet{{"ref", 0.0, 0.0, AuthorityProfile::constant(p.reference.theta_ddot_rad_s2)}};
  for (const auto& s : p.satellites) {
    fleet.push_back({s.id, s.theta_rad, s.theta_dot_rad_s, AuthorityProfile::constant(s.theta_ddot_rad_s2)});
  }
  const auto best = best_crossing_free_reference(fleet, p.slots_rad, kDay);
  ASSERT_TRUE(best.has_value());
  // Each candidate solved on its own through allocate().
  double best_max = kInf;
  std::string best_id;
  for (const auto& r : fleet) {
    AllocationProblem q;
    q.slots_rad = p.slots_rad;
    q.reference = {r.id, r.authority.held_value(), {}};
    for (const auto& s : fleet) {
      if (s.id == r.id) continue;
      double th = std::fmod(s.theta_rad - r.theta_rad, kTwoPi);
      if (th < 0) th += kTwoPi;
      q.satellites.push_back({s.id, th, s.theta_dot_rad_s - r.theta_dot_rad_s, s.authority.held_value(), {}});
    }
    AllocationOptions o;
    o.crossing_free = true;
    std::mt19937_64 rng(1);
    const AllocationResult a = allocate(q, o, rng);
    if (a.status == AllocationStatus::kAssigned && a.max_phasing_time_s < best_max) {
      best_max = a.max_phasing_time_s;
      best_id = r.id;
    }
  }
  EXPECT_EQ(*best, best_id);
}

// A reference whose neighbour drifts with it within the OD noise leaves that neighbour's side to chance: the search
// prefers a reference with none (definition: |key| < 2 sigma x lookahead), whatever the cost, and among equals the
// cheapest; with no sigma it is the cheapest (above).
TEST(CrossingFreeAssignment, TheReferencePrefersNoNeighbourWithinTheNoiseOfItsRate) {
  const AllocationProblem p = cluster_problem(8, 3, 0.5);
  std::vector<FleetMember> fleet{{"ref", 0.0, 0.0, AuthorityProfile::constant(p.reference.theta_ddot_rad_s2)}};
  for (const auto& s : p.satellites) {
    fleet.push_back({s.id, s.theta_rad, s.theta_dot_rad_s, AuthorityProfile::constant(s.theta_ddot_rad_s2)});
  }
  const std::string cheapest = *best_crossing_free_reference(fleet, p.slots_rad, kDay);
  // Give every member a rate sigma and put a twin of the cheapest one 0.01 deg/day away from it.
  const double sigma = 0.02 * kDegPerDay;
  for (auto& m : fleet) m.theta_dot_sigma_rad_s = sigma;
  const auto twin_of = std::find_if(fleet.begin(), fleet.end(), [&](const FleetMember& m) { return m.id == cheapest; });
  FleetMember twin = *twin_of;
  twin.id = "twin";
  twin.theta_dot_rad_s += 0.01 * kDegPerDay;
  fleet.push_back(twin);
  std::vector<double> slots = cluster_problem(9, 3, 0.5).slots_rad;
  const std::string chosen = *best_crossing_free_reference(fleet, slots, kDay);
  EXPECT_NE(chosen, cheapest);
  EXPECT_NE(chosen, "twin");
  // The chosen one has no member within 2 sigma of its rate.
  const auto ref = std::find_if(fleet.begin(), fleet.end(), [&](const FleetMember& m) { return m.id == chosen; });
  for (const auto& m : fleet) {
    if (m.id == chosen) continue;
    const double x = std::remainder(m.theta_rad - ref->theta_rad, kTwoPi);
    EXPECT_GE(std::abs(x + (m.theta_dot_rad_s - ref->theta_dot_rad_s) * kDay), 2.0 * std::sqrt(2.0) * sigma * kDay) << m.id;
  }
}

}  // namespace
}  // namespace dragfleet::allocator
