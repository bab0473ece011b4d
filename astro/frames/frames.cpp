#include "astro/frames/frames.hpp"

#include <cmath>
#include <string>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::astro {

namespace {
const Vec3 kOmegaEarth(0.0, 0.0, constants::kEarthRotationRate);  // [rad/s] about the ECI/ECEF z axis

Vec3 unit(const Vec3& v, const char* what) {
  const double n = v.norm();
  if (!(n > 0.0) || !std::isfinite(n)) throw InvalidArgument(std::string("cannot normalise ") + what);
  return v / n;
}
}  // namespace

Mat3 dcm_ecef_eci(const Epoch& epoch, const EarthOrientation& earth) { return earth.dcm_itrf_gcrf(epoch); }

Vec3 eci_to_ecef_position(const Vec3& r_eci_m, const Epoch& epoch, const EarthOrientation& earth) {
  return earth.dcm_itrf_gcrf(epoch) * r_eci_m;
}

Vec3 ecef_to_eci_position(const Vec3& r_ecef_m, const Epoch& epoch, const EarthOrientation& earth) {
  return earth.dcm_itrf_gcrf(epoch).transpose() * r_ecef_m;
}

Vec3 eci_to_ecef_velocity(const Vec3& r_eci_m, const Vec3& v_eci_m_s, const Epoch& epoch,
                          const EarthOrientation& earth) {
  return earth.itrf_to_gcrf(epoch).inverse().velocity(r_eci_m, v_eci_m_s);
}

Vec3 ecef_to_eci_velocity(const Vec3& r_ecef_m, const Vec3& v_ecef_m_s, const Epoch& epoch,
                          const EarthOrientation& earth) {
  return earth.itrf_to_gcrf(epoch).velocity(r_ecef_m, v_ecef_m_s);
}

Vec3 velocity_relative_to_atmosphere_eci(const Vec3& r_eci_m, const Vec3& v_eci_m_s) {
  return v_eci_m_s - kOmegaEarth.cross(r_eci_m);
}

Geodetic ecef_to_geodetic(const Vec3& r_ecef_m) {
  // Vermeille, H. (2002), Direct transformation from geocentric coordinates to geodetic coordinates,
  // J. Geodesy 76:451-454, closed form valid outside the evolute of the ellipsoid (|r| > ~43 km).
  const double a = constants::kWgs84A;
  const double e2 = constants::kWgs84F * (2.0 - constants::kWgs84F);
  const double e4 = e2 * e2;
  const double x = r_ecef_m.x(), y = r_ecef_m.y(), z = r_ecef_m.z();
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    throw InvalidArgument("ecef_to_geodetic: non-finite position");
  }
  if (r_ecef_m.norm() < 1.0e5) {
    throw InvalidArgument("ecef_to_geodetic: position " + std::to_string(r_ecef_m.norm()) +
                          " m from the centre is inside the ellipsoid's evolute");
  }
  const double rho2 = x * x + y * y;
  const double p = rho2 / (a * a);
  const double q = (1.0 - e2) * z * z / (a * a);
  const double r = (p + q - e4) / 6.0;
  const double s = e4 * p * q / (4.0 * r * r * r);
  const double t = std::cbrt(1.0 + s + std::sqrt(s * (2.0 + s)));
  const double u = r * (1.0 + t + 1.0 / t);
  const double v = std::sqrt(u * u + e4 * q);
  const double w = e2 * (u + v - q) / (2.0 * v);
  const double k = std::sqrt(u + v + w * w) - w;
  const double rho = std::sqrt(rho2);
  const double d = k * rho / (k + e2);
  const double dz = std::sqrt(d * d + z * z);
  Geodetic g;
  g.latitude_rad = 2.0 * std::atan2(z, d + dz);
  g.longitude_rad = std::atan2(y, x);
  g.altitude_m = (k + e2 - 1.0) / k * dz;
  return g;
}

Vec3 geodetic_to_ecef(const Geodetic& g) {
  const double e2 = constants::kWgs84F * (2.0 - constants::kWgs84F);
  const double sphi = std::sin(g.latitude_rad), cphi = std::cos(g.latitude_rad);
  const double n = constants::kWgs84A / std::sqrt(1.0 - e2 * sphi * sphi);  // prime-vertical radius of curvature
  return Vec3((n + g.altitude_m) * cphi * std::cos(g.longitude_rad), (n + g.altitude_m) * cphi * std::sin(g.longitude_rad),
              (n * (1.0 - e2) + g.altitude_m) * sphi);
}

Mat3 dcm_lvlh_eci(const Vec3& r_eci_m, const Vec3& v_eci_m_s) {
  const Vec3 x = unit(r_eci_m, "position for the LVLH frame");
  const Vec3 z = unit(r_eci_m.cross(v_eci_m_s), "angular momentum for the LVLH frame");
  const Vec3 y = z.cross(x);
  Mat3 m;
  m.row(0) = x.transpose();
  m.row(1) = y.transpose();
  m.row(2) = z.transpose();
  return m;
}

Mat3 dcm_tnw_eci(const Vec3& r_eci_m, const Vec3& v_eci_m_s) {
  const Vec3 t = unit(v_eci_m_s, "velocity for the Frenet frame");
  const Vec3 w = unit(r_eci_m.cross(v_eci_m_s), "angular momentum for the Frenet frame");
  const Vec3 n = t.cross(w);
  Mat3 m;
  m.row(0) = t.transpose();
  m.row(1) = n.transpose();
  m.row(2) = w.transpose();
  return m;
}

Mat3 dcm_body_eci(const Vec3& r_eci_m, const Vec3& v_eci_m_s, double yaw_rad) {
  const Mat3 tnw = dcm_tnw_eci(r_eci_m, v_eci_m_s);
  const Vec3 t = tnw.row(0).transpose(), n = tnw.row(1).transpose(), w = tnw.row(2).transpose();
  // Nominal body axes (Traub Sec. 2.2.4): x_BF = T, y_BF = -W, z_BF = -N; then yaw about z_BF (Sec. 2.2.5).
  const Vec3 x0 = t, y0 = -w, z0 = -n;
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  Mat3 m;
  m.row(0) = (c * x0 + s * y0).transpose();
  m.row(1) = (-s * x0 + c * y0).transpose();
  m.row(2) = z0.transpose();
  return m;
}

}  // namespace dragfleet::astro
