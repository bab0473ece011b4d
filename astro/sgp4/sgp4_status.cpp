#include "astro/sgp4/sgp4_status.hpp"

namespace dragfleet::astro::sgp4 {

std::string_view to_string(Sgp4Status s) {
  switch (s) {
    case Sgp4Status::kOk: return "ok";
    case Sgp4Status::kMeanEccentricityOutOfRange: return "mean eccentricity out of range";
    case Sgp4Status::kMeanMotionNegative: return "mean motion negative";
    case Sgp4Status::kPerturbedEccentricityOutOfRange: return "perturbed eccentricity out of range";
    case Sgp4Status::kSemiLatusRectumNegative: return "semi-latus rectum negative";
    case Sgp4Status::kEpochElementsSubOrbital: return "epoch elements sub-orbital";
    case Sgp4Status::kDecayed: return "decayed";
  }
  return "unknown";
}

}  // namespace dragfleet::astro::sgp4
