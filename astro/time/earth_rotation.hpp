#pragma once
// Earth rotation angles as functions of UT1. The frame chain (astro/frames/earth_orientation) takes UT1 - UTC
// from the Earth orientation parameters; the epoch-only overloads take UT1 = UTC.
#include "astro/time/epoch.hpp"

namespace dragfleet::astro {

/// Days of UT1 since J2000.0 UT1 (JD_UT1 - 2451545.0), from the epoch and UT1 - UTC [s]. Computed from the
/// epoch's integer TAI seconds so that the value keeps ~1e-11 day (1 us) resolution: through a Julian date
/// held in one double it would lose 4e-5 s, 2 cm of Earth rotation at LEO radius.
double ut1_days_since_j2000(const Epoch& epoch, double ut1_minus_utc_s);

/// Greenwich mean sidereal time, IAU-82 (Aoki et al. 1982; Vallado Eq. 3-45) [rad] in [0, 2pi), at
/// `du` days of UT1 since J2000.0.
double gmst_iau82(double ut1_days);
/// Earth rotation angle (IERS Conventions 2010 Eq. 5.15) [rad] in [0, 2pi), at `du` days of UT1 since J2000.0.
double earth_rotation_angle(double ut1_days);

/// The same with UT1 = UTC.
double gmst_iau82(const Epoch& epoch);
double earth_rotation_angle(const Epoch& epoch);

}  // namespace dragfleet::astro
