#pragma once
// The outcome of one SGP4 evaluation: the six error codes of Vallado, Crawford, Hujsak & Kelso, "Revisiting
// Spacetrack Report #3" (AIAA 2006-6753), Sec. "Error codes", as data. An element set that propagates into one of
// them is not a broken contract (a decayed satellite is a fact), so they are returned, never thrown.
#include <string_view>

namespace dragfleet::astro::sgp4 {

enum class Sgp4Status {
  kOk = 0,
  kMeanEccentricityOutOfRange = 1,       //!< mean e >= 1 or e < -0.001 after drag (code 1)
  kMeanMotionNegative = 2,               //!< mean motion <= 0 after the resonance integration (code 2)
  kPerturbedEccentricityOutOfRange = 3,  //!< e outside [0, 1] after the lunar-solar periodics (code 3)
  kSemiLatusRectumNegative = 4,          //!< p = a (1 - e_L^2) < 0 in the short-period step (code 4)
  kEpochElementsSubOrbital = 5,          //!< perigee below the surface at epoch (code 5; see Sgp4Options)
  kDecayed = 6,                          //!< radius below one Earth radius (code 6)
};

/// The paper's code (0 .. 6).
constexpr int code(Sgp4Status s) { return static_cast<int>(s); }

/// "ok", "mean eccentricity out of range", ... (stable strings: the CLI and the daemon print them).
std::string_view to_string(Sgp4Status s);

}  // namespace dragfleet::astro::sgp4
