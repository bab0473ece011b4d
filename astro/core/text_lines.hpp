#pragma once
// Line-oriented text for the pure parsers (TLE in astro/sgp4, the OMM KVN reader of services/ingest): blanks
// trimmed, lines split on LF with a CR before it dropped, each line numbered from 1 for error messages.
#include <algorithm>
#include <string_view>
#include <vector>

namespace dragfleet::astro {

/// Without leading and trailing blanks (space, tab, CR, LF).
inline std::string_view trim_blanks(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

struct NumberedLine {
  int number = 0;         //!< 1-based
  std::string_view text;  //!< as written, without its LF
};

/// Every line of the text (a final line without LF included; an empty text has no line).
inline std::vector<NumberedLine> numbered_lines(std::string_view text) {
  std::vector<NumberedLine> out;
  int number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    out.push_back({++number, text.substr(pos, end - pos)});
    pos = end + 1;
  }
  return out;
}

}  // namespace dragfleet::astro
