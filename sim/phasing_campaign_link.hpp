#pragma once
// The closed loop's link to the phasing controller: in process (InProcessPhasingCampaign, the controller/ campaign
// itself) or outside the simulator's process, e.g. dragfleetd over its HTTP API
// (services/cli/daemon_phasing_controller.hpp). The loop hands it the OD of each cycle, as an OD system would, and
// flies the commands it answers with. It is told the fleet as an operator would tell the controller (ids, prior
// ballistic coefficients, slot vector, options) and never the truth.
#include <memory>
#include <string>
#include <vector>

#include "astro/spaceweather/issued_space_weather.hpp"
#include "astro/spaceweather/space_weather.hpp"
#include "controller/phasing_campaign.hpp"
#include "estimator/relative_state_estimator.hpp"

namespace dragfleet::sim {

class PhasingCampaignLink {
 public:
  virtual ~PhasingCampaignLink() = default;
  virtual std::string name() const = 0;
  /// Once, before the first cycle.
  virtual void configure(const std::vector<controller::PhasingSatelliteConfig>& fleet,
                         const std::vector<double>& slots_rad, const controller::PhasingCampaignOptions& options) = 0;
  /// One cycle at `epoch`: the plan as the controller made it. The loop reads status, message, reference_id,
  /// fleet_phasing_time_s, nominal_lower_bound_s, seed, ballistics and, per satellite, slot_rad, phasing_time_s and
  /// schedule (the windows as uploaded). Operational failures are a status, not an exception.
  virtual controller::PhasingCyclePlan run_cycle(const astro::Epoch& epoch,
                                                 const std::vector<estimator::SatelliteOd>& od) = 0;
};

/// The campaign in the simulator's process, with the controller's density model built by the model factory from
/// the options' atmosphere spec and `space_weather` (the forecast).
class InProcessPhasingCampaign final : public PhasingCampaignLink {
 public:
  explicit InProcessPhasingCampaign(std::shared_ptr<const astro::SpaceWeather> space_weather);
  std::string name() const override { return "in-process controller"; }
  void configure(const std::vector<controller::PhasingSatelliteConfig>& fleet, const std::vector<double>& slots_rad,
                 const controller::PhasingCampaignOptions& options) override;
  controller::PhasingCyclePlan run_cycle(const astro::Epoch& epoch,
                                         const std::vector<estimator::SatelliteOd>& od) override;
  const controller::PhasingCampaign& campaign() const { return *campaign_; }

 private:
  std::shared_ptr<const astro::SpaceWeather> space_weather_;
  /// The history as known at each cycle's epoch (reissued before every cycle), null without a history.
  std::shared_ptr<astro::IssuedSpaceWeather> known_;
  std::unique_ptr<controller::PhasingCampaign> campaign_;
};

}  // namespace dragfleet::sim
