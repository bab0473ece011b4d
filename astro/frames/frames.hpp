#pragma once
// Reference frames: ECI (= GCRF) <-> ECEF (= ITRF) through an EarthOrientation model (IERS 2010 by default:
// astro/frames/earth_orientation.hpp; any other pair of frames: astro/frames/frame.hpp), WGS-84 geodetic
// coordinates, and the orbit-attached triads of Traub Sec. 2.2 (LVLH Eq. 9, Frenet Eq. 10, body frame with yaw).
// Naming: dcm_AB rotates a vector expressed in B into A (v_A = dcm_AB * v_B).
#include "astro/core/vector_types.hpp"
#include "astro/frames/earth_orientation.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::astro {

/// Rotation ECI (GCRF) -> ECEF (ITRF) at the epoch: r_ecef = dcm * r_eci.
Mat3 dcm_ecef_eci(const Epoch& epoch, const EarthOrientation& earth);

Vec3 eci_to_ecef_position(const Vec3& r_eci_m, const Epoch& epoch, const EarthOrientation& earth);
Vec3 ecef_to_eci_position(const Vec3& r_ecef_m, const Epoch& epoch, const EarthOrientation& earth);
/// Velocity seen in ECEF (the Earth's rotation, LOD included, removed).
Vec3 eci_to_ecef_velocity(const Vec3& r_eci_m, const Vec3& v_eci_m_s, const Epoch& epoch,
                          const EarthOrientation& earth);
Vec3 ecef_to_eci_velocity(const Vec3& r_ecef_m, const Vec3& v_ecef_m_s, const Epoch& epoch,
                          const EarthOrientation& earth);

/// Velocity of the satellite relative to an atmosphere that co-rotates rigidly with the Earth, in ECI
/// (Traub Eq. 2 without winds): v_rel = v - omega_E x r, omega_E along the GCRF z axis (the true pole is
/// within 0.4 deg of it until 2030: < 3 m/s of a 7.6 km/s relative wind).
Vec3 velocity_relative_to_atmosphere_eci(const Vec3& r_eci_m, const Vec3& v_eci_m_s);

/// WGS-84 geodetic coordinates.
struct Geodetic {
  double latitude_rad = 0.0;   //!< [rad] geodetic latitude in [-pi/2, pi/2]
  double longitude_rad = 0.0;  //!< [rad] in (-pi, pi]
  double altitude_m = 0.0;     //!< [m] height above the ellipsoid
};

/// ECEF -> geodetic, closed form of Vermeille (2002, J. Geodesy 76) valid everywhere except the centre.
Geodetic ecef_to_geodetic(const Vec3& r_ecef_m);
Vec3 geodetic_to_ecef(const Geodetic& g);

/// LVLH / Hill triad (Traub Eq. 9): x radial, z along the angular momentum, y = z x x.
/// Returned as dcm_lvlh_eci (rows are the triad's unit vectors in ECI).
Mat3 dcm_lvlh_eci(const Vec3& r_eci_m, const Vec3& v_eci_m_s);

/// Frenet triad (Traub Eq. 10): T along v, W along r x v, N = T x W (in-plane, outward for a circular orbit).
/// Rows T, N, W. With Traub's N = T x W this ordered triad is left-handed (determinant -1): use it to resolve
/// components, not as a rotation.
Mat3 dcm_tnw_eci(const Vec3& r_eci_m, const Vec3& v_eci_m_s);

/// Body frame of Traub Sec. 2.2.4-2.2.5: at yaw 0, x_BF = T, z_BF = -N, y_BF = -W; a yaw psi rotates the body
/// about z_BF (right-handed, x_BF turns towards y_BF for psi > 0). Rows of the result are x_BF, y_BF, z_BF in ECI.
Mat3 dcm_body_eci(const Vec3& r_eci_m, const Vec3& v_eci_m_s, double yaw_rad);

}  // namespace dragfleet::astro
