#pragma once
// The carried state of a closed-loop 3D formation maneuver (controller/formation_replan.hpp) as a value, and its
// JSON form: the maneuver as requested (the planner3d/maneuver_request.hpp document, verbatim), the epoch every
// re-plan ends at, the plan in force - the yaw profiles both satellites fly, with the planner model it was made
// with - and the re-plan counters. The JSON round trip is exact (doubles as shortest round-trip decimals, epochs as
// TAI whole seconds and fraction), so a maneuver continued from its stored state re-plans exactly as one kept in
// memory (the daemon's job continues from it as the phasing runner does from controller/phasing_campaign_state).
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "astro/propagation/force_model.hpp"
#include "astro/time/epoch.hpp"
#include "planner3d/collocated_trajectory.hpp"
#include "planner3d/traub_dynamics.hpp"

namespace dragfleet::controller {

/// The commands in force: a planned trajectory of the Traub plant (16 states, 2 torques) whose psi_C(t), psi_D(t)
/// are the yaw profiles, t in seconds since `start`.
struct FormationPlanInForce {
  astro::Epoch start;
  planner3d::CollocatedTrajectory trajectory;
  /// The fits the plan was made with (Eq. 28 density, beta^-1 / beta_L^-1 series, inertias).
  planner3d::TraubModel model;
  int revision = 0;  //!< 0: the initial plan; n: the n-th accepted re-plan
  double chief_decay_m = 0.0;  //!< planned a_C(start) - a_C(t_f), mean
};

struct FormationManeuverState {
  std::string request_json;  //!< the maneuver request document (planner3d::parse_maneuver_request)
  astro::Epoch final_epoch;  //!< t_f of the initial plan: every re-plan ends here, at the same formation
  double initial_plan_chief_decay_m = 0.0;  //!< Delta a_C of the initial (open-loop) plan
  FormationPlanInForce plan;
  int replans = 0;         //!< accepted re-plans
  int failed_replans = 0;  //!< re-plans that kept the previous commands
  std::string last_status = "planned";
  std::string last_message;
};

/// Exact JSON form (see the header comment).
nlohmann::json formation_state_to_json(const FormationManeuverState& state);
/// Throws OptionsError naming the member's path ("formation_state.plan.trajectory.states[3]") for a missing member
/// or a value of the wrong type, InvalidArgument for an inconsistent trajectory.
FormationManeuverState formation_state_from_json(const nlohmann::json& doc);

/// The attitude law flying one satellite's yaw profile of the plan in force (state_index: traub_index::kPsiC or
/// kPsiD); yaw 0 outside the plan's span.
std::shared_ptr<const astro::AttitudeLaw> yaw_attitude_law(const FormationPlanInForce& plan, int state_index);

}  // namespace dragfleet::controller
