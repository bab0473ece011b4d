// OMM in KVN (CCSDS 502.0-B-3 Sec. 4 and 6): "KEYWORD = value [unit]", COMMENT and blank lines.
#include "services/ingest/omm_reader.hpp"

namespace dragfleet::ingest {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

OmmMessage parse_omm_kvn(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<OmmField> fields;
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    ++number;
    const std::string_view line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    if (!line.empty()) {
      if (line == "COMMENT" || line.rfind("COMMENT ", 0) == 0 || line.rfind("COMMENT\t", 0) == 0) {
        if (fields.empty()) throw OmmParseError(number, "COMMENT", "an OMM starts with CCSDS_OMM_VERS");
        fields.push_back({"COMMENT", std::string(trim(line.substr(7))), number});
      } else {
        const std::size_t eq = line.find('=');
        if (eq == std::string_view::npos) {
          throw OmmParseError(number, "", "expected KEYWORD = value, found '" + std::string(line.substr(0, 80)) + "'");
        }
        const std::string keyword(trim(line.substr(0, eq)));
        std::string_view value = trim(line.substr(eq + 1));
        // A trailing unit "[rev/day]" is informative (the standard fixes each keyword's unit).
        if (!value.empty() && value.back() == ']') {
          const std::size_t open = value.rfind('[');
          if (open == std::string_view::npos) throw OmmParseError(number, keyword, "unit without '['");
          value = trim(value.substr(0, open));
        }
        if (fields.empty() && keyword != "CCSDS_OMM_VERS") {
          throw OmmParseError(number, keyword, "an OMM starts with CCSDS_OMM_VERS");
        }
        fields.push_back({keyword, std::string(value), number});
      }
    }
    if (end == text.size()) break;
  }
  if (fields.empty()) throw OmmParseError(0, "CCSDS_OMM_VERS", "empty message");
  return build_omm(fields, false);
}

}  // namespace dragfleet::ingest
