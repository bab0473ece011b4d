// libFuzzer target: the controllers' options codecs (controller/phasing_options_codec.hpp and
// controller/lqr_options_codec.hpp). The input is read with the daemon's strict JSON reader, decoded with both
// codecs; an accepted document must re-encode to a fixed point (documented: decode gives encode's keys back).
#include <cstdlib>
#include <cstdio>
#include "controller/lqr_options_codec.hpp"
#include "controller/phasing_options_codec.hpp"
#include "services/ingest/strict_json.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dragfleet::controller;
  nlohmann::json doc;
  try {
    doc = dragfleet::ingest::parse_json_strict(dragfleet::fuzz::as_text(data, size));
  } catch (const dragfleet::Error&) {
    return 0;
  }
  dragfleet::fuzz::run_expecting_dragfleet_errors([&] {
    const nlohmann::json once = encode_phasing_options(decode_phasing_options(doc, "fuzz"));
    const nlohmann::json twice = encode_phasing_options(decode_phasing_options(once, "fuzz-reencoded"));
    if (once != twice) {
      std::fprintf(stderr, "phasing options not a fixed point:\n%s\n%s\n", once.dump().c_str(), twice.dump().c_str());
      std::abort();
    }
  });
  dragfleet::fuzz::run_expecting_dragfleet_errors([&] {
    const nlohmann::json once = encode_lqr_options(decode_lqr_options(doc, "fuzz"));
    const nlohmann::json twice = encode_lqr_options(decode_lqr_options(once, "fuzz-reencoded"));
    if (once != twice) {
      std::fprintf(stderr, "lqr options not a fixed point:\n%s\n%s\n", once.dump().c_str(), twice.dump().c_str());
      std::abort();
    }
  });
  return 0;
}
