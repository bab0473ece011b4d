#include "storage/epoch_codec.hpp"

namespace dragfleet::storage {

std::int64_t to_tai_ns(const astro::Epoch& epoch) { return epoch.to_tai_nanoseconds(); }

astro::Epoch from_tai_ns(std::int64_t tai_ns) { return astro::Epoch::from_tai_nanoseconds(tai_ns); }

}  // namespace dragfleet::storage
