#include "services/ingest/state_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "astro/core/constants.hpp"

namespace dragfleet::ingest {

namespace {
std::string km(double m) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f km", m / 1000.0);
  return buf;
}
std::string km_s(double m_s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f km/s", m_s / 1000.0);
  return buf;
}
}  // namespace

std::optional<std::string> implausible_state(const astro::Vec3& r, const astro::Vec3& v, const StateLimits& limits) {
  if (!r.allFinite()) return std::string("position is not finite");
  if (!v.allFinite()) return std::string("velocity is not finite");
  const double radius = r.norm();
  const double altitude = radius - astro::constants::kEarthRadius;
  if (altitude < limits.min_altitude_m) {
    return "position is " + km(radius) + " from the Earth's centre, " + km(altitude) +
           " above the equatorial radius: below the minimum altitude " + km(limits.min_altitude_m) +
           " (sub-surface, re-entered, or not in km)";
  }
  if (radius > limits.max_radius_m) {
    return "position is " + km(radius) + " from the Earth's centre, beyond " + km(limits.max_radius_m) +
           ": not an Earth orbit (positions in metres where km are expected?)";
  }
  const double mu = astro::constants::kMuEarth;
  const double speed = v.norm();
  const double escape = std::sqrt(2.0 * mu / radius);
  if (speed >= escape) {
    return "speed " + km_s(speed) + " is at or above the escape speed " + km_s(escape) +
           " at this radius: not a bound orbit (velocity in m/s where km/s are expected?)";
  }
  // Perigee of the osculating ellipse: r_p = p / (1 + e), p = h^2 / mu, e^2 = 1 + 2 E h^2 / mu^2 (E < 0 here).
  const double h2 = r.cross(v).squaredNorm();
  const double energy = 0.5 * speed * speed - mu / radius;
  const double e = std::sqrt(std::max(0.0, 1.0 + 2.0 * energy * h2 / (mu * mu)));
  const double perigee = (h2 / mu) / (1.0 + e);
  const double perigee_altitude = perigee - astro::constants::kEarthRadius;
  if (perigee_altitude < limits.min_altitude_m) {
    return "speed " + km_s(speed) + " at " + km(altitude) + " altitude gives an orbit whose perigee is " +
           km(perigee_altitude) + " above the equatorial radius, below the minimum altitude " +
           km(limits.min_altitude_m) + ": not an orbiting satellite (velocity zero, too small or in the wrong unit?)";
  }
  return std::nullopt;
}

std::optional<std::string> implausible_epoch(const astro::Epoch& epoch, const astro::Epoch& now,
                                             const StateLimits& limits) {
  const double ahead_s = epoch - now;
  if (ahead_s > limits.max_future_s) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "epoch is %.0f s after the server's clock, beyond the limit of %.0f s", ahead_s,
                  limits.max_future_s);
    return epoch.to_iso8601_utc(3) + ": " + buf;
  }
  return std::nullopt;
}

}  // namespace dragfleet::ingest
