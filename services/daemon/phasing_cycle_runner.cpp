#include "services/daemon/phasing_cycle_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>

#include "allocator/slot_vector.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "controller/model_factory.hpp"
#include "controller/phasing_campaign.hpp"
#include "controller/phasing_campaign_state.hpp"
#include "controller/phasing_options_codec.hpp"

namespace dragfleet::service {

namespace {

/// A number as JSON, null when it is not finite (a bound the controller cannot give).
nlohmann::json finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
constexpr double kDeg = astro::constants::kDegToRad;
constexpr double kDay = astro::constants::kSecondsPerDay;

/// The plan's phasing-time interval and the satellites' lifetimes (issue 21), every number finite: a lifetime the
/// controller cannot bound (no modelled decay) is null.
nlohmann::json prediction_json(const controller::PhasingCyclePlan& plan) {
  const auto& p = plan.prediction;
  return {{"p10_s", p.p10_s},
          {"p50_s", p.p50_s},
          {"p90_s", p.p90_s},
          {"nominal_s", p.nominal_s},
          {"cap_s", p.cap_s},
          {"status", controller::to_string(p.status)},
          {"message", p.message},
          {"samples", p.samples},
          {"capped_samples", p.capped_samples},
          {"pairs_beyond_horizon", p.pairs_beyond_horizon},
          {"pairs_unreachable", p.pairs_unreachable},
          {"reassigned", p.reassigned},
          {"authority_factor", p.authority_factor}};
}

/// The authority the closed loop sees (controller::FleetAuthorityScale and each pair's estimate,
/// estimator/authority_scale_filter.hpp): true over modelled, with sigmas; null where nothing is estimated.
nlohmann::json authority_scale_json(const controller::PhasingCyclePlan& plan) {
  const auto& f = plan.authority_scale;
  nlohmann::json satellites = nlohmann::json::object();
  for (const auto& s : plan.satellites) {
    if (!s.authority_scale) continue;
    satellites[s.id] = {{"scale", finite(s.authority_scale->satellite_scale())},
                        {"sigma", finite(s.authority_scale->satellite_scale_sigma())},
                        {"reference_scale", finite(s.authority_scale->reference_scale())},
                        {"reference_sigma", finite(s.authority_scale->reference_scale_sigma())}};
  }
  return {{"scale", f.pairs > 0 ? finite(f.scale) : nlohmann::json(nullptr)},
          {"sigma", finite(f.sigma)},
          {"spread", f.pairs > 0 ? finite(f.spread) : nlohmann::json(nullptr)},
          {"pairs", f.pairs},
          {"satellites", satellites}};
}

nlohmann::json lifetime_json(const controller::PhasingCyclePlan& plan, double reentry_altitude_m) {
  nlohmann::json satellites = nlohmann::json::object();
  for (const auto& s : plan.satellites) satellites[s.id] = finite(s.remaining_lifetime_s);
  return {{"reentry_altitude_m", reentry_altitude_m},
          {"remaining_lifetime_s", satellites},
          {"earliest_reentry_s", finite(plan.earliest_reentry_s)},
          {"earliest_reentry_satellite", plan.earliest_reentry_id.empty() ? nlohmann::json(nullptr)
                                                                          : nlohmann::json(plan.earliest_reentry_id)},
          {"reentry_before_phasing", plan.reentry_warning}};
}

/// The phasing-time / altitude trade (controller::DutyTradeOption): one entry per base duty, every number finite
/// (a lifetime the controller cannot bound is null).
nlohmann::json duty_trade_json(const controller::PhasingCyclePlan& plan) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& o : plan.duty_trade) {
    out.push_back({{"reference_duty", o.reference_duty},
                   {"in_force", o.in_force},
                   {"p10_s", o.p10_s},
                   {"p50_s", o.p50_s},
                   {"p90_s", o.p90_s},
                   {"altitude_loss_m", o.altitude_loss_m},
                   {"altitude_loss_satellite", o.altitude_loss_id},
                   {"earliest_reentry_s", finite(o.earliest_reentry_s)},
                   {"earliest_reentry_satellite", o.earliest_reentry_id},
                   {"reentry_before_phasing", o.reentry_before_phasing}});
  }
  return out;
}

std::string reentry_warning(const controller::PhasingCyclePlan& plan) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "re-entry before phasing: '%s' re-enters in %.1f days at its planned duty, the fleet's "
                "P90 phasing time is %.1f days", plan.earliest_reentry_id.c_str(), plan.earliest_reentry_s / kDay,
                plan.prediction.p90_s / kDay);
  return buf;
}

std::vector<double> slot_vector(const SlotPlanConfig& slots, std::size_t n) {
  switch (slots.kind) {
    case SlotPlanKind::kEqual: return allocator::equally_spaced_slots(n);
    case SlotPlanKind::kFixed: return allocator::fixed_spacing_slots(n, slots.spacing_deg * kDeg);
    case SlotPlanKind::kCustom: {
      std::vector<double> rad;
      for (double d : slots.angles_deg) rad.push_back(d * kDeg);
      return allocator::custom_slots(rad);
    }
  }
  throw InvalidArgument("unknown slot plan");
}

/// The fleet's satellites with their configured (prior) BCs; a satellite without them cannot be planned for.
std::vector<controller::PhasingSatelliteConfig> fleet_priors(const std::vector<SatelliteConfig>& satellites,
                                                             std::string& problem) {
  std::vector<controller::PhasingSatelliteConfig> out;
  for (const auto& s : satellites) {
    if (!(s.bc_low_kg_m2 > s.bc_high_kg_m2) || !(s.bc_high_kg_m2 > 0.0)) {
      problem = "satellite '" + s.id + "' needs bc_low_kg_m2 > bc_high_kg_m2 > 0 for the phasing controller";
      return {};
    }
    out.push_back({s.id, s.bc_low_kg_m2, s.bc_high_kg_m2});
  }
  return out;
}

nlohmann::json commands_and_predictions(const controller::PhasingCyclePlan& plan, CycleOutcome& out) {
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
  return assignment;
}

nlohmann::json relative_state_json(const controller::PhasingCyclePlan& plan) {
  nlohmann::json rel = nlohmann::json::array();
  for (const auto& s : plan.estimate.satellites) {
    rel.push_back({{"satellite", s.id},
                   {"theta_deg", s.theta_rad / kDeg},
                   {"theta_dot_deg_per_day", s.theta_dot_rad_s / kDeg * kDay},
                   {"theta_sigma_deg", s.theta_sigma_rad / kDeg},
                   {"theta_dot_sigma_deg_per_day", s.theta_dot_sigma_rad_s / kDeg * kDay},
                   {"residual_rms_deg", s.residual_rms_rad / kDeg},
                   {"mean_a_m", s.mean_a_m},
                   {"od_epoch", s.od_epoch.to_iso8601_utc(3)},
                   {"od_source", estimator::to_string(s.od_source)}});
  }
  return {{"epoch", plan.estimate.epoch.to_iso8601_utc(3)}, {"reference", plan.reference_id}, {"satellites", rel}};
}

nlohmann::json authority_json(const controller::PhasingCyclePlan& plan) {
  nlohmann::json ca = {{"step_days", plan.authority.step_s / kDay}, {"q_ref_pa", plan.authority.q_ref_pa}};
  ca["theta_ddot_deg_per_day2"] = nlohmann::json::object();
  for (std::size_t i = 0; i < plan.authority.ids.size(); ++i) {
    std::vector<double> v;
    for (double x : plan.authority.theta_ddot_rad_s2[i]) v.push_back(x / kDeg * kDay * kDay);
    ca["theta_ddot_deg_per_day2"][plan.authority.ids[i]] = v;
  }
  return ca;
}

/// The BCs in force after the cycle (estimated, or the prior where nothing was learnt yet) next to the priors.
nlohmann::json ballistics_json(const controller::PhasingCyclePlan& plan,
                               const std::vector<controller::PhasingSatelliteConfig>& priors) {
  nlohmann::json bc = nlohmann::json::array();
  for (const auto& s : plan.ballistics) {
    const auto prior = std::find_if(priors.begin(), priors.end(), [&](const auto& p) { return p.id == s.id; });
    const bool estimated = prior != priors.end() &&
                           (prior->bc_low_kg_m2 != s.bc_low_kg_m2 || prior->bc_high_kg_m2 != s.bc_high_kg_m2);
    bc.push_back({{"satellite", s.id},
                  {"bc_low_kg_m2", s.bc_low_kg_m2},
                  {"bc_high_kg_m2", s.bc_high_kg_m2},
                  {"source", estimated ? "estimated" : "prior"},
                  {"prior_bc_low_kg_m2", prior != priors.end() ? nlohmann::json(prior->bc_low_kg_m2) : nlohmann::json(nullptr)},
                  {"prior_bc_high_kg_m2", prior != priors.end() ? nlohmann::json(prior->bc_high_kg_m2) : nlohmann::json(nullptr)}});
  }
  return bc;
}

/// The plan's close-approach screening (controller/plan_screening.hpp): the encounters below the threshold and the
/// closest approach of every pair over the span screened ("lower_bound": a pair proved far and not propagated, its
/// distance a lower bound; min_separation_m is then the smallest of the exact minima and the bounds).
nlohmann::json close_approaches_json(const controller::CloseApproachScreen& screen) {
  nlohmann::json approaches = nlohmann::json::array();
  for (const auto& c : screen.approaches) {
    approaches.push_back({{"satellites", {c.first_id, c.second_id}},
                          {"epoch", c.epoch.to_iso8601_utc(3)},
                          {"distance_m", c.distance_m},
                          {"radial_m", c.radial_m},
                          {"along_track_m", c.along_track_m},
                          {"cross_track_m", c.cross_track_m},
                          {"relative_speed_m_s", c.relative_speed_m_s},
                          {"passes", c.passes}});
  }
  nlohmann::json pairs = nlohmann::json::array();
  double closest = std::numeric_limits<double>::infinity();
  for (const auto& m : screen.pair_minima) {
    pairs.push_back({{"satellites", {m.first_id, m.second_id}}, {"epoch", m.epoch.to_iso8601_utc(3)},
                     {"distance_m", m.distance_m}, {"lower_bound", m.lower_bound}});
    closest = std::min(closest, m.distance_m);
  }
  return {{"threshold_m", screen.threshold_m},
          {"from", screen.from.to_iso8601_utc(3)},
          {"to", screen.to.to_iso8601_utc(3)},
          {"min_separation_m", std::isfinite(closest) ? nlohmann::json(closest) : nlohmann::json(nullptr)},
          {"approaches", approaches},
          {"pair_minima", pairs}};
}

/// Per satellite, the contact its new commands go up at (controller/uplink_plan.hpp), or that none was usable.
nlohmann::json uplink_json(const controller::PhasingCyclePlan& plan) {
  nlohmann::json sats = nlohmann::json::object();
  for (const auto& sp : plan.satellites) {
    if (!sp.uplink) {
      sats[sp.id] = {{"missed", true}};
      continue;
    }
    sats[sp.id] = {{"missed", false},
                   {"station", sp.uplink->station},
                   {"rise", sp.uplink->rise.to_iso8601_utc(3)},
                   {"set", sp.uplink->set.to_iso8601_utc(3)},
                   {"effective", sp.uplink->effective.to_iso8601_utc(3)},
                   // exact (whole TAI seconds since J2000 TAI, fraction): what a client flying the plan needs
                   {"effective_tai", {sp.uplink->effective.tai_whole_seconds(), sp.uplink->effective.tai_fraction_seconds()}}};
  }
  return {{"cycle_epoch", plan.epoch.to_iso8601_utc(3)}, {"satellites", sats}};
}

/// Per satellite, its blackouts from the cycle epoch on (controller/blackout.hpp): no high drag in [start, end).
nlohmann::json blackouts_json(const controller::PhasingCyclePlan& plan, const controller::BlackoutOptions& options) {
  nlohmann::json rules = nlohmann::json::array();
  for (const auto r : options.rules) rules.push_back(controller::to_string(r));
  nlohmann::json sats = nlohmann::json::object();
  for (const auto& sp : plan.satellites) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& b : sp.blackouts) {
      list.push_back({{"start", b.start.to_iso8601_utc(3)},
                      {"end", b.end.to_iso8601_utc(3)},
                      {"reason", b.reason},
                      {"duration_s", b.end - b.start}});
    }
    sats[sp.id] = list;
  }
  return {{"cycle_epoch", plan.epoch.to_iso8601_utc(3)},
          {"drag_mode", "low"},
          {"rules", rules},
          {"near_contact_min", options.near_contact_s / 60.0},
          {"span_hours", options.span_s / 3600.0},
          {"satellites", sats}};
}

}  // namespace

PhasingCycleRunner::PhasingCycleRunner(std::string space_weather_file, std::vector<controller::GroundStation> stations)
    : space_weather_(std::move(space_weather_file)), stations_(std::move(stations)) {}

CycleOutcome PhasingCycleRunner::run(const FleetCycleRequest& request, JobControl& control) {
  CycleOutcome out;
  const std::vector<SatelliteConfig>& fleet_config =
      request.fleet_satellites.empty() ? request.satellites : request.fleet_satellites;
  std::string problem;
  const std::vector<controller::PhasingSatelliteConfig> priors = fleet_priors(fleet_config, problem);
  if (!problem.empty()) {
    out.message = problem;
    return out;
  }
  // The one codec: the settings were checked when the fleet was created or patched; a stored document an older
  // version accepted and this one refuses fails the cycle with the key's path.
  controller::PhasingCampaignOptions options = controller::decode_phasing_options(request.settings, "fleet settings");
  if (request.reference_satellite) options.controller.fit.reference_id = *request.reference_satellite;
  if (options.uplink.enabled || options.blackouts.near_contact_s > 0.0) {
    if (stations_.empty()) {
      out.message = std::string(options.uplink.enabled ? "uplink_at_contacts" : "no_high_drag_near_contact_min") +
                    " needs the deployment's ground stations ([ground_stations]); none are loaded";
      return out;
    }
    options.uplink.stations = stations_;
  }
  // The campaign continues from the state stored with the plan in force. A document this version cannot read (a
  // newer or damaged one) must not stop the fleet for good: the campaign starts afresh and the plan says so.
  controller::PhasingCampaignState state;
  std::string reset_reason;
  if (request.campaign_state) {
    try {
      state = controller::campaign_state_from_json(*request.campaign_state);
    } catch (const controller::OptionsError& e) {
      reset_reason = e.what();
    }
  }
  // The space weather the plan is made with (controller/model_factory.hpp): the file, or persistence issued at
  // the cycle epoch - in a replay of a past campaign never what was observed after the cycle.
  const controller::PlanningSpaceWeather known = controller::make_planning_space_weather(
      options.space_weather_forecast, options.atmosphere == "nrlmsise00" ? space_weather_.get() : nullptr,
      &request.cycle_epoch);
  controller::PhasingCampaign campaign(priors, slot_vector(request.slots, fleet_config.size()),
                                       controller::make_atmosphere(options.atmosphere, known.weather), options,
                                       std::move(state));
  control.report_progress({{"stage", "planning"}, {"satellites", request.od.size()}});
  const controller::PhasingCyclePlan plan = campaign.run_cycle(request.cycle_epoch, request.od);
  out.details["continued_campaign"] = request.campaign_state.has_value() && reset_reason.empty();
  out.message = plan.message;
  if (!reset_reason.empty()) {
    out.details["campaign_state_reset"] = reset_reason;
    out.message += "; the stored campaign state could not be read (" + reset_reason + "): a new campaign was started";
  }
  out.details["seed"] = options.seed;
  out.details["command_generator_seed"] = plan.seed;
  out.details["reference"] = plan.reference_id;
  if (plan.status != controller::CycleStatus::kPlanned) {
    out.status = CycleStatus::kFailed;
    return out;
  }
  out.status = CycleStatus::kSucceeded;
  out.phasing_time_s = std::isfinite(plan.fleet_phasing_time_s) ? std::optional<double>(plan.fleet_phasing_time_s)
                                                                 : std::nullopt;
  out.details["slot_assignment"] = commands_and_predictions(plan, out);
  out.details["relative_state"] = relative_state_json(plan);
  out.details["control_authority"] = authority_json(plan);
  out.details["bc_estimates"] = ballistics_json(plan, priors);
  out.details["bc_estimation"] = options.bc_estimation;
  out.details["lower_bound_days"] = std::isfinite(plan.nominal_lower_bound_s)
                                        ? nlohmann::json(plan.nominal_lower_bound_s / kDay)
                                        : nlohmann::json(nullptr);
  out.details["planner"] = controller::to_string(options.controller.method);
  if (options.uplink.enabled) out.details["uplink"] = uplink_json(plan);
  if (options.blackouts.any()) out.details["blackouts"] = blackouts_json(plan, options.blackouts);
  if (options.close_approach.span_s > 0.0 && !plan.close_approaches.pair_minima.empty()) {
    out.details["close_approaches"] = close_approaches_json(plan.close_approaches);
    if (!plan.close_approaches.approaches.empty()) {
      out.details["warnings"] = {controller::close_approach_warning(plan.close_approaches)};
    }
  }
  out.details["phasing_time_prediction"] = prediction_json(plan);
  out.details["authority_scale"] = authority_scale_json(plan);
  out.details["lifetime"] = lifetime_json(plan, options.controller.lifetime.reentry_altitude_m);
  out.details["duty_trade"] = duty_trade_json(plan);
  if (plan.reentry_warning) {
    if (!out.details.contains("warnings")) out.details["warnings"] = nlohmann::json::array();
    out.details["warnings"].push_back(reentry_warning(plan));
  }
  out.campaign_state = controller::campaign_state_to_json(campaign.state());
  return out;
}

}  // namespace dragfleet::service
