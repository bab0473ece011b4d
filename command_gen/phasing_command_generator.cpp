#include "command_gen/phasing_command_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "allocator/authority_profile.hpp"
#include "allocator/flip_flop.hpp"
#include "astro/core/errors.hpp"
#include "command_gen/command_annealer.hpp"
#include "command_gen/coupled_reachability.hpp"
#include "command_gen/switching_feedback.hpp"

namespace dragfleet::command_gen {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Row = CommandRow;

// `values` over `steps`, the last value held (the convention of allocator::AuthorityProfile); values non-empty.
std::vector<double> hold_last(const std::vector<double>& values, std::size_t steps) {
  std::vector<double> out(steps);
  for (std::size_t k = 0; k < steps; ++k) out[k] = values[std::min(k, values.size() - 1)];
  return out;
}

// A per-step authority row over `steps`: one value = constant, otherwise the tabulated values with the last one
// held.
std::vector<double> expand_authority(const std::vector<double>& values, std::size_t steps, const std::string& field) {
  if (values.empty()) {
    throw InvalidArgument(field + " is empty");
  }
  bool any_positive = false;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k]) || values[k] < 0.0) {
      throw InvalidArgument(field + "[" + std::to_string(k) + "] = " + std::to_string(values[k]) +
                            " rad/s^2 must be finite and >= 0");
    }
    any_positive = any_positive || values[k] > 0.0;
  }
  if (!any_positive) {
    throw InvalidArgument(field + " is zero everywhere (no control authority)");
  }
  return hold_last(values, steps);
}

// A per-step drift row over `steps` (the last value held; any sign); empty stays empty.
std::vector<double> expand_drift(const std::vector<double>& values, std::size_t steps, const std::string& field) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) {
      throw InvalidArgument(field + "[" + std::to_string(k) + "] = " + std::to_string(values[k]) +
                            " rad/s^2 must be finite");
    }
  }
  if (values.empty()) return {};
  return hold_last(values, steps);
}

// Drift rows of every satellite over `steps`, or none when no satellite has one.
std::vector<std::vector<double>> drift_rows(const PhasingProblem& problem, std::size_t steps) {
  bool any = false;
  for (const auto& s : problem.satellites) any = any || !s.drift_theta_ddot_rad_s2.empty();
  std::vector<std::vector<double>> out;
  if (!any) return out;
  for (std::size_t i = 0; i < problem.satellites.size(); ++i) {
    const auto& d = problem.satellites[i].drift_theta_ddot_rad_s2;
    out.push_back(d.empty() ? std::vector<double>(steps, 0.0)
                            : expand_drift(d, steps, "satellites[" + std::to_string(i) + "].drift_theta_ddot_rad_s2"));
  }
  return out;
}

allocator::AuthorityProfile profile_of(const std::vector<double>& per_step, double step_s) {
  return allocator::AuthorityProfile(step_s, per_step, "theta_ddot_rad_s2");
}

// kFlipFlop: Planet's first guess, "the superposition of commands from flip-flop solutions to each reference-satellite
// sub-problem" (Foster et al., Command Generator), rounded to whole steps (a step belongs to the phase that holds its
// midpoint). The reference high-drags where the weighted vote of the pairs asks for it (weight (T_i / T_lb)^8: the
// slowest pairs decide, their flip-flop is the bottleneck); each satellite high-drags in its own flip-flop phase and
// mirrors the reference where its pair did not ask for the push.
std::vector<Row> superposed_flip_flops(const std::vector<allocator::FlipFlopSolution>& flip_flops, double lower_bound_s,
                                       std::size_t steps, double dt) {
  const std::size_t n = flip_flops.size();
  std::vector<Row> rows(n + 1, Row(steps, 0));
  std::vector<Row> reference_wanted(n, Row(steps, 0));
  std::vector<Row> satellite_high(n, Row(steps, 0));
  std::vector<double> vote(steps, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const allocator::FlipFlopSolution& own = flip_flops[i];
    if (own.status != allocator::FlipFlopStatus::kSolved) {
      continue;
    }
    const double weight = std::pow(own.total_s / lower_bound_s, 8.0);
    const bool satellite_first = own.order == allocator::FlipFlopOrder::kSatelliteFirst;
    for (std::size_t k = 0; k < steps; ++k) {
      const double midpoint_s = (static_cast<double>(k) + 0.5) * dt;
      const bool in_first_phase = midpoint_s < own.t_first_s;
      const bool in_second_phase = !in_first_phase && midpoint_s < own.total_s;
      const bool sat_high = satellite_first ? in_first_phase : in_second_phase;
      const bool ref_high = satellite_first ? in_second_phase : in_first_phase;
      satellite_high[i][k] = sat_high ? 1 : 0;
      reference_wanted[i][k] = ref_high ? 1 : 0;
      vote[k] += ref_high ? weight : (sat_high ? -weight : 0.0);
    }
  }
  for (std::size_t k = 0; k < steps; ++k) {
    rows[0][k] = vote[k] > 0.0 ? 1 : 0;
    for (std::size_t i = 0; i < n; ++i) {
      const bool mirror = rows[0][k] != 0 && reference_wanted[i][k] == 0;
      rows[1 + i][k] = (satellite_high[i][k] != 0 || mirror) ? 1 : 0;
    }
  }
  return rows;
}

// kPreviousPlan: Planet's alternative first guess, "the commands of the last time the controller was run" (shifted
// to the new epoch by the caller), over `steps` steps: a duty >= 0.5 counts as high drag, missing steps are low drag.
std::vector<Row> from_previous(const CommandSchedule& previous, std::size_t n, std::size_t steps) {
  if (previous.satellites.size() != n) {
    throw InvalidArgument("previous.satellites has " + std::to_string(previous.satellites.size()) + " rows, expected " +
                          std::to_string(n));
  }
  std::vector<Row> rows(n + 1, Row(steps, 0));
  auto copy = [steps](const std::vector<double>& duties, Row& row) {
    for (std::size_t k = 0; k < std::min(steps, duties.size()); ++k) {
      row[k] = duties[k] >= 0.5 ? 1 : 0;
    }
  };
  copy(previous.reference, rows[0]);
  for (std::size_t i = 0; i < n; ++i) {
    copy(previous.satellites[i], rows[1 + i]);
  }
  return rows;
}

// The rows cut or padded with low drag to `steps` steps.
std::vector<Row> resized(std::vector<Row> rows, std::size_t steps) {
  for (Row& row : rows) {
    row.resize(steps, 0);
  }
  return rows;
}

// First step index from which the pair stays inside its box up to the horizon; horizon + 1 if never.
std::size_t arrival_step(const std::vector<PairState>& trajectory, double target, const StationKeepingOptions& sk) {
  std::size_t arrival = trajectory.size();
  for (std::size_t k = trajectory.size(); k-- > 0;) {
    const bool inside = std::abs(trajectory[k].theta_rad - target) <= sk.box_half_width_rad &&
                        std::abs(trajectory[k].theta_dot_rad_s) <= sk.box_rate_rad_s;
    if (!inside) {
      break;
    }
    arrival = k;
  }
  return arrival;
}

// Eq. 6 over `steps` for the problem: the satellites' high-drag authorities theta_ddot_sat,k and the reference's
// theta_ddot_ref,k (Foster et al. Eq. 6b; each tabulated row with its last value held), and the pairs' low-drag drift
// d_i,k (command_gen/coupled_dynamics.hpp, "Free drift"; no rows when no satellite has one).
struct DynamicsRows {
  std::vector<std::vector<double>> satellite_authority;
  std::vector<double> reference_authority;
  std::vector<std::vector<double>> drift;
};

DynamicsRows dynamics_rows(const PhasingProblem& problem, std::size_t steps) {
  DynamicsRows rows;
  rows.satellite_authority.resize(problem.satellites.size());
  for (std::size_t i = 0; i < problem.satellites.size(); ++i) {
    rows.satellite_authority[i] =
        expand_authority(problem.satellites[i].theta_ddot_rad_s2, steps, "satellites[" + std::to_string(i) + "]");
  }
  rows.reference_authority = expand_authority(problem.reference.theta_ddot_rad_s2, steps, "reference");
  rows.drift = drift_rows(problem, steps);
  return rows;
}

CoupledDynamics coupled_dynamics(const DynamicsRows& rows, const CommandGenOptions& options, std::size_t steps) {
  return CoupledDynamics(options.step_s, steps, rows.satellite_authority, rows.reference_authority,
                         options.discretisation, rows.drift);
}

// What every planning method starts from: the pairs' states and targets at the plan epoch, Eq. 6 over the horizon,
// and the arrival box at N* (arrival_margin x the station-keeping box).
struct PlanInputs {
  PlanInputs(const PhasingProblem& phasing_problem, const CommandGenOptions& command_options)
      : problem(phasing_problem),
        options(command_options),
        rows(dynamics_rows(phasing_problem, command_options.horizon_steps)),
        dynamics(coupled_dynamics(rows, command_options, command_options.horizon_steps)),
        tol_theta_rad(command_options.arrival_margin * command_options.station_keeping.box_half_width_rad),
        tol_rate_rad_s(command_options.arrival_margin * command_options.station_keeping.box_rate_rad_s) {
    for (const PhasingSatellite& s : phasing_problem.satellites) {
      initial.push_back({s.theta_rad, s.theta_dot_rad_s});
      targets.push_back(s.target_theta_rad);
    }
  }
  [[nodiscard]] std::size_t pairs() const { return initial.size(); }
  [[nodiscard]] std::size_t horizon() const { return dynamics.steps(); }
  [[nodiscard]] double step_s() const { return dynamics.step_s(); }

  const PhasingProblem& problem;
  const CommandGenOptions& options;
  DynamicsRows rows;               // over the horizon
  CoupledDynamics dynamics;        // Eq. 6 for every pair over the horizon
  double tol_theta_rad;            // arrival box at N*: |theta_i - target_i| <= tol_theta_rad
  double tol_rate_rad_s;           //                    |theta_dot_i| <= tol_rate_rad_s
  std::vector<PairState> initial;  // (theta, theta_dot) of every pair at the plan epoch
  std::vector<double> targets;     // target_theta_rad of every pair
};

// The per-satellite part of a plan from its commands (plan.commands, horizon steps per row): windows, predicted
// trajectories (an independent pass through Eq. 6), targets, arrival and decay; returns whether every pair is
// inside its box from some step to the horizon.
bool fill_satellite_plans(const PlanInputs& in, const std::vector<allocator::FlipFlopSolution>& flip_flops,
                          PhasingPlan& plan) {
  const std::size_t horizon = in.horizon();
  const double dt = in.step_s();
  const FleetTrajectory predicted = in.dynamics.propagate(in.initial, plan.commands);
  plan.reference.id = in.problem.reference.id;
  plan.reference.windows = high_drag_windows(plan.commands.reference, dt);
  plan.reference.theta_rad.assign(horizon + 1, 0.0);
  plan.reference.theta_dot_rad_s.assign(horizon + 1, 0.0);
  plan.reference.reached = true;
  plan.reference.decay = decay_cost(plan.commands.reference, dt, in.problem.reference.decay);
  bool all_reached = true;
  for (std::size_t i = 0; i < in.pairs(); ++i) {
    SatellitePlan satellite;
    satellite.id = in.problem.satellites[i].id;
    satellite.windows = high_drag_windows(plan.commands.satellites[i], dt);
    satellite.theta_rad.reserve(horizon + 1);
    satellite.theta_dot_rad_s.reserve(horizon + 1);
    for (const PairState& state : predicted.pairs[i]) {
      satellite.theta_rad.push_back(state.theta_rad);
      satellite.theta_dot_rad_s.push_back(state.theta_dot_rad_s);
    }
    satellite.target_theta_rad = in.targets[i];
    satellite.flip_flop_time_s = flip_flops[i].total_s;
    const std::size_t arrival = arrival_step(predicted.pairs[i], in.targets[i], in.options.station_keeping);
    satellite.reached = arrival <= horizon;
    satellite.phasing_time_s = satellite.reached ? static_cast<double>(arrival) * dt : kInf;
    all_reached = all_reached && satellite.reached;
    satellite.decay = decay_cost(plan.commands.satellites[i], dt, in.problem.satellites[i].decay);
    plan.fleet_phasing_time_s = std::max(plan.fleet_phasing_time_s, satellite.phasing_time_s);
    plan.satellites.push_back(std::move(satellite));
  }
  return all_reached;
}

// Flip-flop bound (Foster et al. Algorithm 1: line search on Eq. 6 with step-wise authorities): each pair's
// two-satellite time optimum T_i when pushed ahead by forward[i][k] and back by backward[k]; no plan of the fleet
// phases faster than max_i T_i.
struct FlipFlopBound {
  std::vector<allocator::FlipFlopSolution> per_pair;
  double lower_bound_s = 0.0;  // max_i T_i over the pairs that can reach their targets
  bool unreachable = false;    // some pair cannot reach its target at all
};

FlipFlopBound flip_flop_bound(const PlanInputs& in, const std::vector<std::vector<double>>& forward,
                              const std::vector<double>& backward) {
  FlipFlopBound bound;
  bound.per_pair.resize(in.pairs());
  if (in.pairs() == 0) return bound;
  const double dt = in.step_s();
  const allocator::AuthorityProfile backward_profile = profile_of(backward, dt);
  for (std::size_t i = 0; i < in.pairs(); ++i) {
    bound.per_pair[i] = allocator::solve_flip_flop_line_search(
        {in.initial[i].theta_rad, in.initial[i].theta_dot_rad_s, in.targets[i], 0.0}, profile_of(forward[i], dt),
        backward_profile);
    if (bound.per_pair[i].status == allocator::FlipFlopStatus::kUnreachable) {
      bound.unreachable = true;
    } else {
      bound.lower_bound_s = std::max(bound.lower_bound_s, bound.per_pair[i].total_s);
    }
  }
  return bound;
}

// switching_feedback: every pair steered by the decoupled law against a reference at the base duty d0
// (command_gen/switching_feedback.hpp). The flip-flop bound is each pair's two-satellite optimum with the law's two
// accelerations, forward a_i,k - d0 r_k and backward d0 r_k: a lower bound on the law's arrival; the controller gives
// the allocator the same costs with the curve factor applied (controller/phasing_controller.cpp).
PhasingPlan switching_feedback_plan(const PlanInputs& in, std::mt19937_64& rng) {
  const std::size_t horizon = in.horizon();
  const double dt = in.step_s();
  const double reference_duty = in.options.feedback.reference_duty;
  PhasingPlan plan;
  plan.seed = rng();  // drawn as in the coupled plan, so that the caller's generator advances the same way
  std::vector<double> backward(horizon);
  for (std::size_t k = 0; k < horizon; ++k) backward[k] = reference_duty * in.dynamics.reference_authority(k);
  std::vector<std::vector<double>> forward(in.pairs(), std::vector<double>(horizon));
  for (std::size_t i = 0; i < in.pairs(); ++i) {
    for (std::size_t k = 0; k < horizon; ++k) {
      forward[i][k] = std::max(0.0, in.dynamics.satellite_authority(i, k) - backward[k]);
    }
  }
  FlipFlopBound bound = flip_flop_bound(in, forward, backward);
  const std::vector<double>* curve_scale =
      in.problem.forward_curve_scale.empty() ? nullptr : &in.problem.forward_curve_scale;
  if (in.problem.anchor) {
    // Steered against the anchor: each pair's own optimum is its optimum in the anchor frame, and the reference's
    // travel there (authority r_k, no drift) bounds the fleet too.
    const FeedbackAnchor& anchor = *in.problem.anchor;
    const PairAuthority ref = pair_authority(in.dynamics.reference_authority(0), in.dynamics.reference_authority(0),
                                             0.0, in.options.feedback);
    bound.lower_bound_s = pair_time_optimum_s(anchor.reference_error_rad, anchor.reference_rate_rad_s, ref);
    for (std::size_t i = 0; i < in.pairs(); ++i) {
      const PairAuthority own =
          pair_authority(in.dynamics.satellite_authority(i, 0), in.dynamics.reference_authority(0),
                         in.dynamics.satellite_drift(i, 0), in.options.feedback);
      const double t = anchored_time_optimum_s(in.initial[i], in.targets[i], anchor, own);
      bound.per_pair[i].total_s = t;
      if (std::isfinite(t)) bound.lower_bound_s = std::max(bound.lower_bound_s, t);
    }
    plan.commands = anchored_feedback_schedule(in.dynamics, in.initial, in.targets, anchor, in.options.feedback,
                                               &plan.anchor_track, nullptr, curve_scale);
  } else {
    plan.commands = feedback_schedule(in.dynamics, in.initial, in.targets, in.options.feedback, nullptr, curve_scale);
  }
  plan.lower_bound_s = bound.lower_bound_s;
  plan.coupled_lower_bound_s = plan.lower_bound_s;  // the pairs do not share commands
  const bool all_reached = fill_satellite_plans(in, bound.per_pair, plan);
  if (in.problem.flown_authority_scale > 0.0) {
    // The rollout: the same law, its curve and duties from the rows, the fleet stepped on the scaled authority.
    const CoupledDynamics flown = in.dynamics.with_authority_scale(in.problem.flown_authority_scale);
    const CommandSchedule rolled =
        in.problem.anchor ? anchored_feedback_schedule(in.dynamics, in.initial, in.targets, *in.problem.anchor,
                                                       in.options.feedback, nullptr, &flown, curve_scale)
                          : feedback_schedule(in.dynamics, in.initial, in.targets, in.options.feedback, &flown,
                                              curve_scale);
    const FleetTrajectory states = flown.propagate(in.initial, rolled);
    for (std::size_t i = 0; i < in.pairs(); ++i) {
      const std::size_t arrival = arrival_step(states.pairs[i], in.targets[i], in.options.station_keeping);
      plan.satellites[i].closed_loop_time_s = arrival <= horizon ? static_cast<double>(arrival) * dt : kInf;
    }
  }
  plan.phasing_steps = std::isfinite(plan.fleet_phasing_time_s)
                           ? static_cast<std::size_t>(std::lround(plan.fleet_phasing_time_s / dt))
                           : horizon + 1;
  plan.status = bound.unreachable ? PlanStatus::kUnreachable
                : all_reached     ? PlanStatus::kConverged
                                  : PlanStatus::kHorizonTooShort;
  return plan;
}

// The phasing part of a coupled plan: N*, whether every pair is inside its arrival box there, and the duties over
// [0, N*) (rows: 0 = reference, 1 + i = satellite i; at least min(N*, horizon) columns; none when N* = 0).
struct PhasingSegment {
  std::size_t steps = 0;
  bool converged = false;
  std::vector<std::vector<double>> duties;
};

// per_pair_arrival: pair i's own arrival step for a fleet arrival at n_final, its flip-flop optimum plus a slack of
// 10 % of N:
//   N_i = clamp(ceil(T_ff,i / dt + 0.1 N), 1, N)    (N_i = N when T_ff,i is unknown).
// Not delayed by the coupling (N - N_lb): that delay, renewed by every daily replan, left each pair ~100 days of
// room on flock2p to pass its slot by 40-50 deg and come back (annealed windows, seeds 2016 / 2017: day 500 / 499,
// worst overshoots 44 / 42 deg; without it day 335 / 329, 4.1 / 0.8 deg, docs/HISTORY.md). A pair the shared
// reference cannot serve by N_i leaves the plan best effort (the lowest-cost schedule, its status says so), which
// still drives it towards its slot. Empty (every pair at n_final) without per_pair_arrival.
std::vector<std::size_t> per_pair_arrival_steps(const PlanInputs& in, const FlipFlopBound& bound,
                                                std::size_t n_final) {
  std::vector<std::size_t> arrivals;
  if (!in.options.per_pair_arrival || in.pairs() == 0) return arrivals;
  const double slack = 0.1 * static_cast<double>(n_final);
  for (const allocator::FlipFlopSolution& own : bound.per_pair) {
    const bool known = own.status != allocator::FlipFlopStatus::kUnreachable && std::isfinite(own.total_s);
    const double steps =
        known ? std::ceil(own.total_s / in.step_s() + slack - 1e-9) : static_cast<double>(n_final);
    arrivals.push_back(std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1.0, steps)), 1, n_final));
  }
  return arrivals;
}

// The annealing's initial schedule at N* = n_star (CommandGenOptions::initial): the coupled windows of the present
// state at every attempt, with per-pair arrival each early pair's row refitted to its own step N_i
// (refit_for_arrival_steps); otherwise, at the first attempt, Planet's two published guesses ("the superposition of
// commands from flip-flop solutions to each reference-satellite sub-problem, or alternatively from the commands of the
// last time the controller was run", Foster et al., Command Generator), and at later ones the previous attempt's
// schedule, resized.
std::vector<Row> initial_schedule(const PlanInputs& in, const FlipFlopBound& bound, std::size_t attempt,
                                  std::size_t n_star, const std::vector<std::size_t>& arrivals,
                                  std::vector<Row> previous_attempt) {
  const CommandGenOptions& o = in.options;
  if (o.initial == InitialSchedule::kCoupledWindows) {
    std::vector<Row> rows =
        coupled_window_schedule(in.dynamics, n_star, in.initial, in.targets, in.tol_theta_rad, in.tol_rate_rad_s);
    if (!arrivals.empty()) {
      refit_for_arrival_steps(in.dynamics, n_star, in.initial, in.targets, in.tol_theta_rad, in.tol_rate_rad_s,
                              arrivals, rows);
    }
    return rows;
  }
  if (attempt > 0) return resized(std::move(previous_attempt), n_star);  // warm start from the previous attempt
  if (o.initial == InitialSchedule::kPreviousPlan) return from_previous(o.previous, in.pairs(), n_star);
  return superposed_flip_flops(bound.per_pair, std::max(bound.lower_bound_s, in.step_s()), n_star, in.step_s());
}

// kPreviousPlan: the previous plan is the natural continuation, but when the coupled-window schedule (built for the
// present state) costs less at this N*, the annealing starts from that instead.
void load_coupled_windows_if_cheaper(const PlanInputs& in, std::size_t n_star, const std::vector<std::size_t>& arrivals,
                                     CommandAnnealer& annealer) {
  CommandAnnealer windows(in.dynamics, n_star, in.initial, in.targets, in.tol_theta_rad, in.tol_rate_rad_s,
                          in.options.annealing, arrivals);
  windows.load(
      coupled_window_schedule(in.dynamics, n_star, in.initial, in.targets, in.tol_theta_rad, in.tol_rate_rad_s));
  if (windows.cost() < annealer.cost()) annealer.load(windows.commands());
}

// Binary commands (Eq. 6c) by simulated annealing at N* (Foster et al. Algorithm 3: perturb u - flips as printed, and
// shifts -, final states by Eq. 6, acceptance by Eq. 7; cost J of command_gen/command_annealer.hpp), inside an outer
// search on N*: from n_start (the larger of the flip-flop and coupled bounds) N* grows by
// max(1, growth_per_attempt x n_start) steps per attempt until every pair ends inside its arrival box, for at most
// max_attempts attempts and up to the horizon. The iterations, attempts and final cost go into `plan`.
PhasingSegment annealed_phasing(const PlanInputs& in, const FlipFlopBound& bound,
                                std::size_t n_start, std::mt19937_64& rng, PhasingPlan& plan) {
  const CommandGenOptions& o = in.options;
  const std::size_t growth =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(o.growth_per_attempt * n_start)));
  std::size_t n_star = n_start;
  bool converged = false;
  std::vector<Row> schedule;  // the last attempt's best binary schedule
  for (std::size_t attempt = 0; attempt < o.max_attempts; ++attempt) {
    if (attempt > 0) {
      if (n_star >= in.horizon()) break;
      n_star = std::min(in.horizon(), n_star + growth);
    }
    const std::vector<std::size_t> arrivals = per_pair_arrival_steps(in, bound, n_star);
    CommandAnnealer annealer(in.dynamics, n_star, in.initial, in.targets, in.tol_theta_rad, in.tol_rate_rad_s,
                             o.annealing, arrivals);
    annealer.load(initial_schedule(in, bound, attempt, n_star, arrivals, std::move(schedule)));
    if (o.initial == InitialSchedule::kPreviousPlan && !annealer.feasible()) {
      load_coupled_windows_if_cheaper(in, n_star, arrivals, annealer);
    }
    plan.iterations += annealer.run(rng);
    plan.attempts = attempt + 1;
    plan.final_cost = annealer.cost();
    schedule = annealer.commands();
    if (annealer.feasible()) {
      converged = true;
      break;
    }
  }
  PhasingSegment phasing{n_star, converged, {}};
  for (const Row& row : schedule) phasing.duties.emplace_back(row.begin(), row.end());
  return phasing;
}

// fractional_duty, hand-over to station keeping: whether the partial mode alone (station_keeping.duty_cycle x every
// authority) can bring every pair exactly to its slot within one station-keeping segment (the coupled bound of those
// dynamics within the segment). The fleet is then station-kept from now on: a phasing segment at full authority,
// replanned every day, would never hand over (no day has every one of 100 pairs inside its box at once) and keeps
// firing at full authority.
bool partial_mode_reaches_slots(const PlanInputs& in) {
  const StationKeepingOptions& sk = in.options.station_keeping;
  const std::size_t segment = std::min(in.horizon(), sk.segment_steps);
  std::vector<std::vector<double>> satellite_partial(in.pairs(), std::vector<double>(segment));
  std::vector<double> reference_partial(segment);
  for (std::size_t k = 0; k < segment; ++k) {
    reference_partial[k] = sk.duty_cycle * in.rows.reference_authority[k];
    for (std::size_t i = 0; i < in.pairs(); ++i) {
      satellite_partial[i][k] = sk.duty_cycle * in.rows.satellite_authority[i][k];
    }
  }
  const CoupledDynamics partial(in.step_s(), segment, satellite_partial, reference_partial, in.options.discretisation,
                                in.dynamics.drift_window(0, segment));
  return coupled_lower_bound_steps(partial, in.initial, in.targets, 1, segment) <= segment;
}

// hold_reference: N_own = max_i of pair i's own-authority manoeuvre to its exact target (drift, then brake:
// allocator::solve_coast_then_brake_to_slot). At N* >= N_own, W = 0 is feasible and the lexicographic minimum taken by
// fractional_phasing keeps the reference in low drag. 0 when some pair cannot do without the reference, or when the
// drift would outlast fractional_horizon_factor x the horizon (a drift of years: hold nothing).
std::size_t own_authority_steps(const PlanInputs& in) {
  const double dt = in.step_s();
  std::size_t own_steps = 0;
  for (std::size_t i = 0; i < in.pairs(); ++i) {
    const double target = in.targets[i];
    const allocator::FlipFlopSolution own = allocator::solve_coast_then_brake_to_slot(
        in.initial[i].theta_rad, in.initial[i].theta_dot_rad_s, target, profile_of(in.rows.satellite_authority[i], dt));
    const bool exact = own.status == allocator::FlipFlopStatus::kSolved &&
                       std::abs(own.theta_target_rad - target) <= 1e-9 * (1.0 + std::abs(target));
    if (!exact) return 0;
    own_steps = std::max(own_steps, static_cast<std::size_t>(std::ceil(own.total_s / dt - 1e-9)));
  }
  const double longest_steps = in.options.fractional_horizon_factor * static_cast<double>(in.horizon());
  return static_cast<double>(own_steps) > longest_steps ? 0 : own_steps;
}

// fractional_duty with a bound beyond the horizon: Eq. 6 over ceil(fractional_horizon_factor x horizon) steps (the
// authorities and drift with their last values held, the convention of expand_authority), and the coupled bound
// searched there from the horizon on (the window's length + 1 when it lies beyond that too).
struct ExtendedWindow {
  DynamicsRows rows;
  CoupledDynamics dynamics;
  std::size_t coupled_bound_steps;
};

ExtendedWindow extended_window(const PlanInputs& in) {
  const auto steps =
      static_cast<std::size_t>(std::ceil(in.options.fractional_horizon_factor * static_cast<double>(in.horizon())));
  DynamicsRows rows = dynamics_rows(in.problem, steps);
  CoupledDynamics dynamics = coupled_dynamics(rows, in.options, steps);
  const std::size_t bound_steps = coupled_lower_bound_steps(dynamics, in.initial, in.targets, in.horizon(), steps);
  return {std::move(rows), std::move(dynamics), bound_steps};
}

// Whether every pair of `trajectory` is inside the arrival box at step n (a relative slack of 1e-9 for rounding).
bool inside_arrival_box(const PlanInputs& in, const FleetTrajectory& trajectory, std::size_t n) {
  bool inside = true;
  for (std::size_t i = 0; i < in.pairs(); ++i) {
    const PairState& final_state = trajectory.pairs[i][n];
    inside = inside && std::abs(final_state.theta_rad - in.targets[i]) <= in.tol_theta_rad * (1.0 + 1e-9) + 1e-12 &&
             std::abs(final_state.theta_dot_rad_s) <= in.tol_rate_rad_s * (1.0 + 1e-9) + 1e-18;
  }
  return inside;
}

// Fractional duties (CommandGenOptions::fractional_duty): the common contribution W of the coupled bound realised
// EXACTLY by one block per row with fractional ends (coupled_duty_schedule), no annealing. With
//   N* = clamp(max(N_c, N_own, fractional_min_arrival_steps), 1, planning window)
// every pair is on its target at N*: x_i(N*) = free_i(N*) + S_i - W = (target_i, 0)
// (command_gen/coupled_reachability.hpp). N_own: own_authority_steps with hold_reference, else 0.
// N* = 0 (station keeping from now on) when partial_mode_reaches_slots.
// A coupled bound beyond the horizon is searched further (extended_window): the commands inside the horizon are then
// the first steps of the time-optimal plan. Clamping N* to the horizon instead plans a fleet arrival that cannot
// happen, and the least-gap W of that plan gave the critical pairs a fraction of their authority (flock3p, 2 m/s
// spread: the slowest pairs flew net ~20 % high drag when they needed 100 %, docs/HISTORY.md).
PhasingSegment fractional_phasing(const PlanInputs& in, std::size_t coupled_steps, PhasingPlan& plan) {
  const CommandGenOptions& o = in.options;
  plan.attempts = 1;
  if (partial_mode_reaches_slots(in)) return {0, true, {}};
  const std::size_t own_steps = o.hold_reference ? own_authority_steps(in) : 0;
  std::size_t bound_steps = std::max(coupled_steps, own_steps);
  std::optional<ExtendedWindow> window;
  if (bound_steps > in.horizon() && o.fractional_horizon_factor > 1.0) {
    ExtendedWindow longer = extended_window(in);
    const std::size_t longer_bound_steps = std::max(own_steps, longer.coupled_bound_steps);
    // Kept when the bound lies within it; otherwise best effort over the horizon (N* = the horizon).
    if (longer_bound_steps <= longer.dynamics.steps()) {
      if (!std::isfinite(plan.coupled_lower_bound_s)) {
        plan.coupled_lower_bound_s = static_cast<double>(longer.coupled_bound_steps) * in.step_s();
      }
      bound_steps = longer_bound_steps;
      window.emplace(std::move(longer));
    }
  }
  const CoupledDynamics& planning = window ? window->dynamics : in.dynamics;
  const DynamicsRows& planning_rows = window ? window->rows : in.rows;
  const std::size_t n_star =
      std::clamp<std::size_t>(std::max(bound_steps, o.fractional_min_arrival_steps), 1, planning.steps());
  // Every pair on its target exactly, and W at the lexicographic minimum of the feasible set (least reference
  // impulse, then its latest block): that choice is time-consistent - executing the first day of the plan exactly
  // leaves the same W (less the day's contribution) as the lexicographic minimum of the next day's problem, since
  // every continuation composed with the executed day is a plan of today - so the daily replan continues the
  // plan in force instead of re-centring it (the most interior W moved every day and the satellites chattered).
  PhasingSegment phasing{n_star, false, coupled_duty_schedule(planning, n_star, in.initial, in.targets, 0.0, 0.0, 0.0)};
  // per_pair_arrival: each pair as early as the reference's row allows, then holding (mirroring the reference).
  if (o.per_pair_arrival) {
    advance_arrivals(planning, n_star, in.initial, in.targets, in.tol_theta_rad, in.tol_rate_rad_s, phasing.duties);
  }
  const CommandSchedule head{phasing.duties[0],
                             std::vector<std::vector<double>>(phasing.duties.begin() + 1, phasing.duties.end())};
  // Converged when Eq. 6 over [0, N*] with these duties leaves every pair inside its arrival box.
  const FleetTrajectory predicted =
      CoupledDynamics(in.step_s(), n_star, planning_rows.satellite_authority, planning_rows.reference_authority,
                      o.discretisation, planning.drift_window(0, n_star))
          .propagate(in.initial, head);
  phasing.converged = inside_arrival_box(in, predicted, n_star);
  return phasing;
}

// The plan's commands over the horizon: the phasing duties up to N*, then station keeping at the partial duty
// (Foster et al., Command Generator; command_gen/station_keeping.hpp) from the state Eq. 6 predicts at N*.
CommandSchedule full_schedule(const PlanInputs& in, const PhasingSegment& phasing, std::mt19937_64& rng) {
  const std::size_t n = in.pairs();
  const std::size_t horizon = in.horizon();
  const std::size_t n_star = phasing.steps;
  CommandSchedule commands;
  commands.reference.assign(horizon, 0.0);
  commands.satellites.assign(n, std::vector<double>(horizon, 0.0));
  for (std::size_t k = 0; k < std::min(n_star, horizon); ++k) {
    commands.reference[k] = phasing.duties[0][k];
    for (std::size_t i = 0; i < n; ++i) commands.satellites[i][k] = phasing.duties[1 + i][k];
  }
  if (n_star < horizon && n > 0) {
    const FleetTrajectory predicted = in.dynamics.propagate(in.initial, commands);
    std::vector<PairState> at_n_star(n);
    for (std::size_t i = 0; i < n; ++i) at_n_star[i] = predicted.pairs[i][n_star];
    const StationKeepingResult sk =
        station_keeping_commands(in.dynamics, n_star, at_n_star, in.targets, in.options.station_keeping, rng);
    for (std::size_t k = n_star; k < horizon; ++k) {
      commands.reference[k] = sk.reference[k - n_star];
      for (std::size_t i = 0; i < n; ++i) commands.satellites[i][k] = sk.satellites[i][k - n_star];
    }
  }
  return commands;
}

// The coupled plan (Foster et al., Command Generator): the flip-flop bound N_lb = ceil(max_i T_i / dt) (Algorithm 1)
// and the coupled bound N_c >= N_lb (command_gen/coupled_reachability.hpp: the smallest N at which one common reference
// contribution W serves every pair); the phasing commands up to N* by fractional duties or by annealing
// (Algorithm 3); station keeping to the horizon; the per-satellite report.
PhasingPlan coupled_plan(const PlanInputs& in, std::mt19937_64& rng) {
  const std::size_t n = in.pairs();
  const std::size_t horizon = in.horizon();
  const double dt = in.step_s();
  PhasingPlan plan;
  plan.seed = rng();
  std::mt19937_64 plan_rng(plan.seed);  // the annealing's, then station keeping's
  const FlipFlopBound bound = flip_flop_bound(in, in.rows.satellite_authority, in.rows.reference_authority);
  plan.lower_bound_s = bound.lower_bound_s;
  const auto flip_flop_steps = static_cast<std::size_t>(std::ceil(plan.lower_bound_s / dt - 1e-9));
  const std::size_t coupled_steps =
      n > 0 && !bound.unreachable
          ? coupled_lower_bound_steps(in.dynamics, in.initial, in.targets,
                                      static_cast<std::size_t>(plan.lower_bound_s / dt), horizon)
          : 0;
  plan.coupled_lower_bound_s = coupled_steps <= horizon ? static_cast<double>(coupled_steps) * dt : kInf;
  PhasingSegment phasing;
  if (n == 0) {
    phasing.converged = true;  // nothing to phase: N* = 0
  } else if (in.options.fractional_duty && !bound.unreachable) {
    phasing = fractional_phasing(in, coupled_steps, plan);
  } else {
    const std::size_t n_start = std::clamp<std::size_t>(std::max(flip_flop_steps, coupled_steps), 1, horizon);
    phasing = annealed_phasing(in, bound, n_start, plan_rng, plan);
  }
  plan.phasing_steps = phasing.steps;
  plan.commands = full_schedule(in, phasing, plan_rng);
  const bool all_reached = fill_satellite_plans(in, bound.per_pair, plan);
  if (bound.unreachable) {
    plan.status = PlanStatus::kUnreachable;
  } else if (flip_flop_steps > horizon || coupled_steps > horizon) {
    plan.status = PlanStatus::kHorizonTooShort;
  } else {
    plan.status = phasing.converged && all_reached ? PlanStatus::kConverged : PlanStatus::kNotConverged;
  }
  return plan;
}

}  // namespace

void validate(const PhasingProblem& problem, const CommandGenOptions& o) {
  if (!std::isfinite(o.step_s) || o.step_s <= 0.0) {
    throw InvalidArgument("step_s = " + std::to_string(o.step_s) + " must be finite and > 0");
  }
  if (o.horizon_steps == 0) {
    throw InvalidArgument("horizon_steps = 0 must be >= 1");
  }
  validate(o.annealing, "annealing");
  validate(o.station_keeping.annealing, "station_keeping.annealing");
  if (!(o.arrival_margin > 0.0 && o.arrival_margin <= 1.0)) {
    throw InvalidArgument("arrival_margin = " + std::to_string(o.arrival_margin) + " must be in (0, 1]");
  }
  if (o.max_attempts == 0) {
    throw InvalidArgument("max_attempts = 0 must be >= 1");
  }
  if (!(o.growth_per_attempt >= 0.0) || !std::isfinite(o.growth_per_attempt)) {
    throw InvalidArgument("growth_per_attempt = " + std::to_string(o.growth_per_attempt) + " must be >= 0");
  }
  validate(o.station_keeping);
  if (!(o.fractional_horizon_factor >= 1.0 && o.fractional_horizon_factor <= 100.0)) {
    throw InvalidArgument("fractional_horizon_factor = " + std::to_string(o.fractional_horizon_factor) +
                          " must be in [1, 100]");
  }
  if (o.switching_feedback) validate(o.feedback);
  if (problem.anchor) {
    if (!o.switching_feedback) throw InvalidArgument("anchor: only with switching_feedback");
    if (o.feedback.keep_order_gap_rad > 0.0) throw InvalidArgument("anchor: not with feedback.keep_order_gap_rad");
    if (!std::isfinite(problem.anchor->reference_error_rad) || !std::isfinite(problem.anchor->reference_rate_rad_s)) {
      throw InvalidArgument("anchor: the reference's error and rate must be finite");
    }
  }
  if (!problem.forward_curve_scale.empty()) {
    if (!o.switching_feedback) throw InvalidArgument("forward_curve_scale: only with switching_feedback");
    validate_forward_curve_scale(problem.forward_curve_scale, problem.satellites.size(), "forward_curve_scale");
  }
  if (problem.reference.id.empty()) {
    throw InvalidArgument("reference.id is empty");
  }
  expand_authority(problem.reference.theta_ddot_rad_s2, 1, "reference.theta_ddot_rad_s2");
  (void)decay_cost({}, o.step_s, problem.reference.decay);
  std::set<std::string> ids{problem.reference.id};
  for (std::size_t i = 0; i < problem.satellites.size(); ++i) {
    const auto& s = problem.satellites[i];
    const std::string f = "satellites[" + std::to_string(i) + "]";
    if (s.id.empty() || !ids.insert(s.id).second) {
      throw InvalidArgument(f + ".id = \"" + s.id + "\" is empty or a duplicate (reference included)");
    }
    if (!std::isfinite(s.theta_rad) || !std::isfinite(s.theta_dot_rad_s) || !std::isfinite(s.target_theta_rad)) {
      throw InvalidArgument(f + ": theta_rad = " + std::to_string(s.theta_rad) +
                            ", theta_dot_rad_s = " + std::to_string(s.theta_dot_rad_s) +
                            ", target_theta_rad = " + std::to_string(s.target_theta_rad) + " must be finite");
    }
    expand_authority(s.theta_ddot_rad_s2, 1, f + ".theta_ddot_rad_s2");
    expand_drift(s.drift_theta_ddot_rad_s2, 1, f + ".drift_theta_ddot_rad_s2");
    try {
      (void)decay_cost({}, o.step_s, s.decay);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(f + ".decay: " + e.what());
    }
  }
}

PhasingPlan generate_phasing_plan(const PhasingProblem& problem, const CommandGenOptions& options,
                                  std::mt19937_64& rng) {
  validate(problem, options);
  const PlanInputs inputs(problem, options);
  return options.switching_feedback ? switching_feedback_plan(inputs, rng) : coupled_plan(inputs, rng);
}

}  // namespace dragfleet::command_gen
