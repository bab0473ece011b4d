#pragma once
// A closed-loop 3D formation maneuver case (sim/scenarios/traub-N-closed-loop.json): the maneuver (a built-in
// planner3d case or an inline request), the truth the pair flies in, the OD noise, and the re-planning controller.
// Parsed strictly: an unknown key, a value of the wrong type or out of range is a ScenarioError naming the key.
//
//   method       "formation3d" (required: tells these files from the phasing and lqr scenarios)
//   name, description, seed
//   maneuver     "traub-1" | "traub-2" | "traub-3" (planner3d/cases) or a request object (maneuver_request.hpp)
//   truth        {gravity ("egm96:10x10", controller/model_factory.hpp), atmosphere ("nrlmsise00"),
//                 space_weather ("cssi": the CSSI file, also the controller's forecast | "constant": the request's
//                 F10.7, F10.7A, Ap)}
//   od           {position_sigma_m, velocity_sigma_m_s, fit_arc}   Gaussian per ECI axis, each satellite and OD
//                epoch (every record step); fit_arc (default true): the controller fits the arc since the last
//                re-plan, false: it sees the pair at the re-plan epoch only
//   controller   the re-planning options (controller/formation_replan_options_codec.hpp), plus "closed_loop"
//                (default true; false: the initial plan flown open loop, no re-plans)
//   open_loop_baseline   also fly the initial plan open loop from the same start (default true)
//   propagation  {abs_tolerance_m (1e-4), rel_tolerance (1e-12), max_step_s (60)}   RKF7(8)
//   record_step_s        truth samples in the output (60)
#include <string>
#include <string_view>

#include "controller/formation_replan_options_codec.hpp"
#include "controller/json_reader.hpp"

namespace dragfleet::sim {

struct FormationScenario {
  std::string name;
  std::string description;
  unsigned long long seed = 1;
  std::string request_json;  //!< the maneuver request document handed to the controller
  std::string truth_gravity = "egm96:10x10";
  std::string truth_atmosphere = "nrlmsise00";
  std::string space_weather = "cssi";
  double od_position_sigma_m = 1.0;
  double od_velocity_sigma_m_s = 1e-3;
  /// The controller gets the OD of every record step since the last re-plan and fits the arc
  /// (controller/formation_state_fit.hpp); false: only the pair at the re-plan epoch.
  bool od_fit_arc = true;
  controller::FormationReplanOptions controller;
  bool closed_loop = true;
  bool open_loop_baseline = true;
  double abs_tolerance_m = 1e-4;
  double rel_tolerance = 1e-12;
  double max_step_s = 60.0;
  double record_step_s = 60.0;
};

/// True for a document whose "method" is "formation3d".
bool is_formation_scenario(std::string_view json_text);

/// Throws ScenarioError (controller::OptionsError) naming `source` and the key.
FormationScenario parse_formation_scenario(std::string_view json_text, std::string_view source);

}  // namespace dragfleet::sim
