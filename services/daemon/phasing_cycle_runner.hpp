#pragma once
// The real runner of "phasing" fleets: the phasing campaign of controller/phasing_campaign.hpp - the same object
// the closed-loop simulator runs - behind the service's CycleRunner seam. The fleet's settings are the campaign's
// options through the one codec (controller/phasing_options_codec.hpp: keys, defaults and ranges listed there);
// the controller's density model is the factory's (settings "atmosphere", NRLMSISE-00 by default, driven by the
// CSSI space-weather file whose predictions are the forecast); each satellite's configured BC_L, BC_H are its
// priors. Each cycle continues the campaign from the state stored with the plan in force (its plan, slot
// assignment and kept turns, filter memory, BC estimator window) and returns the new state, which the service
// stores with the new plan in one transaction; the BCs the campaign estimates are served with each plan
// ("bc_estimates": value in force, source estimated | prior, and the prior). With uplink at contacts each
// satellite's commands are what it flies - on board until its upload ends, the new plan's after - and the contact
// is served with the plan ("uplink": station, rise, set, effective; or missed).
#include <string>
#include <vector>

#include "controller/contact_predictor.hpp"

#include "services/daemon/cycle_runner.hpp"
#include "services/daemon/space_weather_file.hpp"

namespace dragfleet::service {

class PhasingCycleRunner final : public CycleRunner {
 public:
  /// The space-weather file is read on the first cycle (a missing file fails that cycle, not the daemon).
  /// `stations`: the deployment's network ([ground_stations]), used by fleets whose settings uplink at contacts
  /// (uplink_at_contacts; controller/uplink_plan.hpp); a cycle of such a fleet with no stations fails.
  explicit PhasingCycleRunner(std::string space_weather_file, std::vector<controller::GroundStation> stations = {});
  std::string name() const override { return "phasing-controller"; }
  CycleOutcome run(const FleetCycleRequest& request, JobControl& control) override;

 private:
  SpaceWeatherFile space_weather_;
  std::vector<controller::GroundStation> stations_;
};

}  // namespace dragfleet::service
