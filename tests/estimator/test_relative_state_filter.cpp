// Tests of the cycle-to-cycle pair filter (estimator/relative_state_filter.hpp). References: exact kinematics of
// a pair under a piecewise-constant relative acceleration (theta = theta0 + theta_dot0 T + a T^2 / 2), Monte Carlo
// of the OD noise with a fixed seed (the filter's reported covariance must match its actual errors), and the
// single-OD noise model sigma_theta_dot = sqrt(2) 3 sigma_v / a (the mean-motion change of an along-track error).
#include "estimator/relative_state_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::estimator {
namespace {

constexpr double kDay = 86400.0;
constexpr double kDeg = astro::constants::kDegToRad;
constexpr double kA = 6853e3;  // [m] 475 km

TEST(RelativeStateFilter, NoiseModelOfASingleOdState) {
  const PairMeasurement z = measurement_from_od_noise(0.1, 1e-8, 10.0, 0.01, kA);
  EXPECT_NEAR(z.sigma_theta_rad, std::sqrt(2.0) * 10.0 / kA, 1e-15);
  // 10 m radial and 1 cm/s along-track per satellite: sqrt(2) hypot(3 n 10 m, 3 x 1 cm/s) / a = 0.047 deg/day.
  const double n = std::sqrt(astro::constants::kMuEarth / (kA * kA * kA));
  EXPECT_NEAR(z.sigma_theta_dot_rad_s, std::sqrt(2.0) * std::hypot(3.0 * n * 10.0, 3.0 * 0.01) / kA, 1e-18);
  EXPECT_GT(z.sigma_theta_dot_rad_s / kDeg * kDay, 0.045);
}

TEST(RelativeStateFilter, TheRateSigmaOfOneStateIsTheScatterOfItsVisVivaMeanMotion) {
  // Independent path: 20000 states of a circular orbit at kA with per-axis (ECI) Gaussian noise, 836 m and 0.16 m/s
  // (a kilometre-level OD product), each state's a from vis-viva, 1 / a = 2 / r - v^2 / mu, and its mean motion
  // error n(a) - n; the sample scatter against the model's per-satellite sigma (the pair's / sqrt 2). With the
  // velocity term alone the model would say 0.40 deg/day; the radial position error makes it 2.0 deg/day (measured scatter 2.06).
  const double mu = astro::constants::kMuEarth;
  const double n = std::sqrt(mu / (kA * kA * kA));
  const double sr = 836.0, sv = 0.16;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> gauss(0.0, 1.0);
  double sum = 0.0, sum2 = 0.0;
  const int trials = 20000;
  for (int k = 0; k < trials; ++k) {
    const double x = kA + sr * gauss(rng), y = sr * gauss(rng), zz = sr * gauss(rng);
    const double vx = sv * gauss(rng), vy = std::sqrt(mu / kA) + sv * gauss(rng), vz = sv * gauss(rng);
    const double r = std::sqrt(x * x + y * y + zz * zz);
    const double a = 1.0 / (2.0 / r - (vx * vx + vy * vy + vz * vz) / mu);
    const double dn = std::sqrt(mu / (a * a * a)) - n;
    sum += dn;
    sum2 += dn * dn;
  }
  const double mean = sum / trials;
  const double scatter = std::sqrt(sum2 / trials - mean * mean);
  const double model = measurement_from_od_noise(0.0, 0.0, sr, sv, kA).sigma_theta_dot_rad_s / std::sqrt(2.0);
  EXPECT_NEAR(scatter / model, 1.0, 0.03);
  RecordProperty("scatter_deg_per_day", std::to_string(scatter / kDeg * kDay));
  RecordProperty("model_deg_per_day", std::to_string(model / kDeg * kDay));
}

TEST(RelativeStateFilter, ExactModelAndExactMeasurementsStayExact) {
  // A pair flown through 40 days of alternating commands; measurements without noise (but with their nominal sigmas):
  // the prediction equals the truth, so every update returns the truth.
  const double accel = 0.2 * kDeg / (kDay * kDay);
  double th = 0.3, v = -2e-8;
  PairEstimate e = initial_estimate(measurement_from_od_noise(th, v, 10.0, 0.01, kA));
  for (int k = 0; k < 40; ++k) {
    const double a = (k % 7 < 3 ? accel : -0.5 * accel);
    const double d_th = 0.5 * a * kDay * kDay, d_v = a * kDay;
    PairProcessModel m{kDay, d_th, d_v, 0.3, 0.01 * accel};
    th += v * kDay + d_th;
    v += d_v;
    e = filter_pair(e, m, measurement_from_od_noise(std::remainder(th, astro::constants::kTwoPi), v, 10.0, 0.01, kA));
    ASSERT_NEAR(std::remainder(e.theta_rad - th, astro::constants::kTwoPi), 0.0, 1e-12) << k;
    ASSERT_NEAR(e.theta_dot_rad_s, v, 1e-18) << k;
  }
}

TEST(RelativeStateFilter, RateErrorFallsWellBelowTheSingleOdNoiseAndMatchesItsCovariance) {
  // 2000 independent pairs x 30 daily cycles, OD noise 10 m / 1 cm/s, commanded effects known to 10 %: after 30
  // cycles the RMS rate error is a small fraction of the single-OD sigma, and within 25 % of sqrt(p_vv).
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double accel = 0.01 * kDeg / (kDay * kDay);
  double sum_err2 = 0.0, sum_p = 0.0, sigma_single = 0.0;
  const int pairs = 2000;
  for (int p = 0; p < pairs; ++p) {
    double th = 1.0, v = 1e-8;
    auto measure = [&](double t, double r) {
      PairMeasurement z = measurement_from_od_noise(t, r, 10.0, 0.01, kA);
      z.theta_rad += z.sigma_theta_rad * n01(rng);
      z.theta_dot_rad_s += z.sigma_theta_dot_rad_s * n01(rng);
      return z;
    };
    PairEstimate e = initial_estimate(measure(th, v));
    sigma_single = measurement_from_od_noise(0, 0, 10.0, 0.01, kA).sigma_theta_dot_rad_s;
    for (int k = 0; k < 30; ++k) {
      const double a_model = (k % 10 < 5 ? accel : 0.0);
      const double a_true = a_model * (1.0 + 0.1 * n01(rng));  // authority known to 10 % (1 sigma)
      th += v * kDay + 0.5 * a_true * kDay * kDay;
      v += a_true * kDay;
      PairProcessModel m{kDay, 0.5 * a_model * kDay * kDay, a_model * kDay, 0.1, 0.0};
      e = filter_pair(e, m, measure(th, v));
    }
    sum_err2 += (e.theta_dot_rad_s - v) * (e.theta_dot_rad_s - v);
    sum_p += e.p_vv;
  }
  const double rms = std::sqrt(sum_err2 / pairs);
  const double reported = std::sqrt(sum_p / pairs);
  EXPECT_LT(rms, 0.2 * sigma_single);
  EXPECT_NEAR(rms / reported, 1.0, 0.25);
  RecordProperty("rate_rms_over_single_od", std::to_string(rms / sigma_single));
}

TEST(RelativeStateFilter, NearPerfectOdWithALargeCommandedEffectReturnsTheMeasurement) {
  // Noise-free OD (the 1 mm / 1 um/s floors) after a day of full sin-105 authority with a 30 % authority
  // uncertainty: P is dominated by the rank-one commanded term and R is ~1e-20; the estimate must be the
  // measurement (a joint 2x2 update loses it to cancellation: a 2 pi jump was seen in closed loop).
  const double accel = 0.3 * kDeg / (kDay * kDay);
  PairEstimate e = initial_estimate(measurement_from_od_noise(1.0, 1e-8, 0.0, 0.0, kA));
  for (int k = 0; k < 30; ++k) {
    PairProcessModel m{kDay, 0.5 * accel * kDay * kDay, accel * kDay, 0.3, 0.05 * accel};
    const double th_true = e.theta_rad + e.theta_dot_rad_s * kDay + 0.4 * accel * kDay * kDay;  // 20 % short
    const double v_true = e.theta_dot_rad_s + 0.8 * accel * kDay;
    e = filter_pair(e, m, measurement_from_od_noise(th_true, v_true, 0.0, 0.0, kA));
    ASSERT_NEAR(e.theta_rad, th_true, 1e-8) << k;
    ASSERT_NEAR(e.theta_dot_rad_s, v_true, 1e-12) << k;
    ASSERT_GT(e.p_tt, 0.0);
    ASSERT_GT(e.p_vv, 0.0);
  }
}

TEST(RelativeStateFilter, RejectsBadInput) {
  const PairMeasurement ok = measurement_from_od_noise(0.0, 0.0, 10.0, 0.01, kA);
  PairMeasurement bad = ok;
  bad.sigma_theta_rad = 0.0;
  EXPECT_THROW(initial_estimate(bad), InvalidArgument);
  PairProcessModel m{-1.0, 0.0, 0.0, 0.3, 0.0};
  EXPECT_THROW(filter_pair(initial_estimate(ok), m, ok), InvalidArgument);
  EXPECT_THROW(measurement_from_od_noise(0.0, 0.0, 10.0, 0.01, -1.0), InvalidArgument);
}

}  // namespace
}  // namespace dragfleet::estimator
