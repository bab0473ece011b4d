#include "services/cli/daemon_phasing_controller.hpp"

#include <cmath>

#include "astro/core/constants.hpp"
#include "services/cli/cli_common.hpp"
#include "services/cli/cmd_daemon_common.hpp"

namespace dragfleet::cli {

using nlohmann::json;

namespace {
constexpr double kDay = 86400.0;
constexpr double kRadToDeg = astro::constants::kRadToDeg;
}  // namespace

DaemonPhasingController::DaemonPhasingController(client::HttpClient client, std::string fleet, double job_timeout_s)
    : client_(std::move(client)), fleet_(std::move(fleet)), job_timeout_s_(job_timeout_s) {}

void DaemonPhasingController::configure(const std::vector<sim::PhasingSatelliteConfig>& satellites,
                                        const std::vector<double>& slots_rad,
                                        const sim::PhasingControllerOptions& o) {
  step_s_ = o.step_s;
  horizon_s_ = o.step_s * o.horizon_steps;
  if (std::abs(o.step_s - kDay) > 1e-9) {
    throw UsageError("--against: the daemon plans in steps of one day; this scenario's controller step is " +
                     std::to_string(o.step_s) + " s");
  }
  const json settings = {
      {"horizon_days", o.horizon_steps},
      {"annealing_iterations", static_cast<double>(o.commands.annealing.k_max)},
      {"max_od_age_days", o.max_od_age_s / kDay},
      {"fit_sample_step_s", o.fit.sample_step_s},
      {"authority_margin", o.authority_margin},
      {"plan_continuity", o.plan_continuity},
      {"per_pair_arrival", o.commands.per_pair_arrival},
      {"fractional_duty", o.commands.fractional_duty},
      {"state_filter", o.state_filter.enabled},
      {"od_position_sigma_m", o.state_filter.od_position_sigma_m},
      {"od_velocity_sigma_m_s", o.state_filter.od_velocity_sigma_m_s},
      {"reference_time_weight", o.allocation.reference_time_weight},
      {"low_drag_differential", o.model_low_drag_differential},
      {"keep_target_turn", o.keep_target_turn},
      {"joint_turns", o.commands.joint_turns},
      {"switching_feedback", o.commands.switching_feedback},
      {"reference_duty", o.commands.feedback.reference_duty},
      {"feedback_curve_factor", o.commands.feedback.curve_factor},
      {"release_unreachable_turn", o.release_unreachable_turn},
      {"turn_release_gain_days", o.turn_release_gain_s / kDay},
      {"max_turn_releases", o.max_turn_releases},
      {"reallocation_min_gain_fraction", o.allocation.hysteresis.min_relative_improvement},
      {"reallocation_min_gain_days", o.allocation.hysteresis.min_absolute_improvement_s / kDay},
      {"station_keeping_duty", o.commands.station_keeping.duty_cycle},
      {"slot_tolerance_deg", 2.0 * o.commands.station_keeping.box_half_width_rad * kRadToDeg},
      {"rate_tolerance_deg_per_day", 2.0 * o.commands.station_keeping.box_rate_rad_s * kRadToDeg * kDay},
  };
  expect_success(client_.post_json("/api/v1/fleets", json{{"name", fleet_},
                                                          {"method", "phasing"},
                                                          {"od_max_age_s", o.max_od_age_s},
                                                          {"settings", settings}}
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

sim::PhasingCyclePlan DaemonPhasingController::run_cycle(const astro::Epoch& epoch,
                                                        const std::vector<estimator::SatelliteOd>& od) {
  sim::PhasingCyclePlan plan;
  plan.epoch = epoch;
  plan.step_s = step_s_;
  const std::string base = "/api/v1/fleets/" + url_encode(fleet_);
  // 1. OD, as the OD system delivers it.
  json states = json::array();
  for (const auto& s : od) {
    states.push_back({{"satellite", s.id},
                      {"epoch", s.state.epoch.to_iso8601_utc(6)},
                      {"r_m", {s.state.r_eci_m.x(), s.state.r_eci_m.y(), s.state.r_eci_m.z()}},
                      {"v_m_s", {s.state.v_eci_m_s.x(), s.state.v_eci_m_s.y(), s.state.v_eci_m_s.z()}}});
  }
  expect_success(client_.post_json("/api/v1/ephemerides",
                                   json{{"fleet", fleet_}, {"frame", "GCRF"}, {"time_system", "UTC"}, {"states", states}}
                                       .dump()),
                 "--against: post OD");
  // 2. The cycle, as a job.
  const json submitted = expect_success(
      client_.post_json(base + "/cycles", json{{"cycle_epoch", epoch.to_iso8601_utc(6)}}.dump()), "--against: cycle");
  const json job = wait_for_job(client_, submitted.at("job_id").get<std::int64_t>(), job_timeout_s_);
  const json result = job.value("result", json::object());
  if (job.value("status", "") != "succeeded" || !result.contains("plan_version")) {
    std::string why = "no plan";
    if (job.contains("error") && job.at("error").is_string()) {
      why = job.at("error").get<std::string>();
    } else if (result.contains("message") && result.at("message").is_string()) {
      why = result.at("message").get<std::string>();
    }
    plan.status = why.find("stale") != std::string::npos ? sim::CycleStatus::kRefusedStale : sim::CycleStatus::kFailed;
    plan.message = "dragfleetd: " + why;
    return plan;
  }
  const std::int64_t version = result.at("plan_version").get<std::int64_t>();
  const json stored = expect_success(client_.get(base + "/plans/" + std::to_string(version)), "--against: plan");
  const json& outputs = stored.at("outputs");
  const json& details = outputs.value("details", json::object());
  plan.status = sim::CycleStatus::kPlanned;
  plan.message = outputs.value("message", std::string());
  plan.reference_id = details.value("reference", std::string());
  plan.seed = details.value("command_generator_seed", std::uint64_t{0});
  plan.fleet_phasing_time_s = outputs.at("phasing_time_s").is_number() ? outputs.at("phasing_time_s").get<double>()
                                                                        : INFINITY;
  plan.lower_bound_s = details.value("lower_bound_days", 0.0) * kDay;
  plan.nominal_lower_bound_s = plan.lower_bound_s;
  // 3. Per satellite: the plan's prediction and the commands in force for the horizon, acknowledged once
  //    "uploaded" (here: handed to the truth model).
  for (const auto& p : outputs.at("predictions")) {
    sim::SatelliteCommandPlan sp;
    sp.id = p.at("satellite").get<std::string>();
    sp.is_reference = sp.id == plan.reference_id;
    if (p.at("slot_deg").is_number()) sp.slot_rad = p.at("slot_deg").get<double>() / kRadToDeg;
    sp.phasing_time_s = p.at("phasing_time_s").is_number() ? p.at("phasing_time_s").get<double>() : INFINITY;
    const std::string range = "?satellite=" + url_encode(sp.id) + "&from=" + url_encode(epoch.to_iso8601_utc(6)) +
                              "&to=" + url_encode((epoch + horizon_s_).to_iso8601_utc(6));
    const json cmds = expect_success(client_.get(base + "/commands" + range), "--against: commands");
    std::vector<sim::DragWindow> windows;
    std::map<std::int64_t, std::vector<std::int64_t>> pending;
    for (const auto& c : cmds.at("commands")) {
      const json& profile = c.at("profile");
      const double duty = profile.is_object() && profile.contains("duty") ? profile.at("duty").get<double>() : 1.0;
      if (profile.is_object() && profile.contains("period_s")) duty_period_s_ = profile.at("period_s").get<double>();
      windows.push_back({astro::Epoch::parse_iso8601(c.at("start").get<std::string>()),
                         astro::Epoch::parse_iso8601(c.at("end").get<std::string>()), duty});
      if (c.at("acknowledged_at").is_null()) {
        pending[c.at("plan_version").get<std::int64_t>()].push_back(c.at("id").get<std::int64_t>());
      }
    }
    for (const auto& [v, ids] : pending) {
      expect_success(client_.post_json(base + "/commands/" + std::to_string(v) + "/ack",
                                       json{{"satellite", sp.id}, {"command_ids", ids}, {"note", "simulate --against"}}
                                           .dump()),
                     "--against: ack");
    }
    sp.schedule = sim::HighDragSchedule(std::move(windows), duty_period_s_);
    plan.satellites.push_back(std::move(sp));
  }
  return plan;
}

}  // namespace dragfleet::cli
