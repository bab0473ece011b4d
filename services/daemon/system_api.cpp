// Liveness, Prometheus metrics, the OpenAPI document.
#include "astro/frames/earth_orientation.hpp"
#include "services/daemon/api_error.hpp"
#include "services/daemon/api_routes.hpp"
#include "services/daemon/openapi_document.hpp"
#include "storage/migrations.hpp"

namespace dragfleet::service {

using nlohmann::json;

namespace {
/// The Earth orientation in force: theory, EOP file and its span (operators replace the file before it ends).
json earth_orientation_json() {
  const auto earth = astro::EarthOrientation::standard();
  json j = {{"model", earth->description()}};
  if (const astro::EopTable* t = earth->table()) {
    j["eop_file"] = t->source_name();
    j["first_epoch"] = t->first_epoch().to_iso8601_utc(0);
    j["last_epoch"] = t->last_epoch().to_iso8601_utc(0);
    const auto predicted = t->first_predicted_epoch();
    j["predicted_from"] = predicted ? json(predicted->to_iso8601_utc(0)) : json(nullptr);
  }
  return j;
}
}  // namespace

void register_system_routes(Router& router, ServiceContext& ctx) {
  router.add("GET", "/healthz", Access::kPublic, [&ctx](RequestContext&) {
    const double uptime =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.started_at).count();
    json runners = json::object();
    for (const auto& [what, name] : ctx.runners.wired()) runners[what] = name;
    try {
      const int version = read_snapshot(ctx, [](storage::Database& db) { return storage::current_schema_version(db); });
      const auto reads = ctx.metrics.read_queue();
      json read_pool = {{"workers", ctx.config.read_workers},
                        {"queue_limit", ctx.config.read_queue_limit},
                        {"queue_depth", reads.depth},
                        {"overloaded_total", reads.overloaded}};
      return json_response(200, {{"status", "ok"},
                                 {"database", "ok"},
                                 {"schema_version", version},
                                 {"uptime_s", uptime},
                                 {"runners", runners},
                                 {"test_double_runners", ctx.config.test_double_runners},
                                 {"job_queue_depth", ctx.jobs.depth()},
                                 {"read_pool", read_pool},
                                 {"earth_orientation", earth_orientation_json()}});
    } catch (const std::exception& e) {
      return error_response(503, "database_unavailable", std::string("database check failed: ") + e.what());
    }
  });
  router.add("GET", "/metrics", Access::kPublic, [&ctx](RequestContext&) {
    HttpResponse r;
    r.content_type = "text/plain; version=0.0.4; charset=utf-8";
    r.body = ctx.metrics.render();
    return r;
  });
  router.add("GET", "/api/v1/openapi.json", Access::kPublic, [](RequestContext&) {
    HttpResponse r;
    r.body = std::string(openapi_document());
    return r;
  });
}

}  // namespace dragfleet::service
