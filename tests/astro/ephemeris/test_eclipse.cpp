// The conical Earth shadow (astro/ephemeris/eclipse.hpp) against closed forms.
//
// References:
// - Montenbruck & Gill, Satellite Orbits (2000), Sec. 3.4.2: the conical model; its boundaries are c = a + b
//   (penumbra entry) and c = b - a (umbra entry).
// - Closed form of a circular orbit of radius r with beta angle 0 (the Sun in the orbit plane): the shadow is
//   entered at the angle b + a from the anti-Sun direction and the umbra at b - a, b = asin(R_E / r),
//   a = asin(R_sun / d); the cylindrical model's half-angle asin(R_E / r) is their mean, and the eclipse lasts
//   T (b +- a) / pi. The Sun's parallax is the only difference to the exact geometry: at the boundary the direction
//   to the Sun seen from the satellite is turned by asin(r sin(phi) / d) ~ R_E / d = 4.26e-5 rad from the
//   geocentric one, which widens both boundaries by that angle (0.04 s of a low orbit).
#include <cmath>

#include <gtest/gtest.h>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/ephemeris/eclipse.hpp"
#include "astro/ephemeris/sun_position.hpp"

namespace dragfleet::astro {
namespace {

constexpr double kPi = constants::kPi;
const Vec3 kSun(kAstronomicalUnitM, 0.0, 0.0);

Vec3 on_circle(double r, double u) { return {r * std::cos(u), r * std::sin(u), 0.0}; }

/// The angle u in [lo, hi] at which margin(on_circle(r, u)) changes sign (bisection to 1e-13 rad).
template <typename Margin>
double boundary(double r, double lo, double hi, Margin margin) {
  const bool lo_sign = margin(conical_shadow(on_circle(r, lo), kSun)) > 0.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((margin(conical_shadow(on_circle(r, mid), kSun)) > 0.0) == lo_sign ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Eclipse, SunlitPenumbraUmbra) {
  const double r = constants::kWgs84A + 500e3;
  EXPECT_EQ(conical_shadow(on_circle(r, 0.0), kSun).illumination, Illumination::kSunlit);
  EXPECT_EQ(conical_shadow(on_circle(r, 0.5 * kPi), kSun).illumination, Illumination::kSunlit);
  const Shadow behind = conical_shadow(on_circle(r, kPi), kSun);
  EXPECT_EQ(behind.illumination, Illumination::kUmbra);
  EXPECT_EQ(behind.sunlit_fraction, 0.0);
  EXPECT_TRUE(behind.in_eclipse());
  // Across the penumbra the visible fraction falls monotonically from 1 to 0.
  const double b = std::asin(constants::kWgs84A / r), a = std::asin(kSunRadiusM / kAstronomicalUnitM);
  double previous = 1.0;
  for (int k = 1; k < 20; ++k) {
    const double from_antisun = b + a - 2.0 * a * k / 20.0;
    const Shadow s = conical_shadow(on_circle(r, kPi - from_antisun), kSun);
    EXPECT_EQ(s.illumination, Illumination::kPenumbra) << k;
    EXPECT_LT(s.sunlit_fraction, previous) << k;
    previous = s.sunlit_fraction;
  }
  EXPECT_THROW(conical_shadow(Vec3(1e6, 0.0, 0.0), kSun), InvalidArgument);
}

TEST(Eclipse, BetaZeroCircularOrbitMatchesTheClosedForm) {
  for (const double alt_m : {300e3, 500e3, 800e3}) {
    const double r = constants::kWgs84A + alt_m;
    const double period_s = 2.0 * kPi * std::sqrt(r * r * r / constants::kMuEarth);
    const double b = std::asin(constants::kWgs84A / r), a = std::asin(kSunRadiusM / kAstronomicalUnitM);
    // Entry (u < pi) and exit (u > pi) of the penumbra and of the umbra.
    const auto pen = [](const Shadow& s) { return s.penumbra_margin_rad; };
    const auto umb = [](const Shadow& s) { return s.umbra_margin_rad; };
    const double pen_in = boundary(r, 0.5 * kPi, kPi, pen), pen_out = boundary(r, kPi, 1.5 * kPi, pen);
    const double umb_in = boundary(r, 0.5 * kPi, kPi, umb), umb_out = boundary(r, kPi, 1.5 * kPi, umb);
    const double parallax = std::asin(constants::kWgs84A / kAstronomicalUnitM);
    EXPECT_NEAR(kPi - pen_in, b + a + parallax, 1e-8) << alt_m;
    EXPECT_NEAR(pen_out - kPi, b + a + parallax, 1e-8) << alt_m;
    EXPECT_NEAR(kPi - umb_in, b - a + parallax, 1e-8) << alt_m;
    EXPECT_NEAR(umb_out - kPi, b - a + parallax, 1e-8) << alt_m;
    // The cylindrical half-angle asin(R_E / r) is the mean of the two boundaries.
    EXPECT_NEAR(0.25 * ((pen_out - pen_in) + (umb_out - umb_in)), std::asin(constants::kWgs84A / r) + parallax, 1e-8);
    const double eclipse_s = (pen_out - pen_in) / (2.0 * kPi) * period_s;
    EXPECT_NEAR(eclipse_s, period_s * (b + a) / kPi, 0.1) << alt_m;
    // At 500 km: 35.8 min of shadow (penumbra + umbra) in a 94.6-min orbit.
    if (alt_m == 500e3) {
      EXPECT_NEAR(eclipse_s / 60.0, 35.8, 0.1);
      EXPECT_NEAR((umb_in - pen_in) / (2.0 * kPi) * period_s, 8.4, 0.1);  // 8.4 s of penumbra each side
    }
  }
}

}  // namespace
}  // namespace dragfleet::astro
