#pragma once
// The thin layer between a NonlinearProgram and Ipopt (the hs071 pattern of Ipopt's examples: structure when the
// value pointer is null, values otherwise; a failed evaluation is a `false` return, never an exception through
// Ipopt). No Ipopt type appears in this header. Ipopt writes nothing to the console (no console journal, banner
// suppressed); progress goes to the caller's IterationObserver, and a std::atomic<bool> polled in Ipopt's
// intermediate callback stops the solve at the next iteration (User_Requested_Stop -> NlpStatus::kCancelled).
#include <Eigen/Core>
#include <atomic>
#include <string>

#include "planner3d/nonlinear_program.hpp"

namespace dragfleet::planner3d {

enum class HessianMode {
  kExact,          //!< NonlinearProgram::hessian_values
  kLimitedMemory,  //!< Ipopt's L-BFGS approximation
};

struct IpoptSettings {
  double tolerance = 1e-8;                        //!< Ipopt "tol" (scaled NLP error)
  double constraint_tolerance = 1e-8;             //!< "constr_viol_tol" (absolute, on the scaled constraints)
  double acceptable_tolerance = 1e-6;             //!< "acceptable_tol"
  double acceptable_constraint_tolerance = 1e-6;  //!< "acceptable_constr_viol_tol"
  int acceptable_iterations = 15;                 //!< "acceptable_iter"
  int max_iterations = 3000;                      //!< "max_iter"
  double max_cpu_time_s = 1e6;                    //!< "max_cpu_time"
  HessianMode hessian = HessianMode::kExact;
  int limited_memory_history = 6;  //!< "limited_memory_max_history"
  bool adaptive_mu = true;         //!< "mu_strategy" adaptive (else monotone)
  double mu_init = 0.1;            //!< "mu_init" (used by the monotone strategy)
  double bound_push = 1e-2;        //!< "bound_push" and "bound_frac": how far the start is moved inside bounds
  /// MUMPS workspace over its estimate, percent ("mumps_mem_percent"; Ipopt's default 1000 allocates and clears
  /// 11x the estimate at every factorisation, which costs more than the factorisation on collocation KKT systems).
  int mumps_mem_percent = 50;
  /// MUMPS fill-reducing ordering ("mumps_pivot_order": 0 AMD, 2 AMF, 3 SCOTCH, 4 PORD, 5 METIS, 6 QAMD, 7 auto).
  /// AMD: on the collocation KKT systems of planner3d it was the fastest (Traub case 3: 19 s against 23 s for METIS
  /// and 28-31 s for AMF, QAMD and MUMPS' automatic choice, which picked SCOTCH) and it is deterministic; with the
  /// automatic choice two identical runs differed in the last digits from the second mesh on and then took
  /// different numbers of iterations (80 / 84 in case 3, 130 / 181 in case 1).
  int mumps_pivot_order = 0;
  bool gradient_based_scaling = false;  //!< "nlp_scaling_method": gradient-based or none (the NLP is pre-scaled)
  /// Bound push/frac of a warm start with multipliers ("warm_start_init_point", see NlpWarmStart).
  double warm_start_bound_push = 1e-6;
  /// Ipopt's own console table, for developers only (> 0 creates Ipopt's stdout journal); 0 keeps the library silent.
  int print_level = 0;

  /// Throws InvalidArgument naming the first bad setting.
  void validate() const;
};

/// One Ipopt iteration as reported by its intermediate callback.
struct IterationProgress {
  int iteration = 0;
  double objective = 0.0;             //!< unscaled objective of the NLP
  double primal_infeasibility = 0.0;  //!< max constraint violation (Ipopt inf_pr)
  double dual_infeasibility = 0.0;    //!< Ipopt inf_du
  double mu = 0.0;                    //!< barrier parameter (log10 in Ipopt's table)
  bool restoration = false;           //!< in the feasibility restoration phase
};

class IterationObserver {
 public:
  virtual ~IterationObserver() = default;
  virtual void on_iteration(const IterationProgress& progress) = 0;
};

enum class NlpStatus {
  kOptimal,          //!< Solve_Succeeded
  kAcceptable,       //!< Solved_To_Acceptable_Level
  kInfeasible,       //!< Infeasible_Problem_Detected (local infeasibility)
  kMaxIterations,    //!< Maximum_Iterations_Exceeded
  kTimeLimit,        //!< Maximum_CpuTime_Exceeded
  kCancelled,        //!< the cancel flag was set
  kEvaluationError,  //!< the NLP threw or returned non-finite values where Ipopt could not recover
  kFailed,           //!< any other Ipopt failure (restoration failed, step computation, ...)
};

const char* to_string(NlpStatus status);
bool succeeded(NlpStatus status);  //!< optimal or acceptable

struct NlpSolution {
  NlpStatus status = NlpStatus::kFailed;
  std::string message;  //!< Ipopt's return status and, for evaluation errors, the exception text
  Eigen::VectorXd x;    //!< final iterate (also on failure: the last point Ipopt had)
  Eigen::VectorXd z_lower, z_upper, lambda, g;
  double objective = 0.0;
  int iterations = 0;
  double primal_infeasibility = 0.0;
  double dual_infeasibility = 0.0;
};

/// Optional multipliers for a warm start (sizes must match the NLP; all three or none).
struct NlpWarmStart {
  Eigen::VectorXd z_lower, z_upper, lambda;
};

/// Solves the NLP. Never throws for solver outcomes (they are in NlpSolution::status); throws InvalidArgument for
/// invalid settings or an NLP whose sizes or structure are inconsistent.
NlpSolution solve_with_ipopt(NonlinearProgram& nlp, const IpoptSettings& settings,
                             IterationObserver* observer = nullptr, const std::atomic<bool>* cancel = nullptr,
                             const NlpWarmStart* warm_start = nullptr);

}  // namespace dragfleet::planner3d
