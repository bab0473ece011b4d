#include "controller/close_approach_screen.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <boost/math/tools/minima.hpp>

#include "astro/core/errors.hpp"

namespace dragfleet::controller {

namespace {

/// Brent's bracket tolerance: 2^-40 of the bracket (a 600 s bracket to < 1 ms).
constexpr int kBrentBits = 40;
constexpr std::uintmax_t kBrentMaxIterations = 200;

/// Cubic Hermite interpolation on [a, b] of position (from positions and velocities) and velocity (its derivative).
astro::CartesianState hermite(const astro::CartesianState& a, const astro::CartesianState& b, const astro::Epoch& t) {
  const double h = b.epoch - a.epoch;
  const double s = (t - a.epoch) / h;
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = (6 * s2 - 6 * s) / h, d10 = 3 * s2 - 4 * s + 1, d01 = (-6 * s2 + 6 * s) / h, d11 = 3 * s2 - 2 * s;
  astro::CartesianState out = a;
  out.epoch = t;
  out.r_eci_m = h00 * a.r_eci_m + h10 * h * a.v_eci_m_s + h01 * b.r_eci_m + h11 * h * b.v_eci_m_s;
  out.v_eci_m_s = d00 * a.r_eci_m + d10 * a.v_eci_m_s + d01 * b.r_eci_m + d11 * b.v_eci_m_s;
  return out;
}

/// The sample interval [k, k+1] that holds t (the last one at the end).
std::size_t interval_of(const std::vector<astro::CartesianState>& s, const astro::Epoch& t) {
  const auto it = std::upper_bound(s.begin(), s.end(), t, [](const astro::Epoch& e, const auto& x) { return e < x.epoch; });
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - s.begin() - 1));
  return std::min(k, s.size() - 2);
}

CloseApproach approach_of(const SampledTrajectory& first, const SampledTrajectory& second,
                          const astro::CartesianState& a, const astro::CartesianState& b, const astro::Epoch& t) {
  const astro::Vec3 d = b.r_eci_m - a.r_eci_m;
  const astro::Vec3 radial = a.r_eci_m.normalized();
  const astro::Vec3 cross = a.r_eci_m.cross(a.v_eci_m_s).normalized();
  const astro::Vec3 along = cross.cross(radial);
  CloseApproach c;
  c.first_id = first.id;
  c.second_id = second.id;
  c.epoch = t;
  c.distance_m = d.norm();
  c.radial_m = d.dot(radial);
  c.along_track_m = d.dot(along);
  c.cross_track_m = d.dot(cross);
  c.relative_speed_m_s = (b.v_eci_m_s - a.v_eci_m_s).norm();
  return c;
}

CloseApproach approach_at(const SampledTrajectory& first, const SampledTrajectory& second, const astro::Epoch& t) {
  return approach_of(first, second, interpolate_state(first, t), interpolate_state(second, t), t);
}

/// At sample k the Hermite interpolant is the sample itself to the bit (s = 0: weights 1, 0, 0, 0 and
/// derivative weights 0, 1, 0, 0; the last sample s = (t_k - t_{k-1}) / h = 1 exactly: 0, 0, 1, 0 and 0, 0, 0, 1),
/// so the samples are read directly.
CloseApproach approach_at_sample(const SampledTrajectory& first, const SampledTrajectory& second, std::size_t k) {
  return approach_of(first, second, first.states[k], second.states[k], first.states[k].epoch);
}

/// The pair's local minima of the distance: brackets from the samples, each refined by Brent's method.
std::vector<CloseApproach> pair_minima(const SampledTrajectory& a, const SampledTrajectory& b, double prune_m) {
  const std::size_t n = a.states.size();
  std::vector<double> dist(n), along(n);
  double max_speed = 0.0, max_step = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const CloseApproach c = approach_at_sample(a, b, k);
    dist[k] = c.distance_m;
    along[k] = c.along_track_m;
    max_speed = std::max(max_speed, c.relative_speed_m_s);
    if (k > 0) max_step = std::max(max_step, a.states[k].epoch - a.states[k - 1].epoch);
  }
  // A bracket is worth refining when its closest sample is within the threshold plus what the pair can close in
  // one step at twice its largest sampled relative speed.
  const double reach_m = prune_m + 2.0 * max_speed * max_step;
  std::vector<std::pair<std::size_t, std::size_t>> brackets;
  for (std::size_t k = 0; k < n; ++k) {
    const bool local_min = (k == 0 || dist[k] <= dist[k - 1]) && (k + 1 == n || dist[k] <= dist[k + 1]);
    if (local_min && dist[k] < reach_m) brackets.emplace_back(k == 0 ? 0 : k - 1, std::min(k + 1, n - 1));
    if (k + 1 < n && (along[k] > 0.0) != (along[k + 1] > 0.0) && std::min(dist[k], dist[k + 1]) < reach_m) {
      brackets.emplace_back(k, k + 1);
    }
  }
  std::vector<CloseApproach> out;
  const astro::Epoch t0 = a.states.front().epoch;
  for (const auto& [lo, hi] : brackets) {
    const double x0 = a.states[lo].epoch - t0, x1 = a.states[hi].epoch - t0;
    auto f = [&](double x) { return approach_at(a, b, t0 + x).distance_m; };
    std::uintmax_t iterations = kBrentMaxIterations;
    const auto [x, fx] = boost::math::tools::brent_find_minima(f, x0, x1, kBrentBits, iterations);
    (void)fx;
    CloseApproach c = approach_at(a, b, t0 + x);
    // Brent's minimum of a bracket whose ends are lower (a monotone stretch) is one of those ends.
    for (std::size_t k : {lo, hi}) {
      if (dist[k] < c.distance_m) c = approach_at_sample(a, b, k);
    }
    const bool known = std::any_of(out.begin(), out.end(), [&](const CloseApproach& o) {
      return std::abs(o.epoch - c.epoch) < 1e-3;
    });
    if (!known) out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const auto& p, const auto& q) { return p.epoch < q.epoch; });
  return out;
}

}  // namespace

void CloseApproachOptions::validate() const {
  if (!(threshold_m > 0.0 && threshold_m < 1e8)) {
    throw InvalidArgument("close approach: threshold_m = " + std::to_string(threshold_m) + " must be in (0, 1e8)");
  }
  if (!(merge_gap_s >= 0.0 && merge_gap_s < 1e9)) {
    throw InvalidArgument("close approach: merge_gap_s = " + std::to_string(merge_gap_s) + " must be in [0, 1e9)");
  }
}

astro::CartesianState interpolate_state(const SampledTrajectory& trajectory, const astro::Epoch& t) {
  const auto& s = trajectory.states;
  if (s.size() < 2) throw InvalidArgument("close approach: '" + trajectory.id + "' has fewer than two samples");
  const std::size_t k = interval_of(s, t);
  return hermite(s[k], s[k + 1], t);
}

CloseApproachScreen screen_close_approaches(const std::vector<SampledTrajectory>& trajectories,
                                            const CloseApproachOptions& options, const std::vector<bool>* skip_pairs) {
  options.validate();
  CloseApproachScreen screen;
  screen.threshold_m = options.threshold_m;
  if (trajectories.empty()) return screen;
  const auto& ref = trajectories.front().states;
  for (const auto& t : trajectories) {
    if (t.states.size() < 2) throw InvalidArgument("close approach: '" + t.id + "' has fewer than two samples");
    if (t.states.size() != ref.size()) throw InvalidArgument("close approach: '" + t.id + "' is sampled differently");
    for (std::size_t k = 0; k < ref.size(); ++k) {
      if (t.states[k].epoch != ref[k].epoch) {
        throw InvalidArgument("close approach: '" + t.id + "' is sampled at other epochs than '" +
                              trajectories.front().id + "'");
      }
      if (k > 0 && !(t.states[k].epoch > t.states[k - 1].epoch)) {
        throw InvalidArgument("close approach: the samples of '" + t.id + "' are not ascending");
      }
    }
  }
  screen.from = ref.front().epoch;
  screen.to = ref.back().epoch;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    for (std::size_t j = i + 1; j < trajectories.size(); ++j) {
      if (skip_pairs && (*skip_pairs)[i * trajectories.size() + j]) continue;
      const std::vector<CloseApproach> minima = pair_minima(trajectories[i], trajectories[j], options.threshold_m);
      PairMinimum m{trajectories[i].id, trajectories[j].id, ref.front().epoch, std::numeric_limits<double>::infinity()};
      for (const auto& c : minima) {
        if (c.distance_m < m.distance_m) m.epoch = c.epoch, m.distance_m = c.distance_m;
      }
      if (minima.empty()) {  // nothing in reach of the threshold: the closest sample
        for (std::size_t k = 0; k < ref.size(); ++k) {
          const double d = approach_at_sample(trajectories[i], trajectories[j], k).distance_m;
          if (d < m.distance_m) m.epoch = ref[k].epoch, m.distance_m = d;
        }
      }
      screen.pair_minima.push_back(m);
      std::optional<CloseApproach> encounter;
      astro::Epoch last_below;
      for (const auto& c : minima) {
        if (!(c.distance_m < options.threshold_m)) continue;
        if (encounter && c.epoch - last_below <= options.merge_gap_s) {
          const int passes = encounter->passes + 1;
          if (c.distance_m < encounter->distance_m) encounter = c;
          encounter->passes = passes;
        } else {
          if (encounter) screen.approaches.push_back(*encounter);
          encounter = c;
        }
        last_below = c.epoch;
      }
      if (encounter) screen.approaches.push_back(*encounter);
    }
  }
  std::sort(screen.approaches.begin(), screen.approaches.end(),
            [](const auto& p, const auto& q) { return p.epoch < q.epoch; });
  return screen;
}

}  // namespace dragfleet::controller
