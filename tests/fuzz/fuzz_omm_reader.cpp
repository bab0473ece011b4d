// libFuzzer target: the CCSDS OMM readers (services/ingest/omm_reader.hpp). The first byte picks the form (its
// value % 3: 0 KVN, 1 XML, 2 CelesTrak/Space-Track JSON; the seeds start with the digit '0', '1' or '2'), the rest
// is the message; every element set accepted is initialised and propagated by SGP4 (fuzz_sgp4_checks.hpp).
#include <vector>

#include "services/ingest/omm_reader.hpp"
#include "tests/fuzz/fuzz_common.hpp"
#include "tests/fuzz/fuzz_sgp4_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto text = dragfleet::fuzz::as_text(data + 1, size - 1);
  return dragfleet::fuzz::run_expecting_dragfleet_errors([&] {
    std::vector<dragfleet::ingest::OmmMessage> messages;
    switch (data[0] % 3) {
      case 0: messages.push_back(dragfleet::ingest::parse_omm_kvn(text)); break;
      case 1: messages = dragfleet::ingest::parse_omm_xml(text); break;
      default: messages = dragfleet::ingest::parse_omm_json(text); break;
    }
    for (const auto& m : messages) dragfleet::fuzz::check_sgp4_outcomes(m.elements);
  });
}
