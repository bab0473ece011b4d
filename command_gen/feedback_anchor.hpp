#pragma once
// The fleet's anchor for the switching-curve feedback: no satellite is special, every one - the reference too -
// steers itself against a virtual point that flies the base duty d0.
//
// Why (our design; docs/validation/phasing.md, "The anchor"): with the reference flying d0 itself
// (command_gen/switching_feedback.hpp) the reference never moves relative to the slot pattern, so the pair that
// must travel furthest from it sets the fleet's time. A fleet deployed on one side of its reference (smoke: three
// satellites to be sent 5, 10 and 15 deg ahead) then needs the whole 15 deg at the law's asymmetric authorities
// (1 - d0) a and d0 r, about twice the flip-flop time. The slot pattern's position along the orbit is free: if
// the reference moves too, every satellite's travel is measured from a point the pattern may be centred on.
//
// The anchor frame. A virtual satellite with the reference's authority r_k flies the constant duty d0; relative
// to it (Eq. 6 twice, the reference's term cancels)
//   satellite i:  theta_ddot = a_i,k u_i - d0 r_k + d_i,k
//   reference:    theta_ddot = r_k u_ref - d0 r_k
// so the reference is one more pair of the decoupled law (authority r_k, no drift) and each pair has both signs
// of relative acceleration as before. The anchor is held as the reference's own state in that frame, its position
// relative to its target (the slot pattern's origin) and its rate: FeedbackAnchor. Satellite i's state in the
// frame is then (theta_i - target_i + e_ref, theta_dot_i + v_ref) against target 0, or equivalently
// (theta_i + e_ref, theta_dot_i + v_ref) against target_i. The reference's physical state relative to itself is
// 0 whatever it flies, so the pairs' physical relative states (what the estimator measures and Eq. 6 propagates)
// are unchanged: only the commands differ, and the anchor is the controller's own memory, propagated from plan
// to plan with the model (the reference's row of each plan moves it).
//
// The choice at the start of a campaign (choose_feedback_anchor): the anchor state that minimises the largest
// two-satellite optimum (Foster et al. Appendix B, closed form with the law's constant accelerations) over the
// reference and every satellite in the frame - the bottleneck of the campaign, a 2-D min-max over (e_ref, v_ref)
// solved on a grid and refined by coordinate search.
#include <vector>

#include "command_gen/coupled_dynamics.hpp"
#include "command_gen/switching_feedback.hpp"

namespace dragfleet::command_gen {

/// The reference's state in the anchor frame: its position relative to its target [rad] and its rate [rad/s].
struct FeedbackAnchor {
  double reference_error_rad = 0.0;
  double reference_rate_rad_s = 0.0;
};

/// The anchor that minimises max over the pairs (and the reference) of the law's two-satellite optimum, each pair
/// with its constant forward / backward accelerations (pair_authority, times the curve factor if the caller
/// wants the law's room): `pairs[i]` for satellite i at initial[i] with target targets[i], `reference` for the
/// reference. Returns {0, 0} for an empty fleet; a pair with no authority in one direction is skipped.
FeedbackAnchor choose_feedback_anchor(const std::vector<PairState>& initial, const std::vector<double>& targets_rad,
                                      const std::vector<PairAuthority>& pairs, const PairAuthority& reference);

/// The min-max choose_feedback_anchor minimises, at one anchor: the largest of the reference's optimum (its target the
/// frame's origin) and every usable pair's anchored optimum to its target.
double anchor_bottleneck_s(const std::vector<PairState>& initial, const std::vector<double>& targets_rad,
                           const std::vector<PairAuthority>& pairs, const PairAuthority& reference,
                           const FeedbackAnchor& anchor);

/// choose_feedback_anchor with every target's whole turn free, the reference's among them: the min-max over the anchor
/// of the reference's and every pair's optimum, each term at the turn it reaches first (within kTurnsEitherSide of
/// its error in turns). Since a whole turn of the anchor's error is a whole turn of every target, the error is
/// searched over [-pi, pi] and the rate as choose_feedback_anchor's. `targets_rad`: in, each slot's point on the
/// unwrapped scale; out, at the turn reached first in the returned frame (a pair with no authority in one direction
/// keeps its target).
FeedbackAnchor choose_feedback_anchor_and_turns(const std::vector<PairState>& initial, std::vector<double>& targets_rad,
                                                const std::vector<PairAuthority>& pairs, const PairAuthority& reference);

/// The target's whole turn a pair reaches first in an anchor's frame: target + 2 pi k, k within kTurnsEitherSide of
/// the pair's error there in turns (the law's stopping distance from a few deg/day is a few turns).
inline constexpr int kTurnsEitherSide = 3;
double turn_reached_first(const PairState& x, double target_rad, const FeedbackAnchor& anchor,
                          const PairAuthority& authority);

/// The two-satellite time optimum [s] from (e, v) to (0, 0) with accelerations in [-backward, +forward] (the
/// flip-flop closed form); +inf when an acceleration is not positive.
double pair_time_optimum_s(double error_rad, double rate_rad_s, const PairAuthority& authority);

/// pair_time_optimum_s of a pair at `x` with target `target_rad`, in the frame of `anchor` (its state shifted by the
/// reference's there).
double anchored_time_optimum_s(const PairState& x, double target_rad, const FeedbackAnchor& anchor,
                               const PairAuthority& authority);

/// The law of switching_feedback.hpp run in the anchor frame over the dynamics' horizon: every satellite and the
/// reference steered to their targets (options.reference_duty is d0, the anchor's duty). Returns the schedule
/// with the reference's row from its own law; `anchor_track` (if given) receives the reference's state in the
/// frame at every step boundary (steps + 1 entries, the anchor's memory for the next plan). options.keep_order_gap_rad
/// must be 0 (the keep-order guard is not defined with the anchor). `flown` (optional): the fleet is stepped through
/// these dynamics' frame while the law plans with `dynamics` (feedback_schedule's `flown`). `forward_curve_scale`
/// (optional, one per satellite): feedback_schedule's, the reference's own curve unscaled.
CommandSchedule anchored_feedback_schedule(const CoupledDynamics& dynamics, const std::vector<PairState>& initial,
                                           const std::vector<double>& targets_rad, const FeedbackAnchor& anchor,
                                           const SwitchingFeedbackOptions& options,
                                           std::vector<PairState>* anchor_track = nullptr,
                                           const CoupledDynamics* flown = nullptr,
                                           const std::vector<double>* forward_curve_scale = nullptr);

}  // namespace dragfleet::command_gen
