// The full closed-loop scenarios of the phasing issue (ctest label "scenario"; run with
// `ctest --test-dir build -L scenario`). Each asserts the acceptance of the issue and records its figures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenario_loader.hpp"
#include "sim/fleet_simulator.hpp"
#include "sim/simulation_output.hpp"

using namespace dragfleet;
using namespace dragfleet::sim;

namespace {
SimulationResult run_and_record(const std::string& name) {
  const Scenario s = test_support::bundled_scenario(name);
  SimulationResult r = run_phasing_simulation(s, test_support::cssi());
  std::ofstream(std::string("scenario-") + name + ".json") << summary_json(r.summary).dump(2) << "\n";
  return r;
}
}  // namespace

// Bands around the documented outcomes (docs/VALIDATION.md, sim / closed loop): a change of the controller that
// moves a scenario out of its band must say why in VALIDATION.md and move the band with it.
TEST(FullScenarios, Flock2pPhasesUnderMismatchAndStaysPhased) {
  const auto r = run_and_record("flock2p");
  EXPECT_TRUE(r.summary.phased) << summary_json(r.summary).dump(2);
  EXPECT_GE(r.summary.days_phased_at_end, 30.0);
  EXPECT_GE(r.summary.phasing_time_days, 320.0);  // documented: day 373 (ratio 2.10 to the 177.3-day bound)
  EXPECT_LE(r.summary.phasing_time_days, 430.0);
  EXPECT_LE(r.summary.final_max_slot_error_deg, 0.5);  // documented: 0.18 deg (tolerance 1 deg)
}

// Planet's method on flock2p (issue 21; documented for the scenario's seed 2016: day 335, 1.45 x the oracle 231.2 days,
// worst overshoot 4.1 deg).
TEST(FullScenarios, Flock2pWithPlanetsMethodPhasesUnderMismatch) {
  const auto r = run_and_record("flock2p-annealed");
  EXPECT_TRUE(r.summary.phased) << summary_json(r.summary).dump(2);
  EXPECT_GE(r.summary.days_phased_at_end, 30.0);
  EXPECT_LE(r.summary.phasing_time_days, 2.0 * r.summary.oracle_lower_bound_days);
  EXPECT_LE(r.summary.final_max_slot_error_deg, 1.0);
}

TEST(FullScenarios, Flock3pPhasesThroughStationKeeping) {
  const auto r = run_and_record("flock3p");
  EXPECT_TRUE(r.summary.phased) << summary_json(r.summary).dump(2);
  EXPECT_GE(r.summary.days_phased_at_end, 30.0);
  EXPECT_LE(r.summary.final_max_slot_error_deg, 1.0);
}

// sin-105 reaches every slot to 0.1 deg by day 100 and holds the whole fleet there for at least 30 days; its station
// keeping is marginal at that box (with the scenario's seed four satellites drift to 0.16 deg from day 142, with
// seed 106 the fleet stays phased to day 150: docs/VALIDATION.md), so the band is on the arrival, the hold and the
// final error rather than on staying inside to the last day.
TEST(FullScenarios, Sin105SpreadsAllSatellites) {
  const auto r = run_and_record("sin-105");
  ASSERT_GE(r.summary.first_phased_day, 0.0) << summary_json(r.summary).dump(2);
  EXPECT_LE(r.summary.first_phased_day, 100.0);  // Sin, Arcak & Packard: 71 days; documented: day 99
  EXPECT_GE(r.summary.longest_phased_days, 30.0);
  EXPECT_LE(r.summary.final_max_slot_error_deg, 0.25);
}
