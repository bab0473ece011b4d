#pragma once
// The control authority as the closed loop sees it: a five-state Kalman filter of one pair,
// (theta, theta_dot, d, s_sat, s_ref) - the relative state, the pair's free relative acceleration d beyond the
// modelled drift, and the ratios of the true authority to the modelled one of the satellite and of the reference.
//
// Why: the authority model (Eq. 2-5 with the current ballistic-coefficient estimates) can be wrong by tens of
// percent for months - a density model bias, or BC estimates that cannot separate BC_L from BC_H while a satellite
// flies one duty (a family run with a 42 % shortfall kept its BC_H estimate within 10 % of the prior for 300 days,
// docs/HISTORY.md, session 20). The relative motion itself measures it: over a cycle the pair's angle moves by its
// free motion plus s_sat times what the satellite's commands should give and less s_ref times the reference's, and
// with kilometre-level OD theta is still known to a few hundredths of a degree (mean_angle_sigma_m) while the
// commanded effects are degrees. The pair filter (relative_state_filter.hpp) treats the authority error as white
// from cycle to cycle (Q = u^2 delta delta^T); here the persistent part is a state, as a model bias is. One scale
// per pair would not do: two satellites flying the same duty cancel in the model (delta = 0) while a 10 %
// difference of their BCs still moves them apart.
//
// Model over an interval T (Planet's Eq. 6, theta_ddot = a u_sat - r u_ref + d, linear in the authorities):
//   theta'     = theta + T theta_dot + T^2/2 d + s_sat A - s_ref B + m_theta
//   theta_dot' = theta_dot + T d + s_sat A' - s_ref B' + m_theta_dot
//   d, s_sat, s_ref: random walks
// A, A' the satellite's commands' effect over T at the model's authority, B, B' the reference's, m the modelled
// low-drag drift (not scaled). Linear in the state with A, B known: the exact Kalman filter. Q adds the white
// relative acceleration q_a and the authority's fluctuation from one interval to the next about its scales,
// u^2 c c^T with c = (s_sat A - s_ref B, s_sat A' - s_ref B') (a density that swings 30 % over the solar
// rotation's 26 days is noise about the mean the campaign will fly on, not a bias to track). Measurement z =
// (theta, theta_dot) of the OD fit, R = diag(sigma_theta^2, sigma_theta_dot^2), the theta innovation modulo 2 pi.
//
// The scales are relative to the model's ballistic parameters when they were estimated; when those move (a new BC
// estimate), rescale() carries them to the new model. The density is not among them: the truth and the model see
// the same space weather, so a storm that triples the modelled authority for a week triples the true one too.
#include <array>

#include "estimator/relative_state_filter.hpp"

namespace dragfleet::estimator {

struct AuthorityScaleEstimate {
  /// (theta [rad], theta_dot [rad/s], d [rad/s^2], s_sat [-], s_ref [-])
  std::array<double, 5> x{0.0, 0.0, 0.0, 1.0, 1.0};
  std::array<double, 25> p{};  //!< covariance, row-major
  /// The model's authorities [rad/s^2] at the estimate's epoch, the satellite's and the reference's: what the next
  /// interval's commands are modelled with.
  double satellite_authority_rad_s2 = 0.0;
  double reference_authority_rad_s2 = 0.0;
  /// The model's ballistic parameters the scales refer to, 1/BC_H - 1/BC_L [m^2/kg] of the satellite and of the
  /// reference (Eq. 5: the authority is linear in it; the density moves truth and model alike and is not one).
  double satellite_inverse_bc_delta_m2_kg = 0.0;
  double reference_inverse_bc_delta_m2_kg = 0.0;
  [[nodiscard]] double satellite_scale() const { return x[3]; }
  [[nodiscard]] double satellite_scale_sigma() const;
  [[nodiscard]] double reference_scale() const { return x[4]; }
  [[nodiscard]] double reference_scale_sigma() const;
};

struct AuthorityScalePriors {
  double scale_sigma = 0.3;          //!< 1-sigma of s_sat and s_ref before anything is seen (> 0)
  double free_accel_sigma_rad_s2 = 0.0;  //!< 1-sigma of d (>= 0)
};

struct AuthorityScaleProcess {
  double interval_s = 0.0;                  //!< T >= 0
  double satellite_theta_rad = 0.0;         //!< A: the satellite's commands' effect on theta at the model's authority
  double satellite_theta_dot_rad_s = 0.0;   //!< A'
  double reference_theta_rad = 0.0;         //!< B: the reference's (entering with a minus sign)
  double reference_theta_dot_rad_s = 0.0;   //!< B'
  double drift_theta_rad = 0.0;             //!< m: the modelled low-drag drift over T (not scaled)
  double drift_theta_dot_rad_s = 0.0;
  double accel_sigma_rad_s2 = 0.0;          //!< q_a
  double fluctuation_sigma = 0.3;           //!< u
  double scale_walk_sigma_per_day = 0.002;  //!< 1-sigma change of each scale over one day
  double free_accel_walk_rad_s2_per_day = 0.0;  //!< ... of d
};

/// The first estimate: the measurement, both scales 1, d 0, with the priors. The model's authorities and
/// ballistic parameters are the caller's to set (AuthorityScaleEstimate).
AuthorityScaleEstimate initial_authority_scale(const PairMeasurement& z, const AuthorityScalePriors& priors);

/// Prediction over the interval, then the update with z. InvalidArgument for a negative T, non-finite effects,
/// negative sigmas or a bad measurement.
AuthorityScaleEstimate filter_authority_scale(const AuthorityScaleEstimate& previous, const AuthorityScaleProcess& model,
                                              const PairMeasurement& z);

/// The estimate carried to a model whose ballistic parameters (1/BC_H - 1/BC_L) are now these (> 0): the physical
/// effects s delta are kept, s scales by delta_old / delta_new and the covariance likewise.
AuthorityScaleEstimate rescale(const AuthorityScaleEstimate& x, double satellite_inverse_bc_delta_m2_kg,
                               double reference_inverse_bc_delta_m2_kg);

}  // namespace dragfleet::estimator
