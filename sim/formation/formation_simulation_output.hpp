#pragma once
// The files of a closed-loop formation run (dragfleet simulate --scenario traub-N-closed-loop): summary.json
// (terminal formation error - Appendix C map and LVLH position/velocity - of the closed loop and of the open-loop
// baseline, chief decay against the initial plan's, re-plans, solve time per re-plan (median, max), the largest
// flown yaw rate against the limit, wall time), replans.csv (one row per re-plan epoch) and trajectory.csv (the
// truth's LVLH relative position and the flown yaw every record step).
#include <string>

#include <nlohmann/json.hpp>

#include "sim/formation/formation_simulator.hpp"

namespace dragfleet::sim {

nlohmann::json formation_summary_json(const FormationSimulationResult& result);
std::string formation_replans_csv(const FormationSimulationResult& result);
std::string formation_trajectory_csv(const FormationSimulationResult& result);

}  // namespace dragfleet::sim
