#include "controller/blackout_options_codec.hpp"

#include <algorithm>
#include <string>
#include <utility>

namespace dragfleet::controller {

void read_blackout_options(JsonObjectReader& r, BlackoutOptions& b) {
  if (const nlohmann::json* rules = r.object("blackout_rules")) {
    if (!rules->is_array()) r.fail("blackout_rules", "must be an array of rule names");
    b.rules.clear();
    for (const auto& name : *rules) {
      if (!name.is_string()) r.fail("blackout_rules", "must be an array of rule names");
      try {
        const BlackoutRule rule = blackout_rule_of(name.get<std::string>());
        if (std::find(b.rules.begin(), b.rules.end(), rule) != b.rules.end()) {
          r.fail("blackout_rules", "names '" + name.get<std::string>() + "' twice");
        }
        b.rules.push_back(rule);
      } catch (const OptionsError&) {
        throw;
      } catch (const InvalidArgument& e) {
        r.fail("blackout_rules", e.what());
      }
    }
  }
  b.near_contact_s = from_settings_unit(
      r.number("no_high_drag_near_contact_min", to_settings_unit(b.near_contact_s, kMinutes), 0.0, 1440.0), kMinutes);
  b.span_s = from_settings_unit(r.number("blackout_span_hours", to_settings_unit(b.span_s, kHours), 1.0, 168.0), kHours);
  b.sample_step_s = r.number("blackout_sample_step_s", b.sample_step_s, 10.0, 300.0);
  if (const nlohmann::json* windows = r.object("blackout_windows")) {
    if (!windows->is_array()) r.fail("blackout_windows", "must be an array of {satellite, start, end}");
    b.windows.clear();
    for (std::size_t i = 0; i < windows->size(); ++i) {
      const std::string path = r.key("blackout_windows") + "[" + std::to_string(i) + "]";
      const nlohmann::json& item = (*windows)[i];
      if (!item.is_object()) r.fail_at(path, "must be an object {satellite, start, end}");
      JsonObjectReader w(item, path, r.source());
      BlackoutWindow bw;
      bw.satellite = w.required_string("satellite");
      for (const auto& [key, epoch] : {std::pair<const char*, astro::Epoch*>{"start", &bw.start}, {"end", &bw.end}}) {
        const std::string text = w.required_string(key);
        try {
          *epoch = astro::Epoch::parse_iso8601(text);
        } catch (const Error& e) {
          w.fail(key, "'" + text + "' is not an ISO-8601 UTC time (" + e.what() + ")");
        }
      }
      if (!(bw.start < bw.end)) w.fail("end", "must be after start");
      w.finish();
      b.windows.push_back(std::move(bw));
    }
  }
}

nlohmann::json blackout_options_json(const BlackoutOptions& b) {
  nlohmann::json rules = nlohmann::json::array(), windows = nlohmann::json::array();
  for (const auto r : b.rules) rules.push_back(to_string(r));
  for (const auto& w : b.windows) {
    windows.push_back({{"satellite", w.satellite}, {"start", w.start.to_iso8601_utc(6)}, {"end", w.end.to_iso8601_utc(6)}});
  }
  return {{"blackout_rules", rules},
          {"no_high_drag_near_contact_min", to_settings_unit(b.near_contact_s, kMinutes)},
          {"blackout_windows", windows},
          {"blackout_span_hours", to_settings_unit(b.span_s, kHours)},
          {"blackout_sample_step_s", b.sample_step_s}};
}

}  // namespace dragfleet::controller
