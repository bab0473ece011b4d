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
#include "astro/core/constants.hpp"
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

// joint_turns: the allocator picks each pair's 2 pi multiple of its slot from two-satellite costs; a pair whose
// target lies about a full turn behind the angle where braking at once would leave it (a drift-then-brake target
// whose slot sits just ahead of that rest angle) is moved one turn ahead when that lowers the coupled bound of the
// fleet (it then needs a little of the reference's high drag instead of a drift of 2 pi / |theta_dot|). The rest
// angle uses the first step's authority, so the window is a quarter turn either side; the bound decides. Returns the
// number of targets moved.
std::size_t choose_turns(const CoupledDynamics& dyn, const std::vector<PairState>& x0, std::vector<double>& targets) {
  using astro::constants::kTwoPi;
  const std::size_t n_max = dyn.steps();
  std::size_t best = coupled_lower_bound_steps(dyn, x0, targets, 1, n_max);
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < x0.size(); ++i) {
    const double a0 = dyn.satellite_authority(i, 0);
    if (!(x0[i].theta_dot_rad_s < 0.0) || !(a0 > 0.0)) continue;
    const double rest = x0[i].theta_rad - x0[i].theta_dot_rad_s * x0[i].theta_dot_rad_s / (2.0 * a0);
    if (std::abs(rest - targets[i] - kTwoPi) <= 0.25 * kTwoPi) candidates.push_back(i);
  }
  // A strictly lower bound for the trial, or none.
  auto improves = [&](const std::vector<double>& trial) {
    const std::size_t limit = std::min(best, n_max + 1) - 1;
    const std::size_t b = coupled_lower_bound_steps(dyn, x0, trial, 1, limit);
    if (b > limit) return false;
    best = b;
    return true;
  };
  // All candidates at once first: the bound is a maximum over the pairs, so moving one of several pairs that set it
  // changes nothing; then one by one for what is left.
  std::vector<bool> moved(x0.size(), false);
  if (candidates.size() > 1) {
    std::vector<double> trial = targets;
    for (std::size_t i : candidates) trial[i] += kTwoPi;
    if (improves(trial)) {
      targets = std::move(trial);
      for (std::size_t i : candidates) moved[i] = true;
    }
  }
  for (std::size_t i : candidates) {
    if (moved[i]) continue;
    std::vector<double> trial = targets;
    trial[i] += kTwoPi;
    if (improves(trial)) {
      targets = std::move(trial);
      moved[i] = true;
    }
  }
  return static_cast<std::size_t>(std::count(moved.begin(), moved.end(), true));
}

allocator::AuthorityProfile profile_of(const std::vector<double>& per_step, double step_s) {
  return allocator::AuthorityProfile(step_s, per_step, "theta_ddot_rad_s2");
}

// Superposition of the pairs' flip-flop solutions, rounded to whole steps (a step belongs to the phase that holds
// its midpoint).
std::vector<Row> superposed_flip_flops(const std::vector<allocator::FlipFlopSolution>& ff, double lower_bound_s,
                                       std::size_t steps, double dt) {
  const std::size_t n = ff.size();
  std::vector<Row> u(n + 1, Row(steps, 0));
  std::vector<Row> wants_ref(n, Row(steps, 0));
  std::vector<Row> sat_phase(n, Row(steps, 0));
  std::vector<double> vote(steps, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (ff[i].status != allocator::FlipFlopStatus::kSolved) {
      continue;
    }
    // Weight: the slowest pairs decide (their flip-flop is the bottleneck).
    const double w = std::pow(ff[i].total_s / lower_bound_s, 8.0);
    const bool sat_first = ff[i].order == allocator::FlipFlopOrder::kSatelliteFirst;
    for (std::size_t k = 0; k < steps; ++k) {
      const double mid = (static_cast<double>(k) + 0.5) * dt;
      const bool in_a = mid < ff[i].t_first_s;
      const bool in_b = !in_a && mid < ff[i].total_s;
      const bool sat_high = sat_first ? in_a : in_b;
      const bool ref_high = sat_first ? in_b : in_a;
      sat_phase[i][k] = sat_high ? 1 : 0;
      wants_ref[i][k] = ref_high ? 1 : 0;
      vote[k] += ref_high ? w : (sat_high ? -w : 0.0);
    }
  }
  for (std::size_t k = 0; k < steps; ++k) {
    u[0][k] = vote[k] > 0.0 ? 1 : 0;
    for (std::size_t i = 0; i < n; ++i) {
      const bool mirror = u[0][k] != 0 && wants_ref[i][k] == 0;
      u[1 + i][k] = (sat_phase[i][k] != 0 || mirror) ? 1 : 0;
    }
  }
  return u;
}

std::vector<Row> from_previous(const CommandSchedule& prev, std::size_t n, std::size_t steps) {
  if (prev.satellites.size() != n) {
    throw InvalidArgument("previous.satellites has " + std::to_string(prev.satellites.size()) + " rows, expected " +
                          std::to_string(n));
  }
  std::vector<Row> u(n + 1, Row(steps, 0));
  auto copy = [steps](const std::vector<double>& src, Row& dst) {
    for (std::size_t k = 0; k < std::min(steps, src.size()); ++k) {
      dst[k] = src[k] >= 0.5 ? 1 : 0;
    }
  };
  copy(prev.reference, u[0]);
  for (std::size_t i = 0; i < n; ++i) {
    copy(prev.satellites[i], u[1 + i]);
  }
  return u;
}

std::vector<Row> resized(std::vector<Row> u, std::size_t steps) {
  for (Row& r : u) {
    r.resize(steps, 0);
  }
  return u;
}

// First step index from which the pair stays inside its box up to the horizon; horizon + 1 if never.
std::size_t arrival_step(const std::vector<PairState>& traj, double target, const StationKeepingOptions& sk) {
  std::size_t arrival = traj.size();
  for (std::size_t k = traj.size(); k-- > 0;) {
    const bool inside = std::abs(traj[k].theta_rad - target) <= sk.box_half_width_rad &&
                        std::abs(traj[k].theta_dot_rad_s) <= sk.box_rate_rad_s;
    if (!inside) {
      break;
    }
    arrival = k;
  }
  return arrival;
}

// The per-satellite part of a plan from its commands (plan.commands, horizon steps per row): windows, predicted
// trajectories (an independent pass through Eq. 6), targets, arrival and decay; returns whether every pair is
// inside its box from some step to the horizon.
bool fill_satellite_plans(const PhasingProblem& problem, const CommandGenOptions& options, const CoupledDynamics& dyn,
                          const std::vector<PairState>& x0, const std::vector<double>& targets,
                          const std::vector<allocator::FlipFlopSolution>& ff, PhasingPlan& plan) {
  const std::size_t horizon = dyn.steps();
  const double dt = dyn.step_s();
  const FleetTrajectory traj = dyn.propagate(x0, plan.commands);
  plan.reference.id = problem.reference.id;
  plan.reference.windows = high_drag_windows(plan.commands.reference, dt);
  plan.reference.theta_rad.assign(horizon + 1, 0.0);
  plan.reference.theta_dot_rad_s.assign(horizon + 1, 0.0);
  plan.reference.reached = true;
  plan.reference.decay = decay_cost(plan.commands.reference, dt, problem.reference.decay);
  bool all_reached = true;
  for (std::size_t i = 0; i < problem.satellites.size(); ++i) {
    SatellitePlan sp;
    sp.id = problem.satellites[i].id;
    sp.windows = high_drag_windows(plan.commands.satellites[i], dt);
    sp.theta_rad.reserve(horizon + 1);
    sp.theta_dot_rad_s.reserve(horizon + 1);
    for (const PairState& st : traj.pairs[i]) {
      sp.theta_rad.push_back(st.theta_rad);
      sp.theta_dot_rad_s.push_back(st.theta_dot_rad_s);
    }
    sp.target_theta_rad = targets[i];
    sp.flip_flop_time_s = ff[i].total_s;
    const std::size_t arrival = arrival_step(traj.pairs[i], targets[i], options.station_keeping);
    sp.reached = arrival <= horizon;
    sp.phasing_time_s = sp.reached ? static_cast<double>(arrival) * dt : kInf;
    all_reached = all_reached && sp.reached;
    sp.decay = decay_cost(plan.commands.satellites[i], dt, problem.satellites[i].decay);
    plan.fleet_phasing_time_s = std::max(plan.fleet_phasing_time_s, sp.phasing_time_s);
    plan.satellites.push_back(std::move(sp));
  }
  return all_reached;
}

// switching_feedback: every pair steered by the decoupled law against a reference at the base duty
// (command_gen/switching_feedback.hpp). The flip-flop bound is each pair's two-satellite optimum with the law's two
// accelerations (forward a_i - d0 r, backward d0 r), a lower bound on the law's arrival; the controller gives the
// allocator the same costs with the curve factor applied (sim/phasing_controller.cpp).
PhasingPlan switching_feedback_plan(const PhasingProblem& problem, const CommandGenOptions& options,
                                    const CoupledDynamics& dyn, const std::vector<PairState>& x0,
                                    const std::vector<double>& targets, std::mt19937_64& rng) {
  const std::size_t n = problem.satellites.size();
  const std::size_t horizon = dyn.steps();
  const double dt = dyn.step_s();
  const double d0 = options.feedback.reference_duty;
  PhasingPlan plan;
  plan.seed = rng();  // drawn as in the coupled plan, so that the caller's generator advances the same way
  std::vector<double> backward(horizon);
  for (std::size_t k = 0; k < horizon; ++k) backward[k] = d0 * dyn.reference_authority(k);
  std::vector<allocator::FlipFlopSolution> ff(n);
  bool unreachable = false;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> forward(horizon);
    for (std::size_t k = 0; k < horizon; ++k) {
      forward[k] = std::max(0.0, dyn.satellite_authority(i, k) - backward[k]);
    }
    ff[i] = allocator::solve_flip_flop_line_search({x0[i].theta_rad, x0[i].theta_dot_rad_s, targets[i], 0.0},
                                                   profile_of(forward, dt), profile_of(backward, dt));
    if (ff[i].status == allocator::FlipFlopStatus::kUnreachable) {
      unreachable = true;
    } else {
      plan.lower_bound_s = std::max(plan.lower_bound_s, ff[i].total_s);
    }
  }
  plan.coupled_lower_bound_s = plan.lower_bound_s;  // the pairs do not share commands
  plan.commands = feedback_schedule(dyn, x0, targets, options.feedback);
  const bool all_reached = fill_satellite_plans(problem, options, dyn, x0, targets, ff, plan);
  plan.phasing_steps = static_cast<std::size_t>(std::lround(plan.fleet_phasing_time_s / dt));
  if (!std::isfinite(plan.fleet_phasing_time_s)) plan.phasing_steps = horizon + 1;
  plan.status = unreachable   ? PlanStatus::kUnreachable
                : all_reached ? PlanStatus::kConverged
                              : PlanStatus::kHorizonTooShort;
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
      throw InvalidArgument(f + ": theta_rad = " + std::to_string(s.theta_rad) + ", theta_dot_rad_s = " +
                            std::to_string(s.theta_dot_rad_s) + ", target_theta_rad = " +
                            std::to_string(s.target_theta_rad) + " must be finite");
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
  const std::size_t n = problem.satellites.size();
  const std::size_t horizon = options.horizon_steps;
  const double dt = options.step_s;

  std::vector<std::vector<double>> sat_auth(n);
  std::vector<PairState> x0(n);
  std::vector<double> targets(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = problem.satellites[i];
    sat_auth[i] = expand_authority(s.theta_ddot_rad_s2, horizon, "satellites[" + std::to_string(i) + "]");
    x0[i] = {s.theta_rad, s.theta_dot_rad_s};
    targets[i] = s.target_theta_rad;
  }
  const std::vector<double> ref_auth = expand_authority(problem.reference.theta_ddot_rad_s2, horizon, "reference");
  const std::vector<std::vector<double>> drift = drift_rows(problem, horizon);
  const CoupledDynamics dyn(dt, horizon, sat_auth, ref_auth, options.discretisation, drift);
  if (options.switching_feedback) return switching_feedback_plan(problem, options, dyn, x0, targets, rng);
  if (options.fractional_duty && options.joint_turns && n > 0) {
    // Searched over the longer window of fractional_horizon_factor x the horizon (authorities and drift held), so
    // that bounds beyond the horizon still compare.
    const auto steps = static_cast<std::size_t>(
        std::ceil(options.fractional_horizon_factor * static_cast<double>(horizon)));
    std::vector<std::vector<double>> long_auth(n);
    for (std::size_t i = 0; i < n; ++i) long_auth[i] = hold_last(sat_auth[i], steps);
    std::vector<std::vector<double>> long_drift;
    for (const auto& d : drift) long_drift.push_back(hold_last(d, steps));
    const CoupledDynamics search(dt, steps, long_auth, hold_last(ref_auth, steps), options.discretisation, long_drift);
    choose_turns(search, x0, targets);
  }

  PhasingPlan plan;
  plan.seed = rng();
  std::mt19937_64 local(plan.seed);

  // Flip-flop bound: each pair's two-satellite optimum (Algorithm 1 on the step-wise authorities).
  const allocator::AuthorityProfile ref_profile = profile_of(ref_auth, dt);
  std::vector<allocator::FlipFlopSolution> ff(n);
  bool unreachable = false;
  for (std::size_t i = 0; i < n; ++i) {
    ff[i] = allocator::solve_flip_flop_line_search({x0[i].theta_rad, x0[i].theta_dot_rad_s, targets[i], 0.0},
                                                   profile_of(sat_auth[i], dt), ref_profile);
    if (ff[i].status == allocator::FlipFlopStatus::kUnreachable) {
      unreachable = true;
    } else {
      plan.lower_bound_s = std::max(plan.lower_bound_s, ff[i].total_s);
    }
  }
  const auto n_lb = static_cast<std::size_t>(std::ceil(plan.lower_bound_s / dt - 1e-9));
  // Coupled bound: the shared reference commands make it >= the flip-flop bound.
  const std::size_t n_c =
      n > 0 && !unreachable
          ? coupled_lower_bound_steps(dyn, x0, targets, static_cast<std::size_t>(plan.lower_bound_s / dt), horizon)
          : 0;
  plan.coupled_lower_bound_s = n_c <= horizon ? static_cast<double>(n_c) * dt : kInf;

  // Outer search on N*, from the coupled bound upwards.
  const double tol_theta = options.arrival_margin * options.station_keeping.box_half_width_rad;
  const double tol_rate = options.arrival_margin * options.station_keeping.box_rate_rad_s;
  std::vector<Row> u;
  std::size_t n_star = std::clamp<std::size_t>(std::max(n_lb, n_c), 1, horizon);
  // Per-pair arrival steps for a fleet arrival at n (empty: all at n).
  auto arrivals = [&](std::size_t n_final) {
    std::vector<std::size_t> out;
    if (!options.per_pair_arrival || n == 0) return out;
    // The pair's own optimum plus the fleet's coupling delay (N - N_lb) plus a slack of 10 % of N.
    const double delay = static_cast<double>(n_final) - static_cast<double>(n_lb) + 0.1 * static_cast<double>(n_final);
    for (std::size_t i = 0; i < n; ++i) {
      const bool known = ff[i].status != allocator::FlipFlopStatus::kUnreachable && std::isfinite(ff[i].total_s);
      const double steps = known ? std::ceil(ff[i].total_s / dt + delay - 1e-9) : static_cast<double>(n_final);
      out.push_back(std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1.0, steps)), 1, n_final));
    }
    return out;
  };
  // Continuation of the previous plan at its own arrival step (repaired there if the state has moved off it).
  std::vector<Row> continuation;
  std::size_t n_continuation = 0;
  if (options.initial == InitialSchedule::kPreviousPlan && options.previous_phasing_steps > 0 && n > 0) {
    const std::size_t n_prev = std::clamp<std::size_t>(options.previous_phasing_steps, 1, horizon);
    // A repair, not a new search: a cold start (low temperature) keeps the annealer near the previous schedule.
    AnnealingSettings repair = options.annealing;
    repair.t0 = options.annealing.t0 * 0.01;
    CommandAnnealer keep(dyn, n_prev, x0, targets, tol_theta, tol_rate, repair, arrivals(n_prev));
    keep.load(from_previous(options.previous, n, n_prev));
    if (!keep.feasible()) plan.iterations += keep.run(local);
    if (keep.feasible()) {
      continuation = keep.commands();
      n_continuation = n_prev;
    }
  }
  // A new plan must beat the continuation by the margin: search only below this step.
  const std::size_t n_search_limit =
      n_continuation == 0
          ? horizon + 1  // no continuation: no limit
          : n_continuation - std::min(n_continuation,
                                      std::max<std::size_t>(options.replan_min_gain_steps,
                                                            static_cast<std::size_t>(std::ceil(
                                                                options.replan_min_gain_fraction * n_continuation))));
  const std::size_t growth =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(options.growth_per_attempt * n_star)));
  bool converged = n == 0;
  std::vector<std::vector<double>> fractional;  // fractional_duty: the exact realisation at N*
  const bool fractional_mode = options.fractional_duty && n > 0 && !unreachable;
  // Hand-over to station keeping: when the partial mode alone brings every pair to its slot within one station-keeping
  // segment, the fleet is station-kept from now on. A phasing segment at full authority, replanned every day, would
  // never hand over (no day has every one of 100 pairs inside its box at once) and keeps firing at full authority.
  bool inside_box = false;
  if (fractional_mode) {
    const std::size_t seg = std::min(horizon, options.station_keeping.segment_steps);
    std::vector<std::vector<double>> sat_sk(n, std::vector<double>(seg));
    std::vector<double> ref_sk(seg);
    for (std::size_t k = 0; k < seg; ++k) {
      ref_sk[k] = options.station_keeping.duty_cycle * ref_auth[k];
      for (std::size_t i = 0; i < n; ++i) sat_sk[i][k] = options.station_keeping.duty_cycle * sat_auth[i][k];
    }
    const CoupledDynamics partial(dt, seg, sat_sk, ref_sk, options.discretisation, dyn.drift_window(0, seg));
    inside_box = coupled_lower_bound_steps(partial, x0, targets, 1, seg) <= seg;
  }
  if (fractional_mode && inside_box) {
    n_star = 0;
    converged = true;
    plan.attempts = 1;
  } else if (fractional_mode) {
    // A coupled bound beyond the horizon is searched further (authorities held at their last value, the convention
    // of expand_authority), up to fractional_horizon_factor x horizon: the commands inside the horizon are then the
    // first steps of the time-optimal plan. Clamping N* to the horizon instead plans a fleet arrival that cannot
    // happen, and the least-gap W of that plan gave the critical pairs a fraction of their authority (flock3p, 2 m/s
    // spread: the slowest pairs flew net ~20 % high drag when they needed 100 %, docs/VALIDATION.md).
    // hold_reference: the longest own-authority manoeuvre (drift, then brake: allocator::
    // solve_coast_then_brake_to_slot) to each exact target; at N* >= that, W = 0 is feasible and the lexicographic
    // minimum below keeps the reference in low drag. 0 when some pair cannot do without the reference.
    std::size_t own_steps = 0;
    if (options.hold_reference) {
      for (std::size_t i = 0; i < n; ++i) {
        const allocator::FlipFlopSolution own = allocator::solve_coast_then_brake_to_slot(
            x0[i].theta_rad, x0[i].theta_dot_rad_s, targets[i], profile_of(sat_auth[i], dt));
        const bool exact = own.status == allocator::FlipFlopStatus::kSolved &&
                           std::abs(own.theta_target_rad - targets[i]) <= 1e-9 * (1.0 + std::abs(targets[i]));
        if (!exact) {
          own_steps = 0;
          break;
        }
        own_steps = std::max(own_steps, static_cast<std::size_t>(std::ceil(own.total_s / dt - 1e-9)));
      }
    }
    if (static_cast<double>(own_steps) > options.fractional_horizon_factor * static_cast<double>(horizon)) {
      own_steps = 0;  // a drift of years: hold nothing
    }
    std::optional<CoupledDynamics> longer;
    std::vector<std::vector<double>> long_sat_auth;
    std::vector<double> long_ref_auth;
    std::vector<std::vector<double>> long_drift;
    std::size_t n_bound = std::max(n_c, own_steps);
    if (n_bound > horizon && options.fractional_horizon_factor > 1.0) {
      const auto long_steps = static_cast<std::size_t>(
          std::ceil(options.fractional_horizon_factor * static_cast<double>(horizon)));
      long_sat_auth.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        long_sat_auth[i] = expand_authority(problem.satellites[i].theta_ddot_rad_s2, long_steps,
                                            "satellites[" + std::to_string(i) + "]");
      }
      long_ref_auth = expand_authority(problem.reference.theta_ddot_rad_s2, long_steps, "reference");
      long_drift = drift_rows(problem, long_steps);
      longer.emplace(dt, long_steps, long_sat_auth, long_ref_auth, options.discretisation, long_drift);
      const std::size_t n_c_long = coupled_lower_bound_steps(*longer, x0, targets, horizon, long_steps);
      n_bound = std::max(own_steps, n_c_long);
      if (n_bound <= long_steps) {
        if (!std::isfinite(plan.coupled_lower_bound_s)) {
          plan.coupled_lower_bound_s = static_cast<double>(n_c_long) * dt;
        }
      } else {
        longer.reset();  // not reachable within the longer window either: best effort over the horizon
      }
    }
    const CoupledDynamics& planning = longer ? *longer : dyn;
    n_star = std::clamp<std::size_t>(std::max(n_bound, options.fractional_min_arrival_steps), 1, planning.steps());
    // Every pair on its target exactly, and W at the lexicographic minimum of the feasible set (least reference
    // impulse, then its latest block): that choice is time-consistent - executing the first day of the plan exactly
    // leaves the same W (less the day's contribution) as the lexicographic minimum of the next day's problem, since
    // every continuation composed with the executed day is a plan of today - so the daily replan continues the
    // plan in force instead of re-centring it (the most interior W moved every day and the satellites chattered).
    fractional = coupled_duty_schedule(planning, n_star, x0, targets, 0.0, 0.0, 0.0);
    // per_pair_arrival: each pair as early as the reference's row allows, then holding (mirroring the reference).
    if (options.per_pair_arrival) advance_arrivals(planning, n_star, x0, targets, tol_theta, tol_rate, fractional);
    CommandSchedule head{fractional[0], std::vector<std::vector<double>>(fractional.begin() + 1, fractional.end())};
    const FleetTrajectory check = CoupledDynamics(dt, n_star, longer ? long_sat_auth : sat_auth,
                                                  longer ? long_ref_auth : ref_auth, options.discretisation,
                                                  planning.drift_window(0, n_star))
                                      .propagate(x0, head);
    converged = true;
    for (std::size_t i = 0; i < n; ++i) {
      const PairState& e = check.pairs[i][n_star];
      converged = converged && std::abs(e.theta_rad - targets[i]) <= tol_theta * (1.0 + 1e-9) + 1e-12 &&
                  std::abs(e.theta_dot_rad_s) <= tol_rate * (1.0 + 1e-9) + 1e-18;
    }
    plan.attempts = 1;
  }
  for (std::size_t attempt = 0; !fractional_mode && n > 0 && attempt < options.max_attempts; ++attempt) {
    if (attempt > 0) {
      if (n_star >= horizon) {
        break;
      }
      n_star = std::min(horizon, n_star + growth);
    }
    if (n_star >= n_search_limit) break;  // no gain worth a change of plan left
    if (options.initial == InitialSchedule::kCoupledWindows) {
      u = coupled_window_schedule(dyn, n_star, x0, targets, tol_theta, tol_rate);
    } else if (attempt == 0) {
      u = options.initial == InitialSchedule::kPreviousPlan
              ? from_previous(options.previous, n, n_star)
              : superposed_flip_flops(ff, std::max(plan.lower_bound_s, dt), n_star, dt);
    } else {
      u = resized(std::move(u), n_star);  // warm start from the previous attempt
    }
    CommandAnnealer sa(dyn, n_star, x0, targets, tol_theta, tol_rate, options.annealing, arrivals(n_star));
    sa.load(std::move(u));
    if (options.initial == InitialSchedule::kPreviousPlan && !sa.feasible()) {
      // The previous plan is the natural continuation, but when the coupled-window schedule is better at this N*
      // (it is built for the present state), start from that instead.
      CommandAnnealer alt(dyn, n_star, x0, targets, tol_theta, tol_rate, options.annealing, arrivals(n_star));
      alt.load(coupled_window_schedule(dyn, n_star, x0, targets, tol_theta, tol_rate));
      if (alt.cost() < sa.cost()) {
        sa.load(alt.commands());
      }
    }
    plan.iterations += sa.run(local);
    plan.attempts = attempt + 1;
    plan.final_cost = sa.cost();
    u = sa.commands();
    if (sa.feasible()) {
      converged = true;
      break;
    }
  }
  if (!converged && n_continuation > 0) {
    u = std::move(continuation);
    n_star = n_continuation;
    converged = true;
    plan.continued_previous = true;
  }
  if (n == 0) {
    n_star = 0;
  }
  plan.phasing_steps = n_star;

  // Full schedule: binary phasing commands up to N*, then station keeping.
  plan.commands.reference.assign(horizon, 0.0);
  plan.commands.satellites.assign(n, std::vector<double>(horizon, 0.0));
  for (std::size_t k = 0; k < std::min(n_star, horizon); ++k) {
    plan.commands.reference[k] = fractional_mode ? fractional[0][k] : u[0][k];
    for (std::size_t i = 0; i < n; ++i) {
      plan.commands.satellites[i][k] = fractional_mode ? fractional[1 + i][k] : u[1 + i][k];
    }
  }
  if (n_star < horizon && n > 0) {
    const FleetTrajectory head = dyn.propagate(x0, plan.commands);
    std::vector<PairState> at_n_star(n);
    for (std::size_t i = 0; i < n; ++i) {
      at_n_star[i] = head.pairs[i][n_star];
    }
    const StationKeepingResult sk =
        station_keeping_commands(dyn, n_star, at_n_star, targets, options.station_keeping, local);
    for (std::size_t k = n_star; k < horizon; ++k) {
      plan.commands.reference[k] = sk.reference[k - n_star];
      for (std::size_t i = 0; i < n; ++i) {
        plan.commands.satellites[i][k] = sk.satellites[i][k - n_star];
      }
    }
  }
  const bool all_reached = fill_satellite_plans(problem, options, dyn, x0, targets, ff, plan);
  if (unreachable) {
    plan.status = PlanStatus::kUnreachable;
  } else if (n_lb > horizon || n_c > horizon) {
    plan.status = PlanStatus::kHorizonTooShort;
  } else {
    plan.status = converged && all_reached ? PlanStatus::kConverged : PlanStatus::kNotConverged;
  }
  return plan;
}

}  // namespace dragfleet::command_gen
