#include "astro/time/earth_rotation.hpp"

#include <cmath>

#include "astro/core/constants.hpp"

namespace dragfleet::astro {

namespace {
double wrap_two_pi(double angle) {
  double a = std::fmod(angle, constants::kTwoPi);
  if (a < 0.0) a += constants::kTwoPi;
  return a;
}
constexpr double kJ2000UtcNoonFromMidnight = 43200.0;  // [s] J2000.0 is 12:00 of 2000-01-01
}  // namespace

double ut1_days_since_j2000(const Epoch& epoch, double ut1_minus_utc_s) {
  // UTC seconds since 2000-01-01T00:00:00 UTC = TAI seconds since 2000-01-01T00:00:00 TAI - (TAI - UTC) + 32 s - 32 s
  // (TAI - UTC was 32 s at the origin, so the two origins are 32 s of TAI apart and the 32 cancel).
  const double whole = static_cast<double>(epoch.tai_whole_seconds()) - epoch.tai_minus_utc() - kJ2000UtcNoonFromMidnight;
  return (whole + (epoch.tai_fraction_seconds() + ut1_minus_utc_s)) / constants::kSecondsPerDay;
}

double gmst_iau82(double du) {
  // Vallado (4th ed.) Eq. 3-45: GMST [s] = 67310.54841 + (876600 h + 8640184.812866) T + 0.093104 T^2 - 6.2e-6 T^3,
  // T in Julian centuries of UT1 from J2000.0.
  const double t = du / 36525.0;
  const double seconds = 67310.54841 + (876600.0 * 3600.0 + 8640184.812866) * t + 0.093104 * t * t - 6.2e-6 * t * t * t;
  return wrap_two_pi(seconds * (constants::kTwoPi / 86400.0));
}

double earth_rotation_angle(double du) {
  // IERS Conventions 2010 Eq. 5.15; the integer part of Du is split off to keep precision.
  const double frac = du - std::floor(du);
  return wrap_two_pi(constants::kTwoPi * (frac + 0.7790572732640 + 0.00273781191135448 * du));
}

double gmst_iau82(const Epoch& epoch) { return gmst_iau82(ut1_days_since_j2000(epoch, 0.0)); }
double earth_rotation_angle(const Epoch& epoch) { return earth_rotation_angle(ut1_days_since_j2000(epoch, 0.0)); }

}  // namespace dragfleet::astro
