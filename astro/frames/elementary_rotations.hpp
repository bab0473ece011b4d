#pragma once
// The elementary frame rotations R1, R2, R3 of the IERS Conventions (2010, Sec. 5.3; Vallado's ROT1..ROT3):
// R_k(a) rotates the coordinate axes by +a about axis k, so a fixed vector's components change by -a.
#include <cmath>

#include "astro/core/vector_types.hpp"

namespace dragfleet::astro {

inline Mat3 rot1(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << 1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c;
  return m;
}

inline Mat3 rot2(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c;
  return m;
}

inline Mat3 rot3(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

}  // namespace dragfleet::astro
