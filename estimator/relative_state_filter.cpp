#include "estimator/relative_state_filter.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::estimator {

namespace {

void check_measurement(const PairMeasurement& z) {
  if (!std::isfinite(z.theta_rad) || !std::isfinite(z.theta_dot_rad_s)) {
    throw InvalidArgument("relative-state filter: measurement theta/theta_dot must be finite");
  }
  if (!(z.sigma_theta_rad > 0.0) || !(z.sigma_theta_dot_rad_s > 0.0) || !std::isfinite(z.sigma_theta_rad) ||
      !std::isfinite(z.sigma_theta_dot_rad_s)) {
    throw InvalidArgument("relative-state filter: measurement sigmas must be finite and > 0 (got " +
                          std::to_string(z.sigma_theta_rad) + " rad, " + std::to_string(z.sigma_theta_dot_rad_s) +
                          " rad/s)");
  }
}

double nearest_turn(double x_rad) {
  return x_rad - astro::constants::kTwoPi * std::round(x_rad / astro::constants::kTwoPi);
}

}  // namespace

PairEstimate initial_estimate(const PairMeasurement& z) {
  check_measurement(z);
  return {z.theta_rad, z.theta_dot_rad_s, z.sigma_theta_rad * z.sigma_theta_rad, 0.0,
          z.sigma_theta_dot_rad_s * z.sigma_theta_dot_rad_s};
}

PairEstimate filter_pair(const PairEstimate& x, const PairProcessModel& m, const PairMeasurement& z) {
  check_measurement(z);
  if (!(m.interval_s >= 0.0) || !std::isfinite(m.interval_s) || !std::isfinite(m.commanded_theta_rad) ||
      !std::isfinite(m.commanded_theta_dot_rad_s) || !(m.authority_uncertainty >= 0.0) ||
      !(m.accel_sigma_rad_s2 >= 0.0)) {
    throw InvalidArgument("relative-state filter: the process model needs T >= 0, finite commanded effects and "
                          "non-negative uncertainties");
  }
  const double t = m.interval_s;
  // Prediction.
  const double th = x.theta_rad + t * x.theta_dot_rad_s + m.commanded_theta_rad;
  const double tv = x.theta_dot_rad_s + m.commanded_theta_dot_rad_s;
  double ptt = x.p_tt + 2.0 * t * x.p_tv + t * t * x.p_vv;
  double ptv = x.p_tv + t * x.p_vv;
  double pvv = x.p_vv;
  const double u2 = m.authority_uncertainty * m.authority_uncertainty;
  ptt += u2 * m.commanded_theta_rad * m.commanded_theta_rad;
  ptv += u2 * m.commanded_theta_rad * m.commanded_theta_dot_rad_s;
  pvv += u2 * m.commanded_theta_dot_rad_s * m.commanded_theta_dot_rad_s;
  const double q2 = m.accel_sigma_rad_s2 * m.accel_sigma_rad_s2;
  ptt += q2 * t * t * t * t / 4.0;
  ptv += q2 * t * t * t / 2.0;
  pvv += q2 * t * t;
  // Update with the two measurements one after the other (R is diagonal, so this equals the joint update) - a
  // scalar division each, no 2x2 inverse: with near-perfect OD (R ~ 1e-20) and the rank-one commanded-effect term
  // dominating P, det(P + R) cancels catastrophically and the joint gain is garbage (seen as a 2 pi jump of a
  // pair's estimate in a noise-free sin-105 run).
  PairEstimate out{th, tv, ptt, ptv, pvv};
  auto update = [&out](bool angle, double residual, double r) {
    const double p_self = angle ? out.p_tt : out.p_vv;
    const double p_cross = out.p_tv;
    const double s = p_self + r;
    const double k_t = (angle ? out.p_tt : out.p_tv) / s;
    const double k_v = (angle ? out.p_tv : out.p_vv) / s;
    out.theta_rad += k_t * residual;
    out.theta_dot_rad_s += k_v * residual;
    // P+ = P - k (P h)^T, h the measured component.
    const double ph_t = angle ? out.p_tt : p_cross;
    const double ph_v = angle ? p_cross : out.p_vv;
    out.p_tt -= k_t * ph_t;
    out.p_tv -= k_t * ph_v;
    out.p_vv -= k_v * ph_v;
  };
  update(true, nearest_turn(z.theta_rad - out.theta_rad), z.sigma_theta_rad * z.sigma_theta_rad);
  update(false, z.theta_dot_rad_s - out.theta_dot_rad_s, z.sigma_theta_dot_rad_s * z.sigma_theta_dot_rad_s);
  return out;
}

PairMeasurement measurement_from_od_noise(double theta_rad, double theta_dot_rad_s, double sigma_position_m,
                                          double sigma_velocity_m_s, double a_m) {
  if (!(a_m > 0.0) || !(sigma_position_m >= 0.0) || !(sigma_velocity_m_s >= 0.0)) {
    throw InvalidArgument("relative-state filter: OD sigmas must be >= 0 and a > 0");
  }
  // Floors: 1 mm and 1 um/s keep R positive for noise-free OD.
  const double sr = std::max(sigma_position_m, 1e-3);
  const double sv = std::max(sigma_velocity_m_s, 1e-6);
  // The rate is the mean motion's, theta_dot = -1.5 n da / a (Kepler's third law), and one state's a carries both
  // its radial position and its along-track velocity error (vis-viva, circular: da = 2 dr + 2 dv / n).
  const double n = std::sqrt(astro::constants::kMuEarth / (a_m * a_m * a_m));
  // The mean angle (mean_angle_sigma_m): the along-track position error and the radial velocity's offset of the
  // orbit's centre, 2 sigma_v / n (Clohessy-Wiltshire: y(t) = (2 v_r / n)(cos n t - 1) about -2 v_r / n).
  return {theta_rad, theta_dot_rad_s, std::sqrt(2.0) * std::hypot(sr, 2.0 * sv / n) / a_m,
          std::sqrt(2.0) * std::hypot(3.0 * n * sr, 3.0 * sv) / a_m};
}

PairMeasurement measurement_from_od_noise(double theta_rad, double theta_dot_rad_s, const OdNoiseModel& satellite,
                                          const OdNoiseModel& reference, double a_m) {
  if (satellite == reference && satellite.semi_major_axis_m == 0.0 && satellite.radial_m == satellite.along_track_m) {
    return measurement_from_od_noise(theta_rad, theta_dot_rad_s, satellite.along_track_m, satellite.velocity_m_s, a_m);
  }
  if (!(a_m > 0.0)) throw InvalidArgument("relative-state filter: a must be > 0");
  satellite.validate();
  reference.validate();
  const double n = std::sqrt(astro::constants::kMuEarth / (a_m * a_m * a_m));
  auto rate_sigma = [&](const OdNoiseModel& m) {
    return 1.5 * n * std::max(semi_major_axis_sigma_m(m, a_m), 1e-3) / a_m;
  };
  const double sigma_theta = std::hypot(mean_angle_sigma_m(satellite, a_m), mean_angle_sigma_m(reference, a_m)) / a_m;
  return {theta_rad, theta_dot_rad_s, sigma_theta, std::hypot(rate_sigma(satellite), rate_sigma(reference))};
}

PairMeasurement with_fit_sigmas(const PairMeasurement& z, double fit_theta_sigma_rad,
                                double fit_theta_dot_sigma_rad_s) {
  if (!(fit_theta_sigma_rad >= 0.0) || !(fit_theta_dot_sigma_rad_s >= 0.0) || !std::isfinite(fit_theta_sigma_rad) ||
      !std::isfinite(fit_theta_dot_sigma_rad_s)) {
    throw InvalidArgument("relative-state filter: the fit's sigmas must be finite and >= 0 (got " +
                          std::to_string(fit_theta_sigma_rad) + " rad, " + std::to_string(fit_theta_dot_sigma_rad_s) +
                          " rad/s)");
  }
  PairMeasurement out = z;
  out.sigma_theta_rad = std::hypot(z.sigma_theta_rad, fit_theta_sigma_rad);
  out.sigma_theta_dot_rad_s = std::hypot(z.sigma_theta_dot_rad_s, fit_theta_dot_sigma_rad_s);
  return out;
}

}  // namespace dragfleet::estimator
