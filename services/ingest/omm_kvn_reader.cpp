// OMM in KVN (CCSDS 502.0-B-3 Sec. 4 and 6): "KEYWORD = value [unit]", COMMENT and blank lines.
#include "astro/core/text_lines.hpp"
#include "services/ingest/omm_reader.hpp"

namespace dragfleet::ingest {

OmmMessage parse_omm_kvn(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  using astro::trim_blanks;
  std::vector<OmmField> fields;
  for (const astro::NumberedLine& numbered : astro::numbered_lines(text)) {
    const int number = numbered.number;
    const std::string_view line = trim_blanks(numbered.text);
    if (!line.empty()) {
      if (line == "COMMENT" || line.rfind("COMMENT ", 0) == 0 || line.rfind("COMMENT\t", 0) == 0) {
        if (fields.empty()) throw OmmParseError(number, "COMMENT", "an OMM starts with CCSDS_OMM_VERS");
        fields.push_back({"COMMENT", std::string(trim_blanks(line.substr(7))), number});
      } else {
        const std::size_t eq = line.find('=');
        if (eq == std::string_view::npos) {
          throw OmmParseError(number, "", "expected KEYWORD = value, found '" + std::string(line.substr(0, 80)) + "'");
        }
        const std::string keyword(trim_blanks(line.substr(0, eq)));
        std::string_view value = trim_blanks(line.substr(eq + 1));
        // A trailing unit "[rev/day]" is informative (the standard fixes each keyword's unit).
        if (!value.empty() && value.back() == ']') {
          const std::size_t open = value.rfind('[');
          if (open == std::string_view::npos) throw OmmParseError(number, keyword, "unit without '['");
          value = trim_blanks(value.substr(0, open));
        }
        if (fields.empty() && keyword != "CCSDS_OMM_VERS") {
          throw OmmParseError(number, keyword, "an OMM starts with CCSDS_OMM_VERS");
        }
        fields.push_back({keyword, std::string(value), number});
      }
    }
  }
  if (fields.empty()) throw OmmParseError(0, "CCSDS_OMM_VERS", "empty message");
  return build_omm(fields, false);
}

}  // namespace dragfleet::ingest
