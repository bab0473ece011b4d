#pragma once
// Exact reachability of the coupled final-state problem of Eq. 6 (Foster et al., Planet), and the coupled lower
// bound on the phasing time that follows from it.
//
// Structure (our derivation from the linearity of Eq. 6): at the phasing step N the state of pair i is
//   x_i(N) = free_i(N) + S_i - W,
//   S_i = sum_k a_i,k u_i,k g_k,   W = sum_k r_k u_ref,k g_k,   g_k = (position_gain(k, N), dt),
// so the reference's commands enter every pair only through ONE two-dimensional vector W. Reaching every slot
// with zero rate at N is possible iff some W in the reference's reachable set Z_ref makes every
// c_i + W = (target_i - free_theta_i + W_theta, -theta_dot0_i + W_rate) reachable by the satellite alone
// (c_i + W in Z_i). With commands relaxed to [0, 1], Z is a 2-D zonotope whose slice at rate v is the interval
// [L(v), U(v)]: U fills the earliest steps (highest position gain per unit rate), L the latest ones, both
// increasing in v, L convex, U concave. For fixed W_rate the feasible W_theta is an intersection of intervals,
// and the gap max_i lo_i - min_i hi_i is convex in W_rate: a golden-section search decides feasibility exactly.
//
// Consequences used by the command generator:
//  - coupled lower bound: the smallest N at which the relaxed problem is feasible; no binary schedule (and no
//    schedule at all with these dynamics) is faster. It is >= the flip-flop bound max_i T_i, which lets each pair
//    pick its own W;
//  - a feasible W is realised by ONE high-drag window per satellite and one for the reference (a contiguous
//    block with the right rate sum and position sum exists in the relaxed set), which is the initial schedule
//    that simulated annealing then polishes to binary commands.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "command_gen/coupled_dynamics.hpp"

namespace dragfleet::command_gen {

/// The reference's common contribution W at step N, and how well it fits.
struct CommonContribution {
  bool feasible = false;
  double w_theta_rad = 0.0;
  double w_rate_rad_s = 0.0;
  double gap_rad = 0.0;  //!< max_i lo_i - min_i hi_i at the chosen W_rate (<= 0 when feasible)
};

/// Feasibility of reaching every target within (tol_theta_rad, tol_rate_rad_s) at step n_steps with relaxed
/// commands. bias < 0: the most interior W (the W_rate of the smallest gap, the middle of the W_theta interval);
/// bias in [0, 1]: the point at that fraction of the feasible W_rate interval and then of the W_theta interval
/// (0 = the smallest reference contribution, i.e. the least high drag).
CommonContribution find_common_contribution(const CoupledDynamics& dynamics, std::size_t n_steps,
                                            const std::vector<PairState>& initial,
                                            const std::vector<double>& targets_rad, double tol_theta_rad,
                                            double tol_rate_rad_s, double bias = -1.0);

/// Smallest N in [n_min, n_max] at which the exact (zero-tolerance) relaxed problem is feasible; n_max + 1 if
/// none. Feasibility is monotone in N (a schedule that ends at rest can wait), so this is a binary search.
std::size_t coupled_lower_bound_steps(const CoupledDynamics& dynamics, const std::vector<PairState>& initial,
                                      const std::vector<double>& targets_rad, std::size_t n_min, std::size_t n_max);

/// One contiguous window of whole steps in [0, n_steps) whose contribution sum_k a_k u_k g_k is closest to
/// (x_rad, v_rad_s) in the normalised error (dx / tol_theta)^2 + (dv / tol_rate)^2. authority[k] >= 0.
std::vector<std::uint8_t> single_window(const CoupledDynamics& dynamics, const std::vector<double>& authority,
                                        std::size_t n_steps, double x_rad, double v_rad_s, double tol_theta_rad,
                                        double tol_rate_rad_s);

/// Binary row whose contribution is closest to (x_rad, v_rad_s): the best single window, then greedy
/// best-improvement over three moves - add one step, remove one step, move one high-drag step to a free step
/// (for constant authority a pure position change of a dt^2 (from - to), which tunes the position to a dt^2 / 2
/// at unchanged rate). Each pass is O(n_steps log n_steps); at most max_passes passes.
std::vector<std::uint8_t> fit_row(const CoupledDynamics& dynamics, const std::vector<double>& authority,
                                  std::size_t n_steps, double x_rad, double v_rad_s, double tol_theta_rad,
                                  double tol_rate_rad_s, int max_passes = 64);

/// Initial binary schedule for the final state at n_steps: one window per satellite and one for the reference,
/// realising a common contribution W chosen with tolerances shrunk by the rounding to whole steps (half a step
/// of the largest authority in rate, half the box in angle), each row then tuned by fit_row. Rows: 0 = reference,
/// 1 + i = satellite i.
std::vector<std::vector<std::uint8_t>> coupled_window_schedule(const CoupledDynamics& dynamics, std::size_t n_steps,
                                                               const std::vector<PairState>& initial,
                                                               const std::vector<double>& targets_rad,
                                                               double tol_theta_rad, double tol_rate_rad_s,
                                                               double bias = -1.0);

/// Per-pair arrival for a binary schedule u (rows as coupled_window_schedule returns them at n_star): satellite i's
/// row is refitted to put its pair on its target at its own arrival step arrival_steps[i] < n_star against the
/// reference's row u[0] (fit_row over [0, arrival_steps[i])), then to hold it there to n_star (fit_row over the
/// rest: what the reference's later window and the drift take away by n_star). The refit is kept when it lowers the
/// pair's share of the annealer's cost (command_gen/command_annealer.hpp: the normalised squared errors at its
/// arrival step and at n_star). Returns the number of rows replaced; the reference's row is not changed.
/// Why: coupled_window_schedule aims every pair at n_star alone, so with per-pair arrival the annealing began each
/// day with the early pairs outside their boxes at their own steps. In closed loop (annealed windows, 300000
/// iterations) the refit brings flock2p seeds 2016 / 2017 in at day 335 / 329 instead of 346 / 335 and smoke at
/// day 25 instead of 28 (docs/HISTORY.md, Planet's method).
std::size_t refit_for_arrival_steps(const CoupledDynamics& dynamics, std::size_t n_star,
                                    const std::vector<PairState>& initial, const std::vector<double>& targets_rad,
                                    double tol_theta_rad, double tol_rate_rad_s,
                                    const std::vector<std::size_t>& arrival_steps,
                                    std::vector<std::vector<std::uint8_t>>& u);

/// Duty fractions in [0, 1] of ONE contiguous block with fractional ends, [sigma, tau] in step units (step k is
/// covered by the fraction of [k, k + 1] inside the block; under Eq. 6 a duty d on step k contributes d a_k g_k),
/// whose contribution sum_k a_k d_k g_k is (x_rad, v_rad_s) exactly whenever (x, v) is in the row's relaxed
/// reachable set: for a fixed rate sum v the block's position sum falls continuously and monotonically from U(v)
/// (block at the start) to L(v) (block at the end), so a bisection on sigma finds it. Outside the set: v is clamped
/// to [0, max rate] and the block goes to the nearer end. authority[k] >= 0.
std::vector<double> duty_window(const CoupledDynamics& dynamics, const std::vector<double>& authority,
                                std::size_t n_steps, double x_rad, double v_rad_s);

/// Duty schedule for the final state at n_steps with fractional commands: the common contribution W of
/// find_common_contribution (tol_theta_rad as given, a zero rate tolerance since the rows' rate sums are exact;
/// bias as there; the least-gap W when nothing is feasible) realised
/// EXACTLY - no rounding to whole steps, hence no annealing: the reference by one duty_window; a satellite that needs
/// at least the reference's row flies that row (mirror) plus one block in the spare duty, the others one duty_window.
/// Rows: 0 = reference, 1 + i = satellite i. With W feasible every pair is at its target within the tolerances at
/// n_steps (to rounding).
std::vector<std::vector<double>> coupled_duty_schedule(const CoupledDynamics& dynamics, std::size_t n_steps,
                                                       const std::vector<PairState>& initial,
                                                       const std::vector<double>& targets_rad, double tol_theta_rad,
                                                       double tol_rate_rad_s, double bias = -1.0);

/// Per-pair arrival for a fractional schedule u (rows as coupled_duty_schedule returns them at n_star): each
/// satellite's row is replaced by the one that puts its pair on its target at the EARLIEST step n_i <= n_star the
/// reference's row u[0] allows (bisection on n_i; the same realisation as coupled_duty_schedule over [0, n_i)), after
/// which the satellite mirrors the reference (its pair holds); kept only if the pair is still inside
/// (tol_theta_rad, tol_rate_rad_s) of its target at n_star. Returns n_i per satellite (n_star where unchanged).
/// Why: with one fleet arrival every pair off the critical path may spend its slack drifting first, and a daily
/// replan whose critical pair moves (a noisy estimate, a far turn) postpones those drifts again and again -
/// flock3p's slowest satellites then flew 0-15 % high drag when they needed 100 % (docs/HISTORY.md). Measured in
/// that closed loop it did not make them commit: their own plans are drift-then-brake and were re-timed every day.
std::vector<std::size_t> advance_arrivals(const CoupledDynamics& dynamics, std::size_t n_star,
                                          const std::vector<PairState>& initial, const std::vector<double>& targets_rad,
                                          double tol_theta_rad, double tol_rate_rad_s,
                                          std::vector<std::vector<double>>& rows);

}  // namespace dragfleet::command_gen
