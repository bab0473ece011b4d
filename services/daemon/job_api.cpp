// Jobs: status, progress and result; cancel.
#include "services/daemon/api_error.hpp"
#include "services/daemon/api_json.hpp"
#include "services/daemon/api_routes.hpp"
#include "services/daemon/page_cursor.hpp"
#include "storage/job_repository.hpp"

namespace dragfleet::service {

using nlohmann::json;

namespace {

std::int64_t job_id_param(const RequestContext& rc) {
  try {
    std::size_t used = 0;
    const std::int64_t id = std::stoll(rc.param("id"), &used);
    if (used == rc.param("id").size()) return id;
  } catch (const std::exception&) {
  }
  throw_not_found("job '" + rc.param("id") + "'");
}

}  // namespace

void register_job_routes(Router& router, ServiceContext& ctx) {
  router.add("GET", "/api/v1/jobs", Access::kRead, [&ctx](RequestContext& rc) {
    const auto status = rc.query_value("status");
    static const std::set<std::string> kStatuses = {"queued", "running", "succeeded", "failed", "cancelled"};
    if (status && kStatuses.count(*status) == 0) {
      throw_unprocessable("status", "status must be one of queued, running, succeeded, failed, cancelled");
    }
    const PageRequest page = page_request(rc, "jobs", 100, 1000);
    return read_snapshot(ctx, [&](storage::Database& db) {
      json out = {{"jobs", json::array()}, {"queue_depth", ctx.jobs.depth()}, {"running", ctx.jobs.running()}};
      auto jobs = storage::JobRepository(db).list(status, page.limit + 1, page.after);
      out["next_cursor"] = finish_page(jobs, "jobs", page, [](const auto& j) { return j.id; });
      for (const auto& j : jobs) out["jobs"].push_back(job_json(j));
      return json_response(200, out);
    });
  }, Cost::kHeavy);
  router.add("GET", "/api/v1/jobs/{id}", Access::kRead, [&ctx](RequestContext& rc) {
    const std::int64_t id = job_id_param(rc);
    return read_snapshot(ctx, [&](storage::Database& db) {
      const auto j = storage::JobRepository(db).find(id);
      if (!j) throw_not_found("job " + std::to_string(id));
      return json_response(200, job_json(*j));
    });
  });
  router.add("POST", "/api/v1/jobs/{id}/cancel", Access::kOperate, [&ctx](RequestContext& rc) {
    const std::int64_t id = job_id_param(rc);
    const std::string status = write_transaction(ctx, [&](storage::Database& db) {
      storage::JobRepository jobs(db);
      const auto j = jobs.find(id);
      if (!j) throw_not_found("job " + std::to_string(id));
      if (j->status != "queued" && j->status != "running") {
        throw_conflict("job " + std::to_string(id) + " is already " + j->status, {{"status", j->status}});
      }
      return jobs.request_cancel(id, ctx.clock.now_iso());
    });
    ctx.jobs.request_cancel(id);
    return json_response(202, {{"job_id", id}, {"status", status}, {"cancel_requested", true}});
  });
}

}  // namespace dragfleet::service
