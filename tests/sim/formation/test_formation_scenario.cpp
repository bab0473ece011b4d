// sim/formation/formation_scenario: the strict reader of the closed-loop formation scenarios. Reference: the
// bundled files parse to what they say; unknown keys, bad values and unknown cases are refused naming the key.
#include <gtest/gtest.h>

#include "formation_sim_support.hpp"

namespace dragfleet::sim {
namespace {

TEST(FormationScenario, TheBundledTraubCasesParse) {
  for (const char* name : {"traub-1-closed-loop", "traub-2-closed-loop", "traub-3-closed-loop"}) {
    const std::string text = test_support::bundled_formation_text(name);
    ASSERT_TRUE(is_formation_scenario(text)) << name;
    const FormationScenario s = parse_formation_scenario(text, name);
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.truth_gravity, "egm96:10x10");
    EXPECT_EQ(s.controller.replan_interval_orbits, 2.0);
    EXPECT_TRUE(s.closed_loop);
    EXPECT_EQ(planner3d::parse_maneuver_request(s.request_json).name, std::string(name).substr(0, 7));
  }
  EXPECT_FALSE(is_formation_scenario(test_support::read_text(std::string(DRAGFLEET_SOURCE_DIR) +
                                                             "/sim/scenarios/smoke.json")));
}

TEST(FormationScenario, RefusalsNameTheKey) {
  auto path_of = [](const std::string& text) {
    try {
      (void)parse_formation_scenario(text, "t.json");
    } catch (const ScenarioError& e) {
      return e.path();
    }
    return std::string("<accepted>");
  };
  EXPECT_EQ(path_of(R"({"method": "formation3d", "maneuver": "traub-9"})"), "maneuver");
  EXPECT_EQ(path_of(R"({"method": "formation3d", "maneuver": "traub-1", "od": {"sigma_m": 1}})"), "od.sigma_m");
  EXPECT_EQ(path_of(R"({"method": "formation3d", "maneuver": "traub-1", "controller": {"replan_every": 1}})"),
            "controller.replan_every");
  EXPECT_EQ(path_of(R"({"method": "formation3d", "maneuver": "traub-1", "truth": {"gravity": "egm2008"}})"),
            "truth.gravity");
  EXPECT_EQ(path_of(R"({"method": "formation3d", "maneuver": "traub-1", "extra": 1})"), "extra");
  EXPECT_EQ(path_of(R"({"method": "formation3d", "maneuver": "traub-1", "controller": {"closed_loop": 1}})"),
            "controller.closed_loop");
  const FormationScenario s = parse_formation_scenario(test_support::short_formation_scenario_text(), "short");
  EXPECT_EQ(s.controller.replan_interval_orbits, 0.5);
  EXPECT_EQ(planner3d::parse_maneuver_request(s.request_json).name, "two-orbit");
}

}  // namespace
}  // namespace dragfleet::sim
