#pragma once
// Close-approach screening of a phasing plan before it is uplinked (issue 24): every satellite of the plan is
// propagated from its OD with the controller's own models (gravity field, density, its ballistic coefficients in
// force) flying the plan's high-drag windows, sampled over the screening span from the plan's epoch, and the
// trajectories go to the pure screen (controller/close_approach_screen.hpp).
//
// The span is the part of the plan that is flown before the next cycle re-plans and re-screens it (default two
// days: the next cycle's plan and the one after). The plan's whole horizon (months) is not propagated every cycle:
// its mean-theta prediction is an along-track forecast, not a relative orbit, and the distance at a crossing
// months away depends on the drag the controller has not learnt yet.
#include <memory>
#include <vector>

#include "astro/atmosphere/atmosphere.hpp"
#include "astro/gravity/gravity_model.hpp"
#include "controller/close_approach_screen.hpp"
#include "controller/phasing_controller.hpp"

namespace dragfleet::controller {

struct PlanScreeningOptions {
  CloseApproachOptions approach;   //!< threshold (default 1 km) and encounter merging
  double span_s = 2.0 * 86400.0;   //!< screened from the plan's epoch; 0 = no screening
  double sample_step_s = 300.0;    //!< Hermite error ~3e-5 of the separation (close_approach_screen.hpp)
  /// Propagate only the satellites of the pairs that controller/close_approach_bound.hpp cannot prove to stay
  /// farther apart than twice the threshold over the span; the others' pair minima are that lower bound. The
  /// approaches found are those of the full screening (false: every satellite propagated, every pair exact).
  bool prune_far_pairs = true;
  void validate() const;           //!< throws InvalidArgument naming the option
};

/// Every satellite of `plan` (those `only` lists, in the plan's order, when it is given) propagated from its OD
/// flying its schedule, sampled every `step_s` over [plan.epoch, plan.epoch + span_s] (the last sample at the
/// span's end). Throws NumericalError when a propagation stops (re-entry), InvalidArgument for a satellite without
/// OD or BCs.
std::vector<SampledTrajectory> predict_plan_trajectories(const PhasingCyclePlan& plan,
                                                         const std::vector<estimator::SatelliteOd>& od,
                                                         const std::vector<PhasingSatelliteConfig>& ballistics,
                                                         std::shared_ptr<const astro::GravityModel> gravity,
                                                         std::shared_ptr<const astro::Atmosphere> atmosphere,
                                                         double span_s, double step_s,
                                                         const std::vector<bool>* only = nullptr);

/// Screens `plan` (planned) from the OD it was made from; `ballistics` are the BCs the plan was made with.
/// Throws NumericalError when a propagation stops (re-entry).
CloseApproachScreen screen_plan(const PhasingCyclePlan& plan, const std::vector<estimator::SatelliteOd>& od,
                                const std::vector<PhasingSatelliteConfig>& ballistics,
                                std::shared_ptr<const astro::GravityModel> gravity,
                                std::shared_ptr<const astro::Atmosphere> atmosphere,
                                const PlanScreeningOptions& options);

/// One line for the plan's message: "close approaches: 2 below 1000 m (closest sat-03/sat-04 412 m at ...)".
std::string close_approach_warning(const CloseApproachScreen& screen);

}  // namespace dragfleet::controller
