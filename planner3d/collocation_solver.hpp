#pragma once
// Direct LGR collocation with mesh refinement: transcribe on the current mesh (lgr_transcription.hpp), solve with
// Ipopt (ipopt_adapter.hpp), estimate the error per interval (collocation_error.hpp), refine by the ph rule
// (mesh.hpp), and solve again from the interpolated previous solution until every interval meets the tolerance or
// the iteration/size limits are reached. Outcomes are data (CollocationResult); broken contracts throw.
#include <atomic>
#include <string>
#include <vector>

#include "planner3d/collocated_trajectory.hpp"
#include "planner3d/ipopt_adapter.hpp"
#include "planner3d/mesh.hpp"
#include "planner3d/optimal_control_problem.hpp"

namespace dragfleet::planner3d {

struct CollocationSettings {
  Mesh initial_mesh = Mesh::uniform(10, 6);
  MeshRefinementSettings refinement;
  IpoptSettings ipopt;               //!< first solve
  IpoptSettings ipopt_after_warmup;  //!< first solve when it starts from the warm-up's iterate (see below)
  IpoptSettings ipopt_refined;       //!< solves on refined meshes (started from the interpolated solution)
  /// Refined meshes also start from the previous solution's multipliers, mapped by LgrTranscription::
  /// map_multipliers (Ipopt warm_start_init_point); otherwise Ipopt initialises them itself.
  bool warm_start_multipliers = false;
  bool refine = true;  //!< false: one solve on the initial mesh
  /// Globalisation phase before the first solve: a limited-memory (L-BFGS) Ipopt run of at most
  /// warmup_iterations from the initial guess, whose iterate starts the exact-Hessian solve. Far from the solution
  /// the exact Lagrangian Hessian is strongly indefinite and Ipopt's inertia correction then takes tiny steps;
  /// the positive-definite quasi-Newton model reaches the neighbourhood of a feasible point in a few tens of
  /// iterations. 0 disables it. Ignored when the first solve itself is limited-memory.
  int warmup_iterations = 0;
  IpoptSettings ipopt_warmup;  //!< settings of that phase (hessian forced to limited-memory)
};

/// One mesh iteration: the solve on a mesh and the error estimate of its solution.
struct MeshIterationReport {
  int mesh_iteration = 0;
  int intervals = 0;
  int collocation_points = 0;
  NlpStatus status = NlpStatus::kFailed;
  std::string message;
  int ipopt_iterations = 0;
  double objective = 0.0;           //!< problem objective phi (unscaled)
  double max_interval_error = 0.0;  //!< max of the error estimates
  double max_path_violation = 0.0;  //!< max of interval_path_violations (fraction of the bound ranges)
  double max_scaled_defect = 0.0;
  double solve_seconds = 0.0;  //!< wall time of the Ipopt solve
};

/// Progress of the whole solve; the per-iteration Ipopt reports come through IterationObserver.
class CollocationObserver : public IterationObserver {
 public:
  void on_iteration(const IterationProgress& /*progress*/) override {}
  virtual void on_mesh_start(int /*mesh_iteration*/, const Mesh& /*mesh*/) {}
  virtual void on_mesh_done(const MeshIterationReport& /*report*/) {}
};

struct CollocationResult {
  NlpStatus status = NlpStatus::kFailed;  //!< of the last solve
  std::string message;
  bool mesh_converged = false;      //!< every interval met the error and path tolerances
  double max_path_violation = 0.0;  //!< between the nodes (fraction of the bound ranges)
  CollocatedTrajectory trajectory;  //!< last solution (valid when a solve produced an iterate)
  bool has_trajectory = false;
  Eigen::VectorXd variables;  //!< NLP variables of the last solve
  double objective = 0.0;
  double max_interval_error = 0.0;
  double max_scaled_defect = 0.0;
  Eigen::VectorXd max_defects;  //!< per state, unscaled
  int total_ipopt_iterations = 0;
  std::vector<MeshIterationReport> history;
};

/// Solves the problem (see the header comment). The observer and the cancel flag may be null. A set cancel flag
/// stops Ipopt at its next iteration and the loop before the next solve (status kCancelled).
CollocationResult solve_optimal_control(const OptimalControlProblem& problem, const CollocationSettings& settings,
                                        CollocationObserver* observer = nullptr,
                                        const std::atomic<bool>* cancel = nullptr);

}  // namespace dragfleet::planner3d
