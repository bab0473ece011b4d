#pragma once
// The options of the shrinking-horizon re-planning of a 3D formation maneuver (controller/formation_replan.hpp)
// and their one strict JSON form: a scenario's "controller" block (sim/formation/) and a formation fleet's
// settings. Every key is optional (the defaults below); an unknown key, a wrong type or a value out of range is an
// OptionsError naming the key's path ("controller.replan_interval_orbits").
//
//   replan_interval_orbits   re-plan every this many chief orbits, counted back from the final coast (default 2:
//                            the longer OD arc fits delta a better; docs/validation/planner3d.md, closed loop)
//   final_coast_orbits       no re-plan when less than this remains: the commands in force are flown to t_f
//                            (default 1; docs/validation/planner3d.md, closed loop, has the measurements)
//   intervals_per_orbit, points_per_interval   start mesh of a re-plan (8, 4: the initial plan's)
//   max_mesh_iterations      mesh refinements of a re-plan (default 1)
//   max_cpu_time_s           per Ipopt solve of a re-plan (default 300)
//   warmup_iterations        L-BFGS iterations before the exact-Hessian solve (default 0: the warm start is close)
//   refresh_models           re-fit the Eq. 28 density and the beta fits at each re-plan (default true)
//   terminal_tolerance_m     half-width of the terminal box in metre-equivalents (default 0: equality)
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace dragfleet::controller {

struct FormationReplanOptions {
  double replan_interval_orbits = 2.0;
  double final_coast_orbits = 1.0;
  int intervals_per_orbit = 8;
  int points_per_interval = 4;
  int max_mesh_iterations = 1;
  double max_cpu_time_s = 300.0;
  int warmup_iterations = 0;
  bool refresh_models = true;
  double terminal_tolerance_m = 0.0;
};

/// Reads an options object (`path`: its own path for messages, `source`: the document's name).
FormationReplanOptions formation_replan_options_from_json(const nlohmann::json& obj, const std::string& path = "",
                                                          std::string_view source = "");
/// Every key, so that to_json -> from_json is the identity.
nlohmann::json formation_replan_options_to_json(const FormationReplanOptions& options);

}  // namespace dragfleet::controller
