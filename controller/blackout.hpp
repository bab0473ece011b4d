#pragma once
// Drag-mode blackouts (issue 24): per satellite, time intervals in which the drag mode is fixed - for phasing, no
// high drag (the satellite stays in low drag, its attitude free for what pre-empts the drag modes: imaging,
// downlink, power or thermal limits). The flown schedule is the uplinked one minus the blackouts: a high-drag
// window is cut at each blackout's start and resumed at its end, and outside the blackouts nothing changes (a
// partial-duty window keeps the phase of its pulses: where it meets a blackout it is flown as its pulses).
//
// Sources:
//  - rules evaluated on the satellite's predicted trajectory over `span_s` from the plan's epoch:
//    kNoHighDragInEclipse (blackout while the satellite is in the Earth's shadow, penumbra or umbra, conical model
//    of astro/ephemeris/eclipse.hpp with the Sun of astro/ephemeris/sun_position.hpp), kNoHighDragInSunlight
//    (the complement: high drag in eclipse only), and no high drag within `near_contact_s` of each ground-station
//    contact (the deployment's stations, those of the uplink option; [rise - N, set + N]);
//  - operator windows per satellite (absolute UTC intervals, applied whatever the span).
// Beyond the span the rules cannot be checked, so a satellite under a rule flies no high drag there (a blackout
// "unpredicted" from the span's end; the next cycle re-plans long before). Shadow entry and exit are the roots of
// the shadow's penumbra margin on the cubic-Hermite interpolated trajectory (TOMS 748 to time_tolerance_s); every
// rule blackout is widened to whole seconds (start down, end up: commands are timed to the second).
//
// Pure: trajectories, contacts, schedules and options in, blackouts and schedules out.
#include <string>
#include <vector>

#include "astro/frames/earth_orientation.hpp"
#include "astro/time/epoch.hpp"
#include "controller/close_approach_screen.hpp"
#include "controller/contact_predictor.hpp"
#include "controller/high_drag_schedule.hpp"

namespace dragfleet::controller {

enum class BlackoutRule {
  kNoHighDragInEclipse,   //!< "no_high_drag_in_eclipse"
  kNoHighDragInSunlight,  //!< "no_high_drag_in_sunlight"
};
const char* to_string(BlackoutRule rule);
/// The rule of a name (as to_string); InvalidArgument for anything else.
BlackoutRule blackout_rule_of(const std::string& name);

/// An operator's window: `satellite` flies no high drag in [start, end).
struct BlackoutWindow {
  std::string satellite;
  astro::Epoch start, end;
  bool operator==(const BlackoutWindow&) const = default;
};

/// One blackout of one satellite: no high drag in [start, end).
struct Blackout {
  astro::Epoch start, end;
  /// "eclipse", "sunlight", "contact <station>", "operator", "unpredicted" (beyond the rules' span) or
  /// "prediction_failed" (the trajectory could not be predicted: no high drag over the span and beyond).
  std::string reason;
  bool operator==(const Blackout&) const = default;
};

struct BlackoutOptions {
  std::vector<BlackoutRule> rules;
  double near_contact_s = 0.0;            //!< [s] no high drag this long before a contact's rise and after its set; 0 = off
  std::vector<BlackoutWindow> windows;    //!< the operator's
  double span_s = 2.0 * 86400.0;          //!< [s] rules evaluated from the plan's epoch (the rest: "unpredicted")
  double sample_step_s = 60.0;            //!< [s] trajectory sampling (when the uplink's trajectory is not there)
  double time_tolerance_s = 1e-3;         //!< [s] on shadow entry and exit
  /// Rules that need the satellite's predicted trajectory.
  bool needs_trajectories() const { return !rules.empty() || near_contact_s > 0.0; }
  bool any() const { return needs_trajectories() || !windows.empty(); }
  void validate() const;  //!< throws InvalidArgument naming the option
};

/// The intervals of `trajectory` in the Earth's shadow (penumbra or umbra), Sun in GCRF through `earth`; an
/// interval open at the trajectory's ends is clipped there. Exact (not widened). InvalidArgument for fewer than two
/// samples.
std::vector<Blackout> shadow_intervals(const SampledTrajectory& trajectory, const astro::EarthOrientation& earth,
                                       double time_tolerance_s = 1e-3);

/// Every blackout of one satellite over the plan made at `epoch`: the rules on `trajectory` (nullptr: it could not
/// be predicted - one "prediction_failed" blackout from `epoch` on when a rule needs it), its `contacts` (those of
/// this satellite) and the operator's windows for `satellite_id`. Sorted by start; they may overlap.
std::vector<Blackout> satellite_blackouts(const std::string& satellite_id, const astro::Epoch& epoch,
                                          const SampledTrajectory* trajectory, const std::vector<Contact>& contacts,
                                          const BlackoutOptions& options, const astro::EarthOrientation& earth);

/// `schedule` with no high drag inside any of `blackouts`, unchanged outside them.
HighDragSchedule without_blackouts(const HighDragSchedule& schedule, const std::vector<Blackout>& blackouts);

}  // namespace dragfleet::controller
