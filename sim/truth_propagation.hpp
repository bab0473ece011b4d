#pragma once
// The truth model's propagation (sim/ only): the integrator settings and the propagation onto the record samples
// and every drag-mode change of a satellite's attitude law.
#include <vector>

#include "astro/propagation/propagator.hpp"
#include "controller/high_drag_schedule.hpp"

namespace dragfleet::sim {

/// Propagator settings of the truth model: RKF7(8), rel 1e-9, abs 1e-3 m, steps of at most 300 s, stepping onto the
/// 900 s record samples and onto every change of drag mode (controller::ScheduleAttitudeLaw::switch_epochs), so that no step
/// straddles a jump of the force. Over one day at 505 km (EGM96 10x10, NRLMSISE-00, four high-drag pulses per orbit
/// and a 10 % duty cycle) against the same stops at rel 1e-13 and steps <= 30 s: 7 m of absolute position (the
/// common along-track phase error of the integrator) and < 0.5 m of relative along-track position between two
/// satellites (TruthPropagatorOptions test), at ~6 300 force evaluations per satellite-day. The settings before
/// session 9 (rel 1e-10, 300 s samples, stepping across the switches) took 7 500 and were 10-30 m off in the
/// relative position: the steps across switches dominated the error.
astro::PropagatorOptions truth_propagator_options();

/// The truth's propagation from `initial` onto the ascending `samples` (all after initial.epoch), stepping also onto
/// every mode change of `law` - the attitude law of `force` - in between (controller::ScheduleAttitudeLaw::switch_epochs), so
/// that no step straddles a jump of the force. The result holds the states at `samples` only (a prefix of them
/// when the propagation stops early; the summary says why).
astro::TrajectoryResult propagate_truth(const astro::PropagatorOptions& options, const astro::ForceModel& force,
                                        const controller::ScheduleAttitudeLaw& law, const astro::CartesianState& initial,
                                        const std::vector<astro::Epoch>& samples);

}  // namespace dragfleet::sim
