// Scenario files: the bundled ones parse; bad files are refused with the offending key named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "controller/phasing_options_codec.hpp"
#include "sim/formation/formation_scenario.hpp"
#include "sim/scenario.hpp"

using namespace dragfleet::sim;

namespace {
std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
const char* kMinimal = R"({"epoch": "2016-06-22T00:00:00Z", "fleet": {"satellites": 4, "bc_low_kg_m2": 60, "bc_high_kg_m2": 20}})";

void expect_error_naming(const std::string& doc, const std::string& key) {
  try {
    parse_scenario(doc, "test.json");
    FAIL() << "accepted: " << doc;
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(Scenario, BundledScenariosParse) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(DRAGFLEET_SOURCE_DIR) + "/sim/scenarios")) {
    if (e.path().extension() != ".json") continue;
    const std::string text = read(e.path());
    if (text.find("\"method\": \"lqr\"") != std::string::npos) continue;  // LQR cases: sim/lqr
    if (is_formation_scenario(text)) continue;  // formation maneuvers: tests/sim/formation
    EXPECT_NO_THROW(parse_scenario(text, e.path().filename().string())) << e.path();
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(Scenario, DefaultsAndDerivedBallistics) {
  const Scenario s = parse_scenario(kMinimal, "minimal");
  EXPECT_EQ(s.satellites, 4);
  EXPECT_EQ(s.days, 30);
  const Scenario t = parse_scenario(
      R"({"epoch": "2017-01-01T00:00:00Z", "fleet": {"satellites": 3, "mass_kg": 4.9, "cd": 2.2, "area_low_m2": 0.0371, "area_high_m2": 0.225}})",
      "areas");
  EXPECT_NEAR(t.bc_low_kg_m2, 4.9 / (2.2 * 0.0371), 1e-12);
  EXPECT_NEAR(t.bc_high_kg_m2, 4.9 / (2.2 * 0.225), 1e-12);
}

TEST(Scenario, BadFilesNameTheKey) {
  expect_error_naming(R"({"epoch": "2016-06-22T00:00:00Z", "fleet": {"satellites": 4, "bc_low_kg_m2": 60, "bc_high_kg_m2": 20}, "colour": 1})", "colour");
  expect_error_naming(R"({"epoch": "2016-06-22T00:00:00Z", "fleet": {"satellites": 4, "bc_low_kg_m2": 60, "bc_high_kg_m2": 20, "mass_kg": -5}})", "fleet.mass_kg");
  expect_error_naming(R"({"epoch": "2016-02-30T00:00:00Z", "fleet": {"satellites": 4, "bc_low_kg_m2": 60, "bc_high_kg_m2": 20}})", "epoch");
  expect_error_naming(R"({"fleet": {"satellites": 4, "bc_low_kg_m2": 60, "bc_high_kg_m2": 20}})", "epoch");
  expect_error_naming(R"({"epoch": "2016-06-22T00:00:00Z", "fleet": {"satellites": 4, "bc_low_kg_m2": 20, "bc_high_kg_m2": 60}})", "bc_high_kg_m2");
  expect_error_naming(R"({"epoch": "2016-06-22T00:00:00Z", "fleet": {"satellites": 5, "bc_low_kg_m2": 60, "bc_high_kg_m2": 20}, "controller": {"slots": {"kind": "custom", "angles_deg": [10, 20]}}})", "angles_deg");
  expect_error_naming(R"({"epoch": "2016-06-22T00:00:00Z", "fleet": {"satellites": 4, "bc_low_kg_m2": 60, "bc_high_kg_m2": 20}, "truth": {"atmosphere": "jb2008"}})", "truth.atmosphere");
  expect_error_naming("{not json", "not valid JSON");
}

// Every key a shipped phasing scenario gives its controller is accepted by the daemon's fleet settings and reaches
// the campaign: the scenario's options, encoded as `simulate --against` sends them and decoded by the codec the
// daemon validates settings with (controller/phasing_options_codec.hpp), are the same options (the encoding of the
// decoded options equals the sent document, key for key).
TEST(Scenario, EveryShippedControllerBlockReachesTheDaemonsCodecUnchanged) {
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(DRAGFLEET_SOURCE_DIR) + "/sim/scenarios")) {
    const std::string text = read(e.path());
    if (text.find("\"method\": \"lqr\"") != std::string::npos) continue;
    if (is_formation_scenario(text)) continue;
    const Scenario s = parse_scenario(text, e.path().filename().string());
    const nlohmann::json settings = dragfleet::controller::encode_phasing_options(s.campaign);
    EXPECT_EQ(dragfleet::controller::encode_phasing_options(dragfleet::controller::decode_phasing_options(settings)),
              settings)
        << e.path();
    ++checked;
  }
  EXPECT_GE(checked, 5);  // smoke, bc-lesson, flock2p, flock3p, sin-105
}

TEST(Scenario, TheControllerBlockRefusesRemovedAndMisplacedOptions) {
  const std::string base = R"({"epoch": "2016-06-22T00:00:00Z", "fleet": {"satellites": 4, "bc_low_kg_m2": 60,
      "bc_high_kg_m2": 20}, "controller": )";
  for (const auto& [block, key] : std::vector<std::pair<std::string, std::string>>{
           {R"({"plan_continuity": true})", "controller.plan_continuity"},
           {R"({"switching_feedback": true})", "controller.switching_feedback"},
           {R"({"planner": "fractional_duty", "reference_duty": 0.2})", "controller.reference_duty"},
           {R"({"seed": 3})", "controller.seed"}}) {
    try {
      (void)parse_scenario(base + block + "}", "t.json");
      ADD_FAILURE() << "accepted " << block;
    } catch (const ScenarioError& err) {
      EXPECT_EQ(err.path(), key) << err.what();
    }
  }
}

// Found by tests/fuzz/fuzz_scenario: a number beyond double range (1e999) escaped the reader as the JSON
// library's out_of_range exception; it is a refused document like any other malformed one.
TEST(Scenario, ANumberBeyondDoubleRangeIsARefusedDocument) {
  EXPECT_THROW((void)parse_scenario(R"({"epoch": 1e999})", "overflow.json"), ScenarioError);
}
