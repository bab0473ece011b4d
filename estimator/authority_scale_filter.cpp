#include "estimator/authority_scale_filter.hpp"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::estimator {

namespace {

using Matrix5 = Eigen::Matrix<double, 5, 5>;
using Vector5 = Eigen::Matrix<double, 5, 1>;

Matrix5 covariance(const AuthorityScaleEstimate& e) {
  return Eigen::Map<const Eigen::Matrix<double, 5, 5, Eigen::RowMajor>>(e.p.data());
}

void store(const Vector5& m, const Matrix5& p, AuthorityScaleEstimate& e) {
  for (int i = 0; i < 5; ++i) e.x[static_cast<std::size_t>(i)] = m(i);
  const Matrix5 sym = 0.5 * (p + p.transpose());
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) e.p[static_cast<std::size_t>(5 * i + j)] = sym(i, j);
  }
}

void check(const PairMeasurement& z) {
  if (!std::isfinite(z.theta_rad) || !std::isfinite(z.theta_dot_rad_s) || !(z.sigma_theta_rad > 0.0) ||
      !(z.sigma_theta_dot_rad_s > 0.0) || !std::isfinite(z.sigma_theta_rad) || !std::isfinite(z.sigma_theta_dot_rad_s)) {
    throw InvalidArgument("authority-scale filter: the measurement must be finite with sigmas > 0");
  }
}

bool positive_finite(double x) { return x > 0.0 && std::isfinite(x); }

}  // namespace

double AuthorityScaleEstimate::satellite_scale_sigma() const { return std::sqrt(std::max(0.0, p[18])); }
double AuthorityScaleEstimate::reference_scale_sigma() const { return std::sqrt(std::max(0.0, p[24])); }

AuthorityScaleEstimate initial_authority_scale(const PairMeasurement& z, const AuthorityScalePriors& priors) {
  check(z);
  if (!positive_finite(priors.scale_sigma) || !(priors.free_accel_sigma_rad_s2 >= 0.0) ||
      !std::isfinite(priors.free_accel_sigma_rad_s2)) {
    throw InvalidArgument("authority-scale filter: the scale prior must be finite and > 0, the free-acceleration "
                          "prior finite and >= 0");
  }
  AuthorityScaleEstimate e;
  e.x = {z.theta_rad, z.theta_dot_rad_s, 0.0, 1.0, 1.0};
  e.p.fill(0.0);
  e.p[0] = z.sigma_theta_rad * z.sigma_theta_rad;
  e.p[6] = z.sigma_theta_dot_rad_s * z.sigma_theta_dot_rad_s;
  e.p[12] = priors.free_accel_sigma_rad_s2 * priors.free_accel_sigma_rad_s2;
  e.p[18] = e.p[24] = priors.scale_sigma * priors.scale_sigma;
  return e;
}

AuthorityScaleEstimate filter_authority_scale(const AuthorityScaleEstimate& e, const AuthorityScaleProcess& m,
                                              const PairMeasurement& z) {
  check(z);
  const bool finite = std::isfinite(m.interval_s) && std::isfinite(m.satellite_theta_rad) &&
                      std::isfinite(m.satellite_theta_dot_rad_s) && std::isfinite(m.reference_theta_rad) &&
                      std::isfinite(m.reference_theta_dot_rad_s) && std::isfinite(m.drift_theta_rad) &&
                      std::isfinite(m.drift_theta_dot_rad_s);
  if (!finite || !(m.interval_s >= 0.0) || !(m.accel_sigma_rad_s2 >= 0.0) || !(m.fluctuation_sigma >= 0.0) ||
      !(m.scale_walk_sigma_per_day >= 0.0) || !(m.free_accel_walk_rad_s2_per_day >= 0.0)) {
    throw InvalidArgument("authority-scale filter: the process model needs T >= 0, finite effects and non-negative "
                          "sigmas");
  }
  const double t = m.interval_s;
  Matrix5 f = Matrix5::Identity();
  f(0, 1) = t;
  f(0, 2) = 0.5 * t * t;
  f(1, 2) = t;
  f(0, 3) = m.satellite_theta_rad;
  f(1, 3) = m.satellite_theta_dot_rad_s;
  f(0, 4) = -m.reference_theta_rad;
  f(1, 4) = -m.reference_theta_dot_rad_s;
  const Vector5 mean = Eigen::Map<const Vector5>(e.x.data());
  Vector5 pred = f * mean;
  pred(0) += m.drift_theta_rad;
  pred(1) += m.drift_theta_dot_rad_s;

  Matrix5 q = Matrix5::Zero();
  const double q2 = m.accel_sigma_rad_s2 * m.accel_sigma_rad_s2;
  q(0, 0) = q2 * t * t * t * t / 4.0;
  q(0, 1) = q(1, 0) = q2 * t * t * t / 2.0;
  q(1, 1) = q2 * t * t;
  const double days = t / 86400.0;
  const double wd = m.free_accel_walk_rad_s2_per_day * m.free_accel_walk_rad_s2_per_day * days;
  q(2, 2) = wd;
  q(3, 3) = q(4, 4) = m.scale_walk_sigma_per_day * m.scale_walk_sigma_per_day * days;
  const double c0 = mean(3) * m.satellite_theta_rad - mean(4) * m.reference_theta_rad;
  const double c1 = mean(3) * m.satellite_theta_dot_rad_s - mean(4) * m.reference_theta_dot_rad_s;
  const double u2 = m.fluctuation_sigma * m.fluctuation_sigma;
  q(0, 0) += u2 * c0 * c0;
  q(0, 1) += u2 * c0 * c1;
  q(1, 0) += u2 * c0 * c1;
  q(1, 1) += u2 * c1 * c1;
  const Matrix5 p = f * covariance(e) * f.transpose() + q;

  // Update with (theta, theta_dot): H = [I2 0].
  Eigen::Vector2d nu(z.theta_rad - pred(0), z.theta_dot_rad_s - pred(1));
  nu(0) -= astro::constants::kTwoPi * std::round(nu(0) / astro::constants::kTwoPi);
  Eigen::Matrix<double, 2, 5> h = Eigen::Matrix<double, 2, 5>::Zero();
  h(0, 0) = 1.0;
  h(1, 1) = 1.0;
  Eigen::Matrix2d r = Eigen::Matrix2d::Zero();
  r(0, 0) = z.sigma_theta_rad * z.sigma_theta_rad;
  r(1, 1) = z.sigma_theta_dot_rad_s * z.sigma_theta_dot_rad_s;
  const Eigen::Matrix2d s = h * p * h.transpose() + r;
  const Eigen::Matrix<double, 5, 2> k = p * h.transpose() * s.inverse();
  const Matrix5 ikh = Matrix5::Identity() - k * h;
  // Joseph form: stays symmetric positive semi-definite with innovations of very different sizes.
  const Matrix5 post = ikh * p * ikh.transpose() + k * r * k.transpose();
  AuthorityScaleEstimate out = e;
  store(pred + k * nu, post, out);
  return out;
}

AuthorityScaleEstimate rescale(const AuthorityScaleEstimate& e, double satellite_inverse_bc_delta_m2_kg,
                               double reference_inverse_bc_delta_m2_kg) {
  if (!positive_finite(satellite_inverse_bc_delta_m2_kg) || !positive_finite(reference_inverse_bc_delta_m2_kg)) {
    throw InvalidArgument("authority-scale filter: the new model's 1/BC_H - 1/BC_L must be finite and > 0");
  }
  Vector5 g = Vector5::Ones();
  if (e.satellite_inverse_bc_delta_m2_kg > 0.0) g(3) = e.satellite_inverse_bc_delta_m2_kg / satellite_inverse_bc_delta_m2_kg;
  if (e.reference_inverse_bc_delta_m2_kg > 0.0) g(4) = e.reference_inverse_bc_delta_m2_kg / reference_inverse_bc_delta_m2_kg;
  const Vector5 mean = Eigen::Map<const Vector5>(e.x.data()).cwiseProduct(g);
  const Matrix5 p = g.asDiagonal() * covariance(e) * g.asDiagonal();
  AuthorityScaleEstimate out = e;
  store(mean, p, out);
  out.satellite_inverse_bc_delta_m2_kg = satellite_inverse_bc_delta_m2_kg;
  out.reference_inverse_bc_delta_m2_kg = reference_inverse_bc_delta_m2_kg;
  return out;
}

}  // namespace dragfleet::estimator
