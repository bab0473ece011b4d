#include "astro/ephemeris/sun_position.hpp"

#include <cmath>

#include "astro/core/constants.hpp"

namespace dragfleet::astro {

Vec3 sun_position_mod_m(const Epoch& epoch) {
  constexpr double kDeg = constants::kDegToRad;
  // Vallado Algorithm 29: T from J2000.0 in Julian centuries of UT1; T_TDB ~ T_UT1.
  const double t = (epoch.jd_ut1() - 2451545.0) / 36525.0;
  const double mean_longitude_deg = 280.460 + 36000.771 * t;
  const double mean_anomaly_rad = std::fmod(357.5291092 + 35999.05034 * t, 360.0) * kDeg;
  const double ecliptic_longitude_rad =
      std::fmod(mean_longitude_deg + 1.914666471 * std::sin(mean_anomaly_rad) +
                    0.019994643 * std::sin(2.0 * mean_anomaly_rad),
                360.0) *
      kDeg;
  const double obliquity_rad = (23.439291 - 0.0130042 * t) * kDeg;
  const double distance_au =
      1.000140612 - 0.016708617 * std::cos(mean_anomaly_rad) - 0.000139589 * std::cos(2.0 * mean_anomaly_rad);
  const double cl = std::cos(ecliptic_longitude_rad), sl = std::sin(ecliptic_longitude_rad);
  return distance_au * kAstronomicalUnitM *
         Vec3(cl, std::cos(obliquity_rad) * sl, std::sin(obliquity_rad) * sl);
}

Vec3 sun_position_gcrf_m(const Epoch& epoch, const EarthOrientation& earth) {
  return earth.mod_to_gcrf(epoch).position(sun_position_mod_m(epoch));
}

}  // namespace dragfleet::astro
