#pragma once
// Serialisation of a phasing simulation's results: summary.json, daily.csv, cycles.csv, commands.csv. Strings
// only; the caller writes the files.
#include <string>

#include <nlohmann/json.hpp>

#include "sim/fleet_simulator.hpp"

namespace dragfleet::sim {

nlohmann::json summary_json(const SimulationSummary& summary);
/// day, satellite, theta_deg, theta_dot_deg_per_day, slot_deg, slot_error_deg, high_drag_fraction, altitude_km,
/// controlled, bc_low_estimate_kg_m2, bc_high_estimate_kg_m2
std::string daily_csv(const SimulationResult& result);
/// day, status, reference, predicted_phasing_days, lower_bound_days (nan after the first cycle with the whole fleet:
/// the nominal allocation is no longer run), cpu_s, seed, message
std::string cycles_csv(const SimulationResult& result);
/// day, satellite, start_utc, end_utc, duty: the high-drag windows issued for each cycle
std::string commands_csv(const SimulationResult& result);

}  // namespace dragfleet::sim
