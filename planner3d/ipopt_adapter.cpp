#include "planner3d/ipopt_adapter.hpp"

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "astro/core/errors.hpp"

namespace dragfleet::planner3d {

namespace {

using Ipopt::Index;
using Ipopt::Number;

bool all_finite(const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

/// The TNLP: forwards every call to the NonlinearProgram, catches exceptions, polls the cancel flag.
class ProgramTnlp final : public Ipopt::TNLP {
 public:
  ProgramTnlp(NonlinearProgram& nlp, IterationObserver* observer, const std::atomic<bool>* cancel,
              const NlpWarmStart* warm, bool exact_hessian)
      : nlp_(nlp), observer_(observer), cancel_(cancel), warm_(warm), exact_hessian_(exact_hessian) {
    nonlinear_ = nlp_.nonlinear_variables();
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = nlp_.num_variables();
    m = nlp_.num_constraints();
    nnz_jac_g = static_cast<Index>(nlp_.jacobian_structure().size());
    nnz_h_lag = exact_hessian_ ? static_cast<Index>(nlp_.hessian_structure().size()) : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    Eigen::VectorXd xl, xu, gl, gu;
    nlp_.variable_bounds(xl, xu);
    nlp_.constraint_bounds(gl, gu);
    if (xl.size() != n || xu.size() != n || gl.size() != m || gu.size() != m) return false;
    Eigen::Map<Eigen::VectorXd>(x_l, n) = xl;
    Eigen::Map<Eigen::VectorXd>(x_u, n) = xu;
    Eigen::Map<Eigen::VectorXd>(g_l, m) = gl;
    Eigen::Map<Eigen::VectorXd>(g_u, m) = gu;
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    if (init_x) {
      const Eigen::VectorXd x0 = nlp_.initial_point();
      if (x0.size() != n) return false;
      Eigen::Map<Eigen::VectorXd>(x, n) = x0;
    }
    if (init_z || init_lambda) {
      if (warm_ == nullptr || warm_->z_lower.size() != n || warm_->z_upper.size() != n || warm_->lambda.size() != m) {
        return false;
      }
      if (init_z) {
        Eigen::Map<Eigen::VectorXd>(z_L, n) = warm_->z_lower;
        Eigen::Map<Eigen::VectorXd>(z_U, n) = warm_->z_upper;
      }
      if (init_lambda) Eigen::Map<Eigen::VectorXd>(lambda, m) = warm_->lambda;
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool /*new_x*/, Number& obj_value) override {
    return guarded(
        [&] {
          obj_value = nlp_.objective(x);
          return std::isfinite(obj_value);
        },
        n);
  }

  bool eval_grad_f(Index n, const Number* x, bool /*new_x*/, Number* grad_f) override {
    return guarded(
        [&] {
          nlp_.objective_gradient(x, grad_f);
          return all_finite(grad_f, n);
        },
        n);
  }

  bool eval_g(Index n, const Number* x, bool /*new_x*/, Index m, Number* g) override {
    return guarded(
        [&] {
          nlp_.constraints(x, g);
          return all_finite(g, m);
        },
        n);
  }

  bool eval_jac_g(Index n, const Number* x, bool /*new_x*/, Index /*m*/, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override {
    const SparsityPattern& s = nlp_.jacobian_structure();
    if (static_cast<std::size_t>(nele_jac) != s.size()) return false;
    if (values == nullptr) {
      for (std::size_t k = 0; k < s.size(); ++k) {
        iRow[k] = s.rows[k];
        jCol[k] = s.cols[k];
      }
      return true;
    }
    return guarded(
        [&] {
          nlp_.jacobian_values(x, values);
          return all_finite(values, nele_jac);
        },
        n);
  }

  bool eval_h(Index n, const Number* x, bool /*new_x*/, Number obj_factor, Index /*m*/, const Number* lambda,
              bool /*new_lambda*/, Index nele_hess, Index* iRow, Index* jCol, Number* values) override {
    if (!exact_hessian_) return false;
    const SparsityPattern& s = nlp_.hessian_structure();
    if (static_cast<std::size_t>(nele_hess) != s.size()) return false;
    if (values == nullptr) {
      for (std::size_t k = 0; k < s.size(); ++k) {
        iRow[k] = s.rows[k];
        jCol[k] = s.cols[k];
      }
      return true;
    }
    return guarded(
        [&] {
          nlp_.hessian_values(x, obj_factor, lambda, values);
          return all_finite(values, nele_hess);
        },
        n);
  }

  Index get_number_of_nonlinear_variables() override {
    return nonlinear_.empty() ? -1 : static_cast<Index>(nonlinear_.size());
  }

  bool get_list_of_nonlinear_variables(Index num_nonlin_vars, Index* pos_nonlin_vars) override {
    if (static_cast<std::size_t>(num_nonlin_vars) != nonlinear_.size()) return false;
    for (std::size_t k = 0; k < nonlinear_.size(); ++k) pos_nonlin_vars[k] = nonlinear_[k];
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number* g, const Number* lambda, Number obj_value,
                         const Ipopt::IpoptData* /*ip_data*/, Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    final_status_ = status;
    if (x != nullptr) solution_.x = Eigen::Map<const Eigen::VectorXd>(x, n);
    if (z_L != nullptr) solution_.z_lower = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    if (z_U != nullptr) solution_.z_upper = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    if (g != nullptr) solution_.g = Eigen::Map<const Eigen::VectorXd>(g, m);
    if (lambda != nullptr) solution_.lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    solution_.objective = obj_value;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr, Number inf_du,
                             Number mu, Number /*d_norm*/, Number /*regularization_size*/, Number /*alpha_du*/,
                             Number /*alpha_pr*/, Index /*ls_trials*/, const Ipopt::IpoptData* /*ip_data*/,
                             Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    solution_.iterations = iter;
    solution_.primal_infeasibility = inf_pr;
    solution_.dual_infeasibility = inf_du;
    if (observer_ != nullptr) {
      IterationProgress p;
      p.iteration = iter;
      p.objective = obj_value;
      p.primal_infeasibility = inf_pr;
      p.dual_infeasibility = inf_du;
      p.mu = mu;
      p.restoration = mode == Ipopt::RestorationPhaseMode;
      try {
        observer_->on_iteration(p);
      } catch (...) {
        // An observer must not break the solve; its failure is ignored.
      }
    }
    return !(cancel_ != nullptr && cancel_->load(std::memory_order_relaxed));
  }

  NlpSolution& solution() { return solution_; }
  Ipopt::SolverReturn final_status() const { return final_status_; }
  const std::string& evaluation_error() const { return evaluation_error_; }

 private:
  template <class F>
  bool guarded(F&& f, Index /*n*/) {
    // A set cancel flag fails every further evaluation at once, so that Ipopt gives up within the current
    // iteration instead of finishing it (the status is reported as cancelled below).
    if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) return false;
    try {
      const bool ok = f();
      if (!ok && evaluation_error_.empty()) evaluation_error_ = "non-finite value in an NLP evaluation";
      return ok;
    } catch (const std::exception& e) {
      if (evaluation_error_.empty()) evaluation_error_ = e.what();
      return false;
    } catch (...) {
      if (evaluation_error_.empty()) evaluation_error_ = "unknown exception in an NLP evaluation";
      return false;
    }
  }

  NonlinearProgram& nlp_;
  IterationObserver* observer_;
  const std::atomic<bool>* cancel_;
  const NlpWarmStart* warm_;
  bool exact_hessian_;
  std::vector<int> nonlinear_;
  NlpSolution solution_;
  Ipopt::SolverReturn final_status_ = Ipopt::UNASSIGNED;
  std::string evaluation_error_;
};

}  // namespace

const char* to_string(NlpStatus status) {
  switch (status) {
    case NlpStatus::kOptimal:
      return "optimal";
    case NlpStatus::kAcceptable:
      return "acceptable";
    case NlpStatus::kInfeasible:
      return "infeasible";
    case NlpStatus::kMaxIterations:
      return "max_iterations";
    case NlpStatus::kTimeLimit:
      return "time_limit";
    case NlpStatus::kCancelled:
      return "cancelled";
    case NlpStatus::kEvaluationError:
      return "evaluation_error";
    case NlpStatus::kFailed:
      return "failed";
  }
  return "failed";
}

bool succeeded(NlpStatus status) { return status == NlpStatus::kOptimal || status == NlpStatus::kAcceptable; }

void IpoptSettings::validate() const {
  auto positive = [](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw InvalidArgument(std::string("IpoptSettings: ") + name + " must be finite and > 0, got " +
                            std::to_string(v));
    }
  };
  positive("tolerance", tolerance);
  positive("constraint_tolerance", constraint_tolerance);
  positive("acceptable_tolerance", acceptable_tolerance);
  positive("acceptable_constraint_tolerance", acceptable_constraint_tolerance);
  positive("max_cpu_time_s", max_cpu_time_s);
  positive("mu_init", mu_init);
  positive("bound_push", bound_push);
  positive("warm_start_bound_push", warm_start_bound_push);
  if (max_iterations < 0) throw InvalidArgument("IpoptSettings: max_iterations must be >= 0");
  if (mumps_mem_percent < 0) throw InvalidArgument("IpoptSettings: mumps_mem_percent must be >= 0");
  if (mumps_pivot_order < 0 || mumps_pivot_order > 7) {
    throw InvalidArgument("IpoptSettings: mumps_pivot_order must be in [0, 7]");
  }
  if (acceptable_iterations < 0) throw InvalidArgument("IpoptSettings: acceptable_iterations must be >= 0");
  if (limited_memory_history < 1) throw InvalidArgument("IpoptSettings: limited_memory_history must be >= 1");
  if (print_level < 0 || print_level > 12) throw InvalidArgument("IpoptSettings: print_level must be in [0, 12]");
}

NlpSolution solve_with_ipopt(NonlinearProgram& nlp, const IpoptSettings& settings, IterationObserver* observer,
                             const std::atomic<bool>* cancel, const NlpWarmStart* warm_start) {
  settings.validate();
  const int n = nlp.num_variables();
  const int m = nlp.num_constraints();
  if (n <= 0 || m < 0) throw InvalidArgument("solve_with_ipopt: NLP with no variables");
  const SparsityPattern& js = nlp.jacobian_structure();
  for (std::size_t k = 0; k < js.size(); ++k) {
    if (js.rows[k] < 0 || js.rows[k] >= m || js.cols[k] < 0 || js.cols[k] >= n) {
      throw InvalidArgument("solve_with_ipopt: Jacobian entry (" + std::to_string(js.rows[k]) + ", " +
                            std::to_string(js.cols[k]) + ") outside " + std::to_string(m) + " x " + std::to_string(n));
    }
  }
  const bool exact = settings.hessian == HessianMode::kExact;
  if (exact) {
    if (!nlp.has_hessian()) throw InvalidArgument("solve_with_ipopt: exact Hessian requested, NLP has none");
    const SparsityPattern& hs = nlp.hessian_structure();
    for (std::size_t k = 0; k < hs.size(); ++k) {
      if (hs.rows[k] < hs.cols[k] || hs.cols[k] < 0 || hs.rows[k] >= n) {
        throw InvalidArgument("solve_with_ipopt: Hessian entry (" + std::to_string(hs.rows[k]) + ", " +
                              std::to_string(hs.cols[k]) + ") is not in the lower triangle of " + std::to_string(n));
      }
    }
  }
  if (warm_start != nullptr &&
      (warm_start->z_lower.size() != n || warm_start->z_upper.size() != n || warm_start->lambda.size() != m)) {
    throw InvalidArgument("solve_with_ipopt: warm-start multipliers do not match the NLP sizes");
  }

  Ipopt::SmartPtr<ProgramTnlp> tnlp = new ProgramTnlp(nlp, observer, cancel, warm_start, exact);
  // No console journal unless a developer asks for Ipopt's own table (print_level > 0): by default the library
  // prints nothing.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(settings.print_level > 0);
  auto opts = app->Options();
  opts->SetStringValue("sb", "yes");
  opts->SetIntegerValue("print_level", settings.print_level);
  opts->SetNumericValue("tol", settings.tolerance);
  opts->SetNumericValue("constr_viol_tol", settings.constraint_tolerance);
  opts->SetNumericValue("acceptable_tol", settings.acceptable_tolerance);
  opts->SetNumericValue("acceptable_constr_viol_tol", settings.acceptable_constraint_tolerance);
  opts->SetIntegerValue("acceptable_iter", settings.acceptable_iterations);
  opts->SetIntegerValue("max_iter", settings.max_iterations);
  opts->SetNumericValue("max_cpu_time", settings.max_cpu_time_s);
  opts->SetStringValue("mu_strategy", settings.adaptive_mu ? "adaptive" : "monotone");
  opts->SetNumericValue("mu_init", settings.mu_init);
  opts->SetNumericValue("bound_push", settings.bound_push);
  opts->SetNumericValue("bound_frac", std::min(settings.bound_push, 0.5));
  opts->SetStringValue("nlp_scaling_method", settings.gradient_based_scaling ? "gradient-based" : "none");
  opts->SetStringValue("linear_solver", "mumps");
  opts->SetIntegerValue("mumps_mem_percent", settings.mumps_mem_percent);
  opts->SetIntegerValue("mumps_pivot_order", settings.mumps_pivot_order);
  if (exact) {
    opts->SetStringValue("hessian_approximation", "exact");
  } else {
    opts->SetStringValue("hessian_approximation", "limited-memory");
    opts->SetIntegerValue("limited_memory_max_history", settings.limited_memory_history);
  }
  if (warm_start != nullptr) {
    opts->SetStringValue("warm_start_init_point", "yes");
    opts->SetNumericValue("warm_start_bound_push", settings.warm_start_bound_push);
    opts->SetNumericValue("warm_start_bound_frac", settings.warm_start_bound_push);
    opts->SetNumericValue("warm_start_slack_bound_push", settings.warm_start_bound_push);
    opts->SetNumericValue("warm_start_slack_bound_frac", settings.warm_start_bound_push);
    opts->SetNumericValue("warm_start_mult_bound_push", settings.warm_start_bound_push);
  }

  NlpSolution out;
  const Ipopt::ApplicationReturnStatus init = app->Initialize("");
  if (init != Ipopt::Solve_Succeeded) {
    out.status = NlpStatus::kFailed;
    out.message = "Ipopt initialisation failed (status " + std::to_string(static_cast<int>(init)) + ")";
    return out;
  }
  Ipopt::ApplicationReturnStatus rc;
  try {
    rc = app->OptimizeTNLP(tnlp);
  } catch (const std::exception& e) {
    out.status = NlpStatus::kFailed;
    out.message = std::string("Ipopt raised: ") + e.what();
    return out;
  }
  out = std::move(tnlp->solution());
  const std::string& eval_error = tnlp->evaluation_error();
  if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) {
    out.status = NlpStatus::kCancelled;
    out.message = "cancelled";
    if (out.x.size() != n) out.x = nlp.initial_point();
    return out;
  }
  switch (rc) {
    case Ipopt::Solve_Succeeded:
      out.status = NlpStatus::kOptimal;
      out.message = "Ipopt: optimal solution found";
      break;
    case Ipopt::Solved_To_Acceptable_Level:
      out.status = NlpStatus::kAcceptable;
      out.message = "Ipopt: solved to acceptable level";
      break;
    case Ipopt::Infeasible_Problem_Detected:
      out.status = NlpStatus::kInfeasible;
      out.message = "Ipopt: converged to a point of local infeasibility";
      break;
    case Ipopt::Maximum_Iterations_Exceeded:
      out.status = NlpStatus::kMaxIterations;
      out.message = "Ipopt: maximum number of iterations exceeded";
      break;
    case Ipopt::Maximum_CpuTime_Exceeded:
      out.status = NlpStatus::kTimeLimit;
      out.message = "Ipopt: maximum CPU time exceeded";
      break;
    case Ipopt::User_Requested_Stop:
      out.status = NlpStatus::kCancelled;
      out.message = "cancelled";
      break;
    case Ipopt::Invalid_Number_Detected:
      out.status = NlpStatus::kEvaluationError;
      out.message = "Ipopt: invalid number in an NLP evaluation" + (eval_error.empty() ? "" : ": " + eval_error);
      break;
    default:
      out.status = eval_error.empty() ? NlpStatus::kFailed : NlpStatus::kEvaluationError;
      out.message = "Ipopt failed with return status " + std::to_string(static_cast<int>(rc)) +
                    (eval_error.empty() ? "" : " (evaluation error: " + eval_error + ")");
      break;
  }
  if (out.x.size() != n) out.x = nlp.initial_point();
  return out;
}

}  // namespace dragfleet::planner3d
