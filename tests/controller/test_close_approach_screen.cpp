// Close-approach screening (controller/close_approach_screen.hpp) on constructed crossings whose answer is known
// independently of the screen:
// - two coplanar circular two-body orbits 300 m apart in radius, one drifting past the other: the closest approach
//   is when their arguments of latitude are equal, t* = du0 / (n1 - n2), at |a2 - a1| (closed form: for circles,
//   d^2 = a1^2 + a2^2 - 2 a1 a2 cos(u2 - u1));
// - a circular orbit tilted by 1e-4 rad about the line of nodes, 100 m higher, drifting past: its closest approach
//   is found by brute force on the exact two-body positions every 0.05 s around the crossing (no interpolation);
// - a satellite half an orbit away: no approach, and every pair has its minimum.
#include <gtest/gtest.h>

#include <cmath>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/time/epoch.hpp"
#include "controller/close_approach_screen.hpp"
#include "controller/model_factory.hpp"
#include "controller/plan_screening.hpp"

namespace dragfleet::controller {
namespace {

using astro::constants::kMuEarth;

constexpr double kA1 = astro::constants::kEarthRadius + 500e3;

struct Circle {
  double a_m, u0_rad, tilt_rad;
  double n() const { return std::sqrt(kMuEarth / (a_m * a_m * a_m)); }
  astro::CartesianState at(const astro::Epoch& t0, double t_s) const {
    const double u = u0_rad + n() * t_s, v = a_m * n();
    const double c = std::cos(tilt_rad), s = std::sin(tilt_rad);
    astro::CartesianState x;
    x.epoch = t0 + t_s;
    x.r_eci_m = astro::Vec3(a_m * std::cos(u), a_m * std::sin(u) * c, a_m * std::sin(u) * s);
    x.v_eci_m_s = astro::Vec3(-v * std::sin(u), v * std::cos(u) * c, v * std::cos(u) * s);
    return x;
  }
};

SampledTrajectory sample(const std::string& id, const Circle& c, const astro::Epoch& t0, double span_s, double step_s) {
  SampledTrajectory t{id, {}};
  for (double s = 0.0; s <= span_s + 1e-9; s += step_s) t.states.push_back(c.at(t0, s));
  return t;
}

const astro::Epoch kT0 = astro::Epoch::from_utc(2016, 6, 22);

TEST(CloseApproachScreen, CoplanarCrossingAtClosedFormTimeAndDistance) {
  const double t_star = 2.3 * 86400.0 + 137.4;  // between two 300 s samples
  Circle low{kA1, 0.0, 0.0}, high{kA1 + 300.0, 0.0, 0.0};
  high.u0_rad = (low.n() - high.n()) * t_star;  // ahead by what the lower one gains until t*
  const auto screen = screen_close_approaches(
      {sample("low", low, kT0, 5 * 86400.0, 300.0), sample("high", high, kT0, 5 * 86400.0, 300.0)});
  ASSERT_EQ(screen.approaches.size(), 1u);
  const CloseApproach& c = screen.approaches.front();
  EXPECT_EQ(c.first_id, "low");
  RecordProperty("time_error_s", std::to_string(c.epoch - kT0 - t_star));
  RecordProperty("distance_error_m", std::to_string(c.distance_m - 300.0));
  EXPECT_NEAR(c.epoch - kT0, t_star, 1.0);  // acceptance: time to 1 s
  EXPECT_NEAR(c.distance_m, 300.0, 1.0);    // ... and distance to 1 m
  EXPECT_NEAR(c.radial_m, 300.0, 1.0);
  EXPECT_NEAR(c.along_track_m, 0.0, 1.0);
  EXPECT_NEAR(c.cross_track_m, 0.0, 1e-6);
  ASSERT_EQ(screen.pair_minima.size(), 1u);
  EXPECT_NEAR(screen.pair_minima.front().distance_m, 300.0, 1.0);
}

TEST(CloseApproachScreen, TiltedCrossingAgainstBruteForceOnExactPositions) {
  const double t_cross = 1.7 * 86400.0 + 61.0;
  Circle low{kA1, 0.3, 0.0}, tilted{kA1 + 100.0, 0.3, 1e-4};
  tilted.u0_rad = 0.3 + (low.n() - tilted.n()) * t_cross;
  Circle far{kA1, 0.3 + astro::constants::kPi, 0.0};
  const double span = 4 * 86400.0;
  const auto screen = screen_close_approaches({sample("low", low, kT0, span, 300.0),
                                               sample("tilted", tilted, kT0, span, 300.0),
                                               sample("far", far, kT0, span, 300.0)});
  // Brute force: the exact positions every 0.05 s within 6 h of the crossing.
  double best_d = 1e300, best_t = 0.0;
  for (double t = t_cross - 6 * 3600.0; t <= t_cross + 6 * 3600.0; t += 0.05) {
    const double d = (tilted.at(kT0, t).r_eci_m - low.at(kT0, t).r_eci_m).norm();
    if (d < best_d) best_d = d, best_t = t;
  }
  ASSERT_EQ(screen.approaches.size(), 1u);  // the orbit-by-orbit minima of one pass are one encounter
  const CloseApproach& c = screen.approaches.front();
  EXPECT_EQ(c.second_id, "tilted");
  EXPECT_GT(c.passes, 1);
  RecordProperty("time_error_s", std::to_string(c.epoch - kT0 - best_t));
  RecordProperty("distance_error_m", std::to_string(c.distance_m - best_d));
  RecordProperty("distance_m", std::to_string(best_d));
  EXPECT_NEAR(c.epoch - kT0, best_t, 1.0);
  EXPECT_NEAR(c.distance_m, best_d, 1.0);
  EXPECT_NEAR(std::hypot(c.radial_m, c.along_track_m, c.cross_track_m), c.distance_m, 1e-6);
  ASSERT_EQ(screen.pair_minima.size(), 3u);
  EXPECT_GT(screen.pair_minima[1].distance_m, 1e6);  // low - far: an Earth diameter
}

TEST(CloseApproachScreen, ThresholdDecidesWhatIsReported) {
  const double t_star = 86400.0;
  Circle low{kA1, 0.0, 0.0}, high{kA1 + 300.0, 0.0, 0.0};
  high.u0_rad = (low.n() - high.n()) * t_star;
  CloseApproachOptions o;
  o.threshold_m = 250.0;
  const auto screen = screen_close_approaches(
      {sample("low", low, kT0, 2 * 86400.0, 300.0), sample("high", high, kT0, 2 * 86400.0, 300.0)}, o);
  EXPECT_TRUE(screen.approaches.empty());
  EXPECT_NEAR(screen.pair_minima.front().distance_m, 300.0, 1.0);
}

// The screen reads the samples directly where it evaluates the separation at a sample epoch: that is the Hermite
// interpolant there to the bit (weights 1, 0, 0, 0 at s = 0; 0, 0, 1, 0 at the last sample, s = 1 exactly).
TEST(CloseApproachScreen, InterpolantAtASampleIsTheSampleToTheBit) {
  Circle c{kA1, 0.3, 1e-4};
  SampledTrajectory t = sample("c", c, kT0, 86400.0, 300.0);
  t.states.back() = c.at(kT0, 86400.0 + 17.3);  // an uneven last step, as at a span's end
  t.states.back().epoch = t.states[t.states.size() - 2].epoch + 317.3;
  for (const auto& s : t.states) {
    const astro::CartesianState x = interpolate_state(t, s.epoch);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(x.r_eci_m[k], s.r_eci_m[k]);
      EXPECT_EQ(x.v_eci_m_s[k], s.v_eci_m_s[k]);
    }
  }
}

TEST(CloseApproachScreen, RefusesMismatchedSamplingAndBadOptions) {
  Circle c{kA1, 0.0, 0.0};
  EXPECT_THROW(screen_close_approaches({sample("a", c, kT0, 3600.0, 300.0), sample("b", c, kT0, 3600.0, 600.0)}),
               InvalidArgument);
  CloseApproachOptions o;
  o.threshold_m = -1.0;
  EXPECT_THROW(screen_close_approaches({}, o), InvalidArgument);
}

// The plan's screening end to end (propagation from OD with the controller's models, then the screen): with point
// gravity and a vanishing density the satellites fly two-body circles, so the coplanar closed form holds.
TEST(PlanScreening, PropagatedPlanFindsTheClosedFormCrossing) {
  const double t_star = 0.8 * 86400.0 + 17.0;
  Circle low{kA1, 0.0, 0.0}, high{kA1 + 300.0, 0.0, 0.0};
  high.u0_rad = (low.n() - high.n()) * t_star;
  PhasingCyclePlan plan;
  plan.epoch = kT0 + 3600.0;  // the OD is an hour old
  plan.status = CycleStatus::kPlanned;
  plan.satellites.resize(2);
  plan.satellites[0].id = "low";
  plan.satellites[1].id = "high";
  const std::vector<estimator::SatelliteOd> od = {{"low", low.at(kT0, 0.0)}, {"high", high.at(kT0, 0.0)}};
  const std::vector<PhasingSatelliteConfig> bcs = {{"low", 100.0, 20.0}, {"high", 100.0, 20.0}};
  PlanScreeningOptions o;
  const CloseApproachScreen screen =
      screen_plan(plan, od, bcs, make_gravity("point"), make_atmosphere("exponential:1e-12", nullptr), o);
  EXPECT_EQ(screen.from, plan.epoch);
  EXPECT_NEAR(screen.to - plan.epoch, o.span_s, 1e-6);
  ASSERT_EQ(screen.approaches.size(), 1u);
  EXPECT_NEAR(screen.approaches.front().epoch - kT0, t_star, 1.0);
  EXPECT_NEAR(screen.approaches.front().distance_m, 300.0, 1.0);
  EXPECT_NE(close_approach_warning(screen).find("low/high 300 m"), std::string::npos) << close_approach_warning(screen);
  o.sample_step_s = 5.0;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

}  // namespace
}  // namespace dragfleet::controller
