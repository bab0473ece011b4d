// The transcription and the Ipopt adapter on problems with known answers.
// 1. Minimum-time double integrator x'' = u, |u| <= 1, from rest at 0 to rest at 1: Pontryagin gives bang-bang
//    u = +1 on [0, 1), -1 on (1, 2], t_f = 2 (Bryson & Ho, Applied Optimal Control, Sec. 7.3; the known-answer test
//    of Drake's DirectCollocation). With a mesh break at the switch (even number of equal intervals) LGR is exact;
//    with the switch inside an interval the ph refinement must drive t_f towards 2.
// 2. The NLP Jacobian and Hessian of a nonlinear problem (van der Pol oscillator with an event and a free final
//    time) against central finite differences of the NLP functions: an independent code path through the same NLP.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "astro/core/errors.hpp"
#include "planner3d/collocation_error.hpp"
#include "planner3d/collocation_solver.hpp"
#include "planner3d/lgr_transcription.hpp"
#include "tests/planner3d/double_integrator_problem.hpp"

namespace dragfleet::planner3d {
namespace {

using MinTimeDoubleIntegrator = test::DoubleIntegratorProblem;

CollocationSettings settings_with(Mesh mesh, bool refine) {
  CollocationSettings s;
  s.initial_mesh = std::move(mesh);
  s.refine = refine;
  s.ipopt.tolerance = 1e-10;
  s.ipopt.constraint_tolerance = 1e-10;
  s.ipopt_refined = s.ipopt;
  s.refinement.tolerance = 1e-7;
  s.refinement.min_points = 3;
  s.refinement.max_points = 8;
  s.refinement.max_iterations = 8;
  return s;
}

TEST(DoubleIntegrator, MinimumTimeIsTwoWithBangBang) {
  const MinTimeDoubleIntegrator p;
  const CollocationResult r = solve_optimal_control(p, settings_with(Mesh::uniform(4, 5), false));
  ASSERT_TRUE(succeeded(r.status)) << r.message;
  EXPECT_NEAR(r.trajectory.final_time(), 2.0, 1e-8);
  const std::vector<double> t = r.trajectory.collocation_times();
  const Eigen::MatrixXd u = r.trajectory.collocation_controls();
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(u(0, static_cast<Eigen::Index>(i)), t[i] < 1.0 - 1e-6 ? 1.0 : -1.0, 1e-6) << "t = " << t[i];
  }
  // Closed-form state: x = t^2/2 before the switch, 1 - (2 - t)^2 / 2 after.
  for (double tt : {0.3, 0.9, 1.4, 1.95}) {
    const double x = tt < 1.0 ? 0.5 * tt * tt : 1.0 - 0.5 * (2.0 - tt) * (2.0 - tt);
    EXPECT_NEAR(r.trajectory.state(tt)(0), x, 1e-7) << tt;
  }
  EXPECT_LT(r.max_scaled_defect, 1e-8);
  EXPECT_LT(r.max_interval_error, 1e-8);
}

TEST(DoubleIntegrator, MeshRefinementLocatesTheSwitch) {
  // Three intervals: the switch at t = 1 (s = 0.5) lies inside the middle interval; the polynomial control cannot
  // jump there, the error estimate flags that interval and h-refinement splits it until the error tolerance holds.
  const MinTimeDoubleIntegrator p;
  const CollocationResult coarse = solve_optimal_control(p, settings_with(Mesh::uniform(3, 4), false));
  ASSERT_TRUE(succeeded(coarse.status)) << coarse.message;
  const std::vector<double> e = estimate_interval_errors(p, coarse.trajectory);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_GT(e[1], 10.0 * std::max(e[0], e[2]));  // the switching interval dominates

  const CollocationResult fine = solve_optimal_control(p, settings_with(Mesh::uniform(3, 4), true));
  ASSERT_TRUE(succeeded(fine.status)) << fine.message;
  ASSERT_GE(fine.history.size(), 2u);
  EXPECT_GT(fine.trajectory.mesh().intervals(), 3);
  EXPECT_LT(std::abs(fine.trajectory.final_time() - 2.0), std::abs(coarse.trajectory.final_time() - 2.0));
  EXPECT_NEAR(fine.trajectory.final_time(), 2.0, 2e-3);
}

/// van der Pol with control and a free final time, a terminal event x1(tf)^2 + x2(tf)^2 = 0.25 and a nonlinear
/// objective: exercises every nonlinear term of the transcription for the derivative checks; with the path-bound
/// enclosure rows of every kind (x2 on every node gap, also as the derivative of x1 since x1' = x2; u per interval).
class VanDerPol final : public OptimalControlProblem {
 public:
  PathBoundEnforcement state_bound_enforcement(int state) const override {
    return state == 1 ? PathBoundEnforcement::kNodeGaps : PathBoundEnforcement::kNodes;
  }
  PathBoundEnforcement control_bound_enforcement(int /*control*/) const override {
    return PathBoundEnforcement::kInterval;
  }
  int rate_state_of(int state) const override { return state == 0 ? 1 : -1; }
  int state_dim() const override { return 2; }
  int control_dim() const override { return 1; }
  void dynamics(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) const override {
    f.resize(2);
    f << x(1), -x(0) + x(1) * (1.0 - x(0) * x(0)) + u(0) + 0.3 * u(0) * u(0) * x(0);
  }
  void dynamics_jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                         Eigen::MatrixXd& jac) const override {
    dynamics(x, u, f);
    jac.setZero(2, 3);
    jac(0, 1) = 1.0;
    jac(1, 0) = -1.0 - 2.0 * x(0) * x(1) + 0.3 * u(0) * u(0);
    jac(1, 1) = 1.0 - x(0) * x(0);
    jac(1, 2) = 1.0 + 0.6 * u(0) * x(0);
  }
  bool has_dynamics_hessian() const override { return true; }
  void dynamics_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd& w,
                        Eigen::MatrixXd& h) const override {
    h.setZero(3, 3);
    h(0, 0) = w(1) * (-2.0 * x(1));
    h(0, 1) = h(1, 0) = w(1) * (-2.0 * x(0));
    h(0, 2) = h(2, 0) = w(1) * 0.6 * u(0);
    h(2, 2) = w(1) * 0.6 * x(0);
  }
  OcpBounds bounds() const override {
    OcpBounds b;
    b.x_lower = Eigen::Vector2d(-5.0, -5.0);
    b.x_upper = Eigen::Vector2d(5.0, 5.0);
    b.u_lower = Eigen::VectorXd::Constant(1, -1.0);
    b.u_upper = Eigen::VectorXd::Constant(1, 1.0);
    b.x0_lower = b.x0_upper = Eigen::Vector2d(1.0, 0.0);
    b.xf_lower = Eigen::Vector2d(-5.0, -5.0);
    b.xf_upper = Eigen::Vector2d(5.0, 5.0);
    b.tf_lower = 0.5;
    b.tf_upper = 5.0;
    return b;
  }
  OcpScaling scaling() const override {
    OcpScaling s;
    s.x_offset = Eigen::Vector2d(0.1, -0.2);
    s.x_scale = Eigen::Vector2d(2.0, 0.5);
    s.u_scale = Eigen::VectorXd::Constant(1, 0.7);
    s.tf_scale = 1.3;
    s.objective_scale = 3.0;
    s.event_scale = Eigen::VectorXd::Constant(1, 0.4);
    return s;
  }
  int event_dim() const override { return 1; }
  void events(const Eigen::VectorXd&, const Eigen::VectorXd& xf, double, Eigen::VectorXd& e) const override {
    e = Eigen::VectorXd::Constant(1, xf.squaredNorm());
  }
  void events_jacobian(const Eigen::VectorXd&, const Eigen::VectorXd& xf, double, Eigen::MatrixXd& j) const override {
    j.setZero(1, 5);
    j(0, 2) = 2.0 * xf(0);
    j(0, 3) = 2.0 * xf(1);
  }
  void event_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override {
    lo = hi = Eigen::VectorXd::Constant(1, 0.25);
  }
  double objective(const Eigen::VectorXd& x0, const Eigen::VectorXd& xf, double tf) const override {
    return tf * tf + xf(0) * x0(1) + std::sin(xf(1));
  }
  void objective_gradient(const Eigen::VectorXd& x0, const Eigen::VectorXd& xf, double tf,
                          Eigen::VectorXd& g) const override {
    g.setZero(5);
    g(1) = xf(0);
    g(2) = x0(1);
    g(3) = std::cos(xf(1));
    g(4) = 2.0 * tf;
  }
  void boundary_hessian(const Eigen::VectorXd&, const Eigen::VectorXd& xf, double, double sigma,
                        const Eigen::VectorXd& mu, Eigen::MatrixXd& h) const override {
    h.setZero(5, 5);
    h(1, 2) = h(2, 1) = sigma;
    h(3, 3) = -sigma * std::sin(xf(1)) + 2.0 * mu(0);
    h(2, 2) = 2.0 * mu(0);
    h(4, 4) = 2.0 * sigma;
  }
  MatrixXb boundary_hessian_sparsity() const override { return MatrixXb::Constant(5, 5, true); }
  double guess_final_time() const override { return 2.0; }
  void guess(double s, Eigen::VectorXd& x, Eigen::VectorXd& u) const override {
    x = Eigen::Vector2d(std::cos(3.0 * s), -std::sin(2.0 * s));
    u = Eigen::VectorXd::Constant(1, 0.3 + s);
  }
};

Eigen::MatrixXd dense_jacobian(LgrTranscription& nlp, const Eigen::VectorXd& z) {
  Eigen::VectorXd v(nlp.jacobian_structure().size());
  nlp.jacobian_values(z.data(), v.data());
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(nlp.num_constraints(), nlp.num_variables());
  const SparsityPattern& s = nlp.jacobian_structure();
  for (Eigen::Index k = 0; k < v.size(); ++k) j(s.rows[k], s.cols[k]) += v(k);
  return j;
}

TEST(LgrTranscription, JacobianMatchesFiniteDifferences) {
  const VanDerPol p;
  Mesh mesh = Mesh::with_breaks({0.0, 0.3, 0.45, 1.0}, 3);
  mesh.points = {3, 5, 2};
  LgrTranscription nlp(p, mesh);
  // Rows: defects 2 x 10, one event, and the enclosures (bernstein_enclosure.hpp) per interval with N points:
  // x2 on N gaps of its degree-N polynomial, N - 1 inner coefficients each; the derivative of x1 (degree N - 1
  // through the LGR points) on the same gaps, (N - 1)(N - 2) inner coefficients plus N - 1 on the last gap, whose
  // end is no node; u on [-1, 1], N - 1 coefficients past the first.
  int enclosure_rows = 0;
  for (int n : mesh.points) enclosure_rows += n * (n - 1) + (n - 1) * (n - 1) + (n - 1);
  EXPECT_EQ(nlp.num_constraints(), 2 * 10 + 1 + enclosure_rows);
  const Eigen::VectorXd z = nlp.initial_point();
  const Eigen::MatrixXd j = dense_jacobian(nlp, z);
  const double h = 1e-6;
  Eigen::VectorXd gp(nlp.num_constraints()), gm(nlp.num_constraints());
  double worst = 0.0;
  for (int v = 0; v < nlp.num_variables(); ++v) {
    Eigen::VectorXd zp = z, zm = z;
    zp(v) += h;
    zm(v) -= h;
    nlp.constraints(zp.data(), gp.data());
    nlp.constraints(zm.data(), gm.data());
    const Eigen::VectorXd fd = (gp - gm) / (2.0 * h);
    worst = std::max(worst, (fd - j.col(v)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-7);
  // The objective gradient too.
  Eigen::VectorXd g(nlp.num_variables());
  nlp.objective_gradient(z.data(), g.data());
  for (int v = 0; v < nlp.num_variables(); ++v) {
    Eigen::VectorXd zp = z, zm = z;
    zp(v) += h;
    zm(v) -= h;
    EXPECT_NEAR((nlp.objective(zp.data()) - nlp.objective(zm.data())) / (2.0 * h), g(v), 1e-7) << v;
  }
}

TEST(LgrTranscription, HessianMatchesFiniteDifferencesOfTheLagrangianGradient) {
  const VanDerPol p;
  LgrTranscription nlp(p, Mesh::uniform(3, 4));
  const Eigen::VectorXd z = nlp.initial_point();
  Eigen::VectorXd lambda(nlp.num_constraints());
  for (int i = 0; i < lambda.size(); ++i) lambda(i) = std::sin(1.0 + i);
  const double sigma = 0.7;
  auto lagrangian_gradient = [&](const Eigen::VectorXd& zz) {
    Eigen::VectorXd g(nlp.num_variables());
    nlp.objective_gradient(zz.data(), g.data());
    return Eigen::VectorXd(sigma * g + dense_jacobian(nlp, zz).transpose() * lambda);
  };
  Eigen::VectorXd hv(nlp.hessian_structure().size());
  nlp.hessian_values(z.data(), sigma, lambda.data(), hv.data());
  Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(nlp.num_variables(), nlp.num_variables());
  for (Eigen::Index k = 0; k < hv.size(); ++k) {
    const int r = nlp.hessian_structure().rows[k], c = nlp.hessian_structure().cols[k];
    ASSERT_GE(r, c);
    hess(r, c) += hv(k);
    if (r != c) hess(c, r) += hv(k);
  }
  const double h = 1e-6;
  double worst = 0.0;
  for (int v = 0; v < nlp.num_variables(); ++v) {
    Eigen::VectorXd zp = z, zm = z;
    zp(v) += h;
    zm(v) -= h;
    const Eigen::VectorXd fd = (lagrangian_gradient(zp) - lagrangian_gradient(zm)) / (2.0 * h);
    worst = std::max(worst, (fd - hess.col(v)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(LgrTranscription, SolvesTheNonlinearProblemAndReportsDefects) {
  const VanDerPol p;
  CollocationSettings s = settings_with(Mesh::uniform(6, 6), true);
  s.refinement.tolerance = 1e-6;
  const CollocationResult r = solve_optimal_control(p, s);
  ASSERT_TRUE(succeeded(r.status)) << r.message;
  const Eigen::VectorXd xf = r.trajectory.state(r.trajectory.final_time());
  EXPECT_NEAR(xf.squaredNorm(), 0.25, 1e-8);
  EXPECT_LT(r.max_scaled_defect, 1e-8);
}

TEST(LgrTranscription, MappedMultipliersMatchTheSolutionOnTheOtherMesh) {
  // The costate mapping (Garg et al. 2010/2011: defect multiplier = LGR weight x costate) is mesh independent: the
  // multipliers of the van der Pol solution on one mesh, mapped to another mesh, agree with the multipliers Ipopt
  // finds on that other mesh (an independent solve), and a warm start from them converges to the same solution.
  const VanDerPol p;
  IpoptSettings ip;
  ip.tolerance = 1e-10;
  ip.constraint_tolerance = 1e-10;
  LgrTranscription a(p, Mesh::uniform(6, 6));
  const NlpSolution sa = solve_with_ipopt(a, ip);
  ASSERT_TRUE(succeeded(sa.status)) << sa.message;
  Mesh mb = Mesh::with_breaks({0.0, 0.1, 0.25, 0.3, 0.5, 0.65, 0.8, 0.9, 1.0}, 5);
  mb.points = {5, 6, 4, 5, 7, 5, 4, 6};
  LgrTranscription b(p, mb);
  b.set_guess(a.trajectory(sa.x));
  const NlpSolution sb = solve_with_ipopt(b, ip);
  ASSERT_TRUE(succeeded(sb.status)) << sb.message;
  Eigen::VectorXd lambda, zl, zu;
  b.map_multipliers(a, sa.lambda, sa.z_lower, sa.z_upper, lambda, zl, zu);
  ASSERT_EQ(lambda.size(), b.num_constraints());
  ASSERT_EQ(zl.size(), b.num_variables());
  const int defects = 2 * b.collocation_points();
  const double scale = sb.lambda.head(defects).cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 1e-3);
  EXPECT_LT((lambda.head(defects) - sb.lambda.head(defects)).cwiseAbs().maxCoeff(), 1e-2 * scale);
  // The event multiplier: the two meshes' solutions themselves differ at the 1e-2 level there.
  EXPECT_NEAR(lambda(defects), sb.lambda(defects), 1e-2 * std::abs(sb.lambda(defects)));
  // Warm start on mesh b from the mapped multipliers: same solution.
  NlpWarmStart warm{zl, zu, lambda};
  IpoptSettings iw = ip;
  iw.adaptive_mu = false;
  iw.mu_init = 1e-8;
  const NlpSolution sw = solve_with_ipopt(b, iw, nullptr, nullptr, &warm);
  ASSERT_TRUE(succeeded(sw.status)) << sw.message;
  EXPECT_NEAR(sw.objective, sb.objective, 1e-8);
}

class CancelAtFirstIteration final : public CollocationObserver {
 public:
  explicit CancelAtFirstIteration(std::atomic<bool>& flag) : flag_(flag) {}
  void on_iteration(const IterationProgress& p) override {
    ++calls;
    if (p.iteration >= 1) flag_ = true;
  }
  int calls = 0;

 private:
  std::atomic<bool>& flag_;
};

TEST(IpoptAdapter, CancellationStopsTheSolve) {
  const MinTimeDoubleIntegrator p;
  std::atomic<bool> cancel{false};
  CancelAtFirstIteration obs(cancel);
  const CollocationResult r = solve_optimal_control(p, settings_with(Mesh::uniform(4, 5), true), &obs, &cancel);
  EXPECT_EQ(r.status, NlpStatus::kCancelled);
  EXPECT_LE(obs.calls, 3);
}

/// A problem whose dynamics throw at some point: Ipopt must see a failed evaluation, not an exception.
class ThrowingProblem final : public OptimalControlProblem {
 public:
  int state_dim() const override { return 1; }
  int control_dim() const override { return 1; }
  void dynamics(const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd&) const override {
    throw NumericalError("model failed on purpose");
  }
  void dynamics_jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                         Eigen::MatrixXd&) const override {
    dynamics(x, u, f);
  }
  OcpBounds bounds() const override {
    OcpBounds b;
    b.x_lower = b.x0_lower = b.xf_lower = Eigen::VectorXd::Constant(1, -1.0);
    b.x_upper = b.x0_upper = b.xf_upper = Eigen::VectorXd::Constant(1, 1.0);
    b.u_lower = Eigen::VectorXd::Constant(1, -1.0);
    b.u_upper = Eigen::VectorXd::Constant(1, 1.0);
    b.tf_lower = b.tf_upper = 1.0;
    return b;
  }
  double objective(const Eigen::VectorXd&, const Eigen::VectorXd&, double) const override { return 0.0; }
  void objective_gradient(const Eigen::VectorXd&, const Eigen::VectorXd&, double, Eigen::VectorXd& g) const override {
    g.setZero(3);
  }
  double guess_final_time() const override { return 1.0; }
  void guess(double, Eigen::VectorXd& x, Eigen::VectorXd& u) const override {
    x = Eigen::VectorXd::Zero(1);
    u = Eigen::VectorXd::Zero(1);
  }
};

TEST(IpoptAdapter, EvaluationFailureIsAStatusNotAnException) {
  const ThrowingProblem p;
  CollocationSettings s = settings_with(Mesh::uniform(2, 3), false);
  s.ipopt.hessian = HessianMode::kLimitedMemory;
  CollocationResult r;
  EXPECT_NO_THROW(r = solve_optimal_control(p, s));
  EXPECT_FALSE(succeeded(r.status));
  EXPECT_NE(r.message.find("model failed on purpose"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace dragfleet::planner3d
