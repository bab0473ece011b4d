#pragma once
// A closed-loop LQR rendezvous case (sim/scenarios/mazal-*.json): two satellites, the pitch controller of Mazal et
// al. (JGCD 2016) with its nominal model, and the truth the satellites fly in (Mazal Sec. IV, Table 1). Parsed
// strictly: an unknown key, a value of the wrong type or outside its range is a ScenarioError naming the key.
//
// Document (units in the key names; every key but "method" and "epoch" is optional and defaults to Mazal case I):
//   method        "lqr" (required: tells these files from the phasing scenarios of sim/scenario.hpp)
//   name, description, epoch (ISO-8601 UTC, required), days, seed
//   satellites    {mass_kg, s1_m2, s2_m2, s3_m2}                              both alike (Mazal Sec. II, IV)
//   chaser, target {a_km, e, inclination_deg, raan_deg, arg_perigee_deg, mean_anomaly_deg}   Brouwer MEAN elements
//   truth         {gravity ("zonal:2", "zonal:8", ... controller/model_factory.hpp), atmosphere ("nrlmsise00"),
//                  space_weather ("cssi" | "constant"), constant_f107_sfu, constant_f107a_sfu, constant_ap,
//                  max_f107_ratio, co_rotation (bool), drag_coefficient {model: "constant", cd} | {model: "cook",
//                  wall_temperature_K, mass_ratio}}
//   od            {position_sigma_m, velocity_sigma_m_s}        Gaussian OD errors (0: the controller sees truth)
//   controller    {cycle_interval_s, and the members of an lqr fleet's "lqr" settings (controller/
//                  lqr_options_codec.hpp): s1_m2, s2_m2 (default: the satellites'), cd, q1, q2, rho_chaser_kg_m3,
//                  rho_target_kg_m3 (default 1.1e-12 both), a0_km, inclination_deg (default: the target's mean elements
//                  at the first cycle), relative_angle ("argument_of_latitude" (Eq. 11) | "relative_mean_longitude"),
//                  step_s (hold of each command), horizon_days, settle_radius, estimate_density,
//                  density_estimate_gain, and the blackouts: blackout_rules, blackout_windows (satellite "chaser" or
//                  "target"), blackout_span_hours, blackout_sample_step_s (controller/blackout_options_codec.hpp;
//                  no_high_drag_near_contact_min is refused: a case has no ground stations)}
//   uncertainty   {rho_error_max_kg_m3, cb_error_max_m2_kg, density_scale_height_km, delta_a_check_km}  (Eq. 36-62)
//   propagation   {method ("rkf78" | "dp54"), rel_tolerance, abs_tolerance_m, initial_step_s, max_step_s, parallel}
//   output        {record_interval_s (a multiple of the update interval), final_window_days, checkpoint_days}
//   acceptance    {linearisation_bound_km, max_final_along_track_km}
//   reference     {source, final_distance_km, out_of_plane_km}   the paper's figures, echoed in the summary
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "astro/propagation/propagator.hpp"
#include "astro/spaceweather/space_weather.hpp"
#include "astro/time/epoch.hpp"
#include "command_gen/lqr/lqr_controller.hpp"
#include "command_gen/lqr/uncertainty_analysis.hpp"
#include "controller/lqr_cycle.hpp"
#include "sim/lqr/pitch_box_drag_force.hpp"
#include "sim/scenario.hpp"

namespace dragfleet::sim {

/// Brouwer mean elements of one satellite at the scenario epoch, as Mazal Sec. IV gives them (km, deg).
struct LqrInitialMeanElements {
  double a_km = 6800.0;
  double e = 0.0005;
  double inclination_deg = 10.0;
  double raan_deg = 0.0;
  double arg_perigee_deg = 0.0;
  double mean_anomaly_deg = 0.0;
};

struct LqrTruthSettings {
  std::string gravity = "zonal:2";        //!< Mazal Eq. 65 with L = 2 (cases I-III) or 8 (IV-V)
  std::string atmosphere = "nrlmsise00";  //!< Mazal Sec. IV: NRLMSISE-00 is the truth density
  std::string space_weather = "cssi";     //!< "cssi": the real indices (the caller supplies the file); "constant"
  double constant_f107_sfu = 75.0;        //!< "constant" only: F10.7 of the previous day [sfu]
  double constant_f107a_sfu = 75.0;       //!< "constant" only: 81-day centred F10.7 [sfu]
  double constant_ap = 5.0;               //!< "constant" only: daily Ap
  /// F10.7 / F10.7A above which the previous-day flux counts as flare-contaminated and is replaced by F10.7A
  /// (sim/lqr/flare_filtered_space_weather.hpp; the observed 938.6 sfu of 2011-03-07 falls in the cases' span).
  double max_f107_ratio = 3.0;
  PitchBoxDragOptions drag;               //!< C_D model and co-rotation (Table 1)
};

struct LqrOdSettings {
  double position_sigma_m = 0.0;    //!< 1-sigma per ECI axis
  double velocity_sigma_m_s = 0.0;  //!< 1-sigma per ECI axis
};

/// The controller of the case and how the closed loop runs it. The block is read through the LQR options codec
/// (controller/lqr_options_codec.hpp: the same members as an lqr fleet's "lqr" settings in dragfleetd), plus
/// cycle_interval_s, which belongs to the loop rather than to the controller.
struct LqrControllerSettings {
  /// The cycle's options. Scenario defaults where they differ from the codec's: S1, S2 from "satellites" (the
  /// controller knows the faces), rho_C* = rho_T* = 1.1e-12 kg/m^3 (Mazal Sec. IV: fixed nominal densities, no
  /// density model in the controller). a0 and the inclination, when not given, are the target's Brouwer mean
  /// elements at the first cycle, kept for the run (Mazal: a0 = a_bar_T(t0)).
  controller::LqrCycleOptions options = [] {
    controller::LqrCycleOptions o;
    o.densities = command_gen::lqr::NominalDensities{};
    return o;
  }();
  /// [s] How often the loop runs a cycle (OD -> mean elements -> w -> held schedule); in between, the satellites
  /// fly the last schedule. A multiple of options.step_s, at most options.horizon_s. options.step_s: the
  /// controller samples the OD at every hold (its own closed loop at the hold rate); 86400: dragfleetd's daily
  /// ground cycle, each day flying the mean model's prediction of the cycle (what `simulate --against` can run).
  double cycle_interval_s = 600.0;
};

struct LqrUncertaintySettings {
  double rho_error_max_kg_m3 = 1.0e-12;    //!< drho^M (Mazal Sec. IV A)
  double cb_error_max_m2_kg = 0.005223;    //!< du^M (Mazal Sec. IV A, from Fig. 3)
  double density_scale_height_km = 58.515; //!< H of Eq. 44-45 (the value of Fig. 2, Vallado's table)
  double delta_a_check_km = 4.9;           //!< |da| at which Eq. 60 and 62 are checked (Mazal Sec. IV A)
};

struct LqrPropagationSettings {
  astro::IntegrationMethod method = astro::IntegrationMethod::kRungeKuttaFehlberg78;
  double rel_tolerance = 1e-10;
  double abs_tolerance_m = 1e-6;  //!< [m, m/s] (astro/propagation/propagator.hpp)
  double initial_step_s = 150.0;  //!< first trial step of each controller interval
  double max_step_s = 600.0;
  /// Propagate the two satellites of an interval in two threads. Off by default: each interval is only ~0.1 ms of
  /// work per satellite, and on a loaded machine the per-interval hand-over costs more than it saves
  /// (docs/performance/lqr_cases.md). Results are bitwise identical either way.
  bool parallel = false;
};

struct LqrOutputSettings {
  double record_interval_s = 600.0;  //!< a record every this many seconds (a multiple of the update interval)
  double final_window_days = 1.0;    //!< span before the end (and each checkpoint) for distance statistics
  /// Snapshots of the state at these days (e.g. a paper's run length); those beyond the span are not reported.
  std::vector<double> checkpoint_days;
};

struct LqrAcceptance {
  double linearisation_bound_km = 10.0;     //!< |Delta a_bar| the model is assumed to stay within (Sec. III D)
  double max_final_along_track_km = 50.0;   //!< converged needs |Delta theta_bar| a0 below this at the end
};

/// The paper's figures for the case, echoed into the summary to stand beside ours.
struct LqrPaperReference {
  std::string source;
  std::optional<double> final_distance_km;
  std::optional<double> out_of_plane_km;
};

struct LqrScenario {
  std::string name;
  std::string description;
  astro::Epoch epoch = astro::Epoch::from_utc(2010, 1, 11, 12, 23, 0.0);
  double days = 450.0;
  unsigned long long seed = 1;
  PitchBoxGeometry satellites;
  LqrInitialMeanElements chaser;
  LqrInitialMeanElements target{6800.01, 0.001, 10.0, 0.0, 0.0, 20.0};
  LqrTruthSettings truth;
  LqrOdSettings od;
  LqrControllerSettings controller;
  LqrUncertaintySettings uncertainty;
  LqrPropagationSettings propagation;
  LqrOutputSettings output;
  LqrAcceptance acceptance;
  LqrPaperReference reference;

  /// Cross-field checks (ScenarioError naming the scenario and the key): the controller configuration
  /// (command_gen::lqr::validate: gains > 0, S2 <= S1, authority in both directions, ...), the hold keeping the
  /// sampled loop stable, the cycle interval a multiple of the hold within the horizon, the record interval a
  /// multiple of the hold, the propagation options, the gravity spec.
  void validate() const;
};

/// True when the document is an object whose "method" is "lqr" (the CLI uses it to choose the parser). Never
/// throws: malformed JSON gives false.
bool is_lqr_scenario(std::string_view json_text);

/// Parses and validates an LQR case. `source` names the document in error messages.
LqrScenario parse_lqr_scenario(std::string_view json_text, std::string_view source);

/// The controller configuration the scenario implies before the first cycle (a0 and inclination from the target's
/// initial mean elements unless given): the uncertainty analysis of Sec. III C-D and the Lyapunov values of the
/// records use it.
command_gen::lqr::LqrConfig lqr_controller_config(const LqrScenario& scenario);

/// The inputs of the uncertainty analysis of Mazal Sec. III C-D (Eq. 36-62) the scenario implies.
command_gen::lqr::UncertaintyAnalysisInputs lqr_uncertainty_inputs(const LqrScenario& scenario);

/// The constant provider of a scenario with space_weather "constant" (InvalidArgument for "cssi").
std::shared_ptr<const astro::SpaceWeather> lqr_constant_space_weather(const LqrScenario& scenario);

}  // namespace dragfleet::sim
