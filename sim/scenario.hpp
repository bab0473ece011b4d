#pragma once
// A closed-loop phasing scenario (sim/scenarios/*.json): the fleet, its deployment, the sky (truth models and
// their mismatch with the controller's), OD products, and the controller's configuration. Parsed strictly: an
// unknown key, a value of the wrong type or outside its range is a ScenarioError naming the key.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "astro/core/errors.hpp"
#include "astro/time/epoch.hpp"
#include "sim/high_drag_schedule.hpp"
#include "sim/truth_model.hpp"

namespace dragfleet::sim {

class ScenarioError : public InvalidArgument {
 public:
  using InvalidArgument::InvalidArgument;
};

enum class DeploymentPattern {
  kUniform,    //!< along-track delta-v evenly spread over [-total/2, total/2]
  kRandom,     //!< seeded uniform draws over the same range (Planet's non-uniform spread)
  kTwoGroups,  //!< two equal groups at the ends of the range with a gap in the middle (Flock 3p)
  kNone,       //!< all at one point with no relative velocity (sin-105)
};

enum class SlotPlanKind { kEqual, kEqualWithPair, kFixedSpacing, kCustom };

struct ScenarioSlots {
  SlotPlanKind kind = SlotPlanKind::kEqual;
  double pair_spacing_deg = 3.6;      //!< kEqualWithPair: the held pair's spacing (Flock 2p)
  double spacing_deg = 0.0;           //!< kFixedSpacing
  std::vector<double> angles_deg;     //!< kCustom
};

struct Scenario {
  std::string name;
  std::string description;
  astro::Epoch epoch;
  int days = 30;
  unsigned long long seed = 1;

  // Orbit (all satellites start from one deployment point).
  double altitude_km = 510.0;
  double inclination_deg = 97.4;
  double raan_deg = 0.0;
  double arg_latitude_deg = 0.0;
  double eccentricity = 0.0;

  // Fleet.
  int satellites = 4;
  double mass_kg = 5.0;
  double bc_low_kg_m2 = 0.0;   //!< nominal (controller's prior) ballistic coefficients
  double bc_high_kg_m2 = 0.0;

  // Deployment.
  DeploymentPattern deployment = DeploymentPattern::kRandom;
  double deployment_spread_m_s = 0.5;  //!< total along-track delta-v spread
  double commissioning_stagger_days = 0.0;  //!< satellite k joins control at k * stagger / (n - 1) days

  // The sky.
  std::string truth_gravity = "egm96:10x10";
  std::string truth_atmosphere = "nrlmsise00";  //!< nrlmsise00 | exponential
  std::optional<double> exponential_match_density_kg_m3;  //!< scale the exponential model to this density ...
  std::optional<double> exponential_match_altitude_km;    //!< ... at this altitude
  /// ... or as the MEAN over the scenario's circular orbit (a = R_E + altitude_km): a circular orbit's geodetic
  /// altitude rises by up to 21 km towards the poles, so a point match at the equator leaves the orbit ~15 % thinner
  /// than a model with one density along the orbit (Sin et al.'s), i.e. the like-for-like match is this one.
  bool exponential_match_orbit_average = false;
  std::string space_weather = "cssi";  //!< cssi | constant
  TruthMismatch mismatch;
  DutyCycle duty;

  // OD products.
  double od_position_sigma_m = 10.0;
  double od_velocity_sigma_m_s = 0.01;

  // Controller.
  std::string controller_gravity = "egm96:10x10";
  double cycle_days = 1.0;
  int horizon_days = 250;
  ScenarioSlots slots;
  bool bc_estimation = true;
  int bc_window_days = 30;
  /// How the satellites' own BC fits are pooled into the fleet prior: false = plain mean of 1/BC over the satellites
  /// that flew the mode for two days' worth of drag (the validated flock2p / smoke / bc-lesson runs), true = mean
  /// weighted by each fit's inverse variance in 1/BC.
  bool bc_weighted_pooling = false;
  double slot_tolerance_deg = 0.5;          //!< phased when |theta - slot| below this ...
  double rate_tolerance_deg_per_day = 0.05;  //!< ... and |theta_dot| below this, for every satellite
  double station_keeping_duty = 0.25;
  int partial_duty_pulses_per_orbit = 1;        //!< PhasingControllerOptions::partial_duty_pulses_per_orbit
  int station_keeping_segment_days = 20;        //!< command_gen::StationKeepingOptions::segment_steps (daily cycle)
  int annealing_iterations = 200000;
  double authority_margin = 0.0;                //!< PhasingControllerOptions::authority_margin
  bool plan_continuity = false;                 //!< PhasingControllerOptions::plan_continuity
  bool per_pair_arrival = false;                //!< command_gen::CommandGenOptions::per_pair_arrival
  bool state_filter = false;                    //!< PhasingControllerOptions::state_filter (sigmas from "od")
  double state_filter_authority_uncertainty = 0.3;  //!< ... its authority_uncertainty
  double state_filter_accel_sigma_fraction = 0.05;  //!< ... its accel_sigma_fraction
  bool fractional_duty = false;                 //!< command_gen::CommandGenOptions::fractional_duty (+ station keeping)
  double reallocation_min_gain_fraction = 0.10;  //!< hysteresis: re-assign slots only when the optimum is faster
  double reallocation_min_gain_days = 10.0;      //!< ... by both this fraction and these days
  double reference_time_weight = 0.0;           //!< allocator::AllocationOptions::reference_time_weight
  bool low_drag_differential = false;           //!< PhasingControllerOptions::model_low_drag_differential
  bool keep_target_turn = false;                //!< PhasingControllerOptions::keep_target_turn
  bool joint_turns = false;                     //!< command_gen::CommandGenOptions::joint_turns
  bool switching_feedback = false;              //!< command_gen::CommandGenOptions::switching_feedback
  double reference_duty = 0.15;                 //!< ... its SwitchingFeedbackOptions::reference_duty
  double feedback_curve_factor = 0.8;           //!< ... its SwitchingFeedbackOptions::curve_factor
  bool release_unreachable_turn = false;        //!< PhasingControllerOptions::release_unreachable_turn
  double turn_release_gain_days = 30.0;         //!< ... its turn_release_gain_s
  int max_turn_releases = 1;                    //!< ... its max_turn_releases

  void validate() const;
};

/// Parses a scenario document. `source` names it in error messages (file name or scenario name).
Scenario parse_scenario(std::string_view json_text, std::string_view source);

}  // namespace dragfleet::sim
