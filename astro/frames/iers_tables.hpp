#pragma once
// The IERS tables compiled into the library (cmake/embed_text.cmake turns data/iers/*.txt into these constants;
// provenance in data/PROVENANCE.md). Parsed once, on first use, by the series readers of this area.
#include <string_view>

namespace dragfleet::astro::iers_data {

extern const std::string_view kTab52a;        //!< IERS Conventions 2010 Table 5.2a: X of the CIP
extern const std::string_view kTab52b;        //!< Table 5.2b: Y of the CIP
extern const std::string_view kTab52d;        //!< Table 5.2d: s + XY/2
extern const std::string_view kIau1980Nutation;  //!< IERS Conventions 1996 Table 5.1: IAU 1980 nutation

}  // namespace dragfleet::astro::iers_data
