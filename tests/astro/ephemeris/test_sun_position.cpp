// The Sun's position (astro/ephemeris/sun_position.hpp) against published values.
//
// References:
// - Vallado, Fundamentals of Astrodynamics and Applications, 4th ed. (2013), Example 5-1 "Finding the Sun position
//   vector", p. 280: on 2006 April 2, 00:00 UT1 (JD 2453827.5), Algorithm 29 gives
//   r_sun = 0.9771945 I + 0.1924424 J + 0.0834308 K AU in the mean equator and equinox of date (MOD). (The
//   printed result is quoted to seven decimals by, e.g., SatelliteToolbox.jl's test of sun_position_mod, which
//   checks it to 2e-6 AU.)
// - USNO / Astronomical Almanac, "Earth's Seasons": March equinox 2024 March 20 03:06 UT, June solstice 2024
//   June 20 20:51 UT. At the equinox the Sun's apparent declination is 0; at the solstice it equals the obliquity
//   (23.4362 deg in 2024: 23.439291 - 0.0130042 T).
#include <cmath>

#include <gtest/gtest.h>

#include "astro/core/constants.hpp"
#include "astro/ephemeris/sun_position.hpp"
#include "astro/frames/earth_orientation.hpp"

namespace dragfleet::astro {
namespace {

constexpr double kDeg = constants::kDegToRad;

double declination_deg(const Vec3& r) { return std::asin(r.z() / r.norm()) / kDeg; }

TEST(SunPosition, ValladoExample5_1) {
  // UT1 taken as UTC (Epoch::jd_ut1): the example's 0.3 s of UT1 - UTC moves the Sun by 4e-6 deg.
  const Vec3 r_au = sun_position_mod_m(Epoch::from_utc(2006, 4, 2)) / kAstronomicalUnitM;
  // Measured: 0.9771946, 0.1924435, 0.0834312 - within 1.1e-6 AU (0.23 arcsec) of the printed digits, which carry
  // the example's rounded intermediate values (its T_UT1 = 0.0624914 and angles to 7 digits).
  EXPECT_NEAR(r_au.x(), 0.9771945, 2e-6);
  EXPECT_NEAR(r_au.y(), 0.1924424, 2e-6);
  EXPECT_NEAR(r_au.z(), 0.0834308, 2e-6);
}

TEST(SunPosition, DeclinationAtTheEquinoxAndSolsticeOf2024) {
  // The Almanac's 0.01 deg: the low-precision formulae against the published instants (given to the minute; the
  // Sun's declination changes by 0.4 arcsec per minute at the equinox, nothing at the solstice).
  EXPECT_NEAR(declination_deg(sun_position_mod_m(Epoch::from_utc(2024, 3, 20, 3, 6))), 0.0, 0.01);
  EXPECT_NEAR(declination_deg(sun_position_mod_m(Epoch::from_utc(2024, 6, 20, 20, 51))), 23.4362, 0.01);
}

TEST(SunPosition, GcrfIsModRotatedByThePrecessionSinceJ2000) {
  // From MOD of 2006.25 to GCRF: 6.25 years of general precession (50.29 arcsec/yr, ~0.0873 deg) plus the frame
  // bias (0.02 arcsec); the distance unchanged.
  const auto earth = EarthOrientation::standard();
  const Epoch t = Epoch::from_utc(2006, 4, 2);
  const Vec3 mod = sun_position_mod_m(t);
  const Vec3 gcrf = sun_position_gcrf_m(t, *earth);
  EXPECT_NEAR(gcrf.norm(), mod.norm(), 1e-6 * mod.norm());
  const double angle_deg = std::acos(mod.normalized().dot(gcrf.normalized())) / kDeg;
  EXPECT_GT(angle_deg, 0.02);  // the precession moves the equinox along the ecliptic: the angle depends on longitude
  EXPECT_LT(angle_deg, 0.0874);
  EXPECT_NEAR(gcrf.normalized().dot(earth->mod_to_gcrf(t).position(mod.normalized())), 1.0, 1e-15);
}

}  // namespace
}  // namespace dragfleet::astro
