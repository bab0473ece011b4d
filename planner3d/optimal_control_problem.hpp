#pragma once
// A single-phase, autonomous optimal control problem in Mayer form, the input of the LGR transcription:
//     min phi(x(0), x(t_f), t_f)
//     s.t. dx/dt = f(x, u)                       on [0, t_f]
//          x_L <= x(t) <= x_U,  u_L <= u(t) <= u_U   (box path constraints)
//          x(0) in [x0_L, x0_U],  x(t_f) in [xf_L, xf_U],  t_f in [tf_L, tf_U]
//          e_L <= e(x(0), x(t_f), t_f) <= e_U     (event constraints)
// Derivatives are supplied by the problem (dense small blocks with a fixed sparsity pattern), so that the
// transcription assembles the sparse NLP Jacobian and Hessian once per evaluation without knowing the model.
// Scaling: every state is x = offset + scale * z with z the NLP variable (likewise u = scale_u * v, t_f = scale_t *
// w); defects are written in z units, events divided by their scale, the objective divided by its scale.
#include <Eigen/Core>
#include <vector>

namespace dragfleet::planner3d {

using MatrixXb = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>;

/// How a finite path bound of a state or control is imposed by the transcription. At the collocation points it is
/// always a variable bound; between them the polynomial can bulge past it (an optimiser riding a bound exploits
/// that: a faster slew than the limit). The two enclosing modes add linear rows that bound every Bernstein
/// coefficient of the polynomial (bernstein_enclosure.hpp), which makes the bound hold on the WHOLE polynomial:
enum class PathBoundEnforcement {
  kNodes,     //!< at the collocation points only
  kInterval,  //!< coefficients on each whole mesh interval (few rows; the polynomial can touch the bound only at
              //!< the interval ends or where it is constant: for bounds that are not expected to be active)
  kNodeGaps,  //!< coefficients on every gap between consecutive nodes (the bound can be reached at every node: for
              //!< bounds that the optimum rides)
};

struct OcpBounds {
  Eigen::VectorXd x_lower, x_upper;    //!< path bounds on the state
  Eigen::VectorXd u_lower, u_upper;    //!< path bounds on the control
  Eigen::VectorXd x0_lower, x0_upper;  //!< initial state (equal bounds fix it)
  Eigen::VectorXd xf_lower, xf_upper;  //!< final state
  double tf_lower = 0.0, tf_upper = 0.0;
};

struct OcpScaling {
  Eigen::VectorXd x_offset, x_scale;  //!< x = x_offset + x_scale .* z
  Eigen::VectorXd u_scale;            //!< u = u_scale .* v
  double tf_scale = 1.0;              //!< t_f = tf_scale * w
  double objective_scale = 1.0;       //!< NLP objective = phi / objective_scale
  Eigen::VectorXd event_scale;        //!< NLP event rows = e / event_scale
};

class OptimalControlProblem {
 public:
  virtual ~OptimalControlProblem() = default;

  virtual int state_dim() const = 0;
  virtual int control_dim() const = 0;

  /// f(x, u) [state units per second].
  virtual void dynamics(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) const = 0;
  /// f and its Jacobian [df/dx, df/du] (nx x (nx + nu)).
  virtual void dynamics_jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                                 Eigen::MatrixXd& jac) const = 0;
  /// Entries of [df/dx, df/du] that may be nonzero (queried once).
  virtual MatrixXb dynamics_sparsity() const {
    return MatrixXb::Constant(state_dim(), state_dim() + control_dim(), true);
  }
  /// Hessian of sum_r w_r f_r(x, u) with respect to (x, u), full symmetric (nx + nu) square, if available.
  virtual bool has_dynamics_hessian() const { return false; }
  virtual void dynamics_hessian(const Eigen::VectorXd& /*x*/, const Eigen::VectorXd& /*u*/,
                                const Eigen::VectorXd& /*weights*/, Eigen::MatrixXd& hess) const {
    hess.setZero(state_dim() + control_dim(), state_dim() + control_dim());
  }
  /// Entries of that Hessian that may be nonzero (symmetric; queried once).
  virtual MatrixXb dynamics_hessian_sparsity() const {
    const int n = state_dim() + control_dim();
    return MatrixXb::Constant(n, n, true);
  }

  virtual OcpBounds bounds() const = 0;
  virtual OcpScaling scaling() const {
    OcpScaling s;
    s.x_offset = Eigen::VectorXd::Zero(state_dim());
    s.x_scale = Eigen::VectorXd::Ones(state_dim());
    s.u_scale = Eigen::VectorXd::Ones(control_dim());
    s.event_scale = Eigen::VectorXd::Ones(event_dim());
    return s;
  }

  /// Event constraints e(x0, xf, tf) and their bounds; Jacobian with respect to (x0, xf, tf): ne x (2 nx + 1).
  virtual int event_dim() const { return 0; }
  virtual void events(const Eigen::VectorXd& /*x0*/, const Eigen::VectorXd& /*xf*/, double /*tf*/,
                      Eigen::VectorXd& e) const {
    e.resize(0);
  }
  virtual void events_jacobian(const Eigen::VectorXd& /*x0*/, const Eigen::VectorXd& /*xf*/, double /*tf*/,
                               Eigen::MatrixXd& jac) const {
    jac.resize(0, 2 * state_dim() + 1);
  }
  virtual MatrixXb events_sparsity() const { return MatrixXb::Constant(event_dim(), 2 * state_dim() + 1, true); }
  virtual void event_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
    lower.resize(0);
    upper.resize(0);
  }

  /// Mayer cost phi(x0, xf, tf) and its gradient with respect to (x0, xf, tf) (2 nx + 1 entries).
  virtual double objective(const Eigen::VectorXd& x0, const Eigen::VectorXd& xf, double tf) const = 0;
  virtual void objective_gradient(const Eigen::VectorXd& x0, const Eigen::VectorXd& xf, double tf,
                                  Eigen::VectorXd& grad) const = 0;

  /// Hessian of sigma phi + sum_k mu_k e_k with respect to (x0, xf, tf), full symmetric (2 nx + 1) square, and
  /// which entries may be nonzero (queried once). Default: linear boundary functions.
  virtual void boundary_hessian(const Eigen::VectorXd& /*x0*/, const Eigen::VectorXd& /*xf*/, double /*tf*/,
                                double /*sigma*/, const Eigen::VectorXd& /*mu*/, Eigen::MatrixXd& hess) const {
    hess.setZero(2 * state_dim() + 1, 2 * state_dim() + 1);
  }
  virtual MatrixXb boundary_hessian_sparsity() const {
    return MatrixXb::Constant(2 * state_dim() + 1, 2 * state_dim() + 1, false);
  }

  /// Initial guess: t_f, and x, u at the normalised time s = t / t_f in [0, 1].
  virtual double guess_final_time() const = 0;
  virtual void guess(double s, Eigen::VectorXd& x, Eigen::VectorXd& u) const = 0;

  /// Where the finite path bounds of a state / a control are imposed (see PathBoundEnforcement); default: at the
  /// collocation points only.
  virtual PathBoundEnforcement state_bound_enforcement(int /*state*/) const { return PathBoundEnforcement::kNodes; }
  virtual PathBoundEnforcement control_bound_enforcement(int /*control*/) const { return PathBoundEnforcement::kNodes; }
  /// For a kinematic pair dx_r/dt = x_s in the dynamics (exactly): s, else -1. The time derivative of the state
  /// polynomial of x_r is then, by the collocation conditions, the polynomial through the values of x_s at the N_k
  /// collocation points of each interval (degree N_k - 1, extrapolated to the interval end), a different polynomial
  /// from x_s's own state polynomial (degree N_k); x_s's bound enforcement is applied to it as well, so that the x_r
  /// profile itself changes no faster than x_s's bounds allow.
  virtual int rate_state_of(int /*state*/) const { return -1; }

  /// Per-state size of an acceptable local error for mesh refinement (same units as x); default: x_scale.
  virtual Eigen::VectorXd error_scale() const { return scaling().x_scale; }
};

}  // namespace dragfleet::planner3d
