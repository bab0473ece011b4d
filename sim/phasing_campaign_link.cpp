#include "sim/phasing_campaign_link.hpp"

#include "astro/core/errors.hpp"
#include "controller/model_factory.hpp"

namespace dragfleet::sim {

InProcessPhasingCampaign::InProcessPhasingCampaign(std::shared_ptr<const astro::SpaceWeather> space_weather)
    : space_weather_(std::move(space_weather)) {}

void InProcessPhasingCampaign::configure(const std::vector<controller::PhasingSatelliteConfig>& fleet,
                                         const std::vector<double>& slots_rad,
                                         const controller::PhasingCampaignOptions& options) {
  // space_weather_forecast "persistence": the controller plans with the space weather as known at its cycle
  // (astro/spaceweather/issued_space_weather.hpp), as dragfleetd does with the same setting; "file": the history the
  // truth flies, for every epoch (a perfect forecast).
  const controller::PlanningSpaceWeather known =
      controller::make_planning_space_weather(options.space_weather_forecast, space_weather_);
  known_ = known.issued;
  campaign_ = std::make_unique<controller::PhasingCampaign>(
      fleet, slots_rad, controller::make_atmosphere(options.atmosphere, known.weather), options);
}

controller::PhasingCyclePlan InProcessPhasingCampaign::run_cycle(const astro::Epoch& epoch,
                                                                 const std::vector<estimator::SatelliteOd>& od) {
  if (!campaign_) throw InvalidArgument("in-process campaign: run_cycle before configure");
  if (known_) known_->reissue(epoch);
  return campaign_->run_cycle(epoch, od);
}

}  // namespace dragfleet::sim
