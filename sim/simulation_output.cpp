#include "sim/simulation_output.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "astro/core/constants.hpp"

namespace dragfleet::sim {

namespace {
constexpr double kDay = astro::constants::kSecondsPerDay;
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
std::string csv_text(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}
nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json summary_json(const SimulationSummary& s) {
  nlohmann::json trade = nlohmann::json::array();
  for (const auto& o : s.duty_trade_day0) {
    trade.push_back({{"reference_duty", o.reference_duty},
                     {"in_force", o.in_force},
                     {"p10_days", o.p10_s / kDay},
                     {"p50_days", o.p50_s / kDay},
                     {"p90_days", o.p90_s / kDay},
                     {"altitude_loss_km", o.altitude_loss_m / 1e3},
                     {"earliest_reentry_days", finite_or_null(o.earliest_reentry_s / kDay)},
                     {"reentry_before_phasing", o.reentry_before_phasing}});
  }
  nlohmann::json reentries = nlohmann::json::array();
  for (const auto& r : s.reentries) {
    reentries.push_back({{"satellite", r.satellite}, {"day", r.day}, {"altitude_km", r.altitude_km}});
  }
  return {{"scenario", s.scenario},
          {"status", s.status},
          {"reentries", reentries},
          {"phased", s.phased},
          {"phasing_time_days", s.phased ? nlohmann::json(s.phasing_time_days) : nlohmann::json(nullptr)},
          {"lower_bound_days", s.lower_bound_days},
          {"phasing_time_over_lower_bound", s.phased ? nlohmann::json(s.ratio_to_lower_bound) : nlohmann::json(nullptr)},
          {"oracle_lower_bound_days", finite_or_null(s.oracle_lower_bound_days)},
          {"phasing_time_over_oracle_bound", s.phased ? finite_or_null(s.ratio_to_oracle_bound) : nlohmann::json(nullptr)},
          {"prediction_day0_p10_days", finite_or_null(s.prediction_day0_p10_days)},
          {"prediction_day0_p50_days", finite_or_null(s.prediction_day0_p50_days)},
          {"prediction_day0_p90_days", finite_or_null(s.prediction_day0_p90_days)},
          {"prediction_day0_status", s.prediction_day0_status},
          {"prediction_day30_p10_days", finite_or_null(s.prediction_day30_p10_days)},
          {"prediction_day30_p50_days", finite_or_null(s.prediction_day30_p50_days)},
          {"prediction_day30_p90_days", finite_or_null(s.prediction_day30_p90_days)},
          {"prediction_day30_status", s.prediction_day30_status},
          {"cycles_reentry_warning", s.cycles_reentry_warning},
          {"duty_trade_day0", trade},
          {"days_phased_at_end", s.days_phased_at_end},
          {"first_phased_day", s.first_phased_day >= 0.0 ? nlohmann::json(s.first_phased_day) : nlohmann::json(nullptr)},
          {"longest_phased_days", s.longest_phased_days},
          {"final_max_slot_error_deg", s.final_max_slot_error_deg},
          {"final_max_rate_error_deg_per_day", s.final_max_rate_error_deg_per_day},
          {"max_overshoot_deg", s.max_overshoot_deg},
          {"max_slot_error_after_phasing_deg", s.phased ? nlohmann::json(s.max_slot_error_after_phasing_deg) : nlohmann::json(nullptr)},
          {"max_rate_error_after_phasing_deg_per_day",
           s.phased ? nlohmann::json(s.max_rate_error_after_phasing_deg_per_day) : nlohmann::json(nullptr)},
          {"altitude_loss_km", {{"max", s.altitude_loss_km_max}, {"mean", s.altitude_loss_km_mean}}},
          {"controller_cpu_s_per_cycle", {{"max", s.controller_cpu_s_max}, {"mean", s.controller_cpu_s_mean}}},
          {"cycles", {{"total", s.cycles}, {"refused", s.cycles_refused}, {"failed", s.cycles_failed}}},
          {"close_approaches", {{"threshold_m", s.close_approach_threshold_m}, {"truth_encounters", s.close_approaches},
                                {"min_separation_m", finite_or_null(s.min_separation_m)},
                                {"cycles_warning", s.cycles_warning_close_approach}}},
          {"uplink", {{"at_contacts", s.uplink_at_contacts},
                      {"uplinks", s.uplinks},
                      {"delay_h", {{"mean", s.uplink_delay_h_mean}, {"max", s.uplink_delay_h_max}}},
                      {"missed", s.uplinks_missed}}},
          {"satellites", s.satellites},
          {"days", s.days},
          {"seed", s.seed}};
}

std::string daily_csv(const SimulationResult& r) {
  std::ostringstream out;
  out << "day,satellite,theta_deg,theta_dot_deg_per_day,slot_deg,slot_error_deg,high_drag_fraction,altitude_km,"
         "controlled,bc_low_estimate_kg_m2,bc_high_estimate_kg_m2,predicted_phasing_days\n";
  for (const auto& d : r.daily) {
    out << d.day << ',' << d.id << ',' << num(d.theta_deg) << ',' << num(d.theta_dot_deg_per_day) << ','
        << num(d.slot_deg) << ',' << num(d.slot_error_deg) << ',' << num(d.high_drag_fraction) << ','
        << num(d.altitude_km) << ',' << (d.controlled ? 1 : 0) << ',' << num(d.bc_low_estimate_kg_m2) << ','
        << num(d.bc_high_estimate_kg_m2) << ',' << num(d.predicted_phasing_days) << '\n';
  }
  return out.str();
}

std::string cycles_csv(const SimulationResult& r) {
  std::ostringstream out;
  // The interval columns (issue 21) come after the message so that readers by position keep working.
  out << "day,status,reference,predicted_phasing_days,lower_bound_days,cpu_s,seed,message,predicted_p10_days,"
         "predicted_p50_days,predicted_p90_days,prediction_status,earliest_reentry_days,reentry_warning,authority_scale,"
         "authority_scale_sigma\n";
  for (const auto& c : r.cycles) {
    out << c.day << ',' << c.status << ',' << c.reference_id << ',' << num(c.predicted_phasing_days) << ','
        << num(c.lower_bound_days) << ',' << num(c.cpu_s) << ',' << c.seed << ',' << csv_text(c.message) << ','
        << num(c.predicted_p10_days) << ',' << num(c.predicted_p50_days) << ',' << num(c.predicted_p90_days) << ','
        << c.prediction_status << ',' << num(c.earliest_reentry_days) << ',' << (c.reentry_warning ? 1 : 0) << ','
        << num(c.authority_scale) << ',' << num(c.authority_scale_sigma) << '\n';
  }
  return out.str();
}

std::string commands_csv(const SimulationResult& r) {
  std::ostringstream out;
  out << "day,satellite,start_utc,end_utc,duty\n";
  for (const auto& c : r.cycles) {
    for (const auto& [id, w] : c.windows) {
      out << c.day << ',' << id << ',' << w.start.to_iso8601_utc(3) << ',' << w.end.to_iso8601_utc(3) << ','
          << num(w.duty) << '\n';
    }
  }
  return out.str();
}

}  // namespace dragfleet::sim
