#pragma once
// Uplink at ground-station contacts (issue 24). A plan made at the cycle epoch t0 reaches a satellite only at a
// contact: the commands are ready to send at t0 + latency_s (the OD cut-off, planning and review), go up in the
// first contact that still has uplink_duration_s of visibility after that, and are in force from the end of the
// upload ("effective"). Until then the satellite flies what is on board (the commands of earlier plans); no window
// of the new plan before `effective` is flown, and none is sent. With no usable contact within the search span the
// new plan is not uplinked at all and the on-board commands stay in force.
//
// Pure: contacts, schedules and options in, the uplink and the flown schedule out.
#include <optional>
#include <string>
#include <vector>

#include "astro/time/epoch.hpp"
#include "controller/contact_predictor.hpp"
#include "controller/high_drag_schedule.hpp"

namespace dragfleet::controller {

struct UplinkOptions {
  /// Off: commands act from the cycle epoch (a network that can always reach the fleet; the default).
  bool enabled = false;
  double latency_s = 0.0;             //!< [s] from the cycle epoch until the commands are ready to send
  double uplink_duration_s = 60.0;    //!< [s] of contact the upload needs; the commands act from its end
  double search_span_s = 86400.0;     //!< [s] contacts are looked for this far after the cycle epoch
  double sample_step_s = 60.0;        //!< [s] trajectory sampling of the contact search (contact_predictor.hpp)
  /// The deployment's stations (the daemon's [ground_stations], a scenario's ground_stations); not an option of
  /// the codec: a fleet names no stations, the deployment has them.
  std::vector<GroundStation> stations;
  /// Throws InvalidArgument naming the option (ranges and stations; that stations are given when enabled is
  /// checked by the campaign, which has them: a fleet's settings name none).
  void validate() const;
};

/// The contact one satellite's new commands go up at.
struct Uplink {
  std::string station;
  astro::Epoch rise, set;   //!< the contact
  astro::Epoch effective;   //!< the commands are on board and in force from here
};

/// The first of `contacts` (of one satellite, any order) that still has uplink_duration_s of visibility after
/// `ready`: effective = max(rise, ready) + uplink_duration_s, rounded up to the whole second (commands are timed to
/// the second) and still inside the pass. nullopt when none has.
std::optional<Uplink> choose_uplink(const std::vector<Contact>& contacts, const astro::Epoch& ready,
                                    double uplink_duration_s);

/// What the satellite flies: `on_board` before the uplink takes effect, `planned` from then on (nullopt: the plan
/// is not uplinked and `on_board` stays in force).
HighDragSchedule flown_after_uplink(const HighDragSchedule& on_board, const HighDragSchedule& planned,
                                    const std::optional<Uplink>& uplink);

/// The windows sent at the uplink: those of `flown` from uplink.effective on (a window in progress then is sent
/// from `effective`). None of them starts before the contact.
std::vector<DragWindow> windows_to_send(const HighDragSchedule& flown, const Uplink& uplink);

}  // namespace dragfleet::controller
