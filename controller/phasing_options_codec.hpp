#pragma once
// The one mapping between JSON and the phasing campaign's options: a scenario's "controller" block, a phasing
// fleet's "settings" in dragfleetd (POST/PATCH), and what `simulate --against` sends. Strict: an unknown key, a
// value of the wrong type or out of range, or an option the chosen planner does not have is an OptionsError naming
// the key (the daemon answers 422, the CLI exits 2). Units are in the names (days, deg); inside SI.
//
// Keys (defaults = PhasingCampaignOptions / PhasingControllerOptions):
//   gravity, atmosphere (controller/model_factory.hpp specs), seed, horizon_days, annealing_iterations,
//   max_od_age_days, fit_sample_step_s, slot_tolerance_deg, rate_tolerance_deg_per_day,
//   planner ("annealed_windows" | "fractional_duty" | "switching_feedback"),
//     per_pair_arrival (annealed_windows, fractional_duty; default on with annealed_windows, off with
//     fractional_duty: the one default that is the planner's, not the struct's - CommandGenOptions keeps false),
//     reference_duty, feedback_curve_factor, release_unreachable_turn, turn_release_gain_days, max_turn_releases,
//     feedback_anchor ("reference" | "fleet"), feedback_approach_days (0: from the tolerance) (switching_feedback),
//   authority_margin, keep_target_turn, low_drag_differential, reference_time_weight,
//   reallocation_min_gain_fraction, reallocation_min_gain_days, station_keeping_duty, station_keeping_segment_days,
//   partial_duty_pulses_per_orbit, state_filter, state_filter_authority_uncertainty,
//   state_filter_accel_sigma_fraction, od_position_sigma_m, od_velocity_sigma_m_s,
//   bc_estimation, bc_window_days, bc_weighted_pooling, bc_prior_relative_sigma,
//   space_weather_forecast ("file" | "persistence"; PhasingCampaignOptions),
//   avoid_crossings, close_approach_threshold_m (1000), close_approach_span_days (2; 0 = no screening), close_approach_sample_step_s.
//   uplink_at_contacts, uplink_latency_min, uplink_duration_s, uplink_search_hours, uplink_sample_step_s,
//   blackout_rules (["no_high_drag_in_eclipse" | "no_high_drag_in_sunlight"], default none),
//   no_high_drag_near_contact_min (0 = off; the uplink's stations), blackout_windows ([{satellite, start, end}],
//   ISO-8601 UTC), blackout_span_hours (48), blackout_sample_step_s (60) (controller/blackout.hpp).
#include <string_view>

#include <nlohmann/json.hpp>

#include "controller/json_reader.hpp"
#include "controller/phasing_campaign.hpp"

namespace dragfleet::controller {

/// Reads the campaign's keys from `reader` (the caller may read its own keys first and calls finish()); the result
/// is finalised (derived fields set, validated). Starts from `defaults`.
PhasingCampaignOptions read_phasing_options(JsonObjectReader& reader, const PhasingCampaignOptions& defaults = {});
/// A whole document of campaign keys and nothing else.
PhasingCampaignOptions decode_phasing_options(const nlohmann::json& settings, std::string_view source = "");
/// Every key of the options (those of the chosen planner only): decode_phasing_options gives them back.
nlohmann::json encode_phasing_options(const PhasingCampaignOptions& options);

}  // namespace dragfleet::controller
