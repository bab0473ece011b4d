#pragma once
// The coupled discretised along-track dynamics of a fleet: Foster et al. (Planet) Eq. 6 for all n-1
// satellite-reference pairs at once.
//
// Sign convention (the one of estimator/relative_angle.hpp, kept through allocator/ and command_gen/):
// theta_i is satellite i's along-track angle AHEAD of the reference [rad]. A satellite in high drag decays, speeds
// up and moves ahead, so its high-drag authority a_i,k = theta_ddot_sat,k > 0 raises theta_i; the reference in high
// drag moves ahead of everyone, so its authority r_k = theta_ddot_ref,k > 0 LOWERS every theta_i (Planet Eq. 6b):
//   B_k = (-r_k u_ref,k + a_i,k u_i,k) dt.
// The reference's commands are shared by every pair: this is the coupling.
//
// Commands are duty fractions u in [0, 1] per step (0 low drag, 1 high drag for the whole step, 0.25 the partial
// high-drag mode of station keeping); the acceleration of the step is the duty-weighted mean.
//
// Discretisation. Planet Eq. 6a as printed is the explicit Euler map theta_{k+1} = theta_k + dt theta_dot_k. The
// default here is the EXACT zero-order-hold map of a piecewise-constant theta_ddot over the step,
//   theta_{k+1} = theta_k + dt theta_dot_k + dt/2 * B_k,   theta_dot_{k+1} = theta_dot_k + B_k,
// which is what the line-search flip-flop (allocator/flip_flop.hpp) integrates; the printed Euler form is
// selectable. The two differ by dt/2 * B_k per step in theta (about 0.003 deg per 1-day step at 6e-3 deg/day^2).
//
// Free drift (optional, our extension of Eq. 6): Planet's model has every pair drift at a constant rate while both
// satellites fly low drag, i.e. identical low-drag ballistic coefficients. Two Doves differ by a few percent in BC_L,
// so a pair also feels a constant-sign relative acceleration in low drag,
//   d_i,k = 3 q_ref,k / a_ref (1/BC_L,i - 1/BC_L,ref)        (Eq. 5 with the two low-drag BCs),
// which over a 500-day plan moves a pair by 1/2 d T^2: flock3p's truth (5 % BC scatter) gives |d| up to 12 % of the
// high-drag authority, tens of degrees over the plan. With drift rows the step is B_k = (d_i,k - r_k u_ref,k +
// a_i,k u_i,k) dt; everything downstream sees the drift through free_state and propagate only.
#include <cstddef>
#include <vector>

namespace dragfleet::command_gen {

enum class Discretisation {
  kZeroOrderHold,  //!< exact integration of a step-wise constant theta_ddot (default)
  kPaperEuler,     //!< Planet Eq. 6a as printed (explicit Euler in theta)
};

/// theta [rad] and theta_dot [rad/s] of one satellite-reference pair.
struct PairState {
  double theta_rad = 0.0;
  double theta_dot_rad_s = 0.0;
};

/// Duty fractions per step: reference[k] and satellites[i][k], each in [0, 1].
struct CommandSchedule {
  std::vector<double> reference;
  std::vector<std::vector<double>> satellites;
};

/// Predicted relative states at the step boundaries t_k = k dt, k = 0..steps (steps + 1 samples per pair).
struct FleetTrajectory {
  std::vector<std::vector<PairState>> pairs;
};

class CoupledDynamics {
 public:
  /// satellite_authority[i][k] = a_i,k and reference_authority[k] = r_k [rad/s^2], each >= 0, finite, with at least
  /// `steps` entries (longer vectors are allowed; entries past `steps` are ignored). Throws InvalidArgument naming
  /// the offending field.
  CoupledDynamics(double step_s, std::size_t steps, std::vector<std::vector<double>> satellite_authority_rad_s2,
                  std::vector<double> reference_authority_rad_s2,
                  Discretisation discretisation = Discretisation::kZeroOrderHold,
                  std::vector<std::vector<double>> satellite_drift_rad_s2 = {});

  /// satellite_drift_rad_s2: empty (no drift, Planet's Eq. 6) or one row per satellite with >= steps finite entries of
  /// either sign [rad/s^2]: the pair's relative acceleration with both satellites in low drag.

  [[nodiscard]] double step_s() const { return step_s_; }
  [[nodiscard]] std::size_t steps() const { return steps_; }
  [[nodiscard]] std::size_t satellite_count() const { return sat_authority_.size(); }
  [[nodiscard]] Discretisation discretisation() const { return discretisation_; }
  [[nodiscard]] double satellite_authority(std::size_t sat, std::size_t step) const {
    return sat_authority_[sat][step];
  }
  [[nodiscard]] double reference_authority(std::size_t step) const { return ref_authority_[step]; }
  [[nodiscard]] bool has_drift() const { return !drift_.empty(); }
  /// d_i,k [rad/s^2]; 0 without drift rows.
  [[nodiscard]] double satellite_drift(std::size_t sat, std::size_t step) const {
    return drift_.empty() ? 0.0 : drift_[sat][step];
  }
  /// The drift rows over [from, from + count) (empty without drift): for the dynamics of a window of the horizon.
  [[nodiscard]] std::vector<std::vector<double>> drift_window(std::size_t from, std::size_t count) const;

  /// Linearity of Eq. 6: a relative acceleration g held over step k (< end_step) changes the state at step
  /// end_step by (dtheta, dtheta_dot) = g * (position_gain(k, end_step), rate_gain()).
  /// ZOH: position_gain = dt^2 (end_step - k - 1/2); Euler: dt^2 (end_step - k - 1). rate_gain = dt.
  [[nodiscard]] double position_gain(std::size_t step, std::size_t end_step) const;
  [[nodiscard]] double rate_gain() const { return step_s_; }

  /// State at end_step of pair `sat` with no command at all (free drift): theta_0 + end_step dt theta_dot_0, plus the
  /// drift's sum_k d_i,k (position_gain(k, end_step), rate_gain()) with drift rows (O(1): prefix sums).
  [[nodiscard]] PairState free_state(std::size_t sat, const PairState& initial, std::size_t end_step) const;

  /// The same dynamics with every authority (the satellites' and the reference's) times g > 0 and the drift as it
  /// is: the fleet flown on g times the modelled authority (the closed loop's rollout on the authority it sees).
  [[nodiscard]] CoupledDynamics with_authority_scale(double g) const;

  /// Steps every pair through Eq. 6 with the given duty fractions (sizes checked: steps entries per row,
  /// satellite_count() rows) and returns all step-boundary states.
  [[nodiscard]] FleetTrajectory propagate(const std::vector<PairState>& initial, const CommandSchedule& commands) const;

 private:
  double step_s_;
  std::size_t steps_;
  std::vector<std::vector<double>> sat_authority_;
  std::vector<double> ref_authority_;
  Discretisation discretisation_;
  std::vector<std::vector<double>> drift_;
  // Prefix sums of the drift: sum_{k<N} d_k and sum_{k<N} d_k (k + lever offset), per satellite.
  std::vector<std::vector<double>> drift_sum_, drift_moment_;
};

}  // namespace dragfleet::command_gen
