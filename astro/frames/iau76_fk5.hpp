#pragma once
// The IAU-76/FK5 reduction (IERS Conventions 1996; Vallado 4th ed. Sec. 3.7.3): IAU 1976 precession, IAU 1980
// nutation (106 terms, data/iers/conventions1996_tab5.1_iau1980_nutation.txt) with the IERS celestial pole
// offsets dPsi, dEps, and the equation of the equinoxes. It defines the frames of date MOD and TOD (as CCSDS
// and Vallado use them) and TEME, and is the alternative theory for GCRF <-> ITRF (EarthOrientation).
#include "astro/core/vector_types.hpp"

namespace dragfleet::astro {

/// r_GCRF = P r_MOD: ROT3(zeta) ROT2(-theta) ROT3(z) with the IAU 1976 angles (Vallado Eq. 3-88, 3-89),
/// t in Julian centuries of TT since J2000.0.
Mat3 precession_iau76(double t_tt_centuries);

/// The IAU 1980 nutation at t, with corrections dPsi, dEps added [rad] (zero when the EOP source has none).
struct NutationIau1980 {
  double dpsi_rad = 0.0;            //!< nutation in longitude, corrections included
  double deps_rad = 0.0;            //!< nutation in obliquity, corrections included
  double mean_obliquity_rad = 0.0;  //!< epsilon-bar (Vallado Eq. 3-81)
  double omega_rad = 0.0;           //!< mean longitude of the Moon's ascending node (for the equation of equinoxes)
  double dpsi_uncorrected_rad = 0.0;  //!< without dPsi (TEME uses the uncorrected value, Vallado Sec. 3.7.4)
  double deps_uncorrected_rad = 0.0;
};
NutationIau1980 nutation_iau1980(double t_tt_centuries, double dpsi_correction_rad, double deps_correction_rad);

/// r_MOD = N r_TOD: ROT1(-eps_bar) ROT3(dpsi) ROT1(eps_bar + deps) (Vallado Eq. 3-86).
Mat3 nutation_matrix(double mean_obliquity_rad, double dpsi_rad, double deps_rad);

/// Equation of the equinoxes [rad]: dpsi cos(eps_bar), plus the kinematic terms 0.00264" sin(Omega) +
/// 0.000063" sin(2 Omega) of the IAU 1994 resolution when `kinematic_terms` (IERS 1996 Eq. 5.14; used for GAST
/// from 1997-02-27; TEME is defined without them, Vallado Sec. 3.7.4).
double equation_of_equinoxes(const NutationIau1980& nutation, bool kinematic_terms);

}  // namespace dragfleet::astro
