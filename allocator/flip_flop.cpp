#include "allocator/flip_flop.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::allocator {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using astro::constants::kTwoPi;

void check_problem(const FlipFlopProblem& p) {
  const std::array<std::pair<const char*, double>, 4> fields{{{"theta0_rad", p.theta0_rad},
                                                               {"theta_dot0_rad_s", p.theta_dot0_rad_s},
                                                               {"theta_target_rad", p.theta_target_rad},
                                                               {"theta_dot_target_rad_s", p.theta_dot_target_rad_s}}};
  for (const auto& [name, value] : fields) {
    if (!std::isfinite(value)) {
      throw InvalidArgument(std::string("flip-flop ") + name + " = " + std::to_string(value) + " is not finite");
    }
  }
}

// Time scale of a problem [s]: the duration a bang-bang of authority a needs for its angle and rate differences.
double time_scale(const FlipFlopProblem& p, double a) {
  const double dtheta = std::abs(p.theta_target_rad - p.theta0_rad);
  const double drate = std::abs(p.theta_dot_target_rad_s - p.theta_dot0_rad_s) +
                       std::abs(p.theta_dot0_rad_s);
  return std::sqrt(dtheta / a) + drate / a;
}

// Already at the target: the angle within 1e-12 rad (7 um at 7000 km) and the rate within 1e-18 rad/s.
bool at_target(const FlipFlopProblem& p) {
  return std::abs(p.theta_target_rad - p.theta0_rad) <= 1e-12 &&
         std::abs(p.theta_dot_target_rad_s - p.theta_dot0_rad_s) <= 1e-18;
}

FlipFlopSolution at_target_solution(const FlipFlopProblem& p) {
  FlipFlopSolution s;
  s.status = FlipFlopStatus::kAtTarget;
  s.theta_target_rad = p.theta_target_rad;
  return s;
}

FlipFlopSolution unreachable_solution(const FlipFlopProblem& p) {
  FlipFlopSolution s;
  s.status = FlipFlopStatus::kUnreachable;
  s.total_s = kInf;
  s.theta_target_rad = p.theta_target_rad;
  return s;
}

// Real roots of c2 x^2 + c1 x + c0 = 0 (numerically stable form); a slightly negative discriminant from rounding
// (|D| below 1e-12 of its terms) is a double root.
int solve_quadratic(double c2, double c1, double c0, double& x1, double& x2) {
  if (c2 == 0.0) {
    if (c1 == 0.0) {
      return 0;
    }
    x1 = x2 = -c0 / c1;
    return 1;
  }
  double disc = c1 * c1 - 4.0 * c2 * c0;
  const double scale = c1 * c1 + std::abs(4.0 * c2 * c0);
  if (disc < 0.0) {
    if (disc < -1e-12 * scale) {
      return 0;
    }
    disc = 0.0;
  }
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  if (q == 0.0) {
    x1 = x2 = 0.0;
    return 2;
  }
  x1 = q / c2;
  x2 = c0 / q;
  return 2;
}

}  // namespace

FlipFlopSolution solve_flip_flop_closed_form(const FlipFlopProblem& problem, double sat_authority_rad_s2,
                                             double ref_authority_rad_s2) {
  check_problem(problem);
  if (!std::isfinite(sat_authority_rad_s2) || sat_authority_rad_s2 <= 0.0) {
    throw InvalidArgument("flip-flop sat_authority_rad_s2 = " + std::to_string(sat_authority_rad_s2) +
                          " must be finite and > 0");
  }
  if (!std::isfinite(ref_authority_rad_s2) || ref_authority_rad_s2 <= 0.0) {
    throw InvalidArgument("flip-flop ref_authority_rad_s2 = " + std::to_string(ref_authority_rad_s2) +
                          " must be finite and > 0");
  }
  if (at_target(problem)) {
    return at_target_solution(problem);
  }
  const double dtheta = problem.theta_target_rad - problem.theta0_rad;
  const double drate = problem.theta_dot_target_rad_s - problem.theta_dot0_rad_s;
  const double v0 = problem.theta_dot0_rad_s;
  const double tol = 1e-9 * time_scale(problem, std::min(sat_authority_rad_s2, ref_authority_rad_s2));

  FlipFlopSolution best = unreachable_solution(problem);
  for (const FlipFlopOrder order : {FlipFlopOrder::kSatelliteFirst, FlipFlopOrder::kReferenceFirst}) {
    const bool sat_first = order == FlipFlopOrder::kSatelliteFirst;
    const double acc_a = sat_first ? sat_authority_rad_s2 : -ref_authority_rad_s2;  // theta_ddot_A
    const double acc_b = sat_first ? -ref_authority_rad_s2 : sat_authority_rad_s2;  // theta_ddot_B
    const double ratio_m1 = acc_a / acc_b - 1.0;
    // Planet Eq. 11.
    const double c2 = 0.5 * acc_a * ratio_m1;
    const double c1 = v0 * ratio_m1;
    const double c0 = dtheta - drate / acc_b * (v0 + 0.5 * drate);
    double roots[2];
    const int count = solve_quadratic(c2, c1, c0, roots[0], roots[1]);
    for (int r = 0; r < count; ++r) {
      double ta = roots[r];
      double tb = (drate - acc_a * ta) / acc_b;  // Planet Eq. 10
      if (!std::isfinite(ta) || !std::isfinite(tb) || ta < -tol || tb < -tol) {
        continue;
      }
      ta = std::max(ta, 0.0);
      tb = std::max(tb, 0.0);
      if (ta + tb < best.total_s) {
        best.status = FlipFlopStatus::kSolved;
        best.order = order;
        best.t_first_s = ta;
        best.t_second_s = tb;
        best.total_s = ta + tb;
      }
    }
  }
  return best;
}

namespace {

// One phase of a flip-flop: the signed acceleration sign * profile(t).
struct Phase {
  const AuthorityProfile* profile;
  double sign;
};

// Exact propagation under one phase from t1 to t2 (absolute times from the start of the flip-flop).
void advance(const Phase& ph, double t1, double t2, double& theta, double& rate) {
  const double dt = t2 - t1;
  const double v1 = ph.profile->velocity_integral(t1);
  const double dv = ph.profile->velocity_integral(t2) - v1;
  const double dw = ph.profile->position_integral(t2) - ph.profile->position_integral(t1) - v1 * dt;
  theta += rate * dt + ph.sign * dw;
  rate += ph.sign * dv;
}

struct LineSearchResult {
  bool ok = false;
  double ta = 0.0;
  double tb = 0.0;
};

// Algorithm 1 for one order: phase A for ta, then phase B until theta_dot = target; root of the end-angle residual
// in ta, which is monotone (increasing for a positive phase A).
LineSearchResult line_search_order(const FlipFlopProblem& p, const Phase& a, const Phase& b) {
  LineSearchResult out;
  const double drate = p.theta_dot_target_rad_s - p.theta_dot0_rad_s;
  // Phase A must first carry the rate past the target when phase B cannot move it the right way.
  double ta_min = 0.0;
  if (a.sign * drate > 0.0) {
    ta_min = a.profile->time_to_accumulate(0.0, std::abs(drate));
    if (!std::isfinite(ta_min)) {
      return out;
    }
  }
  // End state for a given ta; returns false when phase B never brings the rate back.
  auto end_state = [&](double ta, double& tb, double& residual) {
    double theta = p.theta0_rad;
    double rate = p.theta_dot0_rad_s;
    advance(a, 0.0, ta, theta, rate);
    const double need = (p.theta_dot_target_rad_s - rate) * b.sign;  // >= 0 for ta >= ta_min
    const double t_end = b.profile->time_to_accumulate(ta, std::max(0.0, need));
    if (!std::isfinite(t_end)) {
      return false;
    }
    advance(b, ta, t_end, theta, rate);
    tb = t_end - ta;
    residual = a.sign * (theta - p.theta_target_rad);  // increasing in ta
    return true;
  };
  double tb_lo = 0.0;
  double f_lo = 0.0;
  if (!end_state(ta_min, tb_lo, f_lo)) {
    return out;
  }
  if (f_lo > 0.0) {
    return out;  // even the shortest phase A overshoots: this order has no solution
  }
  // Bracket by doubling from a first guess of the scale of the problem.
  const double mean_a = std::max(a.profile->mean(), a.profile->held_value());
  const double guess = mean_a > 0.0 ? std::sqrt(std::abs(p.theta_target_rad - p.theta0_rad) / mean_a) +
                                          std::abs(p.theta_dot0_rad_s) / mean_a
                                    : 86400.0;
  double lo = ta_min;
  double width = std::max(guess, 1.0);
  double hi = ta_min + width;
  double tb_hi = 0.0;
  double f_hi = 0.0;
  int doublings = 0;
  while (true) {
    if (!end_state(hi, tb_hi, f_hi)) {
      return out;
    }
    if (f_hi >= 0.0) {
      break;
    }
    lo = hi;
    tb_lo = tb_hi;
    f_lo = f_hi;
    width *= 2.0;
    hi = ta_min + width;
    if (++doublings > 200) {
      return out;  // the authority has vanished: no bracket
    }
  }
  if (f_lo == 0.0) {
    out = {true, lo, tb_lo};
    return out;
  }
  // Bisection to the resolution of double precision in ta, or 1 ns (the residual is piecewise smooth; usually
  // ~50 halvings).
  for (int it = 0; it < 2000 && hi - lo > std::max(1e-14 * hi, 1e-9); ++it) {
    const double mid = 0.5 * (lo + hi);
    double tb_mid = 0.0;
    double f_mid = 0.0;
    if (!end_state(mid, tb_mid, f_mid)) {
      return out;
    }
    if (f_mid < 0.0) {
      lo = mid;
      tb_lo = tb_mid;
    } else {
      hi = mid;
      tb_hi = tb_mid;
      if (f_mid == 0.0) {
        break;
      }
    }
  }
  out = {true, hi, tb_hi};
  return out;
}

}  // namespace

FlipFlopSolution solve_flip_flop_line_search(const FlipFlopProblem& problem, const AuthorityProfile& sat_authority,
                                             const AuthorityProfile& ref_authority) {
  check_problem(problem);
  if (at_target(problem)) {
    return at_target_solution(problem);
  }
  FlipFlopSolution best = unreachable_solution(problem);
  const Phase sat_phase{&sat_authority, +1.0};
  const Phase ref_phase{&ref_authority, -1.0};
  for (const FlipFlopOrder order : {FlipFlopOrder::kSatelliteFirst, FlipFlopOrder::kReferenceFirst}) {
    const bool sat_first = order == FlipFlopOrder::kSatelliteFirst;
    const LineSearchResult r = sat_first ? line_search_order(problem, sat_phase, ref_phase)
                                         : line_search_order(problem, ref_phase, sat_phase);
    if (r.ok && r.ta + r.tb < best.total_s) {
      best.status = FlipFlopStatus::kSolved;
      best.order = order;
      best.t_first_s = r.ta;
      best.t_second_s = r.tb;
      best.total_s = r.ta + r.tb;
    }
  }
  if (best.status == FlipFlopStatus::kSolved) {
    const double end = best.total_s;
    best.extrapolated = (!sat_authority.is_constant() && end > sat_authority.tabulated_span_s()) ||
                        (!ref_authority.is_constant() && end > ref_authority.tabulated_span_s());
  }
  return best;
}

FlipFlopSolution solve_flip_flop(const FlipFlopProblem& problem, const AuthorityProfile& sat_authority,
                                 const AuthorityProfile& ref_authority, FlipFlopMethod method) {
  const bool constant = sat_authority.is_constant() && ref_authority.is_constant();
  if (method == FlipFlopMethod::kClosedForm && !constant) {
    throw InvalidArgument("FlipFlopMethod::kClosedForm needs constant authorities (Planet Appendix B)");
  }
  if (method == FlipFlopMethod::kLineSearch || !constant) {
    return solve_flip_flop_line_search(problem, sat_authority, ref_authority);
  }
  const double a = sat_authority.held_value();
  const double r = ref_authority.held_value();
  if (a <= 0.0 || r <= 0.0) {
    check_problem(problem);
    return at_target(problem) ? at_target_solution(problem) : unreachable_solution(problem);
  }
  return solve_flip_flop_closed_form(problem, a, r);
}

FlipFlopSolution solve_flip_flop_to_slot(double theta0_rad, double theta_dot0_rad_s, double slot_rad,
                                         const AuthorityProfile& sat_authority, const AuthorityProfile& ref_authority,
                                         FlipFlopMethod method, int neighbours) {
  if (!std::isfinite(theta0_rad) || !std::isfinite(theta_dot0_rad_s) || !std::isfinite(slot_rad)) {
    throw InvalidArgument("flip-flop to slot: theta0_rad = " + std::to_string(theta0_rad) + ", theta_dot0_rad_s = " +
                          std::to_string(theta_dot0_rad_s) + ", slot_rad = " + std::to_string(slot_rad) +
                          " must be finite");
  }
  if (neighbours < 0 || neighbours > 1000) {
    throw InvalidArgument("flip-flop to slot: neighbours = " + std::to_string(neighbours) + " must be in [0, 1000]");
  }
  // Where the pair comes to rest when braked at once with the mean authority of the braking satellite
  // (theta_dot > 0 is braked by the reference's high drag, theta_dot < 0 by the satellite's).
  const double brake = theta_dot0_rad_s > 0.0 ? std::max(ref_authority.mean(), ref_authority.held_value())
                                              : std::max(sat_authority.mean(), sat_authority.held_value());
  const double rest = brake > 0.0 ? theta0_rad + theta_dot0_rad_s * std::abs(theta_dot0_rad_s) / (2.0 * brake)
                                  : theta0_rad;
  const double centre_turns = std::round((rest - slot_rad) / kTwoPi);
  if (!(std::abs(centre_turns) < 1e6)) {
    throw InvalidArgument("flip-flop to slot: the rest angle " + std::to_string(rest) +
                          " rad is more than a million turns away; theta_dot0_rad_s or the authority is wrong");
  }
  FlipFlopSolution best;
  best.total_s = kInf;
  bool have = false;
  for (int m = -neighbours; m <= neighbours; ++m) {
    const int turns = static_cast<int>(centre_turns) + m;
    const FlipFlopProblem p{theta0_rad, theta_dot0_rad_s, slot_rad + kTwoPi * turns, 0.0};
    FlipFlopSolution s = solve_flip_flop(p, sat_authority, ref_authority, method);
    s.offset_turns = turns;
    if (!have || s.total_s < best.total_s) {
      best = s;
      have = true;
    }
  }
  return best;
}

FlipFlopSolution solve_coast_then_brake_to_slot(double theta0_rad, double theta_dot0_rad_s, double slot_rad,
                                                const AuthorityProfile& sat_authority) {
  if (!std::isfinite(theta0_rad) || !std::isfinite(theta_dot0_rad_s) || !std::isfinite(slot_rad)) {
    throw InvalidArgument("coast then brake: theta0_rad = " + std::to_string(theta0_rad) + ", theta_dot0_rad_s = " +
                          std::to_string(theta_dot0_rad_s) + ", slot_rad = " + std::to_string(slot_rad) +
                          " must be finite");
  }
  FlipFlopSolution out = unreachable_solution({theta0_rad, theta_dot0_rad_s, slot_rad, 0.0});
  out.order = FlipFlopOrder::kCoastFirst;
  if (!(theta_dot0_rad_s < 0.0)) {
    return out;
  }
  const Phase sat_phase{&sat_authority, +1.0};
  // End angle after drifting for tc and braking to theta_dot = 0; false when the authority never brakes it.
  auto end_angle = [&](double tc, double& t_brake, double& theta) {
    const double t_end = sat_authority.time_to_accumulate(tc, -theta_dot0_rad_s);
    if (!std::isfinite(t_end)) {
      return false;
    }
    theta = theta0_rad + theta_dot0_rad_s * tc;
    double rate = theta_dot0_rad_s;
    advance(sat_phase, tc, t_end, theta, rate);
    t_brake = t_end - tc;
    return true;
  };
  double tb0 = 0.0;
  double rest = 0.0;
  if (!end_angle(0.0, tb0, rest)) {
    return out;
  }
  const double turns = std::floor((rest - slot_rad) / kTwoPi);
  if (!(std::abs(turns) < 1e6)) {
    throw InvalidArgument("coast then brake: the rest angle " + std::to_string(rest) +
                          " rad is more than a million turns away; theta_dot0_rad_s or the authority is wrong");
  }
  const double target = slot_rad + kTwoPi * turns;  // <= rest
  out.offset_turns = static_cast<int>(turns);
  out.theta_target_rad = target;
  // Bracket: the end angle falls by at least |theta_dot0| per second of drift when the authority is constant; with
  // a profile the brake time changes too, so double until the end angle is behind the target.
  double lo = 0.0, hi = std::max(1.0, (rest - target) / -theta_dot0_rad_s);
  double tb_lo = tb0, tb_hi = 0.0, f_hi = 0.0;
  for (int k = 0;; ++k) {
    if (!end_angle(hi, tb_hi, f_hi)) {
      return out;
    }
    if (f_hi <= target) break;
    lo = hi;
    tb_lo = tb_hi;
    hi *= 2.0;
    if (k > 200) return out;
  }
  for (int it = 0; it < 2000 && hi - lo > std::max(1e-14 * hi, 1e-9); ++it) {
    const double mid = 0.5 * (lo + hi);
    double tb = 0.0, f = 0.0;
    if (!end_angle(mid, tb, f)) {
      return out;
    }
    if (f > target) {
      lo = mid;
      tb_lo = tb;
    } else {
      hi = mid;
      tb_hi = tb;
    }
  }
  (void)tb_lo;
  out.status = FlipFlopStatus::kSolved;
  out.t_first_s = hi;
  out.t_second_s = tb_hi;
  out.total_s = hi + tb_hi;
  out.extrapolated = !sat_authority.is_constant() && out.total_s > sat_authority.tabulated_span_s();
  return out;
}

PairKinematics flip_flop_state_at(const FlipFlopProblem& problem, const FlipFlopSolution& solution,
                                  const AuthorityProfile& sat_authority, const AuthorityProfile& ref_authority,
                                  double t_s) {
  const Phase sat_phase{&sat_authority, +1.0};
  const Phase ref_phase{&ref_authority, -1.0};
  const Phase coast{&sat_authority, 0.0};
  const bool sat_first = solution.order == FlipFlopOrder::kSatelliteFirst;
  const bool coast_first = solution.order == FlipFlopOrder::kCoastFirst;
  const Phase& a = coast_first ? coast : (sat_first ? sat_phase : ref_phase);
  const Phase& b = coast_first || !sat_first ? sat_phase : ref_phase;
  double theta = problem.theta0_rad;
  double rate = problem.theta_dot0_rad_s;
  if (solution.status != FlipFlopStatus::kSolved) {
    return {theta + rate * t_s, rate};
  }
  const double t1 = std::min(t_s, solution.t_first_s);
  advance(a, 0.0, t1, theta, rate);
  if (t_s > solution.t_first_s) {
    const double t2 = std::min(t_s, solution.total_s);
    advance(b, solution.t_first_s, t2, theta, rate);
    if (t_s > solution.total_s) {
      theta += rate * (t_s - solution.total_s);
    }
  }
  return {theta, rate};
}

}  // namespace dragfleet::allocator
