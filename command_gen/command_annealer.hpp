#pragma once
// Simulated annealing over the binary command matrix (Foster et al., Planet, Algorithm 3) with incremental
// evaluation of the final states of Eq. 6.
//
// Rows: 0 = reference, 1 + i = satellite i; columns: steps 0 .. n_steps - 1; u in {0, 1}. The cost at the final
// step N is
//   J = sum_i (e_theta,i / tol_theta)^2 + (e_rate,i / tol_rate)^2 + decay_weight * (number of ones),
// with e the final errors of pair i (command_gen/phasing_command_generator.hpp explains the design). By the
// linearity of Eq. 6 a command g held over step k moves the final state by g (position_gain(k, N), dt):
//  - flip of u_i,k: pair i only, O(1);
//  - shift (swap u_k and u_k+1 in a row): O(1) for a satellite, O(n) for the reference (it moves every pair);
//  - reference flip with compensation: every satellite may toggle its own command of the same step if that lowers
//    its pair's cost (mirroring cancels the common push), O(n).
// With per-pair arrival steps N_i (optional) each pair is checked at N_i as well as at N, with the gains of Eq. 6
// to N_i for the commands before it; J then sums both checkpoints.
// Acceptance: Eq. 7 with t = t0 (1 - k / k_max). The run stops as soon as every pair is inside its tolerance
// box (|e_theta| <= tol_theta and |e_rate| <= tol_rate); otherwise the lowest-cost matrix seen is kept.
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "command_gen/coupled_dynamics.hpp"

namespace dragfleet::command_gen {

using CommandRow = std::vector<std::uint8_t>;

struct AnnealingSettings {
  std::uint64_t k_max = 3000000;
  double t0 = 2.0;                           //!< in units of J
  double shift_probability = 0.5;            //!< share of shift moves (the rest are flips)
  double reference_move_probability = 0.05;  //!< share of moves on the reference's row (at least 1 / (n + 1))
  double decay_weight = 1e-3;                //!< J per high-drag step
};

/// Validates the settings (InvalidArgument naming `prefix`.field).
void validate(const AnnealingSettings& settings, const char* prefix);

class CommandAnnealer {
 public:
  /// Final step n_steps (<= dynamics.steps()), initial pair states, targets [rad], tolerances [rad, rad/s].
  /// `arrival_steps` (empty: every pair arrives at n_steps): per pair an earlier step N_i <= n_steps at which it
  /// must already be inside its box; the pair is then checked at N_i and at n_steps (it must hold in between by
  /// mirroring the reference), so a satellite that is not on the fleet's critical path cannot spend the whole
  /// campaign on a detour.
  CommandAnnealer(const CoupledDynamics& dynamics, std::size_t n_steps, const std::vector<PairState>& initial,
                  const std::vector<double>& targets_rad, double tol_theta_rad, double tol_rate_rad_s,
                  const AnnealingSettings& settings, std::vector<std::size_t> arrival_steps = {});

  /// Sets the command matrix (n + 1 rows of n_steps) and evaluates it from scratch.
  void load(std::vector<CommandRow> commands);
  /// Runs up to k_max iterations; returns the iterations used.
  std::uint64_t run(std::mt19937_64& rng);

  [[nodiscard]] double cost() const;
  [[nodiscard]] bool feasible() const { return bad_ == 0; }
  [[nodiscard]] const std::vector<CommandRow>& commands() const { return u_; }

 private:
  /// Change of a pair's normalised errors: at n_steps (t, r) and at its arrival step (at, ar).
  struct Delta {
    double t = 0.0, r = 0.0, at = 0.0, ar = 0.0;
    Delta& operator+=(const Delta& o) {
      t += o.t, r += o.r, at += o.at, ar += o.ar;
      return *this;
    }
  };
  void recompute();
  [[nodiscard]] bool inside(std::size_t i) const;
  [[nodiscard]] Delta effect(std::size_t pair, std::size_t row, std::size_t step, double du) const;
  [[nodiscard]] double pair_cost(std::size_t i, const Delta& d) const;
  void apply(std::size_t i, const Delta& d);

  std::size_t n_;
  std::size_t steps_;
  AnnealingSettings settings_;
  std::vector<double> pos_gain_;                 // position gain to n_steps per step, normalised by tol_theta
  std::vector<std::size_t> arrival_;             // per pair: arrival step (n_steps: none earlier)
  std::vector<std::vector<double>> arr_gain_;    // per pair: position gain to its arrival step
  double rate_gain_ = 0.0;                       // dt / tol_rate
  std::vector<std::vector<double>> auth_;        // signed authority per row and step (reference negative)
  std::vector<double> free_theta_, free_rate_;   // normalised free-drift errors at n_steps
  std::vector<double> free_at_, free_ar_;        // ... at the arrival step
  std::vector<CommandRow> u_;
  std::vector<double> zt_, zr_, zat_, zar_;
  std::vector<double> cost_i_;
  double pair_cost_ = 0.0;
  std::size_t ones_ = 0;
  std::size_t bad_ = 0;
};

}  // namespace dragfleet::command_gen
