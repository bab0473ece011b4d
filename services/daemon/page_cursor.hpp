#pragma once
// Keyset pagination of the list routes: `limit` (items per page) and an opaque `cursor` taken from the previous
// page's `next_cursor` (null on the last page). A cursor names its list and the key of the last item served, so a
// page starts after that item however many rows were added meanwhile (no offsets: nothing is skipped or served
// twice by a concurrent insert). Clients must treat it as opaque: base64url of "<list>:<key>".
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "services/daemon/router.hpp"

namespace dragfleet::service {

struct PageRequest {
  std::int64_t limit = 50;
  std::optional<std::int64_t> after;  //!< key of the last item of the previous page
};

/// `limit` in [1, max_limit] (422 naming it otherwise) and `cursor` (400 invalid_cursor if it was not made by
/// encode_cursor for this `list`).
PageRequest page_request(const RequestContext& rc, std::string_view list, std::int64_t default_limit,
                         std::int64_t max_limit);

std::string encode_cursor(std::string_view list, std::int64_t key);

/// Throws the 400 invalid_cursor answer for `list`.
[[noreturn]] void refuse_cursor(std::string_view list);

/// The page's `next_cursor`: null when `fetched` (the repository was asked for limit + 1 rows) shows no more rows.
nlohmann::json next_cursor(std::string_view list, const PageRequest& page, std::size_t fetched,
                           std::int64_t last_key_served);

/// Ends a page read with limit + 1 rows: drops the extra row and returns the page's `next_cursor`, made from
/// key_of(last row served).
template <class Row, class KeyOf>
nlohmann::json finish_page(std::vector<Row>& rows, std::string_view list, const PageRequest& page, KeyOf key_of) {
  const std::size_t fetched = rows.size();
  if (fetched > static_cast<std::size_t>(page.limit)) rows.resize(static_cast<std::size_t>(page.limit));
  return next_cursor(list, page, fetched, rows.empty() ? 0 : key_of(rows.back()));
}

/// A page of a short list read whole in its own order (fleets and satellites by name; nothing is ever deleted from
/// them): the rows after the one whose key_of() is page.after, at most page.limit of them, and the page's
/// `next_cursor`. A cursor naming no row of the list is refused as any foreign cursor (400 invalid_cursor).
template <class Row, class KeyOf>
nlohmann::json page_of_list(std::vector<Row>& rows, std::string_view list, const PageRequest& page, KeyOf key_of) {
  if (page.after) {
    std::size_t k = 0;
    while (k < rows.size() && key_of(rows[k]) != *page.after) ++k;
    if (k == rows.size()) refuse_cursor(list);
    rows.erase(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(k + 1));
  }
  return finish_page(rows, list, page, key_of);
}

}  // namespace dragfleet::service
