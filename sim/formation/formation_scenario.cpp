#include "sim/formation/formation_scenario.hpp"

#include <nlohmann/json.hpp>

#include "astro/core/errors.hpp"
#include "controller/model_factory.hpp"
#include "planner3d/maneuver_request.hpp"

namespace dragfleet::sim {

using nlohmann::json;
using Reader = controller::JsonObjectReader;
using ScenarioError = controller::OptionsError;

bool is_formation_scenario(std::string_view json_text) {
  try {
    const json doc = json::parse(json_text);
    return doc.is_object() && doc.contains("method") && doc.at("method").is_string() &&
           doc.at("method").get<std::string>() == "formation3d";
  } catch (const json::exception&) {
    return false;
  }
}

FormationScenario parse_formation_scenario(std::string_view json_text, std::string_view source) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::exception& e) {
    throw ScenarioError(std::string(source) + ": not valid JSON: " + e.what(), "");
  }
  FormationScenario s;
  Reader top(doc, "", source);
  (void)top.required_string("method", {"formation3d"});
  s.name = top.string("name", std::string(source));
  s.description = top.string("description", "");
  s.seed = static_cast<unsigned long long>(top.integer("seed", 1, 0, 9007199254740991LL));
  {
    const json* m = top.object("maneuver");
    if (m == nullptr) top.fail("maneuver", "is missing (a built-in case name or a request object)");
    if (m->is_string()) {
      const std::string_view text = planner3d::builtin_case_json(m->get<std::string>());
      if (text.empty()) top.fail("maneuver", "names no built-in case ('" + m->get<std::string>() + "')");
      s.request_json = std::string(text);
    } else if (m->is_object()) {
      s.request_json = m->dump();
    } else {
      top.fail("maneuver", "must be a case name or a request object");
    }
    try {
      (void)planner3d::parse_maneuver_request(s.request_json);
    } catch (const Error& e) {
      top.fail("maneuver", std::string("is not a valid request: ") + e.what());
    }
  }
  if (const json* o = top.object("truth")) {
    Reader r(*o, "truth", source);
    s.truth_gravity = r.string("gravity", s.truth_gravity);
    try {
      (void)controller::make_gravity(s.truth_gravity);
    } catch (const InvalidArgument& e) {
      r.fail("gravity", e.what());
    }
    s.truth_atmosphere = r.string("atmosphere", s.truth_atmosphere, {"nrlmsise00"});
    s.space_weather = r.string("space_weather", s.space_weather, {"cssi", "constant"});
    r.finish();
  }
  if (const json* o = top.object("od")) {
    Reader r(*o, "od", source);
    s.od_position_sigma_m = r.number("position_sigma_m", s.od_position_sigma_m, 0.0, 1e4);
    s.od_velocity_sigma_m_s = r.number("velocity_sigma_m_s", s.od_velocity_sigma_m_s, 0.0, 10.0);
    s.od_fit_arc = r.boolean("fit_arc", s.od_fit_arc);
    r.finish();
  }
  if (const json* o = top.object("controller")) {
    json copy = *o;
    if (!copy.is_object()) top.fail("controller", "must be an object");
    if (copy.contains("closed_loop")) {
      if (!copy["closed_loop"].is_boolean()) top.fail_at("controller.closed_loop", "must be a boolean");
      s.closed_loop = copy["closed_loop"].get<bool>();
      copy.erase("closed_loop");
    }
    s.controller = controller::formation_replan_options_from_json(copy, "controller", source);
  }
  s.open_loop_baseline = top.boolean("open_loop_baseline", s.open_loop_baseline);
  if (const json* o = top.object("propagation")) {
    Reader r(*o, "propagation", source);
    s.abs_tolerance_m = r.number("abs_tolerance_m", s.abs_tolerance_m, 0.0, 1.0, true);
    s.rel_tolerance = r.number("rel_tolerance", s.rel_tolerance, 0.0, 1e-3, true);
    s.max_step_s = r.number("max_step_s", s.max_step_s, 0.0, 600.0, true);
    r.finish();
  }
  s.record_step_s = top.number("record_step_s", s.record_step_s, 1.0, 3600.0);
  top.finish();
  return s;
}

}  // namespace dragfleet::sim
