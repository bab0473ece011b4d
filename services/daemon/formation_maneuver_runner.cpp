#include "services/daemon/formation_maneuver_runner.hpp"

#include <atomic>
#include <chrono>
#include <cmath>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/elements/kepler_equation.hpp"
#include "astro/propagation/propagator.hpp"
#include "planner3d/maneuver_planner.hpp"
#include "planner3d/maneuver_request.hpp"
#include "controller/model_factory.hpp"

namespace dragfleet::service {

using nlohmann::json;

namespace {

constexpr double kRadToDeg = astro::constants::kRadToDeg;

std::string shape_name(const SatelliteConfig& s) {
  if (s.shape.is_string()) return s.shape.get<std::string>();
  if (s.shape.is_object() && s.shape.contains("name") && s.shape.at("name").is_string()) {
    return s.shape.at("name").get<std::string>();
  }
  if (!s.shape.is_null()) {
    throw InvalidArgument("satellite '" + s.id + "': the 3D planner needs a named shape (\"shape\": \"traub-3u\" or "
                          "{\"name\": ...}); panel lists are not supported by the planner");
  }
  return "traub-3u";
}

/// Forwards planner progress to the job and job cancellation to the planner's flag.
class JobBridge final : public planner3d::ManeuverObserver {
 public:
  JobBridge(JobControl& control, std::atomic<bool>& cancel) : control_(control), cancel_(cancel) {}
  void on_stage(std::string_view stage) override {
    poll();
    progress_["stage"] = std::string(stage);
    control_.report_progress(progress_);  // keeps the last iteration's figures with the new stage
  }
  void on_iteration(const planner3d::ManeuverProgress& p) override {
    poll();
    progress_["mesh_iteration"] = p.mesh_iteration;
    progress_["iteration"] = p.ipopt.iteration;
    progress_["objective"] = p.ipopt.objective;
    progress_["infeasibility"] = p.ipopt.primal_infeasibility;
    progress_["restoration"] = p.ipopt.restoration;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(250)) return;  // the job stores progress a few times a second
    last_ = now;
    control_.report_progress(progress_);
  }
  void poll() {
    if (control_.cancel_requested()) cancel_.store(true);
  }

 private:
  JobControl& control_;
  std::atomic<bool>& cancel_;
  nlohmann::json progress_ = {{"stage", "starting"}};
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace

json FormationManeuverRunner::planner_request(const ManeuverRequest& request) const {
  const astro::CartesianState& od = request.chief_od.state;
  const double gap = request.start - od.epoch;
  if (gap < 0.0) throw InvalidArgument("the chief's OD is later than the maneuver start");
  if (gap > max_od_gap_s_) {
    throw InvalidArgument("the chief's latest OD is " + std::to_string(gap / 3600.0) +
                          " h before the maneuver start (limit " + std::to_string(max_od_gap_s_ / 3600.0) + " h)");
  }
  astro::CartesianState at_start = od;
  if (gap > 0.0) {
    const astro::ForceModel force(controller::make_gravity("j2"));
    const auto r = astro::Propagator().propagate(force, od, request.start);
    if (!r.ok()) throw InvalidArgument("propagating the chief's OD to the maneuver start failed: " + r.message);
    at_start = r.final_state;
  }
  const astro::MeanKeplerian mean = astro::cartesian_to_mean_keplerian(at_start);
  json req = {
      {"name", request.fleet + ":" + request.chief.id + "/" + request.deputy.id},
      {"epoch_utc", request.start.to_iso8601_utc(3)},
      {"chief_mean_elements",
       {{"a_km", mean.a_m / 1e3},
        {"e", mean.e},
        {"i_deg", mean.i_rad * kRadToDeg},
        {"raan_deg", mean.raan_rad * kRadToDeg},
        {"argp_deg", mean.argp_rad * kRadToDeg},
        {"true_anomaly_deg", astro::true_anomaly_from_mean(mean.M_rad, mean.e) * kRadToDeg}}},
      {"initial_formation", formation_json(request.initial)},
      {"final_formation", formation_json(request.final)},
  };
  for (const auto* sat : {&request.chief, &request.deputy}) {
    json s = {{"shape", shape_name(*sat)}};
    if (sat->mass_kg > 0.0) s["mass_kg"] = sat->mass_kg;
    req[sat == &request.chief ? "chief" : "deputy"] = s;
  }
  const json& o = request.options;
  for (const auto& [key, value] : o.items()) {
    if (key != "bounds" && key != "solver" && key != "space_weather") {
      throw InvalidArgument("options: unknown key '" + key + "' (the planner takes \"bounds\", \"solver\", "
                            "\"space_weather\")");
    }
    req[key] = value;
  }
  if (!o.contains("bounds")) {
    if (!request.max_duration_s) {
      throw InvalidArgument("give either max_duration_s or options.bounds (t_f_min_h/t_f_max_h/t_f_guess_h)");
    }
    const double max_h = *request.max_duration_s / 3600.0;
    req["bounds"] = {{"t_f_min_h", 0.9 * max_h}, {"t_f_max_h", max_h}, {"t_f_guess_h", 0.95 * max_h}};
  }
  return req;
}

ManeuverOutcome FormationManeuverRunner::run(const ManeuverRequest& request, JobControl& control) {
  ManeuverOutcome out;
  out.start = request.start;
  planner3d::ManeuverRequest preq;
  try {
    preq = planner3d::parse_maneuver_request(planner_request(request).dump());
  } catch (const dragfleet::Error& e) {
    out.status = ManeuverStatus::kFailed;
    out.message = std::string("invalid maneuver request: ") + e.what();
    return out;
  }
  std::atomic<bool> cancel{false};
  JobBridge bridge(control, cancel);
  bridge.poll();
  const planner3d::ManeuverResult r = planner3d::plan_maneuver(preq, &bridge, &cancel);
  out.iterations = r.ipopt_iterations;
  out.message = std::string(planner3d::to_string(r.status)) + (r.message.empty() ? "" : ": " + r.message);
  if (r.status == planner3d::ManeuverStatus::kCancelled) {
    out.status = ManeuverStatus::kCancelled;
    return out;
  }
  const bool solved = r.status == planner3d::ManeuverStatus::kOptimal ||
                      r.status == planner3d::ManeuverStatus::kAcceptable;
  if (!solved || !r.verified) {
    out.status = ManeuverStatus::kFailed;
    if (solved) out.message += " (verification failed)";
    return out;
  }
  out.status = ManeuverStatus::kPlanned;
  out.end = request.start + r.t_f_s;
  out.delta_a_chief_m = r.delta_a_chief_m;
  json samples = json::array();
  for (const auto& s : r.samples) {
    const astro::Epoch t = request.start + s.t_s;
    out.chief_yaw.push_back({t, s.psi_chief_rad, s.aoa_chief_rad});
    out.deputy_yaw.push_back({t, s.psi_deputy_rad, s.aoa_deputy_rad});
    samples.push_back({{"t_s", s.t_s},
                       {"psi_chief_deg", s.psi_chief_rad * kRadToDeg},
                       {"psi_deputy_deg", s.psi_deputy_rad * kRadToDeg},
                       {"aoa_chief_deg", s.aoa_chief_rad * kRadToDeg},
                       {"aoa_deputy_deg", s.aoa_deputy_rad * kRadToDeg},
                       {"radial_m", s.rho_lvlh_m.x()},
                       {"along_track_m", s.rho_lvlh_m.y()},
                       {"cross_track_m", s.rho_lvlh_m.z()},
                       {"chief_mean_a_m", s.chief_mean_a_m}});
  }
  out.details = {
      {"planner_status", planner3d::to_string(r.status)},
      {"t_f_h", r.t_f_s / 3600.0},
      {"t_plan_s", r.t_plan_s},
      {"t_solve_cpu_s", r.t_solve_cpu_s},
      {"mesh_iterations", r.mesh_iterations},
      {"collocation_points", r.final_collocation_points},
      {"max_defect", r.max_defect},
      {"terminal_formation_error_m", r.terminal_formation_error_m},
      {"path_constraints",
       {{"satisfied", r.path.satisfied},
        {"max_abs_psi_deg", r.path.max_abs_psi_rad * kRadToDeg},
        {"max_abs_psi_dot_deg_s", r.path.max_abs_psi_dot_rad_s * kRadToDeg},
        {"max_abs_torque_n_m", r.path.max_abs_torque_n_m}}},
      {"verification",
       {{"reintegration_final_formation_error_m", r.reintegration_yaw.final_formation_error_m},
        {"reintegration_max_position_error_m", r.reintegration_yaw.max_relative_position_error_m},
        {"truth_model_run", r.truth_model_run}}},
      {"samples", samples},
  };
  return out;
}

}  // namespace dragfleet::service
