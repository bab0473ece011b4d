// The daemon's real "phasing" runner: a cycle of three satellites just deployed (sim/fleet_simulator.hpp's
// deployment) produces high-drag windows, predictions from the cycle epoch, a slot per satellite, the relative state
// and the control authority for the endpoints; bad configuration is a failed outcome with a message, not a crash.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "astro/core/constants.hpp"
#include "services/daemon/phasing_cycle_runner.hpp"
#include "sim/fleet_simulator.hpp"

using namespace dragfleet;

namespace {
service::FleetCycleRequest deployed_fleet() {
  std::ostringstream doc;
  doc << R"({"epoch": "2016-06-22T00:00:00Z", "orbit": {"altitude_km": 400},
             "fleet": {"satellites": 3, "bc_low_kg_m2": 90, "bc_high_kg_m2": 30},
             "deployment": {"pattern": "uniform", "total_spread_m_s": 0.05}})";
  const sim::Scenario s = sim::parse_scenario(doc.str(), "test");
  std::mt19937_64 rng(1);
  service::FleetCycleRequest r;
  r.fleet = "test";
  r.method = "phasing";
  r.cycle_epoch = s.epoch + 3600.0;
  for (const auto& od : sim::deployment_states(s, rng)) {
    r.satellites.push_back({od.id, 5.0, 90.0, 30.0, nullptr, {}});
    r.od.push_back(od);
  }
  r.slots.kind = service::SlotPlanKind::kFixed;
  r.slots.spacing_deg = 10.0;
  r.settings = {{"horizon_days", 80}, {"annealing_iterations", 50000}};
  return r;
}
}  // namespace

// Issue 24: the three satellites an hour after deployment are metres apart: the plan is stored with a warning and
// the pairs, epochs and distances (outputs.details.close_approaches, details.warnings).
TEST(PhasingCycleRunner, APlanOfSatellitesStillTogetherWarnsOfTheirCloseApproaches) {
  service::PhasingCycleRunner runner(std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt");
  service::NullJobControl control;
  const service::CycleOutcome out = runner.run(deployed_fleet(), control);
  ASSERT_EQ(out.status, service::CycleStatus::kSucceeded) << out.message;
  const auto& ca = out.details["close_approaches"];
  EXPECT_EQ(ca["threshold_m"], 1000.0);
  EXPECT_EQ(ca["pair_minima"].size(), 3u);
  ASSERT_EQ(ca["approaches"].size(), 3u);
  for (const auto& a : ca["approaches"]) {
    EXPECT_LT(a["distance_m"].get<double>(), 1000.0);
    EXPECT_EQ(a["satellites"].size(), 2u);
  }
  ASSERT_EQ(out.details["warnings"].size(), 1u);
  EXPECT_NE(out.message.find("close approaches: 3 below 1000 m"), std::string::npos) << out.message;
}

TEST(PhasingCycleRunner, PlansRealWindowsFromOd) {
  service::PhasingCycleRunner runner(std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt");
  service::NullJobControl control;
  const service::FleetCycleRequest req = deployed_fleet();
  const service::CycleOutcome out = runner.run(req, control);
  ASSERT_EQ(out.status, service::CycleStatus::kSucceeded) << out.message;
  ASSERT_EQ(out.commands.size(), 3u);
  std::size_t windows = 0;
  for (const auto& c : out.commands) {
    for (const auto& w : c.windows) {
      EXPECT_GE(w.start, req.cycle_epoch);
      EXPECT_LT(w.start, w.end);
      ++windows;
    }
  }
  EXPECT_GT(windows, 0u);
  ASSERT_EQ(out.predictions.size(), 3u);
  EXPECT_EQ(out.predictions.front().theta.front().t, req.cycle_epoch);
  EXPECT_EQ(out.details["slot_assignment"].size(), 2u);
  EXPECT_EQ(out.details["relative_state"]["satellites"].size(), 3u);
  EXPECT_TRUE(out.details.contains("control_authority"));
  ASSERT_TRUE(out.phasing_time_s.has_value());
  EXPECT_GT(*out.phasing_time_s, 0.0);
}

TEST(PhasingCycleRunner, BadConfigurationIsAFailedOutcome) {
  service::PhasingCycleRunner runner(std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt");
  service::NullJobControl control;
  service::FleetCycleRequest req = deployed_fleet();
  req.satellites[1].bc_high_kg_m2 = 0.0;
  const auto out = runner.run(req, control);
  EXPECT_EQ(out.status, service::CycleStatus::kFailed);
  EXPECT_NE(out.message.find("bc_high"), std::string::npos) << out.message;
  service::PhasingCycleRunner missing("/nonexistent/space-weather.txt");
  EXPECT_THROW(missing.run(deployed_fleet(), control), DataUnavailable);
}

// The settings of the fractional controller (fractional duties, the pair filter, the reference's time costed in
// the slot assignment, the pairs' low-drag drift) reach the controller: a cycle plans with them, and a weight out of range is refused naming
// the setting (an exception, which the cycle executor turns into a failed cycle with the plan in force kept).
TEST(PhasingCycleRunner, FractionalControllerSettings) {
  service::PhasingCycleRunner runner(std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt");
  service::NullJobControl control;
  service::FleetCycleRequest req = deployed_fleet();
  req.settings["planner"] = "fractional_duty";
  req.settings["state_filter"] = true;
  req.settings["reference_time_weight"] = 100.0;
  req.settings["low_drag_differential"] = true;
  req.settings["keep_target_turn"] = true;
  const service::CycleOutcome out = runner.run(req, control);
  ASSERT_EQ(out.status, service::CycleStatus::kSucceeded) << out.message;
  ASSERT_EQ(out.commands.size(), 3u);
  ASSERT_TRUE(out.phasing_time_s.has_value());
  req.settings["reference_time_weight"] = -1.0;
  try {
    (void)runner.run(req, control);
    ADD_FAILURE() << "a negative reference_time_weight was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("reference_time_weight"), std::string::npos) << e.what();
  }
}

// keep_target_turn through the daemon: the next cycle continues from the campaign state stored with the plan in
// force, which carries each satellite's state and target - without them a kept target would be computed from zeros
// (the reference's own angle). Reference: the controller's own targets of the first cycle; the second cycle at the
// same epoch and OD keeps them to 1e-9 rad.
TEST(PhasingCycleRunner, KeptTurnsSurviveTheStoredWarmStart) {
  service::PhasingCycleRunner runner(std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt");
  service::NullJobControl control;
  service::FleetCycleRequest req = deployed_fleet();
  req.settings["planner"] = "switching_feedback";
  req.settings["keep_target_turn"] = true;
  req.settings["release_unreachable_turn"] = true;
  const service::CycleOutcome first = runner.run(req, control);
  ASSERT_EQ(first.status, service::CycleStatus::kSucceeded) << first.message;
  ASSERT_TRUE(first.campaign_state.has_value());
  req.campaign_state = first.campaign_state;
  const service::CycleOutcome second = runner.run(req, control);
  ASSERT_EQ(second.status, service::CycleStatus::kSucceeded) << second.message;
  EXPECT_EQ(second.details["continued_campaign"], true);
  const auto& a = (*first.campaign_state)["plan_in_force"]["satellites"];
  const auto& b = (*second.campaign_state)["plan_in_force"]["satellites"];
  ASSERT_EQ(a.size(), b.size());
  std::size_t checked = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i]["id"], b[i]["id"]);
    if (a[i]["is_reference"].get<bool>()) continue;
    EXPECT_NEAR(b[i]["target_theta_rad"].get<double>(), a[i]["target_theta_rad"].get<double>(), 1e-9) << a[i]["id"];
    EXPECT_EQ(b[i]["turn_releases"].get<int>(), 0) << a[i]["id"];
    ++checked;
  }
  EXPECT_EQ(checked, 2u);
}

// A stored campaign state this version cannot read does not stop the fleet for good: the cycle plans as a new
// campaign and says so in its message and details.
TEST(PhasingCycleRunner, AnUnreadableCampaignStateStartsAFreshCampaignAndSaysSo) {
  service::PhasingCycleRunner runner(std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt");
  service::NullJobControl control;
  service::FleetCycleRequest req = deployed_fleet();
  req.campaign_state = nlohmann::json{{"version", 99}};
  const service::CycleOutcome out = runner.run(req, control);
  ASSERT_EQ(out.status, service::CycleStatus::kSucceeded) << out.message;
  EXPECT_EQ(out.details["continued_campaign"], false);
  EXPECT_TRUE(out.details.contains("campaign_state_reset"));
  EXPECT_NE(out.message.find("new campaign"), std::string::npos) << out.message;
}

// Issue 24: a fleet whose settings uplink at contacts gets, per satellite, the contact its commands go up at
// (details.uplink: station, rise, set, effective on a whole second after the cycle epoch), and its stored commands
// are what it flies: nothing before its upload ends (no commands were on board). Without the deployment's stations
// the cycle fails with a message.
// Issue 24: blackouts from the fleet settings (a rule and an operator window) are served per satellite in
// details.blackouts, and no command window overlaps one of them.
TEST(PhasingCycleRunner, BlackoutsAreServedAndNoCommandWindowOverlapsOne) {
  const std::string sw = std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt";
  service::FleetCycleRequest req = deployed_fleet();
  const std::string first = req.od.front().id;
  req.settings["blackout_rules"] = {"no_high_drag_in_eclipse"};
  req.settings["blackout_windows"] = {{{"satellite", first},
                                       {"start", (req.cycle_epoch + 7200.0).to_iso8601_utc(0)},
                                       {"end", (req.cycle_epoch + 5.0 * 3600.0).to_iso8601_utc(0)}}};
  service::NullJobControl control;
  const service::CycleOutcome out = service::PhasingCycleRunner(sw).run(req, control);
  ASSERT_EQ(out.status, service::CycleStatus::kSucceeded) << out.message;
  const auto& b = out.details.at("blackouts");
  EXPECT_EQ(b.at("rules"), nlohmann::json::array({"no_high_drag_in_eclipse"}));
  EXPECT_EQ(b.at("drag_mode"), "low");
  const auto& sats = b.at("satellites");
  ASSERT_EQ(sats.size(), req.od.size());
  std::size_t windows = 0;
  for (const auto& cmds : out.commands) {
    bool operator_window = false;
    for (const auto& x : sats.at(cmds.satellite)) {
      const astro::Epoch start = astro::Epoch::parse_iso8601(x.at("start").get<std::string>());
      const astro::Epoch end = astro::Epoch::parse_iso8601(x.at("end").get<std::string>());
      operator_window |= x.at("reason") == "operator";
      for (const auto& w : cmds.windows) {
        ++windows;
        EXPECT_FALSE(w.start < end && start < w.end) << cmds.satellite << " " << x.dump();
      }
    }
    EXPECT_EQ(operator_window, cmds.satellite == first) << cmds.satellite;
  }
  EXPECT_GT(windows, 0u);
  // The near-contact rule needs the deployment's stations.
  req.settings["no_high_drag_near_contact_min"] = 10.0;
  const service::CycleOutcome refused = service::PhasingCycleRunner(sw).run(req, control);
  EXPECT_EQ(refused.status, service::CycleStatus::kFailed);
  EXPECT_NE(refused.message.find("ground stations"), std::string::npos) << refused.message;
}

TEST(PhasingCycleRunner, UplinkAtContactsServesEachSatellitesContactAndFliesNothingBeforeIt) {
  const std::string sw = std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt";
  service::FleetCycleRequest req = deployed_fleet();
  req.settings["uplink_at_contacts"] = true;
  req.settings["uplink_latency_min"] = 20.0;
  service::NullJobControl control;
  const service::CycleOutcome refused = service::PhasingCycleRunner(sw).run(req, control);
  EXPECT_EQ(refused.status, service::CycleStatus::kFailed);
  EXPECT_NE(refused.message.find("ground stations"), std::string::npos) << refused.message;
  const controller::GroundStation svalbard{"Svalbard", 78.23 * astro::constants::kDegToRad,
                                           15.41 * astro::constants::kDegToRad, 0.0, 5.0 * astro::constants::kDegToRad};
  const service::CycleOutcome out = service::PhasingCycleRunner(sw, {svalbard}).run(req, control);
  ASSERT_EQ(out.status, service::CycleStatus::kSucceeded) << out.message;
  const auto& sats = out.details.at("uplink").at("satellites");
  ASSERT_EQ(sats.size(), req.od.size());
  for (const auto& cmds : out.commands) {
    const auto& u = sats.at(cmds.satellite);
    ASSERT_FALSE(u.at("missed").get<bool>()) << cmds.satellite;
    EXPECT_EQ(u.at("station"), "Svalbard");
    const astro::Epoch effective = astro::Epoch::from_tai_parts(u.at("effective_tai").at(0).get<std::int64_t>(),
                                                                u.at("effective_tai").at(1).get<double>());
    EXPECT_EQ(effective.tai_fraction_seconds(), 0.0);
    EXPECT_GE(effective - req.cycle_epoch, 20.0 * 60.0 + 60.0);
    EXPECT_LE(effective, astro::Epoch::parse_iso8601(u.at("set").get<std::string>()));
    for (const auto& w : cmds.windows) EXPECT_GE(w.start, effective) << cmds.satellite;
  }
}
