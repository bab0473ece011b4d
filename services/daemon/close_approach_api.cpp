// GET /api/v1/fleets/{fleet}/close-approaches: the close-approach screening of the fleet's cycle plans (issue 24;
// controller/plan_screening.hpp), newest plan first, a page of plans at a time. Each item is one plan's screening:
// its threshold and span, the encounters below the threshold (pair, time of closest approach, distance and its
// radial / along-track / cross-track components) and the closest approach of every pair. Plans made without
// screening (another runner, screening off) are left out.
#include "services/daemon/api_json.hpp"
#include "services/daemon/api_routes.hpp"
#include "services/daemon/plan_page.hpp"
#include "storage/plan_repository.hpp"

namespace dragfleet::service {

using nlohmann::json;

namespace {

/// Only the cycle plans with a screening are shown (services/daemon/plan_page.hpp: rendered once per plan).
HttpResponse list_close_approaches(ServiceContext& ctx, ResponseCache& cache, RequestContext& rc) {
  return cached_plan_page(ctx, cache, rc, "close-approaches", 20,
                          [](storage::PlanRepository&, const storage::PlanRecord& p, json& items) {
                            if (p.kind != "cycle") return;
                            const json details = stored_json(p.outputs_json).value("details", json::object());
                            if (!details.is_object() || !details.contains("close_approaches")) return;
                            json item = details.at("close_approaches");
                            if (!item.is_object()) return;
                            item["plan_version"] = p.version;
                            item["cycle_epoch"] = iso_of_tai_ns(p.cycle_epoch_tai_ns);
                            items.push_back(std::move(item));
                          });
}

}  // namespace

void register_close_approach_routes(Router& router, ServiceContext& ctx) {
  auto cache = std::make_shared<ResponseCache>(128, 16u << 20);
  router.add("GET", "/api/v1/fleets/{fleet}/close-approaches", Access::kRead,
             [&ctx, cache](RequestContext& rc) { return list_close_approaches(ctx, *cache, rc); }, Cost::kHeavy);
}

}  // namespace dragfleet::service
