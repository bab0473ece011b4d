#include "controller/plan_screening.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "astro/core/errors.hpp"
#include "astro/forces/ballistic_drag_force.hpp"
#include "controller/numerical_trajectory_source.hpp"

namespace dragfleet::controller {

void PlanScreeningOptions::validate() const {
  approach.validate();
  if (!(span_s >= 0.0 && span_s <= 400.0 * 86400.0)) {
    throw InvalidArgument("close approach: span_s = " + std::to_string(span_s) + " must be in [0, 400 days]");
  }
  if (!(sample_step_s >= 10.0 && sample_step_s <= 900.0)) {
    throw InvalidArgument("close approach: sample_step_s = " + std::to_string(sample_step_s) + " must be in [10, 900]");
  }
}

std::vector<SampledTrajectory> predict_plan_trajectories(const PhasingCyclePlan& plan,
                                                         const std::vector<estimator::SatelliteOd>& od,
                                                         const std::vector<PhasingSatelliteConfig>& ballistics,
                                                         std::shared_ptr<const astro::GravityModel> gravity,
                                                         std::shared_ptr<const astro::Atmosphere> atmosphere,
                                                         double span_s, double step_s) {
  std::vector<astro::Epoch> epochs;
  const auto n = static_cast<std::size_t>(std::ceil(span_s / step_s - 1e-9));
  for (std::size_t k = 0; k <= n; ++k) epochs.push_back(plan.epoch + std::min(span_s, static_cast<double>(k) * step_s));
  NumericalTrajectorySource source(fit_propagator_options());
  std::vector<estimator::TrajectorySource::Request> requests;
  for (const auto& sp : plan.satellites) {
    const auto s = std::find_if(od.begin(), od.end(), [&](const auto& x) { return x.id == sp.id; });
    const auto b = std::find_if(ballistics.begin(), ballistics.end(), [&](const auto& x) { return x.id == sp.id; });
    if (s == od.end() || b == ballistics.end()) {
      throw InvalidArgument("plan trajectories: no OD or BCs for '" + sp.id + "'");
    }
    const astro::ModeBallisticCoefficients bc{b->bc_low_kg_m2, b->bc_high_kg_m2,
                                              2.0 / (1.0 / b->bc_low_kg_m2 + 1.0 / b->bc_high_kg_m2)};
    auto force = std::make_shared<astro::ForceModel>(gravity);
    force->add(std::make_shared<astro::BallisticDragForce>(atmosphere, bc));
    force->set_attitude_law(
        std::make_shared<ScheduleAttitudeLaw>(std::make_shared<HighDragSchedule>(sp.schedule), DutyCycle{}, plan.epoch));
    source.set_force_model(sp.id, force);
    requests.push_back({sp.id, s->state});
  }
  const auto tracks = source.propagate_many(requests, epochs);
  std::vector<SampledTrajectory> trajectories;
  for (std::size_t i = 0; i < requests.size(); ++i) trajectories.push_back({requests[i].satellite_id, tracks[i]});
  return trajectories;
}

CloseApproachScreen screen_plan(const PhasingCyclePlan& plan, const std::vector<estimator::SatelliteOd>& od,
                                const std::vector<PhasingSatelliteConfig>& ballistics,
                                std::shared_ptr<const astro::GravityModel> gravity,
                                std::shared_ptr<const astro::Atmosphere> atmosphere,
                                const PlanScreeningOptions& options) {
  options.validate();
  return screen_close_approaches(predict_plan_trajectories(plan, od, ballistics, std::move(gravity),
                                                           std::move(atmosphere), options.span_s,
                                                           options.sample_step_s),
                                 options.approach);
}

std::string close_approach_warning(const CloseApproachScreen& screen) {
  if (screen.approaches.empty()) return {};
  const auto closest = std::min_element(screen.approaches.begin(), screen.approaches.end(),
                                        [](const auto& a, const auto& b) { return a.distance_m < b.distance_m; });
  char buf[64];
  std::snprintf(buf, sizeof buf, " %.0f m at ", closest->distance_m);
  return "close approaches: " + std::to_string(screen.approaches.size()) + " below " +
         std::to_string(static_cast<long long>(std::lround(screen.threshold_m))) + " m (closest " + closest->first_id +
         "/" + closest->second_id + buf + closest->epoch.to_iso8601_utc(0) + ")";
}

}  // namespace dragfleet::controller
