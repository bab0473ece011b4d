#pragma once
// An LQR cycle outside the simulator's process, e.g. dragfleetd over its HTTP API
// (services/cli/daemon_lqr_controller.hpp): the closed loop of sim/lqr/lqr_simulator.hpp hands it the OD of both
// satellites at each cycle epoch, as an OD system would, and flies the held pitch angles it answers with. It is
// told the pair as the in-process controller is (the cycle options, the common mass, how often cycles come) and
// never the truth.
#include <string>

#include "astro/elements/orbit_state.hpp"
#include "controller/lqr_cycle.hpp"

namespace dragfleet::sim {

class ExternalLqrController {
 public:
  virtual ~ExternalLqrController() = default;
  virtual std::string name() const = 0;
  /// Once, before the first cycle. `options` are those the in-process cycle would run with (a fixed point of the
  /// options codec); `cycle_interval_s` is how far apart the cycles will be.
  virtual void configure(const controller::LqrCycleOptions& options, double mass_kg, double cycle_interval_s) = 0;
  /// One cycle at `epoch` from OD states taken at `epoch`. The simulator reads status, message and the schedule's
  /// samples from t_s = 0 up to the next cycle: t_s, beta_chaser_rad and beta_target_rad (flown) and
  /// nu_desired_per_m, nu_applied_per_m, saturation (recorded). Operational failures are a status, not an exception.
  virtual controller::LqrCyclePlan run_cycle(const astro::Epoch& epoch, const astro::CartesianState& chaser_od,
                                             const astro::CartesianState& target_od) = 0;
};

}  // namespace dragfleet::sim
