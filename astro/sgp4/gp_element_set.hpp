#pragma once
// A general-perturbations (GP) element set: the SGP4 mean elements of one object at its epoch, as a TLE or a CCSDS
// OMM with MEAN_ELEMENT_THEORY = SGP4 carries them. These are mean elements of the SGP4 theory (Kozai mean motion,
// TEME frame, BSTAR drag term), not osculating or Brouwer elements: they mean something only to SGP4.
//
// SI inside (rad, rad/s); the readers of every form (TLE, OMM KVN/XML/JSON) build it through
// gp_element_set_from_tle_units() so that the same printed numbers give the same doubles whatever the form.
#include <optional>
#include <string>
#include <string_view>

#include "astro/time/epoch.hpp"

namespace dragfleet::astro::sgp4 {

struct GpElementSet {
  std::string object_name;        //!< TLE line 0 / OBJECT_NAME; empty when absent
  std::string object_id;          //!< international designator in the OMM form "1998-067A"; empty when absent
  int catalog_number = 0;         //!< NORAD catalogue number (Alpha-5 "A0001" = 100001)
  char classification = 'U';      //!< U, C or S
  Epoch epoch;                    //!< the element set's epoch (TLE and OMM epochs are UTC)
  double mean_motion_rad_s = 0.0;  //!< [rad/s] Kozai mean motion n0
  double eccentricity = 0.0;       //!< [-]
  double inclination_rad = 0.0;    //!< [rad] to the TEME equator
  double raan_rad = 0.0;           //!< [rad] right ascension of the ascending node
  double arg_perigee_rad = 0.0;    //!< [rad]
  double mean_anomaly_rad = 0.0;   //!< [rad]
  double mean_motion_dot_rad_s2 = 0.0;   //!< [rad/s^2] dn/dt (the TLE field holds (dn/dt)/2 in rev/day^2)
  double mean_motion_ddot_rad_s3 = 0.0;  //!< [rad/s^3] d2n/dt2 (the TLE field holds (d2n/dt2)/6 in rev/day^3)
  double bstar_per_earth_radius = 0.0;   //!< [1/earth radii] SGP4 drag term B*
  int ephemeris_type = 0;         //!< 0 (or 2): SGP4
  int element_set_number = 0;     //!< [-]
  long rev_at_epoch = 0;          //!< revolution number at epoch

  bool operator==(const GpElementSet&) const = default;
};

/// The numbers as TLE and OMM print them (deg, rev/day, and the TLE's halved / sixth derivative fields; OMM's
/// MEAN_MOTION_DOT and MEAN_MOTION_DDOT are the same fields).
struct GpElementsInTleUnits {
  double mean_motion_rev_day = 0.0;
  double eccentricity = 0.0;
  double inclination_deg = 0.0;
  double raan_deg = 0.0;
  double arg_perigee_deg = 0.0;
  double mean_anomaly_deg = 0.0;
  double mean_motion_dot_over_2_rev_day2 = 0.0;
  double mean_motion_ddot_over_6_rev_day3 = 0.0;
  double bstar_per_earth_radius = 0.0;
};

/// Fills the orbital fields of `set` from the printed values (the identity fields are left as they are).
void set_elements_from_tle_units(GpElementSet& set, const GpElementsInTleUnits& printed);

/// The printed values back (rev/day, deg): for writers and messages.
GpElementsInTleUnits tle_units_of(const GpElementSet& set);

/// A printed value outside what SGP4 accepts: the field (snake case, the OMM keyword in lower case) and why.
struct ElementRangeViolation {
  std::string field;  //!< "eccentricity", "mean_motion", "inclination", ...
  std::string message;
};

/// The first violation of: every value finite, 0 <= e < 1, n > 0 rev/day, 0 <= i <= 180 deg. The readers turn it
/// into their own error with their own location (TLE columns, OMM keyword).
std::optional<ElementRangeViolation> element_range_violation(const GpElementsInTleUnits& printed);

/// GP epochs are kept to the microsecond (a TLE's 8 decimals of a day are whole microseconds, OMM prints 6
/// decimals of a second), so that every form of one element set gives the same Epoch to the bit.
Epoch round_to_microsecond(const Epoch& epoch);

/// The international designator in the OMM form: "98067A" -> "1998-067A" (launch years 57-99 are 19xx), blanks
/// trimmed; an empty or blank designator gives "". Throws ParseError for text that is not YYNNNP{0,3}.
std::string omm_object_id_from_tle_designator(std::string_view designator);

}  // namespace dragfleet::astro::sgp4
