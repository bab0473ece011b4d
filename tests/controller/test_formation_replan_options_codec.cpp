// controller/formation_replan_options_codec: the one strict JSON form of the re-planning options. Reference: its
// own round trip; unknown keys and out-of-range values are refused naming the key's path.
#include <gtest/gtest.h>

#include "controller/formation_replan_options_codec.hpp"
#include "controller/json_reader.hpp"

namespace dragfleet::controller {
namespace {

TEST(FormationReplanOptionsCodec, RoundTripAndDefaults) {
  const FormationReplanOptions d = formation_replan_options_from_json(nlohmann::json::object());
  EXPECT_EQ(d.replan_interval_orbits, 2.0);
  EXPECT_EQ(d.final_coast_orbits, 1.0);
  FormationReplanOptions o;
  o.replan_interval_orbits = 0.5;
  o.final_coast_orbits = 1.5;
  o.intervals_per_orbit = 12;
  o.points_per_interval = 5;
  o.max_mesh_iterations = 2;
  o.max_cpu_time_s = 120.0;
  o.warmup_iterations = 10;
  o.refresh_models = false;
  o.terminal_tolerance_m = 2.5;
  const nlohmann::json j = formation_replan_options_to_json(o);
  EXPECT_EQ(formation_replan_options_to_json(formation_replan_options_from_json(j)), j);
}

TEST(FormationReplanOptionsCodec, RefusesUnknownKeysAndBadValues) {
  try {
    (void)formation_replan_options_from_json(nlohmann::json{{"replan_intervall_orbits", 1.0}}, "controller");
    FAIL();
  } catch (const OptionsError& e) {
    EXPECT_EQ(e.path(), "controller.replan_intervall_orbits");
  }
  try {
    (void)formation_replan_options_from_json(nlohmann::json{{"replan_interval_orbits", 0.0}}, "controller");
    FAIL();
  } catch (const OptionsError& e) {
    EXPECT_EQ(e.path(), "controller.replan_interval_orbits");
  }
  EXPECT_THROW((void)formation_replan_options_from_json(nlohmann::json{{"refresh_models", 1}}), OptionsError);
}

}  // namespace
}  // namespace dragfleet::controller
