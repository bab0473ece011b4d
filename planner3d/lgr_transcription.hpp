#pragma once
// Transcription of an OptimalControlProblem into a sparse NLP by Legendre-Gauss-Radau collocation on a mesh
// (Garg et al., Automatica 46 (2010); Patterson & Rao, GPOPS-II, ACM TOMS 41 (2014), Sec. 3). This class only
// BUILDS the mathematical program and reconstructs trajectories from its variables; solving is elsewhere
// (ipopt_adapter.hpp, collocation_solver.hpp) - the separation of Drake's DirectCollocation.
//
// Variables (all scaled, see optimal_control_problem.hpp), ordered point by point: for collocation point c the
// state z_c (nx) then the control v_c (nu); after the last collocation point the final state z_P (nx); last t_f.
// The state support of interval k is its N_k collocation points plus the first point of interval k+1 (continuity
// by shared variables). Constraints: for every collocation point c of interval k, in z units,
//     sum_j D^k_ij z_{p_j} - h_k(t_f) f(x_c, u_c) ./ x_scale = 0,     h_k = t_f (s_k - s_{k-1}) / 2,
// then the event constraints e(x_0, x_P, t_f) ./ event_scale, then the path-bound enclosure rows: for every state
// and control whose bounds the problem asks to enforce between the nodes (PathBoundEnforcement) and every interval,
// the Bernstein coefficients c = M y of its polynomial on each piece (the whole interval or each gap between nodes;
// bernstein_enclosure.hpp), bounded like the variable, without the coefficients that are node values themselves;
// likewise for the polynomial through the collocation-point values of every state named by rate_state_of (the time
// derivative of its kinematic partner's polynomial).
// Path bounds become variable bounds (the initial and final state bounds intersected with them at the first and
// last point).
// Objective phi / objective_scale.
// Jacobian and Hessian structures are computed once in the constructor; the dynamics and their derivatives are
// evaluated once per new point (cached on the bytes of x).
#include <Eigen/Core>
#include <vector>

#include "planner3d/collocated_trajectory.hpp"
#include "planner3d/mesh.hpp"
#include "planner3d/nonlinear_program.hpp"
#include "planner3d/optimal_control_problem.hpp"

namespace dragfleet::planner3d {

class LgrTranscription final : public NonlinearProgram {
 public:
  /// Validates the mesh and the problem's bounds and scaling sizes (InvalidArgument naming the defect). The
  /// problem must outlive the transcription. The initial point is the problem's guess.
  LgrTranscription(const OptimalControlProblem& problem, Mesh mesh);

  /// Initial point from the problem's guess function / by interpolating a previous trajectory (another mesh).
  void set_guess_from_problem();
  void set_guess(const CollocatedTrajectory& previous);
  void set_initial_point(const Eigen::VectorXd& z);

  /// Multipliers for a warm start on this mesh from a solution of the same problem on another mesh (`from`), by the
  /// costate mapping of LGR collocation (Garg et al., Automatica 46 (2010), and Comput. Optim. Appl. 49 (2011)
  /// Sec. 4: the defect multiplier of collocation point i is w_i lambda(t_i), w_i the LGR weight of its interval,
  /// independent of the interval length). The costate lambda(t) = Lambda_i / w_i and the path-bound "force
  /// density" nu(t) = (z_U - z_L + enclosure-row terms)_i / (w_i ds_k / 2) of every state and control are
  /// interpolated linearly in time between the old collocation points and weighted back on this mesh; event and
  /// final-point multipliers are copied; the enclosure rows start at zero (their force sits on the node bounds).
  void map_multipliers(const LgrTranscription& from, const Eigen::VectorXd& lambda, const Eigen::VectorXd& z_lower,
                       const Eigen::VectorXd& z_upper, Eigen::VectorXd& lambda_out, Eigen::VectorXd& z_lower_out,
                       Eigen::VectorXd& z_upper_out) const;

  // NonlinearProgram.
  int num_variables() const override { return n_vars_; }
  int num_constraints() const override { return n_cons_; }
  void variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void constraint_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  Eigen::VectorXd initial_point() const override { return z0_; }
  double objective(const double* z) override;
  void objective_gradient(const double* z, double* gradient) override;
  void constraints(const double* z, double* g) override;
  const SparsityPattern& jacobian_structure() const override { return jac_structure_; }
  void jacobian_values(const double* z, double* values) override;
  bool has_hessian() const override { return problem_.has_dynamics_hessian(); }
  const SparsityPattern& hessian_structure() const override { return hess_structure_; }
  void hessian_values(const double* z, double sigma, const double* lambda, double* values) override;
  std::vector<int> nonlinear_variables() const override;

  /// The trajectory the variables define (unscaled).
  CollocatedTrajectory trajectory(const Eigen::VectorXd& z) const;
  /// Max over collocation points of |defect| per state, in state units per unit tau (unscaled).
  Eigen::VectorXd max_defects(const Eigen::VectorXd& z) const;
  /// Max over all defect rows in z units (what Ipopt's constraint tolerance sees).
  double max_scaled_defect(const Eigen::VectorXd& z) const;

  const Mesh& mesh() const { return mesh_; }
  int state_variable(int point) const { return point * (nx_ + nu_); }
  int control_variable(int collocation_point) const { return collocation_point * (nx_ + nu_) + nx_; }
  int final_time_variable() const { return n_vars_ - 1; }
  int collocation_points() const { return n_coll_; }

 private:
  struct IntervalInfo {
    int n = 0;                           // LGR points
    int first = 0;                       // first collocation (= state point) index
    double ds = 0.0;                     // s_k - s_{k-1}
    const Eigen::MatrixXd* d = nullptr;  // N x (N+1)
  };

  void build_structures();
  void build_enclosures();
  /// Normalised time s of collocation point c, its LGR weight on [-1, 1] and its interval length ds.
  void collocation_point_info(int c, double& s, double& weight, double& ds) const;
  void unscale_point(const double* z, int point, bool with_control, Eigen::VectorXd& x, Eigen::VectorXd& u) const;
  void evaluate_dynamics(const double* z, bool with_jacobian);
  void fill_jacobian(double* values, bool structure_only);
  void fill_hessian(const double* z, double sigma, const double* lambda, double* values, bool structure_only);
  void boundary_arguments(const double* z, Eigen::VectorXd& x0, Eigen::VectorXd& xf, double& tf) const;
  int boundary_variable(int b) const;  // (x0, xf, tf) index -> NLP variable

  const OptimalControlProblem& problem_;
  Mesh mesh_;
  int nx_ = 0, nu_ = 0, ne_ = 0;
  int n_coll_ = 0, n_points_ = 0, n_vars_ = 0, n_cons_ = 0;
  std::vector<IntervalInfo> intervals_;
  std::vector<int> interval_of_point_;  // collocation point -> interval
  /// Enclosure rows of one state or control on one interval: rows = coefficients x polynomial values.
  struct EnclosureBlock {
    int first = 0;  // first collocation point of the interval
    bool control = false;
    int index = 0;  // state or control index
    Eigen::MatrixXd rows;
    double lower = 0.0, upper = 0.0;  // scaled bounds of every row
  };
  int enclosure_variable(const EnclosureBlock& b, int j) const {
    return b.control ? control_variable(b.first + j) + b.index : state_variable(b.first + j) + b.index;
  }
  std::vector<EnclosureBlock> enclosures_;
  int n_enclosure_ = 0;  // enclosure rows
  OcpBounds bounds_;
  OcpScaling scaling_;
  Eigen::VectorXd control_scale_full_;  // (x_scale, u_scale)
  MatrixXb f_sparsity_, f_hess_sparsity_, e_sparsity_, b_hess_sparsity_;
  Eigen::VectorXd event_lower_, event_upper_;
  Eigen::VectorXd z0_;

  SparsityPattern jac_structure_, hess_structure_;

  // Evaluation cache.
  std::vector<double> cache_x_f_, cache_x_j_;
  Eigen::MatrixXd f_values_;                // nx x C
  std::vector<Eigen::MatrixXd> jacobians_;  // per collocation point: nx x (nx + nu)
};

}  // namespace dragfleet::planner3d
