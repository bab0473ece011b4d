// The closed loop in CI: the smoke scenario (4 satellites, 30 days, truth models differing from the controller's)
// reaches and keeps its slots; the same seed gives the same result; and Planet's lesson (Foster et al. 2017,
// Fig. 11-12): under a 50 % authority shortfall the controller without ballistic-coefficient estimation overshoots
// its slots, with the estimation it does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "astro/core/errors.hpp"
#include "astro/core/parallel_for.hpp"
#include "astro/spaceweather/space_weather.hpp"
#include "scenario_loader.hpp"
#include "sim/fleet_simulator.hpp"
#include "sim/simulation_output.hpp"

using namespace dragfleet;
using namespace dragfleet::sim;

namespace {
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
}

TEST(SmokeClosedLoop, PhasesAndStaysPhased) {
  const Scenario s = test_support::bundled_scenario("smoke");
  const SimulationResult r = run_phasing_simulation(s, test_support::cssi());
  const auto& sum = r.summary;
  EXPECT_TRUE(sum.phased) << summary_json(sum).dump(2);
  EXPECT_LE(sum.final_max_slot_error_deg, s.campaign.slot_tolerance_rad * kRadToDeg);
  EXPECT_LE(sum.final_max_rate_error_deg_per_day, s.campaign.rate_tolerance_rad_s * kRadToDeg * 86400.0);
  EXPECT_GE(sum.days_phased_at_end, 5.0);
  EXPECT_EQ(sum.cycles, s.days);
  EXPECT_EQ(sum.cycles_failed, 0);
  EXPECT_GT(sum.lower_bound_days, 0.0);
  EXPECT_GT(sum.altitude_loss_km_max, 0.0);
  RecordProperty("phasing_time_days", std::to_string(sum.phasing_time_days));
  RecordProperty("lower_bound_days", std::to_string(sum.lower_bound_days));
}

TEST(SmokeClosedLoop, SameSeedSameResult) {
  const Scenario s = test_support::bundled_scenario("smoke");
  const SimulationResult a = run_phasing_simulation(s, test_support::cssi(), 4, 99);
  const SimulationResult b = run_phasing_simulation(s, test_support::cssi(), 4, 99);
  EXPECT_EQ(daily_csv(a), daily_csv(b));
  EXPECT_EQ(commands_csv(a), commands_csv(b));
  auto strip_cpu = [](nlohmann::json j) {
    j.erase("controller_cpu_s_per_cycle");
    return j;
  };
  EXPECT_EQ(strip_cpu(summary_json(a.summary)), strip_cpu(summary_json(b.summary)));
  const SimulationResult c = run_phasing_simulation(s, test_support::cssi(), 4, 100);
  EXPECT_NE(daily_csv(a), daily_csv(c));
}

TEST(SmokeClosedLoop, OneThreadOrTwoGiveTheSameResult) {
  // astro::parallel_for keeps results per index (the truth, the OD fits, the authority profile's samples, the
  // screening's bounds), so `simulate --threads 1` (montecarlo's runs when they fill the cores) is the same run.
  const Scenario s = test_support::bundled_scenario("smoke");
  const SimulationResult two = run_phasing_simulation(s, test_support::cssi(), 6, 7);
  astro::set_max_threads(1);
  const SimulationResult one = run_phasing_simulation(s, test_support::cssi(), 6, 7);
  astro::set_max_threads(2);
  EXPECT_EQ(daily_csv(one), daily_csv(two));
  EXPECT_EQ(commands_csv(one), commands_csv(two));
  EXPECT_THROW(astro::set_max_threads(3), InvalidArgument);
  EXPECT_EQ(astro::max_threads(), 2u);
}

namespace {

/// The shipped history with the flux doubled from `cut` on (a storm the controller cannot have seen coming).
class FluxDoubledAfter final : public astro::SpaceWeather {
 public:
  FluxDoubledAfter(std::shared_ptr<const astro::SpaceWeather> base, const astro::Epoch& cut)
      : base_(std::move(base)), cut_(cut) {}
  astro::SpaceWeatherIndices at(const astro::Epoch& epoch) const override {
    astro::SpaceWeatherIndices s = base_->at(epoch);
    if (epoch >= cut_) {
      s.f107_prev_day_sfu *= 2.0;
      s.f107a_81d_sfu *= 2.0;
    }
    return s;
  }

 private:
  std::shared_ptr<const astro::SpaceWeather> base_;
  astro::Epoch cut_;
};

/// cycles.csv without its CPU times.
std::string cycles_text(SimulationResult r) {
  for (auto& c : r.cycles) c.cpu_s = 0.0;
  return cycles_csv(r);
}

}  // namespace

// space_weather_forecast "persistence": the controller plans with the space weather known at its cycle
// (astro/spaceweather/issued_space_weather.hpp), as dragfleetd does in real time. A history equal to the shipped one
// up to day 1.5 and doubled after it gives the same plans on days 0 and 1 - their commands, predictions and
// messages - while the truth flies each history (day 2 differs). With "file" (the default) the controller reads the
// storm in its horizon and its plans differ.
TEST(SmokeClosedLoop, WithPersistenceTheControllerDoesNotSeeTheSpaceWeatherAfterItsCycle) {
  Scenario s = test_support::bundled_scenario("smoke");
  const auto storm = std::make_shared<const FluxDoubledAfter>(test_support::cssi(), s.epoch + 1.5 * 86400.0);
  s.campaign.space_weather_forecast = "persistence";
  const SimulationResult a = run_phasing_simulation(s, test_support::cssi(), 2);
  const SimulationResult b = run_phasing_simulation(s, storm, 2);
  ASSERT_EQ(a.cycles.size(), 2u);
  EXPECT_EQ(cycles_text(a), cycles_text(b));
  EXPECT_EQ(commands_csv(a), commands_csv(b));
  EXPECT_NE(daily_csv(a), daily_csv(b));  // the truth flew the storm from day 1.5
  s.campaign.space_weather_forecast = "file";
  EXPECT_NE(cycles_text(run_phasing_simulation(s, test_support::cssi(), 2)),
            cycles_text(run_phasing_simulation(s, storm, 2)));
}

TEST(SmokeClosedLoop, WithPersistenceTheBcEstimatesAreThoseOfTheObservedSpaceWeather) {
  // Each BC arc's modelled drag is the plan in force's first orbit sampled again at the next cycle, with the space
  // weather as then known - observed over the arc - not the forecast the plan was made with. Under a persistence
  // forecast the estimates then follow those of the run with the truth's own record (measured: within 4.5 % over
  // days 3-29, where the two campaigns fly slightly different commands); with the plan's forecast they ran up to
  // 48 % apart, absorbing each day's forecast error.
  Scenario s = test_support::bundled_scenario("smoke");
  const SimulationResult file = run_phasing_simulation(s, test_support::cssi());
  s.campaign.space_weather_forecast = "persistence";
  const SimulationResult persistence = run_phasing_simulation(s, test_support::cssi());
  ASSERT_EQ(file.daily.size(), persistence.daily.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < file.daily.size(); ++k) {
    const DailyRecord& a = file.daily[k];
    const DailyRecord& b = persistence.daily[k];
    ASSERT_EQ(a.id, b.id);
    if (a.day < 3 || a.day >= 30) continue;  // past 30 days the two campaigns' commands part
    worst = std::max({worst, std::abs(b.bc_low_estimate_kg_m2 / a.bc_low_estimate_kg_m2 - 1.0),
                      std::abs(b.bc_high_estimate_kg_m2 / a.bc_high_estimate_kg_m2 - 1.0)});
  }
  RecordProperty("worst_relative_bc_difference", std::to_string(worst));
  EXPECT_LT(worst, 0.10);
  EXPECT_TRUE(persistence.summary.phased);
}

TEST(BallisticCoefficientEstimation, PreventsTheOvershootOfFlock2p) {
  Scenario s = test_support::bundled_scenario("bc-lesson");
  s.campaign.bc_estimation = false;
  const SimulationResult off = run_phasing_simulation(s, test_support::cssi());
  s.campaign.bc_estimation = true;
  const SimulationResult on = run_phasing_simulation(s, test_support::cssi());
  const double over_off = off.summary.max_overshoot_deg;
  const double over_on = on.summary.max_overshoot_deg;
  const double tolerance_deg = s.campaign.slot_tolerance_rad * kRadToDeg;
  RecordProperty("overshoot_off_deg", std::to_string(over_off));
  RecordProperty("overshoot_on_deg", std::to_string(over_on));
  EXPECT_GT(over_off, tolerance_deg) << "without estimation the 50 % shortfall should overshoot";
  EXPECT_LT(over_on, tolerance_deg) << "with estimation the overshoot should stay inside the box";
  EXPECT_TRUE(on.summary.phased);
}

// Planet's method (Foster et al. Algorithms 2-3: binary high-drag windows by simulated annealing, replanned every
// cycle; planner "annealed_windows", with per-pair arrival by default) on smoke and on Planet's lesson, bc-lesson (a
// 50 % authority shortfall the BC estimation must absorb, Fig. 11-12): both phase, near the oracle's exact-assignment
// bound, without passing a slot by more than its tolerance. Measured: smoke day 25 (1.06 x the oracle), bc-lesson day
// 37 (1.05 x), overshoots 0.2-0.3 deg.
TEST(PlanetsMethod, AnnealedWindowsPhaseSmokeAndTheBcLesson) {
  for (const char* name : {"smoke", "bc-lesson"}) {
    nlohmann::json j =
        nlohmann::json::parse(test_support::read_text(std::string(DRAGFLEET_SOURCE_DIR) + "/sim/scenarios/" + name + ".json"));
    j["controller"]["planner"] = "annealed_windows";
    const Scenario s = parse_scenario(j.dump(), name);
    ASSERT_EQ(s.campaign.controller.method, controller::PlanningMethod::kAnnealedWindows);
    ASSERT_TRUE(s.campaign.controller.commands.per_pair_arrival);
    const SimulationResult r = run_phasing_simulation(s, test_support::cssi());
    const auto& sum = r.summary;
    EXPECT_TRUE(sum.phased) << name << summary_json(sum).dump(2);
    EXPECT_GE(sum.days_phased_at_end, 5.0) << name;
    EXPECT_LE(sum.phasing_time_days, 1.3 * sum.oracle_lower_bound_days) << name;
    EXPECT_LT(sum.max_overshoot_deg, s.campaign.slot_tolerance_rad * kRadToDeg) << name;
    EXPECT_EQ(sum.cycles_failed, 0) << name;
    RecordProperty(std::string(name) + "_phasing_time_days", std::to_string(sum.phasing_time_days));
  }
}

// The sin-105 spread in miniature (12 satellites from one point at 475 km, strong authority: one day of high drag
// moves the relative rate by ~0.27 deg/day against a 0.05 deg/day box), with fractional duties and the cycle-to-cycle
// state filter, reaches every slot to 0.1 deg. Without the filter the single-OD rate noise (~0.03 deg/day, Eq. of
// estimator/relative_state_filter.hpp) makes every daily replan of the time-optimal schedule slip: it arrives later.
TEST(FractionalDutiesAndStateFilter, SpreadTwelveFromOnePointToATenthOfADegree) {
  Scenario s = test_support::bundled_scenario("sin-105");
  s.satellites = 12;
  s.days = 110;
  ASSERT_EQ(s.campaign.controller.method, controller::PlanningMethod::kFractionalDuty);
  ASSERT_TRUE(s.campaign.controller.state_filter.enabled);
  const SimulationResult on = run_phasing_simulation(s, test_support::cssi());
  s.campaign.controller.state_filter.enabled = false;
  const SimulationResult off = run_phasing_simulation(s, test_support::cssi());
  EXPECT_TRUE(on.summary.phased) << summary_json(on.summary).dump(2);
  EXPECT_LE(on.summary.final_max_slot_error_deg, s.campaign.slot_tolerance_rad * kRadToDeg);
  const double t_off = off.summary.phased ? off.summary.phasing_time_days : 1e9;
  EXPECT_LT(on.summary.phasing_time_days, t_off) << summary_json(off.summary).dump(2);
  RecordProperty("phasing_days_filter_on", std::to_string(on.summary.phasing_time_days));
  RecordProperty("phasing_days_filter_off", std::to_string(t_off));
  RecordProperty("lower_bound_days", std::to_string(on.summary.lower_bound_days));
}

// Decay is an outcome, not a crash: a fleet released at 200 km re-enters within days; the run ends with the day
// of the re-entry, says which satellite came down, when and where, and keeps every record up to it.
TEST(ClosedLoop, AReentryEndsTheRunAsAnOutcome) {
  const Scenario s = parse_scenario(R"({"epoch": "2016-06-22T00:00:00Z", "days": 30, "orbit": {"altitude_km": 200},
      "fleet": {"satellites": 3, "bc_low_kg_m2": 150, "bc_high_kg_m2": 50},
      "deployment": {"pattern": "uniform", "total_spread_m_s": 0.05},
      "truth": {"atmosphere": "exponential", "space_weather": "constant"},
      "controller": {"horizon_days": 20, "annealing_iterations": 1000}})",
                                    "reentry");
  const SimulationResult r = run_phasing_simulation(s, nullptr);
  ASSERT_EQ(r.summary.status, "reentry") << summary_json(r.summary).dump(2);
  ASSERT_FALSE(r.summary.reentries.empty());
  const Reentry& first = r.summary.reentries.front();
  EXPECT_LT(first.day, 30.0);
  EXPECT_NEAR(first.altitude_km, 80.0, 25.0);  // geocentric |r| - R_E at the propagator's 80 km geodetic stop
  EXPECT_LT(r.summary.days, 30);
  EXPECT_EQ(r.daily.size(), static_cast<std::size_t>(r.summary.days) * 3u);
  EXPECT_EQ(static_cast<double>(r.summary.days), std::floor(first.day) + 1.0);
  RecordProperty("reentry_day", std::to_string(first.day));
}

// A fleet that will re-enter within the controller's horizon is still a fleet to control (issue 21): at 300 km a
// 60-day horizon outlives the reference's modelled orbit (about 1.5 km a day in low drag, 200 km within the
// horizon), whose authority model used to throw, so that every cycle failed and the last plan flew on until the
// fleet came down (a 420 km fleet near solar maximum lost its formation that way 77 days before its re-entry). Every
// cycle is planned, and its message says where the model stops.
TEST(ClosedLoop, AFleetThatReEntersWithinTheHorizonIsStillPlanned) {
  const Scenario s = parse_scenario(R"({"epoch": "2016-06-22T00:00:00Z", "days": 6, "orbit": {"altitude_km": 300},
      "fleet": {"satellites": 3, "bc_low_kg_m2": 60, "bc_high_kg_m2": 20},
      "deployment": {"pattern": "uniform", "total_spread_m_s": 0.05},
      "truth": {"atmosphere": "exponential", "space_weather": "constant"},
      "controller": {"horizon_days": 60, "annealing_iterations": 1000}})",
                                    "reentry-in-horizon");
  const SimulationResult r = run_phasing_simulation(s, nullptr);
  EXPECT_EQ(r.summary.status, "completed") << summary_json(r.summary).dump(2);
  EXPECT_EQ(r.summary.cycles, 6);
  EXPECT_EQ(r.summary.cycles_failed, 0) << r.cycles.front().message;
  for (const auto& c : r.cycles) {
    EXPECT_EQ(c.status, "planned") << c.day << ": " << c.message;
    EXPECT_NE(c.message.find("reaches the re-entry altitude (200 km) on day"), std::string::npos) << c.message;
    EXPECT_TRUE(std::isfinite(c.predicted_p50_days)) << c.message;
  }
}
