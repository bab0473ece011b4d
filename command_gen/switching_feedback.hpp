#pragma once
// Decoupled switching-curve feedback for differential-drag phasing: every pair steers itself against a reference
// that flies a constant base duty.
//
// Why (our design, measured on flock3p; docs/HISTORY.md): with the reference in low drag, a pair can only be
// pushed AHEAD (its own high drag); relative to such a reference the time-optimal manoeuvre of a slow pair is
// drift-then-brake, which sits on the edge of feasibility - a brake that turns out a few percent weaker than
// planned leaves the pair past its slot with nothing to bring it back but a full turn (84 days of drift for
// flock3p's slowest Dove). Planet's coupled scheme brings it back with the reference's high drag, which moves every
// other pair too. Here the reference flies a constant duty d0 instead, so every pair has both signs on its own:
//   forward  f_k = a_i,k - d0 r_k + d_i,k   (satellite in high drag)
//   backward b_k = d0 r_k - d_i,k           (satellite in low drag)
// (Eq. 6 with u_ref = d0; a_i, r the authorities, d_i the low-drag drift). The pairs decouple and each follows the
// time-optimal feedback of a double integrator with asymmetric bounds (Pontryagin bang-bang; the switching curve
// theta_dot^2 = 2 f e for e = theta - target > 0, 2 b |e| for e < 0), with three changes for a closed loop that
// does not know its authority exactly:
//   - the curve is drawn with curve_factor x the acceleration (default 0.8): the pair starts braking early and
//     slides along the curve at a duty below one; a stronger true brake only makes it slide, a weaker one (down to
//     curve_factor) still stops it on the slot, and anything worse is taken back by the other sign;
//   - near the slot the curve becomes the line theta_dot = -e / tau (approach_time_constant_s): a critically
//     damped approach and station keeping by the same law;
//   - the rate is servoed to the curve with the time constant rate_time_constant_s plus the curve's own
//     acceleration (feed-forward), then clipped to [-b, f] and turned into a duty in [0, 1].
// The price: the fleet flies the base duty for the whole campaign (about 1 + 2 d0 times the low-drag decay for a
// Dove with BC_L / BC_H = 3) and the forward authority is (1 - d0) of a satellite's.
#include <cstddef>
#include <string>
#include <vector>

#include "command_gen/coupled_dynamics.hpp"

namespace dragfleet::command_gen {

struct SwitchingFeedbackOptions {
  double reference_duty = 0.15;                  //!< d0: the reference's constant duty (0, 1)
  double curve_factor = 0.8;                     //!< fraction of the acceleration the switching curve assumes (0, 1]
  double rate_time_constant_s = 2.0 * 86400.0;   //!< rate error -> acceleration [s]
  double approach_time_constant_s = 10.0 * 86400.0;  //!< linear zone near the slot [s] (approach_distance_rad 0)
  /// > 0: the linear zone is where the braking curve would be slower than it reaches the slot from this distance
  /// [rad]: tau = sqrt(approach_distance / (2 brake)) per pair and step (at least rate_time_constant_s), so a pair
  /// brakes time-optimally down to about the box and settles exponentially inside it, whatever its authority - a
  /// fixed tau makes a strong pair crawl the last degrees (smoke, 0.5 deg box: tau 10 days met the curve at 4 deg,
  /// 21 days of exponential tail). The controller sets it to the slot tolerance.
  double approach_distance_rad = 0.0;
  /// > 0: no satellite overtakes its neighbour in the targets' order (the reference at 0 among them; close
  /// approaches, issue 24): where a neighbour closes on it faster than both could stop giving way before this gap
  /// [rad], the upper one flies high drag and the lower one low drag. 0: off (the pairs fully decoupled).
  double keep_order_gap_rad = 0.0;
};

/// Validates the options (InvalidArgument naming the field).
void validate(const SwitchingFeedbackOptions& options);
/// Validates a forward_curve_scale (feedback_schedule): `pairs` factors, each in (0, 1]; InvalidArgument prefixed
/// with `what` otherwise.
void validate_forward_curve_scale(const std::vector<double>& scale, std::size_t pairs, const std::string& what);

/// The pair's forward and backward accelerations (>= 0) [rad/s^2] at one step, from the satellite's and the
/// reference's authorities and the drift; the backward one is floored at 5 % of the forward one (a pair that
/// drifts ahead faster than the reference's base duty pulls it back cannot brake a forward motion: the curve then
/// assumes a slow brake rather than none).
struct PairAuthority {
  double forward_rad_s2 = 0.0;
  double backward_rad_s2 = 0.0;
};
PairAuthority pair_authority(double satellite_authority_rad_s2, double reference_authority_rad_s2, double drift_rad_s2,
                             const SwitchingFeedbackOptions& options);

/// The law's duty in [0, 1] for one step of step_s from state x with target target_rad. `curve`: the pair's
/// accelerations the braking curve assumes (times curve_factor) - over a long brake, their means over the time the
/// stop takes, since the authority moves with the solar cycle (flock3p: a 300-day brake from 2017 into 2018); the
/// step's own accelerations bound the command.
double feedback_duty(const PairState& x, double target_rad, double satellite_authority_rad_s2,
                     double reference_authority_rad_s2, double drift_rad_s2, const PairAuthority& curve,
                     double step_s, const SwitchingFeedbackOptions& options);
/// ... with the curve drawn from the step's own accelerations.
double feedback_duty(const PairState& x, double target_rad, double satellite_authority_rad_s2,
                     double reference_authority_rad_s2, double drift_rad_s2, double step_s,
                     const SwitchingFeedbackOptions& options);

/// The law run over every step of the dynamics (the reference at reference_duty throughout, each pair stepped
/// through the dynamics' own map of Eq. 6 with the duty of its state at the step's start). The curve at step k
/// assumes each acceleration's mean over the next T steps, T the time a stop at the step's own acceleration would
/// take (once refined with that mean; the last value held past the horizon).
/// `flown` (optional, the same shape): the law still draws its curve and duties from `dynamics`, but each pair is
/// stepped through `flown` - the closed loop flown on an authority other than the one it plans with.
/// `forward_curve_scale` (optional, one factor in (0, 1] per pair): the forward acceleration pair i's braking curve
/// assumes (a pair ahead of its target, braked by its own high drag) is that factor times the mean above; the
/// step's own accelerations still bound the command. InvalidArgument for another count.
CommandSchedule feedback_schedule(const CoupledDynamics& dynamics, const std::vector<PairState>& initial,
                                  const std::vector<double>& targets_rad, const SwitchingFeedbackOptions& options,
                                  const CoupledDynamics* flown = nullptr,
                                  const std::vector<double>* forward_curve_scale = nullptr);

}  // namespace dragfleet::command_gen
