// One controller in production: the closed loop through a real dragfleetd (its phasing runner, its SQLite
// campaign state, its command API) gives the in-process result exactly - the same daily truth, commands, BC
// estimates and summary - for smoke and bc-lesson (here, label "integration") and flock2p (label "scenario"); and
// a daemon killed with SIGKILL and restarted every 7 cycles continues the same campaign: the bc-lesson loop ends
// bit for bit as without kills. Reference: the in-process run of the same scenario and seed (an independent code
// path only in the transport: JSON over HTTP, SQLite, the command store).
#include <gtest/gtest.h>

#include <memory>

#include "daemon_process.hpp"
#include "scenario_loader.hpp"
#include "services/cli/daemon_phasing_controller.hpp"
#include "sim/fleet_simulator.hpp"
#include "sim/simulation_output.hpp"

namespace {

using namespace dragfleet;
using namespace dragfleet::testing;

/// A dragfleetd on a temporary database with an operator token.
struct Daemon {
  TempDir dir;
  std::string db = dir.file("dragfleet.db");
  std::string token = create_token(db, "operator");
  DaemonProcess process{db, dir.path().string()};
  Daemon() { process.start(); }
  client::HttpClient client() { return client::HttpClient("127.0.0.1", process.port(), token, 120.0); }
};

/// The daemon's link, killing the daemon with SIGKILL and starting it again on the same database before every
/// `kill_every`-th cycle (0: never).
class RestartingLink final : public sim::PhasingCampaignLink {
 public:
  RestartingLink(Daemon& daemon, int kill_every)
      : daemon_(daemon), link_(daemon.client(), "parity"), kill_every_(kill_every) {}
  std::string name() const override { return link_.name(); }
  void configure(const std::vector<controller::PhasingSatelliteConfig>& fleet, const std::vector<double>& slots_rad,
                 const controller::PhasingCampaignOptions& options) override {
    link_.configure(fleet, slots_rad, options);
  }
  controller::PhasingCyclePlan run_cycle(const astro::Epoch& epoch, const std::vector<estimator::SatelliteOd>& od) override {
    if (kill_every_ > 0 && cycles_ > 0 && cycles_ % kill_every_ == 0) {
      daemon_.process.kill9();
      daemon_.process.start();
      link_.reconnect(daemon_.client());
      ++restarts_;
    }
    ++cycles_;
    return link_.run_cycle(epoch, od);
  }
  int restarts() const { return restarts_; }

 private:
  Daemon& daemon_;
  cli::DaemonPhasingController link_;
  int kill_every_;
  int cycles_ = 0;
  int restarts_ = 0;
};

nlohmann::json without_cpu(const sim::SimulationSummary& s) {
  nlohmann::json j = sim::summary_json(s);
  j.erase("controller_cpu_s_per_cycle");
  return j;
}

/// Every cycles.csv column but cpu_s (the interval, the authority the closed loop sees and the re-entry included:
/// the daemon serves them in the plan's details, the against-run reads them back).
std::string cycles_without_cpu(sim::SimulationResult r) {
  for (auto& c : r.cycles) c.cpu_s = 0.0;
  return sim::cycles_csv(r);
}

/// In process and through the daemon (with kills every `kill_every` cycles): every output equal.
/// `planner` (empty: the scenario's) is set in the scenario's controller block before it is read.
void expect_parity(const std::string& scenario, int kill_every, int expected_restarts,
                   const std::string& space_weather_forecast = "file", const std::string& planner = "") {
  sim::Scenario s = sim::test_support::bundled_scenario(scenario);
  if (!planner.empty()) {
    nlohmann::json j = nlohmann::json::parse(
        sim::test_support::read_text(std::string(DRAGFLEET_SOURCE_DIR) + "/sim/scenarios/" + scenario + ".json"));
    j["controller"]["planner"] = planner;
    s = sim::parse_scenario(j.dump(), scenario);
  }
  s.campaign.space_weather_forecast = space_weather_forecast;
  const sim::SimulationResult in_process = sim::run_phasing_simulation(s, sim::test_support::cssi());
  Daemon daemon;
  RestartingLink link(daemon, kill_every);
  const sim::SimulationResult through = sim::run_phasing_simulation(s, sim::test_support::cssi(), 0, std::nullopt, {}, &link);
  EXPECT_EQ(link.restarts(), expected_restarts);
  ASSERT_TRUE(in_process.summary.phased) << sim::summary_json(in_process.summary).dump(2);
  EXPECT_EQ(without_cpu(through.summary), without_cpu(in_process.summary));
  EXPECT_EQ(sim::daily_csv(through), sim::daily_csv(in_process));  // truth, slots, BC estimates per day
  EXPECT_EQ(sim::commands_csv(through), sim::commands_csv(in_process));
  EXPECT_EQ(cycles_without_cpu(through), cycles_without_cpu(in_process));
  // The BC estimates moved off the prior: the daemon learnt them from its own stored campaign.
  bool learnt = false;
  for (const auto& d : through.daily) learnt = learnt || d.bc_high_estimate_kg_m2 != s.bc_high_kg_m2;
  EXPECT_EQ(learnt, s.campaign.bc_estimation);
  // ... and serves them: estimate-history shows them changing over the campaign, control-authority gives the
  // estimated and the prior values apart.
  client::HttpClient api = daemon.client();
  const nlohmann::json history = nlohmann::json::parse(api.get("/api/v1/fleets/parity/estimate-history").body);
  ASSERT_EQ(history["plans"].size(), in_process.cycles.size()) << history.dump().substr(0, 300);
  const auto& first = history["plans"].front()["bc_estimates"];
  const auto& last = history["plans"].back()["bc_estimates"];
  ASSERT_EQ(first.size(), static_cast<std::size_t>(s.satellites));
  EXPECT_EQ(first[0]["source"], "prior");
  EXPECT_EQ(last[0]["source"], "estimated");
  EXPECT_NE(last[0]["bc_high_kg_m2"], first[0]["bc_high_kg_m2"]);
  EXPECT_EQ(last[0]["prior_bc_high_kg_m2"], s.bc_high_kg_m2);
  const nlohmann::json authority = nlohmann::json::parse(api.get("/api/v1/fleets/parity/control-authority").body);
  EXPECT_EQ(authority["bc_estimates"], last) << authority.dump().substr(0, 300);
  // Every stored state says where it came from, and each cycle's plan says which source it read.
  const nlohmann::json plan = nlohmann::json::parse(api.get("/api/v1/fleets/parity/plans/1").body);
  const nlohmann::json& relative = plan["outputs"]["details"]["relative_state"]["satellites"];
  ASSERT_FALSE(relative.empty()) << plan.dump().substr(0, 300);
  const std::string sat = relative[0]["satellite"].get<std::string>();
  const std::string expected_source = s.od_is_tle(sat) ? "tle" : "gps";
  EXPECT_EQ(relative[0]["od_source"], expected_source);
  const nlohmann::json states =
      nlohmann::json::parse(api.get("/api/v1/fleets/parity/satellites/" + sat + "/states?limit=1000").body);
  ASSERT_FALSE(states["states"].empty()) << states.dump().substr(0, 300);
  for (const auto& v : states["states"]) EXPECT_EQ(v["od_source"], expected_source);
  // Uplink at contacts: satellites uplinked at contacts every cycle, and the plan in force says where.
  EXPECT_EQ(through.summary.uplink_at_contacts, s.campaign.uplink.enabled);
  if (s.campaign.uplink.enabled) {
    EXPECT_GE(through.summary.uplinks, static_cast<int>(in_process.cycles.size()));
    const nlohmann::json uplink = nlohmann::json::parse(api.get("/api/v1/fleets/parity/uplink").body);
    ASSERT_EQ(uplink["uplink"]["satellites"].size(), static_cast<std::size_t>(s.satellites)) << uplink.dump();
    for (const auto& [id, u] : uplink["uplink"]["satellites"].items()) {
      if (!u["missed"].get<bool>()) {
        EXPECT_FALSE(u["station"].get<std::string>().empty()) << id;
      }
    }
  }
  ::testing::Test::RecordProperty("phasing_time_days", std::to_string(through.summary.phasing_time_days));
  ::testing::Test::RecordProperty("max_overshoot_deg", std::to_string(through.summary.max_overshoot_deg));
}

TEST(DaemonParity, SmokeThroughTheDaemonIsTheInProcessRun) { expect_parity("smoke", 0, 0); }

TEST(DaemonParity, BcLessonThroughTheDaemonIsTheInProcessRun) { expect_parity("bc-lesson", 0, 0); }

// space_weather_forecast "persistence": the daemon issues the space weather as known at each cycle's epoch from its
// own file, as the in-process link does from the truth's history (astro/spaceweather/issued_space_weather.hpp).
TEST(DaemonParity, SmokeWithThePersistenceForecastThroughTheDaemonIsTheInProcessRun) {
  expect_parity("smoke", 0, 0, "persistence");
}

// Issue 23: smoke-tle's TLE-like OD posted marked tle (od_source), stored so, and read back by each cycle as TLE
// states, so the daemon's controller weighs them with the TLE noise model exactly as the in-process campaign does.
TEST(DaemonParity, SmokeTleThroughTheDaemonIsTheInProcessRun) { expect_parity("smoke-tle", 0, 0); }

// Issue 24: uplink at contacts (the daemon's [ground_stations] network, the bundled KSAT at 5 deg, is the
// scenario's): the daemon's campaign chooses the same contact for every satellite and cycle, so the truth flies
// the same on-board-then-new schedules; the plan in force serves its uplinks.
TEST(DaemonParity, SmokeUplinkThroughTheDaemonIsTheInProcessRun) { expect_parity("smoke-uplink", 0, 0); }

// Issue 24: the no-high-drag-in-eclipse rule. The daemon cuts the same shadow passes out of each plan and its
// stored campaign state carries each satellite's high-drag availability to the next cycle, so the next plan is
// planned with the same share of the authority as in process.
TEST(DaemonParity, SmokeEclipseThroughTheDaemonIsTheInProcessRun) { expect_parity("smoke-eclipse", 0, 0); }

// Issue 21: Planet's method (planner annealed_windows: the annealer's seeds, per-pair arrival, station keeping) in
// the daemon, killed every eight cycles: the stored campaign carries everything the next annealing needs.
TEST(DaemonParity, BcLessonWithPlanetsMethodAndKillsEveryEightCyclesEndsAsInProcess) {
  expect_parity("bc-lesson", 8, 7, "file", "annealed_windows");  // 60 cycles: kills before cycles 8, 16, ..., 56
}

TEST(DaemonParity, BcLessonWithTheDaemonKilledEverySevenCyclesEndsAsWithoutKills) {
  expect_parity("bc-lesson", 7, 8);  // 60 cycles: kills before cycles 7, 14, ..., 56
}

}  // namespace
