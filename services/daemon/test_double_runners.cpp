#include "services/daemon/test_double_runners.hpp"

#include <chrono>
#include <thread>

#include "astro/core/constants.hpp"
#include "estimator/relative_angle.hpp"

namespace dragfleet::service {

CycleOutcome DeterministicCycleRunner::run(const FleetCycleRequest& request, JobControl& control) {
  CycleOutcome out;
  if (request.od.empty()) {
    out.status = CycleStatus::kFailed;
    out.message = "no satellite with OD";
    return out;
  }
  nlohmann::json rel = nlohmann::json::array();
  const auto& ref = request.od.front().state;
  for (std::size_t k = 0; k < request.od.size(); ++k) {
    if (control.cancel_requested()) {
      out.status = CycleStatus::kCancelled;
      out.message = "cancelled";
      return out;
    }
    const auto& od = request.od[k];
    rel.push_back({{"satellite", od.id},
                   {"theta_osc_deg", estimator::relative_angle(ref.r_eci_m, ref.v_eci_m_s, od.state.r_eci_m) *
                                         astro::constants::kRadToDeg},
                   {"od_epoch", od.state.epoch.to_iso8601_utc(3)}});
    if (k == 0) continue;
    SatelliteCommands cmds;
    cmds.satellite = od.id;
    for (int j = 0; j < 4; ++j) {
      CommandWindow w;
      w.start = request.cycle_epoch + static_cast<double>(k) * 1800.0 + j * 21600.0;
      w.end = w.start + 900.0;
      w.kind = CommandKind::kHighDrag;
      cmds.windows.push_back(w);
    }
    out.commands.push_back(std::move(cmds));
  }
  control.report_progress({{"stage", "done"}, {"satellites", request.od.size()}});
  out.status = CycleStatus::kSucceeded;
  out.message = "test double: fixed window pattern, not a control solution";
  out.details["relative_state"] = {{"reference", request.od.front().id},
                                   {"kind", "osculating angle at the OD epochs (Planet Eq. 1), no fit"},
                                   {"satellites", rel}};
  return out;
}

ManeuverOutcome DeterministicManeuverRunner::run(const ManeuverRequest& request, JobControl& control) {
  ManeuverOutcome out;
  const int iterations = request.options.value("max_iterations", 50);
  for (int k = 1; k <= iterations; ++k) {
    if (control.cancel_requested()) {
      out.status = ManeuverStatus::kCancelled;
      out.message = "cancelled at iteration " + std::to_string(k);
      out.iterations = k - 1;
      return out;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    control.report_progress({{"iteration", k}, {"of", iterations}, {"objective", 1.0 / k}, {"infeasibility", 0.0}});
  }
  const double duration_s = request.max_duration_s.value_or(6.0 * 3600.0);
  out.start = request.start;
  out.end = request.start + duration_s;
  for (double t = 0.0; t <= duration_s + 1e-9; t += 60.0) {
    const int tenth = static_cast<int>(10.0 * t / duration_s);
    const double deputy = (tenth % 2 == 0 ? 45.0 : -45.0) * astro::constants::kDegToRad;
    out.chief_yaw.push_back({request.start + t, 0.0, std::nullopt, std::nullopt});
    out.deputy_yaw.push_back({request.start + t, deputy, std::nullopt, std::nullopt});
  }
  out.iterations = iterations;
  out.status = ManeuverStatus::kPlanned;
  out.message = "test double: fixed yaw pattern, not an optimal-control solution";
  return out;
}

}  // namespace dragfleet::service
