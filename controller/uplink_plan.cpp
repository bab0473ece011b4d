#include "controller/uplink_plan.hpp"

#include <algorithm>
#include <string>

#include "astro/core/errors.hpp"

namespace dragfleet::controller {

void UplinkOptions::validate() const {
  auto check = [](bool ok, const char* name, double v, const char* range) {
    if (!ok) throw InvalidArgument(std::string("uplink: ") + name + " = " + std::to_string(v) + " must be " + range);
  };
  check(latency_s >= 0.0 && latency_s <= 7.0 * 86400.0, "latency_s", latency_s, "in [0, 7 days]");
  check(uplink_duration_s >= 0.0 && uplink_duration_s <= 3600.0, "uplink_duration_s", uplink_duration_s,
        "in [0, 3600]");
  check(search_span_s >= 3600.0 && search_span_s <= 7.0 * 86400.0, "search_span_s", search_span_s,
        "in [1 h, 7 days]");
  check(sample_step_s >= 10.0 && sample_step_s <= 300.0, "sample_step_s", sample_step_s, "in [10, 300]");
  for (const auto& s : stations) s.validate();
}

std::optional<Uplink> choose_uplink(const std::vector<Contact>& contacts, const astro::Epoch& ready,
                                    double uplink_duration_s) {
  std::optional<Uplink> best;
  for (const auto& c : contacts) {
    const astro::Epoch start = std::max(c.rise, ready);
    // The upload must fit inside the pass: a pass clipped at the end of the search span counts only as far as
    // the span reaches (it may set right after).
    if (c.set - start < uplink_duration_s) continue;
    // Commands are timed to the whole second (what a command table holds; the daemon stores epochs in ns).
    const astro::Epoch end = start + uplink_duration_s;
    const astro::Epoch effective =
        end.tai_fraction_seconds() > 0.0 ? astro::Epoch::from_tai_parts(end.tai_whole_seconds() + 1, 0.0) : end;
    if (effective > c.set) continue;
    if (!best || effective < best->effective) best = Uplink{c.station, c.rise, c.set, effective};
  }
  return best;
}

HighDragSchedule flown_after_uplink(const HighDragSchedule& on_board, const HighDragSchedule& planned,
                                    const std::optional<Uplink>& uplink) {
  if (!uplink) return on_board;
  return on_board.replaced_from(uplink->effective, planned);
}

std::vector<DragWindow> windows_to_send(const HighDragSchedule& flown, const Uplink& uplink) {
  std::vector<DragWindow> out;
  for (const auto& w : flown.windows()) {
    if (w.end <= uplink.effective) continue;
    out.push_back({std::max(w.start, uplink.effective), w.end, w.duty});
  }
  return out;
}

}  // namespace dragfleet::controller
