// flock2p (45 satellites, 560 days) closed through a real dragfleetd equals the in-process run (label "scenario";
// the smoke and bc-lesson parity tests of test_daemon_parity.cpp run in the default suite).
#include <gtest/gtest.h>

#include "daemon_process.hpp"
#include "scenario_loader.hpp"
#include "services/cli/daemon_phasing_controller.hpp"
#include "sim/fleet_simulator.hpp"
#include "sim/simulation_output.hpp"

namespace {

using namespace dragfleet;
using namespace dragfleet::testing;

TEST(DaemonParity, Flock2pThroughTheDaemonIsTheInProcessRun) {
  const sim::Scenario s = sim::test_support::bundled_scenario("flock2p");
  const sim::SimulationResult in_process = sim::run_phasing_simulation(s, sim::test_support::cssi());
  TempDir dir;
  const std::string db = dir.file("dragfleet.db");
  const std::string token = create_token(db, "operator");
  DaemonProcess daemon(db, dir.path().string());
  daemon.start();
  cli::DaemonPhasingController link(client::HttpClient("127.0.0.1", daemon.port(), token, 600.0), "flock2p");
  const sim::SimulationResult through = sim::run_phasing_simulation(s, sim::test_support::cssi(), 0, std::nullopt, {}, &link);
  auto without_cpu = [](const sim::SimulationSummary& x) {
    nlohmann::json j = sim::summary_json(x);
    j.erase("controller_cpu_s_per_cycle");
    return j;
  };
  EXPECT_EQ(without_cpu(through.summary), without_cpu(in_process.summary));
  EXPECT_EQ(sim::daily_csv(through), sim::daily_csv(in_process));
  EXPECT_EQ(sim::commands_csv(through), sim::commands_csv(in_process));
  RecordProperty("phased", through.summary.phased ? "true" : "false");
  RecordProperty("phasing_time_days", std::to_string(through.summary.phasing_time_days));
}

}  // namespace
