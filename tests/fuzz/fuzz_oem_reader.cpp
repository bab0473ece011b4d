// libFuzzer target: the CCSDS OEM KVN reader (services/ingest/oem_reader.hpp).
#include <cstdlib>
#include "services/ingest/oem_reader.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dragfleet::fuzz::run_expecting_dragfleet_errors([&] {
    const auto message = dragfleet::ingest::parse_oem(dragfleet::fuzz::as_text(data, size));
    // Documented invariants of an accepted message.
    for (const auto& segment : message.segments) {
      if (segment.metadata.start_time > segment.metadata.stop_time) std::abort();
      for (std::size_t k = 1; k < segment.states.size(); ++k) {
        if (!(segment.states[k - 1].epoch < segment.states[k].epoch)) std::abort();
      }
      for (const auto& s : segment.states) {
        if (!s.r_m.allFinite() || !s.v_m_s.allFinite()) std::abort();
      }
    }
    (void)message.state_count();
    (void)message.covariance_count();
  });
}
