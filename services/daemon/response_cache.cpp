#include "services/daemon/response_cache.hpp"

namespace dragfleet::service {

namespace {
std::size_t size_of(const std::string& key, const HttpResponse& r) {
  std::size_t n = key.size() + r.body.size() + r.content_type.size();
  for (const auto& [name, value] : r.headers) n += name.size() + value.size();
  return n;
}
}  // namespace

ResponseCache::ResponseCache(std::size_t max_entries, std::size_t max_bytes)
    : max_entries_(max_entries), max_bytes_(max_bytes) {}

std::optional<HttpResponse> ResponseCache::find(const std::string& key, std::uint64_t stamp) {
  std::lock_guard lock(mutex_);
  const auto it = index_.find(key);
  if (it == index_.end() || it->second->stamp != stamp) return std::nullopt;
  order_.splice(order_.begin(), order_, it->second);
  return it->second->response;
}

void ResponseCache::store(const std::string& key, std::uint64_t stamp, const HttpResponse& response) {
  const std::size_t bytes = size_of(key, response);
  if (bytes > max_bytes_ / 4) return;
  std::lock_guard lock(mutex_);
  if (const auto it = index_.find(key); it != index_.end()) {
    bytes_ -= it->second->bytes;
    order_.erase(it->second);
    index_.erase(it);
  }
  evict_until_fits(bytes);
  order_.push_front(Entry{key, stamp, response, bytes});
  index_[key] = order_.begin();
  bytes_ += bytes;
}

void ResponseCache::evict_until_fits(std::size_t incoming) {
  while (!order_.empty() && (order_.size() >= max_entries_ || bytes_ + incoming > max_bytes_)) {
    bytes_ -= order_.back().bytes;
    index_.erase(order_.back().key);
    order_.pop_back();
  }
}

std::size_t ResponseCache::size() const {
  std::lock_guard lock(mutex_);
  return order_.size();
}

std::size_t ResponseCache::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}

}  // namespace dragfleet::service
