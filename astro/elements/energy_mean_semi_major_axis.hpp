#pragma once
// Brouwer mean semi-major axis a'' from the energy integral: flat to O(J2^2 e^2) under J2 alone, where the
// first-order map of brouwer_lyddane.hpp leaves a twice-per-orbit O(J2^2) ripple (35.5 m peak to peak at 400 km,
// i = 97 deg, tests/astro/elements/test_energy_mean_semi_major_axis.cpp).
//
// Why it works. Brouwer's theory (D. Brouwer, "Solution of the problem of artificial satellite theory without
// drag", Astron. J. 64, 378-397, 1959) removes the short-period terms by a canonical (von Zeipel) transformation,
// which leaves the value of the Hamiltonian unchanged: the energy of the osculating state equals the mean
// Hamiltonian evaluated at the mean elements,
//   E = v^2/2 - mu/r + mu J2 Re^2 P2(z/r) / r^3                                  (exact under J2: conserved)
//     = -mu/(2 a'') + (mu/a'') gamma2'' eta''^-3 (1/2 - 3/2 cos^2 i'') + F2*(a'', e'', i'', w'') + O(J2^3),
// with gamma2'' = (J2/2)(Re/a'')^2, eta'' = sqrt(1 - e''^2), P2(u) = (3u^2 - 1)/2. The first-order term is
// Brouwer's secular F1* = (mu^4 k2 / L''^6)(-1/2 + 3/2 theta''^2) eta''^-3 (k2 = J2 Re^2/2, L''^2 = mu a'', sign
// of the Hamiltonian -F). Solving this for a'' with e'', i'' from the first-order map (their O(J2^2) error enters
// a'' multiplied by J2) gives a'' to within F2*: a constant (the second-order secular term; this a'' is
// 9 m below the daily mean of the fixed point of brouwer_lyddane.hpp at 400 km, i = 97 deg, measured) and
// long-period terms in cos 2w'' of order e''^2 (sub-millimetre for e < 0.01 at LEO). Short-period terms enter
// only at O(J2^3), through the O(J2^2) short-period error of e'' and i'': the energy itself is evaluated exactly at
// the osculating state.
//
// Consistency with the first-order map: expanding the identity to first order in J2 gives
//   a - a'' = a gamma2 [(3 cos^2 i - 1)((a/r)^3 - eta^-3) + 3 sin^2 i (a/r)^3 cos(2w + 2f)],
// Schaub & Junkins Eq. F.7 (checked numerically: the two agree to O(J2^2), scaling with J2^2).
//
// Higher zonal harmonics. J3..JL leave short-period terms of their own in a (J3: 64 m peak to peak at 400 km,
// i = 97 deg), removed the same way: their exact potential mu J_n Re^n P_n(z/r) / r^(n+1) joins the energy, and
// their orbit average joins the mean Hamiltonian. Averaged over the argument of latitude of a circular orbit, the
// addition theorem of Legendre polynomials (pole at angle i from the orbit normal, the satellite at 90 deg from
// it) gives <P_n(sin(latitude))> = P_n(0) P_n(cos i), so each adds (mu/a'') J_n (Re/a'')^n P_n(0) P_n(cos i''):
// nothing for odd n, and for n = 2 the term above (P2(0) = -1/2) without its eta^-3. The eccentricity terms of
// these averages are dropped: long-period errors of order e J_n (Re/a)^n a (a few centimetres for J3 at e = 1e-3).
//
// Frame: z must be the axis of the zonal field (the same assumption as brouwer_lyddane.hpp). The tesseral
// harmonics of a real field still leave their short-period terms, and drag changes the energy (a'' is then the
// instantaneous mean value).
#include <array>
#include <span>

#include "astro/core/constants.hpp"
#include "astro/elements/orbit_state.hpp"

namespace dragfleet::astro {

/// Highest zonal degree the zonal form takes.
inline constexpr int kMaxZonalDegree = 20;

/// EGM96's unnormalised zonal coefficients J2..J8 (astro/core/constants.hpp), with Re = kEarthRadiusEgm96.
inline constexpr std::array<double, 7> kEgm96ZonalJ2ToJ8 = {constants::kJ2, constants::kJ3, constants::kJ4,
                                                             constants::kJ5, constants::kJ6, constants::kJ7,
                                                             constants::kJ8};

/// a'' [m] of an ECI state under point mass + J2 (see the header comment). Throws InvalidArgument for a
/// non-finite state, r = 0, an unbound orbit (E >= 0), bad J2 / Re, or the critical inclination band of
/// brouwer_lyddane.hpp (through the first-order map that supplies e'' and i''); NumericalError if the Newton
/// solve for a'' does not converge.
double energy_mean_semi_major_axis(const CartesianState& state, double j2 = constants::kJ2,
                                   double re_m = constants::kEarthRadius);

/// Same under the zonal field j_2_to_l[k] = J_(k+2): J2..JL with 2 <= L <= kMaxZonalDegree (InvalidArgument for
/// an empty, too long or non-finite list).
double energy_mean_semi_major_axis(const CartesianState& state, std::span<const double> j_2_to_l, double re_m);

}  // namespace dragfleet::astro
