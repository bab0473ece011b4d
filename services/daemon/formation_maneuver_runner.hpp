#pragma once
// The real 3D-maneuver runner: a service ManeuverRequest (fleet satellites, their latest OD, formation parameters,
// options) -> planner3d::plan_maneuver (Traub: LGR collocation + Ipopt, verified by re-integration and the truth
// model) -> yaw profiles of both satellites. The service adds no physics; this adapter only translates:
//  - the chief's OD is propagated (J2 gravity, no drag: the gap is at most max_od_gap_s) to the maneuver start and
//    turned into Brouwer mean elements, the planner's initial chief state (Traub Eq. 32);
//  - the satellites' shapes are the configured shape names (a string, or {"name": ...}; default "traub-3u"),
//    mass from the satellite configuration;
//  - request.options may carry the planner's own "bounds", "solver" and "space_weather" objects (same keys as
//    the plan3d request file, planner3d/maneuver_request.hpp) and are validated by the planner's parser;
//    max_duration_s, when given and no bounds are, becomes t_f,max (t_f,min = 0.9 t_f,max, guess midway);
//  - progress (stage, mesh iteration, Ipopt iteration, objective, infeasibility) goes to the job; a cancel request
//    sets the planner's flag, polled every Ipopt iteration.
#include "services/daemon/maneuver_runner.hpp"

namespace dragfleet::service {

class FormationManeuverRunner final : public ManeuverRunner {
 public:
  /// `max_od_gap_s`: the chief's OD may be at most this much older than the maneuver start.
  explicit FormationManeuverRunner(double max_od_gap_s = 3.0 * 86400.0) : max_od_gap_s_(max_od_gap_s) {}
  std::string name() const override { return "planner3d"; }
  ManeuverOutcome run(const ManeuverRequest& request, JobControl& control) override;

  /// The planner's request document built from a service request (exposed for tests); throws
  /// dragfleet::InvalidArgument with the reason when the inputs cannot make one.
  nlohmann::json planner_request(const ManeuverRequest& request) const;

 private:
  double max_od_gap_s_;
};

}  // namespace dragfleet::service
