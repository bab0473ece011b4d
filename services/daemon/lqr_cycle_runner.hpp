#pragma once
// The real runner of "lqr" fleets: the LQR rendezvous cycle of Mazal et al. (controller/lqr_cycle.hpp, the one the
// simulator runs) behind the CycleRunner seam. A fleet of exactly two satellites of one mass: the target (the
// fleet's reference_satellite, else the first satellite) and the chaser. Each cycle decodes the fleet settings with
// the options codec (controller/lqr_options_codec.hpp: max_od_age_days and an object "lqr"), continues from the
// state stored with the plan in force (FleetCycleRequest::campaign_state: the linearisation reference a0, i fixed
// at the first cycle and the decay arc, controller/lqr_cycle_state.hpp), runs the cycle at the cycle epoch and
// answers one pitch window per satellite over the horizon whose profile lists the held angles ({"hold_s",
// "samples": [{"t", "angle_deg"}]}), the predicted relative state, the time the prediction settles inside the
// settling radius, the schedule's inputs and saturation per step in the details, and the new state
// (CycleOutcome::campaign_state). Nominal densities: the settings' pair, or else
// NRLMSISE-00 (CSSI space weather at the cycle epoch) averaged over each satellite's mean orbit.
//
// Blackouts (the settings' lqr.blackout_rules, lqr.blackout_windows, lqr.no_high_drag_near_contact_min with the
// deployment's [ground_stations]): the cycle fixes each satellite's pitch at its minimum-drag attitude (90 deg)
// inside its blackouts. A hold a blackout boundary cuts is served as two profile samples (the second at the
// boundary, {"blackout": true} on those inside a blackout), details.schedule lists every sample with hold_start
// and the blackout flags, and details.blackouts - GET /api/v1/fleets/{fleet}/blackouts - lists the intervals
// per satellite as the phasing runner does (drag_mode "pitch", fixed_pitch_deg 90).
#include <string>
#include <vector>

#include "controller/contact_predictor.hpp"

#include "services/daemon/cycle_runner.hpp"
#include "services/daemon/space_weather_file.hpp"

namespace dragfleet::service {

class LqrCycleRunner final : public CycleRunner {
 public:
  explicit LqrCycleRunner(std::string space_weather_file, std::vector<controller::GroundStation> stations = {})
      : space_weather_(std::move(space_weather_file)), stations_(std::move(stations)) {}
  std::string name() const override { return "lqr-controller"; }
  CycleOutcome run(const FleetCycleRequest& request, JobControl& control) override;

 private:
  SpaceWeatherFile space_weather_;
  std::vector<controller::GroundStation> stations_;  //!< the deployment's, for the near-contact blackout rule
};

}  // namespace dragfleet::service
