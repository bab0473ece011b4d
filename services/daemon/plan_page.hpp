#pragma once
// A page of a fleet's stored plans, newest first (keyset cursor on the plan version, services/daemon/page_cursor.hpp),
// as the plan list routes serve it: {"fleet", "plans": [...], "next_cursor"}. Stored plans never change, so the whole
// answer is rendered once per fleet, limit and cursor until the fleet's next plan.
#include <cstdint>
#include <functional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "services/daemon/response_cache.hpp"
#include "services/daemon/router.hpp"
#include "services/daemon/service_context.hpp"
#include "storage/plan_repository.hpp"

namespace dragfleet::service {

/// Appends what the route shows of `plan` to `items` (or nothing, to leave it out of the page).
using PlanItemRenderer =
    std::function<void(storage::PlanRepository& plans, const storage::PlanRecord& plan, nlohmann::json& items)>;

/// `list` names the cursor's list; `limit` defaults to default_limit, at most 1000.
HttpResponse cached_plan_page(ServiceContext& ctx, ResponseCache& cache, RequestContext& rc, std::string_view list,
                              std::int64_t default_limit, const PlanItemRenderer& render);

}  // namespace dragfleet::service
