#include "planner3d/collocation_solver.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>

#include "astro/core/errors.hpp"
#include "planner3d/collocation_error.hpp"
#include "planner3d/lgr_transcription.hpp"

namespace dragfleet::planner3d {

namespace {

bool is_cancelled(const std::atomic<bool>* cancel) {
  return cancel != nullptr && cancel->load(std::memory_order_relaxed);
}

}  // namespace

CollocationResult solve_optimal_control(const OptimalControlProblem& problem, const CollocationSettings& settings,
                                        CollocationObserver* observer, const std::atomic<bool>* cancel) {
  settings.initial_mesh.validate();
  settings.refinement.validate();
  settings.ipopt.validate();
  settings.ipopt_refined.validate();
  settings.ipopt_after_warmup.validate();

  CollocationResult result;
  Mesh mesh = settings.initial_mesh;
  const int max_mesh_iterations = settings.refine ? settings.refinement.max_iterations : 0;
  std::unique_ptr<LgrTranscription> previous;  // the last successful mesh and its solution (multiplier mapping)
  NlpSolution previous_solution;
  for (int it = 0; it <= max_mesh_iterations; ++it) {
    if (is_cancelled(cancel)) {
      result.status = NlpStatus::kCancelled;
      result.message = "cancelled";
      return result;
    }
    if (observer != nullptr) observer->on_mesh_start(it, mesh);
    auto nlp_ptr = std::make_unique<LgrTranscription>(problem, mesh);
    LgrTranscription& nlp = *nlp_ptr;
    if (result.has_trajectory) nlp.set_guess(result.trajectory);
    // Refined meshes: multipliers mapped from the previous solution (costate mapping), if asked for.
    NlpWarmStart warm;
    const bool use_warm = it > 0 && settings.warm_start_multipliers && previous && previous_solution.lambda.size() > 0;
    if (use_warm) {
      nlp.map_multipliers(*previous, previous_solution.lambda, previous_solution.z_lower, previous_solution.z_upper,
                          warm.lambda, warm.z_lower, warm.z_upper);
    }
    const auto t0 = std::chrono::steady_clock::now();
    int warmup_iterations = 0;
    const bool warmup = it == 0 && settings.warmup_iterations > 0 && settings.ipopt.hessian == HessianMode::kExact;
    if (warmup) {
      IpoptSettings w = settings.ipopt_warmup;
      w.hessian = HessianMode::kLimitedMemory;
      w.max_iterations = settings.warmup_iterations;
      const NlpSolution pre = solve_with_ipopt(nlp, w, observer, cancel);
      warmup_iterations = pre.iterations;
      if (pre.status == NlpStatus::kCancelled) {
        result.status = NlpStatus::kCancelled;
        result.message = "cancelled";
        result.total_ipopt_iterations += warmup_iterations;
        return result;
      }
      // Whatever the warm-up's status (it usually stops at its iteration limit), its iterate is the start.
      if (pre.x.size() == nlp.num_variables() && pre.x.allFinite()) nlp.set_initial_point(pre.x);
    }
    const IpoptSettings& ipopt_settings =
        it == 0 ? (warmup ? settings.ipopt_after_warmup : settings.ipopt) : settings.ipopt_refined;
    const NlpSolution sol = solve_with_ipopt(nlp, ipopt_settings, observer, cancel, use_warm ? &warm : nullptr);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    MeshIterationReport rep;
    rep.mesh_iteration = it;
    rep.intervals = mesh.intervals();
    rep.collocation_points = mesh.collocation_points();
    rep.status = sol.status;
    rep.message = sol.message;
    rep.ipopt_iterations = sol.iterations + warmup_iterations;
    rep.solve_seconds = seconds;
    result.total_ipopt_iterations += sol.iterations + warmup_iterations;
    result.status = sol.status;
    result.message = sol.message;

    // Keep the iterate whatever the status: a failed solve still reports where it stopped.
    std::vector<double> errors, violations;
    try {
      result.trajectory = nlp.trajectory(sol.x);
      result.has_trajectory = true;
      result.variables = sol.x;
      result.max_defects = nlp.max_defects(sol.x);
      result.max_scaled_defect = nlp.max_scaled_defect(sol.x);
      errors = estimate_interval_errors(problem, result.trajectory);
      result.max_interval_error = *std::max_element(errors.begin(), errors.end());
      violations = interval_path_violations(problem.bounds(), result.trajectory);
      result.max_path_violation = *std::max_element(violations.begin(), violations.end());
      result.objective = sol.objective * problem.scaling().objective_scale;
    } catch (const Error& e) {
      result.status = NlpStatus::kEvaluationError;
      result.message = std::string("evaluating the solution failed: ") + e.what();
      rep.status = result.status;
      rep.message = result.message;
      result.history.push_back(rep);
      if (observer != nullptr) observer->on_mesh_done(rep);
      return result;
    }
    rep.objective = result.objective;
    rep.max_interval_error = result.max_interval_error;
    rep.max_scaled_defect = result.max_scaled_defect;
    rep.max_path_violation = result.max_path_violation;
    result.history.push_back(rep);
    if (observer != nullptr) observer->on_mesh_done(rep);

    if (!succeeded(sol.status)) return result;
    previous = std::move(nlp_ptr);
    previous_solution = sol;
    std::vector<bool> split(violations.size());
    for (std::size_t k = 0; k < violations.size(); ++k) split[k] = violations[k] > settings.refinement.path_tolerance;
    result.mesh_converged = result.max_interval_error <= settings.refinement.tolerance &&
                            result.max_path_violation <= settings.refinement.path_tolerance;
    if (result.mesh_converged || it == max_mesh_iterations) return result;
    const MeshRefinementResult refined = refine_mesh(mesh, errors, settings.refinement, split);
    if (!refined.changed()) return result;
    if (refined.mesh.collocation_points() > settings.refinement.max_collocation_points) {
      result.message += "; mesh refinement stopped: the refined mesh would exceed " +
                        std::to_string(settings.refinement.max_collocation_points) + " collocation points";
      return result;
    }
    mesh = refined.mesh;
  }
  return result;
}

}  // namespace dragfleet::planner3d
