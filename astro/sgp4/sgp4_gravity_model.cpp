#include "astro/sgp4/sgp4_gravity_model.hpp"

#include <cmath>

#include "astro/core/errors.hpp"

namespace dragfleet::astro::sgp4 {

GravityConstants gravity_constants(GravityModel model) {
  GravityConstants c;
  switch (model) {
    case GravityModel::kWgs72Old:
    case GravityModel::kWgs72:
      c.mu_km3_s2 = 398600.8;
      c.radius_km = 6378.135;
      c.xke = 60.0 / std::sqrt(c.radius_km * c.radius_km * c.radius_km / c.mu_km3_s2);
      c.j2 = 0.001082616;
      c.j3 = -0.00000253881;
      c.j4 = -0.00000165597;
      if (model == GravityModel::kWgs72Old) {
        // Spacetrack Report #3: the WGS-72 harmonics with xke given directly (mu printed for reference only).
        c.mu_km3_s2 = 398600.79964;
        c.xke = 0.0743669161;
      }
      break;
    case GravityModel::kWgs84:
      c.mu_km3_s2 = 398600.5;
      c.radius_km = 6378.137;
      c.xke = 60.0 / std::sqrt(c.radius_km * c.radius_km * c.radius_km / c.mu_km3_s2);
      c.j2 = 0.00108262998905;
      c.j3 = -0.00000253215306;
      c.j4 = -0.00000161098761;
      break;
    default:
      throw InvalidArgument("sgp4: unknown gravity model " + std::to_string(static_cast<int>(model)));
  }
  c.tumin = 1.0 / c.xke;
  c.j3oj2 = c.j3 / c.j2;
  return c;
}

}  // namespace dragfleet::astro::sgp4
