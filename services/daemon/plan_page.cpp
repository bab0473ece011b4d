#include "services/daemon/plan_page.hpp"

#include "services/daemon/api_error.hpp"
#include "services/daemon/api_routes.hpp"
#include "services/daemon/page_cursor.hpp"

namespace dragfleet::service {

namespace {
/// Items per page of the list routes at most (a page is one read transaction: its work stays bounded).
constexpr std::int64_t kMaxPage = 1000;
}  // namespace

HttpResponse cached_plan_page(ServiceContext& ctx, ResponseCache& cache, RequestContext& rc, std::string_view list,
                              std::int64_t default_limit, const PlanItemRenderer& render) {
  const PageRequest page = page_request(rc, list, default_limit, kMaxPage);
  return read_snapshot(ctx, [&](storage::Database& db) {
    const auto f = fleet_or_404(db, rc.param("fleet"));
    storage::PlanRepository plans(db);
    const auto stamp = static_cast<std::uint64_t>(plans.latest_plan_id(f.id));
    const std::string key = std::to_string(f.id) + '\x1f' + std::to_string(page.limit) + '\x1f' +
                            (page.after ? std::to_string(*page.after) : std::string());
    if (auto hit = cache.find(key, stamp)) return *hit;
    auto rows = plans.list_plans(f.id, page.limit + 1, page.after);
    nlohmann::json out = {{"fleet", f.name}, {"plans", nlohmann::json::array()}};
    out["next_cursor"] = finish_page(rows, list, page, [](const auto& p) { return p.version; });
    for (const auto& p : rows) render(plans, p, out["plans"]);
    HttpResponse r = json_response(200, out);
    cache.store(key, stamp, r);
    return r;
  });
}

}  // namespace dragfleet::service
