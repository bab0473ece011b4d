#pragma once
// estimator::TrajectorySource on astro's numerical propagator: each satellite has its own ForceModel (gravity,
// drag with its ballistic coefficients, its attitude law). Used by the controller with its nominal models.
#include <map>
#include <memory>
#include <string>

#include "astro/propagation/propagator.hpp"
#include "estimator/trajectory_source.hpp"
#include "controller/high_drag_schedule.hpp"

namespace dragfleet::controller {

class NumericalTrajectorySource final : public estimator::TrajectorySource {
 public:
  explicit NumericalTrajectorySource(astro::PropagatorOptions options);
  void set_force_model(const std::string& satellite_id, std::shared_ptr<const astro::ForceModel> force);
  const astro::ForceModel& force_model(const std::string& satellite_id) const;

  /// Throws dragfleet::NumericalError when the propagation stops early (re-entry, step failure), naming the
  /// satellite and the reason; InvalidArgument for an unknown satellite.
  std::vector<astro::CartesianState> propagate(const std::string& satellite_id, const astro::CartesianState& initial,
                                               const std::vector<astro::Epoch>& epochs) const override;
  /// The satellites on up to two threads (astro/core/parallel_for.hpp); each result is that of propagate().
  std::vector<std::vector<astro::CartesianState>> propagate_many(const std::vector<Request>& requests,
                                                                 const std::vector<astro::Epoch>& epochs) const override;

 private:
  astro::Propagator propagator_;
  std::map<std::string, std::shared_ptr<const astro::ForceModel>> forces_;
};

/// Propagator settings of the controller's one-day fits of mean theta, theta_dot and a from an OD state: RKF7(8)
/// with steps of at most 300 s (the truth's integrator, sim/truth_propagation.hpp) at rel 1e-8, abs 1e-2 m, i.e. one RKF7(8) step per 300 s sample (half the force evaluations of rel
/// 1e-10, the fits' settings before session 9). The
/// absolute error is tens of metres per day, but it is common to satellites in the same orbit and cancels in the
/// relative state: against a rel 1e-12 reference the fitted theta moves by < 1e-7 rad, theta_dot by < 1e-6
/// rad/day (the 10 m / 1 cm/s OD noise alone gives 4e-4 rad/day, 1 sigma) and mean a by < 1 cm
/// (FitPropagatorOptions test).
astro::PropagatorOptions fit_propagator_options();

}  // namespace dragfleet::controller
