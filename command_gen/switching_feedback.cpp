#include "command_gen/switching_feedback.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "astro/core/errors.hpp"

namespace dragfleet::command_gen {

void validate(const SwitchingFeedbackOptions& o) {
  if (!(o.reference_duty > 0.0 && o.reference_duty < 1.0)) {
    throw InvalidArgument("switching_feedback.reference_duty = " + std::to_string(o.reference_duty) +
                          " must be in (0, 1)");
  }
  if (!(o.curve_factor > 0.0 && o.curve_factor <= 1.0)) {
    throw InvalidArgument("switching_feedback.curve_factor = " + std::to_string(o.curve_factor) +
                          " must be in (0, 1]");
  }
  if (!(o.rate_time_constant_s > 0.0) || !std::isfinite(o.rate_time_constant_s)) {
    throw InvalidArgument("switching_feedback.rate_time_constant_s = " + std::to_string(o.rate_time_constant_s) +
                          " must be finite and > 0");
  }
  if (!(o.approach_time_constant_s > 0.0) || !std::isfinite(o.approach_time_constant_s)) {
    throw InvalidArgument("switching_feedback.approach_time_constant_s = " +
                          std::to_string(o.approach_time_constant_s) + " must be finite and > 0");
  }
}

PairAuthority pair_authority(double satellite_authority_rad_s2, double reference_authority_rad_s2, double drift_rad_s2,
                             const SwitchingFeedbackOptions& o) {
  // Eq. 6 with u_ref = d0: theta_ddot = a u - d0 r + d, u in [0, 1].
  const double base = o.reference_duty * reference_authority_rad_s2 - drift_rad_s2;
  PairAuthority p;
  p.forward_rad_s2 = std::max(0.0, satellite_authority_rad_s2 - base);
  p.backward_rad_s2 = std::max(base, 0.05 * p.forward_rad_s2);
  return p;
}

double feedback_duty(const PairState& x, double target_rad, double satellite_authority_rad_s2,
                     double reference_authority_rad_s2, double drift_rad_s2, double step_s,
                     const SwitchingFeedbackOptions& o) {
  return feedback_duty(x, target_rad, satellite_authority_rad_s2, reference_authority_rad_s2, drift_rad_s2,
                       pair_authority(satellite_authority_rad_s2, reference_authority_rad_s2, drift_rad_s2, o), step_s,
                       o);
}

double feedback_duty(const PairState& x, double target_rad, double satellite_authority_rad_s2,
                     double reference_authority_rad_s2, double drift_rad_s2, const PairAuthority& curve,
                     double step_s, const SwitchingFeedbackOptions& o) {
  if (!(satellite_authority_rad_s2 > 0.0)) return 0.0;
  const PairAuthority pa = pair_authority(satellite_authority_rad_s2, reference_authority_rad_s2, drift_rad_s2, o);
  const double e = x.theta_rad - target_rad;
  const double tau = o.approach_time_constant_s;
  // The braking acceleration of the approach: forward (own high drag) when the pair comes back from ahead (e > 0),
  // backward when it comes up from behind.
  const double brake = o.curve_factor * (e >= 0.0 ? curve.forward_rad_s2 : curve.backward_rad_s2);
  const double distance = std::abs(e);
  // Desired speed towards the slot: the braking curve sqrt(2 brake |e|), or the line |e| / tau near the slot,
  // whichever is slower (they meet at |e| = 2 brake tau^2); slope = d(theta_dot_des)/d(e) < 0.
  const double curve_speed = std::sqrt(2.0 * brake * distance);
  const double line_speed = distance / tau;
  double speed = line_speed;
  double slope = -1.0 / tau;
  if (curve_speed > 0.0 && curve_speed < line_speed) {  // no brake at all (curve_speed 0): the line alone
    speed = curve_speed;
    slope = -brake / curve_speed;  // d/de of -sqrt(2 brake e) (e > 0) or +sqrt(2 brake |e|) (e < 0)
  }
  const double rate_des = e >= 0.0 ? -speed : speed;
  // Feed-forward of the curve along the current motion, plus the rate servo.
  double accel = slope * x.theta_dot_rad_s + (rate_des - x.theta_dot_rad_s) / std::max(o.rate_time_constant_s, step_s);
  accel = std::clamp(accel, -pa.backward_rad_s2, pa.forward_rad_s2);
  const double duty = (accel + o.reference_duty * reference_authority_rad_s2 - drift_rad_s2) / satellite_authority_rad_s2;
  return std::clamp(duty, 0.0, 1.0);
}

CommandSchedule feedback_schedule(const CoupledDynamics& dyn, const std::vector<PairState>& initial,
                                  const std::vector<double>& targets_rad, const SwitchingFeedbackOptions& o) {
  validate(o);
  const std::size_t n = dyn.satellite_count();
  if (initial.size() != n || targets_rad.size() != n) {
    throw InvalidArgument("feedback_schedule: " + std::to_string(initial.size()) + " states and " +
                          std::to_string(targets_rad.size()) + " targets for " + std::to_string(n) + " satellites");
  }
  const std::size_t steps = dyn.steps();
  const double dt = dyn.step_s();
  CommandSchedule out;
  out.reference.assign(steps, o.reference_duty);
  out.satellites.assign(n, std::vector<double>(steps, 0.0));
  // Prefix sums of the pair's two accelerations, for their means over a stop.
  std::vector<PairAuthority> acc(steps);
  std::vector<double> sum_f(steps + 1), sum_b(steps + 1);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < steps; ++k) {
      acc[k] = pair_authority(dyn.satellite_authority(i, k), dyn.reference_authority(k), dyn.satellite_drift(i, k), o);
      sum_f[k + 1] = sum_f[k] + acc[k].forward_rad_s2;
      sum_b[k + 1] = sum_b[k] + acc[k].backward_rad_s2;
    }
    // Mean over [k, k + m) steps, the last value held past the horizon.
    auto mean = [&](const std::vector<double>& sum, double last, std::size_t k, std::size_t m) {
      const std::size_t end = std::min(k + m, steps);
      return (sum[end] - sum[k] + static_cast<double>(k + m - end) * last) / static_cast<double>(m);
    };
    PairState x = initial[i];
    for (std::size_t k = 0; k < steps; ++k) {
      const double a = dyn.satellite_authority(i, k);
      const double r = dyn.reference_authority(k);
      const double d = dyn.satellite_drift(i, k);
      const bool ahead = x.theta_rad >= targets_rad[i];
      const std::vector<double>& sum = ahead ? sum_f : sum_b;
      const double last = ahead ? acc[steps - 1].forward_rad_s2 : acc[steps - 1].backward_rad_s2;
      double brake = ahead ? acc[k].forward_rad_s2 : acc[k].backward_rad_s2;
      for (int pass = 0; pass < 2 && brake > 0.0; ++pass) {
        const double stop_steps = std::abs(x.theta_dot_rad_s) / (o.curve_factor * brake * dt);
        const auto m = static_cast<std::size_t>(std::clamp(std::ceil(stop_steps), 1.0, 1e6));
        brake = mean(sum, last, k, m);
      }
      PairAuthority curve = acc[k];
      (ahead ? curve.forward_rad_s2 : curve.backward_rad_s2) = brake;
      const double u = feedback_duty(x, targets_rad[i], a, r, d, curve, dt, o);
      out.satellites[i][k] = u;
      // One step of Eq. 6 (the dynamics' own discretisation: position gain of a step over itself).
      const double accel = a * u - r * o.reference_duty + d;
      x.theta_rad += dt * x.theta_dot_rad_s + accel * dyn.position_gain(k, k + 1);
      x.theta_dot_rad_s += accel * dyn.rate_gain();
    }
  }
  return out;
}

}  // namespace dragfleet::command_gen
