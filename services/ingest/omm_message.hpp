#pragma once
// CCSDS Orbit Mean-Elements Message (CCSDS 502.0-B-2 Sec. 4, 502.0-B-3 Sec. 4) carrying an SGP4 element set:
// the structure shared by the three forms dragfleet reads (omm_reader.hpp: KVN, XML, and the JSON CelesTrak and
// Space-Track serve). Each reader reduces its text to the same list of keyword = value fields; build_omm() turns
// that list into an OmmMessage, so the forms cannot disagree: the same printed values give the same GpElementSet
// as the TLE of the object, bit for bit (numbers through astro::sgp4::set_elements_from_tle_units, epochs kept to
// the microsecond).
//
// What is refused, with an OmmParseError naming the keyword (and the line, when the form has lines): a keyword
// given twice, a keyword the standard does not define (USER_DEFINED_* excepted; the JSON form ignores the
// catalogue fields its providers add), a mandatory keyword missing (EPOCH, MEAN_MOTION, ECCENTRICITY,
// INCLINATION, RA_OF_ASC_NODE, ARG_OF_PERICENTER, MEAN_ANOMALY, BSTAR, MEAN_MOTION_DOT, MEAN_MOTION_DDOT), a number
// that does not parse, a value outside SGP4's domain (0 <= e < 1, MEAN_MOTION > 0, 0 <= i <= 180 deg), a
// MEAN_ELEMENT_THEORY other than SGP4, a REF_FRAME other than TEME, a CENTER_NAME other than EARTH, a
// TIME_SYSTEM other than UTC, an epoch astro::Epoch cannot hold.
#include <optional>
#include <string>
#include <vector>

#include "astro/core/errors.hpp"
#include "astro/sgp4/gp_element_set.hpp"

namespace dragfleet::ingest {

class OmmParseError : public ParseError {
 public:
  /// `line` 0 when the form has no lines (JSON: the message says which element set of the array).
  OmmParseError(int line, std::string keyword, const std::string& message);
  int line() const { return line_; }
  const std::string& keyword() const { return keyword_; }

 private:
  int line_;
  std::string keyword_;
};

/// One keyword = value of any form; `line` 0 when unknown.
struct OmmField {
  std::string keyword;  //!< upper case as the standard spells it
  std::string value;    //!< trimmed, without a KVN unit "[...]"
  int line = 0;
};

struct OmmMessage {
  std::string version;  //!< CCSDS_OMM_VERS ("2.0", "3.0"); empty for the JSON form, which does not carry it
  std::optional<std::string> creation_date;
  std::optional<std::string> originator;
  std::string center_name = "EARTH";
  std::string ref_frame = "TEME";
  std::string time_system = "UTC";
  std::string mean_element_theory = "SGP4";
  std::vector<std::string> comments;
  astro::sgp4::GpElementSet elements;
};

/// The message from its fields. `context` prefixes messages of forms without lines ("element set 3: ").
OmmMessage build_omm(const std::vector<OmmField>& fields, bool ignore_unknown_keywords,
                     const std::string& context = "");

}  // namespace dragfleet::ingest
