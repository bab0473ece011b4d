#pragma once
// The closed-loop phasing simulator (issue: truth-model simulator): every satellite is propagated in Cartesian
// with the truth models of the scenario (gravity field, atmosphere with its unmodelled fluctuation, true ballistic
// coefficients per mode, duty cycle); every cycle the controller receives noisy OD of the commissioned satellites
// only, runs the same PhasingController the daemon runs, and its high-drag windows are flown from the cycle epoch
// on. The controller never reads the truth.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "astro/spaceweather/space_weather.hpp"
#include "sim/external_phasing_controller.hpp"
#include "sim/phasing_controller.hpp"
#include "sim/scenario.hpp"

namespace dragfleet::sim {

/// One satellite on one day, from the truth (a line fit of the true theta_osc over the day).
struct DailyRecord {
  int day = 0;                    //!< days since the scenario epoch (the record's day starts then)
  std::string id;
  double theta_deg = 0.0;         //!< true mean theta ahead of the reference at the start of the day, [0, 360)
  double theta_dot_deg_per_day = 0.0;
  double slot_deg = -1.0;         //!< assigned slot (-1: none yet)
  double slot_error_deg = 0.0;    //!< wrapped theta - slot (0 without slot)
  double high_drag_fraction = 0.0;//!< commanded high-drag share of the day (duty-weighted)
  double altitude_km = 0.0;       //!< average of |r| - R_E over the day (geocentric)
  bool controlled = false;        //!< commissioned and under control
  double bc_low_estimate_kg_m2 = 0.0;  //!< the controller's current BC_L / BC_H for this satellite
  double bc_high_estimate_kg_m2 = 0.0;
  double predicted_phasing_days = 0.0;  //!< the plan in force: days from this record's day to its slot (0 without plan)
};

struct CycleRecord {
  int day = 0;
  std::string status;             //!< planned | refused_stale_od | failed
  std::string message;
  std::string reference_id;
  double predicted_phasing_days = 0.0;
  double lower_bound_days = 0.0;  //!< the cycle's nominal bound from its epoch; NaN once the summary's bound is set
  double cpu_s = 0.0;
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, DragWindow>> windows;  //!< windows issued for the coming cycle
};

struct SimulationSummary {
  std::string scenario;
  bool phased = false;
  double phasing_time_days = -1.0;  //!< first day from which every satellite stays within tolerance (-1: never)
  double lower_bound_days = 0.0;    //!< largest flip-flop time of the exact assignment at day 0, nominal authority
  double ratio_to_lower_bound = 0.0;
  double days_phased_at_end = 0.0;  //!< how long the fleet has stayed phased at the end of the run
  double max_slot_error_deg = 0.0;  //!< at the end
  double max_rate_error_deg_per_day = 0.0;
  double altitude_loss_km_max = 0.0;
  double altitude_loss_km_mean = 0.0;
  double controller_cpu_s_max = 0.0;
  double controller_cpu_s_mean = 0.0;
  int cycles = 0, cycles_refused = 0, cycles_failed = 0;
  int satellites = 0;
  int days = 0;
  unsigned long long seed = 0;
};

struct SimulationResult {
  SimulationSummary summary;
  std::vector<DailyRecord> daily;
  std::vector<CycleRecord> cycles;
};

/// Progress: day k of N done.
using ProgressFn = std::function<void(int day_done, int days_total)>;

/// Runs the scenario (validated) for `days` (<= 0: the scenario's) with seed `seed` (the scenario's if empty
/// optional). `space_weather` drives the truth (and the controller's forecast) when the scenario asks for "cssi";
/// pass nullptr for a scenario that uses "constant".
/// With `external`, the cycles are that controller's (e.g. dragfleetd over HTTP) instead of the in-process one;
/// the simulator's own ballistic-coefficient estimation is then off (it is the controller's business), and
/// controller_cpu_s is the wall time of the external cycle.
SimulationResult run_phasing_simulation(const Scenario& scenario, std::shared_ptr<const astro::SpaceWeather> space_weather,
                                        int days = 0, std::optional<unsigned long long> seed = std::nullopt,
                                        const ProgressFn& progress = {},
                                        ExternalPhasingController* external = nullptr);

/// Initial ECI states of the deployment (satellite k gets an along-track delta-v from the pattern), ids "sat-01"...
std::vector<estimator::SatelliteOd> deployment_states(const Scenario& scenario, std::mt19937_64& rng);

/// The slot vector of the scenario's plan for `fleet_size` satellites (allocator/slot_vector.hpp).
std::vector<double> scenario_slots(const Scenario& scenario);

}  // namespace dragfleet::sim
