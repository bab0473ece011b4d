#pragma once
// The Sun's geocentric position by the Astronomical Almanac's low-precision formulae, as Vallado, Fundamentals of
// Astrodynamics and Applications (4th ed. 2013), Algorithm 29 "SUN" (Sec. 5.1.1, p. 279-280): mean longitude and
// mean anomaly linear in Julian centuries of UT1 (the algorithm takes T_TDB ~ T_UT1), ecliptic longitude with the
// two equation-of-centre terms, distance in AU, rotated from the ecliptic by the mean obliquity of date. Accuracy
// 0.01 deg in direction from 1950 to 2050 (the Almanac's statement), i.e. ~2.5e-4 AU across the line of sight; no
// aberration or light time (the position is the geometric one to that accuracy).
//
// The formulae give the mean equator and equinox of date (MOD, IAU 1976 precession); sun_position_gcrf_m rotates
// it to GCRF through EarthOrientation::mod_to_gcrf (precession and frame bias).
#include "astro/core/vector_types.hpp"
#include "astro/frames/earth_orientation.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::astro {

inline constexpr double kAstronomicalUnitM = 149597870700.0;  //!< [m] IAU 2012 Resolution B2 (exact)
inline constexpr double kSunRadiusM = 6.957e8;                 //!< [m] IAU 2015 Resolution B3 nominal solar radius

/// [m] Sun position relative to the Earth's centre, mean equator and equinox of date (MOD).
Vec3 sun_position_mod_m(const Epoch& epoch);
/// [m] The same in GCRF.
Vec3 sun_position_gcrf_m(const Epoch& epoch, const EarthOrientation& earth);

}  // namespace dragfleet::astro
