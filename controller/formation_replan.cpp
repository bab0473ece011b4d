#include "controller/formation_replan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "astro/core/errors.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/relative/nonsingular_vector.hpp"
#include "planner3d/collocation_solver.hpp"
#include "planner3d/maneuver_request.hpp"
#include "planner3d/preprocessing.hpp"
#include "planner3d/traub_maneuver_problem.hpp"
#include "planner3d/verification.hpp"

namespace dragfleet::controller {

namespace {

using namespace planner3d::traub_index;
using State16 = Eigen::Matrix<double, 16, 1>;

double orbit_period_s(const planner3d::ManeuverRequest& r) {
  return 2.0 * astro::constants::kPi * std::sqrt(std::pow(r.a_m, 3) / astro::constants::kMuEarth);
}

astro::MeanNonsingular as_mean(const astro::NsVector<double>& v, const astro::Epoch& epoch) {
  return astro::mean_nonsingular_of(v, epoch);
}

/// The problem spec of a re-plan: the request's bounds and target, the model given.
planner3d::TraubManeuverSpec replan_spec(const planner3d::ManeuverRequest& request, const planner3d::TraubModel& model,
                                         const State16& x0, double horizon_s) {
  planner3d::TraubManeuverSpec spec;
  spec.model = model;
  spec.chief_initial = x0.segment<6>(kChief);
  spec.initial_state = x0;
  spec.initial_formation = request.initial_formation;  // not used: initial_state is set
  spec.final_formation = request.final_formation;
  spec.tf_min_s = spec.tf_max_s = spec.tf_guess_s = horizon_s;
  spec.psi_max_rad = request.psi_max_rad;
  spec.psi_dot_max_rad_s = request.psi_dot_max_rad_s;
  spec.chief_torque_max_n_m = request.chief.max_wheel_torque_n_m;
  spec.deputy_torque_max_n_m = request.deputy.max_wheel_torque_n_m;
  return spec;
}

double max_yaw_rate_enclosure(const planner3d::PathConstraintCheck& p) {
  return std::max(p.enclosure_abs_psi_dot_rad_s, p.enclosure_abs_yaw_profile_rate_rad_s);
}

}  // namespace

const char* to_string(ReplanStatus status) {
  switch (status) {
    case ReplanStatus::kReplanned:
      return "replanned";
    case ReplanStatus::kFailedKept:
      return "failed_kept";
    case ReplanStatus::kCoasting:
      return "coasting";
  }
  return "coasting";
}

FormationStart start_formation_maneuver(const std::string& request_json, const FormationReplanEnvironment& environment,
                                        planner3d::ManeuverObserver* observer, const std::atomic<bool>* cancel) {
  if (!environment.atmosphere) throw InvalidArgument("start_formation_maneuver: an atmosphere is required");
  planner3d::ManeuverRequest request = planner3d::parse_maneuver_request(request_json);
  request.solver.verify_truth_model = false;
  planner3d::PlanningEnvironment pe;
  pe.atmosphere = environment.atmosphere;
  FormationStart out;
  out.plan = planner3d::plan_maneuver(request, observer, cancel, pe);
  const bool converged =
      out.plan.status == planner3d::ManeuverStatus::kOptimal || out.plan.status == planner3d::ManeuverStatus::kAcceptable;
  if (!converged || !out.plan.has_trajectory) {
    out.message = std::string("initial plan ") + planner3d::to_string(out.plan.status) + ": " + out.plan.message;
    return out;
  }
  if (!out.plan.path.satisfied) {
    out.message = "initial plan: path constraints Eq. 40-42 not satisfied on the delivered trajectory";
    return out;
  }
  FormationManeuverState& s = out.state;
  s.request_json = request_json;
  s.final_epoch = request.epoch + out.plan.t_f_s;
  s.initial_plan_chief_decay_m = out.plan.delta_a_chief_m;
  s.plan.start = request.epoch;
  s.plan.trajectory = out.plan.trajectory;
  s.plan.model = out.plan.model;
  s.plan.revision = 0;
  s.plan.chief_decay_m = out.plan.delta_a_chief_m;
  s.last_status = "planned";
  s.last_message = out.plan.message;
  out.ok = true;
  return out;
}

std::vector<astro::Epoch> replan_epochs(const FormationManeuverState& state, const FormationReplanOptions& options) {
  const planner3d::ManeuverRequest request = planner3d::parse_maneuver_request(state.request_json);
  const double period = orbit_period_s(request);
  const double interval = options.replan_interval_orbits * period;
  const double total = state.final_epoch - request.epoch;
  const double coast = options.final_coast_orbits * period;
  // Counted back from the final coast: the last re-plan exactly one coast before t_f, each earlier one an interval
  // before the next, the first at least half an interval after the start. Every re-plan but the first then fits a
  // full interval of OD (formation_state_fit.hpp), and the open-loop stretch at the end is exactly the coast.
  std::vector<astro::Epoch> out;
  for (int k = 0;; ++k) {
    const double t = total - coast - k * interval;
    if (t < 0.5 * interval) break;
    out.push_back(request.epoch + t);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

FormationReplanOutcome replan_formation_maneuver(const FormationManeuverState& state, const FormationOd& od,
                                                 const FormationReplanOptions& options,
                                                 const FormationReplanEnvironment& environment,
                                                 planner3d::ManeuverObserver* observer,
                                                 const std::atomic<bool>* cancel) {
  return replan_formation_maneuver(state, std::vector<FormationOd>{od}, options, environment, observer, cancel);
}

FormationReplanOutcome replan_formation_maneuver(const FormationManeuverState& state,
                                                 const std::vector<FormationOd>& arc,
                                                 const FormationReplanOptions& options,
                                                 const FormationReplanEnvironment& environment,
                                                 planner3d::ManeuverObserver* observer,
                                                 const std::atomic<bool>* cancel) {
  if (!environment.atmosphere) throw InvalidArgument("replan_formation_maneuver: an atmosphere is required");
  if (arc.empty()) throw InvalidArgument("replan_formation_maneuver: the OD arc is empty");
  const FormationOd& od = arc.back();
  if (arc.front().epoch < state.plan.start) {
    throw InvalidArgument("replan_formation_maneuver: OD epoch " + arc.front().epoch.to_iso8601_utc() +
                          " precedes the plan in force (" + state.plan.start.to_iso8601_utc() + ")");
  }
  const planner3d::ManeuverRequest request = planner3d::parse_maneuver_request(state.request_json);
  const double period = orbit_period_s(request);
  FormationReplanOutcome out{state, {}};
  ReplanRecord& rec = out.record;
  rec.epoch = od.epoch;
  rec.elapsed_s = od.epoch - request.epoch;
  rec.remaining_s = state.final_epoch - od.epoch;
  rec.revision = state.plan.revision;

  const double offset = od.epoch - state.plan.start;
  const State16 planned = state.plan.trajectory.state(std::min(offset, state.plan.trajectory.final_time()));
  State16 x0;
  try {
    const FormationStateFit fit = fit_formation_state(arc, state.plan, request);
    x0 = fit.state;
    rec.od_samples = fit.samples;
    rec.fit_rms_delta_a_m = fit.rms_delta_a_m;
    rec.deviation_from_plan_m = planner3d::formation_error_m(x0.segment<6>(kChief), x0.segment<6>(kDeltaE),
                                                             planned.segment<6>(kDeltaE));
    rec.chief_a_deviation_m = x0(kChief) - planned(kChief);
    rec.measured_formation =
        astro::element_differences_to_formation(x0.segment<6>(kDeltaE), as_mean(x0.segment<6>(kChief), od.epoch));
  } catch (const Error& e) {
    rec.status = ReplanStatus::kFailedKept;
    rec.message = std::string("OD to mean elements failed: ") + e.what();
    ++out.state.failed_replans;
    out.state.last_status = to_string(rec.status);
    out.state.last_message = rec.message;
    return out;
  }
  auto keep = [&](std::string message) {
    rec.status = ReplanStatus::kFailedKept;
    rec.message = std::move(message);
    rec.revision = state.plan.revision;
    ++out.state.failed_replans;
    out.state.last_status = to_string(rec.status);
    out.state.last_message = rec.message;
    return out;
  };
  // (1 s of slack for an epoch meant to be exactly one coast before t_f.)
  if (rec.remaining_s <= 0.0 || rec.remaining_s < options.final_coast_orbits * period - 1.0) {
    rec.status = ReplanStatus::kCoasting;
    rec.message = "final coast: the commands in force are flown to t_f";
    out.state.last_status = to_string(rec.status);
    out.state.last_message = rec.message;
    return out;
  }

  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  planner3d::TraubModel model = state.plan.model;
  try {
    if (options.refresh_models) {
      const planner3d::PreprocessingResult pre = planner3d::run_preprocessing(
          as_mean(x0.segment<6>(kChief), od.epoch), *environment.atmosphere, planner3d::satellite_shape(request.chief),
          planner3d::satellite_shape(request.deputy));
      model.density = pre.density.coefficients;
      model.chief_aero = planner3d::to_aero_fit(pre.chief_fit);
      model.deputy_aero = planner3d::to_aero_fit(pre.deputy_fit);
      rec.density_fit_relative_rms = pre.density.relative_rms;
    }
  } catch (const Error& e) {
    rec.solve_wall_s = wall();
    return keep(std::string("pre-processing failed: ") + e.what());
  }

  planner3d::TraubManeuverSpec spec = replan_spec(request, model, x0, rec.remaining_s);
  spec.guess_trajectory = std::make_shared<planner3d::CollocatedTrajectory>(state.plan.trajectory);
  spec.guess_offset_s = offset;
  spec.terminal_tolerance_m = options.terminal_tolerance_m;
  planner3d::SolverRequest solver = request.solver;
  solver.intervals_per_orbit = options.intervals_per_orbit;
  solver.points_per_interval = options.points_per_interval;
  solver.max_mesh_iterations = options.max_mesh_iterations;
  solver.max_cpu_time_s = options.max_cpu_time_s;
  solver.warmup_iterations = options.warmup_iterations;
  planner3d::CollocationSettings cs = planner3d::collocation_settings(solver, rec.remaining_s, period);
  if (options.warmup_iterations == 0) cs.ipopt = cs.ipopt_after_warmup;  // close start: monotone mu from 1e-5

  if (observer != nullptr) {
    observer->on_stage("re-plan at " + od.epoch.to_iso8601_utc(0) + ": " + std::to_string(rec.remaining_s / 3600.0) +
                       " h to the final epoch, " + std::to_string(cs.initial_mesh.intervals()) + " intervals");
  }
  planner3d::CollocationResult sol;
  std::unique_ptr<planner3d::TraubManeuverProblem> problem;
  try {
    problem = std::make_unique<planner3d::TraubManeuverProblem>(spec);
    sol = planner3d::solve_optimal_control(*problem, cs, nullptr, cancel);
  } catch (const Error& e) {
    rec.solve_wall_s = wall();
    return keep(std::string("re-plan failed: ") + e.what());
  }
  rec.solve_wall_s = wall();
  rec.ipopt_iterations = sol.total_ipopt_iterations;
  rec.mesh_converged = sol.mesh_converged;
  rec.max_interval_error = sol.max_interval_error;
  if (!sol.has_trajectory) return keep("re-plan " + std::string(planner3d::to_string(sol.status)) + ": " + sol.message);
  rec.mesh_intervals = sol.trajectory.mesh().intervals();
  rec.collocation_points = sol.trajectory.mesh().collocation_points();
  const State16 xf = sol.trajectory.state(sol.trajectory.final_time());
  rec.terminal_error_m =
      planner3d::formation_error_m(xf.segment<6>(kChief), xf.segment<6>(kDeltaE),
                                   problem->target_element_differences(xf.segment<6>(kChief)));
  rec.planned_decay_remaining_m = x0(kChief) - xf(kChief);
  const planner3d::PathConstraintCheck path = planner3d::check_path_constraints(sol.trajectory, spec);
  rec.path_satisfied = path.satisfied;
  rec.max_yaw_rate_enclosure_rad_s = max_yaw_rate_enclosure(path);
  if (!planner3d::succeeded(sol.status)) {
    return keep("re-plan " + std::string(planner3d::to_string(sol.status)) + ": " + sol.message);
  }
  if (!path.satisfied) return keep("re-plan violates Eq. 40-42 on the delivered trajectory");
  const double terminal_limit = std::max(1.0, 2.0 * options.terminal_tolerance_m);
  if (rec.terminal_error_m > terminal_limit) {
    return keep("re-plan misses the terminal formation by " + std::to_string(rec.terminal_error_m) + " m");
  }
  // Accepted: the new commands replace the previous ones as a whole from the OD epoch on.
  out.state.plan.start = od.epoch;
  out.state.plan.trajectory = sol.trajectory;
  out.state.plan.model = model;
  out.state.plan.revision = state.plan.revision + 1;
  out.state.plan.chief_decay_m = rec.planned_decay_remaining_m;
  ++out.state.replans;
  rec.status = ReplanStatus::kReplanned;
  rec.revision = out.state.plan.revision;
  rec.message = sol.message;
  out.state.last_status = to_string(rec.status);
  out.state.last_message = rec.message;
  return out;
}

}  // namespace dragfleet::controller
