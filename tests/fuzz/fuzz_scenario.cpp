// libFuzzer target: the scenario reader (sim/scenario.hpp, parse_scenario) -- parse only, nothing is simulated.
#include "sim/scenario.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dragfleet::fuzz::run_expecting_dragfleet_errors([&] {
    const auto scenario = dragfleet::sim::parse_scenario(dragfleet::fuzz::as_text(data, size), "fuzz");
    (void)dragfleet::sim::truth_atmosphere_spec(scenario);
  });
}
