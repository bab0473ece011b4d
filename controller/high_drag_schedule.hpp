#pragma once
// High-drag command windows of one satellite (Planet's binary low/high-drag commands as they are uploaded) and the
// attitude law that flies them, optionally interrupted by a duty cycle (imaging and downlink windows, during
// which the satellite is in neither commanded attitude: Foster et al., "Results", first bullet).
#include <memory>
#include <vector>

#include "astro/propagation/force_model.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::controller {

struct DragWindow {
  astro::Epoch start;  //!< high drag from here ...
  astro::Epoch end;    //!< ... to here (exclusive)
  /// Fraction of the window in high drag (Planet's station-keeping mode: 25 %), spread over it as the first
  /// duty * P seconds of every period P (one orbit) counted from the window start.
  double duty = 1.0;
};

/// Sorted, non-overlapping high-drag windows; outside them the satellite is in low drag.
class HighDragSchedule {
 public:
  HighDragSchedule() = default;
  /// Sorts and merges touching windows of equal duty; throws InvalidArgument for a window with end < start, a
  /// duty outside (0, 1], overlapping windows of different duty, or a non-positive period.
  explicit HighDragSchedule(std::vector<DragWindow> windows, double duty_period_s = 5677.0);
  double duty_period_s() const { return duty_period_s_; }
  bool high_drag_at(const astro::Epoch& t) const;
  const std::vector<DragWindow>& windows() const { return windows_; }
  /// Duty-weighted seconds of high drag inside [from, to).
  double high_drag_seconds(const astro::Epoch& from, const astro::Epoch& to) const;
  /// The epochs in (from, to) at which high_drag_at may change: window starts and ends, and inside a partial-duty
  /// window the ends and starts of its pulses. Ascending. The truth propagation steps onto them, so that no
  /// integration step straddles a change of drag mode.
  std::vector<astro::Epoch> switch_epochs(const astro::Epoch& from, const astro::Epoch& to) const;
  /// Keeps the windows before `t` and appends `later` (windows of a new plan from t on).
  HighDragSchedule replaced_from(const astro::Epoch& t, const HighDragSchedule& later) const;

 private:
  std::vector<DragWindow> windows_;
  double duty_period_s_ = 5677.0;
};

/// Periodic duty cycle: in every cycle of `period_s`, the satellite spends `fraction` of the time in neither mode,
/// starting at `phase_s` into the cycle. fraction = 0 disables it.
struct DutyCycle {
  double period_s = 5677.0;  //!< [s] one orbit at ~510 km
  double fraction = 0.0;     //!< [0, 1)
  double phase_s = 0.0;      //!< [s]
  bool busy_at(const astro::Epoch& t, const astro::Epoch& reference) const;
  /// The epochs in (from, to) at which busy_at may change (starts and ends of the busy windows), ascending.
  std::vector<astro::Epoch> switch_epochs(const astro::Epoch& from, const astro::Epoch& to,
                                          const astro::Epoch& reference) const;
};

/// Attitude law of a Planet-style satellite: DragMode from the schedule, kNeither inside duty-cycle windows.
class ScheduleAttitudeLaw final : public astro::AttitudeLaw {
 public:
  ScheduleAttitudeLaw(std::shared_ptr<const HighDragSchedule> schedule, DutyCycle duty = {},
                      astro::Epoch duty_reference = {});
  astro::Attitude attitude(const astro::Epoch& epoch, const astro::Vec3& r_eci_m,
                           const astro::Vec3& v_eci_m_s) const override;
  /// The epochs in (from, to) at which the mode may change (schedule and duty cycle), ascending, no repeats.
  std::vector<astro::Epoch> switch_epochs(const astro::Epoch& from, const astro::Epoch& to) const;

 private:
  std::shared_ptr<const HighDragSchedule> schedule_;
  DutyCycle duty_;
  astro::Epoch duty_reference_;
};

}  // namespace dragfleet::controller
