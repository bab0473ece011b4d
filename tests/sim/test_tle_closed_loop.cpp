// A fleet on public element sets alone (issue 23): the TLE-like OD error of sim/truth_model.hpp has the statistics
// it claims (an orbit's error: the along-track offset leaves the semi-major axis alone), and smoke-tle - smoke with
// every satellite's OD replaced by such states and the controller told so - still phases within the smoke test's
// tolerances. References: the error figures of estimator/od_noise_model.hpp (EUMETSAT Metop TLE accuracy, Vallado &
// Crawford AIAA 2008-6770); the smoke scenario's own tolerances.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "astro/core/constants.hpp"
#include "scenario_loader.hpp"
#include "sim/fleet_simulator.hpp"
#include "sim/simulation_output.hpp"
#include "sim/truth_model.hpp"

using namespace dragfleet;
using namespace dragfleet::sim;

namespace {
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
}

TEST(TleLikeOd, AlongTrackDominatedWithTheSemiMajorAxisErrorAlone) {
  const double mu = astro::constants::kMuEarth;
  const double a = astro::constants::kEarthRadius + 500e3;
  astro::CartesianState truth;
  truth.r_eci_m = {a, 0.0, 0.0};
  truth.v_eci_m_s = {0.0, std::sqrt(mu / a) * std::cos(1.7), std::sqrt(mu / a) * std::sin(1.7)};
  const TleLikeError e;  // 200 m radial, 1 km along-track, 200 m cross-track, 30 m in a
  std::mt19937_64 rng(23);
  const int n = 4000;
  double s_r = 0, s_t = 0, s_n = 0, s_a = 0;
  const astro::Vec3 R = truth.r_eci_m.normalized();
  const astro::Vec3 N = truth.r_eci_m.cross(truth.v_eci_m_s).normalized();
  const astro::Vec3 T = N.cross(R);
  for (int k = 0; k < n; ++k) {
    const astro::CartesianState od = tle_like_od(truth, e, rng);
    const astro::Vec3 d = od.r_eci_m - truth.r_eci_m;
    s_r += std::pow(d.dot(R), 2), s_t += std::pow(d.dot(T), 2), s_n += std::pow(d.dot(N), 2);
    const double a_od = 1.0 / (2.0 / od.r_eci_m.norm() - od.v_eci_m_s.squaredNorm() / mu);
    s_a += std::pow(a_od - a, 2);
  }
  // Radial: da and the eccentricity term (sqrt(200^2 + 30^2)); along: the offset and twice the eccentricity term
  // (sqrt(1000^2 + 4 200^2)); cross: 200 m; a: 30 m (to first order - the draw is linear in Hill's frame).
  EXPECT_NEAR(std::sqrt(s_r / n), std::hypot(200.0, 30.0), 10.0);
  EXPECT_NEAR(std::sqrt(s_t / n), std::hypot(1000.0, 400.0), 40.0);
  EXPECT_NEAR(std::sqrt(s_n / n), 200.0, 10.0);
  EXPECT_NEAR(std::sqrt(s_a / n), 30.0, 3.0);  // not the 2 x 200 m an uncorrelated radial error would give
}

TEST(TleClosedLoop, SmokeTlePhasesOnElementSetsAlone) {
  const Scenario s = test_support::bundled_scenario("smoke-tle");
  ASSERT_TRUE(s.od_all_tle);
  const SimulationResult r = run_phasing_simulation(s, test_support::cssi());
  const auto& sum = r.summary;
  EXPECT_TRUE(sum.phased) << summary_json(sum).dump(2);
  EXPECT_LE(sum.final_max_slot_error_deg, s.campaign.slot_tolerance_rad * kRadToDeg);
  EXPECT_LE(sum.final_max_rate_error_deg_per_day, s.campaign.rate_tolerance_rad_s * kRadToDeg * 86400.0);
  EXPECT_GE(sum.days_phased_at_end, 5.0);
  EXPECT_EQ(sum.cycles_failed, 0);
  RecordProperty("phasing_time_days", std::to_string(sum.phasing_time_days));
  RecordProperty("phasing_time_over_oracle_bound", std::to_string(sum.ratio_to_oracle_bound));
}
