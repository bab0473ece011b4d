#pragma once
// A phasing campaign: the Planet-style daily cycle (controller/phasing_controller.hpp) together with everything
// that carries from one cycle to the next - the plan in force (reference, slot assignment and kept turns, the pair
// state filter's memory, the command schedule that warm-starts the annealer), the ballistic-coefficient estimator
// and its window of arcs (Planet's mitigation of the authority shortfall, Foster et al. 2017 Fig. 12: every
// satellite's BCs re-estimated each cycle from its own decay against the commands it was given), and the bound of
// the first full-fleet cycle. dragfleetd and the simulator run this one object; its state is a value
// (PhasingCampaignState) that serialises to JSON and back exactly (controller/phasing_campaign_state.hpp), so a
// daemon that stores it with each plan continues the same campaign after a restart.
//
// Randomness: each cycle's generator is seeded from the campaign seed and the cycle epoch (cycle_seed), so a cycle
// is reproducible from its logged seed and epoch alone, whatever ran before it.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "astro/atmosphere/atmosphere.hpp"
#include "controller/blackout.hpp"
#include "controller/high_drag_schedule.hpp"
#include "controller/phasing_controller.hpp"
#include "controller/plan_screening.hpp"
#include "controller/uplink_plan.hpp"
#include "estimator/fleet_ballistic_estimator.hpp"

namespace dragfleet::controller {

struct PhasingCampaignOptions {
  /// The daily cycle's options; the annealer's budget is 3e5 iterations per cycle (the validated scenarios' 2-3e5).
  PhasingControllerOptions controller = [] {
    PhasingControllerOptions o;
    o.commands.annealing.k_max = 300000;
    return o;
  }();
  std::string atmosphere = "nrlmsise00";  //!< the controller's density model (controller/model_factory.hpp spec)
  /// The space weather the controller plans with beyond its cycle epoch: "file" - the space-weather file as it
  /// stands, for every epoch (in real time its own predictions past its last observation; in a replay of a past
  /// campaign its observations, a perfect forecast); "persistence" - the file up to the cycle epoch and, where it
  /// holds observations beyond, persistence of what was known then (astro/spaceweather/issued_space_weather.hpp).
  /// In real time the two are the same. Read by whoever builds the campaign's atmosphere each cycle (dragfleetd's
  /// phasing runner, the simulator's in-process link).
  std::string space_weather_forecast = "file";
  std::uint64_t seed = 1;                 //!< campaign seed (cycle_seed)
  double slot_tolerance_rad = 0.5 * 3.14159265358979323846 / 180.0;  //!< phased: |theta - slot| below this ...
  double rate_tolerance_rad_s = 0.05 * 3.14159265358979323846 / 180.0 / 86400.0;  //!< ... and |theta_dot| below
  /// Planet's mitigation: re-estimate each satellite's BC_L, BC_H every cycle (estimator/fleet_ballistic_estimator).
  bool bc_estimation = true;
  std::size_t bc_window_arcs = 120;     //!< the estimator's batch window, in cycles (the default controller's)
  bool bc_weighted_pooling = false;     //!< FleetBallisticOptions::weighted_pooling
  double bc_prior_relative_sigma = 0.1; //!< FleetBallisticOptions::pooled_relative_sigma
  /// The OD noise the controller assumes (per axis, 1 sigma): the state filter's measurement model and, propagated
  /// into one cycle's mean a, the BC estimator's arc sigma.
  double od_position_sigma_m = 10.0;
  double od_velocity_sigma_m_s = 0.01;
  /// switching_feedback: approach the slot with the fixed time constant controller.commands.feedback.
  /// approach_time_constant_s instead of the one derived from the slot tolerance (finalise).
  bool feedback_approach_fixed = false;
  /// Close-approach screening of every new plan (controller/plan_screening.hpp): threshold, span, sampling.
  PlanScreeningOptions close_approach;
  /// Uplink at ground-station contacts (controller/uplink_plan.hpp); off by default. Stations come from the
  /// deployment (daemon) or the scenario (simulator).
  UplinkOptions uplink;
  /// Drag-mode blackouts (controller/blackout.hpp), applied to what each satellite flies after the uplink; none by
  /// default. The near-contact rule uses the uplink option's stations.
  BlackoutOptions blackouts;
  /// Sets the derived fields of `controller` (station-keeping box = half the tolerances, the filter's OD sigmas)
  /// and validates everything; throws InvalidArgument naming the option.
  void finalise();
};

/// Everything the next cycle needs of the campaign so far.
struct PhasingCampaignState {
  /// The plan in force, reduced to what the next cycle reads (memory_of): reference, epoch, step, arrival step,
  /// command rows, and per satellite its slot, state, target, turn releases, filter memory and modelled drift.
  std::optional<PhasingCyclePlan> plan_in_force;
  double plan_q_ref_pa = 0.0;  //!< the plan in force's dynamic pressure at its epoch, as forecast then
  /// The reference's mean elements the plan in force's authority profile started from: the next cycle samples that
  /// orbit again with the space weather as then known (the BC arcs' drag model; PhasingController::
  /// hindcast_q_ref_pa). Absent (a state written before it was kept): plan_q_ref_pa.
  std::optional<astro::MeanKeplerian> plan_reference_mean;
  /// Current BC estimates per satellite (absent: the prior).
  std::map<std::string, PhasingSatelliteConfig> ballistics;
  std::map<std::string, estimator::BallisticArcHistory> bc_histories;
  /// The high-drag windows each satellite was commanded, from its last BC record on (the arcs' high-drag share),
  /// kept up to commanded_until: an arc that ends later than that counts as unmodelled (kCommandMemoryS).
  std::map<std::string, HighDragSchedule> commanded;
  std::map<std::string, astro::Epoch> commanded_until;
  /// The first cycle with the whole fleet under control: its plan carries the nominal bound (the simulator's
  /// summary bound); later cycles skip that second allocation.
  std::optional<astro::Epoch> full_fleet_epoch;
  int cycles_planned = 0;
  /// Per satellite, the share of the latest plan's rule-blackout span free for high drag (absent: 1), planned with
  /// by the next cycle (PhasingController::set_high_drag_availability).
  std::map<std::string, double> high_drag_availability;
};

/// How far ahead of the plan in force the state remembers it: the filter's prediction and the modelled drift for
/// kFilterMemorySteps steps (a cycle later than that starts the pair filter afresh), the commanded windows for
/// kCommandMemoryS (a BC arc that ends later counts as unmodelled). Without the bound a 600-day plan of 88
/// satellites would be stored in full with every daily plan.
inline constexpr std::size_t kFilterMemorySteps = 31;
inline constexpr double kCommandMemoryS = 60.0 * 86400.0;

/// The plan reduced to what PhasingController::run_cycle reads of its `previous` (and what the state stores).
PhasingCyclePlan memory_of(const PhasingCyclePlan& plan);

/// The per-cycle seed: a hash of the campaign seed and the epoch's TAI nanoseconds.
std::uint64_t cycle_seed(std::uint64_t campaign_seed, const astro::Epoch& epoch);

class PhasingCampaign {
 public:
  /// `fleet`: every satellite of the fleet with its prior BCs (OD of a cycle may cover a subset: satellites not yet
  /// commissioned). `atmosphere`: the controller's density model (from the factory with options.atmosphere and the
  /// space-weather forecast). `state`: where the campaign stands (empty: a new campaign).
  PhasingCampaign(std::vector<PhasingSatelliteConfig> fleet, std::vector<double> slots_rad,
                  std::shared_ptr<const astro::Atmosphere> atmosphere, PhasingCampaignOptions options,
                  PhasingCampaignState state = {});

  /// One cycle at `epoch` from the latest OD: plans, then (for a new plan) records each satellite's arc for the BC
  /// estimator, updates the estimates and makes the plan the one in force. A cycle that plans nothing (stale OD,
  /// failure) leaves the state as it was. Never throws for operational failures.
  PhasingCyclePlan run_cycle(const astro::Epoch& epoch, const std::vector<estimator::SatelliteOd>& od);

  const PhasingCampaignState& state() const { return state_; }
  const PhasingCampaignOptions& options() const { return options_; }
  const std::vector<PhasingSatelliteConfig>& fleet() const { return fleet_; }
  const PhasingController& controller() const { return controller_; }
  /// The BCs in force for every satellite of the fleet (estimate or prior).
  std::vector<PhasingSatelliteConfig> ballistics() const;

 private:
  void update_ballistics(PhasingCyclePlan& plan);  // says in plan.message when the arcs' drag fell back
  /// Each satellite's trajectory flying the new plan, for the uplink's contact search and the blackout rules (empty
  /// when neither needs them); `error` says why a prediction failed.
  std::vector<SampledTrajectory> predict_tracks(const PhasingCyclePlan& plan,
                                                const std::vector<estimator::SatelliteOd>& od,
                                                std::string& error) const;
  void apply_uplink(PhasingCyclePlan& plan, const std::vector<SampledTrajectory>& tracks,
                    const std::string& track_error) const;
  std::map<std::string, double> apply_blackouts(PhasingCyclePlan& plan, const std::vector<SampledTrajectory>& tracks,
                                                const std::string& track_error) const;
  void record_commanded(const PhasingCyclePlan& plan);
  void screen(PhasingCyclePlan& plan, const std::vector<estimator::SatelliteOd>& od) const;
  estimator::FleetBallisticOptions ballistic_options(
      double mean_a_m, const std::vector<estimator::SatelliteRelativeState>& sources) const;

  std::vector<PhasingSatelliteConfig> fleet_;  // priors
  PhasingCampaignOptions options_;
  PhasingCampaignState state_;
  PhasingController controller_;  // its BCs set from the state before every cycle
};

}  // namespace dragfleet::controller
