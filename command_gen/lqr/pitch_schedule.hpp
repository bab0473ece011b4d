#pragma once
// Pitch schedule for upload: the closed loop of Mazal et al. (JGCD 2016) run forward on its own mean model
// (Eq. 18) from the latest mean state estimate. The pitch pair commanded at each sample time is held until the
// next (zero-order hold, as the spacecraft will fly it), and the mean model is propagated exactly over each
// hold (LqrPlant::propagate_held_input), so the prediction carries no integration error. Default: one day in
// 10-minute steps.
//
// A what-if "truth" drag (other densities and C_D than the controller's nominal ones) may be given: the
// commands are still computed from the nominal model, but the state responds to the input the truth produces
// with the same pitch angles, nu_true = nu_des + eta of Eq. 31.
//
// Drag-mode blackouts (issue 24, controller/blackout.hpp): per satellite, intervals in which its pitch is fixed to
// its minimum-drag attitude, kBlackoutPitchRad = 90 deg - the small face S2 into the flow, u = C_B0 zeta (Eq. 4;
// the minimum cross-section Eq. 63 holds a satellite at), which is what "no high drag" means for phasing. The
// prediction flies them: a hold that a blackout boundary cuts is split there (an extra sample, hold_start false:
// the hold's command continues, the satellite entering its blackout takes the fixed pitch, the one leaving it takes
// the command again) and the mean model is propagated exactly over each piece with the input the flown pair of
// angles gives. Split rather than weighted: the mean model stays exact for what the satellites fly (a weighted
// cross-section over the hold would get Delta a right at the hold's end but not Delta theta, which integrates
// Delta a), and a satellite changes attitude when its blackout starts, not on the hold grid. Holding the blocked
// satellite at 90 deg and the other at its Eq. 63 angle is the best constrained allocation at each instant: Eq. 63
// holds one satellite at 90 deg anyway, and when it would drive the blocked one, the other is already at its
// minimum, the input closest to nu_des that the free satellite can give. The controller compensates through the
// prediction: every later hold starts from the state the blackouts left.
#include <cstddef>
#include <optional>
#include <vector>

#include "command_gen/lqr/lqr_controller.hpp"

namespace dragfleet::command_gen::lqr {

/// The drag the plant really sees in a what-if run (same geometry, other C_D and densities).
struct TruthDrag {
  NominalDensities densities;  //!< true rho_C, rho_T
  double cd = 2.39;            //!< true C_D (Mazal cases I-II: 2.39)
};

/// [rad] The pitch of a satellite inside a blackout: its minimum-drag attitude (beta = 90 deg, face S2 forward).
inline constexpr double kBlackoutPitchRad = 1.57079632679489661923;

/// A blackout of one satellite: its pitch is kBlackoutPitchRad in [start_s, end_s) after the estimate's epoch.
struct PitchBlackout {
  double start_s = 0.0;
  double end_s = 0.0;
};

struct PitchScheduleOptions {
  double horizon_s = 86400.0;      //!< [s] length of the schedule (> 0)
  double step_s = 600.0;           //!< [s] hold time of each command (> 0); the last step is shortened to the horizon
  std::optional<TruthDrag> truth;  //!< none: the nominal model is the plant
  /// Each satellite's blackouts (any order, may overlap or reach beyond [0, horizon]; empty intervals ignored).
  std::vector<PitchBlackout> chaser_blackouts, target_blackouts;
};

/// True when t_s lies in one of `blackouts` (half-open [start, end)).
bool in_blackout(const std::vector<PitchBlackout>& blackouts, double t_s);

struct PitchScheduleSample {
  double t_s = 0.0;               //!< [s] since the epoch of the estimate
  double beta_chaser_rad = 0.0;   //!< [rad] beta_C flown from t_s to the next sample (kBlackoutPitchRad in a blackout)
  double beta_target_rad = 0.0;   //!< [rad] beta_T flown from t_s to the next sample
  MeanRelativeState state;        //!< predicted mean state at t_s
  double nu_desired_per_m = 0.0;  //!< [1/m] -K w (Eq. 26) of the hold's command
  double nu_applied_per_m = 0.0;  //!< [1/m] input the plant receives from t_s to the next sample (nominal or truth)
  Saturation saturation = Saturation::kNone;  //!< of the hold's command
  /// A new command (t = j step or the horizon); false: a blackout boundary inside the hold that began at the last
  /// sample with hold_start, whose command continues.
  bool hold_start = true;
  bool chaser_blackout = false;  //!< beta_C is fixed by a blackout from t_s to the next sample
  bool target_blackout = false;  //!< beta_T is fixed by a blackout from t_s to the next sample
};

struct PitchSchedule {
  /// t = 0, step, 2 step, ..., horizon (hold_start), and the blackout boundaries strictly inside a hold.
  std::vector<PitchScheduleSample> samples;
  /// Spectral radius of the unsaturated sampled-data closed loop (A_d - B_d K) of the nominal model at this
  /// step (< 1: the hold keeps the loop stable).
  double sampled_spectral_radius = 0.0;
};

inline constexpr std::size_t kMaxScheduleSamples = 10'000'000;  //!< cap on the samples of one schedule

/// Runs the closed loop forward. Throws InvalidArgument for a non-finite estimate, horizon or step <= 0, more
/// than kMaxScheduleSamples samples, or a step so long that the sampled closed loop is unstable (spectral
/// radius >= 1; the message says the largest stable step).
PitchSchedule plan_pitch_schedule(const LqrController& controller, const MeanRelativeState& estimate,
                                  const PitchScheduleOptions& options = {});

/// Earliest sample time from which ||w|| (normalised, lqr_units.hpp) stays <= radius until the end of the
/// schedule; empty if the last sample is outside.
std::optional<double> settling_time_s(const PitchSchedule& schedule, double radius_normalised);

/// First sample time with ||w|| <= radius; empty if never.
std::optional<double> first_entry_time_s(const PitchSchedule& schedule, double radius_normalised);

}  // namespace dragfleet::command_gen::lqr
