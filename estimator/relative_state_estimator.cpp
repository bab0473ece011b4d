#include "estimator/relative_state_estimator.hpp"

#include <cmath>
#include <set>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/core/parallel_for.hpp"
#include "astro/elements/energy_mean_semi_major_axis.hpp"
#include "astro/frames/earth_orientation.hpp"
#include "estimator/linear_fit.hpp"
#include "estimator/relative_angle.hpp"

namespace dragfleet::estimator {

void RelativeStateOptions::validate() const {
  if (!(fit_span_s > 0.0) || !std::isfinite(fit_span_s)) throw InvalidArgument("fit_span_s must be > 0");
  if (!(sample_step_s > 0.0) || !(sample_step_s <= fit_span_s / 3.0)) {
    throw InvalidArgument("sample_step_s must be > 0 and give at least 3 samples over the fit span");
  }
}

RelativeStateEstimate estimate_relative_state(const std::vector<SatelliteOd>& fleet, const astro::Epoch& cycle_epoch,
                                              const TrajectorySource& trajectories,
                                              const RelativeStateOptions& options) {
  options.validate();
  if (fleet.empty()) throw InvalidArgument("estimate_relative_state: empty fleet");
  std::set<std::string> ids;
  for (const auto& sat : fleet) {
    if (!ids.insert(sat.id).second) throw InvalidArgument("estimate_relative_state: duplicate satellite '" + sat.id + "'");
    if (sat.state.epoch > cycle_epoch) {
      throw InvalidArgument("estimate_relative_state: OD of '" + sat.id + "' at " + sat.state.epoch.to_iso8601_utc() +
                            " is after the cycle epoch " + cycle_epoch.to_iso8601_utc());
    }
  }
  if (options.reference_id && !ids.count(*options.reference_id)) {
    throw InvalidArgument("estimate_relative_state: reference '" + *options.reference_id + "' is not in the fleet");
  }

  std::vector<astro::Epoch> epochs;
  const int n_samples = static_cast<int>(std::floor(options.fit_span_s / options.sample_step_s)) + 1;
  for (int k = 0; k < n_samples; ++k) epochs.push_back(cycle_epoch + k * options.sample_step_s);

  std::vector<TrajectorySource::Request> requests;
  for (const auto& sat : fleet) requests.push_back({sat.id, sat.state});
  const std::vector<std::vector<astro::CartesianState>> tracks = trajectories.propagate_many(requests, epochs);
  if (tracks.size() != fleet.size()) {
    throw Error("trajectory source returned " + std::to_string(tracks.size()) + " tracks for " +
                std::to_string(fleet.size()) + " satellites");
  }
  // GCRF -> CIRS at each sample epoch, with the Earth orientation the gravity models were built with.
  const std::shared_ptr<const astro::EarthOrientation> earth = astro::EarthOrientation::standard();
  std::vector<astro::Mat3> to_cirs;
  to_cirs.reserve(epochs.size());
  for (const auto& e : epochs) to_cirs.push_back(earth->dcm_cirs_gcrf(e));
  std::vector<double> mean_radius;
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    if (tracks[i].size() != epochs.size()) {
      throw Error("trajectory source returned " + std::to_string(tracks[i].size()) + " states for '" + fleet[i].id +
                  "', expected " + std::to_string(epochs.size()));
    }
    double sum = 0.0;
    for (const auto& s : tracks[i]) sum += s.r_eci_m.norm();
    mean_radius.push_back(sum / static_cast<double>(epochs.size()));
  }

  std::size_t ref = 0;
  if (options.reference_id) {
    for (std::size_t i = 0; i < fleet.size(); ++i) {
      if (fleet[i].id == *options.reference_id) ref = i;
    }
  } else {
    for (std::size_t i = 1; i < fleet.size(); ++i) {
      if (mean_radius[i] < mean_radius[ref]) ref = i;
    }
  }

  RelativeStateEstimate out;
  out.epoch = cycle_epoch;
  out.reference_id = fleet[ref].id;
  out.reference_mean_radius_m = mean_radius[ref];
  std::vector<double> t(epochs.size());
  for (std::size_t k = 0; k < epochs.size(); ++k) t[k] = epochs[k] - cycle_epoch;
  // Each satellite's mean a and relative state from its own track (and the reference's) on two threads; the
  // results are kept per index, so the estimate does not depend on the interleaving.
  out.satellites.resize(fleet.size());
  astro::parallel_for(fleet.size(), [&](std::size_t i) {
    SatelliteRelativeState& s = out.satellites[i];
    // Brouwer mean a of every sample from the energy integral under the Earth's zonal field J2..J8 (removes the
    // zonal short-period terms, ~10 km from J2 and ~60 m from J3: flat to 2 mm over a day of J2..J8 at 400 km,
    // where the first-order map leaves 97 m), then a line over the span (averages what the tesseral harmonics
    // leave; a plain average of osculating a over a non-integer number of orbits would alias the 10 km
    // short-period term into tens of metres).
    // The zonal theory is written about the Earth's pole: each state is first turned into CIRS (z = the CIP; in
    // GCRF the pole is ~0.1 deg off z, which would leave a once-per-orbit ~30 m term in mean a).
    std::vector<double> a_mean(epochs.size());
    for (std::size_t k = 0; k < epochs.size(); ++k) {
      astro::CartesianState in_cirs = tracks[i][k];
      in_cirs.r_eci_m = to_cirs[k] * tracks[i][k].r_eci_m;
      in_cirs.v_eci_m_s = to_cirs[k] * tracks[i][k].v_eci_m_s;
      a_mean[k] = astro::energy_mean_semi_major_axis(in_cirs, astro::kEgm96ZonalJ2ToJ8,
                                                     astro::constants::kEarthRadiusEgm96);
    }
    const LineFit a_fit = fit_line(t, a_mean, 0.0);
    s.mean_a_m = a_fit.intercept;
    s.mean_a_rate_m_s = a_fit.slope;
    s.id = fleet[i].id;
    s.od_epoch = fleet[i].state.epoch;
    s.od_source = fleet[i].source;
    s.mean_radius_m = mean_radius[i];
    s.samples = static_cast<int>(epochs.size());
    if (i != ref) {
      std::vector<double> theta(epochs.size());
      for (std::size_t k = 0; k < epochs.size(); ++k) {
        theta[k] = relative_angle(tracks[ref][k].r_eci_m, tracks[ref][k].v_eci_m_s, tracks[i][k].r_eci_m);
      }
      const LineFit fit = fit_line(t, unwrap_angles(theta), 0.0);
      s.theta_rad = wrap_to_two_pi(fit.intercept);
      s.theta_dot_rad_s = fit.slope;
      s.theta_sigma_rad = fit.intercept_sigma;
      s.theta_dot_sigma_rad_s = fit.slope_sigma;
      s.residual_rms_rad = fit.residual_rms;
    }
  });
  return out;
}

}  // namespace dragfleet::estimator
