#pragma once
// The real runner of "phasing" fleets: the Planet-style controller cycle of sim/phasing_controller.hpp (the same
// code the closed-loop simulator runs) behind the service's CycleRunner seam. The controller's models: EGM96 10x10
// and NRLMSISE-00 driven by the CSSI space-weather file (its predictions are the forecast), each satellite's
// configured BC_L, BC_H. Settings read from the fleet: horizon_days (default 200), annealing_iterations (3e5),
// seed (1), max_od_age_days (3), fit_sample_step_s (60), authority_margin (0), plan_continuity (false), per_pair_arrival (false), fractional_duty (false), state_filter (false)
// with od_position_sigma_m (10) and od_velocity_sigma_m_s (0.01),
// reallocation_min_gain_fraction (0.1) and reallocation_min_gain_days (10) of the slot hysteresis,
// reference_time_weight (0: Planet's flip-flop costs in the slot assignment; allocator/allocate.hpp),
// low_drag_differential (false: the pairs' free drift from the BC_L differences, sim/phasing_controller.hpp),
// keep_target_turn (false: the target's whole turn kept while the slot is kept),
// joint_turns (false: with fractional_duty, targets a full turn behind moved ahead when that lowers the coupled bound),
// switching_feedback (false: decoupled switching-curve feedback against a reference at a base duty,
// command_gen/switching_feedback.hpp) with reference_duty (0.15) and feedback_curve_factor (0.8),
// release_unreachable_turn (false: with switching_feedback and keep_target_turn, a kept turn the law cannot stop on
// is given up for the next one when that arrives turn_release_gain_days (30) earlier, at most max_turn_releases (1)
// times per satellite; sim/phasing_controller.hpp),
// station_keeping_duty (0.25), and slot_tolerance_deg / rate_tolerance_deg_per_day (the station-keeping box is half
// of each, as in sim/ scenarios). Each cycle is warm-started from the plan in force (its "warm_start" details):
// same reference, slot hysteresis against its assignment, its commands as the annealer's start.
#include <string>

#include "services/daemon/cycle_runner.hpp"
#include "services/daemon/space_weather_file.hpp"

namespace dragfleet::service {

class PhasingCycleRunner final : public CycleRunner {
 public:
  /// The space-weather file is read on the first cycle (a missing file fails that cycle, not the daemon).
  explicit PhasingCycleRunner(std::string space_weather_file);
  std::string name() const override { return "phasing-controller"; }
  CycleOutcome run(const FleetCycleRequest& request, JobControl& control) override;

 private:
  SpaceWeatherFile space_weather_;
};

}  // namespace dragfleet::service
