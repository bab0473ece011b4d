#pragma once
// Mean relative along-track state of every satellite of a fleet (Foster et al. Sec. "Relative State Estimator"):
// each satellite is propagated from its latest OD state over the fit span, theta_osc (Eq. 1) is sampled relative
// to the reference, unwrapped, and a least-squares line gives the mean theta and theta_dot at the cycle epoch
// (Fig. 4a).
#include <optional>
#include <string>
#include <vector>

#include "astro/elements/orbit_state.hpp"
#include "estimator/od_noise_model.hpp"
#include "estimator/trajectory_source.hpp"

namespace dragfleet::estimator {

struct SatelliteOd {
  std::string id;
  astro::CartesianState state;  //!< latest accepted OD state (ECI)
  OdSource source = OdSource::kGps;  //!< where it came from: its noise model (estimator/od_noise_model.hpp)
};

struct RelativeStateOptions {
  double fit_span_s = 86400.0;  //!< [s] Planet: one day is enough for 400-600 km SSO orbits
  double sample_step_s = 60.0;  //!< [s] spacing of theta_osc samples
  /// Reference satellite; empty = the satellite in the lowest orbit (smallest mean radius over the fit span).
  std::optional<std::string> reference_id;
  void validate() const;
};

struct SatelliteRelativeState {
  std::string id;
  double theta_rad = 0.0;            //!< mean theta at the cycle epoch, in [0, 2pi)
  double theta_dot_rad_s = 0.0;      //!< mean theta_dot
  double theta_sigma_rad = 0.0;      //!< 1-sigma of the fitted theta
  double theta_dot_sigma_rad_s = 0.0;
  double residual_rms_rad = 0.0;     //!< RMS of theta_osc about the fitted line (short-period motion + noise)
  double mean_radius_m = 0.0;        //!< average |r| over the fit span (~ mean semi-major axis for e << 1)
  /// Averaged mean semi-major axis at the cycle epoch: a line fitted to the Brouwer mean a of the samples over the
  /// fit span, each from the energy integral under EGM96's zonal field J2..J8
  /// (astro/elements/energy_mean_semi_major_axis.hpp: no zonal short-period term left). The line averages what the
  /// tesseral harmonics of the fit's field leave in a single state's mean a.
  double mean_a_m = 0.0;
  double mean_a_rate_m_s = 0.0;      //!< the fitted slope (decay in the fit's force model)
  astro::Epoch od_epoch;             //!< epoch of the OD state used
  OdSource od_source = OdSource::kGps;  //!< ... and its source
  int samples = 0;
};

struct RelativeStateEstimate {
  astro::Epoch epoch;        //!< the cycle epoch: theta, theta_dot are given here
  std::string reference_id;
  double reference_mean_radius_m = 0.0;     //!< a_ref of Planet Eq. 5
  std::vector<SatelliteRelativeState> satellites;  //!< all satellites, the reference included (theta = 0)
};

/// Throws InvalidArgument for an empty fleet, duplicate ids, an unknown reference, or OD after the cycle epoch.
RelativeStateEstimate estimate_relative_state(const std::vector<SatelliteOd>& fleet, const astro::Epoch& cycle_epoch,
                                              const TrajectorySource& trajectories,
                                              const RelativeStateOptions& options = {});

}  // namespace dragfleet::estimator
