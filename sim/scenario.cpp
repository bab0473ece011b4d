#include "sim/scenario.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

namespace dragfleet::sim {

namespace {

using nlohmann::json;

/// Reads the members of one JSON object, remembering which were used so that finish() can refuse the rest.
class ObjectReader {
 public:
  ObjectReader(const json& obj, std::string path, std::string_view source)
      : obj_(obj), path_(std::move(path)), source_(source) {
    if (!obj_.is_object()) fail(path_.empty() ? "<document>" : path_, "must be an object");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ScenarioError(std::string(source_) + ": '" + key + "' " + what);
  }
  std::string key(const char* k) const { return path_.empty() ? k : path_ + "." + k; }
  bool has(const char* k) const { return obj_.contains(k); }

  double number(const char* k, double fallback, double lo, double hi) {
    used_.insert(k);
    if (!obj_.contains(k)) return fallback;
    const json& v = obj_.at(k);
    if (!v.is_number()) fail(key(k), "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) {
      fail(key(k), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v.dump());
    }
    return x;
  }
  int integer(const char* k, int fallback, int lo, int hi) {
    used_.insert(k);
    if (!obj_.contains(k)) return fallback;
    const json& v = obj_.at(k);
    if (!v.is_number_integer()) fail(key(k), "must be an integer");
    const auto x = v.get<long long>();
    if (x < lo || x > hi) fail(key(k), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(x);
  }
  bool boolean(const char* k, bool fallback) {
    used_.insert(k);
    if (!obj_.contains(k)) return fallback;
    if (!obj_.at(k).is_boolean()) fail(key(k), "must be true or false");
    return obj_.at(k).get<bool>();
  }
  std::string string(const char* k, const std::string& fallback, const std::set<std::string>& allowed = {}) {
    used_.insert(k);
    if (!obj_.contains(k)) return fallback;
    if (!obj_.at(k).is_string()) fail(key(k), "must be a string");
    std::string s = obj_.at(k).get<std::string>();
    if (!allowed.empty() && !allowed.count(s)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(key(k), "must be one of " + list + ", got '" + s + "'");
    }
    return s;
  }
  std::string required_string(const char* k) {
    if (!obj_.contains(k)) fail(key(k), "is required");
    return string(k, "");
  }
  const json* object(const char* k) {
    used_.insert(k);
    if (!obj_.contains(k)) return nullptr;
    return &obj_.at(k);
  }
  std::vector<double> numbers(const char* k) {
    used_.insert(k);
    std::vector<double> out;
    if (!obj_.contains(k)) return out;
    if (!obj_.at(k).is_array()) fail(key(k), "must be an array of numbers");
    for (const auto& v : obj_.at(k)) {
      if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key(k), "must be an array of finite numbers");
      out.push_back(v.get<double>());
    }
    return out;
  }
  void finish() const {
    for (auto it = obj_.begin(); it != obj_.end(); ++it) {
      if (!used_.count(it.key())) fail(key(it.key().c_str()), "is not a known key");
    }
  }
  std::string_view source() const { return source_; }

 private:
  const json& obj_;
  std::string path_;
  std::string_view source_;
  std::set<std::string> used_;
};

}  // namespace

void Scenario::validate() const {
  if (bc_high_kg_m2 >= bc_low_kg_m2) {
    throw ScenarioError(name + ": 'fleet.bc_high_kg_m2' must be smaller than 'fleet.bc_low_kg_m2'");
  }
  if (slots.kind == SlotPlanKind::kCustom && static_cast<int>(slots.angles_deg.size()) < satellites - 1) {
    throw ScenarioError(name + ": 'controller.slots.angles_deg' has " + std::to_string(slots.angles_deg.size()) +
                        " slots for " + std::to_string(satellites - 1) + " non-reference satellites");
  }
  if (slots.kind == SlotPlanKind::kFixedSpacing && !(slots.spacing_deg > 0.0)) {
    throw ScenarioError(name + ": 'controller.slots.spacing_deg' must be > 0");
  }
  if (exponential_match_density_kg_m3.has_value() != exponential_match_altitude_km.has_value()) {
    throw ScenarioError(name + ": 'truth.exponential_match' needs both density_kg_m3 and altitude_km");
  }
  mismatch.validate();
}

Scenario parse_scenario(std::string_view json_text, std::string_view source) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw ScenarioError(std::string(source) + ": not valid JSON: " + e.what());
  }
  Scenario s;
  ObjectReader top(doc, "", source);
  s.name = top.string("name", std::string(source));
  s.description = top.string("description", "");
  (void)top.string("method", "phasing", {"phasing"});  // "lqr" documents go to sim/lqr
  {
    const std::string epoch = top.required_string("epoch");
    try {
      s.epoch = astro::Epoch::parse_iso8601(epoch);
    } catch (const dragfleet::Error& e) {
      top.fail("epoch", std::string("is not a valid UTC epoch: ") + e.what());
    }
  }
  s.days = top.integer("days", s.days, 1, 2000);
  s.seed = static_cast<unsigned long long>(top.integer("seed", 1, 0, 2147483647));

  if (const json* o = top.object("orbit")) {
    ObjectReader r(*o, "orbit", source);
    s.altitude_km = r.number("altitude_km", s.altitude_km, 150.0, 1000.0);
    s.inclination_deg = r.number("inclination_deg", s.inclination_deg, 0.0, 180.0);
    s.raan_deg = r.number("raan_deg", s.raan_deg, -360.0, 360.0);
    s.arg_latitude_deg = r.number("arg_latitude_deg", s.arg_latitude_deg, -360.0, 360.0);
    s.eccentricity = r.number("eccentricity", s.eccentricity, 0.0, 0.05);
    r.finish();
  }
  {
    const json* o = top.object("fleet");
    if (!o) top.fail("fleet", "is required");
    ObjectReader r(*o, "fleet", source);
    s.satellites = r.integer("satellites", s.satellites, 2, 2000);
    s.mass_kg = r.number("mass_kg", s.mass_kg, 1e-3, 1e5);
    if (r.has("bc_low_kg_m2") || r.has("bc_high_kg_m2")) {
      s.bc_low_kg_m2 = r.number("bc_low_kg_m2", 0.0, 1e-3, 1e5);
      s.bc_high_kg_m2 = r.number("bc_high_kg_m2", 0.0, 1e-3, 1e5);
    } else {
      // Or from C_D and the two cross-sections: BC = m / (C_D A).
      const double cd = r.number("cd", 2.2, 0.1, 10.0);
      const double a_low = r.number("area_low_m2", 0.0, 1e-6, 1e3);
      const double a_high = r.number("area_high_m2", 0.0, 1e-6, 1e3);
      if (a_low == 0.0 || a_high == 0.0) {
        r.fail("fleet", "needs bc_low_kg_m2 and bc_high_kg_m2, or cd with area_low_m2 and area_high_m2");
      }
      s.bc_low_kg_m2 = s.mass_kg / (cd * a_low);
      s.bc_high_kg_m2 = s.mass_kg / (cd * a_high);
    }
    r.finish();
  }
  if (const json* o = top.object("deployment")) {
    ObjectReader r(*o, "deployment", source);
    const std::string p = r.string("pattern", "random", {"uniform", "random", "two_groups", "none"});
    s.deployment = p == "uniform"      ? DeploymentPattern::kUniform
                   : p == "random"     ? DeploymentPattern::kRandom
                   : p == "two_groups" ? DeploymentPattern::kTwoGroups
                                       : DeploymentPattern::kNone;
    s.deployment_spread_m_s = r.number("total_spread_m_s", s.deployment_spread_m_s, 0.0, 20.0);
    s.commissioning_stagger_days = r.number("commissioning_stagger_days", 0.0, 0.0, 1000.0);
    r.finish();
  }
  if (const json* o = top.object("truth")) {
    ObjectReader r(*o, "truth", source);
    s.truth_gravity = r.string("gravity", s.truth_gravity);
    s.truth_atmosphere = r.string("atmosphere", s.truth_atmosphere, {"nrlmsise00", "exponential"});
    if (const json* m = r.object("exponential_match")) {
      ObjectReader mr(*m, "truth.exponential_match", source);
      s.exponential_match_density_kg_m3 = mr.number("density_kg_m3", 0.0, 1e-20, 1.0);
      s.exponential_match_altitude_km = mr.number("altitude_km", 0.0, 0.0, 1000.0);
      s.exponential_match_orbit_average = mr.boolean("orbit_average", false);
      mr.finish();
    }
    s.space_weather = r.string("space_weather", s.space_weather, {"cssi", "constant"});
    s.mismatch.authority_factor = r.number("authority_factor", 1.0, 0.05, 2.0);
    s.mismatch.bc_scatter = r.number("bc_scatter", 0.0, 0.0, 0.45);
    s.mismatch.density_fluctuation_amplitude = r.number("density_fluctuation_amplitude", 0.0, 0.0, 0.9);
    s.mismatch.density_fluctuation_period_s = 86400.0 * r.number("density_fluctuation_period_days", 26.0, 1.0, 400.0);
    s.duty.fraction = r.number("duty_cycle_fraction", 0.0, 0.0, 0.9);
    r.finish();
  }
  if (const json* o = top.object("od")) {
    ObjectReader r(*o, "od", source);
    s.od_position_sigma_m = r.number("position_sigma_m", s.od_position_sigma_m, 0.0, 1e4);
    s.od_velocity_sigma_m_s = r.number("velocity_sigma_m_s", s.od_velocity_sigma_m_s, 0.0, 10.0);
    r.finish();
  }
  if (const json* o = top.object("controller")) {
    ObjectReader r(*o, "controller", source);
    s.controller_gravity = r.string("gravity", s.controller_gravity);
    s.cycle_days = r.number("cycle_days", s.cycle_days, 0.25, 30.0);
    s.horizon_days = r.integer("horizon_days", s.horizon_days, 10, 2000);
    s.bc_estimation = r.boolean("bc_estimation", s.bc_estimation);
    s.bc_window_days = r.integer("bc_window_days", s.bc_window_days, 2, 365);
    s.bc_weighted_pooling = r.boolean("bc_weighted_pooling", s.bc_weighted_pooling);
    s.slot_tolerance_deg = r.number("slot_tolerance_deg", s.slot_tolerance_deg, 1e-4, 30.0);
    s.rate_tolerance_deg_per_day = r.number("rate_tolerance_deg_per_day", s.rate_tolerance_deg_per_day, 1e-5, 10.0);
    s.station_keeping_duty = r.number("station_keeping_duty", s.station_keeping_duty, 0.0, 1.0);
    s.partial_duty_pulses_per_orbit = r.integer("partial_duty_pulses_per_orbit", s.partial_duty_pulses_per_orbit, 1, 64);
    s.station_keeping_segment_days = r.integer("station_keeping_segment_days", s.station_keeping_segment_days, 1, 365);
    s.annealing_iterations = r.integer("annealing_iterations", s.annealing_iterations, 0, 100000000);
    s.authority_margin = r.number("authority_margin", s.authority_margin, 0.0, 0.8);
    s.plan_continuity = r.boolean("plan_continuity", s.plan_continuity);
    s.per_pair_arrival = r.boolean("per_pair_arrival", s.per_pair_arrival);
    s.fractional_duty = r.boolean("fractional_duty", s.fractional_duty);
    s.state_filter = r.boolean("state_filter", s.state_filter);
    s.state_filter_authority_uncertainty =
        r.number("state_filter_authority_uncertainty", s.state_filter_authority_uncertainty, 0.0, 5.0);
    s.state_filter_accel_sigma_fraction =
        r.number("state_filter_accel_sigma_fraction", s.state_filter_accel_sigma_fraction, 0.0, 5.0);
    s.reallocation_min_gain_fraction =
        r.number("reallocation_min_gain_fraction", s.reallocation_min_gain_fraction, 0.0, 10.0);
    s.reallocation_min_gain_days = r.number("reallocation_min_gain_days", s.reallocation_min_gain_days, 0.0, 10000.0);
    s.reference_time_weight = r.number("reference_time_weight", s.reference_time_weight, 0.0, 1e6);
    s.low_drag_differential = r.boolean("low_drag_differential", s.low_drag_differential);
    s.keep_target_turn = r.boolean("keep_target_turn", s.keep_target_turn);
    s.joint_turns = r.boolean("joint_turns", s.joint_turns);
    s.switching_feedback = r.boolean("switching_feedback", s.switching_feedback);
    s.reference_duty = r.number("reference_duty", s.reference_duty, 0.01, 0.9);
    s.feedback_curve_factor = r.number("feedback_curve_factor", s.feedback_curve_factor, 0.1, 1.0);
    s.release_unreachable_turn = r.boolean("release_unreachable_turn", s.release_unreachable_turn);
    s.turn_release_gain_days = r.number("turn_release_gain_days", s.turn_release_gain_days, 0.0, 10000.0);
    s.max_turn_releases = r.integer("max_turn_releases", s.max_turn_releases, 0, 100);
    if (const json* so = r.object("slots")) {
      ObjectReader sr(*so, "controller.slots", source);
      const std::string kind = sr.string("kind", "equal", {"equal", "equal_with_pair", "fixed", "custom"});
      s.slots.kind = kind == "equal"             ? SlotPlanKind::kEqual
                     : kind == "equal_with_pair" ? SlotPlanKind::kEqualWithPair
                     : kind == "fixed"           ? SlotPlanKind::kFixedSpacing
                                                 : SlotPlanKind::kCustom;
      s.slots.pair_spacing_deg = sr.number("pair_spacing_deg", s.slots.pair_spacing_deg, 0.01, 180.0);
      s.slots.spacing_deg = sr.number("spacing_deg", 0.0, 0.0, 360.0);
      s.slots.angles_deg = sr.numbers("angles_deg");
      sr.finish();
    }
    r.finish();
  }
  top.finish();
  s.validate();
  return s;
}

}  // namespace dragfleet::sim
