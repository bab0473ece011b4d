#pragma once
// Shared set-up of the closed-loop formation tests: bundled scenario files and the short (2-orbit) scenario at the
// scale of tests/planner3d/test_short_maneuver.cpp.
#include <string>

#include <nlohmann/json.hpp>

#include "../scenario_loader.hpp"
#include "tests/controller/formation_test_support.hpp"
#include "sim/formation/formation_scenario.hpp"

namespace dragfleet::sim::test_support {

inline std::string bundled_formation_text(const std::string& name) {
  return read_text(std::string(DRAGFLEET_SOURCE_DIR) + "/sim/scenarios/" + name + ".json");
}

/// Deputy 300 m ahead with 10 m cross-track -> the chief's position in 1.5-2.5 orbits; re-planned every half orbit,
/// the last 0.75 orbit coasted (a re-plan half an orbit before t_f is infeasible: docs/validation/planner3d.md); OD 1 m / 1 mm/s per axis; truth EGM96 10x10, NRLMSISE-00 at ISO 14222 moderate
/// activity (the request's constants), panel aerodynamics.
inline std::string short_formation_scenario_text(unsigned long long seed = 1) {
  const nlohmann::json r = nlohmann::json::parse(controller::test::short_request_json());
  const nlohmann::json sc = {
      {"method", "formation3d"},
      {"name", "two-orbit-closed-loop"},
      {"seed", seed},
      {"maneuver", r},
      {"truth", {{"gravity", "egm96:10x10"}, {"atmosphere", "nrlmsise00"}, {"space_weather", "constant"}}},
      {"od", {{"position_sigma_m", 1.0}, {"velocity_sigma_m_s", 1e-3}}},
      {"controller", {{"replan_interval_orbits", 0.5}, {"final_coast_orbits", 0.75}}}};
  return sc.dump();
}

}  // namespace dragfleet::sim::test_support
