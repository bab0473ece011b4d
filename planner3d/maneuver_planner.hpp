#pragma once
// The planner3d entry point: plan_maneuver(request, observer, cancel) -> result. Pure: no file, console or clock
// output; progress goes to the observer, cancellation through the atomic flag (polled in Ipopt's intermediate
// callback and between stages: a cancelled plan returns within about one Ipopt iteration).
//
// Stages (Traub Sec. 3-4): pre-processing fits against NRLMSISE-00 with the request's constant space weather
// (preprocessing.hpp); the optimal control problem (traub_maneuver_problem.hpp) solved by LGR collocation with
// ph mesh refinement and Ipopt (collocation_solver.hpp); verification by re-integration and by the truth model
// (verification.hpp); sampling of the yaw, AoA and relative trajectory for reports.
#include <atomic>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "astro/aero/spacecraft_shape.hpp"
#include "astro/atmosphere/atmosphere.hpp"
#include "astro/elements/orbit_state.hpp"
#include "astro/relative/formation_parameters.hpp"
#include "planner3d/collocated_trajectory.hpp"
#include "planner3d/collocation_solver.hpp"
#include "planner3d/ipopt_adapter.hpp"
#include "planner3d/maneuver_request.hpp"
#include "planner3d/preprocessing.hpp"
#include "planner3d/traub_maneuver_problem.hpp"
#include "planner3d/verification.hpp"

namespace dragfleet::planner3d {

enum class ManeuverStatus {
  kOptimal,         //!< Ipopt optimal on the final mesh
  kAcceptable,      //!< Ipopt acceptable level on the final mesh
  kInfeasible,      //!< Ipopt found the problem locally infeasible (target not reachable within the bounds)
  kNotConverged,    //!< iteration or time limit reached
  kCancelled,       //!< the cancel flag was set
  kInvalidRequest,  //!< the request failed validation (message says why)
  kFailed,          //!< any other failure (message says why)
};

const char* to_string(ManeuverStatus status);

/// Progress for long plans: stages as text, Ipopt iterations with the mesh iteration they belong to.
struct ManeuverProgress {
  int mesh_iteration = 0;
  IterationProgress ipopt;
};

class ManeuverObserver {
 public:
  virtual ~ManeuverObserver() = default;
  virtual void on_stage(std::string_view /*stage*/) {}
  virtual void on_iteration(const ManeuverProgress& /*progress*/) {}
};

/// One row of the reported profiles.
struct ManeuverSample {
  double t_s = 0.0;
  double psi_chief_rad = 0.0, psi_dot_chief_rad_s = 0.0, aoa_chief_rad = 0.0, torque_chief_n_m = 0.0;
  double psi_deputy_rad = 0.0, psi_dot_deputy_rad_s = 0.0, aoa_deputy_rad = 0.0, torque_deputy_n_m = 0.0;
  astro::Vec3 rho_lvlh_m = astro::Vec3::Zero();  //!< Appendix C map of the planned state
  double chief_mean_a_m = 0.0;
};

/// Eq. 40-42 on the delivered trajectory (the collocation polynomials, which the verification re-integrates and the
/// truth model flies), both satellites. Every gap between consecutive nodes is cut into ceil(20 / N_k) equal pieces
/// (at least 20 per mesh interval); on each piece the polynomial is sampled at the piece ends and enclosed by its
/// Bernstein coefficients (bernstein_enclosure.hpp), which bound it on the whole piece.
struct PathConstraintCheck {
  int min_points_per_interval = 20;
  int grid_points = 0;  //!< samples per component (interval ends counted in both intervals)
  // Largest values on the dense grid (which includes every node).
  double max_abs_psi_rad = 0.0, max_abs_psi_dot_rad_s = 0.0, max_abs_torque_n_m = 0.0;
  // Largest Bernstein coefficients: upper bounds of the polynomials over the whole trajectory.
  double enclosure_abs_psi_rad = 0.0, enclosure_abs_psi_dot_rad_s = 0.0, enclosure_abs_torque_n_m = 0.0;
  /// d/dt of the yaw polynomial on the same grid and its enclosure: the rate of the yaw profile itself (at the
  /// collocation points it equals the psi' state to the defect tolerance; between them it is another polynomial).
  double max_abs_yaw_profile_rate_rad_s = 0.0, enclosure_abs_yaw_profile_rate_rad_s = 0.0;
  /// All enclosures (psi, psi', d psi/dt, u) are within the bounds of each satellite, with no tolerance: the bounds
  /// hold everywhere on the delivered trajectory.
  bool satisfied = false;
};

struct ManeuverResult {
  ManeuverStatus status = ManeuverStatus::kFailed;
  std::string message;
  std::string name;
  // Headline figures (Traub Tables 4, 6, 8).
  double t_f_s = 0.0;
  double delta_a_chief_m = 0.0;  //!< Eq. 44: a_C(0) - a_C(t_f), mean
  double t_plan_s = 0.0;         //!< wall time of the whole plan (pre-processing to verification)
  double t_solve_cpu_s = 0.0;    //!< process CPU time of the collocation solve
  int ipopt_iterations = 0;
  int mesh_iterations = 0;
  int final_intervals = 0, final_collocation_points = 0;
  bool mesh_converged = false;
  double max_interval_error = 0.0;  //!< final error estimate (units of the problem's error scale)
  double max_defect = 0.0;          //!< final max |defect| in NLP (scaled) units
  std::vector<MeshIterationReport> mesh_history;
  PathConstraintCheck path;
  double terminal_formation_error_m = 0.0;  //!< collocated final state vs target (formation_error_m)
  // Pre-processing.
  TraubModel model;  //!< the plant the plan was made with (fits of the pre-processing, inertias)
  astro::AnalyticDensityCoefficients density;
  double density_fit_relative_rms = 0.0;
  astro::FlowConditions orbit_average_flow;
  // Verification.
  bool verified = false;
  ReintegrationResult reintegration_yaw;     //!< planned yaw profiles
  ReintegrationResult reintegration_torque;  //!< planned wheel torques
  bool truth_model_run = false;
  TruthModelResult truth;
  astro::FormationParameters target_formation;
  // Profiles.
  std::vector<ManeuverSample> samples;  //!< every 60 s and at t_f
  bool has_trajectory = false;
  CollocatedTrajectory trajectory;
};

/// Options that are not part of the request (the environment of the planner).
struct PlanningEnvironment {
  /// Atmosphere for pre-processing and truth model; default: NRLMSISE-00 with the request's space weather.
  std::shared_ptr<const astro::Atmosphere> atmosphere;
  double sample_step_s = 60.0;
};

/// The pieces of plan_maneuver that a re-planner (controller/formation_replan) composes with its own initial state:
/// a satellite's shape with the request's mass; the request's chief as mean nonsingular elements at its epoch; the
/// problem spec from the request, the pre-processing fits and the chief's mean elements at t = 0; the collocation
/// settings of a horizon (start mesh of intervals_per_orbit x points_per_interval, the solver's Ipopt settings);
/// and Eq. 40-42 checked on a delivered trajectory (the PathConstraintCheck above).
astro::SpacecraftShape satellite_shape(const SatelliteRequest& satellite);
astro::MeanNonsingular request_chief_mean_elements(const ManeuverRequest& request);
TraubManeuverSpec maneuver_spec(const ManeuverRequest& request, const PreprocessingResult& preprocessing,
                                const astro::NsVector<double>& chief_initial);
CollocationSettings collocation_settings(const SolverRequest& solver, double horizon_s, double period_s);
PathConstraintCheck check_path_constraints(const CollocatedTrajectory& trajectory, const TraubManeuverSpec& spec);

/// Plans the maneuver. Never throws for an invalid request or a solver failure (status and message say it);
/// throws only for broken internal contracts.
ManeuverResult plan_maneuver(const ManeuverRequest& request, ManeuverObserver* observer = nullptr,
                             const std::atomic<bool>* cancel = nullptr, const PlanningEnvironment& environment = {});

}  // namespace dragfleet::planner3d
