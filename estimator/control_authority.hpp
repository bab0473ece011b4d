#pragma once
// Time-varying control authority of Planet-style differential drag (Foster et al. Eq. 2-5): over each step k of
// the planning horizon, the mean dynamic pressure q_ref,k = 1/2 mean(rho v_rel^2) met by the reference along its
// decaying orbit (Eq. 2), and each satellite's relative angular acceleration in high drag against a low-drag
// reference
//     theta_ddot_k = 3 q_ref,k / a_ref (1/BC_H - 1/BC_L)   (Eq. 5; positive: the high-drag satellite moves ahead).
//
// The reference orbit over the horizon: Brouwer mean elements with the J2 secular drift of Omega, omega and
// lambda (astro/relative/j2_secular_rates.hpp, Traub Eq. 37), and a mean semi-major axis decaying in low drag;
// each step samples one orbit through mean -> osculating -> Cartesian, so the density sees the perigee/apogee motion
// and the space-weather forecast of the Atmosphere's SpaceWeather at each step's epoch.
#include <string>
#include <vector>

#include "astro/atmosphere/atmosphere.hpp"
#include "astro/elements/orbit_state.hpp"

namespace dragfleet::estimator {

struct SatelliteBallistics {
  std::string id;
  double bc_low_kg_m2 = 0.0;   //!< BC_L = m / (C_D A) in low drag
  double bc_high_kg_m2 = 0.0;  //!< BC_H in high drag (BC_H < BC_L)
};

struct ControlAuthorityOptions {
  double step_s = 86400.0;     //!< [s] Delta t of Planet Eq. 6 (one day at ~500 km)
  int steps = 200;             //!< horizon length in steps
  int samples_per_orbit = 36;  //!< density samples along one orbit per step
  /// [m] The reference's re-entry altitude: its modelled mean a (minus the equatorial radius) decays no further
  /// below it; the steps from there on sample the orbit at the last mean a above it (ControlAuthorityProfile::
  /// reentry_step). The controller sets its lifetime model's re-entry altitude.
  double floor_altitude_m = 200e3;
  void validate() const;
};

struct ControlAuthorityProfile {
  astro::Epoch epoch;                         //!< start of step 0
  /// The reference's mean elements at `epoch` the profile started from: a later cycle samples step 0 again with
  /// the space weather as then observed (PhasingController::hindcast_q_ref_pa).
  astro::MeanKeplerian reference_mean;
  double step_s = 0.0;
  double reference_mean_a_m = 0.0;            //!< a_ref of Eq. 5 (at epoch)
  std::vector<double> q_ref_pa;               //!< [Pa] Eq. 2 per step
  std::vector<double> reference_a_m;          //!< [m] mean a of the reference at the start of each step
  std::vector<std::string> ids;               //!< satellites, in input order
  /// [rad/s^2] theta_ddot_k of each satellite (rows follow `ids`), Eq. 5 with that satellite's BC_L, BC_H.
  std::vector<std::vector<double>> theta_ddot_rad_s2;
  /// The first step whose start the modelled reference would reach below options.floor_altitude_m (its decay is
  /// held from there on); -1 when it stays above it over the whole horizon.
  int reentry_step = -1;
};

/// Throws InvalidArgument for BC_H >= BC_L, non-positive BCs, or invalid options. A reference that re-enters within
/// the horizon is not an error: see floor_altitude_m.
ControlAuthorityProfile compute_control_authority(const astro::MeanKeplerian& reference_mean,
                                                  double reference_bc_low_kg_m2, const astro::Atmosphere& atmosphere,
                                                  const std::vector<SatelliteBallistics>& satellites,
                                                  const ControlAuthorityOptions& options = {});

}  // namespace dragfleet::estimator
