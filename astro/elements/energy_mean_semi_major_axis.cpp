#include "astro/elements/energy_mean_semi_major_axis.hpp"

#include <cmath>
#include <sstream>

#include "astro/core/errors.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/elements/keplerian_conversion.hpp"

namespace dragfleet::astro {
namespace {

constexpr int kMaxNewtonIterations = 20;
constexpr double kNewtonTolerance = 1e-14;  // relative step in a'' at which the solve stops [-]

std::string describe(const CartesianState& s) {
  std::ostringstream msg;
  msg.precision(17);
  msg << "r_eci_m = (" << s.r_eci_m.x() << ", " << s.r_eci_m.y() << ", " << s.r_eci_m.z() << "), v_eci_m_s = ("
      << s.v_eci_m_s.x() << ", " << s.v_eci_m_s.y() << ", " << s.v_eci_m_s.z() << "), mu = " << s.mu_m3_s2;
  return msg.str();
}

}  // namespace

double energy_mean_semi_major_axis(const CartesianState& state, double j2, double re_m) {
  const double mu = state.mu_m3_s2;
  const double r = state.r_eci_m.norm();
  if (!state.r_eci_m.allFinite() || !state.v_eci_m_s.allFinite() || !(r > 0.0) || !(mu > 0.0) ||
      !std::isfinite(mu)) {
    throw InvalidArgument("energy_mean_semi_major_axis: need a finite state with r > 0 and mu > 0: " +
                          describe(state));
  }
  if (!std::isfinite(j2) || !(re_m > 0.0) || !std::isfinite(re_m)) {
    throw InvalidArgument("energy_mean_semi_major_axis: need finite J2 and Re > 0");
  }
  // Energy under point mass + J2, E = v^2/2 - R with R = mu/r [1 - J2 (Re/r)^2 P2(z/r)] (zonal_gravity.hpp).
  const double sin_lat = state.r_eci_m.z() / r;
  const double p2 = 0.5 * (3.0 * sin_lat * sin_lat - 1.0);
  const double energy = 0.5 * state.v_eci_m_s.squaredNorm() - mu / r + mu * j2 * re_m * re_m * p2 / (r * r * r);
  if (!(energy < 0.0)) {
    throw InvalidArgument("energy_mean_semi_major_axis: the orbit is not bound (energy >= 0): " + describe(state));
  }
  // e'', i'' to O(J2^2) from the first-order map (S&J Eq. F.2); they enter a'' only through the J2 term.
  const MeanKeplerian first = osculating_to_mean_first_order(cartesian_to_keplerian(state), j2, re_m);
  const double c = std::cos(first.i_rad);
  const double eta2 = (1.0 - first.e) * (1.0 + first.e);
  const double eta3 = eta2 * std::sqrt(eta2);
  // E = -mu/(2a) + mu k / a^3 with k = J2 Re^2 (1 - 3 cos^2 i'') / (4 eta''^3) [m^2] (header comment), solved by
  // Newton from the Keplerian value a = -mu/(2E); the J2 term is ~1e-3 of the first, so two or three steps do.
  const double k = j2 * re_m * re_m * (1.0 - 3.0 * c * c) / (4.0 * eta3);
  double a = -mu / (2.0 * energy);
  for (int it = 0; it < kMaxNewtonIterations; ++it) {
    const double a2 = a * a;
    const double f = -mu / (2.0 * a) + mu * k / (a2 * a) - energy;
    const double df = mu / (2.0 * a2) - 3.0 * mu * k / (a2 * a2);
    const double step = f / df;
    a -= step;
    if (std::abs(step) <= kNewtonTolerance * a) return a;
  }
  throw NumericalError("energy_mean_semi_major_axis: Newton solve for a'' did not converge for " + describe(state));
}

}  // namespace dragfleet::astro
