#pragma once
// Control authority theta_ddot(t) of one satellite in high drag, relative to a low-drag partner [rad/s^2]
// (Foster et al., Planet, Eq. 5: theta_ddot_k = 3 q_ref,k / a_ref (1/BC_H - 1/BC_L) > 0).
//
// A profile is piecewise constant: value_k on [k dt, (k+1) dt), the last value held beyond the end (the estimator
// provides theta_ddot_k over its planning horizon; a solution that runs longer extrapolates and says so).
// A constant profile has no step. Values are finite and >= 0 (zero is allowed for steps in which a satellite
// cannot manoeuvre, e.g. before commissioning); a profile whose held value is 0 can stop acting for good.
//
// The profile carries the prefix integrals V(t) = int_0^t theta_ddot and W(t) = int_0^t V, so that the exact
// motion under the profile between any two instants costs O(log K) (binary search on the step) instead of a walk
// over the steps: this is what makes the line search of Algorithm 1 exact at sub-step switching times.
#include <cstddef>
#include <vector>

namespace dragfleet::allocator {

class AuthorityProfile {
 public:
  /// Constant authority value_rad_s2 (finite, >= 0).
  static AuthorityProfile constant(double value_rad_s2);
  /// Step-wise profile: values_rad_s2[k] on [k step_s, (k+1) step_s). step_s > 0, at least one value, each
  /// finite and >= 0. Throws InvalidArgument naming `field` (e.g. "satellites[2].theta_ddot_profile_rad_s2").
  AuthorityProfile(double step_s, std::vector<double> values_rad_s2, const char* field = "values_rad_s2");

  [[nodiscard]] bool is_constant() const { return values_.size() == 1 && step_s_ == 0.0; }
  /// End of the tabulated span [s] (0 for a constant profile: everything is "held").
  [[nodiscard]] double tabulated_span_s() const { return static_cast<double>(values_.size()) * step_s_; }
  [[nodiscard]] double step_s() const { return step_s_; }
  [[nodiscard]] const std::vector<double>& values() const { return values_; }
  /// Mean of the tabulated values [rad/s^2] (the constant value for a constant profile).
  [[nodiscard]] double mean() const { return mean_; }
  /// The value held after the tabulated span [rad/s^2].
  [[nodiscard]] double held_value() const { return values_.back(); }

  /// theta_ddot at t >= 0 [rad/s^2].
  [[nodiscard]] double value_at(double t_s) const;
  /// V(t) = int_0^t theta_ddot [rad/s], t >= 0.
  [[nodiscard]] double velocity_integral(double t_s) const;
  /// W(t) = int_0^t V [rad], t >= 0.
  [[nodiscard]] double position_integral(double t_s) const;
  /// The smallest t >= t_start with V(t) - V(t_start) >= delta_v (delta_v >= 0) [s]; +infinity if the profile
  /// never accumulates delta_v (held value 0).
  [[nodiscard]] double time_to_accumulate(double t_start_s, double delta_v_rad_s) const;

 private:
  AuthorityProfile() = default;
  double step_s_ = 0.0;
  std::vector<double> values_;
  std::vector<double> v_prefix_;  // V at k step_s, k = 0..K
  std::vector<double> w_prefix_;  // W at k step_s, k = 0..K
  double mean_ = 0.0;             // of values_, summed once at construction (the phasing-time sampler asks often)
};

}  // namespace dragfleet::allocator
