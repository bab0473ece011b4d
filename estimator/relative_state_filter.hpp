#pragma once
// Cycle-to-cycle filter of one pair's mean relative along-track state (theta, theta_dot) against its reference.
//
// Why: a single OD state with the default noise (10 m, 1 cm/s per axis, 1 sigma) gives theta to ~1e-4 deg but
// theta_dot only to 3 sigma_v / a ~ 0.02 deg/day (an along-track velocity error dv shifts the mean motion by
// 3 dv / a), which is days of control authority at 500 km; every daily replan of a time-optimal schedule then reacts
// to that noise and the arrival slips. theta itself, seen one cycle later, pins the rate down through the model of
// the commands the controller flew (Planet Eq. 6), so a two-state Kalman filter with that model (our design, the
// standard discrete filter with a constant-acceleration process model) recovers theta_dot to a fraction of the
// single-OD noise.
//
// Model over an interval T (the controller's own prediction of the commands it flew, Eq. 6):
//   x_pred = x + T theta_dot e_theta + delta,   delta = the commanded effect (theta and theta_dot change beyond free
//   drift), P_pred = F P F^T + Q,   F = [[1, T], [0, 1]],
//   Q = u^2 delta delta^T (relative authority uncertainty u, fully correlated) + q_a^2 [[T^4/4, T^3/2], [T^3/2, T^2]]
//   (white relative acceleration of 1 sigma q_a: unmodelled differential decay, density fluctuations).
// Measurement: z = (theta, theta_dot) of the OD fit, R = diag(sigma_theta^2, sigma_theta_dot^2); the theta innovation
// is taken modulo 2 pi (nearest turn).
#include "estimator/od_noise_model.hpp"

namespace dragfleet::estimator {

struct PairEstimate {
  double theta_rad = 0.0;
  double theta_dot_rad_s = 0.0;
  double p_tt = 0.0;  //!< covariance [rad^2]
  double p_tv = 0.0;  //!< [rad^2/s]
  double p_vv = 0.0;  //!< [rad^2/s^2]
};

struct PairProcessModel {
  double interval_s = 0.0;             //!< T >= 0
  double commanded_theta_rad = 0.0;    //!< delta theta of the commands over T (beyond free drift)
  double commanded_theta_dot_rad_s = 0.0;
  double authority_uncertainty = 0.3;  //!< u: 1-sigma relative error of the modelled authority
  double accel_sigma_rad_s2 = 0.0;     //!< q_a
};

struct PairMeasurement {
  double theta_rad = 0.0;
  double theta_dot_rad_s = 0.0;
  double sigma_theta_rad = 0.0;        //!< > 0
  double sigma_theta_dot_rad_s = 0.0;  //!< > 0
};

/// The first estimate of a pair: the measurement with its own covariance.
PairEstimate initial_estimate(const PairMeasurement& z);

/// Prediction over the interval, then the update with z. InvalidArgument for negative T, non-positive sigmas or
/// non-finite values.
PairEstimate filter_pair(const PairEstimate& previous, const PairProcessModel& model, const PairMeasurement& z);

/// Measurement sigmas of a pair from the per-axis OD noise of both satellites (1 sigma, position [m], velocity
/// [m/s]) at semi-major axis a [m]: sigma_theta = sqrt(2) hypot(sigma_r, 2 sigma_v / n) / a, the mean angle one
/// state implies (mean_angle_sigma_m: its along-track position and radial velocity errors), and
/// sigma_theta_dot = sqrt(2) 1.5 n sigma_a / a with sigma_a = hypot(2 sigma_r, 2 sigma_v / n), the semi-major axis
/// one state implies (vis-viva on a circular orbit: its radial position and along-track velocity errors), i.e.
/// sqrt(2) hypot(3 n sigma_r, 3 sigma_v) / a.
PairMeasurement measurement_from_od_noise(double theta_rad, double theta_dot_rad_s, double sigma_position_m,
                                          double sigma_velocity_m_s, double a_m);

/// Measurement sigmas of a pair whose two satellites have their own OD noise (a GPS satellite against a TLE
/// reference, ...): sigma_theta^2 = (sigma_m,i^2 + sigma_m,ref^2) / a^2 with sigma_m each model's mean-angle sigma
/// (mean_angle_sigma_m: the along-track sigma, and for an uncorrelated fix its radial velocity's 2 sigma_v / n);
/// sigma_theta_dot_i = 1.5 n sigma_a / a per satellite (the mean motion error, Kepler's third law) with sigma_a its
/// model's own (a TLE) or else semi_major_axis_sigma_m's from the radial and velocity sigmas, combined in
/// quadrature. Two equal models without sigma_a and with equal radial and along-track sigmas give exactly the
/// per-axis form above.
PairMeasurement measurement_from_od_noise(double theta_rad, double theta_dot_rad_s, const OdNoiseModel& satellite,
                                          const OdNoiseModel& reference, double a_m);

/// The measurement with the relative-state fit's own sigmas added in quadrature (SatelliteRelativeState::
/// theta_sigma_rad, theta_dot_sigma_rad_s: the line's intercept and slope from its residuals). The fit propagates one
/// OD state, so its residuals are the pair's short-period motion, not noise, and the line leaves some of it in the
/// mean angle: with GPS OD at 510 km (flock2p) the intercept's sigma is 1-3e-5 rad, 3-7 x the OD's 4.2e-6, and the
/// authority-scale filter's mean normalised innovation squared over 50 days was 28 with the OD term alone against
/// 0.98 with both (2 expected; docs/validation/phasing.md). InvalidArgument for a negative or non-finite sigma.
PairMeasurement with_fit_sigmas(const PairMeasurement& z, double fit_theta_sigma_rad, double fit_theta_dot_sigma_rad_s);

}  // namespace dragfleet::estimator
