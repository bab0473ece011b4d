#pragma once
// estimator::TrajectorySource on astro's numerical propagator: each satellite has its own ForceModel (gravity,
// drag with its ballistic coefficients, its attitude law). Used by the controller (with its nominal models) and by
// the simulator (with the truth models).
#include <map>
#include <memory>
#include <string>

#include "astro/propagation/propagator.hpp"
#include "estimator/trajectory_source.hpp"

namespace dragfleet::sim {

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

/// Propagator settings the fleet simulator and the controller use: RKF7(8), rel 1e-10, abs 1e-4 m, steps of at most
/// 300 s; over one day at 510 km with 10x10 gravity and drag the final position is within 0.7 m of a DP5(4) run at
/// rel 1e-13 (FleetPropagatorOptions test) with far fewer force evaluations (0.62x the wall time of DP5(4) at these
/// tolerances on a 20-day flock2p run).
astro::PropagatorOptions fleet_propagator_options();

}  // namespace dragfleet::sim
