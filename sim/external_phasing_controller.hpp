#pragma once
// A phasing controller outside the simulator's process, e.g. dragfleetd over its HTTP API
// (services/cli/daemon_phasing_controller.hpp): the closed loop hands it the OD of each cycle, as an OD system
// would, and flies the commands it answers with. It is told the fleet as the in-process controller would be (ids,
// nominal ballistic coefficients, slot vector, options) and never the truth.
#include <string>
#include <vector>

#include "estimator/relative_state_estimator.hpp"
#include "sim/phasing_controller.hpp"

namespace dragfleet::sim {

class ExternalPhasingController {
 public:
  virtual ~ExternalPhasingController() = default;
  virtual std::string name() const = 0;
  /// Once, before the first cycle.
  virtual void configure(const std::vector<PhasingSatelliteConfig>& satellites, const std::vector<double>& slots_rad,
                         const PhasingControllerOptions& options) = 0;
  /// One cycle at `epoch`: the plan as the controller made it. The simulator reads status, message,
  /// reference_id, fleet_phasing_time_s, nominal_lower_bound_s, seed and, per satellite, slot_rad, phasing_time_s
  /// and schedule (the windows as uploaded). Operational failures are a status, not an exception.
  virtual PhasingCyclePlan run_cycle(const astro::Epoch& epoch, const std::vector<estimator::SatelliteOd>& od) = 0;
};

}  // namespace dragfleet::sim
