#include "planner3d/bernstein_enclosure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "astro/core/errors.hpp"
#include "planner3d/lgr.hpp"

namespace dragfleet::planner3d {

Eigen::MatrixXd bernstein_coefficient_matrix(const Eigen::VectorXd& support, double a, double b) {
  const Eigen::Index m = support.size();
  if (m < 1) throw InvalidArgument("bernstein_coefficient_matrix: no support points");
  if (!(b > a) || !std::isfinite(a) || !std::isfinite(b)) {
    throw InvalidArgument("bernstein_coefficient_matrix: need a < b, got [" + std::to_string(a) + ", " +
                          std::to_string(b) + "]");
  }
  Eigen::MatrixXd out(m, m);
  std::vector<double> q, r;
  for (Eigen::Index j = 0; j < m; ++j) {
    // Lagrange basis L_j = prod_{i != j} (t - s_i) / (s_j - s_i), built factor by factor in Bernstein form on [a, b].
    q.assign(1, 1.0);
    for (Eigen::Index i = 0; i < m; ++i) {
      if (i == j) continue;
      const double d = support(j) - support(i);
      if (d == 0.0) throw InvalidArgument("bernstein_coefficient_matrix: support points must be distinct");
      const double alpha = (a - support(i)) / d;  // the factor at s = 0 (t = a)
      const double beta = (b - support(i)) / d;   // and at s = 1 (t = b)
      const std::size_t deg = q.size() - 1;
      r.assign(deg + 2, 0.0);
      for (std::size_t k = 0; k <= deg + 1; ++k) {
        double v = 0.0;
        if (k <= deg) v += alpha * static_cast<double>(deg + 1 - k) * q[k];
        if (k >= 1) v += beta * static_cast<double>(k) * q[k - 1];
        r[k] = v / static_cast<double>(deg + 1);
      }
      q.swap(r);
    }
    for (Eigen::Index k = 0; k < m; ++k) out(k, j) = q[static_cast<std::size_t>(k)];
  }
  return out;
}

PolynomialRange polynomial_range(const CollocatedTrajectory& trajectory, TrajectoryComponent component, int index,
                                 int min_pieces_per_interval) {
  if (min_pieces_per_interval < 1) {
    throw InvalidArgument("polynomial_range: min_pieces_per_interval must be >= 1, got " +
                          std::to_string(min_pieces_per_interval));
  }
  const int dim = component == TrajectoryComponent::kControl ? trajectory.control_dim() : trajectory.state_dim();
  if (index < 0 || index >= dim) {
    throw InvalidArgument("polynomial_range: component index " + std::to_string(index) + " outside [0, " +
                          std::to_string(dim) + ")");
  }
  const Mesh& mesh = trajectory.mesh();
  PolynomialRange out;
  out.sampled_min = out.enclosure_min = std::numeric_limits<double>::infinity();
  out.sampled_max = out.enclosure_max = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < mesh.intervals(); ++k) {
    const LgrTable& t = lgr_table(mesh.points[k]);
    const int n = t.n;
    // The polynomial of this interval by its values at its own support points.
    Eigen::VectorXd support, values;
    switch (component) {
      case TrajectoryComponent::kState:
        support = t.state_support;
        values = trajectory.interval_states()[k].row(index).transpose();
        break;
      case TrajectoryComponent::kControl:
        support = t.points;
        values = trajectory.interval_controls()[k].row(index).transpose();
        break;
      case TrajectoryComponent::kStateTimeRate: {
        // The derivative (degree n - 1) by its exact values at the n LGR points, D y, times dtau/dt.
        const double dtau_dt = 2.0 / (trajectory.final_time() * (mesh.breaks[k + 1] - mesh.breaks[k]));
        support = t.points;
        values = dtau_dt * (t.differentiation * trajectory.interval_states()[k].row(index).transpose());
        break;
      }
    }
    const int pieces_per_gap = (min_pieces_per_interval + n - 1) / n;
    const Eigen::VectorXd& breaks = t.state_support;  // -1 = tau_1 < ... < tau_N < +1
    for (int g = 0; g < n; ++g) {
      for (int p = 0; p < pieces_per_gap; ++p) {
        const double lo = breaks(g) + (breaks(g + 1) - breaks(g)) * p / pieces_per_gap;
        const double hi = p + 1 == pieces_per_gap ? breaks(g + 1)
                                                  : breaks(g) + (breaks(g + 1) - breaks(g)) * (p + 1) / pieces_per_gap;
        const Eigen::VectorXd c = bernstein_coefficient_matrix(support, lo, hi) * values;
        out.enclosure_min = std::min(out.enclosure_min, c.minCoeff());
        out.enclosure_max = std::max(out.enclosure_max, c.maxCoeff());
        for (const double v : {c(0), c(c.size() - 1)}) {
          out.sampled_min = std::min(out.sampled_min, v);
          out.sampled_max = std::max(out.sampled_max, v);
        }
        out.samples += (g == 0 && p == 0) ? 2 : 1;
      }
    }
  }
  return out;
}

}  // namespace dragfleet::planner3d
