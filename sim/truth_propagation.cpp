#include "sim/truth_propagation.hpp"

#include <algorithm>

#include "astro/core/errors.hpp"

namespace dragfleet::sim {

astro::PropagatorOptions truth_propagator_options() {
  astro::PropagatorOptions o;
  o.method = astro::IntegrationMethod::kRungeKuttaFehlberg78;
  o.rel_tolerance = 1e-9;
  o.abs_tolerance = 1e-3;
  o.max_step_s = 300.0;
  o.initial_step_s = 30.0;
  return o;
}

astro::TrajectoryResult propagate_truth(const astro::PropagatorOptions& options, const astro::ForceModel& force,
                                        const controller::ScheduleAttitudeLaw& law, const astro::CartesianState& initial,
                                        const std::vector<astro::Epoch>& samples) {
  if (samples.empty()) throw InvalidArgument("propagate_truth: no sample epochs");
  std::vector<astro::Epoch> stops = samples;
  for (const auto& e : law.switch_epochs(initial.epoch, samples.back())) stops.push_back(e);
  std::sort(stops.begin(), stops.end());
  stops.erase(std::unique(stops.begin(), stops.end()), stops.end());
  astro::TrajectoryResult r = astro::Propagator(options).propagate_to(force, initial, stops);
  std::vector<astro::CartesianState> at_samples;
  at_samples.reserve(samples.size());
  for (auto& s : r.states) {
    if (at_samples.size() < samples.size() && s.epoch == samples[at_samples.size()]) at_samples.push_back(std::move(s));
  }
  r.states = std::move(at_samples);
  return r;
}

}  // namespace dragfleet::sim
