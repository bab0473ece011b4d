#pragma once
// The fleet's predicted phasing time as an interval (issue 21, "honest predictions"): P10, P50, P90 and a status,
// always finite when the pairs have authority. Pure: no I/O; deterministic per seed.
//
// Model. Every non-reference satellite i forms a pair with the reference; its relative angle theta obeys Planet's
// Eq. 6 (Foster et al., "Differential drag control scheme for large constellations of Planet satellites and on-orbit
// results", Eq. 6): theta_ddot = u_i a_i,k - u_ref r_k (+ drift), a_i,k and r_k the authorities of Eq. 5. The time a
// pair needs from (theta_i, theta_dot_i) to (target_i, 0) with the planner's law is approximated by the
// time-optimal two-phase manoeuvre of that law's two accelerations, the flip-flop of Appendix B (Eq. 8-11), in closed
// form (allocator::solve_flip_flop_closed_form) with each authority's mean over the manoeuvre - over the horizon
// first, then over the time found (the last value held beyond the horizon), as the switching-feedback law draws its
// own curve with the means over the stop. Closed form for speed: Algorithm 1's line search on the step-wise
// profiles costs 0.1 s per prediction of an 88-satellite fleet with 128 samples (flock3p: 80 s over a run), this
// 0.01 s:
//   - coupled planners (annealed windows, fractional duties): forward a_i, backward r (the planning authorities,
//     margin included);
//   - switching feedback (command_gen/switching_feedback.hpp): forward c max(0.05 a_i, a_i - d0 r), backward c d0 r
//     (d0 the reference's base duty, c the braking-curve factor) - the law's own switching curve, the same costs
//     the allocator charges for it (controller/phasing_controller.cpp, allocate_slots).
// The planner is slower than the flip-flop (the coupling through the reference, the curve's linear zone, the
// arrival margin), so each pair's law time is calibrated on the plan itself: kappa_i = T_plan,i / L_i(nominal) for a
// pair the plan brings in within its horizon (an additive offset T_plan,i - L_i instead when L_i is under one step).
// At the nominal state and authority the prediction therefore reproduces the plan's own arrival for every pair that
// arrives.
// Beyond the horizon. A pair the plan does not bring in within its horizon is not on the law at all: the closed
// loop re-plans it every cycle and the feedback anchor moves the reference for it, so it arrives well before its own
// law would (the family's day-30 P50 on the law with the reached pairs' kappa: 1.57 x the actual day in run 10,
// docs/HISTORY.md session 21). Its time is eta_bh x Planet's flip-flop of its full authority and the reference's
// (Appendix B, the oracle bound's costs; the last authority held), taken at flip_flop_authority_factor - the
// authority the closed loop measures once it has (authority_factor), the model's before - with eta_bh log-normal
// (beyond_horizon_factor_median 1.37, _sigma 0.18: the closed loop's remaining time over that flip-flop at day 30
// in the 13 training draws of the Monte Carlo that were beyond their horizon then; the held-out draws'
// figure is in docs/validation/phasing.md). It is above the whole campaign's 1.18 over its oracle bound: the first
// weeks of a campaign fly near the optimum, the settling at the end does not.
// Once the closed loop has measured the authority it gets (controller PhasingCyclePlan::authority_scale,
// estimator/authority_scale_filter.hpp: true over modelled, from the commands flown), planned_time_s is instead the
// arrival of the law's rollout on that authority - the same law, its curve and duties drawn from the planning
// authority, the fleet stepped on g = scale / (1 - margin) times it (command_gen PhasingProblem::
// flown_authority_scale) - and authority_factor = g: L_i is taken at g, so kappa_i = T_rollout,i / L_i(g), and the
// samples' factors are centred on g (their spread unchanged: the closed loop leaves its rollout by more than the
// scale's own sigma). A fleet whose true authority is short of its model is then predicted on the authority it
// flies, not on the one it plans with.
//
// Uncertainty. N samples (default 128; the generator seeded from the cycle's seed, Box-Muller normals, so the
// sequence is the same on every platform) of
//   - the authority: f_i = max(f_min, (1 + s_c z_c)(1 + s_i z_i)) for each satellite and the reference, z_c common
//     to the fleet (the density forecast: the state filter's authority_uncertainty, estimator/relative_state_filter)
//     and z_i each satellite's own (its BC estimate; default 0.1, the BC estimator's pooled prior sigma);
//   - the initial state: (theta_i, theta_dot_i) ~ N(estimate, P_i), P_i the pair filter's covariance when there is
//     one, else the fit's sigmas (estimator/relative_state_estimator), uncorrelated;
// each pair's time T_i = kappa_i L_i(sample) (eta_bh times its flip-flop beyond the horizon, eta_bh drawn once per
// sample) - for a pair whose turn is not settled (free_turn: the controller re-chooses it once its rate is known)
// L_i is that of the turn the sample reaches first - and the fleet's time
// max_i T_i per sample; the quantiles are the
// sample quantiles (linear interpolation between order statistics, Hyndman & Fan type 7). A time beyond
// cap_horizons x the horizon (or a law that cannot reach at all in that sample) is set to the cap and counted.
//
// Re-assignment (while the rates cannot settle the targets: some pair's turn is free and the slot vector is given).
// The plan's targets were then chosen on rates the next estimates will change - at day 0 a fleet's rates come from
// one state vector each, and with OD at 1 m/s they are wrong by degrees a day, so the day-0 plan sent pairs ten
// turns out and its prediction was the cap (docs/HISTORY.md) - and the controller will choose again. Each sample
// therefore draws the fleet's state and re-solves the exact assignment (allocator::solve_lexicographic_bottleneck)
// with Planet's flip-flop times (Appendix B; the satellite's and the reference's authority, the model's - the
// planning authority over 1 - margin - times the sample's factors) to every slot, at the nearest turn and one either
// side: the oracle bound's costs. The fleet's time is eta x that bottleneck, eta the closed loop's time over the
// flip-flop bound, log-normal (closed_loop_factor_median, _sigma: the Monte Carlo's phasing time over its oracle
// bound, median 1.18 over 39 runs, log sigma 0.21; docs/VALIDATION.md).
// The rates are drawn from a hierarchical empirical-Bayes posterior (Efron & Morris 1973; Morris 1983, "Parametric
// empirical Bayes inference", JASA 78): every satellite's absolute rate x_j (the reference's, estimate 0, among
// them) is its estimate with noise variance s_j^2 = p_vv,j / 2 (the pair's variance shared by its two satellites);
// the prior is N(mean, tau^2), tau^2 drawn per sample from its posterior given the sample variance S^2,
// (N - 1) S^2 / (tau^2 + mean s^2) ~ chi^2(N - 1) (a fleet of four cannot tell its spread from its noise, and one
// point estimate of tau would make the interval overconfident); each rate then from N(v_j - B_j (v_j - mean),
// s_j^2 (1 - B_j)), B_j = s_j^2 / (s_j^2 + tau^2), and the mean's own uncertainty (tau^2 + mean s^2) / N common to
// all. A fleet released with a spread far above its OD noise keeps its estimates; one whose spread is inside the
// noise is drawn near its common rate, as its truth is. Pair rate x_i - x_ref; angle N(theta, p_tt).
// Measured (30 draws of the smoke family with OD up to 1 km / 1 m/s): the day-0 P10-P90 contains the actual day in
// 27 of 29 phased runs, against 1 of 29 with the day-0 plan's targets held.
//
// Status: "unreachable" when some pair's law cannot reach its target at the nominal authority within the cap (the
// quantiles are then the cap: finite, flagged); "beyond_horizon" when the plan did not bring every pair in within its
// horizon or the P50 lies beyond it (see "Beyond the horizon"); "converged" otherwise.
// Limitations (stated, not modelled): a true authority above the planned one is assumed to speed a pair up like the
// flip-flop does (a replanning controller uses most of it, a switching curve only part); the authority's change with
// the solar cycle beyond the horizon is not modelled (held); commissioning still to come is not modelled; the
// modelled low-drag drift is not in the law (the calibration on the plan absorbs it for the pairs that arrive); the
// plan's arrival is into arrival_margin x the station-keeping box, so near the end the prediction runs a few days
// late against a fleet counted as phased within its tolerances (smoke: 3 days at day 30); the closed loop is slower
// than its own first plans (re-planning on noisy estimates), which only the authority spread covers (smoke's day-0
// P90 28.3 days against the actual day 30; flock2p's 380 against 373; docs/VALIDATION.md).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dragfleet::controller {

struct PredictionPair {
  std::string id;
  double theta_rad = 0.0;         //!< at the cycle epoch (the target is on the same unwrapped scale)
  double theta_dot_rad_s = 0.0;
  double target_theta_rad = 0.0;
  double p_tt = 0.0;  //!< covariance of (theta, theta_dot): [rad^2], [rad^2/s], [rad^2/s^2]; zeros = known exactly
  double p_tv = 0.0;
  double p_vv = 0.0;
  std::vector<double> authority_rad_s2;  //!< the satellite's planning authority per step (Eq. 5, margin included)
  /// The plan's own arrival from the cycle epoch [s] (or its rollout's on the measured authority: authority_factor);
  /// not finite when it does not bring the pair in within the horizon.
  double planned_time_s = 0.0;
  double authority_sigma = 0.1;  //!< s_i: the satellite's own relative 1-sigma authority error
  /// The target's whole turn is not settled (the controller re-chooses it on a better rate estimate,
  /// PhasingController keep_target_turn): each sample takes whichever of target - 2 pi, target, target + 2 pi its
  /// law reaches first.
  bool free_turn = false;
  /// The pair's angle and rate in the slots' frame (ahead of the reference, PredictionProblem::slots_rad): the
  /// states the re-assignment samples (the plan's targets may be in the feedback anchor's frame).
  double slot_frame_theta_rad = 0.0;
  double slot_frame_theta_dot_rad_s = 0.0;
};

struct PredictionProblem {
  double step_s = 86400.0;
  std::size_t horizon_steps = 0;
  std::vector<double> reference_authority_rad_s2;  //!< the reference's planning authority per step
  double reference_authority_sigma = 0.1;          //!< its own s_i
  std::vector<PredictionPair> pairs;
  /// The law: 0 = the flip-flop of the two authorities (coupled planners); in (0, 1) = switching feedback with this
  /// base duty d0 and curve_factor c.
  double reference_duty = 0.0;
  double curve_factor = 1.0;
  std::uint64_t seed = 0;
  /// The slot vector in the reference's frame (allocator::AllocationProblem::slots_rad). Not empty and some pair's
  /// turn not settled (free_turn): every sample re-solves the assignment (see "Re-assignment" above).
  std::vector<double> slots_rad;
  /// Re-assignment: the model's authority over the planning one (1 / (1 - authority margin)): the samples' costs
  /// are Planet's flip-flop at the model's authority, as the oracle bound's.
  double reassignment_authority_scale = 1.0;
  /// The authority the satellites are expected to get over the planning one (the closed loop's estimate, g): the
  /// law's nominal time is taken at it and the samples' factors are centred on it. With planned_time_s from the
  /// law's rollout on that authority, the calibration kappa = T_rollout / L(g) reproduces the rollout at the
  /// nominal state. 1 = the plan's own authority.
  double authority_factor = 1.0;
  /// A pair the plan does not bring in within its horizon: the authority over the planning one its flip-flop is
  /// taken at - the closed loop's measured one (authority_factor) when there is one, the model's
  /// (reassignment_authority_scale) otherwise.
  double flip_flop_authority_factor = 1.0;
};

struct PredictionOptions {
  int samples = 128;                    //!< N in [8, 100000]
  double common_authority_sigma = 0.3;  //!< s_c, relative 1-sigma of the fleet-wide authority error
  double min_factor = 0.2;              //!< f_min: the authority factor's floor, in (0, 1]
  double cap_horizons = 10.0;           //!< cap on any time, in horizons (>= 1)
  /// Re-assignment: the closed loop's time over the flip-flop bound, log-normal with this median and log sigma -
  /// the Monte Carlo's phasing time over its oracle bound (docs/VALIDATION.md, "Monte Carlo").
  double closed_loop_factor_median = 1.18;
  double closed_loop_factor_sigma = 0.2;
  /// A pair the plan does not bring in within its horizon: the closed loop's remaining time over the pair's
  /// flip-flop at the authority it is expected to get (PredictionProblem::flip_flop_authority_factor), log-normal
  /// with this median and log sigma - measured on the Monte Carlo's training draws (the header's "Beyond the
  /// horizon"; docs/validation/phasing.md).
  double beyond_horizon_factor_median = 1.37;
  double beyond_horizon_factor_sigma = 0.18;
  void validate() const;                //!< InvalidArgument naming the field
};

enum class PredictionStatus { kConverged, kBeyondHorizon, kUnreachable };
const char* to_string(PredictionStatus status);  //!< "converged" | "beyond_horizon" | "unreachable"

struct PhasingTimePrediction {
  PredictionStatus status = PredictionStatus::kConverged;
  std::string message;
  double p10_s = 0.0;  //!< fleet phasing time from the cycle epoch [s]; finite
  double p50_s = 0.0;
  double p90_s = 0.0;
  double nominal_s = 0.0;           //!< the calibrated law at the nominal state and authority (max over the pairs)
  double cap_s = 0.0;               //!< the cap applied
  int samples = 0;
  int capped_samples = 0;           //!< samples in which some pair hit the cap
  std::size_t pairs_beyond_horizon = 0;  //!< pairs the plan did not bring in within its horizon
  std::size_t pairs_unreachable = 0;     //!< pairs whose law cannot reach at the nominal authority within the cap
  bool reassigned = false;               //!< the samples re-solved the assignment (unsettled turns)
  double rate_prior_sigma_rad_s = 0.0;   //!< re-assignment: the fleet's rate spread tau (empirical Bayes)
  double authority_factor = 1.0;         //!< PredictionProblem::authority_factor: the authority predicted with
};

/// The prediction (see above). InvalidArgument for a bad problem (no pairs, empty or negative authorities,
/// non-finite states or covariances, a law parameter out of range) or options.
PhasingTimePrediction predict_phasing_time(const PredictionProblem& problem, const PredictionOptions& options = {});

/// Sample quantile of type 7 (linear between order statistics) of `sorted` (ascending, not empty), q in [0, 1].
double sample_quantile(const std::vector<double>& sorted, double q);

}  // namespace dragfleet::controller
