// Tests of the cycle-to-cycle pair filter (estimator/relative_state_filter.hpp). References: exact kinematics of
// a pair under a piecewise-constant relative acceleration (theta = theta0 + theta_dot0 T + a T^2 / 2), Monte Carlo
// of the OD noise with a fixed seed (the filter's reported covariance must match its actual errors), and the
// single-OD noise model sigma_theta_dot = sqrt(2) 3 sigma_v / a (the mean-motion change of an along-track error).
#include "estimator/relative_state_filter.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <utility>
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
  const double n = std::sqrt(astro::constants::kMuEarth / (kA * kA * kA));
  // The mean angle: 10 m along-track and the 1 cm/s radial velocity's 2 sigma_v / n = 18.4 m.
  EXPECT_NEAR(z.sigma_theta_rad, std::sqrt(2.0) * std::hypot(10.0, 2.0 * 0.01 / n) / kA, 1e-15);
  // 10 m radial and 1 cm/s along-track per satellite: sqrt(2) hypot(3 n 10 m, 3 x 1 cm/s) / a = 0.047 deg/day.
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

// The mean angle a line fit recovers from one noisy state: two-body RK4 over the estimator's fit (one day from
// the state's epoch, 60 s samples, theta_osc about the unperturbed circular reference, least-squares line), its
// intercept's scatter over seeded per-axis (ECI) Gaussian states.
double fitted_mean_angle_scatter(double sr, double sv, int trials) {
  const double mu = astro::constants::kMuEarth;
  const double n = std::sqrt(mu / (kA * kA * kA));
  std::mt19937_64 rng(2025);
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto accel = [mu](const std::array<double, 6>& y) {
    const double r = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
    const double k = -mu / (r * r * r);
    return std::array<double, 6>{y[3], y[4], y[5], k * y[0], k * y[1], k * y[2]};
  };
  const double h = 20.0;
  const int steps_per_sample = 3, samples = 1441;
  double sum = 0.0, sum2 = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    std::array<double, 6> y{kA + sr * gauss(rng), sr * gauss(rng),  sr * gauss(rng),
                            sv * gauss(rng),      std::sqrt(mu / kA) + sv * gauss(rng), sv * gauss(rng)};
    double st = 0.0, sth = 0.0, stt = 0.0, stth = 0.0, previous = 0.0, turns = 0.0;
    for (int k = 0; k < samples; ++k) {
      const double t = k * steps_per_sample * h;
      double th = std::atan2(y[1], y[0]) - n * t;
      th -= astro::constants::kTwoPi * std::round(th / astro::constants::kTwoPi);
      if (k > 0) turns += astro::constants::kTwoPi * std::round((previous - th) / astro::constants::kTwoPi);
      previous = th;
      th += turns;
      st += t;
      sth += th;
      stt += t * t;
      stth += t * th;
      for (int j = 0; j < steps_per_sample; ++j) {
        const auto k1 = accel(y);
        std::array<double, 6> y2, y3, y4;
        for (int i = 0; i < 6; ++i) y2[i] = y[i] + 0.5 * h * k1[i];
        const auto k2 = accel(y2);
        for (int i = 0; i < 6; ++i) y3[i] = y[i] + 0.5 * h * k2[i];
        const auto k3 = accel(y3);
        for (int i = 0; i < 6; ++i) y4[i] = y[i] + h * k3[i];
        const auto k4 = accel(y4);
        for (int i = 0; i < 6; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      }
    }
    const double m = samples;
    const double slope = (m * stth - st * sth) / (m * stt - st * st);
    const double intercept = (sth - slope * st) / m;
    sum += intercept;
    sum2 += intercept * intercept;
  }
  const double mean = sum / trials;
  return std::sqrt(sum2 / trials - mean * mean);
}

TEST(RelativeStateFilter, TheAngleSigmaOfOneStateIsTheScatterOfItsFittedMeanAngle) {
  // Independent path (fitted_mean_angle_scatter) against the model's per-satellite sigma (the pair's / sqrt 2), for
  // a GPS fix (10 m, 1 cm/s: the radial velocity's 2 sigma_v / n = 18 m beside the 10 m of position) and for a
  // kilometre-level velocity (50 m, 0.9 m/s: 1.6 km, 33 x what the position alone gives - a family draw whose pair
  // filters, weighing theta at 50 m, saw innovations 10 x their sigma).
  for (const auto& [sr, sv] : {std::pair{10.0, 0.01}, std::pair{50.0, 0.9}}) {
    const double scatter = fitted_mean_angle_scatter(sr, sv, 1500);
    const double model = measurement_from_od_noise(0.0, 0.0, sr, sv, kA).sigma_theta_rad / std::sqrt(2.0);
    EXPECT_NEAR(scatter / model, 1.0, 0.06) << sr << " m, " << sv << " m/s";
    EXPECT_GT(scatter / (sr / kA), 1.5);  // the position alone is not the angle's error
    RecordProperty("scatter_m_" + std::to_string(static_cast<int>(sr)), std::to_string(scatter * kA));
    RecordProperty("model_m_" + std::to_string(static_cast<int>(sr)), std::to_string(model * kA));
  }
}

TEST(RelativeStateFilter, TheFitsSigmasAddInQuadratureAndBadOnesAreRefused) {
  const PairMeasurement z = measurement_from_od_noise(0.1, 1e-8, 10.0, 0.01, kA);
  const PairMeasurement w = with_fit_sigmas(z, 3e-5, 4e-10);
  EXPECT_EQ(w.theta_rad, z.theta_rad);
  EXPECT_EQ(w.theta_dot_rad_s, z.theta_dot_rad_s);
  EXPECT_NEAR(w.sigma_theta_rad, std::sqrt(z.sigma_theta_rad * z.sigma_theta_rad + 9e-10), 1e-18);
  EXPECT_NEAR(w.sigma_theta_dot_rad_s, std::sqrt(z.sigma_theta_dot_rad_s * z.sigma_theta_dot_rad_s + 16e-20), 1e-22);
  const PairMeasurement same = with_fit_sigmas(z, 0.0, 0.0);  // a noise-free fit leaves the OD's sigmas
  EXPECT_EQ(same.sigma_theta_rad, z.sigma_theta_rad);
  EXPECT_EQ(same.sigma_theta_dot_rad_s, z.sigma_theta_dot_rad_s);
  EXPECT_THROW(with_fit_sigmas(z, -1e-6, 0.0), InvalidArgument);
  EXPECT_THROW(with_fit_sigmas(z, 0.0, std::nan("")), InvalidArgument);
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
