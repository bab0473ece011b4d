// The closed-loop cases of Mazal et al. (JGCD 2016), Table 1, and the 60-deg hold-out, run in full (450 days each;
// ctest label "scenario"). Checks:
//   * every case converges (settles inside the radius of Eq. 39 and ends within 50 km along-track) while
//     |Delta a_bar| stays inside the linearisation bound of Sec. III D and the saturated-region limits of
//     Eq. 55 and 57;
//   * the out-of-plane oscillation matches the paper's +-1.28 km (I, III) and +-0.90 km (II) to 10 % at the
//     250-day checkpoint (the paper's run length is not printed; its ~5 km decay of a_bar (Sec. IV B) is reached
//     after ~250 days here) and at the end;
//   * the paper's final inter-satellite distance lies inside the envelope of our distance over the last day
//     before the 250-day checkpoint, widened by a factor of two (the distance swings over each orbit with the
//     eccentricity difference, so a single instant is a matter of orbital phase; docs/validation/lqr_cases.md);
//   * regulating the relative mean longitude instead of Eq. 11 removes the along-track offset of case I;
//   * case I ships with dragfleetd's daily cycle and decay-estimated densities; the paper's sampled loop (a cycle
//     every 600-s hold, fixed rho*) converges as well, while a daily cycle with the fixed rho* loses the loop once
//     the decayed pair's true authority exceeds twice the nominal one (controller/lqr_cycle.hpp, estimate_density);
//   * without co-rotation (I-III, hold-out) the out-of-plane amplitude at the end is the secular J2 node drift
//     (Vallado Eq. 9-41) integrated over the run, a_T sin(i) |int (Omega_dot(a_C, e_C) - Omega_dot(a_T, e_T)) dt|,
//     to 3 %; that drift is proportional to int Delta a dt = -Delta theta_0 / P0, which is why the hold-out's
//     amplitude is about three times case I's.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "astro/core/constants.hpp"

#include "sim/lqr/lqr_simulator.hpp"
#include "tests/sim/lqr/lqr_test_support.hpp"

namespace dragfleet::sim {
namespace {

const LqrSimulationResult& run_case(const std::string& name) {
  static std::map<std::string, LqrSimulationResult> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, run_lqr_simulation(test::bundled_case(name), test::cssi())).first;
  return it->second;
}

const LqrSnapshot& checkpoint(const LqrSimulationSummary& s, double day) {
  for (const LqrSnapshot& c : s.checkpoints) {
    if (std::abs(c.day - day) < 1e-6) return c;
  }
  ADD_FAILURE() << "no checkpoint at day " << day;
  return s.final;
}

/// a_T sin(i) |Delta Omega| from the J2 secular node rates integrated over the records (600 s each).
double node_drift_amplitude_m(const LqrSimulationResult& r, const LqrScenario& sc) {
  const double mu = astro::constants::kMuEarth, re = astro::constants::kEarthRadius, j2 = astro::constants::kJ2;
  const double inc = sc.target.inclination_deg * astro::constants::kDegToRad;
  auto node_rate = [&](double a, double e) {  // Vallado Eq. 9-41
    const double p = a * (1.0 - e * e);
    return -1.5 * std::sqrt(mu / (a * a * a)) * j2 * (re / p) * (re / p) * std::cos(inc);
  };
  double d_node = 0.0;
  for (std::size_t k = 0; k + 1 < r.records.size(); ++k) {
    const LqrStepRecord& x = r.records[k];
    d_node += (node_rate(x.a_mean_chaser_m, sc.chaser.e) - node_rate(x.a_mean_target_m, sc.target.e)) *
              (r.records[k + 1].t_s - x.t_s);
  }
  return r.records.back().a_mean_target_m * std::sin(inc) * std::abs(d_node);
}

void expect_node_drift(const std::string& name) {
  const LqrScenario sc = test::bundled_case(name);
  if (sc.truth.drag.co_rotating_atmosphere) return;  // side drag moves the planes too (cases IV-V)
  const LqrSimulationResult& r = run_case(name);
  const double predicted = node_drift_amplitude_m(r, sc);
  EXPECT_NEAR(r.records.back().out_of_plane_amplitude_m, predicted, 0.03 * predicted);
  EXPECT_NEAR(1e3 * r.summary.final.out_of_plane_amplitude_km, predicted, 0.03 * predicted);
}

void expect_converged(const LqrSimulationSummary& s) {
  EXPECT_EQ(s.status, "completed") << s.message;
  EXPECT_TRUE(s.converged);
  EXPECT_TRUE(s.days_settled.has_value());
  EXPECT_TRUE(s.within_linearisation_bound) << s.max_abs_delta_a_km;
  EXPECT_TRUE(s.within_saturation_analysis);
  EXPECT_LT(s.final.w_norm, s.convergence_radius_normalised);
  EXPECT_DOUBLE_EQ(s.days_simulated, 450.0);
}

class MazalCase : public ::testing::TestWithParam<const char*> {};

TEST_P(MazalCase, ConvergesInClosedLoop) {
  const LqrSimulationSummary& s = run_case(GetParam()).summary;
  expect_converged(s);
  const LqrSnapshot& c250 = checkpoint(s, 250.0);
  if (s.reference.out_of_plane_km) {
    const double paper = *s.reference.out_of_plane_km;
    EXPECT_NEAR(c250.out_of_plane_amplitude_km, paper, 0.10 * paper);
    EXPECT_NEAR(s.final.out_of_plane_amplitude_km, paper, 0.10 * paper);
  }
  if (s.reference.final_distance_km) {
    const double paper = *s.reference.final_distance_km;
    EXPECT_GE(paper, 0.5 * c250.window_distance_min_km);
    EXPECT_LE(paper, 2.0 * c250.window_distance_max_km);
  }
  expect_node_drift(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Table1, MazalCase,
                         ::testing::Values("mazal-case-1", "mazal-case-2", "mazal-case-3", "mazal-case-4",
                                           "mazal-case-5"));

TEST(MazalHoldout, SixtyDegreesConvergesAsTheSaturationAnalysisSays) {
  const LqrSimulationSummary& s = run_case("mazal-holdout-60deg").summary;
  expect_converged(s);
  // Eq. 55: region IV^S leads back into the band while Delta a stays above this limit.
  EXPECT_GT(-s.max_abs_delta_a_km, s.delta_a_min_region_iv_km);
  expect_node_drift("mazal-holdout-60deg");
  EXPECT_GT(s.final.out_of_plane_amplitude_km, 3.0);  // ~3x case I's 1.25 km: int Delta a dt = -Delta theta_0 / P0
}

TEST(MazalCaseOne, RelativeMeanLongitudeRemovesTheNodeOffset) {
  // With Eq. 11 the controller nulls Delta(omega + M) while the node drift of the manoeuvre leaves the chaser
  // a cos(i) Delta Omega ~ 7 km behind along-track (i = 10 deg); regulating the relative mean longitude instead
  // centres the along-track motion, leaving only the relative-eccentricity ellipse (2 a |Delta e| ~ 5.6 km).
  LqrScenario s = test::bundled_case("mazal-case-1");
  s.controller.options.relative_angle = controller::LqrRelativeAngle::kRelativeMeanLongitude;
  const LqrSimulationSummary& rml = run_lqr_simulation(s, test::cssi()).summary;
  expect_converged(rml);
  const LqrSimulationSummary& paper = run_case("mazal-case-1").summary;
  EXPECT_GT(paper.final.window_distance_max_km, 10.0);
  EXPECT_LT(rml.final.window_distance_max_km, 7.0);
}

void expect_paper_figures(const LqrSimulationSummary& s) {
  const LqrSnapshot& c250 = checkpoint(s, 250.0);
  EXPECT_NEAR(c250.out_of_plane_amplitude_km, 1.28, 0.128);
  EXPECT_GE(25.12, 0.5 * c250.window_distance_min_km);
  EXPECT_LE(25.12, 2.0 * c250.window_distance_max_km);
}

TEST(MazalCaseOne, ShipsWithTheDailyCycleOfTheDaemonAndTheSampledLoopConvergesToo) {
  const LqrScenario shipped = test::bundled_case("mazal-case-1");
  EXPECT_EQ(shipped.controller.cycle_interval_s, 86400.0);
  EXPECT_TRUE(shipped.controller.options.estimate_density);
  // The paper's loop: the controller samples the OD at every 600-s hold with rho* = 1.1e-12 fixed.
  LqrScenario s = shipped;
  s.controller.cycle_interval_s = 600.0;
  s.controller.options.estimate_density = false;
  const LqrSimulationSummary& sampled = run_lqr_simulation(s, test::cssi()).summary;
  expect_converged(sampled);
  expect_paper_figures(sampled);
  EXPECT_EQ(sampled.cycles, 450 * 144);
  const LqrSimulationSummary& daily = run_case("mazal-case-1").summary;
  EXPECT_EQ(daily.cycles, 450);
  // Both desaturate after the same 3.4 days of Eq. 41 and enter the Eq. 39 radius within a day of each other.
  EXPECT_NEAR(daily.days_saturated, sampled.days_saturated, 0.1);
  ASSERT_TRUE(daily.days_to_convergence_radius && sampled.days_to_convergence_radius);
  EXPECT_NEAR(*daily.days_to_convergence_radius, *sampled.days_to_convergence_radius, 1.0);
}

TEST(MazalCaseOne, ADailyCycleWithTheFixedNominalDensityLosesTheLoopAsTheAirThickens) {
  // One cycle a day flies the mean model's open-loop prediction; with rho* = 1.1e-12 the decayed pair's true
  // authority passes twice the nominal one after day ~420 and each day's correction overshoots by more than the
  // error it corrects: saturated again at the end, Delta a_bar ~ 200 m. The decay estimate (the shipped case)
  // keeps the ratio near one.
  LqrScenario s = test::bundled_case("mazal-case-1");
  s.controller.options.estimate_density = false;
  const LqrSimulationSummary& fixed = run_lqr_simulation(s, test::cssi()).summary;
  EXPECT_EQ(fixed.status, "completed");
  EXPECT_FALSE(fixed.converged);
  ASSERT_TRUE(fixed.last_saturated_day.has_value());
  EXPECT_GT(*fixed.last_saturated_day, 420.0);
  EXPECT_GT(std::abs(fixed.final.delta_a_m), 50.0);
  const LqrSimulationSummary& estimated = run_case("mazal-case-1").summary;
  EXPECT_LT(*estimated.last_saturated_day, 10.0);
  EXPECT_LT(std::abs(estimated.final.delta_a_m), 5.0);
}

}  // namespace
}  // namespace dragfleet::sim
