#include "controller/formation_replan_options_codec.hpp"

#include "controller/json_reader.hpp"

namespace dragfleet::controller {

FormationReplanOptions formation_replan_options_from_json(const nlohmann::json& obj, const std::string& path,
                                                          std::string_view source) {
  JsonObjectReader r(obj, path, source);
  FormationReplanOptions o;
  o.replan_interval_orbits = r.number("replan_interval_orbits", o.replan_interval_orbits, 0.0, 100.0, true);
  o.final_coast_orbits = r.number("final_coast_orbits", o.final_coast_orbits, 0.0, 100.0);
  o.intervals_per_orbit = static_cast<int>(r.integer("intervals_per_orbit", o.intervals_per_orbit, 1, 64));
  o.points_per_interval = static_cast<int>(r.integer("points_per_interval", o.points_per_interval, 2, 10));
  o.max_mesh_iterations = static_cast<int>(r.integer("max_mesh_iterations", o.max_mesh_iterations, 0, 10));
  o.max_cpu_time_s = r.number("max_cpu_time_s", o.max_cpu_time_s, 0.0, 86400.0, true);
  o.warmup_iterations = static_cast<int>(r.integer("warmup_iterations", o.warmup_iterations, 0, 1000));
  o.refresh_models = r.boolean("refresh_models", o.refresh_models);
  o.terminal_tolerance_m = r.number("terminal_tolerance_m", o.terminal_tolerance_m, 0.0, 1e5);
  r.finish();
  return o;
}

nlohmann::json formation_replan_options_to_json(const FormationReplanOptions& o) {
  return {{"replan_interval_orbits", o.replan_interval_orbits},
          {"final_coast_orbits", o.final_coast_orbits},
          {"intervals_per_orbit", o.intervals_per_orbit},
          {"points_per_interval", o.points_per_interval},
          {"max_mesh_iterations", o.max_mesh_iterations},
          {"max_cpu_time_s", o.max_cpu_time_s},
          {"warmup_iterations", o.warmup_iterations},
          {"refresh_models", o.refresh_models},
          {"terminal_tolerance_m", o.terminal_tolerance_m}};
}

}  // namespace dragfleet::controller
