#pragma once
// JSON state vectors, the second ingest format next to CCSDS OEM. A pure parser from text to a structured
// document in SI units. The document:
//
//   {"fleet": "demo",                 optional: resolve satellite names in this fleet
//    "frame": "GCRF",                 default frame of the states (EME2000, GCRF, ICRF, ITRF...)
//    "time_system": "UTC",            UTC (default), TAI, GPS or TT
//    "od_source": "gps",              optional: gps (default) or tle - where the states come from, hence the
//                                     noise model the controller weighs them with (estimator/od_noise_model.hpp);
//                                     a state may carry its own
//    "states": [{"satellite": "sat-01", "epoch": "2024-03-01T00:00:00.000Z",
//                "r_km": [x, y, z], "v_km_s": [vx, vy, vz]},      or "r_m"/"v_m_s" in metres
//               ...]}
//
// Units are part of the key names, so a value cannot silently arrive in the wrong unit; an unknown key, a
// missing one, a wrong type or a non-finite number is a StateVectorFormatError naming the JSON pointer of the
// offending value ("/states/3/r_km"). Text that is not JSON at all is a JsonSyntaxError.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "astro/core/errors.hpp"
#include "astro/core/vector_types.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::ingest {

class JsonSyntaxError : public ParseError {
 public:
  using ParseError::ParseError;
};

class StateVectorFormatError : public ParseError {
 public:
  StateVectorFormatError(std::string pointer, const std::string& message);
  const std::string& pointer() const { return pointer_; }

 private:
  std::string pointer_;
};

struct JsonStateVector {
  std::string satellite;
  std::optional<std::string> fleet;
  astro::Epoch epoch;
  std::string frame;                        //!< upper case
  astro::Vec3 r_m = astro::Vec3::Zero();    //!< [m] in `frame`
  astro::Vec3 v_m_s = astro::Vec3::Zero();  //!< [m/s]
  std::string pointer;                      //!< "/states/k"
  std::string od_source = "gps";            //!< gps | tle
};

struct StateVectorDocument {
  std::optional<std::string> fleet;
  std::string time_system = "UTC";
  std::vector<JsonStateVector> states;
};

StateVectorDocument parse_state_vectors_json(std::string_view text);

}  // namespace dragfleet::ingest
