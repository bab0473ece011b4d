#include "controller/phasing_options_codec.hpp"

#include <algorithm>

#include "astro/core/constants.hpp"
#include "controller/blackout_options_codec.hpp"
#include "controller/model_factory.hpp"

namespace dragfleet::controller {

using nlohmann::json;

namespace {

constexpr double kDay = astro::constants::kSecondsPerDay;
/// The annealed_windows planner's default of per_pair_arrival (read_planner).
constexpr bool kAnnealedPerPairArrivalDefault = true;

PlanningMethod method_of(const std::string& name) {
  if (name == "fractional_duty") return PlanningMethod::kFractionalDuty;
  if (name == "switching_feedback") return PlanningMethod::kSwitchingFeedback;
  return PlanningMethod::kAnnealedWindows;
}

/// The planner and the options that belong to it; an option of another planner is refused.
void read_planner(JsonObjectReader& r, PhasingCampaignOptions& o) {
  PhasingControllerOptions& c = o.controller;
  c.method = method_of(r.string("planner", to_string(c.method),
                                {"annealed_windows", "fractional_duty", "switching_feedback"}));
  const bool feedback = c.method == PlanningMethod::kSwitchingFeedback;
  for (const char* k : {"reference_duty", "feedback_curve_factor", "release_unreachable_turn", "turn_release_gain_days",
                        "max_turn_releases", "feedback_anchor", "feedback_approach_days"}) {
    if (!feedback && r.has(k)) r.fail(k, std::string("applies to planner 'switching_feedback' only, not '") +
                                             to_string(c.method) + "'");
  }
  if (feedback && r.has("per_pair_arrival")) {
    r.fail("per_pair_arrival", "does not apply to planner 'switching_feedback' (every pair arrives on its own there)");
  }
  // per_pair_arrival defaults to on with annealed_windows (issue 21): with one common arrival step the daily replan
  // lets the pairs off the critical path coast past their slots and the fleet's arrival recede by about a day a day
  // (flock2p: 559 of 560 plans converged, each 250-370 days ahead; not phased, 119 deg at day 559; with it phased
  // at day 480, docs/HISTORY.md). fractional_duty keeps the struct's default.
  const bool per_pair_default =
      c.method == PlanningMethod::kAnnealedWindows ? kAnnealedPerPairArrivalDefault : c.commands.per_pair_arrival;
  c.commands.per_pair_arrival = r.boolean("per_pair_arrival", per_pair_default);
  c.commands.feedback.reference_duty = r.number("reference_duty", c.commands.feedback.reference_duty, 0.01, 0.9);
  c.commands.feedback.curve_factor = r.number("feedback_curve_factor", c.commands.feedback.curve_factor, 0.1, 1.0);
  c.release_unreachable_turn = r.boolean("release_unreachable_turn", c.release_unreachable_turn);
  c.turn_release_gain_s = from_settings_unit(r.number("turn_release_gain_days", to_settings_unit(c.turn_release_gain_s, kDays), 0.0, 10000.0), kDays);
  c.max_turn_releases = static_cast<int>(r.integer("max_turn_releases", c.max_turn_releases, 0, 100));
  // "reference": the reference flies the base duty; "fleet": every satellite, the reference too, steers against
  // the fleet's anchor (command_gen/feedback_anchor.hpp).
  c.feedback_anchor = r.string("feedback_anchor", c.feedback_anchor ? "fleet" : "reference", {"reference", "fleet"}) == "fleet";
  // 0: the linear zone near the slot from the slot tolerance (command_gen::SwitchingFeedbackOptions::
  // approach_distance_rad); > 0: a fixed time constant in days.
  const double approach_days =
      r.number("feedback_approach_days", o.feedback_approach_fixed ? to_settings_unit(c.commands.feedback.approach_time_constant_s, kDays) : 0.0, 0.0, 365.0);
  o.feedback_approach_fixed = approach_days > 0.0;
  if (o.feedback_approach_fixed) c.commands.feedback.approach_time_constant_s = from_settings_unit(approach_days, kDays);
}

void read_models(JsonObjectReader& r, PhasingCampaignOptions& o) {
  PhasingControllerOptions& c = o.controller;
  c.gravity = r.string("gravity", c.gravity);
  try {
    (void)make_gravity(c.gravity);
  } catch (const InvalidArgument& e) {
    r.fail("gravity", e.what());
  }
  o.atmosphere = r.string("atmosphere", o.atmosphere);
  try {
    check_atmosphere_spec(o.atmosphere);
  } catch (const InvalidArgument& e) {
    r.fail("atmosphere", e.what());
  }
  o.space_weather_forecast = r.string("space_weather_forecast", o.space_weather_forecast);
  try {
    check_space_weather_forecast(o.space_weather_forecast);
  } catch (const InvalidArgument&) {
    r.fail("space_weather_forecast", "'" + o.space_weather_forecast + "' is not one of file, persistence");
  }
}

void read_ballistics(JsonObjectReader& r, PhasingCampaignOptions& o) {
  o.bc_estimation = r.boolean("bc_estimation", o.bc_estimation);
  o.bc_window_arcs = static_cast<std::size_t>(r.integer("bc_window_days", static_cast<long long>(o.bc_window_arcs), 2, 365));
  o.bc_weighted_pooling = r.boolean("bc_weighted_pooling", o.bc_weighted_pooling);
  o.bc_prior_relative_sigma = r.number("bc_prior_relative_sigma", o.bc_prior_relative_sigma, 0.0, 5.0, true);
}

void read_state_filter(JsonObjectReader& r, PhasingCampaignOptions& o) {
  auto& f = o.controller.state_filter;
  f.enabled = r.boolean("state_filter", f.enabled);
  f.authority_uncertainty = r.number("state_filter_authority_uncertainty", f.authority_uncertainty, 0.0, 5.0);
  f.accel_sigma_fraction = r.number("state_filter_accel_sigma_fraction", f.accel_sigma_fraction, 0.0, 5.0);
  o.od_position_sigma_m = r.number("od_position_sigma_m", o.od_position_sigma_m, 0.0, 1e4);
  o.od_velocity_sigma_m_s = r.number("od_velocity_sigma_m_s", o.od_velocity_sigma_m_s, 0.0, 10.0);
}

const nlohmann::json& object_member(JsonObjectReader& r, const char* k, const nlohmann::json& member) {
  if (!member.is_object()) r.fail(k, "must be an object");
  return member;
}

estimator::OdNoiseModel read_noise_model(JsonObjectReader& parent, const char* k, const nlohmann::json& member,
                                         const estimator::OdNoiseModel& base) {
  JsonObjectReader r(object_member(parent, k, member), parent.key(k), parent.source());
  estimator::OdNoiseModel m = base;
  m.radial_m = r.number("radial_m", m.radial_m, 0.0, 1e6, true);
  m.along_track_m = r.number("along_track_m", m.along_track_m, 0.0, 1e6, true);
  m.cross_track_m = r.number("cross_track_m", m.cross_track_m, 0.0, 1e6, true);
  m.velocity_m_s = r.number("velocity_m_s", m.velocity_m_s, 0.0, 1e3);
  m.semi_major_axis_m = r.number("semi_major_axis_m", m.semi_major_axis_m, 0.0, 1e6);
  r.finish();
  return m;
}

/// "od_noise": {"tle": {...}, "oem": {...}, "oem_covariance": {...}, "gps": {...}, "satellites": {"id": {...}}},
/// each model's members overriding the source's default (estimator/od_noise_model.hpp).
void read_od_noise(JsonObjectReader& top, PhasingCampaignOptions& o) {
  const nlohmann::json* j = top.object("od_noise");
  if (!j) return;
  JsonObjectReader r(object_member(top, "od_noise", *j), top.key("od_noise"), top.source());
  auto& noise = o.controller.od_noise;
  const double p = o.od_position_sigma_m;
  const estimator::OdNoiseModel gps{p, p, p, o.od_velocity_sigma_m_s, 0.0};
  for (const auto s : {estimator::OdSource::kGps, estimator::OdSource::kOem, estimator::OdSource::kOemCovariance,
                       estimator::OdSource::kTle}) {
    const char* name = estimator::to_string(s);
    if (const nlohmann::json* m = r.object(name)) {
      noise.by_source[s] = read_noise_model(r, name, *m, estimator::default_od_noise(s, gps));
    }
  }
  if (const nlohmann::json* sats = r.object("satellites")) {
    JsonObjectReader sr(object_member(r, "satellites", *sats), r.key("satellites"), r.source());
    for (const auto& [id, m] : sats->items()) noise.by_satellite[id] = read_noise_model(sr, id.c_str(), m, gps);
  }
  r.finish();
}

/// Close-approach screening of every plan (controller/plan_screening.hpp); span 0 turns it off.
void read_close_approach(JsonObjectReader& r, PhasingCampaignOptions& o) {
  auto& ca = o.close_approach;
  ca.approach.threshold_m = r.number("close_approach_threshold_m", ca.approach.threshold_m, 1.0, 1e6);
  ca.span_s = from_settings_unit(r.number("close_approach_span_days", to_settings_unit(ca.span_s, kDays), 0.0, 30.0), kDays);
  ca.sample_step_s = r.number("close_approach_sample_step_s", ca.sample_step_s, 10.0, 900.0);
}

/// Uplink at contacts (controller/uplink_plan.hpp); the stations are the deployment's, not the fleet's.
void read_uplink(JsonObjectReader& r, PhasingCampaignOptions& o) {
  auto& u = o.uplink;
  u.enabled = r.boolean("uplink_at_contacts", u.enabled);
  u.latency_s = from_settings_unit(r.number("uplink_latency_min", to_settings_unit(u.latency_s, kMinutes), 0.0, 7.0 * 1440.0), kMinutes);
  u.uplink_duration_s = r.number("uplink_duration_s", u.uplink_duration_s, 0.0, 3600.0);
  u.search_span_s = from_settings_unit(r.number("uplink_search_hours", to_settings_unit(u.search_span_s, kHours), 1.0, 168.0), kHours);
  u.sample_step_s = r.number("uplink_sample_step_s", u.sample_step_s, 10.0, 300.0);
}

nlohmann::json noise_model_json(const estimator::OdNoiseModel& m) {
  return {{"radial_m", m.radial_m},
          {"along_track_m", m.along_track_m},
          {"cross_track_m", m.cross_track_m},
          {"velocity_m_s", m.velocity_m_s},
          {"semi_major_axis_m", m.semi_major_axis_m}};
}

}  // namespace

PhasingCampaignOptions read_phasing_options(JsonObjectReader& r, const PhasingCampaignOptions& defaults) {
  PhasingCampaignOptions o = defaults;
  PhasingControllerOptions& c = o.controller;
  read_models(r, o);
  o.seed = static_cast<std::uint64_t>(r.integer("seed", static_cast<long long>(o.seed), 0, 9007199254740991LL));
  c.step_s = kDay;  // the daemon plans in days; a scenario's cycle may be longer, never the Eq. 6 step
  c.horizon_steps = static_cast<int>(r.integer("horizon_days", c.horizon_steps, 10, 2000));
  c.commands.annealing.k_max = static_cast<std::uint64_t>(
      r.integer("annealing_iterations", static_cast<long long>(c.commands.annealing.k_max), 0, 100000000));
  c.max_od_age_s = from_settings_unit(r.number("max_od_age_days", to_settings_unit(c.max_od_age_s, kDays), 0.0, 30.0, true), kDays);
  c.fit.sample_step_s = r.number("fit_sample_step_s", c.fit.sample_step_s, 10.0, 3600.0);
  o.slot_tolerance_rad = from_settings_unit(r.number("slot_tolerance_deg", to_settings_unit(o.slot_tolerance_rad, kDegrees), 1e-4, 30.0), kDegrees);
  o.rate_tolerance_rad_s =
      from_settings_unit(r.number("rate_tolerance_deg_per_day", to_settings_unit(o.rate_tolerance_rad_s, kDegreesPerDay), 1e-5, 10.0), kDegreesPerDay);
  read_planner(r, o);
  c.authority_margin = r.number("authority_margin", c.authority_margin, 0.0, 0.8);
  c.keep_target_turn = r.boolean("keep_target_turn", c.keep_target_turn);
  c.avoid_crossings = r.boolean("avoid_crossings", c.avoid_crossings);
  // avoid_crossings keeps the reference at its base duty (the keep-order guard and the crossing-free assignment are
  // relative to it): it implies feedback_anchor "reference" - so that its encoding reads back - unless the anchor
  // was asked for too. (The other planners ignore feedback_anchor and release_unreachable_turn and encode neither.)
  if (c.feedback_anchor && c.avoid_crossings) {
    if (r.has("feedback_anchor")) {
      r.fail("feedback_anchor", "'fleet' does not go with avoid_crossings (the keep-order guard needs the reference "
                                "at its base duty)");
    }
    c.feedback_anchor = false;
  }
  c.model_low_drag_differential = r.boolean("low_drag_differential", c.model_low_drag_differential);
  c.allocation.reference_time_weight = r.number("reference_time_weight", c.allocation.reference_time_weight, 0.0, 1e6);
  auto& h = c.allocation.hysteresis;
  h.min_relative_improvement = r.number("reallocation_min_gain_fraction", h.min_relative_improvement, 0.0, 10.0);
  h.min_absolute_improvement_s =
      from_settings_unit(r.number("reallocation_min_gain_days", to_settings_unit(h.min_absolute_improvement_s, kDays), 0.0, 10000.0), kDays);
  auto& sk = c.commands.station_keeping;
  sk.duty_cycle = r.number("station_keeping_duty", sk.duty_cycle, 0.0, 1.0);
  sk.segment_steps = static_cast<std::size_t>(
      r.integer("station_keeping_segment_days", static_cast<long long>(sk.segment_steps), 1, 365));
  c.partial_duty_pulses_per_orbit =
      static_cast<int>(r.integer("partial_duty_pulses_per_orbit", c.partial_duty_pulses_per_orbit, 1, 64));
  read_state_filter(r, o);
  read_ballistics(r, o);
  read_od_noise(r, o);
  read_close_approach(r, o);
  read_uplink(r, o);
  read_blackout_options(r, o.blackouts);
  try {
    o.finalise();
  } catch (const OptionsError&) {
    throw;
  } catch (const InvalidArgument& e) {
    r.fail_at(r.path().empty() ? "<settings>" : r.path(), e.what());
  }
  return o;
}

PhasingCampaignOptions decode_phasing_options(const json& settings, std::string_view source) {
  JsonObjectReader r(settings, "", source);
  PhasingCampaignOptions o = read_phasing_options(r);
  r.finish();
  return o;
}

json encode_phasing_options(const PhasingCampaignOptions& o) {
  const PhasingControllerOptions& c = o.controller;
  json j = {
      {"gravity", c.gravity},
      {"atmosphere", o.atmosphere},
      {"space_weather_forecast", o.space_weather_forecast},
      {"seed", o.seed},
      {"horizon_days", c.horizon_steps},
      {"annealing_iterations", c.commands.annealing.k_max},
      {"max_od_age_days", to_settings_unit(c.max_od_age_s, kDays)},
      {"fit_sample_step_s", c.fit.sample_step_s},
      {"slot_tolerance_deg", to_settings_unit(o.slot_tolerance_rad, kDegrees)},
      {"rate_tolerance_deg_per_day", to_settings_unit(o.rate_tolerance_rad_s, kDegreesPerDay)},
      {"planner", to_string(c.method)},
      {"authority_margin", c.authority_margin},
      {"keep_target_turn", c.keep_target_turn},
      {"avoid_crossings", c.avoid_crossings},
      {"low_drag_differential", c.model_low_drag_differential},
      {"reference_time_weight", c.allocation.reference_time_weight},
      {"reallocation_min_gain_fraction", c.allocation.hysteresis.min_relative_improvement},
      {"reallocation_min_gain_days", to_settings_unit(c.allocation.hysteresis.min_absolute_improvement_s, kDays)},
      {"station_keeping_duty", c.commands.station_keeping.duty_cycle},
      {"station_keeping_segment_days", c.commands.station_keeping.segment_steps},
      {"partial_duty_pulses_per_orbit", c.partial_duty_pulses_per_orbit},
      {"state_filter", c.state_filter.enabled},
      {"state_filter_authority_uncertainty", c.state_filter.authority_uncertainty},
      {"state_filter_accel_sigma_fraction", c.state_filter.accel_sigma_fraction},
      {"od_position_sigma_m", o.od_position_sigma_m},
      {"od_velocity_sigma_m_s", o.od_velocity_sigma_m_s},
      {"bc_estimation", o.bc_estimation},
      {"bc_window_days", o.bc_window_arcs},
      {"bc_weighted_pooling", o.bc_weighted_pooling},
      {"bc_prior_relative_sigma", o.bc_prior_relative_sigma},
      {"close_approach_threshold_m", o.close_approach.approach.threshold_m},
      {"close_approach_span_days", to_settings_unit(o.close_approach.span_s, kDays)},
      {"close_approach_sample_step_s", o.close_approach.sample_step_s},
      {"uplink_at_contacts", o.uplink.enabled},
      {"uplink_latency_min", to_settings_unit(o.uplink.latency_s, kMinutes)},
      {"uplink_duration_s", o.uplink.uplink_duration_s},
      {"uplink_search_hours", to_settings_unit(o.uplink.search_span_s, kHours)},
      {"uplink_sample_step_s", o.uplink.sample_step_s},
  };
  j.update(blackout_options_json(o.blackouts));
  if (!c.od_noise.by_source.empty() || !c.od_noise.by_satellite.empty()) {
    nlohmann::json noise = nlohmann::json::object();
    for (const auto& [source, m] : c.od_noise.by_source) noise[estimator::to_string(source)] = noise_model_json(m);
    for (const auto& [id, m] : c.od_noise.by_satellite) noise["satellites"][id] = noise_model_json(m);
    j["od_noise"] = noise;
  }
  if (c.method == PlanningMethod::kSwitchingFeedback) {
    j["reference_duty"] = c.commands.feedback.reference_duty;
    j["feedback_curve_factor"] = c.commands.feedback.curve_factor;
    j["release_unreachable_turn"] = c.release_unreachable_turn;
    j["turn_release_gain_days"] = to_settings_unit(c.turn_release_gain_s, kDays);
    j["max_turn_releases"] = c.max_turn_releases;
    j["feedback_anchor"] = c.feedback_anchor ? "fleet" : "reference";
    j["feedback_approach_days"] = o.feedback_approach_fixed ? to_settings_unit(c.commands.feedback.approach_time_constant_s, kDays) : 0.0;
  } else {
    j["per_pair_arrival"] = c.commands.per_pair_arrival;
  }
  return j;
}

}  // namespace dragfleet::controller
