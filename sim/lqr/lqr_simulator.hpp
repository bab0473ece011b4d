#pragma once
// The closed loop of Mazal et al. (JGCD 2016), Sec. IV: two satellites propagated in Cartesian ECI under the truth
// of the scenario (zonal gravity Eq. 65, NRLMSISE-00 with the given space weather, the pitching-box drag of Eq. 64
// with C_D constant or Cook's Eq. 66-67, optionally a co-rotating atmosphere) and the LQR cycle of
// controller/lqr_cycle.hpp - the one dragfleetd runs - in process or outside it (ExternalLqrController: dragfleetd
// over HTTP). Every controller.cycle_interval_s the cycle gets both OD states (truth plus OD noise, if configured),
// converts them to Brouwer mean elements (first order, as Mazal do), forms w = [Delta theta_bar, Delta a_bar]
// (Eq. 11-12, or the relative mean longitude) and plans the pitch pair of Eq. 26, 40-42 and 63 held over each
// step of controller.step_s on its own mean model; the satellites fly those held angles until the next cycle (each
// hold is one propagate() call per satellite, the two in parallel threads if asked). A cycle every hold step is the
// controller sampling the OD at the hold rate; a cycle a day is dragfleetd's ground cycle. The controller never
// reads the truth beyond the sampled states; the records sample the truth at every hold.
//
// Outcomes are data: a propagation that stops (re-entry, step-size failure) or a cycle that plans nothing ends the
// run with status "stopped" and the records so far. Broken contracts (an invalid scenario) throw ScenarioError /
// InvalidArgument; the space weather throws DataUnavailable outside its records.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "astro/spaceweather/space_weather.hpp"
#include "command_gen/lqr/mean_relative_state.hpp"
#include "command_gen/lqr/pitch_allocation.hpp"
#include "command_gen/lqr/uncertainty_analysis.hpp"
#include "sim/lqr/external_lqr_controller.hpp"
#include "sim/lqr/lqr_scenario.hpp"

namespace dragfleet::sim {

/// One hold step: the truth at its start and the command held over it (from the cycle's schedule).
struct LqrStepRecord {
  double t_s = 0.0;               //!< [s] since the scenario epoch
  double delta_theta_rad = 0.0;   //!< Delta theta_bar (Eq. 11, or the relative mean longitude), in [-pi, pi]
  double delta_a_m = 0.0;         //!< Delta a_bar (Eq. 12)
  double w_norm = 0.0;            //!< ||w|| in the normalised units of Eq. 39 (rad, km)
  double lyapunov = 0.0;          //!< V = w^T P w / R (normalised, Sec. III C)
  double beta_chaser_rad = 0.0;   //!< beta_C commanded
  double beta_target_rad = 0.0;   //!< beta_T commanded
  double nu_desired_per_m = 0.0;  //!< -K w_predicted (Eq. 26) [1/m]: the cycle's schedule at this step
  double nu_applied_per_m = 0.0;  //!< what the nominal model sees (nu_des or the saturation limit) [1/m]
  double nu_true_per_m = 0.0;     //!< -rho_C u_C + rho_T u_T of the truth at this instant with the commanded beta
  command_gen::lqr::Saturation saturation = command_gen::lqr::Saturation::kNone;
  double distance_m = 0.0;        //!< |r_C - r_T| (truth)
  double radial_m = 0.0;          //!< r_C - r_T in the target's LVLH frame (x radial, y along-track, z cross-track)
  double along_track_m = 0.0;
  double cross_track_m = 0.0;
  double a_mean_chaser_m = 0.0;   //!< controller's Brouwer mean a
  double a_mean_target_m = 0.0;
  double out_of_plane_amplitude_m = 0.0;  //!< a_T sqrt(di^2 + (sin i dOmega)^2) of the mean elements
  double rho_chaser_kg_m3 = 0.0;  //!< truth density at the chaser
  double rho_target_kg_m3 = 0.0;
  double u_chaser_m2_kg = 0.0;    //!< truth C_B (Eq. 2) at the commanded beta
  double u_target_m2_kg = 0.0;
};

/// The truth at one instant, with statistics over the window of output.final_window_days that ends there (the
/// inter-satellite distance oscillates over each orbit with the eccentricity difference, so one sample says little).
struct LqrSnapshot {
  double day = 0.0;  //!< days since the epoch
  double distance_km = 0.0;
  double radial_km = 0.0, along_track_km = 0.0, cross_track_km = 0.0;  //!< target LVLH
  double delta_theta_deg = 0.0;
  double delta_a_m = 0.0;
  double along_track_offset_km = 0.0;  //!< Delta theta_bar a0: the mean along-track separation
  double w_norm = 0.0;
  double window_distance_mean_km = 0.0, window_distance_min_km = 0.0, window_distance_max_km = 0.0;
  double out_of_plane_amplitude_km = 0.0;  //!< max |cross-track| over the window (sampled every update)
  double out_of_plane_amplitude_mean_elements_km = 0.0;  //!< a_T sqrt(di^2 + sin^2 i dOmega^2) at the instant
  double decay_chaser_km = 0.0;  //!< a_bar(t0) - a_bar(t)
  double decay_target_km = 0.0;
};

struct LqrSimulationSummary {
  std::string scenario;
  std::string status = "completed";  //!< "completed" | "stopped" (message says why)
  std::string message;
  std::string controller = "in process";  //!< who ran the cycles ("in process" or the external controller's name)
  double cycle_interval_s = 0.0;          //!< controller.cycle_interval_s
  double days_simulated = 0.0;
  unsigned long long seed = 0;
  bool converged = false;  //!< settled inside the Eq. 39 radius and |Delta theta_bar| a0 <= acceptance bound
  LqrSnapshot final;                     //!< at the end of the run
  std::vector<LqrSnapshot> checkpoints;  //!< at output.checkpoint_days (those reached)
  double max_out_of_plane_km = 0.0;      //!< max |cross-track| over the whole run
  // Convergence (Mazal Eq. 35-39).
  double eta_bar_normalised = 0.0;            //!< [1/km] Eq. 36
  double pb_over_lambda_min = 0.0;            //!< Eq. 39
  double convergence_radius_normalised = 0.0; //!< 2 ||PB||/lambda_min eta_bar
  std::optional<double> days_to_convergence_radius;  //!< first entry into the radius
  std::optional<double> days_settled;                 //!< from when it stays inside to the end
  double max_abs_eta_normalised = 0.0;  //!< [1/km] largest |nu_true - nu_applied| seen at the updates (vs eta_bar)
  // Saturation (Eq. 40-42, 46-57).
  double days_saturated = 0.0;
  std::optional<double> last_saturated_day;
  double delta_a_min_region_iv_km = 0.0;  //!< Eq. 55
  double delta_a_max_region_ii_km = 0.0;  //!< Eq. 57
  bool within_saturation_analysis = false;  //!< Delta a_bar stayed between the limits of Eq. 55 and 57
  bool desaturation_guaranteed = false;     //!< the sufficient condition of Eq. 60 and 62 holds for eta_bar
  // Linearisation (Sec. III A, D).
  double max_abs_delta_a_km = 0.0;
  double linearisation_bound_km = 0.0;
  bool within_linearisation_bound = false;  //!< max |Delta a_bar| <= linearisation_bound_km
  double max_relative_a_offset = 0.0;       //!< max |a_bar - a0| / a0 over both satellites
  // Decay (the final one is in `final`).
  double a_mean_initial_chaser_km = 0.0, a_mean_initial_target_km = 0.0;
  // Blackouts (controller.blackout_rules, ...): hours each satellite flew at the fixed minimum-drag pitch because
  // of a blackout, and the blackout intervals the cycles reported (per cycle, those in its horizon).
  double blackout_hours_chaser = 0.0, blackout_hours_target = 0.0;
  std::int64_t blackout_intervals = 0;
  // Effort.
  std::int64_t controller_updates = 0;  //!< hold steps flown (each a command)
  std::int64_t cycles = 0;              //!< cycles planned
  std::int64_t steps_accepted = 0;
  std::int64_t force_evaluations = 0;
  double wall_time_s = 0.0;  //!< not deterministic; for the performance record only
  /// UTC days of the span whose flare-contaminated F10.7 was replaced (truth.max_f107_ratio).
  std::vector<std::string> space_weather_substituted_days;
  LqrPaperReference reference;
};

struct LqrSimulationResult {
  LqrSimulationSummary summary;
  std::vector<LqrStepRecord> records;  //!< every output.record_interval_s, the final state last
  command_gen::lqr::UncertaintyReport uncertainty;  //!< the analysis of Sec. III C-D for the configuration
  astro::Epoch epoch;                               //!< the scenario epoch (t_s = 0)
};

/// Progress: simulated days done of the total (called about once per simulated day and at the end).
using LqrProgressFn = std::function<void(double days_done, double days_total)>;

/// The cycle options the run uses: the scenario's, through the options codec and back (a fixed point of it), i.e.
/// exactly what dragfleetd decodes from the fleet settings `simulate --against` creates.
controller::LqrCycleOptions lqr_run_options(const LqrScenario& scenario);

/// Runs the case. `space_weather` drives NRLMSISE-00 (the caller builds it: CssiSpaceWeather from the CSSI file
/// for "cssi", lqr_constant_space_weather for "constant"); it must outlive the call. The scenario is validated.
/// `external`: the cycles are its (configured here); null: controller::LqrRendezvous in process.
LqrSimulationResult run_lqr_simulation(const LqrScenario& scenario, const astro::SpaceWeather& space_weather,
                                       const LqrProgressFn& progress = {}, ExternalLqrController* external = nullptr);

}  // namespace dragfleet::sim
