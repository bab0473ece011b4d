#pragma once
// Element sets used by the TLE and OMM tests, and a helper that rewrites a line's checksum after an edit.
#include <string>

#include "astro/sgp4/tle.hpp"

namespace dragfleet::astro::sgp4::test {

// Vanguard 1, the first case of the verification set (AIAA 2006-6753) and the TEME example of the paper.
inline const std::string kVanguardLine1 = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
inline const std::string kVanguardLine2 = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";

/// The line with column 69 set to its mod-10 checksum.
inline std::string with_checksum(std::string line) {
  line.resize(69, ' ');
  line[68] = static_cast<char>('0' + tle_checksum(line));
  return line;
}

/// The line with columns [first, first + text.size()) (1-based) replaced, checksum rewritten.
inline std::string edited(std::string line, int first, const std::string& text) {
  line.replace(static_cast<std::size_t>(first - 1), text.size(), text);
  return with_checksum(line);
}

}  // namespace dragfleet::astro::sgp4::test
