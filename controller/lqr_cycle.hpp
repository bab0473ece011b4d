#pragma once
// The LQR rendezvous cycle of Mazal et al. (JGCD 2016), the same code for dragfleetd (services/daemon/
// lqr_cycle_runner.cpp) and the simulator (sim/lqr/lqr_simulator.cpp). One cycle at an epoch t_c:
//   1. both OD states (epoch <= t_c, at most max_od_age_s old) are brought to t_c (J2, no drag: the gap is short
//      and the controller has no better model of the drag than its nominal one) and turned into Brouwer mean
//      elements (first order in J2, astro/elements/brouwer_lyddane.hpp, as Mazal Sec. IV);
//   2. w = [Delta theta_bar, Delta a_bar] (Mazal Eq. 11-12; or with the relative mean longitude in place of Eq. 11,
//      LqrRelativeAngle);
//   3. the controller - closed-form gain (Eq. 22-25) at the linearisation reference a0, i (Mazal: a0 = a_bar_T(t0),
//      fixed for the whole manoeuvre: carried in LqrCycleState from the first cycle unless the options fix it),
//      nominal C_D* and densities rho_C*, rho_T* (given, or NRLMSISE-00 averaged over each satellite's mean orbit at
//      t_c) - is run forward on its own mean model (Eq. 18) over the horizon in hold steps
//      (command_gen/lqr/pitch_schedule.hpp): the pitch pair (beta_C, beta_T) of Eq. 40-42 and 63 held over each
//      step, the predicted w at each step, and when the prediction settles inside the settling radius.
// The schedule is flown as it is until the next cycle: a cycle every hold step is the controller sampling the OD
// at the hold rate; one cycle a day (dragfleetd's ground cycle) flies a day of the mean model's own prediction.
//
// Drag-mode blackouts (issue 24, options.blackouts: the rules and operator windows of controller/blackout.hpp, the
// phasing campaign's): each satellite's blackouts over the horizon come from satellite_blackouts on its predicted
// trajectory - the cycle-epoch state of step 1 propagated with the same J2 model (no drag: over a one-day horizon
// the decay the controller cannot model better shifts the orbit along track by (3/4) n (da/dt) t^2, ~2 km at
// case I's ~30 m/day, i.e. shadow times by ~0.3 s; the blackouts are widened to whole seconds) sampled every
// blackout_sample_step_s over min(blackout_span_hours, horizon); Sun and shadow of astro/ephemeris, contacts with
// options.stations. Inside a blackout the satellite's pitch is fixed at its minimum-drag attitude
// (command_gen::lqr::kBlackoutPitchRad, 90 deg: "no high drag"); the schedule predicts and commands exactly that
// (command_gen/lqr/pitch_schedule.hpp: holds split at each blackout boundary), so the controller compensates in
// the holds outside them. A trajectory that cannot be predicted fixes the pitch over the whole horizon
// ("prediction_failed") for a satellite under a rule; "unpredicted" (beyond the rules' span) likewise.
//
// Outcomes are data: stale OD and a failed mean-element conversion are a status with a message; a configuration
// that cannot make a controller (InvalidArgument) throws.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "astro/atmosphere/atmosphere.hpp"
#include "astro/elements/orbit_state.hpp"
#include "astro/time/epoch.hpp"
#include "command_gen/lqr/lqr_controller.hpp"
#include "command_gen/lqr/pitch_schedule.hpp"
#include "controller/blackout.hpp"
#include "controller/contact_predictor.hpp"

namespace dragfleet::controller {

/// Which relative angle the controller regulates to zero.
enum class LqrRelativeAngle {
  /// Mazal Eq. 11: Delta theta_bar = (omega_bar + M_bar)_C - (omega_bar + M_bar)_T, each from its own node.
  kArgumentOfLatitude,
  /// The relative mean longitude of the relative-orbital-element literature (D'Amico 2010, "Autonomous formation
  /// flying in low Earth orbit", Eq. 2.2): Delta theta_bar + cos(i_bar_T) Delta Omega_bar, the along-track angle of
  /// the chaser seen in the target's orbital plane. The differential J2 node drift built up during the manoeuvre
  /// (Delta Omega ~ 1e-3 rad at i = 10 deg) otherwise leaves an along-track offset a cos(i) Delta Omega (~7 km)
  /// that Eq. 11 does not see.
  kRelativeMeanLongitude,
};
const char* to_string(LqrRelativeAngle angle);  //!< "argument_of_latitude" | "relative_mean_longitude"

/// w from two sets of mean elements at one epoch: Mazal Eq. 11-12 (command_gen::lqr::mean_relative_state), or with
/// Delta theta_bar + cos(i_T) Delta Omega_bar (wrapped to [-pi, pi]) for kRelativeMeanLongitude.
command_gen::lqr::MeanRelativeState lqr_relative_state(const astro::MeanKeplerian& chaser,
                                                       const astro::MeanKeplerian& target, LqrRelativeAngle angle);

/// Everything that configures the cycle (defaults: Mazal Sec. IV and Table 1, case I). The options codec
/// (controller/lqr_options_codec.hpp) maps these to and from JSON.
struct LqrCycleOptions {
  double s1_m2 = 0.06;     //!< [m^2] the controller's face S1 (Mazal Sec. II), both satellites alike
  double s2_m2 = 0.01;     //!< [m^2] face S2 (<= S1: Eq. 63 holds the minimum cross-section at beta = 90 deg)
  double cd_nominal = 2.2; //!< [-] C_D* (Mazal Sec. IV)
  command_gen::lqr::LqrWeights weights;  //!< q~1, q~2 (normalised units, Sec. III C; Table 1: 5e-17)
  /// rho_C*, rho_T* (Mazal Sec. IV: 1.1e-12 kg/m^3 both); absent: NRLMSISE-00 averaged over each satellite's mean
  /// orbit at the cycle epoch (the caller's atmosphere).
  std::optional<command_gen::lqr::NominalDensities> densities;
  /// [m] the linearisation reference a0 (Eq. 13-15); absent: the target's mean a at the first cycle, then kept.
  std::optional<double> a0_m;
  /// [rad] the mean inclination of the plant (Eq. 7); absent: the target's at the first cycle, then kept.
  std::optional<double> inclination_rad;
  LqrRelativeAngle relative_angle = LqrRelativeAngle::kArgumentOfLatitude;
  double step_s = 600.0;        //!< [s] hold of each pitch command (zero-order hold of the sampled loop)
  double horizon_s = 86400.0;   //!< [s] length of the schedule of one cycle
  /// The prediction's settling radius in the normalised [rad, km] norm: the cycle's phasing time is when the
  /// prediction stays inside it. Mazal's Eq. 39 radius is 0.0195 for the paper's set-up (Sec. IV A).
  double settle_radius_normalised = 0.02;
  double max_od_age_s = 3.0 * 86400.0;  //!< [s] no commands from OD older than this
  /// Nominal densities from the observed decay: from the second cycle on, rho_C*, rho_T* are those with which the
  /// controller's own model of the decay (Mazal Eq. 16: d a_bar/dt = -2 sqrt(mu a0) rho u, u = C_B0* cos(beta - psi)
  /// of Eq. 4 with C_D*) reproduces each satellite's change of mean a since the previous cycle under the pitch
  /// angles it was commanded (LqrCycleState::arc), blended into the previous estimate with density_estimate_gain.
  /// The estimate absorbs the C_D* error too: the allocation of Eq. 63 then produces the commanded input with the
  /// true authority. Why: a daily cycle flies a day of the mean model's open-loop prediction, whose fast mode
  /// (1/(b k2) = 23 min at q~ = 5e-17) over-corrects by the ratio g of true to nominal authority each day; the
  /// day-to-day error then grows by -(g - 1) per cycle, unstable for g > 2 - which the truth reaches as the pair
  /// decays into denser air (Mazal case I: rho ~ 2.4e-12 against rho* = 1.1e-12 after day 420). Needs arcs over
  /// which the decay dominates the first-order Brouwer residual of a_bar (~0.5 m at i = 10 deg against ~20 m/day
  /// of decay): cycles a day or more apart. The first cycle uses `densities` (or the NRLMSISE-00 average).
  bool estimate_density = false;
  double density_estimate_gain = 0.5;  //!< (0, 1]: weight of the newest arc's density in the estimate
  /// Drag-mode blackouts (controller/blackout.hpp; none by default): in each, the satellite's pitch is fixed at its
  /// minimum-drag attitude. Operator windows name the satellites by the ids run_cycle is given.
  BlackoutOptions blackouts;
  /// The deployment's ground stations, for blackouts.near_contact_s (not in the codec: dragfleetd's
  /// [ground_stations]); LqrRendezvous refuses the near-contact rule without them.
  std::vector<GroundStation> stations;

  /// Ranges and cross-field rules (InvalidArgument naming the option): positive finite geometry, gains, C_D*,
  /// densities, step, horizon; S2 <= S1; a0 above the Earth's radius; inclination in [0, pi].
  void validate() const;
};

/// What carries from one cycle to the next: the linearisation reference fixed at the first planned cycle (Mazal
/// Sec. III A: one virtual satellite 0 at a0 = a_bar_T(t0) for the whole manoeuvre, so the gain does not move with
/// the decay of the pair). A value: the daemon stores it with each plan (controller/lqr_cycle_state.hpp: JSON and
/// back exactly) and the next cycle continues from it.
struct LqrCycleState {
  std::optional<double> a0_m;             //!< [m] the reference once fixed (or the option's value)
  std::optional<double> inclination_rad;  //!< [rad]
  std::optional<astro::Epoch> reference_epoch;   //!< the cycle that fixed them
  std::optional<astro::Epoch> last_cycle_epoch;  //!< the last planned cycle (cycles must not go back in time)
  std::int64_t cycles_planned = 0;
  /// estimate_density: the last planned cycle's mean a of both satellites and the angles it commanded, the arc
  /// over which the next cycle measures the decay.
  struct DecayArc {
    astro::Epoch epoch;
    double a_mean_chaser_m = 0.0, a_mean_target_m = 0.0;  //!< [m] Brouwer mean a at `epoch`
    double step_s = 0.0;     //!< [s] hold of each angle
    double horizon_s = 0.0;  //!< [s] end of the schedule (the last hold is shortened to it)
    std::vector<double> beta_chaser_rad, beta_target_rad;  //!< held from epoch + j step (j = 0 .. n - 2)
    /// [s] when the schedule was split at blackout boundaries: the time after `epoch` of each angle, held until
    /// the next one's (the last ends at the horizon); empty: angle j from j step.
    std::vector<double> t_s;
    bool operator==(const DecayArc& other) const = default;
  };
  std::optional<DecayArc> arc;
  std::optional<command_gen::lqr::NominalDensities> density_estimate;  //!< [kg/m^3] the current estimate
  bool operator==(const LqrCycleState& other) const;
};

enum class LqrCycleStatus {
  kPlanned,       //!< a new schedule
  kRefusedStale,  //!< OD older than max_od_age_s: no new commands
  kFailed,        //!< mean elements or the propagation to the cycle epoch failed: no new commands
};
const char* to_string(LqrCycleStatus status);

struct LqrCyclePlan {
  astro::Epoch epoch;
  LqrCycleStatus status = LqrCycleStatus::kFailed;
  std::string message;
  astro::MeanKeplerian chaser_mean, target_mean;  //!< at the cycle epoch (planned cycles)
  command_gen::lqr::MeanRelativeState w;          //!< the estimate the schedule starts from
  command_gen::lqr::LqrConfig config;             //!< the controller this cycle planned with
  double k1_per_m_rad = 0.0, k2_per_m2 = 0.0;     //!< its gain (Eq. 25)
  std::string density_source;                     //!< "options" | "NRLMSISE-00 orbit average" | "decay estimate"
  /// estimate_density: the densities the arc since the previous cycle gave (before blending), if it was usable.
  std::optional<command_gen::lqr::NominalDensities> arc_densities;
  command_gen::lqr::PitchSchedule schedule;       //!< samples at 0, step, ..., horizon after `epoch`
  std::optional<double> settling_time_s;          //!< settling_time_s(schedule, settle radius), if inside the horizon
  std::size_t saturated_steps = 0;                //!< holds whose command saturated
  /// Each satellite's blackouts intersecting [epoch, epoch + horizon) (options.blackouts; the open-ended ones,
  /// "unpredicted" and "prediction_failed", end at the horizon). The schedule's pitch is kBlackoutPitchRad inside.
  std::vector<Blackout> chaser_blackouts, target_blackouts;
};

/// The satellites' ids, for the operator's blackout windows and the blackouts' records.
struct LqrPairIds {
  std::string chaser = "chaser";
  std::string target = "target";
};

/// The controller configuration of a cycle: the options' geometry, C_D*, weights, densities; mass; reference.
command_gen::lqr::LqrConfig lqr_config(const LqrCycleOptions& options, double mass_kg, double a0_m,
                                       double inclination_rad, const command_gen::lqr::NominalDensities& densities);

/// Orbit-averaged density over a mean orbit (36 points evenly spaced in mean anomaly) at its epoch [kg/m^3].
double orbit_average_density(const astro::Atmosphere& atmosphere, const astro::MeanKeplerian& mean);

/// A chaser-target pair under the LQR cycle, with the state carried between cycles.
class LqrRendezvous {
 public:
  /// `mass_kg`: both satellites' (Mazal Sec. II: one mass). `atmosphere`: the controller's density model, needed
  /// only when the options give no densities (may be null otherwise). Validates the options (InvalidArgument; also
  /// the near-contact blackout rule without options.stations).
  LqrRendezvous(LqrCycleOptions options, double mass_kg, std::shared_ptr<const astro::Atmosphere> atmosphere = {},
                LqrCycleState state = {});

  /// One cycle at `epoch` from the latest OD of each satellite (epochs at or before `epoch`). A planned cycle
  /// updates the state; stale OD or a failure leaves it as it was. Throws InvalidArgument for OD after the epoch,
  /// a cycle before the last planned one, and a configuration the controller refuses.
  LqrCyclePlan run_cycle(const astro::Epoch& epoch, const astro::CartesianState& chaser_od,
                         const astro::CartesianState& target_od, const LqrPairIds& ids = {});

  const LqrCycleState& state() const { return state_; }
  const LqrCycleOptions& options() const { return options_; }
  double mass_kg() const { return mass_kg_; }

 private:
  LqrCycleOptions options_;
  double mass_kg_;
  std::shared_ptr<const astro::Atmosphere> atmosphere_;
  LqrCycleState state_;
};

}  // namespace dragfleet::controller
