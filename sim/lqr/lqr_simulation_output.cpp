#include "sim/lqr/lqr_simulation_output.hpp"

#include <cstdio>

#include "astro/core/constants.hpp"
#include "command_gen/lqr/lqr_units.hpp"

namespace dragfleet::sim {

namespace {

using nlohmann::json;
using astro::constants::kRadToDeg;
using astro::constants::kSecondsPerDay;

json optional_number(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

void append(std::string& out, double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  out += buf;
}

json snapshot_json(const LqrSnapshot& s) {
  return {{"day", s.day},
          {"distance_km", s.distance_km},
          {"radial_km", s.radial_km},
          {"along_track_km", s.along_track_km},
          {"cross_track_km", s.cross_track_km},
          {"delta_theta_deg", s.delta_theta_deg},
          {"delta_a_m", s.delta_a_m},
          {"along_track_offset_km", s.along_track_offset_km},
          {"w_norm", s.w_norm},
          {"window_distance_mean_km", s.window_distance_mean_km},
          {"window_distance_min_km", s.window_distance_min_km},
          {"window_distance_max_km", s.window_distance_max_km},
          {"out_of_plane_amplitude_km", s.out_of_plane_amplitude_km},
          {"out_of_plane_amplitude_mean_elements_km", s.out_of_plane_amplitude_mean_elements_km},
          {"decay_chaser_km", s.decay_chaser_km},
          {"decay_target_km", s.decay_target_km}};
}

}  // namespace

const char* to_string(command_gen::lqr::Saturation saturation) {
  switch (saturation) {
    case command_gen::lqr::Saturation::kNone: return "none";
    case command_gen::lqr::Saturation::kUpper: return "upper";
    case command_gen::lqr::Saturation::kLower: return "lower";
  }
  return "none";
}

json lqr_summary_json(const LqrSimulationResult& result) {
  const LqrSimulationSummary& s = result.summary;
  const command_gen::lqr::UncertaintyReport& u = result.uncertainty;
  json j;
  j["scenario"] = s.scenario;
  j["status"] = s.status;
  j["message"] = s.message;
  j["epoch_utc"] = result.epoch.to_iso8601_utc(3);
  j["days_simulated"] = s.days_simulated;
  j["seed"] = s.seed;
  j["controller"] = {{"cycles_by", s.controller}, {"cycle_interval_s", s.cycle_interval_s}};
  j["converged"] = s.converged;
  j["final"] = snapshot_json(s.final);
  j["checkpoints"] = json::array();
  for (const LqrSnapshot& c : s.checkpoints) j["checkpoints"].push_back(snapshot_json(c));
  j["max_out_of_plane_km"] = s.max_out_of_plane_km;
  j["convergence"] = {{"eta_bar_per_km", s.eta_bar_normalised},
                      {"pb_over_lambda_min", s.pb_over_lambda_min},
                      {"radius_normalised", s.convergence_radius_normalised},
                      {"days_to_radius", optional_number(s.days_to_convergence_radius)},
                      {"days_settled", optional_number(s.days_settled)},
                      {"max_abs_eta_observed_per_km", s.max_abs_eta_normalised}};
  j["saturation"] = {{"days_saturated", s.days_saturated},
                     {"last_saturated_day", optional_number(s.last_saturated_day)},
                     {"delta_a_min_region_iv_km", s.delta_a_min_region_iv_km},
                     {"delta_a_max_region_ii_km", s.delta_a_max_region_ii_km},
                     {"within_saturation_analysis", s.within_saturation_analysis},
                     {"desaturation_guaranteed", s.desaturation_guaranteed},
                     {"s_upper_m_per_rad", u.s_upper_m_per_rad},
                     {"s_lower_m_per_rad", u.s_lower_m_per_rad},
                     {"m_upper_m", u.m_upper_m},
                     {"m_lower_m", u.m_lower_m},
                     {"eta_margin_region_iv_per_km", command_gen::lqr::units::nu_to_normalised(u.eta_margin_region_iv_per_m)},
                     {"eta_margin_region_ii_per_km", command_gen::lqr::units::nu_to_normalised(u.eta_margin_region_ii_per_m)},
                     {"nu_min_per_km", command_gen::lqr::units::nu_to_normalised(u.limits.nu_min_per_m)},
                     {"nu_max_per_km", command_gen::lqr::units::nu_to_normalised(u.limits.nu_max_per_m)}};
  j["linearisation"] = {{"max_abs_delta_a_km", s.max_abs_delta_a_km},
                        {"bound_km", s.linearisation_bound_km},
                        {"within_bound", s.within_linearisation_bound},
                        {"max_relative_a_offset", s.max_relative_a_offset}};
  j["decay"] = {{"a_mean_initial_chaser_km", s.a_mean_initial_chaser_km},
                {"a_mean_initial_target_km", s.a_mean_initial_target_km},
                {"chaser_km", s.final.decay_chaser_km},
                {"target_km", s.final.decay_target_km}};
  j["blackouts"] = {{"chaser_hours_fixed_pitch", s.blackout_hours_chaser},
                    {"target_hours_fixed_pitch", s.blackout_hours_target},
                    {"intervals_planned", s.blackout_intervals}};
  j["effort"] = {{"controller_updates", s.controller_updates},
                 {"cycles", s.cycles},
                 {"integration_steps", s.steps_accepted},
                 {"force_evaluations", s.force_evaluations},
                 {"wall_time_s", s.wall_time_s}};
  j["space_weather_substituted_days"] = s.space_weather_substituted_days;
  j["reference"] = {{"source", s.reference.source},
                    {"final_distance_km", optional_number(s.reference.final_distance_km)},
                    {"out_of_plane_km", optional_number(s.reference.out_of_plane_km)}};
  return j;
}

std::string lqr_summary_text(const LqrSimulationResult& result) { return lqr_summary_json(result).dump(2) + "\n"; }

std::string lqr_steps_csv(const LqrSimulationResult& result) {
  using command_gen::lqr::units::nu_to_normalised;
  std::string out =
      "t_days,utc,delta_theta_deg,delta_a_m,w_norm,lyapunov,beta_chaser_deg,beta_target_deg,saturation,"
      "nu_desired_per_km,nu_applied_per_km,nu_true_per_km,distance_km,radial_km,along_track_km,cross_track_km,"
      "a_mean_chaser_km,a_mean_target_km,out_of_plane_amplitude_km,rho_chaser_kg_m3,rho_target_kg_m3,"
      "u_chaser_m2_kg,u_target_m2_kg\n";
  out.reserve(out.size() + result.records.size() * 300);
  for (const LqrStepRecord& r : result.records) {
    append(out, r.t_s / kSecondsPerDay);
    out += ',';
    out += (result.epoch + r.t_s).to_iso8601_utc(3);
    for (double x : {kRadToDeg * r.delta_theta_rad, r.delta_a_m, r.w_norm, r.lyapunov, kRadToDeg * r.beta_chaser_rad,
                     kRadToDeg * r.beta_target_rad}) {
      out += ',';
      append(out, x);
    }
    out += ',';
    out += to_string(r.saturation);
    for (double x : {nu_to_normalised(r.nu_desired_per_m), nu_to_normalised(r.nu_applied_per_m),
                     nu_to_normalised(r.nu_true_per_m), 1e-3 * r.distance_m, 1e-3 * r.radial_m, 1e-3 * r.along_track_m,
                     1e-3 * r.cross_track_m, 1e-3 * r.a_mean_chaser_m, 1e-3 * r.a_mean_target_m,
                     1e-3 * r.out_of_plane_amplitude_m, r.rho_chaser_kg_m3, r.rho_target_kg_m3, r.u_chaser_m2_kg,
                     r.u_target_m2_kg}) {
      out += ',';
      append(out, x);
    }
    out += '\n';
  }
  return out;
}

}  // namespace dragfleet::sim
