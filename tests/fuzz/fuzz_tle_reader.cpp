// libFuzzer target: the TLE text reader (astro/sgp4/tle.hpp, two- and three-line forms, checksums, Alpha-5) and
// SGP4 initialisation and propagation of every element set it accepts.
#include <cstdlib>

#include "astro/sgp4/tle.hpp"
#include "tests/fuzz/fuzz_common.hpp"
#include "tests/fuzz/fuzz_sgp4_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = dragfleet::fuzz::as_text(data, size);
  for (const bool verify : {true, false}) {
    dragfleet::fuzz::run_expecting_dragfleet_errors([&] {
      dragfleet::astro::sgp4::TleParseOptions options;
      options.verify_checksum = verify;
      for (const auto& elements : dragfleet::astro::sgp4::parse_tle_text(text, options)) {
        if (elements.catalog_number < 0 || elements.catalog_number > 339999) std::abort();
        dragfleet::fuzz::check_sgp4_outcomes(elements);
      }
    });
  }
  return 0;
}
