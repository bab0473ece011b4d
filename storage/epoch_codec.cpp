#include "storage/epoch_codec.hpp"

#include <cmath>

namespace dragfleet::storage {

namespace {
constexpr std::int64_t kNsPerSecond = 1'000'000'000;
}

std::int64_t to_tai_ns(const astro::Epoch& epoch) {
  // Split into whole seconds and a fraction without going through one large double (which would keep only
  // ~0.1 us at 1e9 s): the difference to the whole-second epoch is small and therefore precise.
  const double approx_s = epoch - astro::Epoch();
  std::int64_t whole = static_cast<std::int64_t>(std::floor(approx_s));
  double frac = epoch - astro::Epoch::from_tai_seconds_since_j2000(static_cast<double>(whole));
  while (frac < 0.0) {
    --whole;
    frac += 1.0;
  }
  while (frac >= 1.0) {
    ++whole;
    frac -= 1.0;
  }
  return whole * kNsPerSecond + std::llround(frac * 1e9);
}

astro::Epoch from_tai_ns(std::int64_t tai_ns) { return astro::Epoch::from_tai_nanoseconds(tai_ns); }

}  // namespace dragfleet::storage
