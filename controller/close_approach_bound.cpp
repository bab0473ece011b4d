#include "controller/close_approach_bound.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "astro/core/constants.hpp"
#include "astro/core/parallel_for.hpp"
#include "astro/elements/brouwer_lyddane.hpp"

namespace dragfleet::controller {

namespace {

using astro::constants::kMuEarth;
constexpr double kTwoPi = 2.0 * astro::constants::kPi;

// The margins of the header comment.
constexpr double kMaxEccentricity = 0.01;
constexpr double kMinPerigeeAltitudeM = 300e3;
constexpr double kMaxPlaneAngleRad = 0.02;
constexpr double kShortPeriodAngleRad = 3e-3;     // J2 short-period terms of u, doubled
constexpr double kMeanAErrorM = 200.0;            // per satellite
constexpr double kSecularDriftFraction = 0.01;    // J2 secular part of the drift of u
constexpr double kWindFactor = 1.2;               // |v_rel|^2 |v| / v^3
constexpr double kDensityFactor = 3.0;            // between the density samples, and the decay
constexpr double kDensityStepS = 3.0 * 3600.0;
constexpr int kOrbitPoints = 12;
constexpr double kRadiusMarginM = 10e3;           // below a (1 - e): the J2 short-period radius and the decay

struct Satellite {
  bool eligible = false;
  astro::Vec3 r_hat, h_hat;
  double a_m = 0.0, n_rad_s = 0.0, eps_rad = 0.0, r_low_m = 0.0, ndot_max_rad_s2 = 0.0;
};

Satellite prepare(const ApproachBoundSatellite& s, const astro::Epoch& t0, const astro::Atmosphere& atmosphere,
                  double span_s) {
  Satellite out;
  if (s.state.epoch != t0 || !(s.min_bc_kg_m2 > 0.0)) return out;
  const astro::Vec3 h = s.state.r_eci_m.cross(s.state.v_eci_m_s);
  const double r = s.state.r_eci_m.norm();
  if (!(r > 0.0) || !(h.norm() > 0.0)) return out;
  astro::MeanKeplerian mean;
  try {
    mean = astro::cartesian_to_mean_keplerian(s.state);
  } catch (const std::exception&) {
    return out;  // no mean elements (hyperbolic, singular): no bound
  }
  // The osculating eccentricity from the state (the J2 short-period part included).
  const astro::Vec3 e_vec = s.state.v_eci_m_s.cross(h) / kMuEarth - s.state.r_eci_m / r;
  const double e = std::max(mean.e, e_vec.norm());
  if (!(mean.a_m > 0.0) || !(e < kMaxEccentricity)) return out;
  out.a_m = mean.a_m;
  out.r_low_m = std::min(r, mean.a_m * (1.0 - e)) - kRadiusMarginM;
  if (!(out.r_low_m - astro::constants::kEarthRadius > kMinPerigeeAltitudeM)) return out;
  out.r_hat = s.state.r_eci_m / r;
  out.h_hat = h.normalized();
  out.n_rad_s = std::sqrt(kMuEarth / (mean.a_m * mean.a_m * mean.a_m));
  out.eps_rad = 2.0 * e + kShortPeriodAngleRad;
  // The largest density on the orbit over the span.
  const astro::Vec3 along = out.h_hat.cross(out.r_hat);
  double rho_max = 0.0;
  const int steps = static_cast<int>(std::ceil(span_s / kDensityStepS));
  for (int k = 0; k <= steps; ++k) {
    const astro::Epoch t = t0 + std::min(span_s, k * kDensityStepS);
    for (int m = 0; m < kOrbitPoints; ++m) {
      const double u = kTwoPi * m / kOrbitPoints;
      rho_max = std::max(rho_max, atmosphere.density(t, out.r_low_m * (std::cos(u) * out.r_hat + std::sin(u) * along)));
    }
  }
  if (!std::isfinite(rho_max)) return out;
  const double adot_max = kWindFactor * kDensityFactor * rho_max * std::sqrt(kMuEarth * mean.a_m) / s.min_bc_kg_m2;
  out.ndot_max_rad_s2 = 1.5 * out.n_rad_s / mean.a_m * adot_max;
  out.r_low_m -= adot_max * span_s;
  out.eligible = out.r_low_m > 0.0;
  return out;
}

/// Distance of [lo, hi] to the nearest multiple of 2 pi (0 when it holds one).
double distance_to_full_turns(double x0, double x1) {
  const double lo = std::min(x0, x1), hi = std::max(x0, x1);
  const double k = std::ceil(lo / kTwoPi);
  if (k * kTwoPi <= hi) return 0.0;
  return std::min(lo - (k - 1.0) * kTwoPi, k * kTwoPi - hi);
}

double pair_bound(const Satellite& a, const Satellite& b, const astro::Vec3& rb, double span_s) {
  if (!a.eligible || !b.eligible) return 0.0;
  const double gamma = std::acos(std::clamp(a.h_hat.dot(b.h_hat), -1.0, 1.0));
  if (!(gamma < kMaxPlaneAngleRad)) return 0.0;
  // The in-plane angle of satellite b's position seen in a's orbit plane, from a's position, counted along a's
  // motion.
  const double phi0 = std::atan2(a.h_hat.cross(a.r_hat).dot(rb), a.r_hat.dot(rb));
  const double dn = b.n_rad_s - a.n_rad_s;
  const double t = span_s;
  const double n_over_a = std::max(a.n_rad_s / a.a_m, b.n_rad_s / b.a_m);
  const double margin = 2.0 * (a.eps_rad + b.eps_rad) + 1.5 * n_over_a * 2.0 * kMeanAErrorM * t +
                        kSecularDriftFraction * std::abs(dn) * t +
                        0.5 * std::max(a.ndot_max_rad_s2, b.ndot_max_rad_s2) * t * t + gamma;
  const double phi = distance_to_full_turns(phi0, phi0 + dn * t) - margin;
  if (!(phi > 0.0)) return 0.0;
  return 2.0 * std::min(a.r_low_m, b.r_low_m) * std::sin(std::min(phi, astro::constants::kPi) / 2.0);
}

}  // namespace

std::vector<double> pair_distance_lower_bounds(const std::vector<ApproachBoundSatellite>& satellites,
                                               const astro::Atmosphere& atmosphere, const astro::Epoch& to) {
  const std::size_t n = satellites.size();
  std::vector<double> out(n * n, 0.0);
  if (n < 2) return out;
  const astro::Epoch t0 = satellites.front().state.epoch;
  const double span_s = to - t0;
  if (!(span_s >= 0.0)) return out;
  // Each satellite's orbit bound on two threads (its density samples are most of the cost), kept per index.
  std::vector<Satellite> prepared(n);
  astro::parallel_for(n, [&](std::size_t i) { prepared[i] = prepare(satellites[i], t0, atmosphere, span_s); });
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      out[i * n + j] = pair_bound(prepared[i], prepared[j], satellites[j].state.r_eci_m, span_s);
    }
  }
  return out;
}

}  // namespace dragfleet::controller
