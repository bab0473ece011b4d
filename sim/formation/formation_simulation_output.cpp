#include "sim/formation/formation_simulation_output.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "astro/core/constants.hpp"

namespace dragfleet::sim {

namespace {

using astro::constants::kRadToDeg;

nlohmann::json outcome_json(const FormationOutcome& o, double planned_decay_m) {
  nlohmann::json j = {{"formation_error_m", o.formation_error_m},
                      {"lvlh_position_error_m", o.lvlh_position_error_m},
                      {"lvlh_velocity_error_m_s", o.lvlh_velocity_error_m_s},
                      {"lvlh_position_error_rtn_m",
                       {o.lvlh_position_error_vec_m(0), o.lvlh_position_error_vec_m(1), o.lvlh_position_error_vec_m(2)}},
                      {"chief_decay_m", o.chief_decay_m},
                      {"chief_decay_vs_plan", planned_decay_m > 0.0 ? o.chief_decay_m / planned_decay_m - 1.0 : 0.0},
                      {"achieved_formation",
                       {{"rho_m", o.achieved.rho_m},
                        {"alpha0_deg", o.achieved.alpha0_rad * kRadToDeg},
                        {"rho_z_m", o.achieved.rho_z_m},
                        {"beta0_deg", o.achieved.beta0_rad * kRadToDeg},
                        {"d_m", o.achieved.d_m},
                        {"v_d_m_s", o.achieved.v_d_m_s}}}};
  if (!o.message.empty()) j["message"] = o.message;
  return j;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

nlohmann::json formation_summary_json(const FormationSimulationResult& r) {
  std::vector<double> solve;
  int replanned = 0, failed = 0, coasting = 0;
  for (const auto& p : r.replans) {
    if (p.status == controller::ReplanStatus::kCoasting) {
      ++coasting;
      continue;
    }
    solve.push_back(p.solve_wall_s);
    if (p.status == controller::ReplanStatus::kReplanned) ++replanned;
    if (p.status == controller::ReplanStatus::kFailedKept) ++failed;
  }
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["status"] = r.status;
  if (!r.message.empty()) j["message"] = r.message;
  j["t_f_h"] = r.t_f_s / 3600.0;
  j["planned_chief_decay_m"] = r.planned_chief_decay_m;
  j["closed_loop"] = outcome_json(r.closed_loop, r.planned_chief_decay_m);
  if (r.has_open_loop) {
    j["open_loop"] = outcome_json(r.open_loop, r.planned_chief_decay_m);
    j["closed_loop"]["chief_decay_vs_open_loop"] =
        r.open_loop.chief_decay_m > 0.0 ? r.closed_loop.chief_decay_m / r.open_loop.chief_decay_m - 1.0 : 0.0;
  }
  j["replans"] = {{"attempted", static_cast<int>(solve.size())},
                  {"accepted", replanned},
                  {"failed_kept", failed},
                  {"coasting", coasting},
                  {"solve_s_median", median(solve)},
                  {"solve_s_max", solve.empty() ? 0.0 : *std::max_element(solve.begin(), solve.end())}};
  j["initial_plan_s"] = r.initial_plan_wall_s;
  j["yaw_rate"] = {{"max_abs_flown_deg_s", r.max_abs_yaw_rate_flown_rad_s * kRadToDeg},
                   {"limit_deg_s", r.yaw_rate_limit_rad_s * kRadToDeg},
                   {"respected", r.max_abs_yaw_rate_flown_rad_s <= r.yaw_rate_limit_rad_s}};
  j["wall_s"] = r.wall_s;
  return j;
}

std::string formation_replans_csv(const FormationSimulationResult& r) {
  std::string out =
      "epoch_utc,elapsed_h,remaining_h,status,revision,deviation_from_plan_m,chief_a_deviation_m,measured_rho_m,"
      "measured_rho_z_m,measured_d_m,solve_s,ipopt_iterations,intervals,collocation_points,mesh_converged,"
      "max_interval_error,terminal_error_m,planned_decay_remaining_m,path_satisfied,yaw_rate_enclosure_deg_s,"
      "density_fit_rms,od_samples,fit_rms_delta_a_m,message\n";
  char buf[1024];
  for (const auto& p : r.replans) {
    std::string msg = p.message;
    std::replace(msg.begin(), msg.end(), ',', ';');
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    std::snprintf(buf, sizeof buf,
                  "%s,%.6f,%.6f,%s,%d,%.6f,%.6f,%.4f,%.4f,%.4f,%.3f,%d,%d,%d,%d,%.4g,%.6g,%.4f,%d,%.6f,%.4g,%d,%.4f,",
                  p.epoch.to_iso8601_utc(3).c_str(), p.elapsed_s / 3600.0, p.remaining_s / 3600.0,
                  controller::to_string(p.status), p.revision, p.deviation_from_plan_m, p.chief_a_deviation_m,
                  p.measured_formation.rho_m, p.measured_formation.rho_z_m, p.measured_formation.d_m, p.solve_wall_s,
                  p.ipopt_iterations, p.mesh_intervals, p.collocation_points, p.mesh_converged ? 1 : 0,
                  p.max_interval_error, p.terminal_error_m, p.planned_decay_remaining_m, p.path_satisfied ? 1 : 0,
                  p.max_yaw_rate_enclosure_rad_s * kRadToDeg, p.density_fit_relative_rms, p.od_samples,
                  p.fit_rms_delta_a_m);
    out += buf;
    out += "\"" + msg + "\"\n";
  }
  return out;
}

std::string formation_trajectory_csv(const FormationSimulationResult& r) {
  std::string out = "t_h,radial_m,along_track_m,cross_track_m,psi_chief_deg,psi_deputy_deg,revision\n";
  char buf[256];
  for (const auto& s : r.samples) {
    std::snprintf(buf, sizeof buf, "%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%d\n", s.t_s / 3600.0, s.rho_lvlh_m(0),
                  s.rho_lvlh_m(1), s.rho_lvlh_m(2), s.psi_chief_rad * kRadToDeg, s.psi_deputy_rad * kRadToDeg,
                  s.revision);
    out += buf;
  }
  return out;
}

}  // namespace dragfleet::sim
