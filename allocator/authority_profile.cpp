#include "allocator/authority_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include "astro/core/errors.hpp"

namespace dragfleet::allocator {

AuthorityProfile AuthorityProfile::constant(double value_rad_s2) {
  if (!std::isfinite(value_rad_s2) || value_rad_s2 < 0.0) {
    throw InvalidArgument("constant authority value_rad_s2 = " + std::to_string(value_rad_s2) +
                          " must be finite and >= 0");
  }
  AuthorityProfile p;
  p.values_ = {value_rad_s2};
  p.v_prefix_ = {0.0};
  p.w_prefix_ = {0.0};
  p.mean_ = value_rad_s2;
  return p;
}

AuthorityProfile::AuthorityProfile(double step_s, std::vector<double> values_rad_s2, const char* field)
    : step_s_(step_s), values_(std::move(values_rad_s2)) {
  if (!std::isfinite(step_s_) || step_s_ <= 0.0) {
    throw InvalidArgument(std::string(field) + ": step_s = " + std::to_string(step_s_) + " must be > 0");
  }
  if (values_.empty()) {
    throw InvalidArgument(std::string(field) + " is empty");
  }
  v_prefix_.assign(values_.size() + 1, 0.0);
  w_prefix_.assign(values_.size() + 1, 0.0);
  for (std::size_t k = 0; k < values_.size(); ++k) {
    const double a = values_[k];
    if (!std::isfinite(a) || a < 0.0) {
      throw InvalidArgument(std::string(field) + "[" + std::to_string(k) + "] = " + std::to_string(a) +
                            " rad/s^2 must be finite and >= 0");
    }
    // Exact integrals of a step-wise constant acceleration.
    v_prefix_[k + 1] = v_prefix_[k] + a * step_s_;
    w_prefix_[k + 1] = w_prefix_[k] + v_prefix_[k] * step_s_ + 0.5 * a * step_s_ * step_s_;
  }
  mean_ = std::accumulate(values_.begin(), values_.end(), 0.0) / static_cast<double>(values_.size());
}

double AuthorityProfile::value_at(double t_s) const {
  if (is_constant()) {
    return values_[0];
  }
  const auto k = static_cast<std::size_t>(std::max(0.0, t_s) / step_s_);
  return k < values_.size() ? values_[k] : values_.back();
}

double AuthorityProfile::velocity_integral(double t_s) const {
  if (is_constant()) {
    return values_[0] * t_s;
  }
  const std::size_t kmax = values_.size();
  const double span = tabulated_span_s();
  if (t_s >= span) {
    return v_prefix_[kmax] + values_.back() * (t_s - span);
  }
  const auto k = std::min(kmax - 1, static_cast<std::size_t>(t_s / step_s_));
  return v_prefix_[k] + values_[k] * (t_s - static_cast<double>(k) * step_s_);
}

double AuthorityProfile::position_integral(double t_s) const {
  if (is_constant()) {
    return 0.5 * values_[0] * t_s * t_s;
  }
  const std::size_t kmax = values_.size();
  const double span = tabulated_span_s();
  if (t_s >= span) {
    const double tau = t_s - span;
    return w_prefix_[kmax] + v_prefix_[kmax] * tau + 0.5 * values_.back() * tau * tau;
  }
  const auto k = std::min(kmax - 1, static_cast<std::size_t>(t_s / step_s_));
  const double tau = t_s - static_cast<double>(k) * step_s_;
  return w_prefix_[k] + v_prefix_[k] * tau + 0.5 * values_[k] * tau * tau;
}

double AuthorityProfile::time_to_accumulate(double t_start_s, double delta_v_rad_s) const {
  if (delta_v_rad_s <= 0.0) {
    return t_start_s;
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (is_constant()) {
    return values_[0] > 0.0 ? t_start_s + delta_v_rad_s / values_[0] : kInf;
  }
  const double target = velocity_integral(t_start_s) + delta_v_rad_s;
  const std::size_t kmax = values_.size();
  if (target > v_prefix_[kmax]) {
    if (values_.back() <= 0.0) {
      return kInf;
    }
    return std::max(t_start_s, tabulated_span_s() + (target - v_prefix_[kmax]) / values_.back());
  }
  // First boundary index with V >= target; the crossing lies in the step before it (a step with zero authority is
  // flat and never holds the crossing, so the earliest instant is found).
  const auto it = std::lower_bound(v_prefix_.begin(), v_prefix_.end(), target);
  const auto idx = static_cast<std::size_t>(it - v_prefix_.begin());
  if (idx == 0) {
    return t_start_s;
  }
  const std::size_t k = idx - 1;
  const double t = static_cast<double>(k) * step_s_ + (target - v_prefix_[k]) / values_[k];
  return std::max(t_start_s, t);
}

}  // namespace dragfleet::allocator
