// libFuzzer target: the JSON state-vector reader (services/ingest/state_vector_reader.hpp).
#include <cstdlib>
#include "services/ingest/state_vector_reader.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dragfleet::fuzz::run_expecting_dragfleet_errors([&] {
    const auto doc = dragfleet::ingest::parse_state_vectors_json(dragfleet::fuzz::as_text(data, size));
    for (const auto& s : doc.states) {
      if (!s.r_m.allFinite() || !s.v_m_s.allFinite()) std::abort();  // documented: non-finite is refused
    }
  });
}
