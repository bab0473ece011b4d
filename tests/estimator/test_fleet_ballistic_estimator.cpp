// The fleet's ballistic-coefficient estimation (estimator/fleet_ballistic_estimator.hpp) on exact synthetic decay:
// mean a falls by G [(1 - f) / BC_L + f / BC_H] over each daily arc of drag integral G with high-drag share f
// (the model of estimator::estimate_ballistic_coefficients, an independent statement of it here).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "astro/core/errors.hpp"
#include "estimator/fleet_ballistic_estimator.hpp"

namespace dragfleet::estimator {
namespace {

constexpr double kDayG = 1000.0;  // [kg/m] a day's drag integral (~17 m of decay a day at BC 60)

struct TrueSat {
  double bc_low;
  double bc_high;
  double a;
};

// Sixty days: B and C fly half high drag every day (BC_H 22); A flies high drag for its first 20 days, then low
// drag only (BC_H 28, BC_L 60 for all). Returns A's and B's last estimates.
std::map<std::string, BallisticUpdate> run(std::size_t window_arcs) {
  FleetBallisticOptions o;
  o.nominal_bc_low_kg_m2 = 60.0;
  o.nominal_bc_high_kg_m2 = 20.0;
  o.window_arcs = window_arcs;
  o.arc_sigma_m = 10.0;
  FleetBallisticEstimator estimator(o);
  std::map<std::string, TrueSat> sats{{"A", {60.0, 28.0, 6.88e6}}, {"B", {60.0, 22.0, 6.88e6}},
                                      {"C", {60.0, 22.0, 6.88e6}}};
  const astro::Epoch t0 = astro::Epoch::from_utc(2017, 2, 15);
  std::map<std::string, BallisticUpdate> last;  // the last update of each satellite
  for (int day = 0; day <= 60; ++day) {
    for (auto& [id, s] : sats) {
      const double f = id == "A" ? (day <= 20 ? 1.0 : 0.0) : 0.5;  // share of the arc ending today
      if (day > 0) s.a -= kDayG * ((1.0 - f) / s.bc_low + f / s.bc_high);
      estimator.record(id, t0 + day * 86400.0, s.a, day > 0 ? kDayG : -1.0, f);
    }
    for (const auto& u : estimator.estimate(kDayG)) last[u.id] = u;
  }
  return last;
}

// A mode a satellite has not flown in the window is unobservable there and takes the fleet's value: with a 30-day
// window A's 20 days of brakes have left it by day 60 and its BC_H is the fleet's 22 (true 28: 27 % more brake
// believed than it has); with a 120-day window they are still in it and A keeps its own. That is flock3p's
// lesson of session 9: its slowest Doves coast for weeks between brakes, and with the 30-day window every coast
// took the fleet's BC_H and the braking curve chattered between coasting and full brake (docs/HISTORY.md).
// The flown modes are estimated from the data either way.
TEST(FleetBallisticEstimator, AModeNotFlownInTheWindowTakesTheFleetsValue) {
  const auto short_window = run(30);
  const auto long_window = run(120);
  ASSERT_TRUE(short_window.count("A") && short_window.count("B") && long_window.count("A"));
  EXPECT_NEAR(short_window.at("B").bc_high_kg_m2, 22.0, 0.5);
  EXPECT_NEAR(short_window.at("A").bc_low_kg_m2, 60.0, 1.0);
  EXPECT_NEAR(long_window.at("A").bc_low_kg_m2, 60.0, 1.0);
  EXPECT_NEAR(short_window.at("A").bc_high_kg_m2, 22.0, 1.0);  // the fleet's value
  EXPECT_NEAR(long_window.at("A").bc_high_kg_m2, 28.0, 1.0);   // its own
}

TEST(FleetBallisticEstimator, NeedsSixUsableRecordsAndRejectsBadNominals) {
  FleetBallisticOptions o;
  o.nominal_bc_low_kg_m2 = 60.0;
  o.nominal_bc_high_kg_m2 = 20.0;
  FleetBallisticEstimator e(o);
  const astro::Epoch t0 = astro::Epoch::from_utc(2017, 2, 15);
  EXPECT_FALSE(e.last_record("A").has_value());
  double a = 6.88e6;
  for (int day = 0; day < 5; ++day) {
    a -= kDayG / 40.0;
    e.record("A", t0 + day * 86400.0, a, day > 0 ? kDayG : -1.0, 0.5);
  }
  EXPECT_TRUE(e.estimate(kDayG).empty());
  ASSERT_TRUE(e.last_record("A").has_value());
  EXPECT_EQ(*e.last_record("A"), t0 + 4 * 86400.0);
  // An arc without a model ends the usable window: five more records after one leave five usable.
  e.record("A", t0 + 5 * 86400.0, a - 10.0, -1.0, 0.5);
  for (int day = 6; day < 10; ++day) e.record("A", t0 + day * 86400.0, a - 10.0 * day, kDayG, 0.5);
  EXPECT_TRUE(e.estimate(kDayG).empty());
  o.nominal_bc_high_kg_m2 = 70.0;
  EXPECT_THROW(FleetBallisticEstimator{o}, InvalidArgument);
}

}  // namespace
}  // namespace dragfleet::estimator
