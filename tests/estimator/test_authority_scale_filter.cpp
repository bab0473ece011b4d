// Tests of the authority-scale filter (estimator/authority_scale_filter.hpp). References: the batch weighted least
// squares of (theta_0, theta_dot_0, d, s_sat, s_ref) over the same measurements - with no process noise the Kalman
// filter is that estimate exactly (an independent code path: one normal-equation solve instead of the recursion);
// a Monte Carlo of the OD noise with fixed seeds (the reported sigma must match the actual scatter); the
// rescaling's invariant (the physical effects s a kept).
#include "estimator/authority_scale_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::estimator {
namespace {

constexpr double kDay = 86400.0;
constexpr double kDeg = astro::constants::kDegToRad;
constexpr double kA = 6893e3;                               // [m] ~515 km
constexpr double kAuthority = 0.1 * kDeg / (kDay * kDay);   // the satellite's: 0.1 deg/day^2 in high drag
constexpr double kReference = 0.09 * kDeg / (kDay * kDay);  // the reference's

/// A pair flown for `days` one-day cycles: the satellite in blocks of 10 days of high drag and 10 of low, the
/// reference at a base duty 0.35 with a high-drag week every 25 days; the truth gets s_sat and s_ref of the
/// modelled authorities and a constant free acceleration d_true.
struct Flight {
  std::vector<AuthorityScaleProcess> steps;  // the commands' modelled effects, per interval
  std::vector<PairMeasurement> z;            // at every cycle epoch, z[0] at day 0
};

Flight fly(double s_sat, double s_ref, double d_true, double sigma_pos_m, double sigma_vel_m_s, int days,
           std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Flight f;
  double th = 0.3, v = -1.0 * kDeg / kDay;
  auto measure = [&] {
    PairMeasurement m = measurement_from_od_noise(th, v, sigma_pos_m, sigma_vel_m_s, kA);
    m.theta_rad += m.sigma_theta_rad * g(rng);
    m.theta_dot_rad_s += m.sigma_theta_dot_rad_s * g(rng);
    return m;
  };
  f.z.push_back(measure());
  for (int k = 0; k < days; ++k) {
    const double u_sat = (k / 10) % 2 == 0 ? 1.0 : 0.0;
    const double u_ref = k % 25 < 7 ? 1.0 : 0.35;
    AuthorityScaleProcess m;
    m.interval_s = kDay;
    m.satellite_theta_rad = 0.5 * kAuthority * u_sat * kDay * kDay;
    m.satellite_theta_dot_rad_s = kAuthority * u_sat * kDay;
    m.reference_theta_rad = 0.5 * kReference * u_ref * kDay * kDay;
    m.reference_theta_dot_rad_s = kReference * u_ref * kDay;
    const double accel = s_sat * kAuthority * u_sat - s_ref * kReference * u_ref + d_true;
    th += v * kDay + 0.5 * accel * kDay * kDay;
    v += accel * kDay;
    f.steps.push_back(m);
    f.z.push_back(measure());
  }
  return f;
}

AuthorityScaleEstimate run(const Flight& f, const AuthorityScalePriors& priors) {
  AuthorityScaleEstimate x = initial_authority_scale(f.z[0], priors);
  for (std::size_t k = 0; k < f.steps.size(); ++k) {
    AuthorityScaleProcess m = f.steps[k];
    m.fluctuation_sigma = 0.0;  // the flights' authority is exactly s x the model
    m.scale_walk_sigma_per_day = 0.0;
    x = filter_authority_scale(x, m, f.z[k + 1]);
  }
  return x;
}

const AuthorityScalePriors kPriors{0.3, 0.1 * kAuthority};

TEST(AuthorityScaleFilter, WithoutProcessNoiseItIsTheBatchLeastSquaresEstimate) {
  const double d_true = 0.004 * kDeg / (kDay * kDay);
  const Flight f = fly(0.6, 0.9, d_true, 800.0, 0.5, 60, 7);
  const AuthorityScaleEstimate x = run(f, kPriors);
  // Batch: theta_k = theta_0 + t_k theta_dot_0 + t_k^2 / 2 d + s_sat A_k - s_ref B_k, theta_dot_k = theta_dot_0 +
  // t_k d + s_sat A'_k - s_ref B'_k (A_k, B_k the commands' cumulative effects), every z_k weighted by its sigmas,
  // and the priors d ~ N(0, sd^2), s ~ N(1, 0.3^2).
  using Vec = Eigen::Matrix<double, 5, 1>;
  Eigen::Matrix<double, 5, 5> n = Eigen::Matrix<double, 5, 5>::Zero();
  Vec b = Vec::Zero();
  n(2, 2) += 1.0 / (kPriors.free_accel_sigma_rad_s2 * kPriors.free_accel_sigma_rad_s2);
  for (int i : {3, 4}) {
    n(i, i) += 1.0 / (kPriors.scale_sigma * kPriors.scale_sigma);
    b(i) += 1.0 / (kPriors.scale_sigma * kPriors.scale_sigma);
  }
  double a = 0.0, adot = 0.0, r = 0.0, rdot = 0.0;
  for (std::size_t k = 0; k < f.z.size(); ++k) {
    if (k > 0) {
      const AuthorityScaleProcess& m = f.steps[k - 1];
      a += adot * kDay + m.satellite_theta_rad;
      adot += m.satellite_theta_dot_rad_s;
      r += rdot * kDay + m.reference_theta_rad;
      rdot += m.reference_theta_dot_rad_s;
    }
    const double t = static_cast<double>(k) * kDay;
    Vec h_theta, h_rate;
    h_theta << 1.0, t, 0.5 * t * t, a, -r;
    h_rate << 0.0, 1.0, t, adot, -rdot;
    const double w_theta = 1.0 / (f.z[k].sigma_theta_rad * f.z[k].sigma_theta_rad);
    const double w_rate = 1.0 / (f.z[k].sigma_theta_dot_rad_s * f.z[k].sigma_theta_dot_rad_s);
    n += w_theta * h_theta * h_theta.transpose() + w_rate * h_rate * h_rate.transpose();
    b += w_theta * h_theta * f.z[k].theta_rad + w_rate * h_rate * f.z[k].theta_dot_rad_s;
  }
  const Vec batch = n.ldlt().solve(b);
  const Eigen::Matrix<double, 5, 5> cov = n.inverse();
  for (int i : {3, 4}) {
    EXPECT_NEAR(x.x[static_cast<std::size_t>(i)], batch(i), 1e-6 * std::sqrt(cov(i, i)));
  }
  EXPECT_NEAR(x.x[2], batch(2), 1e-6 * std::sqrt(cov(2, 2)));
  EXPECT_NEAR(x.satellite_scale_sigma(), std::sqrt(cov(3, 3)), 1e-6 * std::sqrt(cov(3, 3)));
  EXPECT_NEAR(x.reference_scale_sigma(), std::sqrt(cov(4, 4)), 1e-6 * std::sqrt(cov(4, 4)));
  // Kilometre-level OD still measures the satellite's scale to a few percent within 60 days of such commands.
  EXPECT_LT(x.satellite_scale_sigma(), 0.05);
  EXPECT_NEAR(x.satellite_scale(), 0.6, 3.0 * x.satellite_scale_sigma());
  EXPECT_NEAR(x.reference_scale(), 0.9, 3.0 * x.reference_scale_sigma());
}

TEST(AuthorityScaleFilter, ItsSigmaIsTheScatterOfItsEstimatesOverTheOdNoise) {
  // 400 flights with independent OD noise (GPS-grade 10 m / 1 cm/s and kilometre-level 1 km / 1 m/s), the
  // satellite at 0.7 and the reference at 0.95 of the model, a free drift: the sample mean of s_sat within 3
  // standard errors of the truth and its scatter within 15 % of the reported sigma.
  const double d_true = -0.003 * kDeg / (kDay * kDay);
  for (const auto& [sp, sv] : {std::pair{10.0, 0.01}, std::pair{1000.0, 1.0}}) {
    double sum = 0.0, sum2 = 0.0, sigma = 0.0;
    const int runs = 400;
    for (int r = 0; r < runs; ++r) {
      const AuthorityScaleEstimate x = run(fly(0.7, 0.95, d_true, sp, sv, 40, 1000 + r), kPriors);
      sum += x.satellite_scale();
      sum2 += x.satellite_scale() * x.satellite_scale();
      sigma = x.satellite_scale_sigma();
    }
    const double mean = sum / runs;
    const double sd = std::sqrt(sum2 / runs - mean * mean);
    EXPECT_NEAR(mean, 0.7, 3.0 * sd / std::sqrt(runs)) << sp << " m";
    EXPECT_NEAR(sd / sigma, 1.0, 0.15) << sp << " m";
    std::printf("OD %.0f m / %.2f m/s: mean s_sat %.4f, scatter %.4f, reported sigma %.4f\n", sp, sv, mean, sd, sigma);
  }
}

TEST(AuthorityScaleFilter, RescalingKeepsThePhysicalEffectsAndBadInputIsRefused) {
  // A new BC estimate changes 1/BC_H - 1/BC_L: the scale carries the truth over to it (s delta kept).
  const PairMeasurement z = measurement_from_od_noise(0.0, 0.0, 10.0, 0.01, kA);
  AuthorityScaleEstimate x = initial_authority_scale(z, kPriors);
  x.satellite_inverse_bc_delta_m2_kg = 0.0333;
  x.reference_inverse_bc_delta_m2_kg = 0.030;
  x.x[3] = 0.6;
  x.x[4] = 0.9;
  const AuthorityScaleEstimate y = rescale(x, 0.025, 0.032);
  EXPECT_NEAR(y.satellite_scale() * 0.025, 0.6 * 0.0333, 1e-15);
  EXPECT_NEAR(y.reference_scale() * 0.032, 0.9 * 0.030, 1e-15);
  EXPECT_NEAR(y.satellite_scale_sigma() * 0.025, x.satellite_scale_sigma() * 0.0333, 1e-15);
  EXPECT_NEAR(y.reference_scale_sigma() * 0.032, x.reference_scale_sigma() * 0.030, 1e-15);
  EXPECT_EQ(y.x[0], x.x[0]);
  EXPECT_THROW(rescale(x, 0.0, 0.03), InvalidArgument);
  EXPECT_THROW(initial_authority_scale(z, {0.0, 0.0}), InvalidArgument);
  AuthorityScaleProcess m;
  m.interval_s = -1.0;
  EXPECT_THROW(filter_authority_scale(x, m, z), InvalidArgument);
}

}  // namespace
}  // namespace dragfleet::estimator
