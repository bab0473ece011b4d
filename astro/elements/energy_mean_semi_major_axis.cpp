#include "astro/elements/energy_mean_semi_major_axis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "astro/core/errors.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/elements/keplerian_conversion.hpp"

namespace dragfleet::astro {
namespace {

constexpr int kMaxNewtonIterations = 20;
constexpr double kNewtonTolerance = 1e-14;  // relative step in a'' at which the solve stops [-]

using Coefficients = std::array<double, kMaxZonalDegree + 1>;  // index n: degree n (no heap: called per sample)

/// Legendre polynomials P_0..P_l at x by Bonnet's recurrence (n + 1) P_(n+1) = (2n + 1) x P_n - n P_(n-1).
Coefficients legendre(int l, double x) {
  Coefficients p{};
  p[0] = 1.0;
  p[1] = x;
  for (int n = 1; n < l; ++n) {
    const auto k = static_cast<std::size_t>(n);
    p[k + 1] = ((2.0 * n + 1.0) * x * p[k] - n * p[k - 1]) / (n + 1.0);
  }
  return p;
}

}  // namespace

double energy_mean_semi_major_axis(const CartesianState& state, double j2, double re_m) {
  return energy_mean_semi_major_axis(state, std::span<const double>(&j2, 1), re_m);
}

double energy_mean_semi_major_axis(const CartesianState& state, std::span<const double> j_2_to_l, double re_m) {
  // Vallado Alg. 9 first: it refuses (quoting the state) what has no elements - non-finite input, r = 0, mu <= 0,
  // rectilinear and unbound orbits.
  const Keplerian osc = cartesian_to_keplerian(state);
  const double mu = state.mu_m3_s2;
  const double r = state.r_eci_m.norm();
  const bool coefficients_ok = !j_2_to_l.empty() && j_2_to_l.size() <= static_cast<std::size_t>(kMaxZonalDegree - 1) &&
                               std::all_of(j_2_to_l.begin(), j_2_to_l.end(), [](double j) { return std::isfinite(j); });
  if (!coefficients_ok || !(re_m > 0.0) || !std::isfinite(re_m)) {
    throw InvalidArgument("energy_mean_semi_major_axis: need finite J2..JL (2 <= L <= " +
                          std::to_string(kMaxZonalDegree) + ") and Re > 0");
  }
  const int l_max = static_cast<int>(j_2_to_l.size()) + 1;
  // Energy E = v^2/2 - R with R = mu/r [1 - sum_n J_n (Re/r)^n P_n(z/r)] (zonal_gravity.hpp).
  const Coefficients p_lat = legendre(l_max, state.r_eci_m.z() / r);
  double zonal = 0.0;
  double ratio_n = (re_m / r) * (re_m / r);  // (Re/r)^n
  for (int n = 2; n <= l_max; ++n, ratio_n *= re_m / r) {
    zonal += j_2_to_l[static_cast<std::size_t>(n - 2)] * ratio_n * p_lat[static_cast<std::size_t>(n)];
  }
  const double energy = 0.5 * state.v_eci_m_s.squaredNorm() - mu / r * (1.0 - zonal);
  if (!(energy < 0.0)) {  // bound in the point-mass field (osc exists) but not with the zonal terms
    throw InvalidArgument("energy_mean_semi_major_axis: the orbit is not bound under the zonal field (E = " +
                          std::to_string(energy) + " m^2/s^2, osculating a = " + std::to_string(osc.a_m) + " m)");
  }
  // e'', i'' to O(J2^2) from the first-order map (S&J Eq. F.2); they enter a'' only through the zonal terms.
  const double j2 = j_2_to_l[0];
  const MeanKeplerian first = osculating_to_mean_first_order(osc, j2, re_m);
  const double eta2 = (1.0 - first.e) * (1.0 + first.e);
  const double eta3 = eta2 * std::sqrt(eta2);
  // Mean Hamiltonian E = -mu/(2a) + sum_n mu k_n / a^(n+1) with k_n = J_n Re^n P_n(0) P_n(cos i'') [m^n], and the
  // J2 term divided by eta''^3 (header comment: k_2 = J2 Re^2 (1 - 3 cos^2 i'') / (4 eta''^3)). Solved by Newton
  // from the Keplerian value a = -mu/(2E); the zonal terms are ~1e-3 of the first, so two or three steps do.
  // Scaled by Re^n: k_n / Re^n, so that the loop below forms (Re/a)^n without overflow-prone powers of Re.
  const Coefficients p_zero = legendre(l_max, 0.0);
  const Coefficients p_inc = legendre(l_max, std::cos(first.i_rad));
  Coefficients k{};
  for (int n = 2; n <= l_max; n += 2) {  // odd n: P_n(0) = 0
    const auto u = static_cast<std::size_t>(n);
    k[u] = j_2_to_l[u - 2] * p_zero[u] * p_inc[u];
  }
  k[2] /= eta3;
  double a = -mu / (2.0 * energy);
  for (int it = 0; it < kMaxNewtonIterations; ++it) {
    double f = -mu / (2.0 * a) - energy;
    double df = mu / (2.0 * a * a);
    const double q2 = (re_m / a) * (re_m / a);
    double q = q2;  // (Re/a)^n
    for (int n = 2; n <= l_max; n += 2, q *= q2) {
      const double term = mu / a * k[static_cast<std::size_t>(n)] * q;  // mu k_n / a^(n+1)
      f += term;
      df -= (n + 1.0) * term / a;
    }
    const double step = f / df;
    a -= step;
    if (std::abs(step) <= kNewtonTolerance * a) return a;
  }
  throw NumericalError("energy_mean_semi_major_axis: Newton solve for a'' did not converge (E = " +
                       std::to_string(energy) + " m^2/s^2, osculating a = " + std::to_string(osc.a_m) + " m)");
}

}  // namespace dragfleet::astro
