#include "services/daemon/service.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "services/daemon/api_error.hpp"
#include "services/daemon/api_routes.hpp"
#include "storage/fleet_repository.hpp"
#include "storage/plan_repository.hpp"
#include "storage/token_repository.hpp"

namespace dragfleet::service {

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}
}  // namespace

Service::Service(DaemonConfig config, std::shared_ptr<storage::ConnectionPool> pool, std::shared_ptr<const Clock> clock,
                 RunnerRegistry runners)
    : pool_(std::move(pool)),
      clock_(std::move(clock)),
      runners_(std::move(runners)),
      jobs_(*pool_, *clock_, metrics_, config.workers),
      ctx_{std::move(config), *pool_, *clock_, metrics_, jobs_, runners_},
      scheduler_(ctx_) {
  jobs_.set_commit_hook([this] { ctx_.generation.fetch_add(1); });
  register_system_routes(router_, ctx_);
  register_fleet_routes(router_, ctx_);
  register_ephemeris_routes(router_, ctx_);
  register_plan_routes(router_, ctx_);
  register_maneuver_routes(router_, ctx_);
  register_job_routes(router_, ctx_);
  register_dashboard_routes(router_, ctx_);
  // The last successful cycle per fleet survives restarts in the metrics.
  read_snapshot(ctx_, [&](storage::Database& db) {
    storage::PlanRepository plans(db);
    for (const auto& f : storage::FleetRepository(db).list_fleets()) {
      if (const auto run = plans.last_cycle_run(f.id, std::string("succeeded"))) {
        const astro::Epoch t = astro::Epoch::parse_iso8601(run->finished_at);
        metrics_.set_last_successful_cycle(f.name, (t.mjd_utc() - 40587.0) * 86400.0);
      }
    }
    return 0;
  });
}

Service::~Service() { stop(); }

void Service::start() {
  if (started_) return;
  jobs_.start();
  if (ctx_.config.scheduler_enabled) scheduler_.start();
  started_ = true;
}

void Service::stop() {
  if (!started_) return;
  scheduler_.stop();
  jobs_.stop();
  started_ = false;
}

HttpResponse Service::dispatch(const HttpRequest& request, std::string& route) {
  std::string path;
  std::map<std::string, std::string> query;
  if (!split_target(request.target, path, query)) {
    return error_response(400, "bad_request", "malformed percent-encoding in the request target");
  }
  Router::Match match = router_.match(request.method, path);
  if (match.route == nullptr) {
    if (!match.allowed.empty()) {
      route = "method_not_allowed";
      HttpResponse r = error_response(405, "method_not_allowed",
                                      request.method + " is not allowed on " + path + " (allowed: " + join(match.allowed) + ")",
                                      {{"allowed", match.allowed}});
      r.headers.emplace_back("Allow", join(match.allowed));
      return r;
    }
    route = "unmatched";
    return error_response(404, "not_found", "no such resource: " + path);
  }
  route = match.route->pattern;
  RequestContext rc{request, path, std::move(match.params), std::move(query), std::nullopt, route};
  if (match.route->access != Access::kPublic) {
    const auto token = bearer_token(request);
    if (!token) {
      HttpResponse r = error_response(401, "unauthorized", "missing bearer token (Authorization: Bearer <token>)");
      r.headers.emplace_back("WWW-Authenticate", "Bearer realm=\"dragfleet\"");
      return r;
    }
    const auto record = [&] {
      auto lease = pool_->acquire();  // one indexed SELECT: atomic without a transaction
      return storage::TokenRepository(lease.db()).find_active_by_hash(sha256_hex(*token));
    }();
    if (!record) {
      HttpResponse r = error_response(401, "unauthorized", "unknown or revoked token");
      r.headers.emplace_back("WWW-Authenticate", "Bearer realm=\"dragfleet\", error=\"invalid_token\"");
      return r;
    }
    Principal p{record->id, parse_role(record->role).value_or(Role::kViewer), record->name};
    if (!role_allows(p.role, match.route->access)) {
      const char* needed = match.route->access == Access::kOperate ? "operator" : "uploader or operator";
      return error_response(403, "forbidden",
                            "role " + to_string(p.role) + " may not " + request.method + " " + route + " (needs " +
                                needed + ")",
                            {{"role", to_string(p.role)}});
    }
    rc.principal = p;
  }
  return match.route->handler(rc);
}

HttpResponse Service::handle(const HttpRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string route = "unmatched";
  HttpResponse response;
  try {
    response = dispatch(request, route);
  } catch (const ApiError& e) {
    response = error_response(e.status(), e.code(), e.what(), e.details());
  } catch (const storage::DatabaseBusy& e) {
    spdlog::warn("{} {}: database busy: {}", request.method, request.target, e.what());
    response = error_response(503, "database_busy", "the database is busy, retry shortly");
    response.headers.emplace_back("Retry-After", "1");
  } catch (const storage::ConstraintViolation& e) {
    // Handlers check what they can; a constraint caught here is a concurrent change: the client may retry.
    response = error_response(409, "conflict", std::string("conflicts with the stored state: ") + e.what());
  } catch (const std::exception& e) {
    spdlog::error("{} {}: internal error: {}", request.method, request.target, e.what());
    response = error_response(500, "internal", "internal error; the request changed nothing (see the daemon log)");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  metrics_.observe_request(route, request.method, response.status, seconds);
  return response;
}

}  // namespace dragfleet::service
