#pragma once
// The closed-loop phasing simulator (issue: truth-model simulator): every satellite is propagated in Cartesian
// with the truth models of the scenario (gravity field, atmosphere with its unmodelled fluctuation, true ballistic
// coefficients per mode, duty cycle); every cycle the controller receives noisy OD of the commissioned satellites
// only, runs the same controller::PhasingController the daemon runs, and its high-drag windows are flown from the cycle epoch
// on. The controller never reads the truth.
#include <functional>
#include <memory>
#include <limits>
#include <string>
#include <vector>

#include "astro/spaceweather/space_weather.hpp"
#include "sim/phasing_campaign_link.hpp"
#include "controller/phasing_controller.hpp"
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
  /// The plan's fleet phasing time from its epoch; when the generator did not converge, the prediction's P50
  /// (finite; prediction_status then says beyond_horizon or not converged).
  double predicted_phasing_days = 0.0;
  double lower_bound_days = 0.0;  //!< the cycle's nominal bound from its epoch; NaN once the summary's bound is set
  /// The cycle's phasing-time interval from its epoch (controller/phasing_time_prediction.hpp; NaN when not
  /// planned), its status, the earliest satellite re-entry at the planned duty and whether it comes before the P90.
  double predicted_p10_days = std::numeric_limits<double>::quiet_NaN();
  double predicted_p50_days = std::numeric_limits<double>::quiet_NaN();
  double predicted_p90_days = std::numeric_limits<double>::quiet_NaN();
  std::string prediction_status;
  /// The fleet's true-over-model authority the closed loop sees (controller::FleetAuthorityScale), NaN without.
  double authority_scale = std::numeric_limits<double>::quiet_NaN();
  double authority_scale_sigma = std::numeric_limits<double>::quiet_NaN();
  double earliest_reentry_days = std::numeric_limits<double>::quiet_NaN();
  bool reentry_warning = false;
  std::vector<controller::DutyTradeOption> duty_trade;  //!< the plan's trade (not a cycles.csv column)
  double cpu_s = 0.0;
  std::uint64_t seed = 0;
  std::vector<controller::PhasingSatelliteConfig> ballistics;  //!< the BCs in force after the cycle
  std::vector<std::pair<std::string, controller::DragWindow>> windows;  //!< windows issued for the coming cycle
  /// Uplink at contacts: per satellite uplinked, the delay [s] from the cycle epoch until its commands act, and
  /// the satellites no contact reached (they kept their on-board commands).
  std::vector<double> uplink_delays_s;
  int uplinks_missed = 0;
};

/// A satellite whose truth came down to the propagator's minimum altitude (80 km): the run ends that day.
struct Reentry {
  std::string satellite;
  double day = 0.0;          //!< days since the scenario epoch
  double altitude_km = 0.0;  //!< geocentric |r| - R_E where the propagation stopped
};

struct SimulationSummary {
  std::string scenario;
  /// "completed" (all the days), or "reentry" (a satellite re-entered: the run ended that day; see reentries).
  std::string status = "completed";
  std::vector<Reentry> reentries;
  bool phased = false;
  double phasing_time_days = -1.0;  //!< first day from which every satellite stays within tolerance (-1: never)
  /// The controller's nominal bound: the largest flip-flop time of the exact assignment at the first cycle with the
  /// whole fleet under control, from the scenario epoch (days).
  double lower_bound_days = 0.0;
  double ratio_to_lower_bound = 0.0;
  /// The oracle bound: Planet's exact-assignment flip-flop bound at the scenario epoch with the TRUE authority of
  /// the truth model (true BCs, density without its fluctuation), from the deployment states (days; NaN if none).
  double oracle_lower_bound_days = 0.0;
  double ratio_to_oracle_bound = 0.0;  //!< phasing time / oracle bound (NaN if not phased)
  double days_phased_at_end = 0.0;  //!< how long the fleet has stayed phased at the end of the run
  double first_phased_day = -1.0;   //!< first day with every satellite within tolerance (-1: never)
  double longest_phased_days = 0.0; //!< the longest run of consecutive days with every satellite within tolerance
  double final_max_slot_error_deg = 0.0;          //!< on the last day, over the satellites
  double final_max_rate_error_deg_per_day = 0.0;  //!< on the last day
  /// Over the run: the farthest any satellite went past its assigned slot (on the side opposite to where it came
  /// from while it kept that slot) - Planet's Flock 2p lesson is this number.
  double max_overshoot_deg = 0.0;
  /// Over the days from the phasing day on: the largest slot and rate errors (the station keeping's box).
  double max_slot_error_after_phasing_deg = 0.0;
  double max_rate_error_after_phasing_deg_per_day = 0.0;
  double altitude_loss_km_max = 0.0;
  double altitude_loss_km_mean = 0.0;
  double controller_cpu_s_max = 0.0;
  double controller_cpu_s_mean = 0.0;
  int cycles = 0, cycles_refused = 0, cycles_failed = 0;
  /// Close approaches of the truth below the campaign's screening threshold (controller/close_approach_screen.hpp
  /// on each day's 900 s truth samples; a pair's approaches less than the merge gap apart are one encounter; a
  /// pair counts from the first cycle it starts farther apart than the threshold, so the deployment cluster does
  /// not), the closest such approach over the run (infinity: none), and the cycles whose plan warned of one ahead.
  double close_approach_threshold_m = 0.0;
  int close_approaches = 0;
  double min_separation_m = 0.0;
  int cycles_warning_close_approach = 0;
  /// Uplink at contacts (controller.uplink_at_contacts): plans' satellite uplinks, the delay from the cycle epoch
  /// until the new commands act (mean, max), and the satellite-cycles no contact reached.
  bool uplink_at_contacts = false;
  int uplinks = 0;
  double uplink_delay_h_mean = 0.0, uplink_delay_h_max = 0.0;
  int uplinks_missed = 0;
  /// The predictions served (issue 21), as days since the scenario epoch (cycle day + the interval), to score them
  /// against phasing_time_days: the first planned cycle's (day 0) and the first planned cycle's at or after day
  /// 30. NaN when there is no such cycle. cycles_reentry_warning: planned cycles that warned of a re-entry before
  /// phasing.
  double prediction_day0_p10_days = std::numeric_limits<double>::quiet_NaN();
  double prediction_day0_p50_days = std::numeric_limits<double>::quiet_NaN();
  double prediction_day0_p90_days = std::numeric_limits<double>::quiet_NaN();
  std::string prediction_day0_status;
  double prediction_day30_p10_days = std::numeric_limits<double>::quiet_NaN();
  double prediction_day30_p50_days = std::numeric_limits<double>::quiet_NaN();
  double prediction_day30_p90_days = std::numeric_limits<double>::quiet_NaN();
  std::string prediction_day30_status;
  int cycles_reentry_warning = 0;
  /// The first planned cycle's phasing-time / altitude trade (controller::DutyTradeOption; empty for the coupled
  /// planners): what each base duty would cost, to score against runs flown at that duty.
  std::vector<controller::DutyTradeOption> duty_trade_day0;
  int satellites = 0;
  int days = 0;  //!< days simulated: the distinct days of daily.csv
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
/// optional; it seeds the truth and the controller's campaign). `space_weather` drives the truth (and the
/// controller's forecast) when the scenario asks for "cssi"; pass nullptr for a scenario that uses "constant".
/// The cycles are those of `link` (e.g. dragfleetd over HTTP), or of the campaign in process when null; the loop is
/// the same either way, and controller_cpu_s is the link's wall time (in process: the thread's CPU time).
SimulationResult run_phasing_simulation(const Scenario& scenario, std::shared_ptr<const astro::SpaceWeather> space_weather,
                                        int days = 0, std::optional<unsigned long long> seed = std::nullopt,
                                        const ProgressFn& progress = {}, PhasingCampaignLink* link = nullptr);

/// The campaign options and the fleet the controller is told of for `scenario` with `seed`.
controller::PhasingCampaignOptions scenario_campaign_options(const Scenario& scenario, unsigned long long seed);

/// Initial ECI states of the deployment (satellite k gets an along-track delta-v from the pattern), ids "sat-01"...
std::vector<estimator::SatelliteOd> deployment_states(const Scenario& scenario, std::mt19937_64& rng);

/// The slot vector of the scenario's plan for `fleet_size` satellites (allocator/slot_vector.hpp).
std::vector<double> scenario_slots(const Scenario& scenario);

}  // namespace dragfleet::sim
