#include "command_gen/coupled_dynamics.hpp"

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "astro/core/errors.hpp"

namespace dragfleet::command_gen {

namespace {

void check_authority(const std::vector<double>& values, std::size_t steps, const std::string& field) {
  if (values.size() < steps) {
    throw InvalidArgument(field + " has " + std::to_string(values.size()) + " entries, fewer than the " +
                          std::to_string(steps) + " steps of the horizon");
  }
  for (std::size_t k = 0; k < steps; ++k) {
    if (!std::isfinite(values[k]) || values[k] < 0.0) {
      throw InvalidArgument(field + "[" + std::to_string(k) + "] = " + std::to_string(values[k]) +
                            " rad/s^2 must be finite and >= 0");
    }
  }
}

void check_duty(const std::vector<double>& row, std::size_t steps, const std::string& field) {
  if (row.size() != steps) {
    throw InvalidArgument(field + " has " + std::to_string(row.size()) + " entries, expected " +
                          std::to_string(steps));
  }
  for (std::size_t k = 0; k < steps; ++k) {
    if (!(row[k] >= 0.0 && row[k] <= 1.0)) {
      throw InvalidArgument(field + "[" + std::to_string(k) + "] = " + std::to_string(row[k]) +
                            " must be a duty fraction in [0, 1]");
    }
  }
}

}  // namespace

CoupledDynamics::CoupledDynamics(double step_s, std::size_t steps,
                                 std::vector<std::vector<double>> satellite_authority_rad_s2,
                                 std::vector<double> reference_authority_rad_s2, Discretisation discretisation,
                                 std::vector<std::vector<double>> satellite_drift_rad_s2)
    : step_s_(step_s),
      steps_(steps),
      sat_authority_(std::move(satellite_authority_rad_s2)),
      ref_authority_(std::move(reference_authority_rad_s2)),
      discretisation_(discretisation),
      drift_(std::move(satellite_drift_rad_s2)) {
  if (!std::isfinite(step_s_) || step_s_ <= 0.0) {
    throw InvalidArgument("step_s = " + std::to_string(step_s_) + " s must be finite and > 0");
  }
  check_authority(ref_authority_, steps_, "reference_authority_rad_s2");
  for (std::size_t i = 0; i < sat_authority_.size(); ++i) {
    check_authority(sat_authority_[i], steps_, "satellite_authority_rad_s2[" + std::to_string(i) + "]");
  }
  if (!drift_.empty()) {
    if (drift_.size() != sat_authority_.size()) {
      throw InvalidArgument("satellite_drift_rad_s2 has " + std::to_string(drift_.size()) + " rows for " +
                            std::to_string(sat_authority_.size()) + " satellites");
    }
    // Position lever of step k at end step N: (N - k - 1/2) dt^2 (ZOH) or (N - k - 1) dt^2 (Euler), so
    // sum_{k<N} d_k lever = dt^2 (N S_N - M_N) with S_N = sum d_k and M_N = sum d_k (k + offset).
    const double offset = discretisation_ == Discretisation::kZeroOrderHold ? 0.5 : 1.0;
    drift_sum_.assign(drift_.size(), std::vector<double>(steps_ + 1, 0.0));
    drift_moment_.assign(drift_.size(), std::vector<double>(steps_ + 1, 0.0));
    for (std::size_t i = 0; i < drift_.size(); ++i) {
      const std::string field = "satellite_drift_rad_s2[" + std::to_string(i) + "]";
      if (drift_[i].size() < steps_) {
        throw InvalidArgument(field + " has " + std::to_string(drift_[i].size()) + " entries, fewer than the " +
                              std::to_string(steps_) + " steps of the horizon");
      }
      for (std::size_t k = 0; k < steps_; ++k) {
        if (!std::isfinite(drift_[i][k])) {
          throw InvalidArgument(field + "[" + std::to_string(k) + "] is not finite");
        }
        drift_sum_[i][k + 1] = drift_sum_[i][k] + drift_[i][k];
        drift_moment_[i][k + 1] = drift_moment_[i][k] + drift_[i][k] * (static_cast<double>(k) + offset);
      }
    }
  }
}

std::vector<std::vector<double>> CoupledDynamics::drift_window(std::size_t from, std::size_t count) const {
  std::vector<std::vector<double>> out;
  if (drift_.empty()) return out;
  if (from + count > steps_) {
    throw InvalidArgument("drift_window [" + std::to_string(from) + ", " + std::to_string(from + count) +
                          ") beyond the " + std::to_string(steps_) + " steps");
  }
  for (const auto& row : drift_) {
    out.emplace_back(row.begin() + static_cast<std::ptrdiff_t>(from),
                     row.begin() + static_cast<std::ptrdiff_t>(from + count));
  }
  return out;
}

double CoupledDynamics::position_gain(std::size_t step, std::size_t end_step) const {
  if (step >= end_step) {
    return 0.0;
  }
  const double remaining = static_cast<double>(end_step - step);
  const double lever = discretisation_ == Discretisation::kZeroOrderHold ? remaining - 0.5 : remaining - 1.0;
  return step_s_ * step_s_ * lever;
}

PairState CoupledDynamics::free_state(std::size_t sat, const PairState& initial, std::size_t end_step) const {
  PairState out{initial.theta_rad + static_cast<double>(end_step) * step_s_ * initial.theta_dot_rad_s,
                initial.theta_dot_rad_s};
  if (!drift_.empty() && end_step > 0) {
    if (end_step > steps_) {
      throw InvalidArgument("free_state: end step " + std::to_string(end_step) + " beyond the " +
                            std::to_string(steps_) + " steps");
    }
    const double s = drift_sum_[sat][end_step];
    const double m = drift_moment_[sat][end_step];
    out.theta_rad += step_s_ * step_s_ * (static_cast<double>(end_step) * s - m);
    out.theta_dot_rad_s += step_s_ * s;
  }
  return out;
}

FleetTrajectory CoupledDynamics::propagate(const std::vector<PairState>& initial,
                                           const CommandSchedule& commands) const {
  const std::size_t n = satellite_count();
  if (initial.size() != n) {
    throw InvalidArgument("initial has " + std::to_string(initial.size()) + " pair states, expected " +
                          std::to_string(n));
  }
  if (commands.satellites.size() != n) {
    throw InvalidArgument("commands.satellites has " + std::to_string(commands.satellites.size()) +
                          " rows, expected " + std::to_string(n));
  }
  check_duty(commands.reference, steps_, "commands.reference");
  for (std::size_t i = 0; i < n; ++i) {
    check_duty(commands.satellites[i], steps_, "commands.satellites[" + std::to_string(i) + "]");
  }
  const double half = discretisation_ == Discretisation::kZeroOrderHold ? 0.5 : 0.0;
  FleetTrajectory out;
  out.pairs.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& traj = out.pairs[i];
    traj.resize(steps_ + 1);
    traj[0] = initial[i];
    for (std::size_t k = 0; k < steps_; ++k) {
      // Planet Eq. 6b: B_k = (-r_k u_ref,k + a_i,k u_i,k) dt.
      const double b = (satellite_drift(i, k) - ref_authority_[k] * commands.reference[k] +
                        sat_authority_[i][k] * commands.satellites[i][k]) *
                       step_s_;
      const PairState& s = traj[k];
      traj[k + 1] = {s.theta_rad + step_s_ * s.theta_dot_rad_s + half * step_s_ * b, s.theta_dot_rad_s + b};
    }
  }
  return out;
}

CoupledDynamics CoupledDynamics::with_authority_scale(double g) const {
  if (!(g > 0.0) || !std::isfinite(g)) {
    throw InvalidArgument("with_authority_scale: g = " + std::to_string(g) + " must be finite and > 0");
  }
  std::vector<std::vector<double>> sat = sat_authority_;
  for (auto& row : sat) {
    for (double& x : row) x *= g;
  }
  std::vector<double> ref = ref_authority_;
  for (double& x : ref) x *= g;
  return CoupledDynamics(step_s_, steps_, std::move(sat), std::move(ref), discretisation_, drift_);
}

}  // namespace dragfleet::command_gen
