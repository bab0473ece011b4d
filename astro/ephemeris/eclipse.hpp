#pragma once
// The Earth's shadow on a satellite: the conical umbra/penumbra model of Montenbruck & Gill, Satellite Orbits
// (2000), Sec. 3.4.2 (Eq. 3.85-3.87). Seen from the satellite, the Sun's disc (apparent radius a = asin(R_sun / |s -
// r|)) and the Earth's (b = asin(R_E / |r|)) are two circles whose centres are c apart (c = angle between -r and
// s - r). Fully sunlit for c >= a + b, umbra for c <= b - a, penumbra in between, where the visible fraction of the
// Sun's disc is 1 - (overlap area) / (pi a^2). The Earth is a sphere of the WGS-84 equatorial radius (its
// flattening moves the shadow boundary by up to ~21 km at the poles, ~3 s of an orbit); no atmospheric refraction
// or absorption. For a satellite far from the Sun-Earth line the two boundaries are c = a + b and c = b - a; as a
// -> 0 both become the cylindrical model's c = b (half-angle asin(R_E / r) about the anti-Sun direction for a
// circular orbit of beta angle 0).
//
// Pure: positions in one inertial frame (the same for both) in, values out.
#include "astro/core/vector_types.hpp"

namespace dragfleet::astro {

enum class Illumination {
  kSunlit,    //!< the whole solar disc visible
  kPenumbra,  //!< part of it hidden by the Earth
  kUmbra,     //!< none visible
};

struct Shadow {
  Illumination illumination = Illumination::kSunlit;
  double sunlit_fraction = 1.0;    //!< [0, 1] of the solar disc's area visible
  /// [rad] c - (a + b): > 0 fully sunlit, < 0 inside the penumbra or umbra (continuous: eclipse entry and exit are
  /// its roots).
  double penumbra_margin_rad = 0.0;
  /// [rad] c - (b - a): < 0 inside the umbra.
  double umbra_margin_rad = 0.0;
  bool in_eclipse() const { return illumination != Illumination::kSunlit; }  //!< penumbra or umbra
};

/// The shadow at the satellite position `r_m` with the Sun at `r_sun_m` (both geocentric, same frame).
/// Throws InvalidArgument for a position inside the Earth.
Shadow conical_shadow(const Vec3& r_m, const Vec3& r_sun_m);

}  // namespace dragfleet::astro
