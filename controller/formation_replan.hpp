#pragma once
// The shrinking-horizon re-planning cycle of a 3D formation maneuver (Traub et al. leave on-line compensation to
// future work, Sec. 5.1.3; issue 26). Pure: no I/O, the caller hands in the OD and the atmosphere.
//
// start_formation_maneuver plans the maneuver as requested (planner3d::plan_maneuver with the controller's
// atmosphere: NRLMSISE-00 driven by the space-weather source; the planner's truth-model verification off: the
// closed loop is the verification) and makes it the plan in force. Each later cycle,
// replan_formation_maneuver:
//   1. turns the fresh OD of chief and deputy - the arc since the last re-plan, its last epoch the re-plan's - into
//      the planner's state there (controller/formation_state_fit.hpp: Brouwer mean elements of both fitted against
//      the plan in force; the yaw and yaw rate of the plan in force at the epoch, what the satellites fly);
//   2. re-fits the Eq. 28 density and the beta^-1 / beta_L^-1 series at the epoch (refresh_models: the density
//      source's space weather of the day, the chief's current orbit);
//   3. re-plans the remaining maneuver to the SAME terminal formation at the SAME final epoch (t_f fixed), warm-
//      started from the plan in force mapped onto the remaining horizon (planner3d::TraubManeuverSpec::
//      guess_trajectory: the plan from the epoch on, its orbital states shifted to start at the measured state),
//      exact Hessian from a monotone barrier at mu = 1e-5 (no L-BFGS warm-up: the start is close);
//   4. accepts the new plan only if Ipopt converged (optimal or acceptable), Eq. 40-42 hold on the whole new
//      trajectory (Bernstein enclosures, planner3d::check_path_constraints) and its collocated terminal formation
//      error is below 1 m (or the terminal box); then the new plan replaces the commands in force as a whole from
//      the OD epoch on (yaw and yaw rate continuous there by construction). Anything else keeps the previous
//      commands, with the status and the reason in the record and in the state (last_status, last_message).
// Inside the last final_coast_orbits of the maneuver no re-plan is made (status coasting): the commands in force
// are flown to t_f; the re-plan epochs are counted back from there (replan_epochs). The terminal condition is an equality at every re-plan (the tightest; terminal_tolerance_m > 0
// opens a box instead). Measurements behind these choices: docs/validation/planner3d.md, closed loop.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "astro/atmosphere/atmosphere.hpp"
#include "astro/elements/orbit_state.hpp"
#include "astro/relative/formation_parameters.hpp"
#include "controller/formation_maneuver_state.hpp"
#include "controller/formation_replan_options_codec.hpp"
#include "controller/formation_state_fit.hpp"
#include "planner3d/maneuver_planner.hpp"

namespace dragfleet::controller {

struct FormationReplanEnvironment {
  /// The controller's density source (required): NRLMSISE-00 with the space-weather forecast.
  std::shared_ptr<const astro::Atmosphere> atmosphere;
};

enum class ReplanStatus {
  kReplanned,   //!< a new plan is in force from the OD epoch
  kFailedKept,  //!< the re-plan failed; the previous commands stay in force
  kCoasting,    //!< inside the final coast (or past t_f): no re-plan
};
const char* to_string(ReplanStatus status);

struct ReplanRecord {
  astro::Epoch epoch;
  double elapsed_s = 0.0;    //!< since the maneuver start (the request's epoch)
  double remaining_s = 0.0;  //!< to the final epoch
  ReplanStatus status = ReplanStatus::kCoasting;
  std::string message;
  int revision = 0;  //!< of the plan in force after the cycle
  /// Measured relative orbit against the plan in force's at the epoch: the largest Appendix C distance over one
  /// revolution (formation_error_m), and the measured chief mean a minus the planned.
  double deviation_from_plan_m = 0.0;
  double chief_a_deviation_m = 0.0;
  astro::FormationParameters measured_formation;
  int od_samples = 0;             //!< OD pairs in the fitted arc
  double fit_rms_delta_a_m = 0.0;  //!< residual RMS of the fit (formation_state_fit.hpp)
  // The re-plan (zero when coasting).
  double solve_wall_s = 0.0;  //!< pre-processing + collocation, wall clock
  int ipopt_iterations = 0;
  int mesh_intervals = 0, collocation_points = 0;
  bool mesh_converged = false;
  double max_interval_error = 0.0;
  double terminal_error_m = 0.0;  //!< collocated terminal formation error of the new plan
  double planned_decay_remaining_m = 0.0;  //!< new plan's a_C(epoch) - a_C(t_f)
  bool path_satisfied = false;
  double max_yaw_rate_enclosure_rad_s = 0.0;  //!< max of the psi' and d psi/dt enclosures of the new plan
  double density_fit_relative_rms = 0.0;
};

struct FormationStart {
  bool ok = false;  //!< the initial plan converged with its path constraints met; state valid only then
  std::string message;
  FormationManeuverState state;
  planner3d::ManeuverResult plan;
};

/// Plans the maneuver as requested and makes it the plan in force. Never throws for a request or solver failure
/// (ok false, message); the request must parse (ParseError / InvalidArgument otherwise).
FormationStart start_formation_maneuver(const std::string& request_json, const FormationReplanEnvironment& environment,
                                        planner3d::ManeuverObserver* observer = nullptr,
                                        const std::atomic<bool>* cancel = nullptr);

/// The epochs at which a maneuver re-plans, counted back from the final coast: t_f - coast - k interval (k >= 0)
/// while at least half an interval after the start, ascending. The last re-plan is then exactly one coast before
/// t_f and every re-plan but the first fits a full interval of OD. (Counted forward from the start instead, the
/// coast was up to an interval longer; and a re-plan added at t_f - coast after a regular one a quarter interval
/// earlier made the 2-orbit case worse, 8.6 m against 2.2 m: its arc was too short for the fit.)
std::vector<astro::Epoch> replan_epochs(const FormationManeuverState& state, const FormationReplanOptions& options);

struct FormationReplanOutcome {
  FormationManeuverState state;  //!< the state after the cycle (the new plan in force, or the previous one)
  ReplanRecord record;
};

/// One cycle (see the header comment) on the OD arc (ascending epochs; the last one is the re-plan epoch). Never
/// throws for a failed re-plan (status kFailedKept); throws InvalidArgument for a missing atmosphere, an empty arc
/// or an arc epoch before the plan in force started.
FormationReplanOutcome replan_formation_maneuver(const FormationManeuverState& state,
                                                 const std::vector<FormationOd>& arc,
                                                 const FormationReplanOptions& options,
                                                 const FormationReplanEnvironment& environment,
                                                 planner3d::ManeuverObserver* observer = nullptr,
                                                 const std::atomic<bool>* cancel = nullptr);
/// The same on the OD pair of one epoch.
FormationReplanOutcome replan_formation_maneuver(const FormationManeuverState& state, const FormationOd& od,
                                                 const FormationReplanOptions& options,
                                                 const FormationReplanEnvironment& environment,
                                                 planner3d::ManeuverObserver* observer = nullptr,
                                                 const std::atomic<bool>* cancel = nullptr);

}  // namespace dragfleet::controller
