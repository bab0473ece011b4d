#pragma once
// The Planet-style controller cycle (Foster et al. Fig. 2), the same code for the simulator and the daemon:
//   OD states -> relative-state estimator (mean theta, theta_dot; estimator/) -> control authority over the horizon
//   (Eq. 2-5) -> slot allocation (allocator/, exact by default, hysteresis against the previous assignment) ->
//   coupled command generation (command_gen/, Algorithm 3 + station keeping) -> high-drag windows per satellite.
// The controller sees only OD and its own nominal models (gravity field, atmosphere with the space-weather
// forecast, each satellite's current ballistic-coefficient estimates).
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "allocator/allocate.hpp"
#include "astro/atmosphere/atmosphere.hpp"
#include "command_gen/phasing_command_generator.hpp"
#include "estimator/control_authority.hpp"
#include "estimator/relative_state_estimator.hpp"
#include "estimator/authority_scale_filter.hpp"
#include "estimator/relative_state_filter.hpp"
#include "controller/close_approach_screen.hpp"
#include "controller/high_drag_schedule.hpp"
#include "controller/blackout.hpp"
#include "controller/decay_lifetime.hpp"
#include "controller/phasing_time_prediction.hpp"
#include "controller/uplink_plan.hpp"

namespace dragfleet::controller {

struct PhasingSatelliteConfig {
  std::string id;
  double bc_low_kg_m2 = 0.0;   //!< current estimate (or prior) in low drag
  double bc_high_kg_m2 = 0.0;  //!< ... in high drag
};

/// How the commands are planned (mutually exclusive; each has its own options in PhasingControllerOptions):
enum class PlanningMethod {
  /// Planet's coupled binary windows (Foster et al. Algorithm 3, simulated annealing) with station keeping;
  /// `commands.per_pair_arrival` applies (on by default when read by the options codec: with one common arrival
  /// step the daily replan never phased flock2p, controller/phasing_options_codec.cpp).
  kAnnealedWindows,
  /// Fractional daily duties realising the coupled lower bound exactly (command_gen/coupled_reachability.hpp), no
  /// annealing; `commands.per_pair_arrival` applies.
  kFractionalDuty,
  /// Decoupled switching-curve feedback against a reference at a constant base duty
  /// (command_gen/switching_feedback.hpp); `commands.feedback`, `release_unreachable_turn` apply.
  kSwitchingFeedback,
};
const char* to_string(PlanningMethod method);

struct PhasingControllerOptions {
  std::string gravity = "egm96:10x10";  //!< controller's gravity model (controller/model_factory.hpp spec)
  /// The fits' span (1 day) and sampling: 300 s, one RKF7(8) step per sample (fit_propagator_options).
  estimator::RelativeStateOptions fit = [] {
    estimator::RelativeStateOptions o;
    o.sample_step_s = 300.0;
    return o;
  }();
  /// The default controller (issue 21; docs/validation/phasing.md, "The default controller"): switching feedback
  /// against the fleet's anchor at the base duty 0.5, the pair filter, kept turns with one release, four pulses per
  /// orbit, reassignment only for a gain of 100 % and 60 days, 120 days of BC arcs - the settings measured best on
  /// smoke, bc-lesson and flock2p; an operator sets only the slots, the tolerances, the cycle and the horizon.
  PlanningMethod method = PlanningMethod::kSwitchingFeedback;
  int authority_samples_per_orbit = 24;
  int horizon_steps = 250;               //!< planning horizon in steps of step_s
  double step_s = 86400.0;               //!< Eq. 6 discretisation (1 day at ~500 km)
  double max_od_age_s = 3.0 * 86400.0;   //!< refuse to plan from OD older than this (no commands from stale OD)
  /// Exact allocation; hysteresis keeps the assignment in force unless the new optimum is faster by more than 10 %
  /// and more than 10 days: a phasing campaign lasts months, and a reassignment half-way throws away what the
  /// satellites have already drifted (with noisy OD and changing BC estimates the optimum wanders by a few percent).
  allocator::AllocationOptions allocation = [] {
    allocator::AllocationOptions o;
    o.hysteresis.min_relative_improvement = 1.0;
    o.hysteresis.min_absolute_improvement_s = 60.0 * 86400.0;
    return o;
  }();
  /// Planning margin on the control authority: slot allocation and command generation use (1 - margin) times the
  /// modelled authority, so that braking starts early enough when the true authority falls short of the model (an
  /// unmodelled density fluctuation, BC estimates still settling). Overshooting a slot costs a second flip-flop;
  /// arriving early costs a few days of station keeping. 0 = plan with the model as it is.
  double authority_margin = 0.2;
  /// Cycle-to-cycle Kalman filter of each pair's (theta, theta_dot) with the model of the commands flown since the
  /// previous plan (estimator/relative_state_filter.hpp). The OD noise sigmas are the measurement model.
  struct StateFilter {
    bool enabled = true;
    double od_position_sigma_m = 10.0;      //!< per axis, 1 sigma, each satellite
    double od_velocity_sigma_m_s = 0.01;
    double authority_uncertainty = 0.3;     //!< 1-sigma relative error of the modelled authority
    double accel_sigma_fraction = 0.05;     //!< unmodelled relative acceleration, as a fraction of the authority
    /// The authority-scale filter's random walk: 1-sigma change of the persistent true-over-model authority per
    /// day (the model's bias drifts with the solar cycle; 0.002 / sqrt(day) allows 0.02 over 100 days). Its
    /// fluctuation about that bias from cycle to cycle is authority_uncertainty.
    double authority_scale_walk_per_day = 0.002;
  } state_filter;
  /// OD noise by source and per satellite (estimator/od_noise_model.hpp, defaults documented there): the pair
  /// filter's measurement model and the BC estimator's weights, so that a fleet may mix GPS and TLE satellites.
  /// GPS is state_filter's od_position_sigma_m / od_velocity_sigma_m_s; a source or satellite listed here
  /// overrides its default.
  struct OdNoise {
    std::map<estimator::OdSource, estimator::OdNoiseModel> by_source;
    std::map<std::string, estimator::OdNoiseModel> by_satellite;
  } od_noise;
  /// The noise model of satellite `id`'s OD from `source`: its own entry, else its source's, else the default.
  estimator::OdNoiseModel od_noise_of(const std::string& id, estimator::OdSource source) const;
  /// How the satellites fly a partial duty d: high drag for d of every 1/pulses of an orbit (controller::HighDragSchedule's
  /// duty period = orbit period / pulses). One pulse per orbit puts all of it at one orbital phase, where the density
  /// differs from the orbit mean (a circular orbit's geodetic altitude, hence its density, varies twice per orbit:
  /// ~30 % at 475 km); four pulses sample the orbit every 90 deg and cancel that second harmonic (sin-105: inside
  /// 0.1 deg for 41 days instead of 26).
  int partial_duty_pulses_per_orbit = 4;
  /// Model each pair's free relative acceleration in low drag from the satellites' low-drag BCs,
  /// d_i,k = theta_ddot_i,k (1/BC_L,i - 1/BC_L,ref) / (1/BC_H,i - 1/BC_L,i) (Eq. 5 with the two low-drag BCs; the
  /// authority row theta_ddot_i,k carries 3 q_ref,k / a_ref), in the command generator's Eq. 6
  /// (command_gen/coupled_dynamics.hpp, "Free drift") and in the state filter's prediction. Planet's Eq. 6 assumes
  /// equal BC_L; with the BC estimation on, the per-satellite estimates carry the difference. The slot allocation
  /// (flip-flop costs) still assumes no drift.
  bool model_low_drag_differential = false;
  /// Keep a satellite's target on the same whole turn while it keeps its slot: the allocator re-chooses the target
  /// slot + 2 pi k every cycle (the hysteresis pins the slot index only), and a satellite drifting a turn every ~80 days
  /// (flock3p) flips between two arrivals a turn apart.
  bool keep_target_turn = true;
  /// With switching_feedback and keep_target_turn: a kept turn is given up for the next one along the pair's motion
  /// when the law, run with the estimated authority (no planning margin), arrives at the next turn more than
  /// turn_release_gain_s earlier than at the kept one - i.e. the kept turn is out of the law's reach and the pair
  /// would overshoot its slot and come back. Why: a satellite's first turn is chosen on its commissioning day with
  /// the fleet's pooled BC prior (flock3p: 1.3-1.9 x its own later estimate of the authority), and a kept turn that
  /// needs more brake than the satellite has costs a 300-day return (docs/HISTORY.md, session 8). Only the
  /// further turn is offered, only for a worse arrival by the gain, and at most max_turn_releases times per
  /// satellite: released every time the model said so (flock3p, 760 days), the Doves whose authority estimate kept
  /// falling coasted from turn to turn (sat-64: -2.9 deg/day from day 240 to 600; 81 of 87 arrived, 83 without).
  bool release_unreachable_turn = true;
  double turn_release_gain_s = 30.0 * 86400.0;
  int max_turn_releases = 1;
  /// Run the second exact allocation with the unscaled model (no margin, no hysteresis, Planet's costs) for
  /// PhasingCyclePlan::nominal_lower_bound_s; off: that field is NaN and the cycle does one allocation (the
  /// simulator needs the bound only until the fleet is complete: flock3p's 88 x 88 matrices, twice a day).
  bool nominal_bound = true;
  /// Avoid close approaches between fleet members by crossing (issue 24; allocator/crossing_free_assignment.hpp):
  /// the slot assignment keeps the fleet's along-track order (a deployment cluster ordered by drift rate), each
  /// slot reached without passing the reference; the first cycle's reference is the satellite that makes that
  /// assignment cheapest; no turn is released; with switching feedback no satellite overtakes its neighbour
  /// (crossing_gap_m). The nominal bound stays the unconstrained one (the cost shows).
  bool avoid_crossings = false;
  /// switching_feedback: steer the reference too, against the fleet's anchor - a virtual point flying the base duty
  /// (command_gen/feedback_anchor.hpp), chosen on the first cycle to minimise the campaign's bottleneck and then
  /// carried from plan to plan (PhasingCyclePlan::anchor_*). Off: the reference flies the base duty itself. With
  /// avoid_crossings it is off whatever this says (the keep-order guard is relative to the reference).
  bool feedback_anchor = true;
  /// avoid_crossings with switching feedback: the along-track gap [m] no satellite closes below on its neighbour in
  /// the slot order (command_gen::SwitchingFeedbackOptions::keep_order_gap_rad). Set by the campaign to twice its
  /// close-approach threshold.
  double crossing_gap_m = 2000.0;
  /// step/horizon are overwritten from the fields above, and the method flags (switching_feedback,
  /// fractional_duty) from `method`.
  command_gen::CommandGenOptions commands = [] {
    command_gen::CommandGenOptions o;
    // The anchor's base duty: 0.35 against 0.5 (both signs alike) over the 40-run Monte Carlo of issue 21, 39 of 40
    // phased against 38, the same median, a lower worst ratio and 3-15 % less altitude lost (docs/validation/phasing.md).
    o.feedback.reference_duty = 0.35;
    o.feedback.curve_factor = 0.8;
    return o;
  }();
  /// The fleet's phasing time as P10/P50/P90 (controller/phasing_time_prediction.hpp). The cycle sets its
  /// common_authority_sigma to state_filter.authority_uncertainty (the authority error the pair filter assumes).
  PredictionOptions prediction;
  double prediction_satellite_authority_sigma = 0.1;  //!< each satellite's own relative authority error (1 sigma)
  /// Each satellite's remaining lifetime at its planned duty (controller/decay_lifetime.hpp): re-entry altitude.
  LifetimeOptions lifetime;
  /// switching_feedback: the base duties d0 of the phasing-time / altitude trade served with every plan
  /// (PhasingCyclePlan::duty_trade, highest first, with the law's own d0 added when it is not among them); each in
  /// (0, 1). Empty: no trade.
  std::vector<double> duty_trade = {0.5, 0.35, 0.25, 0.15};
  /// Refuses a value out of range and an option the method cannot honour (release_unreachable_turn without
  /// switching feedback, per_pair_arrival with it).
  void validate() const;
};

enum class CycleStatus {
  kPlanned,      //!< a new plan
  kRefusedStale, //!< OD older than max_od_age_s: no new commands, the previous plan stays in force
  kFailed,       //!< estimation, allocation or command generation failed: the previous plan stays in force
};
const char* to_string(CycleStatus status);

struct SatelliteCommandPlan {
  std::string id;
  bool is_reference = false;
  std::size_t slot_index = 0;     //!< into the controller's slot vector (not for the reference)
  double slot_rad = 0.0;
  double theta_rad = 0.0;         //!< estimated mean theta at the cycle epoch
  double theta_dot_rad_s = 0.0;
  double target_theta_rad = 0.0;
  double phasing_time_s = 0.0;    //!< predicted by the coupled plan
  /// switching_feedback with the authority scale known: the arrival of the law's rollout on the authority the
  /// closed loop sees (command_gen SatellitePlan::closed_loop_time_s); NaN otherwise.
  double closed_loop_time_s = std::numeric_limits<double>::quiet_NaN();
  double flip_flop_time_s = 0.0;  //!< two-satellite optimum of its pair (lower bound)
  double altitude_lost_m = 0.0;   //!< predicted over the plan
  HighDragSchedule schedule;      //!< windows at UTC epochs
  std::vector<double> predicted_theta_rad;  //!< at epoch + k step_s
  std::vector<double> predicted_theta_dot_rad_s;
  std::vector<double> drift_theta_ddot_rad_s2;  //!< model_low_drag_differential: the pair's modelled drift per step
  std::optional<estimator::PairEstimate> filtered;  //!< state_filter: the filtered state and its covariance
  /// state_filter: the authority the closed loop sees for this pair (estimator/authority_scale_filter.hpp)
  std::optional<estimator::AuthorityScaleEstimate> authority_scale;
  int turn_releases = 0;  //!< release_unreachable_turn: how often this satellite's turn has been given up so far
  /// Uplink at contacts (PhasingCampaignOptions::uplink, controller/uplink_plan.hpp): the contact the new commands
  /// go up at; `schedule` is then what the satellite flies - the on-board commands until uplink->effective, the
  /// plan's from then on. Absent with uplink_missed when no contact was usable: `schedule` is the on-board one.
  std::optional<Uplink> uplink;
  bool uplink_missed = false;
  /// Blackouts (PhasingCampaignOptions::blackouts, controller/blackout.hpp): the intervals, from the cycle epoch
  /// on, in which this satellite flies no high drag; `schedule` has none inside them.
  std::vector<Blackout> blackouts;
  /// Remaining lifetime [s] from the cycle epoch at the plan's mean duty down to the re-entry altitude
  /// (controller/decay_lifetime.hpp); +inf when the controller models no decay.
  double remaining_lifetime_s = std::numeric_limits<double>::infinity();
};

/// The fleet's true-over-model authority (estimator/authority_scale_filter.hpp) from its satellites' scales s_i
/// (each pair's s_sat; the reference's own, seen by every pair, is left out) with variances v_i:
/// scale = sum(s_i / v_i) / sum(1 / v_i), sigma = sum(1 / v_i)^-1/2 (a common bias, the density model's),
/// spread = the satellites' own scatter about it beyond their variances (their BCs'):
/// sqrt(max(0, sum (s_i - scale)^2 / (n - 1) - mean v_i)).
struct FleetAuthorityScale {
  double scale = 1.0;
  double sigma = std::numeric_limits<double>::quiet_NaN();  //!< NaN: no pair estimate
  double spread = 0.0;
  std::size_t pairs = 0;
};
FleetAuthorityScale fleet_authority_scale(const std::vector<estimator::AuthorityScaleEstimate>& pairs);

/// The commanded part of a plan's prediction for one satellite k steps (elapsed_s) after the plan's epoch, at the
/// model's authority: the plan predicted with (1 - margin) x it, and Eq. 6 is linear in it, so its prediction less
/// the free motion (theta_0 + T theta_dot_0) and less the modelled drift (not scaled: it is not a command) is scaled
/// by 1 / (1 - margin) and the drift added back: the pair filter's commanded effect (its process model), since the
/// margin is the law's deliberate shortfall, not a model error. Needs k < the plan's predicted rows.
struct PlannedEffect {
  double theta_rad = 0.0;
  double theta_dot_rad_s = 0.0;
};
PlannedEffect commanded_effect_at_model(const SatelliteCommandPlan& p, std::size_t k, double elapsed_s, double step_s,
                                        double authority_margin);

/// The factor on the forward acceleration a satellite's braking curve assumes (command_gen PhasingProblem::
/// forward_curve_scale): the lower 1-sigma bound of the authority the closed loop has measured for it, s - sigma_s
/// (its pair's authority-scale filter: true over modelled, from the duties commanded - a high-drag availability
/// below 1 shows in it), over the planning share (the planning authority over the model's: (1 - margin) x the
/// availability; in (0, 1], else InvalidArgument), clamped to [0.2, 1]. The
/// law's curve never assumes more high-drag authority than that bound: a satellite that has not flown high drag yet
/// has the scale's prior (1 +- authority_uncertainty, 0.3: 0.875 at the 0.2 margin), one measured above its
/// planning share keeps its curve (1). Why: flock2p seed 2024's sat-12 coasted in low drag for 88 days on a BC_H
/// pooled from the fleet and modelled 35 % above the reference's authority, started its brake on that curve and
/// overshot its slot by 27 deg (docs/HISTORY.md, session 26).
double forward_curve_scale(const estimator::AuthorityScaleEstimate& seen, double planning_share);

/// One option of the phasing-time / altitude trade (issue 21, "the planner can trade phasing time for altitude"):
/// what the fleet's campaign would cost with the switching-feedback law's base duty d0 set to reference_duty. A
/// lower d0 brakes with less (the law's backward acceleration is c d0 r) and sinks the whole fleet more slowly (every
/// satellite's duty is d0 plus its corrections), so the phasing time grows as the altitude loss falls.
struct DutyTradeOption {
  double reference_duty = 0.0;
  bool in_force = false;  //!< the law's own base duty (the plan's): its entry is the plan's prediction and lifetimes
  /// The phasing-time prediction with this d0 (controller/phasing_time_prediction.hpp, the law's two accelerations
  /// at d0, each pair's calibration on the plan carried over) [s from the cycle epoch].
  double p10_s = 0.0;
  double p50_s = 0.0;
  double p90_s = 0.0;
  /// The largest altitude loss [m] over the satellites until the P50, and whose: each satellite's planned mean duty
  /// shifted by d0 - the plan's d0 (clamped to [0, 1]), its decay integrated through the lifetime model's
  /// atmosphere (controller/decay_lifetime.hpp, altitude_after_m).
  double altitude_loss_m = 0.0;
  std::string altitude_loss_id;
  /// The shortest remaining lifetime at those duties [s], whose, and whether it comes before the P90.
  double earliest_reentry_s = std::numeric_limits<double>::infinity();
  std::string earliest_reentry_id;
  bool reentry_before_phasing = false;
};

struct PhasingCyclePlan {
  astro::Epoch epoch;
  CycleStatus status = CycleStatus::kFailed;
  std::string message;
  std::string reference_id;
  double step_s = 86400.0;
  double fleet_phasing_time_s = 0.0;
  double lower_bound_s = 0.0;          //!< the command generator's flip-flop bound (with the planning margin)
  double nominal_lower_bound_s = 0.0;  //!< largest flip-flop time of the exact assignment with the unscaled model
  std::uint64_t seed = 0;               //!< command generator's annealing seed
  std::size_t phasing_steps = 0;        //!< the plan's arrival step N* (command_gen), from this plan's epoch
  command_gen::PlanStatus command_status = command_gen::PlanStatus::kNotConverged;
  estimator::RelativeStateEstimate estimate;
  estimator::ControlAuthorityProfile authority;
  allocator::AllocationResult allocation;
  command_gen::CommandSchedule commands;  //!< duty per step, for warm starts of the next cycle
  /// feedback_anchor: the reference's state in the anchor frame at every step from the epoch (error relative to its
  /// target [rad], rate [rad/s]): the anchor the next cycle continues from; empty otherwise.
  std::vector<double> anchor_error_rad;
  std::vector<double> anchor_rate_rad_s;
  std::vector<SatelliteCommandPlan> satellites;  //!< reference first
  /// The ballistic coefficients in force after this cycle (the campaign's estimates, or the priors), per satellite
  /// of the fleet: what the next cycle will plan with.
  std::vector<PhasingSatelliteConfig> ballistics;
  /// The screening of the plan's predicted trajectories for close approaches between its satellites
  /// (controller/plan_screening.hpp; empty when screening is off). Its warning is in `message`.
  CloseApproachScreen close_approaches;
  /// The fleet's phasing time from the epoch as an interval with a status (controller/phasing_time_prediction.hpp):
  /// finite whenever the pairs have authority, also for a plan the command generator did not converge
  /// (fleet_phasing_time_s is then +inf); filled for planned cycles.
  PhasingTimePrediction prediction;
  /// The authority the closed loop sees, over the fleet (state_filter on): the pairs' scales
  /// (SatelliteCommandPlan::authority_scale) combined by inverse variance.
  FleetAuthorityScale authority_scale;
  /// The earliest remaining lifetime over the satellites and whose; reentry_warning when it is shorter than the
  /// prediction's P90 (the fleet would re-enter before it is phased; the warning is also in `message`).
  double earliest_reentry_s = std::numeric_limits<double>::infinity();
  std::string earliest_reentry_id;
  bool reentry_warning = false;
  /// switching_feedback: the phasing-time / altitude trade over PhasingControllerOptions::duty_trade (empty for the
  /// other planners, and when the prediction failed).
  std::vector<DutyTradeOption> duty_trade;
  const SatelliteCommandPlan* find(const std::string& id) const;
};

class PhasingController {
 public:
  /// `slots_rad`: the slot vector relative to the reference (allocator/slot_vector.hpp); at least as many slots as
  /// non-reference satellites. The atmosphere is the controller's model (its space weather is the forecast).
  PhasingController(std::vector<PhasingSatelliteConfig> satellites, std::vector<double> slots_rad,
                    std::shared_ptr<const astro::Atmosphere> atmosphere, PhasingControllerOptions options);

  /// Updates a satellite's ballistic coefficients (Planet's mitigation: estimates from observed decay).
  void set_ballistics(const std::string& id, double bc_low_kg_m2, double bc_high_kg_m2);
  /// The share of time a satellite may fly high drag, in (0, 1] (1 by default): the blackout rules' recurring
  /// share taken out (eclipse, sunlight, near contact; controller/blackout.hpp). The planning authority of the
  /// satellite - as itself and as the reference - is the model's times this share, so the plan foresees the
  /// windows the blackouts will cut (the flown high drag of a long window is its length times the share).
  void set_high_drag_availability(const std::string& id, double fraction);
  /// PhasingControllerOptions::nominal_bound from the next cycle on.
  void set_nominal_bound(bool on) { options_.nominal_bound = on; }
  const std::vector<PhasingSatelliteConfig>& satellites() const { return satellites_; }
  const std::vector<double>& slots_rad() const { return slots_rad_; }
  const PhasingControllerOptions& options() const { return options_; }
  const std::shared_ptr<const astro::GravityModel>& gravity() const { return gravity_; }
  const std::shared_ptr<const astro::Atmosphere>& atmosphere() const { return atmosphere_; }

  /// Step 0 of a plan's control-authority profile sampled again - the same orbit of `reference_mean` (a profile's
  /// ControlAuthorityProfile::reference_mean), the same samples - with the space weather of the atmosphere as it
  /// stands now [Pa]. A later cycle's model of the drag the satellites met since that plan: where the space weather
  /// is reissued each cycle, the indices observed since, not the forecast the plan was made with.
  double hindcast_q_ref_pa(const astro::MeanKeplerian& reference_mean) const;

  /// One cycle at `epoch` from the latest OD of the satellites under control (a subset of the configured ones:
  /// satellites not yet commissioned are simply absent). The reference is the previous plan's, or the lowest
  /// orbit on the first cycle. Never throws for operational failures: the status says what happened.
  PhasingCyclePlan run_cycle(const astro::Epoch& epoch, const std::vector<estimator::SatelliteOd>& od,
                             const PhasingCyclePlan* previous, std::mt19937_64& rng) const;

 private:
  struct Cycle;  // one cycle's working state (phasing_controller.cpp)
  const PhasingSatelliteConfig& config(const std::string& id) const;
  double planning_share(const std::string& id) const;
  std::vector<double> planning_authority(const Cycle& c, const std::string& id) const;
  std::vector<double> low_drag_drift(const Cycle& c, const std::string& id) const;
  command_gen::DecayRates decay_rates(const Cycle& c, const std::string& id) const;
  void estimate_state(Cycle& c) const;
  bool choose_crossing_free_reference(Cycle& c) const;
  void model_authority(Cycle& c) const;
  /// The control-authority profile's settings over `steps` steps (the plan's horizon, or the hindcast's one step).
  estimator::ControlAuthorityOptions authority_options(int steps) const;
  void filter_pairs(Cycle& c) const;
  void allocate_slots(Cycle& c, std::mt19937_64& rng) const;
  command_gen::FeedbackAnchor anchor_of(const Cycle& c, const command_gen::CommandGenOptions& cg,
                                        bool targets_held, bool* carried = nullptr) const;
  void settle_anchor_frame(Cycle& c, const command_gen::CommandGenOptions& cg) const;
  void wrap_new_targets_to_anchor(Cycle& c, const command_gen::CommandGenOptions& cg, const std::vector<bool>& kept) const;
  std::vector<int> command_problem(Cycle& c, const command_gen::CommandGenOptions& cg, const std::mt19937_64& rng) const;
  void fill_plan(Cycle& c, const std::vector<int>& releases) const;

  std::vector<PhasingSatelliteConfig> satellites_;
  std::map<std::string, double> availability_;  //!< set_high_drag_availability (absent: 1)
  std::vector<double> slots_rad_;
  std::shared_ptr<const astro::Atmosphere> atmosphere_;
  PhasingControllerOptions options_;
  std::shared_ptr<const astro::GravityModel> gravity_;
};

}  // namespace dragfleet::controller
