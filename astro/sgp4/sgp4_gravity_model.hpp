#pragma once
// The Earth constants SGP4 is evaluated with. SGP4 is a theory fitted together with its element sets: the element
// sets of the 18th SDS / Space-Track and CelesTrak are generated with WGS-72, so WGS-72 is the operational
// standard (Vallado, Crawford, Hujsak & Kelso, "Revisiting Spacetrack Report #3", AIAA 2006-6753, Sec. "Constants"
// and Table 1). WGS-84 is selectable for studies; "WGS-72 old" is the xke of the original Spacetrack Report #3.
//
// SGP4 works in canonical units: distance in Earth radii, time in minutes; xke = sqrt(mu / R^3) [1/min].

namespace dragfleet::astro::sgp4 {

enum class GravityModel { kWgs72Old, kWgs72, kWgs84 };

struct GravityConstants {
  double mu_km3_s2 = 0.0;  //!< [km^3/s^2]
  double radius_km = 0.0;  //!< [km] equatorial radius
  double xke = 0.0;        //!< [1/min] sqrt(mu / R^3) in Earth radii and minutes
  double tumin = 0.0;      //!< [min] 1 / xke, minutes per canonical time unit
  double j2 = 0.0;         //!< [-]
  double j3 = 0.0;         //!< [-]
  double j4 = 0.0;         //!< [-]
  double j3oj2 = 0.0;      //!< [-] j3 / j2
};

/// The constants of AIAA 2006-6753 Table 1 (getgravconst of the paper's code).
GravityConstants gravity_constants(GravityModel model);

}  // namespace dragfleet::astro::sgp4
