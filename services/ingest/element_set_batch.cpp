#include "services/ingest/element_set_batch.hpp"

#include <cmath>
#include <cstdio>
#include <cctype>

#include "astro/core/constants.hpp"
#include "astro/frames/frame.hpp"
#include "astro/sgp4/sgp4_propagator.hpp"
#include "astro/sgp4/tle.hpp"
#include "services/ingest/omm_reader.hpp"
#include "services/ingest/reference_frame.hpp"
#include "services/ingest/strict_json.hpp"

namespace dragfleet::ingest {

namespace sgp4 = astro::sgp4;

ElementSetError::ElementSetError(int index, std::string field, int line, int first_column, int last_column,
                                 const std::string& what)
    : ParseError(what), index_(index), field_(std::move(field)), line_(line), first_column_(first_column),
      last_column_(last_column) {}

namespace {

constexpr int kTleColumns = 69;

std::string set_label(int index) { return "element set " + std::to_string(index + 1); }

struct TextLine {
  std::string_view text;
  int number = 0;
};

std::vector<TextLine> lines_of(std::string_view text) {
  std::vector<TextLine> out;
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++number;
    if (line.find_first_not_of(" \t") != std::string_view::npos) out.push_back({line, number});
    if (end == text.size()) break;
    pos = end + 1;
  }
  return out;
}

bool is_tle_line(std::string_view l, char number) { return l.size() >= 2 && l[0] == number && l[1] == ' '; }

// The text split into sets the way astro::sgp4::parse_tle_text reads it (a line that is not "1 ..." before a line
// 1 is the set's name), each parsed alone so that its text and index are known.
std::vector<IncomingElementSet> parse_tle_sets(std::string_view body) {
  const std::vector<TextLine> lines = lines_of(body);
  std::vector<IncomingElementSet> out;
  std::size_t k = 0;
  while (k < lines.size()) {
    const int index = static_cast<int>(out.size());
    IncomingElementSet in;
    in.format = "tle";
    in.first_line = lines[k].number;
    std::string_view name;
    if (!is_tle_line(lines[k].text, '1')) name = lines[k++].text;
    if (k + 1 >= lines.size() || !is_tle_line(lines[k + 1].text, '2')) {
      const int at = k < lines.size() ? lines[k].number : lines.back().number;
      throw ElementSetError(index, "line", at, 1, kTleColumns,
                            set_label(index) + " (line " + std::to_string(at) +
                                "): incomplete, expected a line 1 followed by a line 2");
    }
    try {
      in.elements = sgp4::parse_tle_lines(name, lines[k].text, lines[k + 1].text, {}, in.first_line);
    } catch (const sgp4::TleParseError& e) {
      throw ElementSetError(index, e.field(), e.text_line(), e.first_column(), e.last_column(),
                            set_label(index) + ": " + e.what());
    }
    for (std::size_t j = name.empty() ? k : k - 1; j <= k + 1; ++j) {
      in.raw_text += std::string(lines[j].text) + "\n";
    }
    out.push_back(std::move(in));
    k += 2;
  }
  return out;
}

ElementSetError omm_error(int index, const OmmParseError& e) {
  return ElementSetError(index, e.keyword(), e.line(), 0, 0, (index >= 0 ? set_label(index) + ": " : "") + e.what());
}

// The <omm> elements of an XML document as text (with or without a namespace prefix), in document order; empty if
// they cannot be told apart simply (then every set keeps the whole document as its text). A plain scan, not a
// regular expression: bodies may be megabytes.
std::vector<std::string> omm_elements(const std::string& body) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while ((pos = body.find('<', pos)) != std::string::npos) {
    std::size_t name_end = pos + 1;
    while (name_end < body.size() && (std::isalnum(static_cast<unsigned char>(body[name_end])) != 0 ||
                                      body[name_end] == '_' || body[name_end] == ':' || body[name_end] == '.' ||
                                      body[name_end] == '-')) {
      ++name_end;
    }
    const std::string name = body.substr(pos + 1, name_end - pos - 1);
    const bool omm = name == "omm" || (name.size() > 4 && name.compare(name.size() - 4, 4, ":omm") == 0);
    const bool tag_ends = name_end < body.size() &&
                          (body[name_end] == '>' || std::isspace(static_cast<unsigned char>(body[name_end])) != 0);
    if (!omm || !tag_ends) {
      pos = name_end;
      continue;
    }
    const std::string close = "</" + name;
    std::size_t end = body.find(close, name_end);
    if (end == std::string::npos) return {};
    end = body.find('>', end);
    if (end == std::string::npos) return {};
    out.push_back(body.substr(pos, end + 1 - pos));
    pos = end + 1;
  }
  return out;
}

}  // namespace

std::string element_set_format(std::string_view media_type, std::string_view body) {
  const std::size_t first = body.find_first_not_of(" \t\r\n");
  const bool kvn = first != std::string_view::npos && body.substr(first).rfind("CCSDS_OMM_VERS", 0) == 0;
  if (media_type == "text/plain") return kvn ? "omm_kvn" : "tle";
  if (media_type == "application/ccsds-omm" || media_type == "application/x-ccsds-omm") return "omm_kvn";
  if (media_type == "application/xml" || media_type == "text/xml" || media_type == "application/ccsds-omm+xml") {
    return "omm_xml";
  }
  if (media_type == "application/json") return "omm_json";
  return "";
}

std::vector<IncomingElementSet> parse_element_sets(std::string_view body, const std::string& format) {
  std::vector<IncomingElementSet> out;
  if (format == "tle") {
    out = parse_tle_sets(body);
  } else if (format == "omm_kvn") {
    try {
      out.push_back({parse_omm_kvn(body).elements, format, std::string(body), 1});
    } catch (const OmmParseError& e) {
      throw omm_error(0, e);
    }
  } else if (format == "omm_xml") {
    std::vector<OmmMessage> messages;
    try {
      messages = parse_omm_xml(body);
    } catch (const OmmParseError& e) {
      throw omm_error(-1, e);
    }
    const std::string text(body);
    const std::vector<std::string> parts = omm_elements(text);
    for (std::size_t k = 0; k < messages.size(); ++k) {
      out.push_back({messages[k].elements, format, parts.size() == messages.size() ? parts[k] : text, 0});
    }
  } else if (format == "omm_json") {
    const nlohmann::json doc = parse_json_strict(body);
    std::vector<OmmMessage> messages;
    try {
      messages = parse_omm_json(body);
    } catch (const OmmParseError& e) {
      // The reader's message names the element set ("element set 3: ..."); its index is not kept apart.
      throw ElementSetError(-1, e.keyword(), 0, 0, 0, e.what());
    }
    for (std::size_t k = 0; k < messages.size(); ++k) {
      out.push_back({messages[k].elements, format, doc.is_array() ? doc[k].dump() : doc.dump(), 0});
    }
  } else {
    throw ElementSetError(-1, "format", 0, 0, 0, "unknown element-set format '" + format + "'");
  }
  if (out.empty()) throw ElementSetError(-1, "body", 0, 0, 0, "the body holds no element set");
  return out;
}

std::vector<ElementSetState> element_set_states(const sgp4::GpElementSet& set, int index,
                                                const ElementSetStateGrid& grid, const StateLimits& limits,
                                                const astro::Epoch& now) {
  const std::string label = set_label(index) + " (catalogue number " + std::to_string(set.catalog_number) + ")";
  if (!(grid.step_s > 0.0)) throw InvalidArgument("element_set_states: step_s must be > 0");
  if (auto reason = implausible_epoch(set.epoch, now, limits)) {
    throw ElementSetError(index, "epoch", 0, 0, 0, label + ": " + *reason);
  }
  const double age_s = now - set.epoch;
  if (age_s > limits.max_element_set_age_s) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "epoch %s is %.0f days before the server's clock, beyond the limit of %.0f days "
                  "(a two-digit year of another century?)",
                  set.epoch.to_iso8601_utc(6).c_str(), age_s / astro::constants::kSecondsPerDay,
                  limits.max_element_set_age_s / astro::constants::kSecondsPerDay);
    throw ElementSetError(index, "epoch", 0, 0, 0, label + ": " + buf);
  }
  const sgp4::Sgp4Propagator propagator(set);
  const double period_s = 2.0 * astro::constants::kPi / set.mean_motion_rad_s;
  const std::shared_ptr<const astro::EarthOrientation> earth = astro::EarthOrientation::standard();
  std::vector<ElementSetState> out;
  for (int k = 0; k == 0 || k * grid.step_s < period_s - 1e-6; ++k) {
    const double tsince_min = k * grid.step_s / 60.0;
    const sgp4::TemeState teme = propagator.propagate_minutes(tsince_min);
    if (!teme.ok()) {
      throw ElementSetError(index, "sgp4", 0, 0, 0,
                            label + ": SGP4 error code " + std::to_string(sgp4::code(teme.status)) + " (" +
                                std::string(sgp4::to_string(teme.status)) + ") at " + std::to_string(tsince_min) +
                                " min after the epoch");
    }
    // The same conversion as every TEME state of the ingest and `dragfleet tle propagate --frame gcrf`.
    const EciState gcrf = to_eci(astro::Frame::kTeme, teme.epoch, teme.r_teme_m, teme.v_teme_m_s, *earth);
    if (auto reason = implausible_state(gcrf.r_eci_m, gcrf.v_eci_m_s, limits)) {
      throw ElementSetError(index, "state", 0, 0, 0,
                            label + ": the SGP4 state " + std::to_string(tsince_min) + " min after the epoch: " +
                                *reason);
    }
    out.push_back({tsince_min, teme.epoch, gcrf.r_eci_m, gcrf.v_eci_m_s});
  }
  return out;
}

}  // namespace dragfleet::ingest
