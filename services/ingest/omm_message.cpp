#include "services/ingest/omm_message.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "astro/time/epoch.hpp"

namespace dragfleet::ingest {

namespace {

std::string located(int line, const std::string& keyword, const std::string& message) {
  std::string out;
  if (line > 0) out.append("line ").append(std::to_string(line)).append(": ");
  if (!keyword.empty()) out.append(keyword).append(": ");
  out.append(message);
  return out;
}

/// The keywords of CCSDS 502.0-B-3 Sec. 4 (OMM 2.0 and 3.0): header, metadata, mean elements, spacecraft and TLE
/// parameters, covariance. COMMENT may repeat; USER_DEFINED_* are accepted and kept out of the elements.
const std::set<std::string>& known_keywords() {
  static const std::set<std::string> kKnown = [] {
    std::set<std::string> k = {
        "CCSDS_OMM_VERS", "CREATION_DATE", "ORIGINATOR", "MESSAGE_ID", "CLASSIFICATION", "COMMENT",
        "OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME", "REF_FRAME_EPOCH", "TIME_SYSTEM",
        "MEAN_ELEMENT_THEORY", "EPOCH", "SEMI_MAJOR_AXIS", "MEAN_MOTION", "ECCENTRICITY", "INCLINATION",
        "RA_OF_ASC_NODE", "ARG_OF_PERICENTER", "MEAN_ANOMALY", "GM", "MASS", "SOLAR_RAD_AREA", "SOLAR_RAD_COEFF",
        "DRAG_AREA", "DRAG_COEFF", "EPHEMERIS_TYPE", "CLASSIFICATION_TYPE", "NORAD_CAT_ID", "ELEMENT_SET_NO",
        "REV_AT_EPOCH", "BSTAR", "BTERM", "MEAN_MOTION_DOT", "MEAN_MOTION_DDOT", "AGOM", "COV_REF_FRAME"};
    const char* axes[] = {"X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT"};
    for (int row = 0; row < 6; ++row) {
      for (int col = 0; col <= row; ++col) k.insert(std::string("C") + axes[row] + "_" + axes[col]);
    }
    return k;
  }();
  return kKnown;
}

class Fields {
 public:
  Fields(const std::vector<OmmField>& fields, bool ignore_unknown, std::string context) : context_(std::move(context)) {
    for (const OmmField& f : fields) {
      if (f.keyword == "COMMENT") {
        comments_.push_back(f.value);
        continue;
      }
      if (f.keyword.rfind("USER_DEFINED_", 0) == 0) continue;
      if (!known_keywords().count(f.keyword)) {
        if (ignore_unknown) continue;
        fail(f, "not an OMM keyword");
      }
      if (!by_keyword_.emplace(f.keyword, f).second) fail(f, "given twice");
    }
  }

  [[noreturn]] void fail(const OmmField& f, const std::string& what) const {
    throw OmmParseError(f.line, f.keyword, context_ + what);
  }
  [[noreturn]] void fail_missing(const std::string& keyword) const {
    throw OmmParseError(0, keyword, context_ + "mandatory keyword missing");
  }

  const OmmField* find(const std::string& keyword) const {
    const auto it = by_keyword_.find(keyword);
    return it == by_keyword_.end() ? nullptr : &it->second;
  }
  const OmmField& require(const std::string& keyword) const {
    const OmmField* f = find(keyword);
    if (f == nullptr) fail_missing(keyword);
    return *f;
  }

  double number(const std::string& keyword) const {
    const OmmField& f = require(keyword);
    std::string_view s = f.value;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) {
      fail(f, "'" + f.value + "' is not a number");
    }
    return v;
  }

  long integer_or(const std::string& keyword, long fallback) const {
    const OmmField* f = find(keyword);
    if (f == nullptr) return fallback;
    long v = 0;
    const std::string_view s = f->value;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) fail(*f, "'" + f->value + "' is not an integer");
    return v;
  }

  std::string text_or(const std::string& keyword, const std::string& fallback) const {
    const OmmField* f = find(keyword);
    return f == nullptr ? fallback : f->value;
  }

  /// The value, which must equal `expected` (case-insensitively) when given.
  std::string fixed(const std::string& keyword, const std::string& expected, const std::string& why) const {
    const OmmField* f = find(keyword);
    if (f == nullptr) return expected;
    std::string upper = f->value;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (upper != expected) fail(*f, "'" + f->value + "': " + why);
    return upper;
  }

  const std::vector<std::string>& comments() const { return comments_; }

 private:
  std::string context_;
  std::map<std::string, OmmField> by_keyword_;
  std::vector<std::string> comments_;
};

astro::Epoch read_epoch(const Fields& f) {
  const OmmField& e = f.require("EPOCH");
  try {
    return astro::sgp4::round_to_microsecond(astro::Epoch::parse_iso8601(e.value, astro::TimeScale::kUtc));
  } catch (const Error& err) {
    f.fail(e, err.what());
  }
}

}  // namespace

OmmParseError::OmmParseError(int line, std::string keyword, const std::string& message)
    : ParseError(located(line, keyword, message)), line_(line), keyword_(std::move(keyword)) {}

OmmMessage build_omm(const std::vector<OmmField>& fields, bool ignore_unknown_keywords, const std::string& context) {
  const Fields f(fields, ignore_unknown_keywords, context);
  OmmMessage m;
  m.version = f.text_or("CCSDS_OMM_VERS", "");
  if (const OmmField* v = f.find("CCSDS_OMM_VERS"); v != nullptr && v->value != "2.0" && v->value != "3.0") {
    f.fail(*v, "version '" + v->value + "' not supported (2.0, 3.0)");
  }
  if (const OmmField* c = f.find("CREATION_DATE")) m.creation_date = c->value;
  if (const OmmField* o = f.find("ORIGINATOR")) m.originator = o->value;
  m.comments = f.comments();
  m.center_name = f.fixed("CENTER_NAME", "EARTH", "SGP4 element sets are Earth-centred");
  m.ref_frame = f.fixed("REF_FRAME", "TEME", "SGP4 mean elements are given in TEME");
  m.time_system = f.fixed("TIME_SYSTEM", "UTC", "SGP4 element set epochs are UTC");
  m.mean_element_theory =
      f.fixed("MEAN_ELEMENT_THEORY", "SGP4", "only SGP4 mean elements are supported (SGP4-XP and others are not)");
  if (f.find("MEAN_MOTION") == nullptr && f.find("SEMI_MAJOR_AXIS") != nullptr) {
    f.fail(*f.find("SEMI_MAJOR_AXIS"), "SGP4 element sets give MEAN_MOTION, not SEMI_MAJOR_AXIS");
  }
  if (f.find("BSTAR") == nullptr && f.find("BTERM") != nullptr) {
    f.fail(*f.find("BTERM"), "SGP4 needs BSTAR (BTERM belongs to SGP4-XP)");
  }

  astro::sgp4::GpElementSet& s = m.elements;
  s.object_name = f.text_or("OBJECT_NAME", "");
  s.object_id = f.text_or("OBJECT_ID", "");
  s.epoch = read_epoch(f);
  s.catalog_number = static_cast<int>(f.integer_or("NORAD_CAT_ID", 0));
  const std::string cls = f.text_or("CLASSIFICATION_TYPE", "U");
  if (cls != "U" && cls != "C" && cls != "S") f.fail(*f.find("CLASSIFICATION_TYPE"), "expected U, C or S");
  s.classification = cls[0];
  s.ephemeris_type = static_cast<int>(f.integer_or("EPHEMERIS_TYPE", 0));
  s.element_set_number = static_cast<int>(f.integer_or("ELEMENT_SET_NO", 0));
  s.rev_at_epoch = f.integer_or("REV_AT_EPOCH", 0);

  astro::sgp4::GpElementsInTleUnits p;
  p.mean_motion_rev_day = f.number("MEAN_MOTION");
  p.eccentricity = f.number("ECCENTRICITY");
  p.inclination_deg = f.number("INCLINATION");
  p.raan_deg = f.number("RA_OF_ASC_NODE");
  p.arg_perigee_deg = f.number("ARG_OF_PERICENTER");
  p.mean_anomaly_deg = f.number("MEAN_ANOMALY");
  p.bstar_per_earth_radius = f.number("BSTAR");
  p.mean_motion_dot_over_2_rev_day2 = f.number("MEAN_MOTION_DOT");
  p.mean_motion_ddot_over_6_rev_day3 = f.number("MEAN_MOTION_DDOT");
  if (const auto v = astro::sgp4::element_range_violation(p)) {
    std::string keyword = v->field;
    for (char& c : keyword) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    f.fail(f.require(keyword), v->message);
  }
  astro::sgp4::set_elements_from_tle_units(s, p);
  return m;
}

}  // namespace dragfleet::ingest
