#pragma once
// The one place where dragfleetd decides which controller computes each fleet method's cycle and which planner
// computes 3D maneuvers. The real runners (phasing: controller/phasing_controller.hpp; lqr; formation3d: planner3d/) are
// plugged in here as CycleRunner / ManeuverRunner implementations (services/daemon/cycle_runner.hpp,
// maneuver_runner.hpp). Methods left unwired answer 501 instead of serving made-up commands.
#include "services/daemon/config.hpp"
#include "services/daemon/runner_registry.hpp"

namespace dragfleet::service {

RunnerRegistry wire_runners(const DaemonConfig& config);

}  // namespace dragfleet::service
