#include "controller/contact_predictor.hpp"

#include <algorithm>
#include <cmath>

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/frames.hpp"

namespace dragfleet::controller {

namespace {

constexpr int kBrentBits = 26;  // Brent's limit for double: ~1.5e-8 of the bracket
constexpr std::uintmax_t kMaxIterations = 200;

/// elevation - mask of one station along one trajectory, at seconds since the first sample.
struct ElevationMargin {
  const SampledTrajectory& trajectory;
  const GroundStation& station;
  const astro::EarthOrientation& earth;
  astro::Epoch t0;
  double operator()(double x) const {
    const astro::Epoch t = t0 + x;
    const astro::CartesianState s = interpolate_state(trajectory, t);
    return elevation_rad(station, astro::eci_to_ecef_position(s.r_eci_m, t, earth)) - station.min_elevation_rad;
  }
};

double root(const ElevationMargin& g, double a, double b, double tolerance_s) {
  std::uintmax_t iterations = kMaxIterations;
  const auto [lo, hi] = boost::math::tools::toms748_solve(
      g, a, b, [tolerance_s](double l, double h) { return std::abs(h - l) <= tolerance_s; }, iterations);
  return 0.5 * (lo + hi);
}

/// The largest margin on [a, b] and where.
std::pair<double, double> maximum(const ElevationMargin& g, double a, double b) {
  std::uintmax_t iterations = kMaxIterations;
  const auto [x, fx] =
      boost::math::tools::brent_find_minima([&](double t) { return -g(t); }, a, b, kBrentBits, iterations);
  return {x, -fx};
}

}  // namespace

void GroundStation::validate() const {
  const double half_pi = 0.5 * astro::constants::kPi;
  if (name.empty()) throw InvalidArgument("ground station: empty name");
  if (!(std::abs(latitude_rad) <= half_pi) || !std::isfinite(longitude_rad) || !std::isfinite(altitude_m) ||
      std::abs(altitude_m) > 1e5) {
    throw InvalidArgument("ground station '" + name + "': latitude, longitude or altitude out of range");
  }
  if (!(min_elevation_rad >= -0.1 && min_elevation_rad < half_pi)) {
    throw InvalidArgument("ground station '" + name + "': min_elevation_rad = " + std::to_string(min_elevation_rad) +
                          " must be in [-0.1, pi/2)");
  }
}

double elevation_rad(const GroundStation& station, const astro::Vec3& r_itrf_m) {
  const astro::Vec3 site = astro::geodetic_to_ecef({station.latitude_rad, station.longitude_rad, station.altitude_m});
  const double cl = std::cos(station.latitude_rad);
  const astro::Vec3 up(cl * std::cos(station.longitude_rad), cl * std::sin(station.longitude_rad),
                       std::sin(station.latitude_rad));
  const astro::Vec3 los = r_itrf_m - site;
  return std::asin(std::clamp(up.dot(los) / los.norm(), -1.0, 1.0));
}

std::vector<Contact> predict_contacts(const SampledTrajectory& trajectory, const std::vector<GroundStation>& stations,
                                      const astro::EarthOrientation& earth, const ContactOptions& options) {
  const auto& s = trajectory.states;
  if (s.size() < 2) throw InvalidArgument("contacts: '" + trajectory.id + "' has fewer than two samples");
  if (!(options.time_tolerance_s > 0.0)) throw InvalidArgument("contacts: time_tolerance_s must be > 0");
  const astro::Epoch t0 = s.front().epoch;
  std::vector<double> x(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) x[k] = s[k].epoch - t0;
  std::vector<Contact> out;
  for (const auto& station : stations) {
    station.validate();
    const ElevationMargin g{trajectory, station, earth, t0};
    std::vector<double> m(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) {
      m[k] = elevation_rad(station, astro::eci_to_ecef_position(s[k].r_eci_m, s[k].epoch, earth)) -
             station.min_elevation_rad;
    }
    // Crossings of the mask in time order: +1 rise, -1 set.
    std::vector<std::pair<double, int>> events;
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
      if ((m[k] > 0.0) != (m[k + 1] > 0.0)) {
        events.emplace_back(root(g, x[k], x[k + 1], options.time_tolerance_s), m[k + 1] > 0.0 ? 1 : -1);
      } else if (m[k] <= 0.0 && k > 0 && m[k] >= m[k - 1] && m[k] >= m[k + 1]) {
        // Every sample below the mask around a local maximum: a pass may fit between them.
        const auto [xm, gm] = maximum(g, x[k - 1], x[k + 1]);
        if (gm > 0.0) {
          events.emplace_back(root(g, x[k - 1], xm, options.time_tolerance_s), 1);
          events.emplace_back(root(g, xm, x[k + 1], options.time_tolerance_s), -1);
        }
      }
    }
    std::sort(events.begin(), events.end());
    std::optional<double> rise;
    bool clipped = false;
    if (m.front() > 0.0) rise = 0.0, clipped = true;
    auto close = [&](double set, bool set_clipped) {
      Contact c;
      c.station = station.name;
      c.satellite = trajectory.id;
      c.rise = t0 + *rise;
      c.set = t0 + set;
      c.rise_clipped = clipped;
      c.set_clipped = set_clipped;
      const auto [xm, gm] = maximum(g, *rise, set);
      c.culmination = t0 + xm;
      c.max_elevation_rad = gm + station.min_elevation_rad;
      out.push_back(c);
      rise.reset();
      clipped = false;
    };
    for (const auto& [t, kind] : events) {
      if (kind > 0) {
        rise = t;
      } else if (rise) {
        close(t, false);
      }
    }
    if (rise) close(x.back(), true);
  }
  std::sort(out.begin(), out.end(), [](const Contact& a, const Contact& b) { return a.rise < b.rise; });
  return out;
}

}  // namespace dragfleet::controller
