#include "planner3d/maneuver_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <string>

#include "astro/aero/named_shapes.hpp"
#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/errors.hpp"
#include "astro/elements/kepler_equation.hpp"
#include "astro/relative/relative_position_map.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "planner3d/bernstein_enclosure.hpp"
#include "planner3d/collocation_solver.hpp"
#include "planner3d/traub_maneuver_problem.hpp"

namespace dragfleet::planner3d {

namespace {

using namespace traub_index;

bool is_cancelled(const std::atomic<bool>* cancel) {
  return cancel != nullptr && cancel->load(std::memory_order_relaxed);
}

/// Bridges the collocation solver's callbacks to the maneuver observer.
class Bridge final : public CollocationObserver {
 public:
  explicit Bridge(ManeuverObserver* observer) : observer_(observer) {}
  void on_iteration(const IterationProgress& p) override {
    if (observer_ == nullptr) return;
    ManeuverProgress m;
    m.mesh_iteration = mesh_;
    m.ipopt = p;
    observer_->on_iteration(m);
  }
  void on_mesh_start(int it, const Mesh& mesh) override {
    mesh_ = it;
    if (observer_ != nullptr) {
      observer_->on_stage("mesh iteration " + std::to_string(it) + ": " + std::to_string(mesh.intervals()) +
                          " intervals, " + std::to_string(mesh.collocation_points()) + " collocation points");
    }
  }
  void on_mesh_done(const MeshIterationReport& r) override {
    if (observer_ != nullptr) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "mesh iteration %d: %s after %d iterations, objective %.3f m, error estimate %.3g",
                    r.mesh_iteration, to_string(r.status), r.ipopt_iterations, r.objective, r.max_interval_error);
      observer_->on_stage(buf);
    }
  }

 private:
  ManeuverObserver* observer_;
  int mesh_ = 0;
};

ManeuverStatus map_status(NlpStatus s) {
  switch (s) {
    case NlpStatus::kOptimal:
      return ManeuverStatus::kOptimal;
    case NlpStatus::kAcceptable:
      return ManeuverStatus::kAcceptable;
    case NlpStatus::kInfeasible:
      return ManeuverStatus::kInfeasible;
    case NlpStatus::kMaxIterations:
    case NlpStatus::kTimeLimit:
      return ManeuverStatus::kNotConverged;
    case NlpStatus::kCancelled:
      return ManeuverStatus::kCancelled;
    case NlpStatus::kEvaluationError:
    case NlpStatus::kFailed:
      return ManeuverStatus::kFailed;
  }
  return ManeuverStatus::kFailed;
}

double inertia_of(const SatelliteRequest& s, const astro::SpacecraftShape& shape) {
  return s.inertia_z_kg_m2 > 0.0 ? s.inertia_z_kg_m2 : shape.inertia_kg_m2(2, 2);
}

}  // namespace

const char* to_string(ManeuverStatus status) {
  switch (status) {
    case ManeuverStatus::kOptimal:
      return "optimal";
    case ManeuverStatus::kAcceptable:
      return "acceptable";
    case ManeuverStatus::kInfeasible:
      return "infeasible";
    case ManeuverStatus::kNotConverged:
      return "not_converged";
    case ManeuverStatus::kCancelled:
      return "cancelled";
    case ManeuverStatus::kInvalidRequest:
      return "invalid_request";
    case ManeuverStatus::kFailed:
      return "failed";
  }
  return "failed";
}

astro::SpacecraftShape satellite_shape(const SatelliteRequest& s) {
  astro::SpacecraftShape shape = astro::spacecraft_shape_by_name(s.shape);
  if (s.mass_kg > 0.0) shape.mass_kg = s.mass_kg;
  return shape;
}

astro::MeanNonsingular request_chief_mean_elements(const ManeuverRequest& request) {
  astro::MeanNonsingular chief;
  chief.epoch = request.epoch;
  chief.a_m = request.a_m;
  chief.i_rad = request.i_rad;
  chief.raan_rad = request.raan_rad;
  chief.q1 = request.e * std::cos(request.argp_rad);
  chief.q2 = request.e * std::sin(request.argp_rad);
  chief.lambda_rad = astro::mean_anomaly_from_true(request.true_anomaly_rad, request.e) + request.argp_rad;
  return chief;
}

TraubManeuverSpec maneuver_spec(const ManeuverRequest& request, const PreprocessingResult& pre,
                                const astro::NsVector<double>& chief_initial) {
  const astro::SpacecraftShape chief_shape = satellite_shape(request.chief);
  const astro::SpacecraftShape deputy_shape = satellite_shape(request.deputy);
  TraubManeuverSpec spec;
  spec.model.density = pre.density.coefficients;
  spec.model.chief_aero = to_aero_fit(pre.chief_fit);
  spec.model.deputy_aero = to_aero_fit(pre.deputy_fit);
  spec.model.chief_inertia_z_kg_m2 = inertia_of(request.chief, chief_shape);
  spec.model.deputy_inertia_z_kg_m2 = inertia_of(request.deputy, deputy_shape);
  spec.chief_initial = chief_initial;
  spec.initial_formation = request.initial_formation;
  spec.final_formation = request.final_formation;
  spec.tf_min_s = request.tf_min_s;
  spec.tf_max_s = request.tf_max_s;
  spec.tf_guess_s = request.tf_guess_s;
  spec.psi_max_rad = request.psi_max_rad;
  spec.psi_dot_max_rad_s = request.psi_dot_max_rad_s;
  spec.chief_torque_max_n_m = request.chief.max_wheel_torque_n_m;
  spec.deputy_torque_max_n_m = request.deputy.max_wheel_torque_n_m;
  return spec;
}

CollocationSettings collocation_settings(const SolverRequest& solver, double horizon_s, double period_s) {
  CollocationSettings cs;
  const int intervals = std::max(1, static_cast<int>(std::ceil(horizon_s / period_s * solver.intervals_per_orbit)));
  cs.initial_mesh = Mesh::uniform(intervals, solver.points_per_interval);
  cs.refine = solver.max_mesh_iterations > 0;
  cs.refinement.tolerance = solver.mesh_tolerance;
  cs.refinement.min_points = solver.min_points;
  cs.refinement.max_points = solver.max_points;
  cs.refinement.max_iterations = solver.max_mesh_iterations;
  cs.ipopt.hessian = solver.exact_hessian ? HessianMode::kExact : HessianMode::kLimitedMemory;
  cs.ipopt.tolerance = solver.ipopt_tolerance;
  cs.ipopt.constraint_tolerance = solver.constraint_tolerance;
  cs.ipopt.acceptable_tolerance = std::max(1e-4, 10.0 * solver.ipopt_tolerance);
  cs.ipopt.acceptable_constraint_tolerance = 100.0 * solver.constraint_tolerance;
  cs.ipopt.max_iterations = solver.max_iterations;
  cs.ipopt.max_cpu_time_s = solver.max_cpu_time_s;
  cs.warmup_iterations = solver.warmup_iterations;
  cs.ipopt_warmup = cs.ipopt;
  cs.ipopt_warmup.hessian = HessianMode::kLimitedMemory;
  // The exact-Hessian solve after the L-BFGS warm-up starts from a point that is near but not at an optimum:
  // monotone barrier from mu = 1e-5, start kept in place.
  cs.ipopt_after_warmup = cs.ipopt;
  cs.ipopt_after_warmup.adaptive_mu = false;
  cs.ipopt_after_warmup.mu_init = 1e-5;
  cs.ipopt_after_warmup.bound_push = 1e-8;
  // Refined meshes start from the interpolated previous solution WITH its multipliers (costate mapping,
  // LgrTranscription::map_multipliers) and at the barrier parameter where the previous solve ended (Ipopt reaches
  // tol = 1e-5 at mu = 1e-6). Started at mu = 1e-5 instead, every refined solve first walked the iterate away from
  // the active yaw-rate bounds along the mu = 1e-5 central path and back again (Delta a_C up by ~8 m, then down),
  // which cost about half of its iterations; without the multipliers Ipopt re-estimates them from scratch.
  cs.ipopt_refined = cs.ipopt_after_warmup;
  cs.ipopt_refined.mu_init = 1e-6;
  cs.warm_start_multipliers = true;
  return cs;
}

PathConstraintCheck check_path_constraints(const CollocatedTrajectory& trajectory, const TraubManeuverSpec& spec) {
  PathConstraintCheck pc;
  bool ok = true;
  auto abs_of = [](const PolynomialRange& r, bool enclosure) {
    return enclosure ? std::max(std::abs(r.enclosure_min), std::abs(r.enclosure_max))
                     : std::max(std::abs(r.sampled_min), std::abs(r.sampled_max));
  };
  auto check = [&](TrajectoryComponent c, int index, double limit, double& grid_max, double& enclosure_max) {
    const PolynomialRange r = polynomial_range(trajectory, c, index, pc.min_points_per_interval);
    pc.grid_points = r.samples;
    grid_max = std::max(grid_max, abs_of(r, false));
    enclosure_max = std::max(enclosure_max, abs_of(r, true));
    ok = ok && r.enclosure_max <= limit && r.enclosure_min >= -limit;
  };
  check(TrajectoryComponent::kState, kPsiC, spec.psi_max_rad, pc.max_abs_psi_rad, pc.enclosure_abs_psi_rad);
  check(TrajectoryComponent::kState, kPsiD, spec.psi_max_rad, pc.max_abs_psi_rad, pc.enclosure_abs_psi_rad);
  check(TrajectoryComponent::kState, kPsiDotC, spec.psi_dot_max_rad_s, pc.max_abs_psi_dot_rad_s,
        pc.enclosure_abs_psi_dot_rad_s);
  check(TrajectoryComponent::kState, kPsiDotD, spec.psi_dot_max_rad_s, pc.max_abs_psi_dot_rad_s,
        pc.enclosure_abs_psi_dot_rad_s);
  check(TrajectoryComponent::kControl, kUC, spec.chief_torque_max_n_m, pc.max_abs_torque_n_m,
        pc.enclosure_abs_torque_n_m);
  check(TrajectoryComponent::kControl, kUD, spec.deputy_torque_max_n_m, pc.max_abs_torque_n_m,
        pc.enclosure_abs_torque_n_m);
  check(TrajectoryComponent::kStateTimeRate, kPsiC, spec.psi_dot_max_rad_s, pc.max_abs_yaw_profile_rate_rad_s,
        pc.enclosure_abs_yaw_profile_rate_rad_s);
  check(TrajectoryComponent::kStateTimeRate, kPsiD, spec.psi_dot_max_rad_s, pc.max_abs_yaw_profile_rate_rad_s,
        pc.enclosure_abs_yaw_profile_rate_rad_s);
  pc.satisfied = ok;
  return pc;
}

ManeuverResult plan_maneuver(const ManeuverRequest& request, ManeuverObserver* observer,
                             const std::atomic<bool>* cancel, const PlanningEnvironment& environment) {
  const auto wall0 = std::chrono::steady_clock::now();
  ManeuverResult out;
  out.name = request.name;
  auto stage = [&](const std::string& s) {
    if (observer != nullptr) observer->on_stage(s);
  };
  auto finish = [&](ManeuverStatus status, std::string message) -> ManeuverResult {
    out.status = status;
    out.message = std::move(message);
    out.t_plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return std::move(out);
  };

  // Request -> spec.
  TraubManeuverSpec spec;
  astro::SpacecraftShape chief_shape, deputy_shape;
  astro::MeanNonsingular chief;
  try {
    request.validate();
    if (!(environment.sample_step_s > 0.0)) throw InvalidArgument("PlanningEnvironment: sample_step_s must be > 0");
    chief_shape = satellite_shape(request.chief);
    deputy_shape = satellite_shape(request.deputy);
    chief = request_chief_mean_elements(request);
  } catch (const Error& e) {
    return finish(ManeuverStatus::kInvalidRequest, e.what());
  }
  if (is_cancelled(cancel)) return finish(ManeuverStatus::kCancelled, "cancelled");

  std::shared_ptr<const astro::Atmosphere> atmosphere = environment.atmosphere;
  PreprocessingResult pre;
  try {
    if (!atmosphere) {
      atmosphere = std::make_shared<astro::Nrlmsise00Atmosphere>(
          std::make_shared<astro::ConstantSpaceWeather>(request.f107_sfu, request.f107a_sfu, request.ap));
    }
    stage("pre-processing: analytic density fit (Traub Eq. 28-29) and beta(AoA), beta_L(AoA) fits (Sec. 3.1.2)");
    pre = run_preprocessing(chief, *atmosphere, chief_shape, deputy_shape);
  } catch (const InvalidArgument& e) {
    return finish(ManeuverStatus::kInvalidRequest, std::string("pre-processing: ") + e.what());
  } catch (const Error& e) {
    return finish(ManeuverStatus::kFailed, std::string("pre-processing: ") + e.what());
  }
  out.density = pre.density.coefficients;
  out.density_fit_relative_rms = pre.density.relative_rms;
  out.orbit_average_flow = pre.orbit_average;

  spec = maneuver_spec(request, pre, chief.as_vector());
  out.model = spec.model;
  out.target_formation = request.final_formation;

  std::unique_ptr<TraubManeuverProblem> problem;
  try {
    problem = std::make_unique<TraubManeuverProblem>(spec);
  } catch (const InvalidArgument& e) {
    return finish(ManeuverStatus::kInvalidRequest, e.what());
  } catch (const Error& e) {
    return finish(ManeuverStatus::kFailed, std::string("initial guess: ") + e.what());
  }
  if (is_cancelled(cancel)) return finish(ManeuverStatus::kCancelled, "cancelled");

  // Collocation settings from the request.
  const double period_s = 2.0 * astro::constants::kPi * std::sqrt(std::pow(request.a_m, 3) / spec.model.mu_m3_s2);
  const CollocationSettings cs = collocation_settings(request.solver, request.tf_guess_s, period_s);

  Bridge bridge(observer);
  const std::clock_t cpu0 = std::clock();
  CollocationResult sol;
  try {
    sol = solve_optimal_control(*problem, cs, &bridge, cancel);
  } catch (const Error& e) {
    return finish(ManeuverStatus::kFailed, std::string("collocation: ") + e.what());
  }
  out.t_solve_cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  out.ipopt_iterations = sol.total_ipopt_iterations;
  out.mesh_iterations = static_cast<int>(sol.history.size());
  out.mesh_history = sol.history;
  out.mesh_converged = sol.mesh_converged;
  out.max_interval_error = sol.max_interval_error;
  out.max_defect = sol.max_scaled_defect;
  const ManeuverStatus status = map_status(sol.status);
  if (!sol.has_trajectory) return finish(status, sol.message);
  out.has_trajectory = true;
  out.trajectory = sol.trajectory;
  out.final_intervals = sol.trajectory.mesh().intervals();
  out.final_collocation_points = sol.trajectory.mesh().collocation_points();
  const double tf = sol.trajectory.final_time();
  out.t_f_s = tf;
  const Eigen::Matrix<double, 16, 1> xf = sol.trajectory.state(tf);
  out.delta_a_chief_m = spec.chief_initial(astro::ns_index::kA) - xf(kChief + astro::ns_index::kA);
  const auto target = [&](const astro::NsVector<double>& c) { return problem->target_element_differences(c); };
  out.terminal_formation_error_m =
      formation_error_m(xf.segment<6>(kChief), xf.segment<6>(kDeltaE), target(xf.segment<6>(kChief)));

  // Profiles.
  const double step = std::min(environment.sample_step_s, tf);
  for (double t = 0.0;; t += step) {
    const double tt = std::min(t, tf);
    const Eigen::Matrix<double, 16, 1> x = sol.trajectory.state(tt);
    const Eigen::Vector2d u = sol.trajectory.control(tt);
    ManeuverSample s;
    s.t_s = tt;
    s.psi_chief_rad = x(kPsiC);
    s.psi_dot_chief_rad_s = x(kPsiDotC);
    s.psi_deputy_rad = x(kPsiD);
    s.psi_dot_deputy_rad_s = x(kPsiDotD);
    s.torque_chief_n_m = u(kUC);
    s.torque_deputy_n_m = u(kUD);
    try {
      const Eigen::Vector2d aoa = traub_angles_of_attack(spec.model, x);
      s.aoa_chief_rad = aoa(0);
      s.aoa_deputy_rad = aoa(1);
      s.rho_lvlh_m = astro::relative_position_lvlh<double>(x.segment<6>(kChief), x.segment<6>(kDeltaE));
    } catch (const Error&) {
      // A failed solve may leave states outside the model's domain; the sample keeps zeros there.
    }
    s.chief_mean_a_m = x(kChief + astro::ns_index::kA);
    out.samples.push_back(s);
    if (tt >= tf) break;
  }

  // Path constraints Eq. 40-42 on the whole trajectory (dense grid and Bernstein enclosures).
  out.path = check_path_constraints(sol.trajectory, spec);

  if (status != ManeuverStatus::kOptimal && status != ManeuverStatus::kAcceptable) {
    std::string msg = sol.message;
    if (status == ManeuverStatus::kInfeasible) {
      msg = "the target formation is not reachable within t_f <= " + std::to_string(request.tf_max_s / 3600.0) +
            " h and the yaw bounds (" + sol.message + ")";
    }
    return finish(status, msg);
  }

  // Verification.
  if (is_cancelled(cancel)) return finish(ManeuverStatus::kCancelled, "cancelled");
  stage("verification: re-integration of the planned yaw profiles and wheel torques (Odeint RKF78)");
  ReintegrationSettings rs;
  out.reintegration_yaw = reintegrate(spec.model, sol.trajectory, target, rs, cancel);
  rs.mode = ReintegrationMode::kWheelTorques;
  out.reintegration_torque = reintegrate(spec.model, sol.trajectory, target, rs, cancel);
  out.verified = out.reintegration_yaw.ok && out.reintegration_torque.ok;
  if (request.solver.verify_truth_model) {
    if (is_cancelled(cancel)) return finish(ManeuverStatus::kCancelled, "cancelled");
    stage("verification: truth model (Cartesian, J2, NRLMSISE-00, panel method with Sentman/SESAM, open-loop yaw)");
    TruthModelSettings ts;
    ts.atmosphere = atmosphere;
    ts.output_step_s = environment.sample_step_s;
    try {
      out.truth = propagate_truth_model(sol.trajectory, request.epoch, spec.chief_initial,
                                        problem->initial_state().segment<6>(kDeltaE), chief_shape, deputy_shape, target,
                                        ts, cancel);
      out.truth_model_run = out.truth.ok;
    } catch (const Error& e) {
      out.truth.message = std::string("truth model failed: ") + e.what();
    }
  }
  if (is_cancelled(cancel)) return finish(ManeuverStatus::kCancelled, "cancelled");
  std::string msg = sol.message;
  if (!sol.mesh_converged) {
    msg += "; mesh error estimate " + std::to_string(sol.max_interval_error) + " above the tolerance " +
           std::to_string(request.solver.mesh_tolerance) + " after " + std::to_string(out.mesh_iterations) +
           " mesh iterations";
  }
  return finish(status, msg);
}

}  // namespace dragfleet::planner3d
