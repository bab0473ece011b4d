#include "controller/numerical_trajectory_source.hpp"

#include <utility>

#include "astro/core/errors.hpp"
#include "astro/core/parallel_for.hpp"

namespace dragfleet::controller {

astro::PropagatorOptions fit_propagator_options() {
  astro::PropagatorOptions o;
  o.method = astro::IntegrationMethod::kRungeKuttaFehlberg78;
  o.rel_tolerance = 1e-8;
  o.abs_tolerance = 1e-2;
  o.max_step_s = 300.0;
  o.initial_step_s = 30.0;
  return o;
}

NumericalTrajectorySource::NumericalTrajectorySource(astro::PropagatorOptions options) : propagator_(options) {}

void NumericalTrajectorySource::set_force_model(const std::string& satellite_id,
                                                std::shared_ptr<const astro::ForceModel> force) {
  if (!force) throw InvalidArgument("null force model for satellite '" + satellite_id + "'");
  forces_[satellite_id] = std::move(force);
}

const astro::ForceModel& NumericalTrajectorySource::force_model(const std::string& satellite_id) const {
  const auto it = forces_.find(satellite_id);
  if (it == forces_.end()) throw InvalidArgument("no force model for satellite '" + satellite_id + "'");
  return *it->second;
}

std::vector<astro::CartesianState> NumericalTrajectorySource::propagate(const std::string& satellite_id,
                                                                        const astro::CartesianState& initial,
                                                                        const std::vector<astro::Epoch>& epochs) const {
  const astro::TrajectoryResult r = propagator_.propagate_to(force_model(satellite_id), initial, epochs);
  if (!r.summary.ok()) {
    throw NumericalError("propagation of '" + satellite_id + "' stopped: " + r.summary.message);
  }
  return r.states;
}

std::vector<std::vector<astro::CartesianState>> NumericalTrajectorySource::propagate_many(
    const std::vector<Request>& requests, const std::vector<astro::Epoch>& epochs) const {
  std::vector<std::vector<astro::CartesianState>> out(requests.size());
  astro::parallel_for(requests.size(), [&](std::size_t i) {
    out[i] = propagate(requests[i].satellite_id, requests[i].initial, epochs);
  });
  return out;
}

}  // namespace dragfleet::controller
