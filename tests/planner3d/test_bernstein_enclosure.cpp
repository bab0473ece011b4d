// Bernstein enclosures of the collocation polynomials (planner3d/bernstein_enclosure.hpp) and the path-bound rows
// the transcription builds from them.
// 1. The coefficient matrix against closed forms (Farouki, CAGD 29 (2012), Sec. 2: B_k^n sum to one, the identity
//    s = sum_k (k/n) B_k^n(s), s^n = B_n^n(s)) and against a direct evaluation of the Bernstein form at the support
//    points (an independent code path), for LGR supports of 2 ... 11 points and pieces inside and beside them.
// 2. The enclosure property (convex hull): every value of the polynomial on its piece lies within the coefficients.
// 3. A problem that exhibits the overshoot: the minimum-time double integrator with a speed limit, x'' = u,
//    |u| <= 1, |x'| <= 1/2, from rest at 0 to rest at 1. The fastest admissible motion accelerates at the limit,
//    coasts at the speed limit and brakes at the limit (no admissible speed profile lies above that trapezoid):
//    t_f = 1/2 + 3/2 + 1/2 = 5/2 with the junctions at t = 1/2 and t = 2 (Bryson & Ho, Applied Optimal Control,
//    Ch. 3, state-variable inequality constraints). With the speed bound at the
//    nodes only and the junctions inside mesh intervals, the collocated speed polynomial bulges past 1/2 between the
//    nodes; with the enclosure rows (PathBoundEnforcement::kNodeGaps, and rate_state_of for x' = v) neither the speed
//    polynomial nor the derivative of the position polynomial leaves 1/2 anywhere, and t_f stays >= 5/2 up to the
//    discretisation (checked against the closed form).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "astro/core/errors.hpp"
#include "planner3d/bernstein_enclosure.hpp"
#include "planner3d/collocation_solver.hpp"
#include "planner3d/lgr.hpp"
#include "tests/planner3d/double_integrator_problem.hpp"

namespace dragfleet::planner3d {
namespace {

double binomial(int n, int k) {
  double b = 1.0;
  for (int j = 1; j <= k; ++j) b = b * (n - k + j) / j;
  return b;
}

/// Bernstein basis on [a, b] evaluated directly: B_k^n((t - a) / (b - a)).
double bernstein_basis(int n, int k, double a, double b, double t) {
  const double s = (t - a) / (b - a);
  return binomial(n, k) * std::pow(s, k) * std::pow(1.0 - s, n - k);
}

TEST(BernsteinEnclosure, CoefficientMatrixReproducesClosedForms) {
  for (int n = 1; n <= 10; ++n) {
    const Eigen::VectorXd support = lgr_state_support(n);  // n + 1 points: degree n
    for (const auto& [a, b] : {std::pair{-1.0, 1.0}, std::pair{support(0), support(1)}, std::pair{0.2, 0.9}}) {
      const Eigen::MatrixXd m = bernstein_coefficient_matrix(support, a, b);
      ASSERT_EQ(m.rows(), n + 1);
      // p = 1: every coefficient is 1 (partition of unity).
      EXPECT_LT((m.rowwise().sum().array() - 1.0).abs().maxCoeff(), 1e-12) << n;
      // p(t) = t: c_k = a + (b - a) k / n.
      const Eigen::VectorXd c1 = m * support;
      for (int k = 0; k <= n; ++k) EXPECT_NEAR(c1(k), a + (b - a) * k / n, 1e-12) << n << " " << k;
      // p(t) = ((t - a) / (b - a))^n: c = e_n (to rounding relative to the data: on a short gap the support values
      // far outside it are large).
      Eigen::VectorXd y(n + 1);
      for (int j = 0; j <= n; ++j) y(j) = std::pow((support(j) - a) / (b - a), n);
      const Eigen::VectorXd cn = m * y;
      const double tol = 1e-13 * (1.0 + y.cwiseAbs().maxCoeff());
      for (int k = 0; k <= n; ++k) EXPECT_NEAR(cn(k), k == n ? 1.0 : 0.0, tol) << n << " " << k;
    }
  }
  EXPECT_THROW(bernstein_coefficient_matrix(Eigen::Vector2d(0.0, 0.0), -1.0, 1.0), InvalidArgument);
  EXPECT_THROW(bernstein_coefficient_matrix(Eigen::Vector2d(0.0, 1.0), 1.0, -1.0), InvalidArgument);
}

TEST(BernsteinEnclosure, CoefficientsMatchADirectEvaluationAndEncloseThePolynomial) {
  // Random node values (the transcription's direction: node values -> coefficients on a gap between nodes); the
  // Bernstein form evaluated directly from the coefficients must reproduce the Lagrange interpolant
  // (lagrange_interpolation_matrix, barycentric) on the gap, and stay within the coefficients' range there.
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (int n = 1; n <= 10; ++n) {
    const Eigen::VectorXd support = lgr_state_support(n);
    for (int g = 0; g < n; ++g) {
      const double a = support(g), b = support(g + 1);
      Eigen::VectorXd y(n + 1);
      for (int j = 0; j <= n; ++j) y(j) = value(rng);
      const Eigen::VectorXd c = bernstein_coefficient_matrix(support, a, b) * y;
      Eigen::VectorXd grid(101);
      for (int j = 0; j <= 100; ++j) grid(j) = a + (b - a) * j / 100.0;
      const Eigen::VectorXd lagrange = lagrange_interpolation_matrix(support, grid) * y;
      for (int j = 0; j <= 100; ++j) {
        double bern = 0.0;
        for (int k = 0; k <= n; ++k) bern += c(k) * bernstein_basis(n, k, a, b, grid(j));
        EXPECT_NEAR(bern, lagrange(j), 1e-12) << n << " gap " << g;
        EXPECT_LE(lagrange(j), c.maxCoeff() + 1e-13);
        EXPECT_GE(lagrange(j), c.minCoeff() - 1e-13);
      }
    }
  }
}

TEST(BernsteinEnclosure, PolynomialRangeOfATrajectory) {
  // One interval of 3 LGR points on t in [0, 2] (t_f = 2): state x(t) = 1 - (t - 1)^2 (max 1 at t = 1, between the
  // nodes), control u(t) = t - 1/2 (degree 1 through the LGR points, extrapolated to 3/2 at t_f).
  const Mesh mesh = Mesh::uniform(1, 3);
  const LgrTable& t = lgr_table(3);
  Eigen::MatrixXd xs(1, 4), us(1, 3);
  for (int j = 0; j < 4; ++j) xs(0, j) = 1.0 - std::pow(t.state_support(j), 2);  // tau = t - 1
  for (int j = 0; j < 3; ++j) us(0, j) = t.points(j) + 0.5;
  const CollocatedTrajectory traj(mesh, 2.0, {xs}, {us});
  const PolynomialRange rx = polynomial_range(traj, TrajectoryComponent::kState, 0, 20);
  EXPECT_NEAR(rx.sampled_max, 1.0, 1e-3);  // the grid comes close to the vertex
  EXPECT_LE(rx.sampled_max, 1.0 + 1e-15);
  EXPECT_GE(rx.enclosure_max, 1.0);         // a valid upper bound ...
  EXPECT_LT(rx.enclosure_max, 1.0 + 1e-3);  // ... that the subdivision makes tight
  EXPECT_NEAR(rx.sampled_min, 0.0, 1e-15);  // x(0) = 0 at the first node
  const PolynomialRange ru = polynomial_range(traj, TrajectoryComponent::kControl, 0, 20);
  EXPECT_NEAR(ru.sampled_min, -0.5, 1e-14);
  EXPECT_NEAR(ru.sampled_max, 1.5, 1e-14);    // the extrapolated end
  EXPECT_NEAR(ru.enclosure_max, 1.5, 1e-14);  // linear: the coefficients are the end values
  // d/dt x = -2 (t - 1): from 2 at t = 0 to -2 at t = 2.
  const PolynomialRange rd = polynomial_range(traj, TrajectoryComponent::kStateTimeRate, 0, 20);
  EXPECT_NEAR(rd.sampled_max, 2.0, 1e-13);
  EXPECT_NEAR(rd.sampled_min, -2.0, 1e-13);
  EXPECT_THROW(polynomial_range(traj, TrajectoryComponent::kState, 1, 20), InvalidArgument);
}

CollocationResult solve_speed_limited(bool enclose) {
  const test::DoubleIntegratorProblem p(0.5, enclose);  // x'' = u, |u| <= 1, |x'| <= 1/2 (file header)
  CollocationSettings s;
  s.initial_mesh = Mesh::uniform(3, 6);  // junctions at s = 0.2 and 0.8: inside the first and last interval
  s.refine = false;
  s.ipopt.tolerance = 1e-10;
  s.ipopt.constraint_tolerance = 1e-10;
  return solve_optimal_control(p, s);
}

TEST(BernsteinEnclosure, NodeBoundsAloneLetTheSpeedPolynomialOvershoot) {
  const CollocationResult r = solve_speed_limited(false);
  ASSERT_TRUE(succeeded(r.status)) << r.message;
  const PolynomialRange v = polynomial_range(r.trajectory, TrajectoryComponent::kState, 1, 40);
  const PolynomialRange xdot = polynomial_range(r.trajectory, TrajectoryComponent::kStateTimeRate, 0, 40);
  // The case is one that exhibits the defect the enclosures remove.
  EXPECT_GT(std::max(v.sampled_max, xdot.sampled_max), 0.5 * 1.005) << v.sampled_max << " " << xdot.sampled_max;
}

TEST(BernsteinEnclosure, EnclosureRowsKeepTheSpeedPolynomialsWithinTheBoundEverywhere) {
  const CollocationResult r = solve_speed_limited(true);
  ASSERT_TRUE(succeeded(r.status)) << r.message;
  // Speed polynomial, derivative of the position polynomial and the control: bounded on the whole trajectory.
  const PolynomialRange v = polynomial_range(r.trajectory, TrajectoryComponent::kState, 1, 40);
  const PolynomialRange xdot = polynomial_range(r.trajectory, TrajectoryComponent::kStateTimeRate, 0, 40);
  const PolynomialRange u = polynomial_range(r.trajectory, TrajectoryComponent::kControl, 0, 40);
  EXPECT_LE(v.enclosure_max, 0.5);
  EXPECT_GE(v.enclosure_min, -0.5);
  EXPECT_LE(xdot.enclosure_max, 0.5 + 1e-9);  // equal to the speed polynomial at the nodes up to the defects
  EXPECT_GE(xdot.enclosure_min, -0.5 - 1e-9);
  EXPECT_LE(u.enclosure_max, 1.0);
  EXPECT_GE(u.enclosure_min, -1.0);
  // The speed limit costs time: t_f no shorter than the closed form 5/2 (the polynomials cannot cut the corners),
  // and close to it on this coarse mesh.
  EXPECT_GE(r.trajectory.final_time(), 2.5 - 1e-6);
  EXPECT_LT(r.trajectory.final_time(), 2.5 * 1.02);
  EXPECT_LT(r.max_scaled_defect, 1e-8);
}

}  // namespace
}  // namespace dragfleet::planner3d
