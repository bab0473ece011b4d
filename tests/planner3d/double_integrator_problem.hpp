#pragma once
// The minimum-time double integrator x'' = u, |u| <= 1, from rest at 0 to rest at 1, shared by the transcription
// tests (test_double_integrator.cpp: bang-bang, t_f = 2, Bryson & Ho Sec. 7.3) and the path-bound tests
// (test_bernstein_enclosure.cpp: with the speed limit |x'| <= 1/2 and, optionally, the Bernstein enclosures of
// the speed and of the position's rate, t_f = 3).
#include <Eigen/Dense>

#include "planner3d/optimal_control_problem.hpp"

namespace dragfleet::planner3d::test {

class DoubleIntegratorProblem final : public OptimalControlProblem {
 public:
  /// `max_speed`: bound on x' (10: effectively none); `enclose`: bound x' between the nodes (kNodeGaps), u per
  /// interval and the rate of the x polynomial by Bernstein enclosures instead of at the nodes only.
  explicit DoubleIntegratorProblem(double max_speed = 10.0, bool enclose = false)
      : max_speed_(max_speed), enclose_(enclose) {}
  int state_dim() const override { return 2; }
  int control_dim() const override { return 1; }
  void dynamics(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) const override {
    f.resize(2);
    f << x(1), u(0);
  }
  void dynamics_jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                         Eigen::MatrixXd& jac) const override {
    dynamics(x, u, f);
    jac.setZero(2, 3);
    jac(0, 1) = 1.0;
    jac(1, 2) = 1.0;
  }
  MatrixXb dynamics_sparsity() const override {
    MatrixXb s = MatrixXb::Constant(2, 3, false);
    s(0, 1) = s(1, 2) = true;
    return s;
  }
  bool has_dynamics_hessian() const override { return true; }
  MatrixXb dynamics_hessian_sparsity() const override { return MatrixXb::Constant(3, 3, false); }
  OcpBounds bounds() const override {
    OcpBounds b;
    b.x_lower = Eigen::Vector2d(-10.0, -max_speed_);
    b.x_upper = Eigen::Vector2d(10.0, max_speed_);
    b.u_lower = Eigen::VectorXd::Constant(1, -1.0);
    b.u_upper = Eigen::VectorXd::Constant(1, 1.0);
    b.x0_lower = b.x0_upper = Eigen::Vector2d(0.0, 0.0);
    b.xf_lower = b.xf_upper = Eigen::Vector2d(1.0, 0.0);
    b.tf_lower = 0.1;
    b.tf_upper = 10.0;
    return b;
  }
  PathBoundEnforcement state_bound_enforcement(int state) const override {
    return enclose_ && state == 1 ? PathBoundEnforcement::kNodeGaps : PathBoundEnforcement::kNodes;
  }
  PathBoundEnforcement control_bound_enforcement(int /*control*/) const override {
    return enclose_ ? PathBoundEnforcement::kInterval : PathBoundEnforcement::kNodes;
  }
  int rate_state_of(int state) const override { return enclose_ && state == 0 ? 1 : -1; }
  double objective(const Eigen::VectorXd&, const Eigen::VectorXd&, double tf) const override { return tf; }
  void objective_gradient(const Eigen::VectorXd&, const Eigen::VectorXd&, double, Eigen::VectorXd& g) const override {
    g.setZero(5);
    g(4) = 1.0;
  }
  double guess_final_time() const override { return 3.0; }
  void guess(double s, Eigen::VectorXd& x, Eigen::VectorXd& u) const override {
    x = Eigen::Vector2d(s, 0.3);
    u = Eigen::VectorXd::Zero(1);
  }
  Eigen::VectorXd error_scale() const override { return Eigen::Vector2d::Ones(); }

 private:
  double max_speed_;
  bool enclose_;
};

}  // namespace dragfleet::planner3d::test
