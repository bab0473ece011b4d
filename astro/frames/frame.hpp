#pragma once
// The reference frames a state vector can be given in, their CCSDS names, and the change of frame between any
// two at an epoch (through GCRF, with the EarthOrientation model's theory and EOP).
#include <optional>
#include <string_view>

#include "astro/frames/earth_orientation.hpp"

namespace dragfleet::astro {

enum class Frame {
  kGcrf,     //!< Geocentric Celestial Reference Frame (ICRF axes): dragfleet's inertial frame
  kEme2000,  //!< J2000 mean equator and equinox (FK5 dynamical frame): GCRF with the frame bias
  kMod,      //!< mean of date, IAU 1976 precession
  kTod,      //!< true of date, IAU 1980 nutation
  kTeme,     //!< true equator, mean equinox: the output frame of SGP4
  kTirs,     //!< terrestrial intermediate (ITRF without polar motion; PEF for the FK5 theory)
  kItrf,     //!< International Terrestrial Reference Frame (every ITRFyyyy realisation, WGS-84 at GPS level)
};

/// The CCSDS SANA name: GCRF, EME2000, MOD, TOD, TEME, TIRS, ITRF.
std::string_view frame_name(Frame frame);
/// CCSDS names and their usual spellings: GCRF, ICRF (axes of GCRF; a barycentric origin is not meant by OD
/// files), EME2000 and J2000, MOD, TOD, TEME, TIRS and PEF, ITRF, ITRF-93, ITRF-97, ITRFyyyy (any realisation:
/// they differ by centimetres), WGS84 (as ITRF). Case-sensitive, as CCSDS is. nullopt for anything else.
std::optional<Frame> parse_frame_name(std::string_view name);
/// True for the frames that turn with the Earth (TIRS, ITRF).
bool is_earth_fixed(Frame frame);

/// The transform taking states in `from` to `to` at the epoch.
StateTransform frame_transform(Frame from, Frame to, const Epoch& epoch, const EarthOrientation& earth);

}  // namespace dragfleet::astro
