#include "services/daemon/service.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "services/daemon/api_error.hpp"
#include "services/daemon/api_json.hpp"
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

// A cycle the daemon stopped in (its job now failed "interrupted") gets the run record it never wrote, so that the
// fleet's cycle history and last_cycle say what happened; the plan in force stays.
void record_interrupted_cycles(storage::Database& db, const std::vector<storage::JobRecord>& ended, Metrics& metrics) {
  storage::PlanRepository plans(db);
  storage::FleetRepository fleets(db);
  for (const auto& job : ended) {
    if (job.status != "failed" || !job.fleet_id) continue;
    const auto fleet = fleets.find_fleet_by_id(*job.fleet_id);
    if (!fleet) continue;
    bool recorded = false;  // (once per job)
    for (const auto& r : plans.list_cycle_runs(fleet->id, 20)) recorded = recorded || r.job_id == job.id;
    if (recorded) continue;
    nlohmann::json request;
    try {
      request = stored_json(job.request_json);
    } catch (const std::exception&) {
      continue;  // not a request this service wrote
    }
    if (!request.contains("cycle_epoch_tai_ns") || !request.at("cycle_epoch_tai_ns").is_number_integer()) continue;
    storage::CycleRunRecord run;
    run.fleet_id = fleet->id;
    run.job_id = job.id;
    run.trigger = request.value("trigger", "manual");
    run.cycle_epoch_tai_ns = request.at("cycle_epoch_tai_ns").get<std::int64_t>();
    run.cycle_epoch_utc = request.value("cycle_epoch", "");
    run.status = "failed";
    run.message = job.error.value_or("interrupted: the daemon stopped while the cycle was running");
    if (const auto plan = plans.latest_plan(fleet->id, "cycle")) {
      run.message += " (plan version " + std::to_string(plan->version) + " stays in force)";
    }
    run.details_json = nlohmann::json{{"flags", nlohmann::json::array()}, {"stale", nlohmann::json::array()},
                                      {"interrupted", true}}
                           .dump();
    run.started_at = job.started_at.value_or(job.created_at);
    run.finished_at = job.finished_at.value_or(run.started_at);
    try {
      run.duration_s = std::max(0.0, astro::Epoch::parse_iso8601(run.finished_at) -
                                         astro::Epoch::parse_iso8601(run.started_at));
    } catch (const std::exception&) {
      run.duration_s = 0.0;
    }
    plans.insert_cycle_run(run);
    metrics.observe_cycle(fleet->name, "failed", run.duration_s);
    spdlog::warn("cycle of fleet {} (job {}) was interrupted by the restart: recorded as failed", fleet->name, job.id);
  }
}
}  // namespace

Service::Service(DaemonConfig config, std::shared_ptr<storage::ConnectionPool> pool, std::shared_ptr<const Clock> clock,
                 RunnerRegistry runners)
    : pool_(std::move(pool)),
      clock_(std::move(clock)),
      runners_(std::move(runners)),
      jobs_(*pool_, *clock_, metrics_, config.workers),
      ctx_{std::move(config), *pool_, *clock_, metrics_, jobs_, runners_},
      scheduler_(ctx_),
      reads_(ctx_.config.read_workers, ctx_.config.read_queue_limit) {
  jobs_.set_commit_hook([this] { ctx_.generation.fetch_add(1); });
  jobs_.register_reconciler("cycle", [this](storage::Database& db, const std::vector<storage::JobRecord>& ended) {
    record_interrupted_cycles(db, ended, metrics_);
  });
  register_system_routes(router_, ctx_);
  register_fleet_routes(router_, ctx_);
  register_ephemeris_routes(router_, ctx_);
  register_element_set_routes(router_, ctx_);
  register_plan_routes(router_, ctx_);
  register_maneuver_routes(router_, ctx_);
  register_job_routes(router_, ctx_);
  register_dashboard_routes(router_, ctx_);
  register_close_approach_routes(router_, ctx_);
  register_contact_routes(router_, ctx_);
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
  reads_.stop();  // (the requests already queued are answered first)
  if (!started_) return;
  scheduler_.stop();
  jobs_.stop();
  started_ = false;
}

void Service::handle_async(HttpRequest request, std::function<void(HttpResponse)> done) {
  std::string path;
  std::map<std::string, std::string> query;
  const Route* route = split_target(request.target, path, query) ? router_.match(request.method, path).route : nullptr;
  if (route == nullptr || route->cost == Cost::kLight) return done(handle(request));
  const std::string method = request.method;
  const auto queued_at = std::chrono::steady_clock::now();
  auto task = [this, request = std::move(request), done, queued_at, pattern = route->pattern]() mutable {
    metrics_.set_read_queue(static_cast<std::int64_t>(reads_.depth()), static_cast<std::int64_t>(reads_.queue_limit()));
    HttpResponse response;
    if (std::chrono::steady_clock::now() - queued_at > kMaxQueueWait) {
      // The pool fell this far behind (the machine is loaded): the client is told to come back instead of
      // being served after its patience, or its timeout, ran out.
      response = overloaded();
      metrics_.observe_request(pattern, request.method, response.status, 0.0);
      metrics_.add_overloaded("waited_too_long");
    } else {
      try {
        response = handle(request);
      } catch (...) {  // handle() never throws; this keeps a worker thread alive should that ever change
        response = error_response(500, "internal", "internal error; the request changed nothing (see the daemon log)");
      }
    }
    done(std::move(response));
  };
  if (reads_.try_submit(std::move(task))) {
    metrics_.set_read_queue(static_cast<std::int64_t>(reads_.depth()), static_cast<std::int64_t>(reads_.queue_limit()));
    return;
  }
  HttpResponse busy = overloaded();
  metrics_.observe_request(route->pattern, method, busy.status, 0.0);
  metrics_.add_overloaded("queue_full");
  done(std::move(busy));
}

HttpResponse Service::overloaded() const {
  HttpResponse r = error_response(
      503, "overloaded",
      "the server is busy with its queue of " + std::to_string(reads_.queue_limit()) + " expensive requests; retry shortly",
      {{"queue_limit", reads_.queue_limit()}, {"retry_after_s", 1}});
  r.headers.emplace_back("Retry-After", "1");
  return r;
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
