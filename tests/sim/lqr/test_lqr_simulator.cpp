// A short closed loop of Mazal et al. (JGCD 2016) case I (30 days from 2010-01-11 12:23 UT with the real CSSI
// indices), checked against the paper's model and closed forms:
//   * the initial mean elements of Sec. IV (round trip mean -> osculating -> Cartesian -> mean, Brouwer);
//   * the first command is the lower saturation of Eq. 41 (chaser 20 deg behind: beta_C = psi, beta_T = 90 deg);
//   * once desaturated the state follows the line O of Fig. 2 (k1 dtheta + k2 da = 0, Eq. 51) and decays at the
//     slow eigenvalue of A - B K (Eq. 21), which the input gain errors (rho, C_D) do not change;
//   * the mean semi-major axes decay as Eq. 10 says with the truth density and ballistic coefficient;
//   * the out-of-plane amplitude is the secular J2 node drift (Vallado Eq. 9-41) integrated over Delta a:
//     a sin(i) |int (Omega_dot(a_C, e_C) - Omega_dot(a_T, e_T)) dt|.
// Plus the mechanics: threads change nothing, OD noise is seeded, a re-entry ends the run as data; and with a
// blackout rule (issue 24, sim/scenarios/mazal-case-1-eclipse.json) the truth flies every piece of the schedule:
// the hours it flew at the fixed pitch are those the cycles' schedules hold it there, and a hold the schedule says
// starts in a blackout is flown at 90 deg.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "astro/core/constants.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "command_gen/lqr/lqr_controller.hpp"
#include "controller/lqr_cycle_state.hpp"
#include "controller/lqr_options_codec.hpp"
#include "sim/lqr/lqr_simulator.hpp"
#include "tests/sim/lqr/lqr_test_support.hpp"

namespace dragfleet::sim {
namespace {

using astro::constants::kDegToRad;
using astro::constants::kSecondsPerDay;
namespace lqr = command_gen::lqr;

const LqrSimulationResult& case1_30_days() {
  static const LqrSimulationResult r = [] {
    LqrScenario s = test::bundled_case("mazal-case-1");
    s.days = 30.0;
    s.output.checkpoint_days = {10.0, 100.0, 250.0};
    return run_lqr_simulation(s, test::cssi());
  }();
  return r;
}

const LqrStepRecord& at_day(const LqrSimulationResult& r, double day) {
  const auto k = static_cast<std::size_t>(std::llround(day * kSecondsPerDay / 600.0));
  EXPECT_LT(k, r.records.size());
  EXPECT_NEAR(r.records[k].t_s, day * kSecondsPerDay, 1e-6);
  return r.records[k];
}

TEST(LqrSimulator, StartsFromTheMeanElementsOfSectionIV) {
  const LqrSimulationResult& r = case1_30_days();
  ASSERT_EQ(r.summary.status, "completed") << r.summary.message;
  ASSERT_EQ(r.records.size(), 30u * 144u + 1u);
  const LqrStepRecord& first = r.records.front();
  EXPECT_NEAR(first.a_mean_chaser_m, 6800.0e3, 1e-2);
  EXPECT_NEAR(first.a_mean_target_m, 6800.01e3, 1e-2);
  EXPECT_NEAR(first.delta_theta_rad, -20.0 * kDegToRad, 1e-9);
  EXPECT_NEAR(first.delta_a_m, -10.0, 1e-2);
  // Mean out-of-plane amplitude starts at zero (Omega_C = Omega_T, i_C = i_T).
  EXPECT_LT(first.out_of_plane_amplitude_m, 1e-3);
}

TEST(LqrSimulator, FirstCommandIsTheLowerSaturation) {
  const LqrSimulationResult& r = case1_30_days();
  const LqrStepRecord& first = r.records.front();
  EXPECT_EQ(first.saturation, lqr::Saturation::kLower);
  EXPECT_NEAR(first.beta_chaser_rad, std::atan(0.01 / 0.06), 1e-15);  // psi (Eq. 4)
  EXPECT_NEAR(first.beta_target_rad, 0.5 * astro::constants::kPi, 1e-15);
  const lqr::LqrController c(lqr_controller_config(test::bundled_case("mazal-case-1")));
  EXPECT_DOUBLE_EQ(first.nu_desired_per_m, c.gain().nu_desired_per_m({first.delta_theta_rad, first.delta_a_m}));
  EXPECT_DOUBLE_EQ(first.nu_applied_per_m, c.limits().nu_min_per_m);
  // The true input has the same sign and is larger: NRLMSISE-00 gives more than rho* = 1.1e-12 there, C_D 2.39 > 2.2.
  EXPECT_LT(first.nu_true_per_m, first.nu_applied_per_m);
}

TEST(LqrSimulator, DesaturatesOntoLineOAndDecaysAtTheSlowEigenvalue) {
  const LqrSimulationResult& r = case1_30_days();
  ASSERT_TRUE(r.summary.last_saturated_day.has_value());
  EXPECT_LT(*r.summary.last_saturated_day, 5.0);
  const lqr::LqrController c(lqr_controller_config(test::bundled_case("mazal-case-1")));
  const double k1 = c.gain().k1_normalised, k2 = c.gain().k2_normalised;
  // Line O of Fig. 2: da_km = -(k1/k2) dtheta_rad, checked on day-averaged states (the Brouwer mean a keeps a few
  // metres of orbit-periodic residual).
  for (double day : {10.0, 20.0, 29.0}) {
    double dtheta = 0.0, da_km = 0.0;
    for (int j = 0; j < 144; ++j) {
      const LqrStepRecord& x = at_day(r, day + j / 144.0);
      dtheta += x.delta_theta_rad / 144.0;
      da_km += 1e-3 * x.delta_a_m / 144.0;
    }
    EXPECT_NEAR(da_km, -(k1 / k2) * dtheta, 0.01 * std::abs(da_km)) << day;
  }
  // Slow eigenvalue of A - B K (normalised units, 1/s).
  const Eigen::Matrix2d a_cl = c.gain().closed_loop_matrix_normalised(c.plant());
  const Eigen::Vector2cd ev = a_cl.eigenvalues();
  const double slow = std::max(ev(0).real(), ev(1).real());
  ASSERT_LT(slow, 0.0);
  const double predicted = std::exp(slow * 20.0 * kSecondsPerDay);
  const double observed = at_day(r, 30.0).delta_theta_rad / at_day(r, 10.0).delta_theta_rad;
  EXPECT_NEAR(observed, predicted, 0.01 * predicted);
}

TEST(LqrSimulator, MeanDecayFollowsEquation10WithTheTruth) {
  const LqrSimulationResult& r = case1_30_days();
  const double mu = astro::constants::kMuEarth;
  // d a_bar / dt = -2 sqrt(mu a_bar) rho u (Eq. 10 with the true rho and C_B at each update, held over 600 s).
  double predicted_c = 0.0, predicted_t = 0.0;
  for (std::size_t k = 10 * 144; k < 30 * 144; ++k) {
    const LqrStepRecord& x = r.records[k];
    predicted_c += -2.0 * std::sqrt(mu * x.a_mean_chaser_m) * x.rho_chaser_kg_m3 * x.u_chaser_m2_kg * 600.0;
    predicted_t += -2.0 * std::sqrt(mu * x.a_mean_target_m) * x.rho_target_kg_m3 * x.u_target_m2_kg * 600.0;
  }
  const double observed_c = at_day(r, 30.0).a_mean_chaser_m - at_day(r, 10.0).a_mean_chaser_m;
  const double observed_t = at_day(r, 30.0).a_mean_target_m - at_day(r, 10.0).a_mean_target_m;
  EXPECT_LT(observed_c, -300.0);
  EXPECT_NEAR(observed_c, predicted_c, 0.01 * std::abs(predicted_c));
  EXPECT_NEAR(observed_t, predicted_t, 0.01 * std::abs(predicted_t));
}

TEST(LqrSimulator, OutOfPlaneAmplitudeIsTheDifferentialNodeDrift) {
  const LqrSimulationResult& r = case1_30_days();
  const double mu = astro::constants::kMuEarth, re = astro::constants::kEarthRadius, j2 = astro::constants::kJ2;
  const double inc = 10.0 * kDegToRad;
  auto node_rate = [&](double a, double e) {  // Vallado Eq. 9-41
    const double p = a * (1.0 - e * e);
    return -1.5 * std::sqrt(mu / (a * a * a)) * j2 * (re / p) * (re / p) * std::cos(inc);
  };
  double d_node = 0.0;
  for (std::size_t k = 0; k + 1 < r.records.size(); ++k) {
    const LqrStepRecord& x = r.records[k];
    d_node += (node_rate(x.a_mean_chaser_m, 0.0005) - node_rate(x.a_mean_target_m, 0.001)) * 600.0;
  }
  const LqrStepRecord& last = r.records.back();
  const double predicted = last.a_mean_target_m * std::sin(inc) * std::abs(d_node);
  EXPECT_GT(predicted, 500.0);
  EXPECT_NEAR(last.out_of_plane_amplitude_m, predicted, 0.02 * predicted);
  // (The sampled cross-track separation is larger while the satellites are 1300 km apart: their osculating planes
  // differ by the J2 short-period terms at two different arguments of latitude. It meets the mean-element
  // amplitude once they are close: see test_lqr_cases.cpp.)
}

TEST(LqrSimulator, SummaryAndCheckpoints) {
  const LqrSimulationResult& r = case1_30_days();
  const LqrSimulationSummary& s = r.summary;
  EXPECT_EQ(s.controller_updates, 30 * 144);
  EXPECT_DOUBLE_EQ(s.days_simulated, 30.0);
  EXPECT_FALSE(s.converged);  // 30 days are not enough (Delta theta ~ -11 deg)
  EXPECT_FALSE(s.days_to_convergence_radius.has_value());
  EXPECT_TRUE(s.within_linearisation_bound);
  EXPECT_TRUE(s.within_saturation_analysis);
  ASSERT_EQ(s.checkpoints.size(), 1u);
  EXPECT_DOUBLE_EQ(s.checkpoints[0].day, 10.0);  // (the bundled 100 and 250 days lie beyond 30: not reported)
  EXPECT_DOUBLE_EQ(s.checkpoints[0].delta_theta_deg, at_day(r, 10.0).delta_theta_rad / kDegToRad);
  EXPECT_LE(s.final.window_distance_min_km, s.final.distance_km);
  EXPECT_GE(s.final.window_distance_max_km, s.final.distance_km);
  EXPECT_NEAR(s.final.decay_chaser_km, 1e-3 * (r.records.front().a_mean_chaser_m - r.records.back().a_mean_chaser_m),
              1e-12);
  // Paper's Sec. IV A: ||PB||/lambda_min = 2e8 and eta_bar = 4.86966e-11 1/km, radius ~0.02.
  EXPECT_NEAR(s.pb_over_lambda_min, 2e8, 0.01e8);
  EXPECT_NEAR(s.eta_bar_normalised, 4.86966e-11, 0.0005e-11);
  EXPECT_NEAR(s.convergence_radius_normalised, 0.0195, 0.0005);
  EXPECT_LT(s.max_abs_eta_normalised, s.eta_bar_normalised);
  EXPECT_TRUE(s.space_weather_substituted_days.empty());
}

TEST(LqrSimulator, RelativeMeanLongitudeAddsTheNodeDifference) {
  // D'Amico (2010) Eq. 2.2: delta lambda = Delta u + cos(i) Delta Omega; Mazal Eq. 11 is Delta u alone.
  astro::MeanKeplerian c, t;
  c.a_m = t.a_m = 6800e3;
  c.i_rad = t.i_rad = 10.0 * kDegToRad;
  c.raan_rad = 1e-3;
  c.argp_rad = 0.2;
  c.M_rad = 0.1;
  t.argp_rad = 0.25;
  t.M_rad = 0.05;
  const lqr::MeanRelativeState paper =
      controller::lqr_relative_state(c, t, controller::LqrRelativeAngle::kArgumentOfLatitude);
  const lqr::MeanRelativeState rml =
      controller::lqr_relative_state(c, t, controller::LqrRelativeAngle::kRelativeMeanLongitude);
  EXPECT_NEAR(paper.delta_theta_rad, 0.0, 1e-15);
  EXPECT_NEAR(rml.delta_theta_rad, std::cos(10.0 * kDegToRad) * 1e-3, 1e-15);
  EXPECT_EQ(rml.delta_a_m, paper.delta_a_m);
  EXPECT_EQ(parse_lqr_scenario(R"({"method": "lqr", "epoch": "2010-01-11T12:23:00Z",
                                   "controller": {"relative_angle": "relative_mean_longitude"}})", "rml")
                .controller.options.relative_angle,
            controller::LqrRelativeAngle::kRelativeMeanLongitude);
}

LqrScenario short_case(double days) {
  LqrScenario s = test::bundled_case("mazal-case-4");  // Cook, co-rotation, J2..J8: every truth model
  s.days = days;
  s.output.final_window_days = std::min(1.0, days);
  s.output.checkpoint_days = {};
  return s;
}

TEST(LqrSimulator, ThreadsChangeNothing) {
  LqrScenario s = short_case(0.5);
  s.propagation.parallel = true;
  const LqrSimulationResult a = run_lqr_simulation(s, test::cssi());
  s.propagation.parallel = false;
  const LqrSimulationResult b = run_lqr_simulation(s, test::cssi());
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t k = 0; k < a.records.size(); ++k) {
    EXPECT_EQ(a.records[k].distance_m, b.records[k].distance_m) << k;
    EXPECT_EQ(a.records[k].beta_target_rad, b.records[k].beta_target_rad) << k;
  }
}

TEST(LqrSimulator, OdNoiseIsSeeded) {
  LqrScenario s = short_case(0.25);
  s.od.position_sigma_m = 10.0;
  s.od.velocity_sigma_m_s = 0.01;
  const LqrSimulationResult a = run_lqr_simulation(s, test::cssi());
  const LqrSimulationResult b = run_lqr_simulation(s, test::cssi());
  s.seed = 2;
  const LqrSimulationResult c = run_lqr_simulation(s, test::cssi());
  EXPECT_EQ(a.summary.seed, 1u);
  EXPECT_EQ(c.summary.seed, 2u);
  bool differs = false;
  for (std::size_t k = 0; k < a.records.size(); ++k) {
    EXPECT_EQ(a.records[k].nu_desired_per_m, b.records[k].nu_desired_per_m) << k;
    differs = differs || a.records[k].nu_desired_per_m != c.records[k].nu_desired_per_m;
  }
  EXPECT_TRUE(differs);
}

TEST(LqrSimulator, ReentryEndsTheRunAsData) {
  LqrScenario s = test::bundled_case("mazal-case-1");
  s.chaser.a_km = 6500.0;  // ~120 km: the box falls below the 80 km interface within hours
  s.target.a_km = 6500.01;
  s.days = 2.0;
  s.output.checkpoint_days = {};
  const astro::ConstantSpaceWeather quiet(75.0, 75.0, 5.0);
  const LqrSimulationResult r = run_lqr_simulation(s, quiet);
  EXPECT_EQ(r.summary.status, "stopped");
  EXPECT_NE(r.summary.message.find("altitude"), std::string::npos) << r.summary.message;
  EXPECT_FALSE(r.summary.converged);
  EXPECT_FALSE(r.records.empty());
  EXPECT_LT(r.summary.days_simulated, 2.0);
}

TEST(LqrSimulator, ProgressAndRecordInterval) {
  LqrScenario s = short_case(2.0);
  s.output.record_interval_s = 3600.0;
  std::vector<double> seen;
  const LqrSimulationResult r =
      run_lqr_simulation(s, test::cssi(), [&](double done, double total) {
        EXPECT_EQ(total, 2.0);
        seen.push_back(done);
      });
  EXPECT_EQ(r.records.size(), 49u);  // 0, 1, ..., 48 h
  EXPECT_DOUBLE_EQ(r.records[1].t_s, 3600.0);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_DOUBLE_EQ(seen.back(), 2.0);
}

/// An external controller that is the in-process cycle behind the seam, its state through JSON text every cycle
/// (as dragfleetd keeps it), recording what it was told and what it answered; `fail_at_cycle` makes that cycle
/// plan nothing.
class RecordingController final : public ExternalLqrController {
 public:
  std::string name() const override { return "recorder"; }
  void configure(const controller::LqrCycleOptions& options, double mass_kg, double cycle_interval_s) override {
    ++configured;
    options_ = options;
    mass_kg_ = mass_kg;
    interval_s = cycle_interval_s;
  }
  controller::LqrCyclePlan run_cycle(const astro::Epoch& epoch, const astro::CartesianState& chaser_od,
                                     const astro::CartesianState& target_od) override {
    epochs.push_back(epoch);
    od_epochs_match = od_epochs_match && chaser_od.epoch == epoch && target_od.epoch == epoch;
    if (static_cast<int>(plans.size()) == fail_at_cycle) {
      controller::LqrCyclePlan p;
      p.status = controller::LqrCycleStatus::kFailed;
      p.message = "the recorder refuses";
      return p;
    }
    controller::LqrRendezvous r(options_, mass_kg_, {},
                                controller::lqr_state_from_json(nlohmann::json::parse(state_json)));
    plans.push_back(r.run_cycle(epoch, chaser_od, target_od));
    state_json = controller::lqr_state_to_json(r.state()).dump();
    return plans.back();
  }
  int configured = 0;
  double interval_s = 0.0;
  int fail_at_cycle = -1;
  bool od_epochs_match = true;
  std::vector<astro::Epoch> epochs;
  std::vector<controller::LqrCyclePlan> plans;
  std::string state_json = controller::lqr_state_to_json(controller::LqrCycleState{}).dump();
  const controller::LqrCycleOptions& options() const { return options_; }

 private:
  controller::LqrCycleOptions options_;
  double mass_kg_ = 0.0;
};

TEST(LqrSimulator, ADailyCycleFliesTheScheduleItPlannedAndTheSeamChangesNothing) {
  LqrScenario s = test::bundled_case("mazal-case-1");  // one cycle a day, density estimate on
  s.days = 4.0;
  s.output.checkpoint_days = {};
  ASSERT_EQ(s.controller.cycle_interval_s, 86400.0);
  const LqrSimulationResult in_process = run_lqr_simulation(s, test::cssi());
  RecordingController recorder;
  const LqrSimulationResult external = run_lqr_simulation(s, test::cssi(), {}, &recorder);
  ASSERT_EQ(external.summary.status, "completed") << external.summary.message;
  EXPECT_EQ(in_process.summary.controller, "in process");
  EXPECT_EQ(external.summary.controller, "recorder");
  // Configured once with what the daemon would decode; a cycle at the start of each day, OD at the cycle epoch.
  EXPECT_EQ(recorder.configured, 1);
  EXPECT_EQ(recorder.interval_s, 86400.0);
  EXPECT_EQ(controller::encode_lqr_options(recorder.options()), controller::encode_lqr_options(lqr_run_options(s)));
  ASSERT_EQ(recorder.epochs.size(), 4u);
  for (int d = 0; d < 4; ++d) EXPECT_EQ(recorder.epochs[d], s.epoch + d * kSecondsPerDay);
  EXPECT_TRUE(recorder.od_epochs_match);
  EXPECT_EQ(external.summary.cycles, 4);
  EXPECT_EQ(external.summary.controller_updates, 4 * 144);
  // Each step flies the sample of the day's schedule, and the seam (with the state through JSON) changes nothing.
  ASSERT_EQ(external.records.size(), in_process.records.size());
  for (std::size_t k = 0; k + 1 < external.records.size(); ++k) {
    const auto& sample = recorder.plans[k / 144].schedule.samples[k % 144];
    EXPECT_EQ(external.records[k].beta_chaser_rad, sample.beta_chaser_rad) << k;
    EXPECT_EQ(external.records[k].beta_target_rad, sample.beta_target_rad) << k;
    EXPECT_EQ(external.records[k].nu_applied_per_m, sample.nu_applied_per_m) << k;
    EXPECT_EQ(external.records[k].distance_m, in_process.records[k].distance_m) << k;
  }
  // The day-1 cycle re-estimated the densities from day 0's decay: the density that with the nominal C_B
  // (C_D* = 2.2) gives the truth's drag over the day, i.e. int rho u_true dt / int u*(beta) dt (Eq. 10, 16), to the
  // first-order Brouwer residual of a_bar (~0.5 m of ~20 m a day).
  EXPECT_EQ(recorder.plans[0].density_source, "options");
  EXPECT_EQ(recorder.plans[1].density_source, "decay estimate");
  const double psi = std::atan(0.01 / 0.06), cb0 = 2.2 * std::hypot(0.06, 0.01) / (2.0 * 5.0);
  double drag_c = 0.0, u_c = 0.0, drag_t = 0.0, u_t = 0.0;
  for (std::size_t k = 0; k < 144; ++k) {
    const LqrStepRecord& x = in_process.records[k];
    drag_c += x.rho_chaser_kg_m3 * x.u_chaser_m2_kg;
    drag_t += x.rho_target_kg_m3 * x.u_target_m2_kg;
    u_c += cb0 * std::cos(x.beta_chaser_rad - psi);
    u_t += cb0 * std::cos(x.beta_target_rad - psi);
  }
  EXPECT_NEAR(recorder.plans[1].config.densities.rho_chaser_kg_m3, drag_c / u_c, 0.05 * drag_c / u_c);
  EXPECT_NEAR(recorder.plans[1].config.densities.rho_target_kg_m3, drag_t / u_t, 0.05 * drag_t / u_t);
  EXPECT_EQ(external.summary.final.distance_km, in_process.summary.final.distance_km);
}

TEST(LqrSimulator, ACycleEveryHoldIsTheSampledLoopAndACycleThatPlansNothingStopsTheRun) {
  LqrScenario s = test::bundled_case("mazal-case-1");
  s.days = 1.0;
  s.output.checkpoint_days = {};
  s.controller.cycle_interval_s = 600.0;
  s.controller.options.estimate_density = false;
  const LqrSimulationResult r = run_lqr_simulation(s, test::cssi());
  EXPECT_EQ(r.summary.cycles, 144);
  EXPECT_EQ(r.summary.cycle_interval_s, 600.0);
  s.controller.cycle_interval_s = 86400.0;
  s.days = 3.0;
  RecordingController recorder;
  recorder.fail_at_cycle = 2;
  const LqrSimulationResult stopped = run_lqr_simulation(s, test::cssi(), {}, &recorder);
  EXPECT_EQ(stopped.summary.status, "stopped");
  EXPECT_NE(stopped.summary.message.find("the recorder refuses"), std::string::npos) << stopped.summary.message;
  EXPECT_EQ(stopped.records.size(), 2u * 144u);  // the two days flown; the third cycle's epoch is not recorded
  EXPECT_DOUBLE_EQ(stopped.summary.days_simulated, 2.0 - 600.0 / kSecondsPerDay);
  EXPECT_FALSE(stopped.summary.converged);
}

TEST(LqrSimulator, WithTheEclipseRuleTheTruthFliesEveryPieceOfTheSchedule) {
  LqrScenario s = test::bundled_case("mazal-case-1-eclipse");
  s.days = 3.0;
  s.output.checkpoint_days = {};
  ASSERT_EQ(s.controller.options.blackouts.rules.size(), 1u);
  RecordingController recorder;
  const LqrSimulationResult external = run_lqr_simulation(s, test::cssi(), {}, &recorder);
  const LqrSimulationResult in_process = run_lqr_simulation(s, test::cssi());
  ASSERT_EQ(external.summary.status, "completed") << external.summary.message;
  ASSERT_EQ(recorder.plans.size(), 3u);
  double planned_c = 0.0, planned_t = 0.0;
  std::int64_t intervals = 0;
  for (std::size_t d = 0; d < 3; ++d) {
    const auto& samples = recorder.plans[d].schedule.samples;
    intervals += static_cast<std::int64_t>(recorder.plans[d].chaser_blackouts.size() + recorder.plans[d].target_blackouts.size());
    std::size_t hold = 0;
    for (std::size_t j = 0; j + 1 < samples.size(); ++j) {
      const double dt = samples[j + 1].t_s - samples[j].t_s;
      if (samples[j].chaser_blackout) planned_c += dt;
      if (samples[j].target_blackout) planned_t += dt;
      if (!samples[j].hold_start) continue;
      // The record of this hold: its command as flown from the hold's start.
      const LqrStepRecord& rec = external.records[d * 144 + hold++];
      EXPECT_EQ(rec.beta_chaser_rad, samples[j].beta_chaser_rad);
      EXPECT_EQ(rec.beta_target_rad, samples[j].beta_target_rad);
      if (samples[j].chaser_blackout) {
        EXPECT_EQ(rec.beta_chaser_rad, lqr::kBlackoutPitchRad);
      }
    }
    EXPECT_EQ(hold, 144u);
  }
  // ~38 % of the time in the shadow at this season's beta angle.
  EXPECT_NEAR(external.summary.blackout_hours_chaser, planned_c / 3600.0, 1e-6);
  EXPECT_NEAR(external.summary.blackout_hours_target, planned_t / 3600.0, 1e-6);
  EXPECT_GT(planned_c / (3.0 * kSecondsPerDay), 0.3);
  EXPECT_LT(planned_c / (3.0 * kSecondsPerDay), 0.45);
  EXPECT_EQ(external.summary.blackout_intervals, intervals);
  // The seam changes nothing, and the rule changes the flight (against the same days of case I).
  EXPECT_EQ(external.summary.final.distance_km, in_process.summary.final.distance_km);
  EXPECT_EQ(in_process.summary.blackout_hours_chaser, external.summary.blackout_hours_chaser);
  LqrScenario plain = test::bundled_case("mazal-case-1");
  plain.days = 3.0;
  plain.output.checkpoint_days = {};
  EXPECT_NE(run_lqr_simulation(plain, test::cssi()).summary.final.decay_chaser_km, in_process.summary.final.decay_chaser_km);
}

}  // namespace
}  // namespace dragfleet::sim
