#include "command_gen/feedback_anchor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "allocator/flip_flop.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::command_gen {

double pair_time_optimum_s(double error_rad, double rate_rad_s, const PairAuthority& authority) {
  if (!(authority.forward_rad_s2 > 0.0) || !(authority.backward_rad_s2 > 0.0)) {
    return std::numeric_limits<double>::infinity();
  }
  // Appendix B with a_sat = forward (theta_ddot > 0) and a_ref = backward (theta_ddot < 0), to (0, 0).
  return allocator::solve_flip_flop_closed_form({error_rad, rate_rad_s, 0.0, 0.0}, authority.forward_rad_s2,
                                                authority.backward_rad_s2)
      .total_s;
}

double anchored_time_optimum_s(const PairState& x, double target_rad, const FeedbackAnchor& anchor,
                               const PairAuthority& authority) {
  return pair_time_optimum_s(x.theta_rad - target_rad + anchor.reference_error_rad,
                             x.theta_dot_rad_s + anchor.reference_rate_rad_s, authority);
}

namespace {

/// The min-max search of the anchor over a box: a 41 x 41 grid, then a pattern search around its best node in the
/// eight directions (a min-max has ridges along which the axes alone stall), halving the steps when none improves.
/// `worst(e, v)` is the objective; the search starts from (0, 0).
template <class Worst>
FeedbackAnchor minimise_over_box(double e_lo, double e_hi, double v_lo, double v_hi, const Worst& worst) {
  FeedbackAnchor best;
  double best_t = worst(0.0, 0.0);
  constexpr int kGrid = 40;  // 41 x 41 candidates over the box
  const double de = (e_hi - e_lo) / kGrid, dv = (v_hi - v_lo) / kGrid;
  for (int a = 0; a <= kGrid; ++a) {
    for (int b = 0; b <= kGrid; ++b) {
      const double e = e_lo + a * de, v = v_lo + b * dv;
      const double t = worst(e, v);
      if (t < best_t) {
        best_t = t;
        best = {e, v};
      }
    }
  }
  double se = de, sv = dv;
  for (int it = 0; it < 80 && (se > 0.0 || sv > 0.0); ++it) {
    bool moved = false;
    for (const auto& [ue, uv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}) {
      const FeedbackAnchor cand{best.reference_error_rad + ue * se, best.reference_rate_rad_s + uv * sv};
      const double t = worst(cand.reference_error_rad, cand.reference_rate_rad_s);
      if (t < best_t) {
        best_t = t;
        best = cand;
        moved = true;
      }
    }
    if (!moved) {
      se *= 0.5;
      sv *= 0.5;
    }
  }
  return best;
}

void check_sizes(std::size_t n, std::size_t targets, std::size_t pairs, const std::string& who) {
  if (targets != n || pairs != n) {
    std::string msg = who;
    msg += ": " + std::to_string(n) + " states, " + std::to_string(targets) + " targets and " +
           std::to_string(pairs) + " authorities";
    throw InvalidArgument(msg);
  }
}

bool usable(const PairAuthority& a) { return a.forward_rad_s2 > 0.0 && a.backward_rad_s2 > 0.0; }

constexpr double kTurn = 6.283185307179586476925286766559;

/// The smallest time over the turns of a target: error e (to the turn k0 nearest), k0 + k for |k| <= kTurnsEitherSide.
double over_turns(double error_rad, double rate_rad_s, const PairAuthority& authority) {
  const double k0 = std::round(error_rad / kTurn);
  double t = std::numeric_limits<double>::infinity();
  for (int k = -kTurnsEitherSide; k <= kTurnsEitherSide; ++k) {
    t = std::min(t, pair_time_optimum_s(error_rad - (k0 + k) * kTurn, rate_rad_s, authority));
  }
  return t;
}

}  // namespace

FeedbackAnchor choose_feedback_anchor(const std::vector<PairState>& initial, const std::vector<double>& targets_rad,
                                      const std::vector<PairAuthority>& pairs, const PairAuthority& reference) {
  const std::size_t n = initial.size();
  check_sizes(n, targets_rad.size(), pairs.size(), "choose_feedback_anchor");
  // The anchor's search box: the reference's error and rate in the frame shift every pair's by the same amount,
  // so the min-max lies where the shifted errors (and rates) straddle 0 - between minus the largest and minus the
  // smallest of the pairs' own (the reference's 0 among them).
  double e_lo = 0.0, e_hi = 0.0, v_lo = 0.0, v_hi = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = initial[i].theta_rad - targets_rad[i];
    e_lo = std::min(e_lo, -e);
    e_hi = std::max(e_hi, -e);
    v_lo = std::min(v_lo, -initial[i].theta_dot_rad_s);
    v_hi = std::max(v_hi, -initial[i].theta_dot_rad_s);
  }
  auto worst = [&](double e_ref, double v_ref) {
    return anchor_bottleneck_s(initial, targets_rad, pairs, reference, {e_ref, v_ref});
  };
  return minimise_over_box(e_lo, e_hi, v_lo, v_hi, worst);
}

double anchor_bottleneck_s(const std::vector<PairState>& initial, const std::vector<double>& targets_rad,
                           const std::vector<PairAuthority>& pairs, const PairAuthority& reference,
                           const FeedbackAnchor& anchor) {
  double t = pair_time_optimum_s(anchor.reference_error_rad, anchor.reference_rate_rad_s, reference);
  for (std::size_t i = 0; i < initial.size(); ++i) {
    if (!usable(pairs[i])) continue;
    t = std::max(t, anchored_time_optimum_s(initial[i], targets_rad[i], anchor, pairs[i]));
  }
  return t;
}

double turn_reached_first(const PairState& x, double target_rad, const FeedbackAnchor& anchor,
                          const PairAuthority& authority) {
  const double k0 = std::round((x.theta_rad - target_rad + anchor.reference_error_rad) / kTurn);
  double t_best = std::numeric_limits<double>::infinity(), best = target_rad;
  for (int k = -kTurnsEitherSide; k <= kTurnsEitherSide; ++k) {
    const double target = target_rad + (k0 + k) * kTurn;
    const double t = anchored_time_optimum_s(x, target, anchor, authority);
    if (t < t_best) {
      t_best = t;
      best = target;
    }
  }
  return best;
}

FeedbackAnchor choose_feedback_anchor_and_turns(const std::vector<PairState>& initial, std::vector<double>& targets_rad,
                                                const std::vector<PairAuthority>& pairs, const PairAuthority& reference) {
  const std::size_t n = initial.size();
  check_sizes(n, targets_rad.size(), pairs.size(), "choose_feedback_anchor_and_turns");
  double v_lo = 0.0, v_hi = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    v_lo = std::min(v_lo, -initial[i].theta_dot_rad_s);
    v_hi = std::max(v_hi, -initial[i].theta_dot_rad_s);
  }
  auto worst = [&](double e_ref, double v_ref) {
    double t = over_turns(e_ref, v_ref, reference);
    for (std::size_t i = 0; i < n; ++i) {
      if (!usable(pairs[i])) continue;
      t = std::max(t, over_turns(initial[i].theta_rad - targets_rad[i] + e_ref,
                                 initial[i].theta_dot_rad_s + v_ref, pairs[i]));
    }
    return t;
  };
  FeedbackAnchor a = minimise_over_box(-0.5 * kTurn, 0.5 * kTurn, v_lo, v_hi, worst);
  // The reference's own error at the turn it reaches first: the reference is the pair at (0, 0) with target -e in
  // the frame of (0, v), so its wrapped target gives the wrapped error.
  a.reference_error_rad = -turn_reached_first({0.0, 0.0}, -a.reference_error_rad, {0.0, a.reference_rate_rad_s}, reference);
  for (std::size_t i = 0; i < n; ++i) {
    if (usable(pairs[i])) targets_rad[i] = turn_reached_first(initial[i], targets_rad[i], a, pairs[i]);
  }
  return a;
}

namespace {

/// The anchor frame's dynamics: the satellites as they are, the reference as pair n (authority r_k, no drift), the
/// anchor (authority r_k, duty d0) in the reference's place.
CoupledDynamics anchor_frame(const CoupledDynamics& dyn) {
  const std::size_t n = dyn.satellite_count();
  const std::size_t steps = dyn.steps();
  std::vector<std::vector<double>> authority(n + 1, std::vector<double>(steps));
  std::vector<double> reference(steps);
  std::vector<std::vector<double>> drift;
  if (dyn.has_drift()) drift.assign(n + 1, std::vector<double>(steps, 0.0));
  for (std::size_t k = 0; k < steps; ++k) {
    reference[k] = dyn.reference_authority(k);
    authority[n][k] = reference[k];
    for (std::size_t i = 0; i < n; ++i) {
      authority[i][k] = dyn.satellite_authority(i, k);
      if (!drift.empty()) drift[i][k] = dyn.satellite_drift(i, k);
    }
  }
  return CoupledDynamics(dyn.step_s(), steps, std::move(authority), std::move(reference), dyn.discretisation(),
                         std::move(drift));
}

}  // namespace

CommandSchedule anchored_feedback_schedule(const CoupledDynamics& dyn, const std::vector<PairState>& initial,
                                           const std::vector<double>& targets_rad, const FeedbackAnchor& anchor,
                                           const SwitchingFeedbackOptions& options,
                                           std::vector<PairState>* anchor_track, const CoupledDynamics* flown,
                                           const std::vector<double>* forward_curve_scale) {
  if (options.keep_order_gap_rad > 0.0) {
    throw InvalidArgument("anchored_feedback_schedule: keep_order_gap_rad must be 0 (no keep-order guard with the anchor)");
  }
  const std::size_t n = dyn.satellite_count();
  if (initial.size() != n || targets_rad.size() != n) {
    throw InvalidArgument("anchored_feedback_schedule: " + std::to_string(initial.size()) + " states and " +
                          std::to_string(targets_rad.size()) + " targets for " + std::to_string(n) + " satellites");
  }
  const CoupledDynamics frame = anchor_frame(dyn);
  const std::optional<CoupledDynamics> flown_frame =
      flown ? std::optional<CoupledDynamics>(anchor_frame(*flown)) : std::nullopt;
  std::vector<PairState> x0;
  x0.reserve(n + 1);
  for (const PairState& s : initial) {
    x0.push_back({s.theta_rad + anchor.reference_error_rad, s.theta_dot_rad_s + anchor.reference_rate_rad_s});
  }
  x0.push_back({anchor.reference_error_rad, anchor.reference_rate_rad_s});
  std::vector<double> targets = targets_rad;
  targets.push_back(0.0);
  std::vector<double> scales;
  if (forward_curve_scale) {
    scales = *forward_curve_scale;
    scales.push_back(1.0);  // the reference's own
  }
  CommandSchedule in_frame = feedback_schedule(frame, x0, targets, options, flown_frame ? &*flown_frame : nullptr,
                                               forward_curve_scale ? &scales : nullptr);
  if (anchor_track) *anchor_track = (flown_frame ? *flown_frame : frame).propagate(x0, in_frame).pairs[n];
  CommandSchedule out;
  out.reference = std::move(in_frame.satellites[n]);
  in_frame.satellites.pop_back();
  out.satellites = std::move(in_frame.satellites);
  return out;
}

}  // namespace dragfleet::command_gen
