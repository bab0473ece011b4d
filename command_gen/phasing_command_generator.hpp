#pragma once
// Coupled high-drag command generation for a fleet (Foster et al., Planet, "Command Generator", Algorithm 3).
//
// Model: the n-1 satellite-reference pairs of Eq. 6 with shared reference commands (command_gen/coupled_dynamics.hpp;
// sign convention there: theta ahead of the reference, a satellite's high drag pushes its pair ahead, the
// reference's high drag pulls every pair back). Commands are binary per step during phasing (Eq. 6c) and at the
// partial duty of station keeping afterwards.
//
// Cost and time minimisation (our design; Algorithm 3 prints only sum_i (theta_i,f - theta_i,desired)^2):
//  - every pair must reach its slot with zero relative rate, so the final-state cost at the phasing step N* is
//      J = sum_i (e_theta,i / (m * box_theta))^2 + (e_rate,i / (m * box_rate))^2 + lambda * (number of high-drag
//      steps),
//    with e the final errors of pair i, box the station-keeping control box, m = arrival_margin (aim inside the
//    box) and a small lambda (decay_weight) that prefers fewer high-drag steps among equivalent schedules;
//    the plan is accepted at N* when every pair is inside m * box;
//  - the time is minimised by the outer search on N*. Two bounds are reported: the flip-flop bound
//    max_i T_i (each pair's two-satellite optimum, the allocator's largest phasing time), and the COUPLED bound
//    (command_gen/coupled_reachability.hpp): the reference's commands reach every pair only through one 2-D
//    vector W, so reaching all slots at N is possible iff one W serves every pair; the smallest such N (commands
//    relaxed to [0, 1]) bounds every schedule from below and is >= the flip-flop bound. N* starts at the coupled
//    bound and grows by max(1, growth_per_attempt * N*) steps per attempt until the cost is met;
//  - initial schedule per attempt: kCoupledWindows (default) realises the most interior common W with one window
//    per satellite and one for the reference, tuned to whole steps (fit_row); the published alternatives are
//    kFlipFlop (superposed flip-flop solutions: the reference high-drags where the weighted vote of the pairs -
//    slowest pairs weigh most - asks for it, each satellite high-drags in its own flip-flop phase and mirrors the
//    reference where its pair did not ask for the push) and kPreviousPlan (the last run's commands, shifted by the
//    caller to the new epoch; replaced by the coupled windows when those cost less at the same N*); later attempts
//    of those two warm-start from the previous attempt;
//  - simulated annealing (command_gen/command_annealer.hpp, Algorithm 3 with Eq. 7 and incremental evaluation of
//    the final states) then polishes the binary matrix until every pair is inside m * box;
//  - station keeping (command_gen/station_keeping.hpp) runs from N* to the end of the horizon at the partial duty;
//  - fractional_duty (option): the coupled bound's W realised exactly with fractional edge steps, no annealing.
// Reported per satellite: high-drag windows (s from the plan epoch), predicted theta(t), theta_dot(t) at every
// step, the phasing time (first step from which the pair stays inside its box to the horizon), the decay cost
// (high-drag time; altitude lost when da/dt in low and high drag are given).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "astro/core/errors.hpp"  // InvalidArgument, thrown for broken contracts
#include "command_gen/command_annealer.hpp"
#include "command_gen/coupled_dynamics.hpp"
#include "command_gen/feedback_anchor.hpp"
#include "command_gen/high_drag_windows.hpp"
#include "command_gen/station_keeping.hpp"
#include "command_gen/switching_feedback.hpp"

namespace dragfleet::command_gen {

/// A non-reference satellite: relative state, target (slot + 2 pi offset from the allocator, continuous with
/// theta_rad), high-drag authority per step (a single value = constant), decay rates for the altitude report.
struct PhasingSatellite {
  std::string id;
  double theta_rad = 0.0;
  double theta_dot_rad_s = 0.0;
  double target_theta_rad = 0.0;
  std::vector<double> theta_ddot_rad_s2;
  DecayRates decay;
  /// Relative acceleration of the pair with both satellites in low drag [rad/s^2] per step (the last value held;
  /// empty = none, Planet's Eq. 6): the low-drag BC difference (command_gen/coupled_dynamics.hpp, "Free drift").
  std::vector<double> drift_theta_ddot_rad_s2;
};

struct PhasingReference {
  std::string id;
  std::vector<double> theta_ddot_rad_s2;
  DecayRates decay;
};

struct PhasingProblem {
  std::vector<PhasingSatellite> satellites;
  PhasingReference reference;
  /// switching_feedback only: steer the reference too, against the fleet's anchor (command_gen/feedback_anchor.hpp);
  /// absent: the reference flies the base duty.
  std::optional<FeedbackAnchor> anchor;
  /// switching_feedback only, > 0: also roll the law out on this many times the rows' authority (what the
  /// satellites are expected to get: the closed loop's estimate over the planning authority) - the plan itself
  /// stays on the rows; each satellite's arrival in that rollout is SatellitePlan::closed_loop_time_s.
  double flown_authority_scale = 0.0;
  /// switching_feedback only: per satellite (empty = all 1), the factor in (0, 1] on the forward acceleration its
  /// braking curve assumes (the satellite's high drag brakes it).
  std::vector<double> forward_curve_scale;
};

enum class InitialSchedule {
  kCoupledWindows,  //!< one window per satellite realising a common reference contribution (default)
  kFlipFlop,        //!< Planet: superposed flip-flop solutions
  kPreviousPlan,    //!< Planet: the last run's commands (shifted by the caller); kCoupledWindows if that is better
};

struct CommandGenOptions {
  double step_s = 86400.0;           //!< Planet: 1 day is enough at 500 km
  std::size_t horizon_steps = 200;   //!< plan length: phasing then station keeping
  Discretisation discretisation = Discretisation::kZeroOrderHold;
  AnnealingSettings annealing;       //!< Algorithm 3, Eq. 7, per attempt (command_gen/command_annealer.hpp)
  double arrival_margin = 0.7;       //!< aim at this fraction of the control box at N*
  // Outer search on the phasing step N*.
  std::size_t max_attempts = 16;
  double growth_per_attempt = 0.01;  //!< N* grows by max(1, growth * N_lb) steps per attempt
  StationKeepingOptions station_keeping;
  InitialSchedule initial = InitialSchedule::kCoupledWindows;
  CommandSchedule previous;          //!< kPreviousPlan: duty >= 0.5 counts as high drag; padded/truncated
  /// Each pair must be inside its box already at its own arrival step N_i = ceil(T_ff,i / dt + 0.1 N*) <= N* (its
  /// flip-flop time with a slack), and still at N* (it holds, flying about where the reference flies): a pair off
  /// the critical path cannot drift past its slot and plan to come back by N*. The annealing starts from the
  /// coupled windows with each such pair's row refitted to its N_i (coupled_reachability.hpp,
  /// refit_for_arrival_steps).
  /// Open loop the annealer often ends best effort with it (the per-pair boxes are harder to meet); in closed loop it
  /// is what made flock2p phase without mismatch (day 333 vs never) and brought the 40 %-shortfall run from a 90-115
  /// deg to a 16 deg final slot error in 420 days; with the N_i above, 9 of 10 flock2p seeds phase (median 1.54 x
  /// the oracle; docs/validation/phasing.md, Planet's method in the closed loop). With fractional_duty: every pair arrives
  /// at the earliest step the reference's row of the exact plan allows and then mirrors the reference
  /// (command_gen/coupled_reachability.hpp, advance_arrivals), instead of spending its slack drifting first.
  /// Off by default.
  bool per_pair_arrival = false;
  /// Fractional commands: the duty of a step may be any value in [0, 1] (the satellite flies high drag for that
  /// fraction of every orbit of the step, as the partial mode of station keeping does), so the common contribution
  /// W of the coupled bound is realised EXACTLY by one block per satellite with fractional ends
  /// (coupled_duty_schedule): N* is the coupled lower bound itself, every pair is inside arrival_margin * box there
  /// and no annealing is needed (the annealing settings are then unused). Station keeping uses
  /// the same realisation when station_keeping.fractional_duty is set. Binary whole-step commands cannot meet a box
  /// narrower than one step of authority (sin-105: 0.2 deg/day per day of high drag against a 0.05 deg/day box).
  bool fractional_duty = false;
  /// fractional_duty: N* = max(coupled bound, this), and N* = 0 (station keeping from now on) as soon as the partial
  /// mode alone can bring every pair to its slot within one station-keeping segment. Near the end a time-optimal
  /// plan fires near-full authority over
  /// the last steps, and the model's error over one such step (sin-105: 10 % of 0.27 deg/day) is larger than the
  /// box, so the daily replan never settles; a floor on the arrival horizon makes the final approach a receding-horizon
  /// correction with small duties (measured: sin-105 stuck at "2 days to go" for 40 days without it).
  std::size_t fractional_min_arrival_steps = 10;
  /// fractional_duty: when the coupled bound lies beyond the horizon, it is searched up to this factor x horizon
  /// (authorities held at their last value) and the plan is the time-optimal one cut at the horizon (status
  /// kHorizonTooShort, phasing_steps = the bound, beyond the horizon). 1 = clamp N* to the horizon (best effort).
  double fractional_horizon_factor = 4.0;
  /// fractional_duty: keep the reference in low drag when every pair can reach its target with its own authority
  /// (drift, then brake; N* = max(coupled bound, the longest such manoeuvre)). The controller sets it while part of
  /// the fleet is not under control yet: the reference's high drag slows every satellite relative to it, and one
  /// that cannot answer yet pays it later (flock3p: 30 days of reference high drag during commissioning cost the
  /// slowest satellites 0.5 deg/day, some 40 days of their own high drag).
  bool hold_reference = false;
  /// Decoupled switching-curve feedback instead of the coupled plan (command_gen/switching_feedback.hpp): the
  /// reference flies feedback.reference_duty throughout and every pair follows its own time-optimal feedback law
  /// with a conservative braking curve, so that a brake weaker than modelled is taken back by the other sign
  /// instead of a full turn. N* is the last pair's predicted arrival; no annealing, no coupled bound, and
  /// per_pair_arrival, fractional_duty, hold_reference and the station-keeping options other than the
  /// box are unused (the law keeps station too). Off by default.
  bool switching_feedback = false;
  SwitchingFeedbackOptions feedback;
};

enum class PlanStatus {
  kConverged,        //!< every pair inside arrival_margin * box at N*, then station keeping
  kNotConverged,     //!< no attempt reached every slot; the best schedule of the last attempt is returned
  kHorizonTooShort,  //!< the lower bound exceeds the horizon; best effort over the whole horizon (fractional duties:
                     //!< the time-optimal plan of a longer window, cut at the horizon)
  kUnreachable,      //!< some pair cannot reach its target at all (vanishing authority)
};

struct SatellitePlan {
  std::string id;
  std::vector<HighDragWindow> windows;
  std::vector<double> theta_rad;        //!< predicted at t_k = k step_s, k = 0..horizon (reference: zeros)
  std::vector<double> theta_dot_rad_s;
  double target_theta_rad = 0.0;
  double flip_flop_time_s = 0.0;        //!< this pair's two-satellite optimum (lower bound of its phasing)
  double phasing_time_s = 0.0;          //!< first t_k from which the pair stays inside its box to the horizon
  bool reached = false;
  DecayCost decay;
  /// PhasingProblem::flown_authority_scale > 0: the pair's arrival in the law's rollout on that authority (+inf
  /// when it does not arrive within the horizon); NaN when no rollout was asked for.
  double closed_loop_time_s = std::numeric_limits<double>::quiet_NaN();
};

struct PhasingPlan {
  PlanStatus status = PlanStatus::kNotConverged;
  SatellitePlan reference;
  std::vector<SatellitePlan> satellites;
  double fleet_phasing_time_s = 0.0;    //!< max over the satellites of phasing_time_s
  double lower_bound_s = 0.0;           //!< flip-flop bound: max over the pairs of the two-satellite optimum
  double coupled_lower_bound_s = 0.0;   //!< coupled bound (command_gen/coupled_reachability.hpp), >= lower_bound_s
  std::size_t phasing_steps = 0;        //!< N*
  std::size_t attempts = 0;
  double final_cost = 0.0;              //!< J at N* of the returned schedule
  std::uint64_t seed = 0;               //!< seed of the annealing's generator (drawn from the caller's)
  std::uint64_t iterations = 0;         //!< annealing iterations over all attempts
  CommandSchedule commands;             //!< duty per step, horizon_steps per row
  /// With PhasingProblem::anchor: the reference's state in the anchor frame at every step boundary (horizon + 1),
  /// the anchor the next plan continues from; empty otherwise.
  std::vector<PairState> anchor_track;
};

/// Validates problem and options (InvalidArgument naming the field).
void validate(const PhasingProblem& problem, const CommandGenOptions& options);

/// The plan (see above). The generator is drawn once for the seed of the annealing.
PhasingPlan generate_phasing_plan(const PhasingProblem& problem, const CommandGenOptions& options,
                                  std::mt19937_64& rng);

}  // namespace dragfleet::command_gen
