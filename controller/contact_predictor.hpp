#pragma once
// Ground-station contacts of a satellite (issue 24): a station (WGS-84 geodetic position and an elevation mask)
// sees the satellite while its elevation above the local horizon (the ellipsoid normal) is above the mask. From the
// satellite's trajectory (states sampled in GCRF, controller/close_approach_screen.hpp's SampledTrajectory, cubic
// Hermite in between) and an EarthOrientation (GCRF -> ITRF), each rise and set is the root of
// elevation - mask, bracketed by a change of sign between two samples, or on each side of a local maximum of the
// elevation found by Brent's method when the samples all lie below the mask (a short grazing pass), and solved by
// TOMS 748 to time_tolerance_s.
//
// Pure: values in, values out.
#include <string>
#include <vector>

#include "astro/frames/earth_orientation.hpp"
#include "controller/close_approach_screen.hpp"

namespace dragfleet::controller {

struct GroundStation {
  std::string name;
  double latitude_rad = 0.0;   //!< geodetic (WGS-84)
  double longitude_rad = 0.0;
  double altitude_m = 0.0;     //!< above the ellipsoid
  double min_elevation_rad = 0.0;  //!< the mask
  void validate() const;       //!< throws InvalidArgument naming the station and the field
};

struct Contact {
  std::string station, satellite;
  astro::Epoch rise, set;          //!< elevation = mask (or the span's ends: see the flags)
  astro::Epoch culmination;        //!< highest elevation
  double max_elevation_rad = 0.0;
  bool rise_clipped = false;       //!< in contact at the start of the span: rise is the span's start
  bool set_clipped = false;        //!< ... at its end: set is the span's end
};

struct ContactOptions {
  double time_tolerance_s = 1e-3;  //!< on rise and set
};

/// Elevation [rad] of a point given in ITRF seen from the station (above the plane normal to the ellipsoid).
double elevation_rad(const GroundStation& station, const astro::Vec3& r_itrf_m);

/// The contacts of `trajectory` with every station, by rise; InvalidArgument for a trajectory of < 2 samples or
/// an invalid station.
std::vector<Contact> predict_contacts(const SampledTrajectory& trajectory, const std::vector<GroundStation>& stations,
                                      const astro::EarthOrientation& earth, const ContactOptions& options = {});

}  // namespace dragfleet::controller
