#include "controller/plan_screening.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "astro/core/errors.hpp"
#include "astro/forces/ballistic_drag_force.hpp"
#include "controller/close_approach_bound.hpp"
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
                                                         double span_s, double step_s, const std::vector<bool>* only) {
  std::vector<astro::Epoch> epochs;
  const auto n = static_cast<std::size_t>(std::ceil(span_s / step_s - 1e-9));
  for (std::size_t k = 0; k <= n; ++k) epochs.push_back(plan.epoch + std::min(span_s, static_cast<double>(k) * step_s));
  NumericalTrajectorySource source(fit_propagator_options());
  std::vector<estimator::TrajectorySource::Request> requests;
  for (std::size_t k = 0; k < plan.satellites.size(); ++k) {
    const auto& sp = plan.satellites[k];
    if (only && !(*only)[k]) continue;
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
  if (!options.prune_far_pairs || !atmosphere || plan.satellites.size() < 2) {
    return screen_close_approaches(predict_plan_trajectories(plan, od, ballistics, std::move(gravity),
                                                             std::move(atmosphere), options.span_s,
                                                             options.sample_step_s),
                                   options.approach);
  }
  // Lower bounds of every pair's distance from the ODs; a pair whose bound exceeds twice the threshold has no
  // approach below it (the Hermite error of the screen's samples is ~3e-5 of the separation) and is not screened;
  // a satellite all of whose pairs are so is not propagated.
  const std::size_t n = plan.satellites.size();
  std::vector<ApproachBoundSatellite> bound_input;
  for (const auto& sp : plan.satellites) {
    const auto s = std::find_if(od.begin(), od.end(), [&](const auto& x) { return x.id == sp.id; });
    const auto b = std::find_if(ballistics.begin(), ballistics.end(), [&](const auto& x) { return x.id == sp.id; });
    if (s == od.end() || b == ballistics.end()) {
      throw InvalidArgument("plan trajectories: no OD or BCs for '" + sp.id + "'");
    }
    bound_input.push_back({sp.id, s->state, std::min(b->bc_low_kg_m2, b->bc_high_kg_m2)});
  }
  const std::vector<double> bound =
      pair_distance_lower_bounds(bound_input, *atmosphere, plan.epoch + options.span_s);
  const double far_m = 2.0 * options.approach.threshold_m;
  std::vector<bool> needed(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!(bound[i * n + j] > far_m)) needed[i] = needed[j] = true;
    }
  }
  std::vector<std::size_t> index(n, n);  // into the screened subset
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (needed[i]) index[i] = m++;
  }
  // The screened satellites: every unpruned pair among them exactly as in the full screening (each propagation
  // is that satellite's alone).
  std::vector<bool> skip(m * m, false);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (needed[i] && needed[j] && bound[i * n + j] > far_m) skip[index[i] * m + index[j]] = true;
    }
  }
  CloseApproachScreen sub;
  if (m > 0) {
    sub = screen_close_approaches(predict_plan_trajectories(plan, od, ballistics, std::move(gravity),
                                                            std::move(atmosphere), options.span_s,
                                                            options.sample_step_s, &needed),
                                  options.approach, &skip);
  }
  CloseApproachScreen screen;
  screen.threshold_m = options.approach.threshold_m;
  screen.from = plan.epoch;
  screen.to = plan.epoch + options.span_s;
  screen.approaches = std::move(sub.approaches);
  std::size_t next = 0;  // the subset's pair minima are in the same pair order
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (needed[i] && needed[j] && !skip[index[i] * m + index[j]]) {
        screen.pair_minima.push_back(sub.pair_minima[next++]);
      } else {
        screen.pair_minima.push_back(
            {plan.satellites[i].id, plan.satellites[j].id, plan.epoch, bound[i * n + j], true});
      }
    }
  }
  return screen;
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
