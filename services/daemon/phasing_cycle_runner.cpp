#include "services/daemon/phasing_cycle_runner.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <random>

#include "allocator/slot_vector.hpp"
#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "services/daemon/fleet_settings.hpp"
#include "sim/phasing_controller.hpp"

namespace dragfleet::service {

namespace {
constexpr double kDeg = astro::constants::kDegToRad;
constexpr double kDay = astro::constants::kSecondsPerDay;

/// What the next cycle needs of this plan (sim::PhasingController::run_cycle's `previous`).
nlohmann::json warm_start_json(const sim::PhasingCyclePlan& plan) {
  nlohmann::json sats = nlohmann::json::array();
  std::size_t row = 0;
  for (const auto& sp : plan.satellites) {
    nlohmann::json j = {{"id", sp.id}, {"is_reference", sp.is_reference}, {"slot_index", sp.slot_index}};
    j["commands"] = sp.is_reference ? plan.commands.reference : plan.commands.satellites.at(row++);
    // The state the plan started from and its target (keep_target_turn carries the target's whole turn from it),
    // and the turn releases so far (release_unreachable_turn).
    j["theta_rad"] = sp.theta_rad;
    j["theta_dot_rad_s"] = sp.theta_dot_rad_s;
    j["target_theta_rad"] = sp.target_theta_rad;
    j["turn_releases"] = sp.turn_releases;
    if (sp.filtered) {
      // The state filter's memory: its prediction and the covariance.
      j["predicted_theta_rad"] = sp.predicted_theta_rad;
      j["predicted_theta_dot_rad_s"] = sp.predicted_theta_dot_rad_s;
      j["filtered"] = {sp.filtered->theta_rad, sp.filtered->theta_dot_rad_s, sp.filtered->p_tt, sp.filtered->p_tv,
                       sp.filtered->p_vv};
    }
    sats.push_back(std::move(j));
  }
  return {{"epoch_tai_s", plan.epoch.tai_seconds_since_j2000()},
          {"step_s", plan.step_s},
          {"reference", plan.reference_id},
          {"phasing_steps", plan.phasing_steps},
          {"satellites", sats}};
}

/// The previous plan for the controller from the stored outputs of the plan in force; none if it has no warm-start
/// record (a plan of an older version, another runner) or the record is malformed (then the cycle starts afresh).
std::optional<sim::PhasingCyclePlan> warm_start_of(const std::optional<nlohmann::json>& previous) {
  if (!previous || !previous->is_object() || !previous->contains("details")) return std::nullopt;
  const nlohmann::json& d = previous->at("details");
  if (!d.is_object() || !d.contains("warm_start")) return std::nullopt;
  try {
    const nlohmann::json& w = d.at("warm_start");
    sim::PhasingCyclePlan p;
    p.status = sim::CycleStatus::kPlanned;
    p.epoch = astro::Epoch::from_tai_seconds_since_j2000(w.at("epoch_tai_s").get<double>());
    p.step_s = w.at("step_s").get<double>();
    p.reference_id = w.at("reference").get<std::string>();
    p.phasing_steps = w.at("phasing_steps").get<std::size_t>();
    for (const auto& j : w.at("satellites")) {
      sim::SatelliteCommandPlan sp;
      sp.id = j.at("id").get<std::string>();
      sp.is_reference = j.at("is_reference").get<bool>();
      sp.slot_index = j.at("slot_index").get<std::size_t>();
      sp.theta_rad = j.value("theta_rad", 0.0);
      sp.theta_dot_rad_s = j.value("theta_dot_rad_s", 0.0);
      // A record without its target (older versions) keeps no turn: NaN, which the controller does not keep.
      sp.target_theta_rad = j.value("target_theta_rad", std::numeric_limits<double>::quiet_NaN());
      sp.turn_releases = j.value("turn_releases", 0);
      if (j.contains("filtered")) {
        const auto f = j.at("filtered").get<std::vector<double>>();
        if (f.size() != 5) throw std::runtime_error("filtered needs 5 values");
        sp.theta_rad = j.at("theta_rad").get<double>();
        sp.theta_dot_rad_s = j.at("theta_dot_rad_s").get<double>();
        sp.predicted_theta_rad = j.at("predicted_theta_rad").get<std::vector<double>>();
        sp.predicted_theta_dot_rad_s = j.at("predicted_theta_dot_rad_s").get<std::vector<double>>();
        sp.filtered = estimator::PairEstimate{f[0], f[1], f[2], f[3], f[4]};
      }
      auto commands = j.at("commands").get<std::vector<double>>();
      if (sp.is_reference) {
        p.commands.reference = std::move(commands);
      } else {
        p.commands.satellites.push_back(std::move(commands));
      }
      p.satellites.push_back(std::move(sp));
    }
    return p;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

PhasingCycleRunner::PhasingCycleRunner(std::string space_weather_file) : space_weather_(std::move(space_weather_file)) {}

CycleOutcome PhasingCycleRunner::run(const FleetCycleRequest& request, JobControl& control) {
  CycleOutcome out;
  const std::size_t n = request.satellites.size();
  std::vector<sim::PhasingSatelliteConfig> sats;
  for (const auto& s : request.satellites) {
    if (!(s.bc_low_kg_m2 > s.bc_high_kg_m2) || !(s.bc_high_kg_m2 > 0.0)) {
      out.message = "satellite '" + s.id + "' needs bc_low_kg_m2 > bc_high_kg_m2 > 0 for the phasing controller";
      return out;
    }
    sats.push_back({s.id, s.bc_low_kg_m2, s.bc_high_kg_m2});
  }
  std::vector<double> slots;
  switch (request.slots.kind) {
    case SlotPlanKind::kEqual: slots = allocator::equally_spaced_slots(n); break;
    case SlotPlanKind::kFixed: slots = allocator::fixed_spacing_slots(n, request.slots.spacing_deg * kDeg); break;
    case SlotPlanKind::kCustom: {
      std::vector<double> rad;
      for (double d : request.slots.angles_deg) rad.push_back(d * kDeg);
      slots = allocator::custom_slots(rad);
      break;
    }
  }
  sim::PhasingControllerOptions opt;
  opt.horizon_steps = static_cast<int>(number_setting(request.settings, "horizon_days", 200.0));
  opt.commands.annealing.k_max = static_cast<std::uint64_t>(number_setting(request.settings, "annealing_iterations", 3e5));
  opt.max_od_age_s = number_setting(request.settings, "max_od_age_days", 3.0) * kDay;
  opt.fit.sample_step_s = number_setting(request.settings, "fit_sample_step_s", opt.fit.sample_step_s);
  opt.authority_margin = number_setting(request.settings, "authority_margin", opt.authority_margin);
  opt.plan_continuity = bool_setting(request.settings, "plan_continuity", opt.plan_continuity);
  opt.model_low_drag_differential =
      bool_setting(request.settings, "low_drag_differential", opt.model_low_drag_differential);
  opt.keep_target_turn = bool_setting(request.settings, "keep_target_turn", opt.keep_target_turn);
  opt.release_unreachable_turn =
      bool_setting(request.settings, "release_unreachable_turn", opt.release_unreachable_turn);
  opt.turn_release_gain_s =
      number_setting(request.settings, "turn_release_gain_days", opt.turn_release_gain_s / kDay) * kDay;
  // Clamped before the cast (a negative value stays negative and is refused by validate()).
  opt.max_turn_releases = static_cast<int>(std::clamp(
      number_setting(request.settings, "max_turn_releases", static_cast<double>(opt.max_turn_releases)), -1.0, 1000.0));
  opt.commands.joint_turns = bool_setting(request.settings, "joint_turns", opt.commands.joint_turns);
  opt.commands.switching_feedback =
      bool_setting(request.settings, "switching_feedback", opt.commands.switching_feedback);
  opt.commands.feedback.reference_duty =
      number_setting(request.settings, "reference_duty", opt.commands.feedback.reference_duty);
  opt.commands.feedback.curve_factor =
      number_setting(request.settings, "feedback_curve_factor", opt.commands.feedback.curve_factor);
  opt.commands.per_pair_arrival = bool_setting(request.settings, "per_pair_arrival", opt.commands.per_pair_arrival);
  opt.commands.fractional_duty = bool_setting(request.settings, "fractional_duty", opt.commands.fractional_duty);
  opt.commands.station_keeping.fractional_duty = opt.commands.fractional_duty;
  opt.state_filter.enabled = bool_setting(request.settings, "state_filter", opt.state_filter.enabled);
  opt.state_filter.od_position_sigma_m =
      number_setting(request.settings, "od_position_sigma_m", opt.state_filter.od_position_sigma_m);
  opt.state_filter.od_velocity_sigma_m_s =
      number_setting(request.settings, "od_velocity_sigma_m_s", opt.state_filter.od_velocity_sigma_m_s);
  opt.allocation.reference_time_weight =
      number_setting(request.settings, "reference_time_weight", opt.allocation.reference_time_weight);
  opt.allocation.hysteresis.min_relative_improvement =
      number_setting(request.settings, "reallocation_min_gain_fraction", opt.allocation.hysteresis.min_relative_improvement);
  opt.allocation.hysteresis.min_absolute_improvement_s =
      number_setting(request.settings, "reallocation_min_gain_days", opt.allocation.hysteresis.min_absolute_improvement_s / kDay) *
      kDay;
  opt.commands.station_keeping.duty_cycle =
      number_setting(request.settings, "station_keeping_duty", opt.commands.station_keeping.duty_cycle);
  // The station-keeping box: half the phasing tolerances (as the simulator's scenarios define them).
  if (request.settings.is_object() && request.settings.contains("slot_tolerance_deg")) {
    opt.commands.station_keeping.box_half_width_rad = 0.5 * number_setting(request.settings, "slot_tolerance_deg", 0.0) * kDeg;
  }
  if (request.settings.is_object() && request.settings.contains("rate_tolerance_deg_per_day")) {
    opt.commands.station_keeping.box_rate_rad_s =
        0.5 * number_setting(request.settings, "rate_tolerance_deg_per_day", 0.0) * kDeg / kDay;
  }
  opt.validate();
  if (request.reference_satellite) opt.fit.reference_id = *request.reference_satellite;
  const auto seed = static_cast<std::uint64_t>(number_setting(request.settings, "seed", 1.0));
  auto atmosphere = std::make_shared<astro::Nrlmsise00Atmosphere>(space_weather_.get());
  const sim::PhasingController controller(sats, slots, atmosphere, opt);
  control.report_progress({{"stage", "planning"}, {"satellites", n}});
  std::mt19937_64 rng(seed);
  // The plan in force is kept by the service as JSON; its "warm_start" details (written below) give the controller
  // the previous reference, slot assignment, command schedule and arrival step, so that the daily cycle continues
  // the campaign (slot hysteresis, plan continuity) exactly as the simulator's closed loop does.
  const std::optional<sim::PhasingCyclePlan> previous = warm_start_of(request.previous_plan);
  const sim::PhasingCyclePlan plan =
      controller.run_cycle(request.cycle_epoch, request.od, previous ? &*previous : nullptr, rng);
  out.details["warm_start_from_previous_plan"] = previous.has_value();
  out.message = plan.message;
  out.details["seed"] = seed;
  out.details["command_generator_seed"] = plan.seed;
  out.details["reference"] = plan.reference_id;
  if (plan.status != sim::CycleStatus::kPlanned) {
    out.status = CycleStatus::kFailed;
    return out;
  }
  out.status = CycleStatus::kSucceeded;
  out.phasing_time_s = std::isfinite(plan.fleet_phasing_time_s) ? std::optional<double>(plan.fleet_phasing_time_s)
                                                                 : std::nullopt;
  double decay = 0.0;
  nlohmann::json assignment = nlohmann::json::object();
  for (const auto& sp : plan.satellites) {
    SatelliteCommands cmds;
    cmds.satellite = sp.id;
    for (const auto& w : sp.schedule.windows()) {
      CommandWindow cw;
      cw.start = w.start;
      cw.end = w.end;
      cw.kind = CommandKind::kHighDrag;
      if (w.duty < 1.0) cw.profile = {{"duty", w.duty}, {"period_s", sp.schedule.duty_period_s()}};
      cmds.windows.push_back(cw);
    }
    out.commands.push_back(std::move(cmds));
    SatellitePrediction pred;
    pred.satellite = sp.id;
    for (std::size_t k = 0; k < sp.predicted_theta_rad.size(); ++k) {
      pred.theta.push_back({plan.epoch + static_cast<double>(k) * plan.step_s, sp.predicted_theta_rad[k]});
    }
    if (!sp.is_reference) {
      pred.slot_deg = sp.slot_rad / kDeg;
      if (std::isfinite(sp.phasing_time_s)) pred.phasing_time_s = sp.phasing_time_s;
      assignment[sp.id] = sp.slot_rad / kDeg;
    }
    out.predictions.push_back(std::move(pred));
    decay = std::max(decay, sp.altitude_lost_m);
  }
  out.decay_cost_m = decay;
  out.details["slot_assignment"] = assignment;
  nlohmann::json rel = nlohmann::json::array();
  for (const auto& s : plan.estimate.satellites) {
    rel.push_back({{"satellite", s.id},
                   {"theta_deg", s.theta_rad / kDeg},
                   {"theta_dot_deg_per_day", s.theta_dot_rad_s / kDeg * kDay},
                   {"theta_sigma_deg", s.theta_sigma_rad / kDeg},
                   {"theta_dot_sigma_deg_per_day", s.theta_dot_sigma_rad_s / kDeg * kDay},
                   {"residual_rms_deg", s.residual_rms_rad / kDeg},
                   {"mean_a_m", s.mean_a_m},
                   {"od_epoch", s.od_epoch.to_iso8601_utc(3)}});
  }
  out.details["relative_state"] = {{"epoch", plan.estimate.epoch.to_iso8601_utc(3)},
                                   {"reference", plan.reference_id},
                                   {"satellites", rel}};
  nlohmann::json ca = {{"step_days", plan.authority.step_s / kDay}, {"q_ref_pa", plan.authority.q_ref_pa}};
  ca["theta_ddot_deg_per_day2"] = nlohmann::json::object();
  for (std::size_t i = 0; i < plan.authority.ids.size(); ++i) {
    std::vector<double> v;
    for (double x : plan.authority.theta_ddot_rad_s2[i]) v.push_back(x / kDeg * kDay * kDay);
    ca["theta_ddot_deg_per_day2"][plan.authority.ids[i]] = v;
  }
  out.details["control_authority"] = ca;
  nlohmann::json bc = nlohmann::json::array();
  for (const auto& s : controller.satellites()) {
    bc.push_back({{"satellite", s.id}, {"bc_low_kg_m2", s.bc_low_kg_m2}, {"bc_high_kg_m2", s.bc_high_kg_m2}});
  }
  out.details["bc_estimates"] = bc;
  out.details["lower_bound_days"] = plan.nominal_lower_bound_s / kDay;
  out.details["continued_previous_plan"] = plan.continued_previous;
  out.details["warm_start"] = warm_start_json(plan);
  return out;
}

}  // namespace dragfleet::service
