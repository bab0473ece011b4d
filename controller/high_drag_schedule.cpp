#include "controller/high_drag_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "astro/core/errors.hpp"

namespace dragfleet::controller {

HighDragSchedule::HighDragSchedule(std::vector<DragWindow> windows, double duty_period_s)
    : duty_period_s_(duty_period_s) {
  if (!(duty_period_s_ > 0.0)) throw InvalidArgument("high-drag schedule: duty period must be > 0");
  for (const auto& w : windows) {
    if (w.end < w.start) {
      throw InvalidArgument("high-drag window ends (" + w.end.to_iso8601_utc() + ") before it starts (" +
                            w.start.to_iso8601_utc() + ")");
    }
    if (!(w.duty > 0.0 && w.duty <= 1.0)) {
      throw InvalidArgument("high-drag window at " + w.start.to_iso8601_utc() + ": duty must be in (0, 1]");
    }
  }
  std::sort(windows.begin(), windows.end(), [](const DragWindow& a, const DragWindow& b) { return a.start < b.start; });
  for (const auto& w : windows) {
    if (w.end == w.start) continue;
    if (!windows_.empty() && w.start <= windows_.back().end) {
      if (w.start < windows_.back().end && w.duty != windows_.back().duty) {
        throw InvalidArgument("high-drag windows overlap at " + w.start.to_iso8601_utc() + " with different duty");
      }
      if (w.duty == windows_.back().duty) {
        if (w.end > windows_.back().end) windows_.back().end = w.end;
        continue;
      }
    }
    windows_.push_back(w);
  }
}

bool HighDragSchedule::high_drag_at(const astro::Epoch& t) const {
  // First window starting after t; the one before it is the only candidate.
  auto it = std::upper_bound(windows_.begin(), windows_.end(), t,
                             [](const astro::Epoch& x, const DragWindow& w) { return x < w.start; });
  if (it == windows_.begin()) return false;
  --it;
  if (!(t < it->end)) return false;
  if (it->duty >= 1.0) return true;
  const double x = std::fmod(t - it->start, duty_period_s_);
  return x < it->duty * duty_period_s_;
}

double HighDragSchedule::high_drag_seconds(const astro::Epoch& from, const astro::Epoch& to) const {
  double total = 0.0;
  for (const auto& w : windows_) {
    const astro::Epoch a = std::max(w.start, from);
    const astro::Epoch b = std::min(w.end, to);
    if (a < b) total += (b - a) * w.duty;
  }
  return total;
}

std::vector<astro::Epoch> HighDragSchedule::switch_epochs(const astro::Epoch& from, const astro::Epoch& to) const {
  std::vector<astro::Epoch> out;
  const auto add = [&](const astro::Epoch& e) {
    if (from < e && e < to) out.push_back(e);
  };
  for (const auto& w : windows_) {
    if (!(w.start < to) || !(from < w.end)) continue;
    add(w.start);
    if (w.duty < 1.0) {
      // Pulses: high for duty * P from start + k P; only the periods that overlap (from, to).
      const double span = w.end - w.start;
      const double first = std::max(0.0, std::floor((from - w.start) / duty_period_s_));
      for (double k = first; k * duty_period_s_ < span && w.start + k * duty_period_s_ < to; k += 1.0) {
        if (k > 0.0) add(w.start + k * duty_period_s_);
        const double off = k * duty_period_s_ + w.duty * duty_period_s_;
        if (off < span) add(w.start + off);
      }
    }
    add(w.end);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

HighDragSchedule HighDragSchedule::replaced_from(const astro::Epoch& t, const HighDragSchedule& later) const {
  std::vector<DragWindow> out;
  for (const auto& w : windows_) {
    if (w.start >= t) continue;
    out.push_back({w.start, std::min(w.end, t), w.duty});
  }
  for (const auto& w : later.windows()) {
    if (w.end <= t) continue;
    out.push_back({std::max(w.start, t), w.end, w.duty});
  }
  return HighDragSchedule(std::move(out), later.duty_period_s());
}

bool DutyCycle::busy_at(const astro::Epoch& t, const astro::Epoch& reference) const {
  if (fraction <= 0.0) return false;
  double x = std::fmod((t - reference) - phase_s, period_s);
  if (x < 0.0) x += period_s;
  return x < fraction * period_s;
}

std::vector<astro::Epoch> DutyCycle::switch_epochs(const astro::Epoch& from, const astro::Epoch& to,
                                                 const astro::Epoch& reference) const {
  std::vector<astro::Epoch> out;
  if (fraction <= 0.0) return out;
  // Busy from reference + phase + k P to there + fraction P (busy_at).
  const double k0 = std::floor(((from - reference) - phase_s) / period_s) - 1.0;
  for (double k = k0;; k += 1.0) {
    const astro::Epoch start = reference + (phase_s + k * period_s);
    if (!(start < to)) break;
    const astro::Epoch end = reference + (phase_s + k * period_s + fraction * period_s);
    if (from < start) out.push_back(start);
    if (from < end && end < to) out.push_back(end);
  }
  return out;
}

ScheduleAttitudeLaw::ScheduleAttitudeLaw(std::shared_ptr<const HighDragSchedule> schedule, DutyCycle duty,
                                         astro::Epoch duty_reference)
    : schedule_(std::move(schedule)), duty_(duty), duty_reference_(duty_reference) {
  if (!schedule_) throw InvalidArgument("ScheduleAttitudeLaw: null schedule");
  if (!(duty_.fraction >= 0.0 && duty_.fraction < 1.0) || !(duty_.period_s > 0.0)) {
    throw InvalidArgument("duty cycle: fraction must be in [0, 1) and period > 0");
  }
}

astro::Attitude ScheduleAttitudeLaw::attitude(const astro::Epoch& epoch, const astro::Vec3&, const astro::Vec3&) const {
  astro::Attitude a;
  if (duty_.busy_at(epoch, duty_reference_)) {
    a.mode = astro::DragMode::kNeither;
  } else {
    a.mode = schedule_->high_drag_at(epoch) ? astro::DragMode::kHigh : astro::DragMode::kLow;
  }
  return a;
}

std::vector<astro::Epoch> ScheduleAttitudeLaw::switch_epochs(const astro::Epoch& from, const astro::Epoch& to) const {
  std::vector<astro::Epoch> out = schedule_->switch_epochs(from, to);
  for (const auto& e : duty_.switch_epochs(from, to, duty_reference_)) out.push_back(e);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace dragfleet::controller
