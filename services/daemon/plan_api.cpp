// Cycles (run now, history), plans (every version kept, with its inputs), command schedules (JSON or CSV for
// the upload tools), acknowledgements, and what the plan in force predicts (relative state, control authority,
// phasing time; a proposed slot plan can be evaluated without committing it).
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "services/daemon/api_error.hpp"
#include "services/daemon/api_json.hpp"
#include "services/daemon/api_routes.hpp"
#include "services/daemon/cycle_executor.hpp"
#include "services/daemon/json_io.hpp"
#include "services/daemon/page_cursor.hpp"
#include "services/daemon/plan_page.hpp"
#include "services/daemon/response_cache.hpp"
#include "storage/epoch_codec.hpp"

namespace dragfleet::service {

using nlohmann::json;

namespace {

HttpResponse post_cycle(ServiceContext& ctx, CycleExecutor& cycles, RequestContext& rc) {
  const json body = parse_json_object_body(rc.request, true);
  reject_unknown_keys(body, {"cycle_epoch"}, "");
  const astro::Epoch now = ctx.clock.now();
  const astro::Epoch epoch = optional_epoch(body, "cycle_epoch", "").value_or(now);
  if (epoch - now > ctx.config.ingest.max_future_s) {
    throw_unprocessable("/cycle_epoch", "cycle_epoch is further in the future than the OD future limit");
  }
  const std::int64_t job_id = write_transaction(ctx, [&](storage::Database& db) {
    const auto fleet = fleet_or_404(db, rc.param("fleet"));
    return cycles.submit(db, fleet, epoch, "manual");
  });
  ctx.jobs.enqueue(job_id);
  HttpResponse r = json_response(202, {{"job_id", job_id},
                                       {"status", "queued"},
                                       {"cycle_epoch", epoch.to_iso8601_utc(3)},
                                       {"job_url", "/api/v1/jobs/" + std::to_string(job_id)}});
  r.headers.emplace_back("Location", "/api/v1/jobs/" + std::to_string(job_id));
  return r;
}

HttpResponse get_plan(ServiceContext& ctx, RequestContext& rc) {
  std::int64_t version = 0;
  try {
    std::size_t used = 0;
    version = std::stoll(rc.param("version"), &used);
    if (used != rc.param("version").size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw_not_found("plan version '" + rc.param("version") + "'");
  }
  return read_snapshot(ctx, [&](storage::Database& db) {
    const auto f = fleet_or_404(db, rc.param("fleet"));
    storage::PlanRepository plans(db);
    const auto p = plans.find_plan(f.id, version);
    if (!p) throw_not_found("plan version " + std::to_string(version) + " of fleet '" + f.name + "'");
    const auto commands = plans.commands_of_plan(p->id);
    json out = plan_summary_json(*p, static_cast<std::int64_t>(commands.size()));
    out["inputs"] = stored_json(p->inputs_json);
    out["outputs"] = stored_json(p->outputs_json);
    storage::FleetRepository fleets(db);
    std::map<std::int64_t, std::string> names;
    for (const auto& s : fleets.list_satellites(f.id)) names[s.id] = s.name;
    json cmds = json::array();
    for (const auto& c : commands) {
      cmds.push_back({{"id", c.id},
                      {"satellite", names[c.satellite_id]},
                      {"kind", c.kind},
                      {"start", c.start_utc},
                      {"end", c.end_utc},
                      {"profile", c.profile_json ? stored_json(*c.profile_json) : json(nullptr)},
                      {"acknowledged", c.ack_id.has_value()}});
    }
    out["commands"] = cmds;
    return json_response(200, out);
  });
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  return out + "\"";
}

// GET commands is what the upload tools and dashboards poll: rendered answers are kept for one database generation
// (ServiceContext::generation, bumped after every commit), keyed by the full query.
HttpResponse get_commands(ServiceContext& ctx, ResponseCache& cache, RequestContext& rc) {
  // Default "from" is now, to the whole second (so that pollers share answers within a second).
  const astro::Epoch clock_now = ctx.clock.now();
  const astro::Epoch now = clock_now - (clock_now.seconds_of_day_utc() - std::floor(clock_now.seconds_of_day_utc()));
  const astro::Epoch from = rc.query_value("from") ? parse_epoch_field(*rc.query_value("from"), "from") : now;
  const astro::Epoch to =
      rc.query_value("to") ? parse_epoch_field(*rc.query_value("to"), "to") : from + 2.0 * 86400.0;
  if (!(from < to)) throw_unprocessable("to", "to must be after from");
  if (to - from > 400.0 * 86400.0) throw_unprocessable("to", "the range may span at most 400 days");
  const std::string format = rc.query_value("format").value_or(
      media_type(rc.request.header("accept")) == "text/csv" ? "csv" : "json");
  if (format != "json" && format != "csv") throw_unprocessable("format", "format must be json or csv");
  const std::uint64_t generation = ctx.generation.load();
  const std::string key = rc.param("fleet") + '\x1f' + rc.query_value("satellite").value_or("") + '\x1f' +
                          std::to_string(storage::to_tai_ns(from)) + '\x1f' + std::to_string(storage::to_tai_ns(to)) +
                          '\x1f' + format;
  if (auto hit = cache.find(key, generation)) return *hit;
  HttpResponse response = read_snapshot(ctx, [&](storage::Database& db) {
    const auto f = fleet_or_404(db, rc.param("fleet"));
    std::optional<std::int64_t> sat;
    if (auto name = rc.query_value("satellite")) sat = satellite_or_404(db, f, *name).id;
    const auto commands = storage::PlanRepository(db).commands_in_force(f.id, storage::to_tai_ns(from),
                                                                        storage::to_tai_ns(to), sat);
    if (format == "csv") {
      std::ostringstream out;
      out << "fleet,satellite,plan_version,command_id,kind,start_utc,end_utc,acknowledged_at\n";
      for (const auto& c : commands) {
        out << csv_field(f.name) << ',' << csv_field(c.satellite) << ',' << c.plan_version << ',' << c.command.id << ','
            << c.command.kind << ',' << c.command.start_utc << ','
            << (c.clipped ? iso_of_tai_ns(c.end_in_force_tai_ns) : c.command.end_utc) << ','
            << c.acked_at.value_or("") << '\n';
      }
      HttpResponse r;
      r.content_type = "text/csv; charset=utf-8";
      r.body = out.str();
      return r;
    }
    json list = json::array();
    for (const auto& c : commands) list.push_back(command_json(c));
    return json_response(200, {{"fleet", f.name},
                               {"from", from.to_iso8601_utc(3)},
                               {"to", to.to_iso8601_utc(3)},
                               {"commands", list}});
  });
  cache.store(key, generation, response);
  return response;
}

HttpResponse post_ack(ServiceContext& ctx, RequestContext& rc) {
  const json body = parse_json_object_body(rc.request);
  reject_unknown_keys(body, {"satellite", "command_ids", "note"}, "");
  const std::string satellite = required_string(body, "satellite", "");
  if (!body.contains("command_ids") || !body.at("command_ids").is_array() || body.at("command_ids").empty()) {
    throw_unprocessable("/command_ids", "command_ids must be a non-empty array of command ids");
  }
  std::vector<std::int64_t> ids;
  for (std::size_t k = 0; k < body.at("command_ids").size(); ++k) {
    const json& v = body.at("command_ids")[k];
    if (!v.is_number_integer()) throw_unprocessable("/command_ids/" + std::to_string(k), "must be an integer");
    ids.push_back(v.get<std::int64_t>());
  }
  const auto note = optional_string(body, "note", "");
  std::int64_t version = 0;
  try {
    version = std::stoll(rc.param("plan"));
  } catch (const std::exception&) {
    throw_not_found("plan '" + rc.param("plan") + "'");
  }
  return write_transaction(ctx, [&](storage::Database& db) {
    const auto f = fleet_or_404(db, rc.param("fleet"));
    const auto s = satellite_or_404(db, f, satellite);
    storage::PlanRepository plans(db);
    const auto plan = plans.find_plan(f.id, version);
    if (!plan) throw_not_found("plan version " + std::to_string(version) + " of fleet '" + f.name + "'");
    std::map<std::int64_t, storage::CommandRecord> of_plan;
    for (const auto& c : plans.commands_of_plan(plan->id)) {
      if (c.satellite_id == s.id) of_plan[c.id] = c;
    }
    json unknown = json::array();
    std::int64_t already = 0;
    for (const auto id : ids) {
      const auto it = of_plan.find(id);
      if (it == of_plan.end()) unknown.push_back(id);
      else if (it->second.ack_id) ++already;
    }
    if (!unknown.empty()) {
      throw ApiError(422, "unknown_commands",
                     "command id(s) not of plan " + std::to_string(version) + " for satellite '" + s.name + "'",
                     {{"command_ids", unknown}});
    }
    storage::AckRecord ack;
    ack.plan_id = plan->id;
    ack.satellite_id = s.id;
    ack.acked_at = ctx.clock.now_iso();
    ack.uploader = rc.principal ? rc.principal->name : "";
    ack.note = note;
    const std::int64_t ack_id = plans.insert_ack(ack);
    const std::int64_t marked = plans.mark_acknowledged(ack_id, ids);
    return json_response(201, {{"ack_id", ack_id},
                               {"plan_version", version},
                               {"satellite", s.name},
                               {"acknowledged", marked},
                               {"already_acknowledged", already},
                               {"acked_at", ack.acked_at}});
  });
}

/// The answer of plan_detail for the fleet's newest cycle plan.
HttpResponse plan_detail_of(const storage::FleetRecord& f, const std::optional<storage::PlanRecord>& plan,
                            const std::string& key) {
  if (!plan) throw ApiError(404, "no_plan", "fleet '" + f.name + "' has no plan yet: run a cycle");
  const json outputs = stored_json(plan->outputs_json);
  json out = {{"fleet", f.name},
              {"plan_version", plan->version},
              {"runner", plan->runner},
              {"cycle_epoch", iso_of_tai_ns(plan->cycle_epoch_tai_ns)}};
  if (key == "phasing_time") {
    out["phasing_time_s"] = outputs.value("phasing_time_s", json(nullptr));
    out["decay_cost_m"] = outputs.value("decay_cost_m", json(nullptr));
    out["predictions"] = outputs.value("predictions", json::array());
    const json details = outputs.value("details", json::object());
    out["slot_assignment"] = details.value("slot_assignment", json(nullptr));
    // The interval (issue 21): finite also when the plan did not converge (phasing_time_s is then null); the
    // lifetimes and whether the fleet would re-enter before it is phased. Null for runners that give none.
    const json prediction = details.value("phasing_time_prediction", json::object());
    for (const char* k : {"p10_s", "p50_s", "p90_s"}) {
      out[std::string("phasing_time_") + k] = prediction.value(k, json(nullptr));
    }
    out["phasing_time_status"] = prediction.value("status", json(nullptr));
    out["phasing_time_message"] = prediction.value("message", json(nullptr));
    // The authority the closed loop has measured (true over modelled), which the interval is predicted on.
    out["authority_scale"] = details.value("authority_scale", json(nullptr));
    const json lifetime = details.value("lifetime", json::object());
    out["lifetime"] = lifetime.empty() ? json(nullptr) : lifetime;
    out["reentry_before_phasing"] = lifetime.value("reentry_before_phasing", false);
    // The phasing-time / altitude trade over the law's base duty (switching feedback; empty otherwise).
    out["duty_trade"] = details.value("duty_trade", json::array());
    out["warnings"] = details.value("warnings", json::array());
    return json_response(200, out);
  }
  const json details = outputs.value("details", json::object());
  if (!details.contains(key)) {
    throw ApiError(404, "not_available",
                   "the plan in force (version " + std::to_string(plan->version) + ", runner " + plan->runner +
                       ") provides no " + key);
  }
  out[key] = details.at(key);
  if (key == "control_authority" && details.contains("bc_estimates")) out["bc_estimates"] = details.at("bc_estimates");
  if (key == "control_authority" && details.contains("authority_scale")) {
    out["authority_scale"] = details.at("authority_scale");
  }
  return json_response(200, out);
}

/// A detail of the plan in force ("relative_state", ...), 404 if there is no plan or the runner gave none. The
/// answer depends on the stored plan alone: rendered once per plan (the fleet's newest plan id is the stamp).
HttpResponse plan_detail(ServiceContext& ctx, ResponseCache& cache, RequestContext& rc, const std::string& key) {
  return read_snapshot(ctx, [&](storage::Database& db) {
    const auto f = fleet_or_404(db, rc.param("fleet"));
    storage::PlanRepository plans(db);
    const auto stamp = static_cast<std::uint64_t>(plans.latest_plan_id(f.id));
    const std::string cache_key = std::to_string(f.id) + '\x1f' + key;
    if (auto hit = cache.find(cache_key, stamp)) return *hit;
    HttpResponse r = plan_detail_of(f, plans.latest_plan(f.id, "cycle"), key);
    cache.store(cache_key, stamp, r);
    return r;
  });
}

/// Items per page of the list routes at most (a page is one read transaction: its work stays bounded).
constexpr std::int64_t kMaxPage = 1000;

/// GET plans: summaries (with the OD each plan used), newest first, a page at a time (services/daemon/plan_page.hpp).
HttpResponse list_plans(ServiceContext& ctx, ResponseCache& cache, RequestContext& rc) {
  return cached_plan_page(ctx, cache, rc, "plans", 50,
                          [](storage::PlanRepository& plans, const storage::PlanRecord& p, json& items) {
                            json summary = plan_summary_json(p, plans.command_count(p.id));
                            summary["od"] = stored_json(p.inputs_json).value("od", json::array());
                            items.push_back(summary);
                          });
}

HttpResponse post_phasing_preview(ServiceContext& ctx, CycleExecutor& cycles, RequestContext& rc) {
  const json body = parse_json_object_body(rc.request);
  reject_unknown_keys(body, {"slots", "cycle_epoch"}, "");
  if (!body.contains("slots") || !body.at("slots").is_object()) {
    throw_unprocessable("/slots", "slots must be a slot plan {kind, spacing_deg | angles_deg}");
  }
  const json& s = body.at("slots");
  reject_unknown_keys(s, {"kind", "spacing_deg", "angles_deg"}, "/slots");
  const std::string kind = required_string(s, "kind", "/slots");
  if (kind != "equal" && kind != "fixed" && kind != "custom") {
    throw_unprocessable("/slots/kind", "kind must be equal, fixed or custom");
  }
  if (kind == "fixed") {
    const double spacing = required_number(s, "spacing_deg", "/slots");
    if (!(spacing > 0.0 && spacing < 360.0)) throw_unprocessable("/slots/spacing_deg", "spacing_deg must be in (0, 360)");
  }
  if (kind == "custom") {
    if (!s.contains("angles_deg") || !s.at("angles_deg").is_array() || s.at("angles_deg").empty()) {
      throw_unprocessable("/slots/angles_deg", "a custom slot plan needs angles_deg");
    }
    for (std::size_t k = 0; k < s.at("angles_deg").size(); ++k) {
      const json& a = s.at("angles_deg")[k];
      if (!a.is_number() || a.get<double>() < 0.0 || a.get<double>() >= 360.0) {
        throw_unprocessable("/slots/angles_deg/" + std::to_string(k), "slot angles are numbers in [0, 360)");
      }
    }
  }
  const astro::Epoch epoch = optional_epoch(body, "cycle_epoch", "").value_or(ctx.clock.now());
  const std::int64_t job_id = write_transaction(ctx, [&](storage::Database& db) {
    return cycles.submit_preview(db, fleet_or_404(db, rc.param("fleet")), epoch, s);
  });
  ctx.jobs.enqueue(job_id);
  HttpResponse r = json_response(202, {{"job_id", job_id},
                                       {"status", "queued"},
                                       {"dry_run", true},
                                       {"job_url", "/api/v1/jobs/" + std::to_string(job_id)}});
  r.headers.emplace_back("Location", "/api/v1/jobs/" + std::to_string(job_id));
  return r;
}

}  // namespace

void register_plan_routes(Router& router, ServiceContext& ctx) {
  auto cycles = std::make_shared<CycleExecutor>(ctx);
  router.add("POST", "/api/v1/fleets/{fleet}/cycles", Access::kOperate,
             [&ctx, cycles](RequestContext& rc) { return post_cycle(ctx, *cycles, rc); });
  router.add("GET", "/api/v1/fleets/{fleet}/cycles", Access::kRead, [&ctx](RequestContext& rc) {
    const PageRequest page = page_request(rc, "cycles", 50, kMaxPage);
    return read_snapshot(ctx, [&](storage::Database& db) {
      const auto f = fleet_or_404(db, rc.param("fleet"));
      auto runs = storage::PlanRepository(db).list_cycle_runs(f.id, page.limit + 1, page.after);
      json out = {{"fleet", f.name}, {"cycles", json::array()}};
      out["next_cursor"] = finish_page(runs, "cycles", page, [](const auto& r) { return r.id; });
      for (const auto& r : runs) out["cycles"].push_back(cycle_run_json(r));
      return json_response(200, out);
    });
  }, Cost::kHeavy);
  auto plans_cache = std::make_shared<ResponseCache>(256, 32u << 20);
  router.add("GET", "/api/v1/fleets/{fleet}/plans", Access::kRead, [&ctx, plans_cache](RequestContext& rc) {
    return list_plans(ctx, *plans_cache, rc);
  }, Cost::kHeavy);
  router.add("GET", "/api/v1/fleets/{fleet}/plans/{version}", Access::kRead,
             [&ctx](RequestContext& rc) { return get_plan(ctx, rc); }, Cost::kHeavy);
  auto commands_cache = std::make_shared<ResponseCache>(512, 64u << 20);
  router.add("GET", "/api/v1/fleets/{fleet}/commands", Access::kRead,
             [&ctx, commands_cache](RequestContext& rc) { return get_commands(ctx, *commands_cache, rc); });
  router.add("POST", "/api/v1/fleets/{fleet}/commands/{plan}/ack", Access::kAck,
             [&ctx](RequestContext& rc) { return post_ack(ctx, rc); });
  auto details_cache = std::make_shared<ResponseCache>(256, 32u << 20);
  for (const auto& [route, key] : {std::pair<const char*, const char*>{"relative-state", "relative_state"},
                                   {"control-authority", "control_authority"},
                                   {"phasing-time", "phasing_time"},
                                   {"uplink", "uplink"},
                                   {"blackouts", "blackouts"}}) {
    router.add("GET", std::string("/api/v1/fleets/{fleet}/") + route, Access::kRead,
               [&ctx, details_cache, key = std::string(key)](RequestContext& rc) {
                 return plan_detail(ctx, *details_cache, rc, key);
               }, Cost::kHeavy);
  }
  router.add("POST", "/api/v1/fleets/{fleet}/phasing-time", Access::kOperate,
             [&ctx, cycles](RequestContext& rc) { return post_phasing_preview(ctx, *cycles, rc); });
  ctx.jobs.register_kind("cycle", [cycles](const storage::JobRecord& job, JobControl& control) {
    return cycles->run(job, control);
  });
  ctx.jobs.register_kind("phasing_preview", [cycles](const storage::JobRecord& job, JobControl& control) {
    return cycles->run(job, control);
  });
}

}  // namespace dragfleet::service
