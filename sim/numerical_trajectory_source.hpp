#pragma once
// estimator::TrajectorySource on astro's numerical propagator: each satellite has its own ForceModel (gravity,
// drag with its ballistic coefficients, its attitude law). Used by the controller (with its nominal models) and by
// the simulator (with the truth models).
#include <map>
#include <memory>
#include <string>

#include "astro/propagation/propagator.hpp"
#include "estimator/trajectory_source.hpp"
#include "sim/high_drag_schedule.hpp"

namespace dragfleet::sim {

class NumericalTrajectorySource final : public estimator::TrajectorySource {
 public:
  explicit NumericalTrajectorySource(astro::PropagatorOptions options);
  void set_force_model(const std::string& satellite_id, std::shared_ptr<const astro::ForceModel> force);
  const astro::ForceModel& force_model(const std::string& satellite_id) const;

  /// Throws dragfleet::NumericalError when the propagation stops early (re-entry, step failure), naming the
  /// satellite and the reason; InvalidArgument for an unknown satellite.
  std::vector<astro::CartesianState> propagate(const std::string& satellite_id, const astro::CartesianState& initial,
                                               const std::vector<astro::Epoch>& epochs) const override;
  /// The satellites on up to two threads (astro/core/parallel_for.hpp); each result is that of propagate().
  std::vector<std::vector<astro::CartesianState>> propagate_many(const std::vector<Request>& requests,
                                                                 const std::vector<astro::Epoch>& epochs) const override;

 private:
  astro::Propagator propagator_;
  std::map<std::string, std::shared_ptr<const astro::ForceModel>> forces_;
};

/// Propagator settings of the truth model: RKF7(8), rel 1e-9, abs 1e-3 m, steps of at most 300 s, stepping onto the
/// 900 s record samples and onto every change of drag mode (ScheduleAttitudeLaw::switch_epochs), so that no step
/// straddles a jump of the force. Over one day at 505 km (EGM96 10x10, NRLMSISE-00, four high-drag pulses per orbit
/// and a 10 % duty cycle) against the same stops at rel 1e-13 and steps <= 30 s: 7 m of absolute position (the
/// common along-track phase error of the integrator) and < 0.5 m of relative along-track position between two
/// satellites (TruthPropagatorOptions test), at ~6 300 force evaluations per satellite-day. The settings before
/// session 9 (rel 1e-10, 300 s samples, stepping across the switches) took 7 500 and were 10-30 m off in the
/// relative position: the steps across switches dominated the error.
astro::PropagatorOptions truth_propagator_options();

/// The truth's propagation from `initial` onto the ascending `samples` (all after initial.epoch), stepping also onto
/// every mode change of `law` - the attitude law of `force` - in between (ScheduleAttitudeLaw::switch_epochs), so
/// that no step straddles a jump of the force. The result holds the states at `samples` only (a prefix of them
/// when the propagation stops early; the summary says why).
astro::TrajectoryResult propagate_truth(const astro::PropagatorOptions& options, const astro::ForceModel& force,
                                        const ScheduleAttitudeLaw& law, const astro::CartesianState& initial,
                                        const std::vector<astro::Epoch>& samples);

/// Propagator settings of the controller's one-day fits of mean theta, theta_dot and a from an OD state: the truth's
/// integrator at rel 1e-8, abs 1e-2 m, i.e. one RKF7(8) step per 300 s sample (half the force evaluations of rel
/// 1e-10, the fits' settings before session 9). The
/// absolute error is tens of metres per day, but it is common to satellites in the same orbit and cancels in the
/// relative state: against a rel 1e-12 reference the fitted theta moves by < 1e-7 rad, theta_dot by < 1e-6
/// rad/day (the 10 m / 1 cm/s OD noise alone gives 4e-4 rad/day, 1 sigma) and mean a by < 1 cm
/// (FitPropagatorOptions test).
astro::PropagatorOptions fit_propagator_options();

}  // namespace dragfleet::sim
