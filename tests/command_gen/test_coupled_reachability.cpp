// Tests of the coupled reachability analysis (command_gen/coupled_reachability.hpp, derived from the linearity of
// Foster et al. (Planet) Eq. 6). References: exhaustive search over every binary schedule of tiny fleets
// (independent code path), the two-satellite flip-flop (Appendix B closed form), and the definition of the
// relaxed reachable set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "allocator/authority_profile.hpp"
#include "allocator/flip_flop.hpp"
#include "command_gen/command_annealer.hpp"
#include "command_gen/coupled_reachability.hpp"
#include "tests/allocator/planet_like_fleet.hpp"

namespace dragfleet::command_gen {
namespace {

using testing::kDay;
using testing::kDeg;
using testing::kDegPerDay;
using testing::kDegPerDay2;

// Exhaustive: smallest N <= n_max at which some binary schedule of (reference + 2 satellites) puts both pairs
// inside (tol_theta, tol_rate), by direct simulation of Eq. 6 (exact zero-order hold) for every schedule.
std::size_t brute_force_min_steps(const std::vector<double>& a, double r, const std::vector<PairState>& x0,
                                  const std::vector<double>& targets, double dt, std::size_t n_max, double tol_theta,
                                  double tol_rate) {
  for (std::size_t n = 1; n <= n_max; ++n) {
    const std::uint32_t rows = 3;
    const std::uint64_t count = std::uint64_t{1} << (rows * n);
    for (std::uint64_t bits = 0; bits < count; ++bits) {
      bool ok = true;
      for (std::size_t i = 0; i < 2 && ok; ++i) {
        double th = x0[i].theta_rad;
        double v = x0[i].theta_dot_rad_s;
        for (std::size_t k = 0; k < n; ++k) {
          const bool ref_high = (bits >> k) & 1U;
          const bool sat_high = (bits >> ((1 + i) * n + k)) & 1U;
          const double g = (sat_high ? a[i] : 0.0) - (ref_high ? r : 0.0);
          th += v * dt + 0.5 * g * dt * dt;
          v += g * dt;
        }
        ok = std::abs(th - targets[i]) <= tol_theta && std::abs(v) <= tol_rate;
      }
      if (ok) {
        return n;
      }
    }
  }
  return n_max + 1;
}

TEST(CoupledReachability, RelaxedBoundNeverExceedsTheBinaryOptimumOfTinyFleets) {
  // Two pairs, coarse 10-day steps, up to 6 steps (2^18 schedules): the relaxed coupled bound is a lower bound
  // of the exhaustive binary optimum.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> ang(-6.0, 6.0), rate(-0.3, 0.3), auth(5e-3, 9e-3);
  const double dt = 10.0 * kDay;
  int compared = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const std::vector<double> a{auth(rng) * kDegPerDay2, auth(rng) * kDegPerDay2};
    const double r = auth(rng) * kDegPerDay2;
    const std::vector<PairState> x0{{0.0, rate(rng) * kDegPerDay}, {0.0, rate(rng) * kDegPerDay}};
    const std::vector<double> targets{ang(rng) * kDeg, ang(rng) * kDeg};
    const double tol_theta = 0.3 * kDeg;
    const double tol_rate = 0.04 * kDegPerDay;
    const std::size_t n_max = 6;
    const std::size_t brute = brute_force_min_steps(a, r, x0, targets, dt, n_max, tol_theta, tol_rate);
    if (brute > n_max) {
      continue;
    }
    const CoupledDynamics dyn(dt, n_max, {std::vector<double>(n_max, a[0]), std::vector<double>(n_max, a[1])},
                              std::vector<double>(n_max, r));
    // The relaxed problem with the same tolerances is feasible at the binary optimum (the binary schedules are a
    // subset of the relaxed ones), so the relaxed minimum is a lower bound.
    EXPECT_TRUE(find_common_contribution(dyn, brute, x0, targets, tol_theta, tol_rate).feasible) << trial;
    ++compared;
  }
  EXPECT_GE(compared, 10);
}

TEST(CoupledReachability, SinglePairBoundIsTheFlipFlopTime) {
  // With one satellite there is no coupling: the relaxed bound is the two-satellite optimum (Appendix B) rounded
  // up to whole steps (relaxed duty in a step reproduces any sub-step switching).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ang(-120.0, 120.0), rate(-1.0, 1.0), auth(4e-3, 9e-3);
  for (int trial = 0; trial < 50; ++trial) {
    const double a = auth(rng) * kDegPerDay2;
    const double r = auth(rng) * kDegPerDay2;
    const PairState x0{0.0, rate(rng) * kDegPerDay};
    const double target = ang(rng) * kDeg;
    const auto ff = allocator::solve_flip_flop_closed_form({0.0, x0.theta_dot_rad_s, target, 0.0}, a, r);
    const std::size_t n_max = 800;
    const CoupledDynamics dyn(kDay, n_max, {std::vector<double>(n_max, a)}, std::vector<double>(n_max, r));
    const std::size_t bound = coupled_lower_bound_steps(dyn, {x0}, {target}, 1, n_max);
    const double t_ff_days = ff.total_s / kDay;
    EXPECT_GE(static_cast<double>(bound), t_ff_days - 1e-6) << trial;
    EXPECT_LE(static_cast<double>(bound), std::ceil(t_ff_days) + 1.0) << trial;
  }
}

// A Flock 2p-like fleet with slots all around the orbit: per-step authorities over n_max steps, states, and each
// pair's flip-flop target (slot + the 2 pi offset of its optimum) and time.
struct AllAroundFleet {
  std::vector<std::vector<double>> authority;
  std::vector<PairState> x0;
  std::vector<double> targets;
  double t_max_s = 0.0;
  double reference_authority = 0.0;
};
AllAroundFleet all_around_fleet(std::uint64_t seed, std::size_t n_max) {
  const auto fleet = testing::deployed_fleet(12, 0.5, 5.0, seed);
  AllAroundFleet f;
  f.reference_authority = fleet.reference_authority_rad_s2;
  for (std::size_t i = 0; i < fleet.satellites.size(); ++i) {
    const auto& s = fleet.satellites[i];
    f.authority.emplace_back(n_max, s.authority_rad_s2);
    f.x0.push_back({s.theta_rad, s.theta_dot_rad_s});
    const double slot = 2.0 * M_PI * static_cast<double>(i + 1) / 12.0;
    const auto ff = allocator::solve_flip_flop_to_slot(s.theta_rad, s.theta_dot_rad_s, slot,
                                                       allocator::AuthorityProfile::constant(s.authority_rad_s2),
                                                       allocator::AuthorityProfile::constant(f.reference_authority));
    f.targets.push_back(ff.theta_target_rad);
    f.t_max_s = std::max(f.t_max_s, ff.total_s);
  }
  return f;
}

TEST(CoupledReachability, CoupledBoundDominatesTheFlipFlopBound) {
  // A Flock 2p-like deployment (all satellites drift back from the reference, slots all around the orbit): the
  // pairs need the reference's high drag at different times, so the coupled bound exceeds max_i T_i.
  const std::size_t n_max = 700;
  const AllAroundFleet f = all_around_fleet(1, n_max);
  const auto& x0 = f.x0;
  const auto& targets = f.targets;
  const double t_max = f.t_max_s;
  const CoupledDynamics dyn(kDay, n_max, f.authority, std::vector<double>(n_max, f.reference_authority));
  const std::size_t bound = coupled_lower_bound_steps(dyn, x0, targets, 1, n_max);
  EXPECT_GE(static_cast<double>(bound) * kDay, t_max);
  EXPECT_FALSE(find_common_contribution(dyn, bound - 1, x0, targets, 1e-12, 1e-18).feasible);
  EXPECT_TRUE(find_common_contribution(dyn, bound, x0, targets, 1e-12, 1e-18).feasible);
}

TEST(CoupledReachability, FitRowHitsReachableTargets) {
  // Targets drawn inside the reachable set of a row (a random binary row's own contribution, shifted by less
  // than half a step): fit_row lands inside the tolerance box.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t n = 200;
  std::vector<double> auth(n);
  for (std::size_t k = 0; k < n; ++k) {
    auth[k] = (6e-3 + 2e-3 * std::sin(0.05 * static_cast<double>(k))) * kDegPerDay2;
  }
  const CoupledDynamics dyn(kDay, n, {auth}, auth);
  const double tol_theta = 0.07 * kDeg;
  const double tol_rate = 0.007 * kDegPerDay;
  for (int trial = 0; trial < 40; ++trial) {
    double x = 0.0;
    double v = 0.0;
    const double density = unit(rng);
    for (std::size_t k = 0; k < n; ++k) {
      if (unit(rng) < density) {
        x += auth[k] * dyn.position_gain(k, n);
        v += auth[k] * dyn.rate_gain();
      }
    }
    x += (unit(rng) - 0.5) * 0.01 * kDeg;
    const auto row = fit_row(dyn, auth, n, x, v, tol_theta, tol_rate);
    double gx = 0.0;
    double gv = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (row[k] != 0) {
        gx += auth[k] * dyn.position_gain(k, n);
        gv += auth[k] * dyn.rate_gain();
      }
    }
    EXPECT_LE(std::abs(gx - x), tol_theta) << trial;
    EXPECT_LE(std::abs(gv - v), tol_rate) << trial;
  }
}

TEST(CoupledReachability, DutyWindowRealisesEveryPointOfTheRelaxedSetExactly) {
  // Reference: the definition of the relaxed reachable set. A point (x, v) is drawn inside it as a convex mix of
  // the extreme rows (fill from the start / from the end with rate sum v); duty_window must return ONE block
  // (duties 0 outside, 1 inside, fractional only at its two ends) whose contribution is (x, v) to rounding.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t n = 90;
  std::vector<double> auth(n);
  for (std::size_t k = 0; k < n; ++k) auth[k] = (0.2 + 0.05 * std::sin(0.1 * static_cast<double>(k))) * kDegPerDay2;
  const CoupledDynamics dyn(kDay, n, {auth}, auth);
  double v_max = 0.0;
  for (double a : auth) v_max += a * kDay;
  auto contribution = [&](const std::vector<double>& d) {
    double x = 0.0, v = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      x += d[k] * auth[k] * dyn.position_gain(k, n);
      v += d[k] * auth[k] * dyn.rate_gain();
    }
    return std::pair<double, double>{x, v};
  };
  for (int trial = 0; trial < 50; ++trial) {
    const double v = unit(rng) * v_max;
    // Extreme rows with rate sum v: earliest and latest fill, built step by step here (independent of the code).
    std::vector<double> early(n, 0.0), late(n, 0.0);
    double left = v;
    for (std::size_t k = 0; k < n && left > 0.0; ++k) {
      early[k] = std::min(1.0, left / (auth[k] * kDay));
      left -= early[k] * auth[k] * kDay;
    }
    left = v;
    for (std::size_t k = n; k-- > 0 && left > 0.0;) {
      late[k] = std::min(1.0, left / (auth[k] * kDay));
      left -= late[k] * auth[k] * kDay;
    }
    const double w = unit(rng);
    const double x = w * contribution(early).first + (1.0 - w) * contribution(late).first;
    const auto d = duty_window(dyn, auth, n, x, v);
    const auto [gx, gv] = contribution(d);
    EXPECT_NEAR(gx, x, 1e-9 * kDeg) << trial;
    EXPECT_NEAR(gv, v, 1e-9 * kDegPerDay) << trial;
    // One block: the duties rise once, stay at 1, fall once.
    int changes = 0;
    for (std::size_t k = 1; k < n; ++k) {
      if ((d[k] > 0.0) != (d[k - 1] > 0.0)) ++changes;
      if (k >= 2 && d[k - 1] > 0.0 && d[k - 1] < 1.0 - 1e-12) {
        EXPECT_TRUE(d[k - 2] == 0.0 || d[k] == 0.0) << "fractional duty inside the block, trial " << trial;
      }
    }
    EXPECT_LE(changes, 2) << trial;
  }
}

// Independent step-by-step pass through Eq. 6 (zero-order hold) of one pair under fractional rows, written here:
// states at steps 0..n (traj), every duty checked to lie in [0, 1].
void integrate_pair(const PairState& x0, const std::vector<double>& sat_row, const std::vector<double>& ref_row,
                    const std::vector<double>& a, double r, std::size_t n, std::vector<PairState>& traj) {
  traj.assign(1, x0);
  double th = x0.theta_rad;
  double v = x0.theta_dot_rad_s;
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_GE(sat_row[k], 0.0);
    ASSERT_LE(sat_row[k], 1.0);
    const double g = sat_row[k] * a[k] - ref_row[k] * r;
    th += v * kDay + 0.5 * g * kDay * kDay;
    v += g * kDay;
    traj.push_back({th, v});
  }
}

TEST(CoupledReachability, DutyScheduleReachesEverySlotAtTheCoupledBound) {
  // A Flock 2p-like fleet at the coupled bound N_c: the fractional schedule puts every pair on its target with zero
  // rate at N_c, checked by an independent step-by-step pass through Eq. 6 (zero-order hold) written here.
  const std::size_t n_max = 700;
  const AllAroundFleet fl = all_around_fleet(3, n_max);
  const auto& a = fl.authority;
  const auto& x0 = fl.x0;
  const auto& targets = fl.targets;
  const double r = fl.reference_authority;
  const CoupledDynamics dyn(kDay, n_max, a, std::vector<double>(n_max, r));
  const std::size_t n_c = coupled_lower_bound_steps(dyn, x0, targets, 1, n_max);
  ASSERT_LE(n_c, n_max);
  const double tol_theta = 0.05 * kDeg;
  const double tol_rate = 0.005 * kDegPerDay;
  const auto u = coupled_duty_schedule(dyn, n_c, x0, targets, tol_theta, tol_rate);
  ASSERT_EQ(u.size(), x0.size() + 1);
  for (std::size_t i = 0; i < x0.size(); ++i) {
    std::vector<PairState> traj;
    ASSERT_NO_FATAL_FAILURE(integrate_pair(x0[i], u[1 + i], u[0], a[i], r, n_c, traj));
    EXPECT_LE(std::abs(traj[n_c].theta_rad - targets[i]), tol_theta) << i;
    EXPECT_LE(std::abs(traj[n_c].theta_dot_rad_s), tol_rate) << i;
  }
}

// A fleet that falls behind its reference (Planet's convention: the reference in the lowest orbit), each pair aimed
// at the slot it reaches with its own authority (drift, then brake: allocator::solve_coast_then_brake_to_slot,
// continuous time, an independent code path); own_s: that manoeuvre's time per pair (empty if one was not solved).
struct CoastThenBrakeFleet {
  double r = 0.0;
  std::size_t n_max = 400;
  std::vector<std::vector<double>> a;
  std::vector<PairState> x0;
  std::vector<double> targets;
  std::vector<double> own_s;
};

CoastThenBrakeFleet coast_then_brake_fleet() {
  const auto fleet = testing::deployed_fleet(12, 0.5, 5.0, 7);
  CoastThenBrakeFleet f;
  f.r = fleet.reference_authority_rad_s2;
  for (std::size_t i = 0; i < fleet.satellites.size(); ++i) {
    const auto& s = fleet.satellites[i];
    // Rates -0.1 .. -1.2 deg/day; the slot 10 + 10 i days of drift behind the angle where braking at once ends.
    const double rate = -(0.1 + 0.1 * static_cast<double>(i)) * kDegPerDay;
    const double rest = s.theta_rad - rate * rate / (2.0 * s.authority_rad_s2);
    const double slot = rest + rate * (10.0 + 10.0 * static_cast<double>(i)) * kDay;
    const allocator::AuthorityProfile prof(kDay, {s.authority_rad_s2}, "a");
    const allocator::FlipFlopSolution own = allocator::solve_coast_then_brake_to_slot(s.theta_rad, rate, slot, prof);
    if (own.status != allocator::FlipFlopStatus::kSolved) return {};
    f.a.emplace_back(f.n_max, s.authority_rad_s2);
    f.x0.push_back({s.theta_rad, rate});
    f.targets.push_back(own.theta_target_rad);
    f.own_s.push_back(own.total_s);
  }
  return f;
}

TEST(CoupledReachability, AdvancedArrivalsAreEachPairsOwnCoastThenBrakeTime) {
  // coast_then_brake_fleet. At N* = the longest such manoeuvre the least reference contribution is W = 0;
  // advance_arrivals must then bring every pair to its target at its OWN manoeuvre time (to the step), and the
  // independent Eq. 6 pass below must see it stay there to N*.
  const CoastThenBrakeFleet f = coast_then_brake_fleet();
  ASSERT_FALSE(f.own_s.empty());
  const auto& [r, n_max, a, x0, targets, own_s] = f;
  const double longest = *std::max_element(own_s.begin(), own_s.end());
  const auto n_star = static_cast<std::size_t>(std::ceil(longest / kDay)) + 2;
  ASSERT_LE(n_star, n_max);
  const CoupledDynamics dyn(kDay, n_max, a, std::vector<double>(n_max, r));
  auto u = coupled_duty_schedule(dyn, n_star, x0, targets, 0.0, 0.0, 0.0);
  double ref_duty = 0.0;
  for (double d : u[0]) ref_duty += d;
  EXPECT_LT(ref_duty, 1e-9);  // the least reference contribution is none
  const double tol_theta = 0.05 * kDeg;
  const double tol_rate = 0.005 * kDegPerDay;
  const std::vector<std::size_t> arrival = advance_arrivals(dyn, n_star, x0, targets, tol_theta, tol_rate, u);
  ASSERT_EQ(arrival.size(), x0.size());
  std::size_t earlier = 0;
  for (std::size_t i = 0; i < x0.size(); ++i) {
    // The continuous optimum lies in (n_i - 1, n_i] steps; fractional duties realise it to within a step.
    EXPECT_NEAR(static_cast<double>(arrival[i]), own_s[i] / kDay, 1.5) << i;
    earlier += arrival[i] + 20 < n_star ? 1 : 0;
    std::vector<PairState> traj;
    ASSERT_NO_FATAL_FAILURE(integrate_pair(x0[i], u[1 + i], u[0], a[i], r, n_star, traj));
    for (std::size_t k = std::max<std::size_t>(arrival[i], 1); k <= n_star; ++k) {
      ASSERT_LE(std::abs(traj[k].theta_rad - targets[i]), 1e-6 * tol_theta) << i << " step " << k;
      ASSERT_LE(std::abs(traj[k].theta_dot_rad_s), 1e-6 * tol_rate) << i << " step " << k;
    }
  }
  EXPECT_GE(earlier, x0.size() / 2);  // most pairs no longer wait for the slowest
}

TEST(CoupledReachability, RefitRowsArriveAtTheirOwnStepsAndLowerTheAnnealersCost) {
  // coast_then_brake_fleet, with whole-step (binary) rows: coupled_window_schedule aims every pair at N*, so
  // a pair whose own manoeuvre ends long before N* is far outside its box at its own arrival step N_i (the
  // annealer's per-pair checkpoint). refit_for_arrival_steps must put those pairs inside their boxes at N_i, as an
  // independent step-by-step pass through Eq. 6 sees it, and lower the annealer's cost J (command_annealer.hpp,
  // evaluated by the annealer itself).
  const CoastThenBrakeFleet f = coast_then_brake_fleet();
  ASSERT_FALSE(f.own_s.empty());
  const auto& [r, n_max, a, x0, targets, own_s] = f;
  const double longest = *std::max_element(own_s.begin(), own_s.end());
  const auto n_star = static_cast<std::size_t>(std::ceil(longest / kDay)) + 2;
  const CoupledDynamics dyn(kDay, n_max, a, std::vector<double>(n_max, r));
  const double tol_theta = 0.5 * kDeg;
  const double tol_rate = 0.05 * kDegPerDay;
  std::vector<std::size_t> arrival(x0.size());
  for (std::size_t i = 0; i < x0.size(); ++i) {
    // Its own manoeuvre plus 10 % of N* (the slack of the command generator's per_pair_arrival_steps).
    arrival[i] = std::min(n_star, static_cast<std::size_t>(std::ceil(own_s[i] / kDay + 0.1 * n_star)));
  }
  const auto plain = coupled_window_schedule(dyn, n_star, x0, targets, tol_theta, tol_rate);
  auto refit = plain;
  const std::size_t replaced = refit_for_arrival_steps(dyn, n_star, x0, targets, tol_theta, tol_rate, arrival, refit);

  auto as_duties = [](const std::vector<std::uint8_t>& row) { return std::vector<double>(row.begin(), row.end()); };
  // Pair i's normalised squared errors at step k (the annealer's cost terms), by a step-by-step pass of its own.
  auto error_at = [&](const std::vector<std::vector<std::uint8_t>>& u, std::size_t i, std::size_t k) {
    std::vector<PairState> traj;
    integrate_pair(x0[i], as_duties(u[1 + i]), as_duties(u[0]), a[i], r, n_star, traj);
    const double et = (traj[k].theta_rad - targets[i]) / tol_theta;
    const double er = traj[k].theta_dot_rad_s / tol_rate;
    return et * et + er * er;
  };
  std::size_t early = 0, plain_inside = 0, refit_inside = 0;
  double plain_cost = 0.0, refit_cost = 0.0;
  for (std::size_t i = 0; i < x0.size(); ++i) {
    plain_cost += error_at(plain, i, arrival[i]) + error_at(plain, i, n_star);
    refit_cost += error_at(refit, i, arrival[i]) + error_at(refit, i, n_star);
    // A refitted pair is no worse at its two checkpoints together; the rows not refitted are unchanged.
    EXPECT_LE(error_at(refit, i, arrival[i]) + error_at(refit, i, n_star),
              error_at(plain, i, arrival[i]) + error_at(plain, i, n_star) + 1e-12)
        << i;
    if (arrival[i] + 20 >= n_star) continue;
    ++early;
    // Inside the box: both normalised errors <= 1 (the sum of squares <= 1 is sufficient).
    plain_inside += error_at(plain, i, arrival[i]) <= 1.0 ? 1 : 0;
    refit_inside += error_at(refit, i, arrival[i]) <= 1.0 ? 1 : 0;
  }
  ASSERT_GE(early, x0.size() / 2);
  // Measured: 5 of 7 early pairs inside at N_i before, 6 of 7 after; the pairs' cost 10 times lower.
  EXPECT_GT(refit_inside, plain_inside);
  EXPECT_GE(replaced, early / 2);
  EXPECT_LT(refit_cost, 0.2 * plain_cost);
  EXPECT_EQ(refit[0], plain[0]);  // the reference's row is the coupled one

  AnnealingSettings settings;
  CommandAnnealer with_plain(dyn, n_star, x0, targets, tol_theta, tol_rate, settings, arrival);
  with_plain.load(plain);
  CommandAnnealer with_refit(dyn, n_star, x0, targets, tol_theta, tol_rate, settings, arrival);
  with_refit.load(refit);
  EXPECT_LT(with_refit.cost(), 0.2 * with_plain.cost());
}

}  // namespace
}  // namespace dragfleet::command_gen
