#pragma once
// Shared by the libFuzzer targets: the documented exceptions of a reader (dragfleet::Error and its subclasses,
// InvalidArgument, ParseError, ...) are the expected outcome of bad input and are swallowed; anything else escapes,
// and libFuzzer reports it (uncaught exception -> abort), like a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include "astro/core/errors.hpp"

namespace dragfleet::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

template <class F>
int run_expecting_dragfleet_errors(F&& f) {
  try {
    f();
  } catch (const dragfleet::Error&) {
    // a documented refusal of the input
  }
  return 0;
}

}  // namespace dragfleet::fuzz
