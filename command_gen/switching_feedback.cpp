#include "command_gen/switching_feedback.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "astro/core/constants.hpp"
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
  if (!(o.keep_order_gap_rad >= 0.0) || !std::isfinite(o.keep_order_gap_rad)) {
    throw InvalidArgument("switching_feedback.keep_order_gap_rad = " + std::to_string(o.keep_order_gap_rad) +
                          " must be finite and >= 0");
  }
  if (!(o.approach_distance_rad >= 0.0) || !std::isfinite(o.approach_distance_rad)) {
    throw InvalidArgument("switching_feedback.approach_distance_rad = " + std::to_string(o.approach_distance_rad) +
                          " must be finite and >= 0");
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
  // The braking acceleration of the approach: forward (own high drag) when the pair comes back from ahead (e > 0),
  // backward when it comes up from behind.
  const double brake = o.curve_factor * (e >= 0.0 ? curve.forward_rad_s2 : curve.backward_rad_s2);
  const double tau = o.approach_distance_rad > 0.0 && brake > 0.0
                         ? std::max(o.rate_time_constant_s, std::sqrt(o.approach_distance_rad / (2.0 * brake)))
                         : o.approach_time_constant_s;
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

namespace {

/// keep_order_gap_rad (SwitchingFeedbackOptions): the chain of neighbours in target order - the reference (fixed
/// at 0) among the satellites, and the last one with the first a turn on - and, at one step, each satellite's duty
/// overridden where a neighbour closes on it: gap g = x_upper - x_lower > 0 closing at |v| with
/// v^2 >= 2 curve_factor A (g - g_min), A the opening acceleration of both giving way (upper in high drag, lower
/// in low drag), or already within g_min and closing: the upper one flies high drag, the lower one low drag. A
/// satellite pressed from both sides keeps the law's duty. A pair out of order (g <= 0) is left to the law. The
/// room is what is left after one more step at the current closing rate: the duty holds for a step.
struct ChainMember {
  std::size_t index;  //!< satellite index, or npos for the reference
  double target;
};

void keep_order(const std::vector<PairState>& x, const std::vector<double>& targets,
                const std::vector<PairAuthority>& acc, double step_s, const SwitchingFeedbackOptions& o,
                std::vector<double>& u) {
  constexpr std::size_t kRef = static_cast<std::size_t>(-1);
  std::vector<ChainMember> chain{{kRef, 0.0}};
  for (std::size_t i = 0; i < x.size(); ++i) chain.push_back({i, targets[i]});
  std::sort(chain.begin(), chain.end(), [](const ChainMember& a, const ChainMember& b) { return a.target < b.target; });
  auto pos = [&](std::size_t i) { return i == kRef ? 0.0 : x[i].theta_rad; };
  auto rate = [&](std::size_t i) { return i == kRef ? 0.0 : x[i].theta_dot_rad_s; };
  std::vector<int> push(x.size(), 0);  // +1 pushed to high drag, -1 to low drag, 2 both (conflict)
  auto press = [&](std::size_t i, int sign) {
    if (i == kRef) return;
    push[i] = push[i] == 0 || push[i] == sign ? sign : 2;
  };
  const std::size_t m = chain.size();
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t lo = chain[k].index;
    const bool wraps = k + 1 == m;
    if (wraps && m < 3) break;  // two members: the one gap is already counted
    const std::size_t hi = chain[(k + 1) % m].index;
    const double gap = pos(hi) + (wraps ? astro::constants::kTwoPi : 0.0) - pos(lo);
    const double closing = rate(lo) - rate(hi);
    if (!(gap > 0.0) || !(closing > 0.0)) continue;
    const double opening = (hi == kRef ? 0.0 : acc[hi].forward_rad_s2) + (lo == kRef ? 0.0 : acc[lo].backward_rad_s2);
    // The room left after the step about to be flown at the current closing rate (the law acts a step at a time).
    const double room = gap - o.keep_order_gap_rad - closing * step_s;
    if (room <= 0.0 || closing * closing >= 2.0 * o.curve_factor * opening * room) {
      press(hi, +1);
      press(lo, -1);
    }
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (push[i] == 1) u[i] = 1.0;
    if (push[i] == -1) u[i] = 0.0;
  }
}

}  // namespace

void validate_forward_curve_scale(const std::vector<double>& scale, std::size_t pairs, const std::string& what) {
  if (scale.size() != pairs) {
    throw InvalidArgument(what + ": " + std::to_string(scale.size()) + " forward curve scales for " +
                          std::to_string(pairs) + " satellites");
  }
  for (const double g : scale) {
    if (!(g > 0.0 && g <= 1.0)) throw InvalidArgument(what + ": forward curve scale " + std::to_string(g) + " not in (0, 1]");
  }
}

CommandSchedule feedback_schedule(const CoupledDynamics& dyn, const std::vector<PairState>& initial,
                                  const std::vector<double>& targets_rad, const SwitchingFeedbackOptions& o,
                                  const CoupledDynamics* flown, const std::vector<double>* forward_curve_scale) {
  validate(o);
  const std::size_t n = dyn.satellite_count();
  if (forward_curve_scale) validate_forward_curve_scale(*forward_curve_scale, n, "feedback_schedule");
  if (flown && (flown->satellite_count() != n || flown->steps() != dyn.steps() || flown->step_s() != dyn.step_s())) {
    throw InvalidArgument("feedback_schedule: the flown dynamics must have the planning dynamics' shape");
  }
  const CoupledDynamics& step_by = flown ? *flown : dyn;
  if (initial.size() != n || targets_rad.size() != n) {
    throw InvalidArgument("feedback_schedule: " + std::to_string(initial.size()) + " states and " +
                          std::to_string(targets_rad.size()) + " targets for " + std::to_string(n) + " satellites");
  }
  const std::size_t steps = dyn.steps();
  const double dt = dyn.step_s();
  CommandSchedule out;
  out.reference.assign(steps, o.reference_duty);
  out.satellites.assign(n, std::vector<double>(steps, 0.0));
  // Per pair: its two accelerations at every step and their prefix sums, for their means over a stop.
  std::vector<std::vector<PairAuthority>> acc(n, std::vector<PairAuthority>(steps));
  std::vector<std::vector<double>> sum_f(n, std::vector<double>(steps + 1)), sum_b(n, std::vector<double>(steps + 1));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < steps; ++k) {
      acc[i][k] = pair_authority(dyn.satellite_authority(i, k), dyn.reference_authority(k), dyn.satellite_drift(i, k), o);
      sum_f[i][k + 1] = sum_f[i][k] + acc[i][k].forward_rad_s2;
      sum_b[i][k + 1] = sum_b[i][k] + acc[i][k].backward_rad_s2;
    }
  }
  // Mean over [k, k + m) steps, the last value held past the horizon.
  auto mean = [&](const std::vector<double>& sum, double last, std::size_t k, std::size_t m) {
    const std::size_t end = std::min(k + m, steps);
    return (sum[end] - sum[k] + static_cast<double>(k + m - end) * last) / static_cast<double>(m);
  };
  std::vector<PairState> x = initial;
  std::vector<double> u(n);
  std::vector<PairAuthority> now(n);
  for (std::size_t k = 0; k < steps; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const double a = dyn.satellite_authority(i, k);
      const double r = dyn.reference_authority(k);
      const double d = dyn.satellite_drift(i, k);
      const bool ahead = x[i].theta_rad >= targets_rad[i];
      const std::vector<double>& sum = ahead ? sum_f[i] : sum_b[i];
      const double last = ahead ? acc[i][steps - 1].forward_rad_s2 : acc[i][steps - 1].backward_rad_s2;
      double brake = ahead ? acc[i][k].forward_rad_s2 : acc[i][k].backward_rad_s2;
      for (int pass = 0; pass < 2 && brake > 0.0; ++pass) {
        const double stop_steps = std::abs(x[i].theta_dot_rad_s) / (o.curve_factor * brake * dt);
        const auto m = static_cast<std::size_t>(std::clamp(std::ceil(stop_steps), 1.0, 1e6));
        brake = mean(sum, last, k, m);
      }
      if (ahead && forward_curve_scale) brake *= (*forward_curve_scale)[i];
      PairAuthority curve = acc[i][k];
      (ahead ? curve.forward_rad_s2 : curve.backward_rad_s2) = brake;
      u[i] = feedback_duty(x[i], targets_rad[i], a, r, d, curve, dt, o);
      now[i] = acc[i][k];
    }
    if (o.keep_order_gap_rad > 0.0) keep_order(x, targets_rad, now, dt, o, u);
    for (std::size_t i = 0; i < n; ++i) {
      out.satellites[i][k] = u[i];
      // One step of Eq. 6 (the dynamics' own discretisation: position gain of a step over itself).
      const double accel = step_by.satellite_authority(i, k) * u[i] - step_by.reference_authority(k) * o.reference_duty +
                           step_by.satellite_drift(i, k);
      x[i].theta_rad += dt * x[i].theta_dot_rad_s + accel * step_by.position_gain(k, k + 1);
      x[i].theta_dot_rad_s += accel * step_by.rate_gain();
    }
  }
  return out;
}

}  // namespace dragfleet::command_gen
