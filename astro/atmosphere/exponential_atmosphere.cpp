#include "astro/atmosphere/exponential_atmosphere.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "astro/core/errors.hpp"
#include "astro/frames/frames.hpp"

namespace dragfleet::astro {
namespace {

constexpr double kMetresPerKm = 1000.0;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

ExponentialAtmosphere::ExponentialAtmosphere(double scale_factor) : scale_factor_(scale_factor) {
  if (!std::isfinite(scale_factor) || !(scale_factor > 0.0)) {
    throw InvalidArgument("ExponentialAtmosphere: scale factor must be finite and > 0, got " + number(scale_factor));
  }
}

ExponentialAtmosphere ExponentialAtmosphere::matched_to(double density_kg_m3, double alt_m) {
  if (!std::isfinite(density_kg_m3) || !(density_kg_m3 > 0.0)) {
    throw InvalidArgument("ExponentialAtmosphere::matched_to: density must be finite and > 0 kg/m^3, got " +
                          number(density_kg_m3));
  }
  return ExponentialAtmosphere(density_kg_m3 / table_density(alt_m));
}

double ExponentialAtmosphere::table_density(double alt_m) {
  if (!(alt_m >= kMinAltitudeM && alt_m <= kMaxAltitudeM)) {  // also rejects NaN
    throw InvalidArgument("ExponentialAtmosphere: geodetic altitude " + number(alt_m) +
                          " m outside the model's domain [0, 1000000] m (Vallado Table 8-4)");
  }
  const double alt_km = alt_m / kMetresPerKm;
  // Band j: the last row whose base is at or below the altitude (Vallado Table 8-4, h0_j <= h < h0_{j+1}).
  std::size_t j = kValladoTable8_4.size() - 1;
  while (kValladoTable8_4[j].base_altitude_km > alt_km) --j;
  const ExponentialAtmosphereBand& b = kValladoTable8_4[j];
  return b.nominal_density_kg_m3 * std::exp(-(alt_km - b.base_altitude_km) / b.scale_height_km);
}

AtmosphereSample ExponentialAtmosphere::sample(const Epoch& epoch, const Vec3& r_eci_m) const {
  AtmosphereSample s;
  s.density_kg_m3 = density(epoch, r_eci_m);
  return s;
}

double ExponentialAtmosphere::density(const Epoch& epoch, const Vec3& r_eci_m) const {
  if (!r_eci_m.allFinite()) throw InvalidArgument("ExponentialAtmosphere: non-finite ECI position");
  const Geodetic g = ecef_to_geodetic(eci_to_ecef_position(r_eci_m, epoch, *earth_));
  return density_at_altitude(g.altitude_m);
}

}  // namespace dragfleet::astro
