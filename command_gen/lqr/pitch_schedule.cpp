#include "command_gen/lqr/pitch_schedule.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "astro/core/errors.hpp"
#include "command_gen/lqr/lqr_validation.hpp"

namespace dragfleet::command_gen::lqr {

namespace {

/// Spectral radius of the sampled closed loop x_{k+1} = (A_d - B_d K) x_k of Eq. 18 held over h (SI):
/// A_d = [1 -P0 h; 0 1], B_d = [-P0 b h^2/2; b h].
double sampled_spectral_radius(const LqrController& c, double h) {
  const double p0 = c.plant().p0_rad_per_m_s;
  const double b = c.plant().b_m2_per_s;
  Eigen::Matrix2d ad;
  ad << 1.0, -p0 * h, 0.0, 1.0;
  const Eigen::Vector2d bd(-0.5 * p0 * b * h * h, b * h);
  const Eigen::RowVector2d k(c.gain().k1_per_m_rad(), c.gain().k2_per_m2());
  const Eigen::Matrix2d phi = ad - bd * k;
  return Eigen::EigenSolver<Eigen::Matrix2d>(phi, false).eigenvalues().cwiseAbs().maxCoeff();
}

/// Largest stable hold, by bisection on the spectral radius (for the error message only).
double largest_stable_step(const LqrController& c, double unstable_h) {
  double lo = 0.0, hi = unstable_h;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sampled_spectral_radius(c, mid) < 1.0 ? lo : hi) = mid;
  }
  return lo;
}

/// Cut points closer than this to a hold's ends or to each other are merged [s] (blackouts are timed to the second).
constexpr double kMinPieceS = 1e-6;

/// One satellite's blackouts as their union: sorted, disjoint, non-empty intervals (a boundary of one blackout
/// inside another changes nothing, so it is not a cut).
std::vector<PitchBlackout> union_of(std::vector<PitchBlackout> v) {
  std::erase_if(v, [](const PitchBlackout& b) { return !(b.start_s < b.end_s); });
  std::sort(v.begin(), v.end(), [](const PitchBlackout& x, const PitchBlackout& y) { return x.start_s < y.start_s; });
  std::vector<PitchBlackout> out;
  for (const PitchBlackout& b : v) {
    if (!out.empty() && b.start_s <= out.back().end_s) {
      out.back().end_s = std::max(out.back().end_s, b.end_s);
    } else {
      out.push_back(b);
    }
  }
  return out;
}

/// t in the union (half-open intervals), by binary search.
bool in_union(const std::vector<PitchBlackout>& u, double t) {
  auto it = std::upper_bound(u.begin(), u.end(), t, [](double x, const PitchBlackout& b) { return x < b.start_s; });
  return it != u.begin() && t < std::prev(it)->end_s;
}

/// The union boundaries of both satellites strictly inside (t0, t1), sorted, at least kMinPieceS apart and from
/// the ends.
std::vector<double> cuts_inside(const std::vector<PitchBlackout>& chaser, const std::vector<PitchBlackout>& target,
                                double t0, double t1) {
  std::vector<double> cuts;
  for (const auto* u : {&chaser, &target}) {
    auto it = std::upper_bound(u->begin(), u->end(), t0, [](double x, const PitchBlackout& b) { return x < b.end_s; });
    for (; it != u->end() && it->start_s < t1; ++it) {
      for (double x : {it->start_s, it->end_s}) {
        if (x > t0 + kMinPieceS && x < t1 - kMinPieceS) cuts.push_back(x);
      }
    }
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<double> out;
  for (double x : cuts) {
    if (out.empty() || x - out.back() >= kMinPieceS) out.push_back(x);
  }
  return out;
}

void require_valid(const std::vector<PitchBlackout>& blackouts, const char* name) {
  for (const PitchBlackout& b : blackouts) {
    if (!std::isfinite(b.start_s) || !std::isfinite(b.end_s)) {
      throw InvalidArgument(std::string("lqr: a ") + name + " blackout has a non-finite end");
    }
  }
}

}  // namespace

bool in_blackout(const std::vector<PitchBlackout>& blackouts, double t_s) {
  return std::any_of(blackouts.begin(), blackouts.end(),
                     [t_s](const PitchBlackout& b) { return b.start_s <= t_s && t_s < b.end_s; });
}

PitchSchedule plan_pitch_schedule(const LqrController& controller, const MeanRelativeState& estimate,
                                  const PitchScheduleOptions& options) {
  detail::require_finite(estimate.delta_theta_rad, "estimate.delta_theta_rad");
  detail::require_finite(estimate.delta_a_m, "estimate.delta_a_m");
  detail::require_positive(options.horizon_s, "horizon_s");
  detail::require_positive(options.step_s, "step_s");
  const double steps_real = std::ceil(options.horizon_s / options.step_s * (1.0 - 1e-12));
  if (!(steps_real + 1.0 <= static_cast<double>(kMaxScheduleSamples))) {
    std::ostringstream os;
    os << "lqr: horizon_s / step_s = " << options.horizon_s / options.step_s << " exceeds the limit of "
       << kMaxScheduleSamples << " samples";
    throw InvalidArgument(os.str());
  }
  const auto steps = static_cast<std::size_t>(steps_real);

  PitchSchedule out;
  out.sampled_spectral_radius = sampled_spectral_radius(controller, options.step_s);
  if (!(out.sampled_spectral_radius < 1.0)) {
    std::ostringstream os;
    os.precision(6);
    os << "lqr: step_s = " << options.step_s << " s makes the sampled closed loop unstable (spectral radius "
       << out.sampled_spectral_radius << "); the largest stable hold at these gains is "
       << largest_stable_step(controller, options.step_s) << " s";
    throw InvalidArgument(os.str());
  }

  std::optional<DragGeometry> truth_geometry;
  if (options.truth) {
    truth_geometry = make_drag_geometry(controller.config().geometry, options.truth->cd);
    detail::require_non_negative(options.truth->densities.rho_chaser_kg_m3, "truth rho_chaser_kg_m3");
    detail::require_non_negative(options.truth->densities.rho_target_kg_m3, "truth rho_target_kg_m3");
  }

  require_valid(options.chaser_blackouts, "chaser");
  require_valid(options.target_blackouts, "target");
  const std::vector<PitchBlackout> blocked_c = union_of(options.chaser_blackouts);
  const std::vector<PitchBlackout> blocked_t = union_of(options.target_blackouts);
  const bool any_blackout = !blocked_c.empty() || !blocked_t.empty();

  out.samples.reserve(steps + 1);
  MeanRelativeState w = estimate;
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = (k == steps) ? options.horizon_s : static_cast<double>(k) * options.step_s;
    const double t_next = (k + 1 >= steps) ? options.horizon_s : static_cast<double>(k + 1) * options.step_s;
    const PitchCommand cmd = controller.command(w);
    // The hold [t, t_next) in pieces between the blackout boundaries inside it (one piece without blackouts).
    std::vector<double> starts{t};
    if (any_blackout && k < steps) {
      const std::vector<double> cuts = cuts_inside(blocked_c, blocked_t, t, t_next);
      starts.insert(starts.end(), cuts.begin(), cuts.end());
    }
    for (std::size_t p = 0; p < starts.size(); ++p) {
      PitchScheduleSample s;
      s.t_s = starts[p];
      s.hold_start = p == 0;
      // A piece is inside or outside each union throughout (boundaries within kMinPieceS of its ends were not
      // cut): its midpoint says which (the last sample, at the horizon, has no piece: its instant).
      const double end = p + 1 < starts.size() ? starts[p + 1] : t_next;
      const double at = k < steps ? 0.5 * (s.t_s + end) : s.t_s;
      s.chaser_blackout = in_union(blocked_c, at);
      s.target_blackout = in_union(blocked_t, at);
      s.beta_chaser_rad = s.chaser_blackout ? kBlackoutPitchRad : cmd.beta_chaser_rad;
      s.beta_target_rad = s.target_blackout ? kBlackoutPitchRad : cmd.beta_target_rad;
      s.state = w;
      s.nu_desired_per_m = cmd.nu_desired_per_m;
      if (truth_geometry) {
        s.nu_applied_per_m = input_from_pitch(*truth_geometry, options.truth->densities, s.beta_chaser_rad,
                                              s.beta_target_rad);
      } else if (s.chaser_blackout || s.target_blackout) {
        s.nu_applied_per_m = input_from_pitch(controller.nominal_geometry(), controller.config().densities,
                                              s.beta_chaser_rad, s.beta_target_rad);
      } else {
        s.nu_applied_per_m = cmd.nu_applied_per_m;
      }
      s.saturation = cmd.saturation;
      out.samples.push_back(s);
      if (k < steps) w = controller.plant().propagate_held_input(w, s.nu_applied_per_m, end - s.t_s);
    }
  }
  return out;
}

std::optional<double> settling_time_s(const PitchSchedule& schedule, double radius_normalised) {
  detail::require_non_negative(radius_normalised, "radius_normalised");
  std::optional<double> t;
  for (auto it = schedule.samples.rbegin(); it != schedule.samples.rend(); ++it) {
    if (normalised_norm(it->state) > radius_normalised) break;
    t = it->t_s;
  }
  return t;
}

std::optional<double> first_entry_time_s(const PitchSchedule& schedule, double radius_normalised) {
  detail::require_non_negative(radius_normalised, "radius_normalised");
  for (const PitchScheduleSample& s : schedule.samples) {
    if (normalised_norm(s.state) <= radius_normalised) return s.t_s;
  }
  return std::nullopt;
}

}  // namespace dragfleet::command_gen::lqr
