#pragma once
// Rendered answers of expensive GET routes, kept while what they were computed from is unchanged. Each entry
// carries a stamp of its inputs (the database generation, or the id of the fleet's newest plan for answers that
// depend only on stored plans); a lookup with another stamp misses, so a new plan, cycle or OD is visible at once.
// Bounded by entries and by bytes, least recently used evicted first: a client cannot grow the daemon's memory by
// varying its queries.
#include <cstddef>
#include <cstdint>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include "services/daemon/http_message.hpp"

namespace dragfleet::service {

class ResponseCache {
 public:
  ResponseCache(std::size_t max_entries, std::size_t max_bytes);

  /// The answer stored under `key` if it was computed with this stamp.
  std::optional<HttpResponse> find(const std::string& key, std::uint64_t stamp);
  /// Keeps a copy (an answer larger than a quarter of the byte bound is not kept).
  void store(const std::string& key, std::uint64_t stamp, const HttpResponse& response);

  std::size_t size() const;
  std::size_t bytes() const;

 private:
  struct Entry {
    std::string key;
    std::uint64_t stamp = 0;
    HttpResponse response;
    std::size_t bytes = 0;
  };
  void evict_until_fits(std::size_t incoming);

  const std::size_t max_entries_;
  const std::size_t max_bytes_;
  mutable std::mutex mutex_;
  std::list<Entry> order_;  //!< most recently used first
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
  std::size_t bytes_ = 0;
};

}  // namespace dragfleet::service
