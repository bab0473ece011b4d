#include "controller/blackout.hpp"

#include <cstdint>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <boost/math/tools/roots.hpp>

#include "astro/core/errors.hpp"
#include "astro/ephemeris/eclipse.hpp"
#include "astro/ephemeris/sun_position.hpp"

namespace dragfleet::controller {

namespace {

constexpr std::uintmax_t kMaxIterations = 200;
/// "To the end of the schedule": a blackout that lasts (a century) past anything a plan holds.
constexpr double kForeverS = 100.0 * 365.25 * 86400.0;

astro::Epoch floor_second(const astro::Epoch& t) { return astro::Epoch::from_tai_parts(t.tai_whole_seconds(), 0.0); }
astro::Epoch ceil_second(const astro::Epoch& t) {
  return t.tai_fraction_seconds() > 0.0 ? astro::Epoch::from_tai_parts(t.tai_whole_seconds() + 1, 0.0) : t;
}

/// t on the whole TAI nanosecond: the daemon stores and serves command epochs so (storage/epoch_codec), and a pulse
/// cut here starts and ends at arbitrary instants - quantised, the simulator in process and a satellite flying the
/// daemon's served commands fly the same windows to the bit (with partial duties and the eclipse rule they differed
/// by < 0.5 ns, enough for the plans of the two to part in the ninth digit of a duty after a few days).
/// Rounded down for the head's end and up for the tail's start, so that they keep their side of the blackout.
astro::Epoch on_nanosecond(const astro::Epoch& t, astro::Epoch::NsRounding rounding = astro::Epoch::NsRounding::kNearest) {
  return astro::Epoch::from_tai_nanoseconds(t.to_tai_nanoseconds(rounding));
}

/// The penumbra margin along the trajectory at seconds since its first sample (> 0 sunlit).
struct ShadowMargin {
  const SampledTrajectory& trajectory;
  const astro::EarthOrientation& earth;
  astro::Epoch t0;
  double at(const astro::Epoch& t, const astro::Vec3& r_m) const {
    return astro::conical_shadow(r_m, astro::sun_position_gcrf_m(t, earth)).penumbra_margin_rad;
  }
  double operator()(double x) const {
    const astro::Epoch t = t0 + x;
    return at(t, interpolate_state(trajectory, t).r_eci_m);
  }
};

/// The windows of `w` (one window) outside [a, b), its pulses where it overlaps (partial duty: each pulse a
/// full-duty window, so that the pulses keep their phase from w.start). Appends to `out`.
void cut(const DragWindow& w, const astro::Epoch& a, const astro::Epoch& b, double period_s,
         std::vector<DragWindow>& out) {
  if (!(a < w.end) || !(w.start < b)) {
    out.push_back(w);
    return;
  }
  if (w.duty >= 1.0) {
    if (w.start < a) out.push_back({w.start, a, 1.0});
    if (b < w.end) out.push_back({b, w.end, 1.0});
    return;
  }
  // Whole periods of the window that overlap [a, b): [k0, k1) (counted from w.start).
  // (Guarded against rounding: the head ends at or before a, the tail starts at or after b.)
  double k0 = std::max(0.0, std::floor((a - w.start) / period_s));
  while (k0 > 0.0 && a < w.start + k0 * period_s) k0 -= 1.0;
  const bool tail = b < w.end;
  double k1 = std::ceil((std::min(b, w.end) - w.start) / period_s);
  while (tail && w.start + k1 * period_s < b) k1 += 1.0;
  const astro::Epoch p0 = on_nanosecond(w.start + k0 * period_s, astro::Epoch::NsRounding::kDown);
  const astro::Epoch p1 = on_nanosecond(w.start + k1 * period_s, astro::Epoch::NsRounding::kUp);
  if (w.start < p0) out.push_back({w.start, p0, w.duty});
  for (double k = k0; k < k1; k += 1.0) {
    const astro::Epoch ps = on_nanosecond(w.start + k * period_s);
    const astro::Epoch pe = std::min(w.end, on_nanosecond(w.start + (k * period_s + w.duty * period_s)));
    if (!(ps < pe)) continue;
    if (ps < a) out.push_back({ps, std::min(pe, a), 1.0});
    if (b < pe) out.push_back({std::max(ps, b), pe, 1.0});
  }
  if (tail && p1 < w.end) out.push_back({p1, w.end, w.duty});
}

}  // namespace

const char* to_string(BlackoutRule rule) {
  switch (rule) {
    case BlackoutRule::kNoHighDragInEclipse: return "no_high_drag_in_eclipse";
    case BlackoutRule::kNoHighDragInSunlight: return "no_high_drag_in_sunlight";
  }
  return "?";
}

BlackoutRule blackout_rule_of(const std::string& name) {
  for (const auto r : {BlackoutRule::kNoHighDragInEclipse, BlackoutRule::kNoHighDragInSunlight}) {
    if (name == to_string(r)) return r;
  }
  throw InvalidArgument("blackout rule '" + name + "' is not one of no_high_drag_in_eclipse, no_high_drag_in_sunlight");
}

void BlackoutOptions::validate() const {
  if (!(near_contact_s >= 0.0 && near_contact_s <= 86400.0)) {
    throw InvalidArgument("blackouts: near_contact_s = " + std::to_string(near_contact_s) + " must be in [0, 1 day]");
  }
  if (!(span_s >= 3600.0 && span_s <= 7.0 * 86400.0)) {
    throw InvalidArgument("blackouts: span_s = " + std::to_string(span_s) + " must be in [1 h, 7 days]");
  }
  if (!(sample_step_s >= 10.0 && sample_step_s <= 300.0)) {
    throw InvalidArgument("blackouts: sample_step_s = " + std::to_string(sample_step_s) + " must be in [10, 300]");
  }
  if (!(time_tolerance_s > 0.0 && time_tolerance_s <= 1.0)) {
    throw InvalidArgument("blackouts: time_tolerance_s must be in (0, 1]");
  }
  for (const auto& w : windows) {
    if (w.satellite.empty()) throw InvalidArgument("blackout window: empty satellite");
    if (!(w.start < w.end)) {
      throw InvalidArgument("blackout window of '" + w.satellite + "': end " + w.end.to_iso8601_utc() +
                            " is not after start " + w.start.to_iso8601_utc());
    }
  }
}

std::vector<Blackout> shadow_intervals(const SampledTrajectory& trajectory, const astro::EarthOrientation& earth,
                                       double time_tolerance_s) {
  const auto& s = trajectory.states;
  if (s.size() < 2) throw InvalidArgument("shadow: '" + trajectory.id + "' has fewer than two samples");
  const ShadowMargin g{trajectory, earth, s.front().epoch};
  std::vector<double> m(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) m[k] = g.at(s[k].epoch, s[k].r_eci_m);
  const auto root = [&](std::size_t k) {
    std::uintmax_t iterations = kMaxIterations;
    const auto [lo, hi] = boost::math::tools::toms748_solve(
        g, s[k].epoch - g.t0, s[k + 1].epoch - g.t0,
        [time_tolerance_s](double l, double h) { return std::abs(h - l) <= time_tolerance_s; }, iterations);
    return g.t0 + 0.5 * (lo + hi);
  };
  // The margin changes sign once per entry and exit: a shadow pass lasts > 30 min and the sunlit arc > 50 min in
  // low orbit, far longer than any sampling the options allow (<= 300 s).
  std::vector<Blackout> out;
  std::optional<astro::Epoch> entry;
  if (m.front() < 0.0) entry = s.front().epoch;
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    if ((m[k] < 0.0) == (m[k + 1] < 0.0)) continue;
    const astro::Epoch t = root(k);
    if (m[k + 1] < 0.0) {
      entry = t;
    } else if (entry) {
      out.push_back({*entry, t, "eclipse"});
      entry.reset();
    }
  }
  if (entry) out.push_back({*entry, s.back().epoch, "eclipse"});
  return out;
}

std::vector<Blackout> satellite_blackouts(const std::string& satellite_id, const astro::Epoch& epoch,
                                          const SampledTrajectory* trajectory, const std::vector<Contact>& contacts,
                                          const BlackoutOptions& options, const astro::EarthOrientation& earth) {
  std::vector<Blackout> out;
  if (options.needs_trajectories()) {
    if (!trajectory || trajectory->states.size() < 2) {
      out.push_back({floor_second(epoch), epoch + kForeverS, "prediction_failed"});
    } else {
      const astro::Epoch from = trajectory->states.front().epoch;
      const astro::Epoch to = std::min(trajectory->states.back().epoch, epoch + options.span_s);
      const bool eclipse = std::count(options.rules.begin(), options.rules.end(), BlackoutRule::kNoHighDragInEclipse);
      const bool sunlight =
          std::count(options.rules.begin(), options.rules.end(), BlackoutRule::kNoHighDragInSunlight);
      if (eclipse || sunlight) {
        std::vector<Blackout> shadow = shadow_intervals(*trajectory, earth, options.time_tolerance_s);
        std::erase_if(shadow, [&](const Blackout& b) { return !(b.start < to); });
        for (auto& b : shadow) b.end = std::min(b.end, to);
        if (eclipse) {
          for (const auto& b : shadow) out.push_back({floor_second(b.start), ceil_second(b.end), "eclipse"});
        }
        if (sunlight) {  // the sunlit arcs between the shadows, over [from, to)
          astro::Epoch t = from;
          for (const auto& b : shadow) {
            if (t < b.start) out.push_back({floor_second(t), ceil_second(b.start), "sunlight"});
            t = std::max(t, b.end);
          }
          if (t < to) out.push_back({floor_second(t), ceil_second(to), "sunlight"});
        }
      }
      if (options.near_contact_s > 0.0) {
        for (const auto& c : contacts) {
          if (!(c.rise < to)) continue;
          out.push_back({floor_second(c.rise - options.near_contact_s), ceil_second(c.set + options.near_contact_s),
                         "contact " + c.station});
        }
      }
      out.push_back({ceil_second(to), epoch + kForeverS, "unpredicted"});
    }
  }
  for (const auto& w : options.windows) {
    if (w.satellite == satellite_id) out.push_back({w.start, w.end, "operator"});
  }
  std::stable_sort(out.begin(), out.end(), [](const Blackout& a, const Blackout& b) { return a.start < b.start; });
  return out;
}

HighDragSchedule without_blackouts(const HighDragSchedule& schedule, const std::vector<Blackout>& blackouts) {
  std::vector<DragWindow> windows = schedule.windows();
  for (const auto& b : blackouts) {
    if (!(b.start < b.end)) continue;
    std::vector<DragWindow> next;
    next.reserve(windows.size() + 2);
    for (const auto& w : windows) cut(w, b.start, b.end, schedule.duty_period_s(), next);
    windows = std::move(next);
  }
  return HighDragSchedule(std::move(windows), schedule.duty_period_s());
}

}  // namespace dragfleet::controller
