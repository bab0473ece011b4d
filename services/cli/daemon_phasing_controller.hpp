#pragma once
// sim::PhasingCampaignLink over dragfleetd's HTTP API: `dragfleet simulate --against URL` closes the simulator's
// loop through the real service. configure() creates the fleet (method phasing, settings = the campaign options
// through the one codec, controller/phasing_options_codec.hpp), its satellites (prior BCs) and a custom slot plan; each cycle posts the
// OD as JSON state vectors (GCRF, UTC), runs a cycle at the cycle epoch as a job, reads the plan (predictions,
// details) and downloads the commands in force for the coming horizon per satellite, acknowledging them as the
// upload job does. The commands flown are the downloaded ones.
#include <string>
#include <vector>

#include "services/client/http_client.hpp"
#include "sim/phasing_campaign_link.hpp"

namespace dragfleet::cli {

class DaemonPhasingController final : public sim::PhasingCampaignLink {
 public:
  DaemonPhasingController(client::HttpClient client, std::string fleet, double job_timeout_s = 600.0);
  std::string name() const override { return "dragfleetd fleet '" + fleet_ + "'"; }
  void configure(const std::vector<controller::PhasingSatelliteConfig>& satellites, const std::vector<double>& slots_rad,
                 const controller::PhasingCampaignOptions& options) override;
  controller::PhasingCyclePlan run_cycle(const astro::Epoch& epoch, const std::vector<estimator::SatelliteOd>& od) override;
  /// The same fleet on a restarted daemon (another port): the campaign is the daemon's, nothing here changes.
  void reconnect(client::HttpClient client) { client_ = std::move(client); }

 private:
  /// The commands in force for `satellite` over the horizon from `epoch`, acknowledged as the upload job would.
  controller::HighDragSchedule download_commands(const std::string& satellite, const astro::Epoch& epoch);

  client::HttpClient client_;
  std::string fleet_;
  double job_timeout_s_;
  double step_s_ = 86400.0;
  double horizon_s_ = 0.0;
  double duty_period_s_ = 5677.0;
};

}  // namespace dragfleet::cli
