#include "sim/phasing_campaign_link.hpp"

#include "astro/core/errors.hpp"
#include "controller/model_factory.hpp"

namespace dragfleet::sim {

InProcessPhasingCampaign::InProcessPhasingCampaign(std::shared_ptr<const astro::SpaceWeather> space_weather)
    : space_weather_(std::move(space_weather)) {}

void InProcessPhasingCampaign::configure(const std::vector<controller::PhasingSatelliteConfig>& fleet,
                                         const std::vector<double>& slots_rad,
                                         const controller::PhasingCampaignOptions& options) {
  campaign_ = std::make_unique<controller::PhasingCampaign>(
      fleet, slots_rad, controller::make_atmosphere(options.atmosphere, space_weather_), options);
}

controller::PhasingCyclePlan InProcessPhasingCampaign::run_cycle(const astro::Epoch& epoch,
                                                                 const std::vector<estimator::SatelliteOd>& od) {
  if (!campaign_) throw InvalidArgument("in-process campaign: run_cycle before configure");
  return campaign_->run_cycle(epoch, od);
}

}  // namespace dragfleet::sim
