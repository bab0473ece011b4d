#include "astro/ephemeris/eclipse.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/ephemeris/sun_position.hpp"

namespace dragfleet::astro {

Shadow conical_shadow(const Vec3& r_m, const Vec3& r_sun_m) {
  const double r = r_m.norm();
  if (!(r > constants::kWgs84A)) {
    throw InvalidArgument("shadow: position at " + std::to_string(r) + " m from the Earth's centre is inside it");
  }
  const Vec3 to_sun = r_sun_m - r_m;
  const double d = to_sun.norm();
  const double a = std::asin(kSunRadiusM / d);        // apparent radius of the Sun
  const double b = std::asin(constants::kWgs84A / r);  // ... of the Earth
  const double c = std::acos(std::clamp(-r_m.dot(to_sun) / (r * d), -1.0, 1.0));
  Shadow s;
  s.penumbra_margin_rad = c - (a + b);
  s.umbra_margin_rad = c - (b - a);
  if (c >= a + b) return s;
  if (c <= b - a) {
    s.illumination = Illumination::kUmbra;
    s.sunlit_fraction = 0.0;
    return s;
  }
  s.illumination = Illumination::kPenumbra;
  if (c < a - b) {  // the Earth's disc inside the Sun's (annular; not reached in low orbit, where b >> a)
    s.sunlit_fraction = 1.0 - (b * b) / (a * a);
    return s;
  }
  // Montenbruck & Gill Eq. 3.87: area of the overlap of the two discs.
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y = std::sqrt(std::max(0.0, a * a - x * x));
  const double area = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) +
                      b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
  s.sunlit_fraction = std::clamp(1.0 - area / (constants::kPi * a * a), 0.0, 1.0);
  return s;
}

}  // namespace dragfleet::astro
