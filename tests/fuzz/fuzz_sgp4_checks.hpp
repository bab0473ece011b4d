#pragma once
// Shared by the TLE and OMM fuzz targets: what SGP4 must do with any element set a reader accepted
// (astro/sgp4/sgp4_propagator.hpp): initialise without a crash, and at every time either a finite TEME state with
// status kOk, or an error code with NaN r and v -- never a "successful" non-finite state.
#include <cmath>
#include <cstdlib>

#include "astro/sgp4/sgp4_propagator.hpp"

namespace dragfleet::fuzz {

inline void check_sgp4_outcomes(const astro::sgp4::GpElementSet& elements) {
  const astro::sgp4::Sgp4Propagator propagator(elements);
  // Epoch, one orbit of a LEO either side, and a day ahead (deep-space resonance integration runs over it).
  for (const double t_min : {0.0, 95.0, -95.0, 1440.0}) {
    const auto s = propagator.propagate_minutes(t_min);
    if (s.ok()) {
      if (!s.r_teme_m.allFinite() || !s.v_teme_m_s.allFinite()) std::abort();
    } else if (!std::isnan(s.r_teme_m.x()) || !std::isnan(s.v_teme_m_s.x())) {
      std::abort();
    }
  }
}

}  // namespace dragfleet::fuzz
