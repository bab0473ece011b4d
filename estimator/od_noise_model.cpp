#include "estimator/od_noise_model.hpp"

#include <cmath>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::estimator {

const char* to_string(OdSource source) {
  switch (source) {
    case OdSource::kGps: return "gps";
    case OdSource::kOemCovariance: return "oem_covariance";
    case OdSource::kOem: return "oem";
    case OdSource::kTle: return "tle";
  }
  return "gps";
}

std::optional<OdSource> od_source_from_string(std::string_view name) {
  for (OdSource s : {OdSource::kGps, OdSource::kOemCovariance, OdSource::kOem, OdSource::kTle}) {
    if (name == to_string(s)) return s;
  }
  return std::nullopt;
}

void OdNoiseModel::validate() const {
  auto ok = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!(radial_m > 0.0 && along_track_m > 0.0 && cross_track_m > 0.0) || !ok(radial_m) || !ok(along_track_m) ||
      !ok(cross_track_m) || !ok(velocity_m_s) || !ok(semi_major_axis_m)) {
    throw InvalidArgument("OD noise model: position sigmas must be finite and > 0, velocity and semi-major-axis "
                          "sigmas finite and >= 0");
  }
}

OdNoiseModel default_od_noise(OdSource source, const OdNoiseModel& gps) {
  switch (source) {
    case OdSource::kGps:
    case OdSource::kOem:
    case OdSource::kOemCovariance:
      return gps;
    case OdSource::kTle:
      return {200.0, 1000.0, 200.0, 1.0, 30.0};
  }
  return gps;
}

double semi_major_axis_sigma_m(const OdNoiseModel& noise, double a_m) {
  if (noise.semi_major_axis_m > 0.0) return noise.semi_major_axis_m;
  const double mu = astro::constants::kMuEarth;
  const double v = std::sqrt(mu / a_m);
  return std::hypot(2.0 * noise.radial_m, 2.0 * v * a_m * a_m * noise.velocity_m_s / mu);
}

double mean_angle_sigma_m(const OdNoiseModel& noise, double a_m) {
  if (noise.semi_major_axis_m > 0.0) return noise.along_track_m;
  const double n = std::sqrt(astro::constants::kMuEarth / (a_m * a_m * a_m));
  return std::hypot(noise.along_track_m, 2.0 * noise.velocity_m_s / n);
}

}  // namespace dragfleet::estimator
