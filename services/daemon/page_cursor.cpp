#include "services/daemon/page_cursor.hpp"

#include <array>

#include "services/daemon/api_error.hpp"
#include "services/daemon/api_routes.hpp"

namespace dragfleet::service {

namespace {

constexpr std::string_view kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

std::string base64url(std::string_view in) {
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : in) {
    acc = (acc << 8) | static_cast<unsigned char>(c);
    bits += 8;
    while (bits >= 6) {
      bits -= 6;
      out.push_back(kAlphabet[(acc >> bits) & 63u]);
    }
  }
  if (bits > 0) out.push_back(kAlphabet[(acc << (6 - bits)) & 63u]);
  return out;
}

std::optional<std::string> from_base64url(std::string_view in) {
  std::array<int, 256> value{};
  value.fill(-1);
  for (std::size_t k = 0; k < kAlphabet.size(); ++k) value[static_cast<unsigned char>(kAlphabet[k])] = static_cast<int>(k);
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : in) {
    const int v = value[static_cast<unsigned char>(c)];
    if (v < 0) return std::nullopt;
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xffu));
    }
  }
  return out;
}

[[noreturn]] void invalid_cursor(std::string_view list) { refuse_cursor(list); }

}  // namespace

void refuse_cursor(std::string_view list) {
  throw ApiError(400, "invalid_cursor",
                 "cursor is not one this server gave for the " + std::string(list) +
                     " list: pass the next_cursor of the previous page unchanged, or no cursor for the first page",
                 {{"parameter", "cursor"}});
}

PageRequest page_request(const RequestContext& rc, std::string_view list, std::int64_t default_limit,
                         std::int64_t max_limit) {
  PageRequest page;
  page.limit = integer_query(rc, "limit", default_limit, max_limit);
  const auto cursor = rc.query_value("cursor");
  if (!cursor) return page;
  if (cursor->empty() || cursor->size() > 128) invalid_cursor(list);
  const auto text = from_base64url(*cursor);
  const std::string prefix = std::string(list) + ':';
  if (!text || text->rfind(prefix, 0) != 0) invalid_cursor(list);
  const std::string key = text->substr(prefix.size());
  try {
    std::size_t used = 0;
    page.after = std::stoll(key, &used);
    if (used != key.size() || key.empty()) invalid_cursor(list);
  } catch (const std::logic_error&) {  // std::invalid_argument, std::out_of_range
    invalid_cursor(list);
  }
  return page;
}

std::string encode_cursor(std::string_view list, std::int64_t key) {
  return base64url(std::string(list) + ':' + std::to_string(key));
}

nlohmann::json next_cursor(std::string_view list, const PageRequest& page, std::size_t fetched,
                           std::int64_t last_key_served) {
  if (static_cast<std::int64_t>(fetched) <= page.limit) return nullptr;
  return encode_cursor(list, last_key_served);
}

}  // namespace dragfleet::service
