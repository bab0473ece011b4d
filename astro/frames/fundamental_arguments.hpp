#pragma once
// Fundamental arguments of the IAU 2000/2006 nutation theory (IERS Conventions 2010, Eq. 5.43 luni-solar,
// Eq. 5.44 planetary; data/iers/conventions2010_nutation-arguments.txt), the 14 angles that every row of the
// series of Tables 5.2a/b/d multiplies.
#include <array>

namespace dragfleet::astro {

/// l, l', F, D, Omega, L_Me, L_Ve, L_E, L_Ma, L_J, L_Sa, L_U, L_Ne, p_A [rad], in the column order of the tables.
using FundamentalArguments = std::array<double, 14>;

/// At t Julian centuries of TT since J2000.0 (TDB ~ TT: the difference, < 2 ms, moves the angles by < 1e-12 rad).
FundamentalArguments fundamental_arguments_iers2010(double t_tt_centuries);

/// The luni-solar arguments l, l', F, D, Omega of the IAU 1980 nutation (IERS Conventions 1996 Eq. 5.10 /
/// Vallado 4th ed. Eq. 3-82) [rad], for the IAU-76/FK5 reduction.
std::array<double, 5> fundamental_arguments_iau1980(double t_tt_centuries);

}  // namespace dragfleet::astro
