#include "services/daemon/cycle_executor.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "astro/core/constants.hpp"
#include "estimator/od_noise_model.hpp"
#include "services/daemon/api_error.hpp"
#include "services/daemon/api_json.hpp"
#include "services/daemon/json_io.hpp"
#include "services/ingest/state_checks.hpp"
#include "storage/epoch_codec.hpp"
#include "storage/job_repository.hpp"
#include "storage/state_vector_repository.hpp"

namespace dragfleet::service {

using nlohmann::json;

namespace {

json vec_json(const astro::Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

double unix_time_of(const astro::Epoch& t) { return (t.mjd_utc() - 40587.0) * 86400.0; }

json outputs_json(const CycleOutcome& o, const json& flags) {
  json predictions = json::array();
  for (const auto& p : o.predictions) {
    json theta = json::array();
    for (const auto& s : p.theta) {
      theta.push_back({{"t", s.t.to_iso8601_utc(3)}, {"theta_deg", s.theta_rad * astro::constants::kRadToDeg}});
    }
    predictions.push_back({{"satellite", p.satellite},
                           {"slot_deg", p.slot_deg ? json(*p.slot_deg) : json(nullptr)},
                           {"phasing_time_s", p.phasing_time_s ? json(*p.phasing_time_s) : json(nullptr)},
                           {"theta", theta}});
  }
  return {{"status", to_string(o.status)},
          {"message", o.message},
          {"phasing_time_s", o.phasing_time_s ? json(*o.phasing_time_s) : json(nullptr)},
          {"decay_cost_m", o.decay_cost_m ? json(*o.decay_cost_m) : json(nullptr)},
          {"predictions", predictions},
          {"details", o.details},
          {"flags", flags}};
}

std::string days(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f d", seconds / 86400.0);
  return buf;
}

}  // namespace

SatelliteConfig satellite_config(const storage::SatelliteRecord& s) {
  SatelliteConfig c;
  c.id = s.name;
  c.mass_kg = s.mass_kg;
  c.bc_low_kg_m2 = s.bc_low_kg_m2.value_or(0.0);
  c.bc_high_kg_m2 = s.bc_high_kg_m2.value_or(0.0);
  c.shape = s.shape_json ? stored_json(*s.shape_json) : json(nullptr);
  for (const auto& m : stored_json(s.attitude_modes_json)) c.attitude_modes.push_back(m.get<std::string>());
  return c;
}

SlotPlanConfig slot_plan_config(const std::string& kind, std::optional<double> spacing_deg, const json& angles_deg) {
  SlotPlanConfig c;
  if (kind == "fixed") {
    c.kind = SlotPlanKind::kFixed;
    c.spacing_deg = spacing_deg.value_or(0.0);
  } else if (kind == "custom") {
    c.kind = SlotPlanKind::kCustom;
    for (const auto& a : angles_deg) c.angles_deg.push_back(a.get<double>());
  } else {
    c.kind = SlotPlanKind::kEqual;
  }
  return c;
}

CycleInputs gather_cycle_inputs(storage::Database& db, const storage::FleetRecord& fleet,
                                const astro::Epoch& cycle_epoch) {
  CycleInputs in;
  in.fleet = fleet;
  storage::FleetRepository fleets(db);
  storage::StateVectorRepository vectors(db);
  storage::PlanRepository plans(db);
  FleetCycleRequest& r = in.request;
  r.fleet = fleet.name;
  r.method = fleet.method;
  r.reference_satellite = fleet.reference_satellite;
  r.cycle_epoch = cycle_epoch;
  r.settings = stored_json(fleet.settings_json);
  in.slot_plan = fleets.current_slot_plan(fleet.id);
  if (in.slot_plan) {
    r.slots = slot_plan_config(in.slot_plan->kind, in.slot_plan->spacing_deg, stored_json(in.slot_plan->angles_deg_json));
  }
  in.previous = plans.latest_plan(fleet.id, "cycle");
  if (in.previous) {
    json prev = stored_json(in.previous->outputs_json);
    prev["version"] = in.previous->version;
    prev["cycle_epoch"] = iso_of_tai_ns(in.previous->cycle_epoch_tai_ns);
    r.previous_plan = prev;
    if (in.previous->campaign_state_json) r.campaign_state = stored_json(*in.previous->campaign_state_json);
  }
  const std::int64_t epoch_ns = storage::to_tai_ns(cycle_epoch);
  for (const auto& s : fleets.list_satellites(fleet.id)) {
    in.satellite_ids[s.name] = s.id;
    if (!s.enabled) {
      in.flags.push_back({{"satellite", s.name}, {"flag", "disabled"}, {"message", "disabled by configuration"}});
      continue;
    }
    const SatelliteConfig cfg = satellite_config(s);
    r.fleet_satellites.push_back(cfg);
    const auto od = vectors.latest_at_or_before(s.id, epoch_ns);
    if (!od) {
      in.flags.push_back({{"satellite", s.name},
                          {"flag", "no_od"},
                          {"message", "no OD at or before the cycle epoch: no commands, stays in safe low-drag mode"}});
      continue;
    }
    // OD the cycle cannot use (a state stored before ingest checked it, or under laxer limits): this satellite is
    // left out like one without OD, instead of failing the cycle of the whole fleet in its propagation.
    if (const auto reason = ingest::implausible_state(od->r_eci_m, od->v_eci_m_s, ingest::StateLimits{})) {
      in.flags.push_back({{"satellite", s.name},
                          {"flag", "unusable_od"},
                          {"message", "latest OD (" + od->epoch_utc + ", state vector " + std::to_string(od->id) +
                                          ") is not a plausible orbit: " + *reason +
                                          "; no commands, stays in safe low-drag mode"}});
      continue;
    }
    const astro::Epoch od_epoch = storage::from_tai_ns(od->epoch_tai_ns);
    const double age_s = cycle_epoch - od_epoch;
    if (age_s > fleet.od_max_age_s) {
      in.stale.push_back(s.name + " (OD of " + od_epoch.to_iso8601_utc(3) + " is " + days(age_s) +
                         " old, limit " + days(fleet.od_max_age_s) + ")");
    }
    r.satellites.push_back(cfg);
    estimator::SatelliteOd sod;
    sod.id = s.name;
    sod.state.epoch = od_epoch;
    sod.state.r_eci_m = od->r_eci_m;
    sod.state.v_eci_m_s = od->v_eci_m_s;
    // Where the state came from picks its noise model in the controller (estimator/od_noise_model.hpp), as the
    // simulator's OD does; the column's CHECK keeps it to the four names.
    sod.source = estimator::od_source_from_string(od->od_source).value_or(estimator::OdSource::kGps);
    r.od.push_back(sod);
    in.od_vector_ids.push_back(od->id);
  }
  return in;
}

void validate_outcome(const CycleOutcome& o, const FleetCycleRequest& request) {
  std::set<std::string> known;
  for (const auto& s : request.satellites) known.insert(s.id);
  const CommandKind expected = request.method == "lqr" ? CommandKind::kPitch
                               : request.method == "formation3d" ? CommandKind::kYaw
                                                                 : CommandKind::kHighDrag;
  for (const auto& sc : o.commands) {
    if (known.count(sc.satellite) == 0) {
      throw std::runtime_error("the runner returned commands for '" + sc.satellite +
                               "', which is not a satellite of this cycle");
    }
    for (const auto& w : sc.windows) {
      if (!(w.start < w.end)) {
        throw std::runtime_error("the runner returned a window of '" + sc.satellite + "' that ends before it starts (" +
                                 w.start.to_iso8601_utc(3) + ")");
      }
      if (w.kind != expected) {
        throw std::runtime_error("the runner returned a " + to_string(w.kind) + " command for a " + request.method +
                                 " fleet");
      }
      require_finite_json(w.profile);
    }
  }
  if (o.phasing_time_s && !std::isfinite(*o.phasing_time_s)) throw std::runtime_error("phasing time is not finite");
  if (o.decay_cost_m && !std::isfinite(*o.decay_cost_m)) throw std::runtime_error("decay cost is not finite");
  require_finite_json(o.details);
  for (const auto& p : o.predictions) {
    for (const auto& s : p.theta) {
      if (!std::isfinite(s.theta_rad)) throw std::runtime_error("predicted theta of '" + p.satellite + "' is not finite");
    }
  }
}

std::int64_t CycleExecutor::submit(storage::Database& db, const storage::FleetRecord& fleet,
                                   const astro::Epoch& cycle_epoch, const std::string& trigger) {
  if (!ctx_.runners.cycle_runner(fleet.method)) {
    throw ApiError(501, "not_implemented",
                   "no cycle runner is wired for method '" + fleet.method + "' in this daemon: no cycle was started",
                   {{"method", fleet.method}});
  }
  storage::JobRepository jobs(db);
  if (auto active = jobs.active_job("cycle", fleet.id)) {
    throw_conflict("a cycle of fleet '" + fleet.name + "' is already queued or running (job " +
                       std::to_string(*active) + ")",
                   {{"job_id", *active}});
  }
  if (auto plan = storage::PlanRepository(db).latest_plan(fleet.id, "cycle");
      plan && storage::to_tai_ns(cycle_epoch) < plan->cycle_epoch_tai_ns) {
    throw_conflict("cycle epoch " + cycle_epoch.to_iso8601_utc(3) + " is before the plan in force (version " +
                   std::to_string(plan->version) + ", " + iso_of_tai_ns(plan->cycle_epoch_tai_ns) + ")");
  }
  storage::JobRecord job;
  job.kind = "cycle";
  job.fleet_id = fleet.id;
  job.status = "queued";
  job.request_json = json{{"fleet", fleet.name},
                          {"cycle_epoch", cycle_epoch.to_iso8601_utc(3)},
                          {"cycle_epoch_tai_ns", storage::to_tai_ns(cycle_epoch)},
                          {"trigger", trigger}}
                         .dump();
  job.created_at = ctx_.clock.now_iso();
  return jobs.insert(job);
}

std::int64_t CycleExecutor::submit_preview(storage::Database& db, const storage::FleetRecord& fleet,
                                           const astro::Epoch& cycle_epoch, const json& slots) {
  if (!ctx_.runners.cycle_runner(fleet.method)) {
    throw ApiError(501, "not_implemented",
                   "no cycle runner is wired for method '" + fleet.method + "' in this daemon", {{"method", fleet.method}});
  }
  storage::JobRecord job;
  job.kind = "phasing_preview";
  job.fleet_id = fleet.id;
  job.status = "queued";
  job.request_json = json{{"fleet", fleet.name},
                          {"cycle_epoch", cycle_epoch.to_iso8601_utc(3)},
                          {"cycle_epoch_tai_ns", storage::to_tai_ns(cycle_epoch)},
                          {"slots", slots}}
                         .dump();
  job.created_at = ctx_.clock.now_iso();
  return storage::JobRepository(db).insert(job);
}

JobOutcome CycleExecutor::run(const storage::JobRecord& job, JobControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string started_at = ctx_.clock.now_iso();
  const json request = stored_json(job.request_json);
  const bool preview = job.kind == "phasing_preview";
  const astro::Epoch cycle_epoch = storage::from_tai_ns(request.at("cycle_epoch_tai_ns").get<std::int64_t>());
  const std::string trigger = request.value("trigger", "manual");

  CycleInputs in = read_snapshot(ctx_, [&](storage::Database& db) {
    const auto fleet = storage::FleetRepository(db).find_fleet_by_id(*job.fleet_id);
    if (!fleet) throw std::runtime_error("the fleet of this job no longer exists");
    return gather_cycle_inputs(db, *fleet, cycle_epoch);
  });
  if (preview) {
    const json& s = request.at("slots");
    in.request.slots = slot_plan_config(s.value("kind", "equal"),
                                        s.contains("spacing_deg") ? std::optional<double>(s.at("spacing_deg").get<double>())
                                                                  : std::nullopt,
                                        s.value("angles_deg", json::array()));
    in.request.dry_run = true;
  }

  std::string status = "succeeded";
  std::string message;
  CycleOutcome outcome;
  const auto runner = ctx_.runners.cycle_runner(in.fleet.method);
  if (!runner) {
    status = "refused";
    message = "no cycle runner is wired for method '" + in.fleet.method + "'";
  } else if (!in.stale.empty()) {
    status = "refused";
    message = "stale OD, no new commands: ";
    for (std::size_t k = 0; k < in.stale.size(); ++k) message += (k ? "; " : "") + in.stale[k];
  } else if (in.request.od.empty()) {
    status = "refused";
    message = "no satellite of the fleet has OD at or before the cycle epoch";
  } else {
    try {
      outcome = runner->run(in.request, control);
      if (outcome.status == CycleStatus::kSucceeded) validate_outcome(outcome, in.request);
      status = to_string(outcome.status);
      message = outcome.message;
    } catch (const std::exception& e) {
      status = "failed";
      message = std::string("the ") + runner->name() + " runner failed: " + describe_error(e);
      outcome = CycleOutcome{};
    }
  }
  if (status != "succeeded" && in.previous) {
    message += " (plan version " + std::to_string(in.previous->version) + " stays in force)";
  }
  const double duration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const json outputs = outputs_json(outcome, in.flags);

  JobOutcome out;
  out.status = status == "succeeded" ? "succeeded" : status == "cancelled" ? "cancelled" : "failed";
  if (status != "succeeded") out.error = message;
  if (preview) {
    out.result = json{{"dry_run", true}, {"runner", runner ? runner->name() : ""}, {"outputs", outputs}};
    return out;
  }
  out.result = json{{"status", status}, {"message", message}, {"flags", in.flags}};
  const std::string fleet_name = in.fleet.name;
  ctx_.metrics.observe_cycle(fleet_name, status, duration_s);
  for (const auto& f : in.flags) ctx_.metrics.observe_cycle_exclusion(fleet_name, f.value("flag", ""));
  if (status == "succeeded") ctx_.metrics.set_last_successful_cycle(fleet_name, unix_time_of(ctx_.clock.now()));
  if (const auto ca = outcome.details.find("close_approaches"); status == "succeeded" && ca != outcome.details.end()) {
    const json& m = ca->value("min_separation_m", json(nullptr));
    ctx_.metrics.set_close_approaches(fleet_name, static_cast<std::int64_t>(ca->value("approaches", json::array()).size()),
                                      m.is_number() ? m.get<double>() : std::numeric_limits<double>::infinity());
  }
  if (const auto pr = outcome.details.find("phasing_time_prediction"); status == "succeeded" && pr != outcome.details.end()) {
    Metrics::PhasingPrediction m;
    m.p10_s = pr->value("p10_s", 0.0);
    m.p50_s = pr->value("p50_s", 0.0);
    m.p90_s = pr->value("p90_s", 0.0);
    m.earliest_reentry_s = std::numeric_limits<double>::infinity();
    if (const auto lt = outcome.details.find("lifetime"); lt != outcome.details.end()) {
      const json& e = lt->value("earliest_reentry_s", json(nullptr));
      if (e.is_number()) m.earliest_reentry_s = e.get<double>();
      m.reentry_before_phasing = lt->value("reentry_before_phasing", false);
    }
    ctx_.metrics.set_phasing_prediction(fleet_name, m);
  }
  spdlog::info("cycle of fleet {} at {}: {} ({:.3f} s){}", fleet_name, cycle_epoch.to_iso8601_utc(3), status,
               duration_s, message.empty() ? "" : ": " + message);

  const std::string runner_name = runner ? runner->name() : "";
  const std::int64_t job_id = job.id;
  out.commit_with = [in = std::move(in), outcome = std::move(outcome), outputs, status, message, trigger, started_at,
                     duration_s, runner_name, job_id, cycle_epoch, this](storage::Database& db, json& result) {
    storage::PlanRepository plans(db);
    storage::CycleRunRecord run;
    run.fleet_id = in.fleet.id;
    run.job_id = job_id;
    run.trigger = trigger;
    run.cycle_epoch_tai_ns = storage::to_tai_ns(cycle_epoch);
    run.cycle_epoch_utc = cycle_epoch.to_iso8601_utc(3);
    run.status = status;
    run.message = message;
    run.details_json = json{{"flags", in.flags}, {"stale", in.stale}}.dump();
    run.started_at = started_at;
    run.finished_at = ctx_.clock.now_iso();
    run.duration_s = duration_s;
    if (status == "succeeded") {
      json od = json::array();
      for (std::size_t k = 0; k < in.request.od.size(); ++k) {
        const auto& s = in.request.od[k].state;
        od.push_back({{"satellite", in.request.od[k].id},
                      {"state_vector_id", in.od_vector_ids[k]},
                      {"epoch", s.epoch.to_iso8601_utc(6)},
                      {"age_s", cycle_epoch - s.epoch},
                      {"od_source", estimator::to_string(in.request.od[k].source)},
                      {"r_eci_m", vec_json(s.r_eci_m)},
                      {"v_eci_m_s", vec_json(s.v_eci_m_s)}});
      }
      json sats = json::array();
      for (const auto& c : in.request.satellites) {
        sats.push_back({{"name", c.id}, {"mass_kg", c.mass_kg}, {"bc_low_kg_m2", c.bc_low_kg_m2},
                        {"bc_high_kg_m2", c.bc_high_kg_m2}});
      }
      storage::PlanRecord plan;
      plan.fleet_id = in.fleet.id;
      plan.kind = "cycle";
      plan.method = in.fleet.method;
      plan.runner = runner_name;
      plan.cycle_epoch_tai_ns = plan.effective_from_tai_ns = storage::to_tai_ns(cycle_epoch);
      plan.inputs_json = json{{"cycle_epoch", cycle_epoch.to_iso8601_utc(3)},
                              {"trigger", trigger},
                              {"od", od},
                              {"satellites", sats},
                              {"slot_plan", in.slot_plan ? slot_plan_json(*in.slot_plan) : json(nullptr)},
                              {"previous_plan_version", in.previous ? json(in.previous->version) : json(nullptr)},
                              {"reference_satellite", in.fleet.reference_satellite ? json(*in.fleet.reference_satellite)
                                                                                   : json(nullptr)},
                              {"settings", in.request.settings},
                              {"flags", in.flags}}
                             .dump();
      plan.outputs_json = outputs.dump();
      if (outcome.campaign_state) plan.campaign_state_json = outcome.campaign_state->dump();
      plan.job_id = job_id;
      plan.created_at = ctx_.clock.now_iso();
      std::vector<storage::CommandRecord> commands;
      for (const auto& sc : outcome.commands) {
        for (const auto& w : sc.windows) {
          storage::CommandRecord c;
          c.satellite_id = in.satellite_ids.at(sc.satellite);
          c.kind = to_string(w.kind);
          c.start_tai_ns = storage::to_tai_ns(w.start);
          c.end_tai_ns = storage::to_tai_ns(w.end);
          c.start_utc = w.start.to_iso8601_utc(3);
          c.end_utc = w.end.to_iso8601_utc(3);
          if (!w.profile.is_null()) c.profile_json = w.profile.dump();
          commands.push_back(c);
        }
      }
      const storage::PlanRecord stored = plans.insert_plan(plan, commands);
      run.plan_id = stored.id;
      result["plan_version"] = stored.version;
      result["commands"] = commands.size();
    }
    result["cycle_run_id"] = plans.insert_cycle_run(run);
  };
  return out;
}

}  // namespace dragfleet::service
