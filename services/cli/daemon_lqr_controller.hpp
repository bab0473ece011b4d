#pragma once
// sim::ExternalLqrController over dragfleetd's HTTP API: `dragfleet simulate --scenario mazal-case-N --against URL`
// closes the LQR loop through the real service. configure() creates the fleet (method lqr, the target as its
// reference satellite, settings from the options codec: controller::encode_lqr_options) and its two satellites
// with the common mass; each cycle posts both OD states as JSON state vectors (GCRF, UTC), runs a cycle at the
// cycle epoch as a job, reads the plan (details.schedule: the inputs and saturation of each step) and downloads
// the pitch commands in force over the horizon per satellite, acknowledging them as an upload job does. The angles
// flown are the downloaded ones. The daemon's ground cycle is daily: configure() refuses (UsageError, exit 2)
// a scenario whose cycles are not one day apart.
#include <string>

#include "services/client/http_client.hpp"
#include "sim/lqr/external_lqr_controller.hpp"

namespace dragfleet::cli {

class DaemonLqrController final : public sim::ExternalLqrController {
 public:
  static constexpr const char* kChaser = "chaser";
  static constexpr const char* kTarget = "target";

  DaemonLqrController(client::HttpClient client, std::string fleet, double job_timeout_s = 600.0);
  std::string name() const override { return "dragfleetd fleet '" + fleet_ + "'"; }
  void configure(const controller::LqrCycleOptions& options, double mass_kg, double cycle_interval_s) override;
  controller::LqrCyclePlan run_cycle(const astro::Epoch& epoch, const astro::CartesianState& chaser_od,
                                     const astro::CartesianState& target_od) override;

  /// Refuses what the daemon cannot run (UsageError naming the scenario key): cycles not one day apart.
  static void check_supported(double cycle_interval_s);

 private:
  client::HttpClient client_;
  std::string fleet_;
  double job_timeout_s_;
  double step_s_ = 600.0;
  double horizon_s_ = 86400.0;
};

}  // namespace dragfleet::cli
