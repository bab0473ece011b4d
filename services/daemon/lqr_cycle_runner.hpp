#pragma once
// The real runner of "lqr" fleets: Mazal et al.'s LQR pitch controller with saturation (command_gen/lqr/) behind
// the CycleRunner seam. A fleet of exactly two satellites: the target (the fleet's reference_satellite, else the
// first satellite) and the chaser. Each cycle:
//  1. both OD states are propagated (J2, no drag; the gap is at most max_od_age) to the cycle epoch and turned into
//     Brouwer mean elements; w = [Delta theta_bar, Delta a_bar] (Mazal Eq. 11-12);
//  2. the controller (closed-form gain, Eq. 22-25, at a0 = the target's mean a, i = its mean inclination) runs its
//     own mean model forward over the horizon in hold steps (command_gen/lqr/pitch_schedule.hpp), giving the pitch
//     pair (beta_C, beta_T) of Eq. 63 held over each step;
//  3. the outcome is one pitch window per satellite over the horizon whose profile lists the held angles, the
//     predicted relative state, and the time the prediction enters Mazal's Eq. 39 radius.
// Nominal densities: "rho_chaser_kg_m3"/"rho_target_kg_m3" from the fleet settings, or else NRLMSISE-00 (CSSI
// space weather at the cycle epoch) averaged over the target's mean orbit. Settings (fleet "settings", object "lqr"):
// s1_m2 (0.06), s2_m2 (0.01), cd (2.2), q1 (5e-17), q2 (5e-17), step_s (600), horizon_days (1), settle_radius
// (0.02 in the normalised [rad, km] norm: the predicted phasing time is when the prediction stays inside it), the
// densities, and
// max_od_age_days (3) at top level as for phasing. Mass: the satellites' configured mass_kg (must agree).
#include <string>

#include "services/daemon/cycle_runner.hpp"
#include "services/daemon/space_weather_file.hpp"

namespace dragfleet::service {

class LqrCycleRunner final : public CycleRunner {
 public:
  explicit LqrCycleRunner(std::string space_weather_file) : space_weather_(std::move(space_weather_file)) {}
  std::string name() const override { return "lqr-controller"; }
  CycleOutcome run(const FleetCycleRequest& request, JobControl& control) override;

 private:
  SpaceWeatherFile space_weather_;
};

}  // namespace dragfleet::service
