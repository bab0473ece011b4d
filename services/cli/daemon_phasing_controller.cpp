#include "services/cli/daemon_phasing_controller.hpp"

#include <cmath>
#include <map>

#include "astro/core/constants.hpp"
#include "services/cli/cli_common.hpp"
#include "services/cli/cmd_daemon_common.hpp"
#include "controller/phasing_options_codec.hpp"

namespace dragfleet::cli {

using nlohmann::json;

namespace {
constexpr double kDay = 86400.0;
constexpr double kRadToDeg = astro::constants::kRadToDeg;
}  // namespace

DaemonPhasingController::DaemonPhasingController(client::HttpClient client, std::string fleet, double job_timeout_s)
    : client_(std::move(client)), fleet_(std::move(fleet)), job_timeout_s_(job_timeout_s) {}

void DaemonPhasingController::configure(const std::vector<controller::PhasingSatelliteConfig>& satellites,
                                        const std::vector<double>& slots_rad,
                                        const controller::PhasingCampaignOptions& o) {
  step_s_ = o.controller.step_s;
  horizon_s_ = o.controller.step_s * o.controller.horizon_steps;
  if (std::abs(step_s_ - kDay) > 1e-9) {
    throw UsageError("--against: the daemon plans in steps of one day; this scenario's controller step is " +
                     std::to_string(step_s_) + " s");
  }
  expect_success(client_.post_json("/api/v1/fleets", json{{"name", fleet_},
                                                          {"method", "phasing"},
                                                          {"od_max_age_s", o.controller.max_od_age_s},
                                                          {"settings", controller::encode_phasing_options(o)}}
                                                         .dump()),
                 "--against: create fleet '" + fleet_ + "'");
  const std::string base = "/api/v1/fleets/" + url_encode(fleet_);
  for (const auto& s : satellites) {
    expect_success(client_.request("PUT", base + "/satellites/" + url_encode(s.id),
                                   json{{"mass_kg", 5.0}, {"bc_low_kg_m2", s.bc_low_kg_m2},
                                        {"bc_high_kg_m2", s.bc_high_kg_m2}}
                                       .dump()),
                   "--against: satellite '" + s.id + "'");
  }
  json angles = json::array();
  for (double a : slots_rad) angles.push_back(a * kRadToDeg);
  expect_success(client_.request("PUT", base + "/slots", json{{"kind", "custom"}, {"angles_deg", angles}}.dump()),
                 "--against: slot plan");
}

namespace {

double number_or(const json& obj, const char* key, double fallback) {
  return obj.contains(key) && obj.at(key).is_number() ? obj.at(key).get<double>() : fallback;
}

}  // namespace

controller::HighDragSchedule DaemonPhasingController::download_commands(const std::string& satellite,
                                                                        const astro::Epoch& epoch) {
  const std::string base = "/api/v1/fleets/" + url_encode(fleet_);
  // The horizon in spans the API serves (at most 400 days a query); a window across two spans comes twice, once.
  constexpr double kSpanS = 360.0 * kDay;
  std::map<std::int64_t, controller::DragWindow> windows;
  std::map<std::int64_t, std::vector<std::int64_t>> pending;
  for (double from_s = 0.0; from_s < horizon_s_; from_s += kSpanS) {
    const astro::Epoch from = epoch + from_s;
    const astro::Epoch to = epoch + std::min(horizon_s_, from_s + kSpanS);
    const std::string range = "?satellite=" + url_encode(satellite) + "&from=" + url_encode(from.to_iso8601_utc(9)) +
                              "&to=" + url_encode(to.to_iso8601_utc(9));
    const json cmds = expect_success(client_.get(base + "/commands" + range), "--against: commands");
    for (const auto& c : cmds.at("commands")) {
      const std::int64_t id = c.at("id").get<std::int64_t>();
      if (windows.count(id)) continue;
      const json& profile = c.at("profile");
      const double duty = profile.is_object() && profile.contains("duty") ? profile.at("duty").get<double>() : 1.0;
      if (profile.is_object() && profile.contains("period_s")) duty_period_s_ = profile.at("period_s").get<double>();
      // The exact epochs (TAI ns) where the daemon serves them; the ISO strings are rounded to the millisecond.
      const auto at = [&](const char* ns_key, const char* iso_key) {
        return c.contains(ns_key) ? astro::Epoch::from_tai_nanoseconds(c.at(ns_key).get<std::int64_t>())
                                  : astro::Epoch::parse_iso8601(c.at(iso_key).get<std::string>());
      };
      windows[id] = {at("start_tai_ns", "start"), at("end_tai_ns", "end"), duty};
      if (c.at("acknowledged_at").is_null()) pending[c.at("plan_version").get<std::int64_t>()].push_back(id);
    }
  }
  for (const auto& [v, ids] : pending) {
    expect_success(client_.post_json(base + "/commands/" + std::to_string(v) + "/ack",
                                     json{{"satellite", satellite}, {"command_ids", ids}, {"note", "simulate --against"}}
                                         .dump()),
                   "--against: ack");
  }
  std::vector<controller::DragWindow> list;
  for (const auto& [id, w] : windows) list.push_back(w);
  return controller::HighDragSchedule(std::move(list), duty_period_s_);
}

controller::PhasingCyclePlan DaemonPhasingController::run_cycle(const astro::Epoch& epoch,
                                                                const std::vector<estimator::SatelliteOd>& od) {
  controller::PhasingCyclePlan plan;
  plan.epoch = epoch;
  plan.step_s = step_s_;
  const std::string base = "/api/v1/fleets/" + url_encode(fleet_);
  // 1. OD, as the OD system delivers it, with its source (gps, or tle for TLE-like states).
  json states = json::array();
  for (const auto& s : od) {
    states.push_back({{"satellite", s.id},
                      {"epoch", s.state.epoch.to_iso8601_utc(9)},
                      {"r_m", {s.state.r_eci_m.x(), s.state.r_eci_m.y(), s.state.r_eci_m.z()}},
                      {"v_m_s", {s.state.v_eci_m_s.x(), s.state.v_eci_m_s.y(), s.state.v_eci_m_s.z()}},
                      // The simulator's TLE-like OD is marked tle, so the daemon's cycle weighs it with the TLE
                      // noise model as the in-process campaign does.
                      {"od_source", estimator::to_string(s.source)}});
  }
  expect_success(client_.post_json("/api/v1/ephemerides",
                                   json{{"fleet", fleet_}, {"frame", "GCRF"}, {"time_system", "UTC"}, {"states", states}}
                                       .dump()),
                 "--against: post OD");
  // 2. The cycle, as a job.
  const json submitted = expect_success(
      client_.post_json(base + "/cycles", json{{"cycle_epoch", epoch.to_iso8601_utc(9)}}.dump()), "--against: cycle");
  const json job = wait_for_job(client_, submitted.at("job_id").get<std::int64_t>(), job_timeout_s_);
  const json result = job.value("result", json::object());
  if (job.value("status", "") != "succeeded" || !result.contains("plan_version")) {
    std::string why = "no plan";
    if (job.contains("error") && job.at("error").is_string()) {
      why = job.at("error").get<std::string>();
    } else if (result.contains("message") && result.at("message").is_string()) {
      why = result.at("message").get<std::string>();
    }
    plan.status = why.find("stale") != std::string::npos ? controller::CycleStatus::kRefusedStale
                                                          : controller::CycleStatus::kFailed;
    plan.message = "dragfleetd: " + why;
    return plan;
  }
  const std::int64_t version = result.at("plan_version").get<std::int64_t>();
  const json stored = expect_success(client_.get(base + "/plans/" + std::to_string(version)), "--against: plan");
  const json& outputs = stored.at("outputs");
  const json& details = outputs.value("details", json::object());
  plan.status = controller::CycleStatus::kPlanned;
  plan.message = outputs.value("message", std::string());
  plan.reference_id = details.value("reference", std::string());
  plan.seed = details.value("command_generator_seed", std::uint64_t{0});
  plan.fleet_phasing_time_s = number_or(outputs, "phasing_time_s", INFINITY);
  plan.nominal_lower_bound_s = number_or(details, "lower_bound_days", NAN) * kDay;
  // The phasing-time interval and the earliest re-entry (issue 21), as the in-process plan carries them.
  if (details.contains("phasing_time_prediction")) {
    const json& pr = details.at("phasing_time_prediction");
    plan.prediction.p10_s = number_or(pr, "p10_s", NAN);
    plan.prediction.p50_s = number_or(pr, "p50_s", NAN);
    plan.prediction.p90_s = number_or(pr, "p90_s", NAN);
    plan.prediction.nominal_s = number_or(pr, "nominal_s", NAN);
    const std::string st = pr.value("status", std::string());
    plan.prediction.status = st == "converged"        ? controller::PredictionStatus::kConverged
                             : st == "beyond_horizon" ? controller::PredictionStatus::kBeyondHorizon
                                                      : controller::PredictionStatus::kUnreachable;
    plan.prediction.message = pr.value("message", std::string());
    plan.prediction.reassigned = pr.value("reassigned", false);
    plan.prediction.authority_factor = number_or(pr, "authority_factor", 1.0);
  }
  // The authority the closed loop sees (cycles.csv authority_scale, authority_scale_sigma).
  if (details.contains("authority_scale") && details.at("authority_scale").is_object()) {
    const json& a = details.at("authority_scale");
    plan.authority_scale.pairs = a.value("pairs", std::size_t{0});
    plan.authority_scale.scale = number_or(a, "scale", 1.0);
    plan.authority_scale.sigma = number_or(a, "sigma", NAN);
    plan.authority_scale.spread = number_or(a, "spread", 0.0);
  }
  if (details.contains("lifetime")) {
    const json& lt = details.at("lifetime");
    plan.earliest_reentry_s = number_or(lt, "earliest_reentry_s", INFINITY);
    if (lt.contains("earliest_reentry_satellite") && lt.at("earliest_reentry_satellite").is_string()) {
      plan.earliest_reentry_id = lt.at("earliest_reentry_satellite").get<std::string>();
    }
    plan.reentry_warning = lt.value("reentry_before_phasing", false);
  }
  for (const auto& o : details.value("duty_trade", json::array())) {
    controller::DutyTradeOption t;
    t.reference_duty = o.at("reference_duty").get<double>();
    t.in_force = o.value("in_force", false);
    t.p10_s = o.at("p10_s").get<double>();
    t.p50_s = o.at("p50_s").get<double>();
    t.p90_s = o.at("p90_s").get<double>();
    t.altitude_loss_m = o.at("altitude_loss_m").get<double>();
    t.altitude_loss_id = o.value("altitude_loss_satellite", std::string());
    t.earliest_reentry_s = number_or(o, "earliest_reentry_s", INFINITY);
    t.earliest_reentry_id = o.value("earliest_reentry_satellite", std::string());
    t.reentry_before_phasing = o.value("reentry_before_phasing", false);
    plan.duty_trade.push_back(std::move(t));
  }
  for (const auto& b : details.value("bc_estimates", json::array())) {
    plan.ballistics.push_back({b.at("satellite").get<std::string>(), b.at("bc_low_kg_m2").get<double>(),
                               b.at("bc_high_kg_m2").get<double>()});
  }
  // 3. Per satellite: the plan's prediction and the commands in force for the horizon, acknowledged once
  //    "uploaded" (here: handed to the truth model).
  const json uplinks = details.contains("uplink") ? details.at("uplink").value("satellites", json::object()) : json::object();
  for (const auto& p : outputs.at("predictions")) {
    controller::SatelliteCommandPlan sp;
    sp.id = p.at("satellite").get<std::string>();
    sp.is_reference = sp.id == plan.reference_id;
    sp.slot_rad = number_or(p, "slot_deg", 0.0) / kRadToDeg;
    sp.phasing_time_s = number_or(p, "phasing_time_s", INFINITY);
    sp.schedule = download_commands(sp.id, epoch);
    // Uplink at contacts: the contact the daemon chose, so the truth flies the commands from the same instant.
    if (uplinks.contains(sp.id)) {
      const json& u = uplinks.at(sp.id);
      sp.uplink_missed = u.value("missed", false);
      if (!sp.uplink_missed) {
        const json& e = u.at("effective_tai");
        sp.uplink = controller::Uplink{u.at("station").get<std::string>(),
                                       astro::Epoch::parse_iso8601(u.at("rise").get<std::string>()),
                                       astro::Epoch::parse_iso8601(u.at("set").get<std::string>()),
                                       astro::Epoch::from_tai_parts(e.at(0).get<std::int64_t>(), e.at(1).get<double>())};
      }
    }
    plan.satellites.push_back(std::move(sp));
  }
  return plan;
}

}  // namespace dragfleet::cli
