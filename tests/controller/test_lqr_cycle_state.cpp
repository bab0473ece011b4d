// The LQR cycle's carried state as JSON (controller/lqr_cycle_state.hpp): exact both ways (doubles, epochs with
// sub-second fractions, the decay arc's angles), through text as dragfleetd stores it, and strict on the way in.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "controller/json_reader.hpp"
#include "controller/lqr_cycle_state.hpp"

namespace dragfleet::controller {
namespace {

using nlohmann::json;

LqrCycleState full_state() {
  LqrCycleState s;
  s.a0_m = 6800010.012345678;
  s.inclination_rad = 0.17453292519943295;
  s.reference_epoch = astro::Epoch::from_tai_parts(316'441'414, 0.123456789012345);
  s.last_cycle_epoch = astro::Epoch::from_tai_parts(316'441'414 + 86400 * 12, 0.987654321098765);
  s.cycles_planned = 13;
  LqrCycleState::DecayArc arc;
  arc.epoch = *s.last_cycle_epoch;
  arc.a_mean_chaser_m = 6799123.456789012;
  arc.a_mean_target_m = 6799133.000000001;
  arc.step_s = 600.0;
  arc.horizon_s = 86400.0;
  for (int j = 0; j <= 144; ++j) {
    arc.beta_chaser_rad.push_back(0.16514867741462683 + 1e-3 * std::sin(j));  // psi = atan(1/6) and above
    arc.beta_target_rad.push_back(1.5707963267948966 - 1e-3 * std::cos(j) * std::cos(j));
  }
  s.arc = arc;
  s.density_estimate = command_gen::lqr::NominalDensities{1.234567890123e-12, 9.87654321e-13};
  return s;
}

TEST(LqrCycleState, RoundTripIsExact) {
  for (const LqrCycleState& s : {LqrCycleState{}, full_state()}) {
    const json j = lqr_state_to_json(s);
    const LqrCycleState back = lqr_state_from_json(json::parse(j.dump()));  // through text, as stored
    EXPECT_TRUE(back == s) << j.dump();
    EXPECT_EQ(lqr_state_to_json(back), j);
  }
  const LqrCycleState s = full_state();
  const LqrCycleState back = lqr_state_from_json(json::parse(lqr_state_to_json(s).dump()));
  EXPECT_EQ(back.reference_epoch->tai_fraction_seconds(), 0.123456789012345);
  EXPECT_EQ(back.arc->beta_chaser_rad, s.arc->beta_chaser_rad);
  EXPECT_EQ(back.density_estimate->rho_target_kg_m3, 9.87654321e-13);
  // Any change is seen by the comparison the test relies on.
  LqrCycleState t = s;
  t.arc->beta_target_rad[77] = std::nextafter(t.arc->beta_target_rad[77], 2.0);
  EXPECT_FALSE(t == s);
}

TEST(LqrCycleState, DecodingIsStrictAndNamesThePath) {
  auto refused = [](json j, const std::string& path) {
    try {
      (void)lqr_state_from_json(j, "campaign_state", "plan 3");
      ADD_FAILURE() << "accepted " << j.dump();
    } catch (const OptionsError& e) {
      EXPECT_EQ(e.path(), path) << e.what();
    }
  };
  json j = lqr_state_to_json(full_state());
  json bad = j;
  bad["colour"] = 1;
  refused(bad, "campaign_state.colour");
  bad = j;
  bad["reference_epoch"]["tai_fraction_s"] = 1.0;
  refused(bad, "campaign_state.reference_epoch.tai_fraction_s");
  bad = j;
  bad["reference_epoch"].erase("tai_whole_s");
  refused(bad, "campaign_state.reference_epoch.tai_whole_s");
  bad = j;
  bad["arc"]["beta_target_rad"].erase(0);
  refused(bad, "campaign_state.arc.beta_target_rad");
  bad = j;
  bad["cycles_planned"] = 1.5;
  refused(bad, "campaign_state.cycles_planned");
  bad = j;
  bad["density_estimate"].erase("rho_chaser_kg_m3");
  refused(bad, "campaign_state.density_estimate.rho_chaser_kg_m3");
  // Tagged: another controller's state (a phasing campaign's, after a change of method) is not an LQR state.
  EXPECT_TRUE(is_lqr_state(j));
  bad = j;
  bad.erase("kind");
  EXPECT_FALSE(is_lqr_state(bad));
  refused(bad, "campaign_state.kind");
  EXPECT_FALSE(is_lqr_state(json{{"kind", "phasing"}, {"cycles_planned", 3}}));
  EXPECT_FALSE(is_lqr_state(json::array()));
}

}  // namespace
}  // namespace dragfleet::controller
