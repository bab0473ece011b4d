// libFuzzer target: the daemon's strict JSON reader (services/ingest/strict_json.hpp), whole DOM and a tight
// nesting limit; an accepted document must dump and re-read to the same value.
#include <cstdlib>
#include <string>
#include "services/ingest/strict_json.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dragfleet::ingest;
  const std::string_view text = dragfleet::fuzz::as_text(data, size);
  dragfleet::fuzz::run_expecting_dragfleet_errors([&] {
    const nlohmann::json doc = parse_json_strict(text);
    const nlohmann::json again = parse_json_strict(doc.dump());
    if (again != doc) std::abort();
  });
  dragfleet::fuzz::run_expecting_dragfleet_errors([&] {
    JsonLimits limits;
    limits.max_depth = 4;
    (void)parse_json_strict(text, limits);
  });
  (void)json_pointer_segment(text);
  return 0;
}
