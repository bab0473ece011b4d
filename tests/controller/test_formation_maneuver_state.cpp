// controller/formation_maneuver_state: the carried state of a closed-loop formation maneuver as JSON. Reference:
// its own exact round trip (the daemon continues a maneuver from the stored state, as for
// controller/phasing_campaign_state), and refusals that name the member.
#include <gtest/gtest.h>

#include "controller/formation_maneuver_state.hpp"
#include "controller/json_reader.hpp"
#include "formation_test_support.hpp"

namespace dragfleet::controller {
namespace {

TEST(FormationManeuverState, JsonRoundTripIsExact) {
  const FormationStart& start = test::short_start();
  ASSERT_TRUE(start.ok) << start.message;
  FormationManeuverState s = start.state;
  s.replans = 3;
  s.failed_replans = 1;
  s.last_status = "failed_kept";
  s.last_message = "re-plan infeasible";
  const std::string text = formation_state_to_json(s).dump();
  const FormationManeuverState back = formation_state_from_json(nlohmann::json::parse(text));
  EXPECT_EQ(formation_state_to_json(back).dump(), text);  // bit-identical through text
  EXPECT_EQ(back.final_epoch, s.final_epoch);
  EXPECT_EQ(back.plan.start, s.plan.start);
  EXPECT_EQ(back.request_json, s.request_json);
  ASSERT_EQ(back.plan.trajectory.mesh().intervals(), s.plan.trajectory.mesh().intervals());
  for (double t = 0.0; t <= s.plan.trajectory.final_time(); t += 97.0) {
    EXPECT_EQ((back.plan.trajectory.state(t) - s.plan.trajectory.state(t)).cwiseAbs().maxCoeff(), 0.0) << t;
    EXPECT_EQ((back.plan.trajectory.control(t) - s.plan.trajectory.control(t)).cwiseAbs().maxCoeff(), 0.0) << t;
  }
  EXPECT_EQ(back.plan.model.density.A_kg_m3, s.plan.model.density.A_kg_m3);
  EXPECT_EQ(back.plan.model.chief_aero.inverse_beta_cos, s.plan.model.chief_aero.inverse_beta_cos);
  EXPECT_EQ(back.replans, 3);
  EXPECT_EQ(back.last_status, "failed_kept");
}

TEST(FormationManeuverState, RefusalsNameTheMember) {
  const FormationStart& start = test::short_start();
  ASSERT_TRUE(start.ok) << start.message;
  nlohmann::json j = formation_state_to_json(start.state);
  j["plan"].erase("start");
  try {
    (void)formation_state_from_json(j);
    FAIL() << "accepted a state without plan.start";
  } catch (const OptionsError& e) {
    EXPECT_EQ(e.path(), "formation_state.plan.start");
  }
  j = formation_state_to_json(start.state);
  j["plan"]["trajectory"]["states"][0]["values"].erase(0);
  try {
    (void)formation_state_from_json(j);
    FAIL() << "accepted a truncated matrix";
  } catch (const OptionsError& e) {
    EXPECT_EQ(e.path(), "formation_state.plan.trajectory.states[0].values");
  }
}

}  // namespace
}  // namespace dragfleet::controller
