#pragma once
// Traub's maneuver as an OptimalControlProblem (Traub Sec. 3.2, Eq. 30-42):
//   state Eq. 32 (traub_dynamics.hpp), controls u_C, u_D;
//   cost Eq. 39: J = -a_C(t_f) (maximise the chief's final mean semi-major axis);
//   path constraints Eq. 40-42 as bounds: psi in [-psi_max, psi_max], psi' in [-psi'_max, psi'_max],
//   |u| <= T_w,max; t_f in [t_f,min, t_f,max];
//   boundary: x(0) fixed (chief mean elements, delta E_0 from the initial formation by Eq. 20-25, psi = psi' = 0);
//   psi = psi' = 0 at t_f; the final relative state from the target formation, delta E(t_f) = g(fp_f, E_C(t_f))
//   (Eq. 20-25 on the free final chief state, six event constraints); final chief state free.
// Scaling (Traub Sec. 3.2.4 multiplies the translational states except delta a and a_C by R_E): here every state
// is offset by its initial value and divided by a scale in "metre-equivalents" (angles times R_E), chosen so that
// the NLP variables change by O(1..100) over a maneuver; defects are in those units.
#include <Eigen/Core>
#include <memory>
#include <optional>

#include "astro/relative/formation_parameters.hpp"
#include "planner3d/collocated_trajectory.hpp"
#include "planner3d/optimal_control_problem.hpp"
#include "planner3d/traub_dynamics.hpp"

namespace dragfleet::planner3d {

struct TraubManeuverSpec {
  TraubModel model;
  astro::NsVector<double> chief_initial;         //!< mean (a, lambda, i, q1, q2, Omega) at t = 0
  astro::FormationParameters initial_formation;  //!< at t = 0
  astro::FormationParameters final_formation;    //!< required at t_f
  double tf_min_s = 0.0, tf_max_s = 0.0, tf_guess_s = 0.0;
  double psi_max_rad = 0.5 * astro::constants::kPi;              //!< Eq. 40 (symmetric)
  double psi_dot_max_rad_s = 0.1 * astro::constants::kDegToRad;  //!< Eq. 41 (symmetric)
  double chief_torque_max_n_m = 23e-6;                           //!< Eq. 42, Astrofein RW1
  double deputy_torque_max_n_m = 23e-6;
  /// Re-planning from a measured state (controller/formation_replan): when set, x(0) is this 16-state (delta E, E_C,
  /// yaw and yaw rate in force) instead of initial_formation with zero yaw; its E_C must equal chief_initial.
  std::optional<Eigen::Matrix<double, 16, 1>> initial_state;
  /// Warm start: the guess is this trajectory from its time guess_offset_s on (t in the new problem = t -
  /// guess_offset_s), its orbital states shifted by (1 - s) (x(0) - guess(offset)) so that the guess starts at x(0)
  /// and ends where the trajectory ends (s = t / t_f,guess); controls from the trajectory. Without it: the plant with
  /// zero yaw and zero torque from x(0).
  std::shared_ptr<const CollocatedTrajectory> guess_trajectory;
  double guess_offset_s = 0.0;
  /// Half-width of the terminal box on delta E(t_f) - g(fp_f, E_C(t_f)) in metre-equivalents (delta a in m, the
  /// angles times a_C(0)); 0: the terminal formation is an equality (Traub's event constraints).
  double terminal_tolerance_m = 0.0;
  /// Throws InvalidArgument (naming the value) for inverted or non-positive bounds, non-finite values, missing fits.
  void validate() const;
};

class TraubManeuverProblem final : public OptimalControlProblem {
 public:
  /// Validates the spec and integrates the guess trajectory (plant with psi = 0 over t_f,guess, RK4 at 20 s).
  explicit TraubManeuverProblem(TraubManeuverSpec spec);

  const TraubManeuverSpec& spec() const { return spec_; }
  const Eigen::Matrix<double, 16, 1>& initial_state() const { return x0_; }
  /// delta E required at t_f for a final chief state (Eq. 20-25).
  astro::NsVector<double> target_element_differences(const astro::NsVector<double>& chief_final) const;

  int state_dim() const override { return traub_index::kStateDim; }
  int control_dim() const override { return traub_index::kControlDim; }
  void dynamics(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) const override;
  void dynamics_jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                         Eigen::MatrixXd& jac) const override;
  MatrixXb dynamics_sparsity() const override;
  bool has_dynamics_hessian() const override { return true; }
  void dynamics_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd& weights,
                        Eigen::MatrixXd& hess) const override;
  MatrixXb dynamics_hessian_sparsity() const override;

  OcpBounds bounds() const override;
  OcpScaling scaling() const override;
  Eigen::VectorXd error_scale() const override;

  int event_dim() const override { return 6; }
  void events(const Eigen::VectorXd& x0, const Eigen::VectorXd& xf, double tf, Eigen::VectorXd& e) const override;
  void events_jacobian(const Eigen::VectorXd& x0, const Eigen::VectorXd& xf, double tf,
                       Eigen::MatrixXd& jac) const override;
  MatrixXb events_sparsity() const override;
  void event_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;

  double objective(const Eigen::VectorXd& x0, const Eigen::VectorXd& xf, double tf) const override;
  void objective_gradient(const Eigen::VectorXd& x0, const Eigen::VectorXd& xf, double tf,
                          Eigen::VectorXd& grad) const override;
  void boundary_hessian(const Eigen::VectorXd& x0, const Eigen::VectorXd& xf, double tf, double sigma,
                        const Eigen::VectorXd& mu, Eigen::MatrixXd& hess) const override;
  MatrixXb boundary_hessian_sparsity() const override;

  /// Eq. 40-42 must hold along the whole trajectory, not only at the collocation points. The yaw-rate bound (Eq. 41)
  /// is the one the optimum rides (the slews run at the limit), so it is enclosed on every gap between nodes, for the
  /// psi' polynomial and for the time derivative of the psi polynomial (rate_state_of); the yaw
  /// (Eq. 40) and torque (Eq. 42) bounds stay far from active in Traub's cases and are enclosed per interval (fewer
  /// rows, same guarantee).
  PathBoundEnforcement state_bound_enforcement(int state) const override {
    if (state == traub_index::kPsiDotC || state == traub_index::kPsiDotD) return PathBoundEnforcement::kNodeGaps;
    if (state == traub_index::kPsiC || state == traub_index::kPsiD) return PathBoundEnforcement::kInterval;
    return PathBoundEnforcement::kNodes;
  }
  PathBoundEnforcement control_bound_enforcement(int /*control*/) const override {
    return PathBoundEnforcement::kInterval;
  }
  /// psi' = psi_dot (Eq. 38): the rate of the yaw profile that the satellites fly (the psi polynomial) obeys Eq. 41
  /// too.
  int rate_state_of(int state) const override {
    if (state == traub_index::kPsiC) return traub_index::kPsiDotC;
    if (state == traub_index::kPsiD) return traub_index::kPsiDotD;
    return -1;
  }

  double guess_final_time() const override { return spec_.tf_guess_s; }
  void guess(double s, Eigen::VectorXd& x, Eigen::VectorXd& u) const override;

 private:
  TraubManeuverSpec spec_;
  Eigen::Matrix<double, 16, 1> x0_;
  std::vector<Eigen::Matrix<double, 16, 1>> guess_states_;  // equally spaced over [0, tf_guess]
  std::vector<Eigen::Vector2d> guess_controls_;             // same times (empty: zero torque)
};

}  // namespace dragfleet::planner3d
