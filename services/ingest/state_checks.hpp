#pragma once
// Plausibility of an Earth-orbit state, the guard against sub-surface positions, velocities that do not orbit
// (zero, m/s where km/s were due: a perigee inside the atmosphere; at or above escape speed), values in the wrong
// unit (metres where km were due) and epochs far in the future. Returns the reason a state is refused, or nothing.
// Used on ingest (services/ingest/ingest_batch) and again by the daemon's cycle on the OD it reads
// (services/daemon/cycle_executor: a satellite whose latest OD fails is left out of the cycle, flagged).
#include <optional>
#include <string>

#include "astro/core/vector_types.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::ingest {

struct StateLimits {
  double min_altitude_m = 100e3;    //!< [m] |r| - R_E or perigee r_p - R_E below this: sub-surface, re-entering
  double max_radius_m = 100000e3;   //!< [m] beyond this the value is not an Earth orbit (km/m mix-up)
  double max_future_s = 10 * 86400.0;  //!< [s] epochs later than now + this are refused
  /// [s] element sets (TLE, OMM) with an epoch earlier than now - this are refused: useless as OD, and where a
  /// two-digit TLE year of the wrong century lands
  double max_element_set_age_s = 366 * 86400.0;
};

/// ECI state in SI. The speed checks are the osculating orbit's: a state at or above escape speed sqrt(2 mu / r)
/// is not a bound orbit (vis-viva), which is what a velocity given in m/s under a km/s key produces; a bound
/// orbit whose perigee is below min_altitude_m re-enters within a revolution (a zero or 7.6 m/s velocity, a
/// velocity given in km/s under an m/s key).
std::optional<std::string> implausible_state(const astro::Vec3& r_eci_m, const astro::Vec3& v_eci_m_s,
                                             const StateLimits& limits);

std::optional<std::string> implausible_epoch(const astro::Epoch& epoch, const astro::Epoch& now,
                                             const StateLimits& limits);

}  // namespace dragfleet::ingest
