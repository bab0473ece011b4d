#include "controller/phasing_campaign_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "controller/json_reader.hpp"

namespace dragfleet::controller {

using nlohmann::json;

namespace {

json number_json(double x) {
  if (std::isfinite(x)) return x;
  if (std::isnan(x)) return "nan";
  return x > 0 ? "inf" : "-inf";
}

json numbers_json(const std::vector<double>& v) {
  json out = json::array();
  for (double x : v) out.push_back(number_json(x));
  return out;
}

json epoch_json(const astro::Epoch& t) { return json::array({t.tai_whole_seconds(), t.tai_fraction_seconds()}); }

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw OptionsError("campaign state: '" + path + "' " + what, path);
}

const json& member(const json& obj, const char* key, const std::string& path) {
  if (!obj.is_object() || !obj.contains(key)) bad(path + "." + key, "is missing");
  return obj.at(key);
}

double number_of(const json& v, const std::string& path) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  bad(path, "must be a number");
}

double number_at(const json& obj, const char* key, const std::string& path) {
  return number_of(member(obj, key, path), path + "." + key);
}

std::vector<double> numbers_of(const json& v, const std::string& path) {
  if (!v.is_array()) bad(path, "must be an array of numbers");
  std::vector<double> out;
  for (std::size_t k = 0; k < v.size(); ++k) out.push_back(number_of(v[k], path + "[" + std::to_string(k) + "]"));
  return out;
}

std::vector<double> numbers_at(const json& obj, const char* key, const std::string& path) {
  return numbers_of(member(obj, key, path), path + "." + key);
}

template <typename T>
T integer_at(const json& obj, const char* key, const std::string& path) {
  const json& v = member(obj, key, path);
  if (!v.is_number_integer()) bad(path + "." + key, "must be an integer");
  return v.get<T>();
}

std::string string_at(const json& obj, const char* key, const std::string& path) {
  const json& v = member(obj, key, path);
  if (!v.is_string()) bad(path + "." + key, "must be a string");
  return v.get<std::string>();
}

bool bool_at(const json& obj, const char* key, const std::string& path) {
  const json& v = member(obj, key, path);
  if (!v.is_boolean()) bad(path + "." + key, "must be true or false");
  return v.get<bool>();
}

astro::Epoch epoch_of(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number()) {
    bad(path, "must be [whole TAI seconds, fraction]");
  }
  try {
    return astro::Epoch::from_tai_parts(v[0].get<std::int64_t>(), v[1].get<double>());
  } catch (const InvalidArgument& e) {
    bad(path, e.what());
  }
}

json mean_elements_json(const astro::MeanKeplerian& m) {
  return {{"epoch", epoch_json(m.epoch)},     {"a_m", number_json(m.a_m)},
          {"e", number_json(m.e)},            {"i_rad", number_json(m.i_rad)},
          {"raan_rad", number_json(m.raan_rad)}, {"argp_rad", number_json(m.argp_rad)},
          {"M_rad", number_json(m.M_rad)},    {"mu_m3_s2", number_json(m.mu_m3_s2)}};
}

astro::MeanKeplerian mean_elements_of(const json& j, const std::string& path) {
  if (!j.is_object()) bad(path, "must be an object");
  astro::MeanKeplerian m;
  m.epoch = epoch_of(member(j, "epoch", path), path + ".epoch");
  m.a_m = number_at(j, "a_m", path);
  m.e = number_at(j, "e", path);
  m.i_rad = number_at(j, "i_rad", path);
  m.raan_rad = number_at(j, "raan_rad", path);
  m.argp_rad = number_at(j, "argp_rad", path);
  m.M_rad = number_at(j, "M_rad", path);
  m.mu_m3_s2 = number_at(j, "mu_m3_s2", path);
  if (!(m.a_m > 0.0) || !(m.e >= 0.0 && m.e < 1.0) || !(m.mu_m3_s2 > 0.0) || !std::isfinite(m.i_rad) ||
      !std::isfinite(m.raan_rad) || !std::isfinite(m.argp_rad) || !std::isfinite(m.M_rad)) {
    bad(path, "must be an elliptic orbit (a > 0, 0 <= e < 1, mu > 0, finite angles)");
  }
  return m;
}

json satellite_json(const SatelliteCommandPlan& s) {
  json j = {{"id", s.id},
            {"is_reference", s.is_reference},
            {"slot_index", s.slot_index},
            {"slot_rad", number_json(s.slot_rad)},
            {"theta_rad", number_json(s.theta_rad)},
            {"theta_dot_rad_s", number_json(s.theta_dot_rad_s)},
            {"target_theta_rad", number_json(s.target_theta_rad)},
            {"turn_releases", s.turn_releases},
            {"predicted_theta_rad", numbers_json(s.predicted_theta_rad)},
            {"predicted_theta_dot_rad_s", numbers_json(s.predicted_theta_dot_rad_s)},
            {"drift_theta_ddot_rad_s2", numbers_json(s.drift_theta_ddot_rad_s2)}};
  if (s.filtered) {
    const auto& f = *s.filtered;
    j["filtered"] = numbers_json({f.theta_rad, f.theta_dot_rad_s, f.p_tt, f.p_tv, f.p_vv});
  }
  if (s.authority_scale) {
    const auto& a = *s.authority_scale;
    std::vector<double> v(a.x.begin(), a.x.end());
    v.insert(v.end(), a.p.begin(), a.p.end());
    v.push_back(a.satellite_authority_rad_s2);
    v.push_back(a.reference_authority_rad_s2);
    v.push_back(a.satellite_inverse_bc_delta_m2_kg);
    v.push_back(a.reference_inverse_bc_delta_m2_kg);
    j["authority_scale"] = numbers_json(v);
  }
  return j;
}

SatelliteCommandPlan satellite_of(const json& j, const std::string& path) {
  SatelliteCommandPlan s;
  s.id = string_at(j, "id", path);
  s.is_reference = bool_at(j, "is_reference", path);
  s.slot_index = integer_at<std::size_t>(j, "slot_index", path);
  s.slot_rad = number_at(j, "slot_rad", path);
  s.theta_rad = number_at(j, "theta_rad", path);
  s.theta_dot_rad_s = number_at(j, "theta_dot_rad_s", path);
  s.target_theta_rad = number_at(j, "target_theta_rad", path);
  s.turn_releases = integer_at<int>(j, "turn_releases", path);
  s.predicted_theta_rad = numbers_at(j, "predicted_theta_rad", path);
  s.predicted_theta_dot_rad_s = numbers_at(j, "predicted_theta_dot_rad_s", path);
  s.drift_theta_ddot_rad_s2 = numbers_at(j, "drift_theta_ddot_rad_s2", path);
  if (j.contains("filtered")) {
    const auto f = numbers_at(j, "filtered", path);
    if (f.size() != 5) bad(path + ".filtered", "must hold 5 numbers");
    s.filtered = estimator::PairEstimate{f[0], f[1], f[2], f[3], f[4]};
  }
  if (j.contains("authority_scale")) {  // absent in a state written before it existed: the filter starts afresh
    const auto a = numbers_at(j, "authority_scale", path);
    if (a.size() != 34) {
      bad(path + ".authority_scale", "must hold 34 numbers (state, covariance, two authorities, two 1/BC differences)");
    }
    estimator::AuthorityScaleEstimate e;
    std::copy(a.begin(), a.begin() + 5, e.x.begin());
    std::copy(a.begin() + 5, a.begin() + 30, e.p.begin());
    e.satellite_authority_rad_s2 = a[30];
    e.reference_authority_rad_s2 = a[31];
    e.satellite_inverse_bc_delta_m2_kg = a[32];
    e.reference_inverse_bc_delta_m2_kg = a[33];
    s.authority_scale = e;
  }
  return s;
}

json plan_json(const PhasingCyclePlan& p) {
  json rows = json::array();
  for (const auto& r : p.commands.satellites) rows.push_back(numbers_json(r));
  json sats = json::array();
  for (const auto& s : p.satellites) sats.push_back(satellite_json(s));
  json out = {{"epoch", epoch_json(p.epoch)},
              {"reference", p.reference_id},
              {"step_s", number_json(p.step_s)},
              {"phasing_steps", p.phasing_steps},
              {"reference_commands", numbers_json(p.commands.reference)},
              {"satellite_commands", rows},
              {"satellites", sats}};
  // feedback_anchor only (absent otherwise, so that plans without it keep their stored form)
  if (!p.anchor_error_rad.empty()) {
    out["anchor_error_rad"] = numbers_json(p.anchor_error_rad);
    out["anchor_rate_rad_s"] = numbers_json(p.anchor_rate_rad_s);
  }
  return out;
}

PhasingCyclePlan plan_of(const json& j, const std::string& path) {
  PhasingCyclePlan p;
  p.status = CycleStatus::kPlanned;
  p.epoch = epoch_of(member(j, "epoch", path), path + ".epoch");
  p.reference_id = string_at(j, "reference", path);
  p.step_s = number_at(j, "step_s", path);
  p.phasing_steps = integer_at<std::size_t>(j, "phasing_steps", path);
  p.commands.reference = numbers_at(j, "reference_commands", path);
  if (j.contains("anchor_error_rad") || j.contains("anchor_rate_rad_s")) {
    p.anchor_error_rad = numbers_at(j, "anchor_error_rad", path);
    p.anchor_rate_rad_s = numbers_at(j, "anchor_rate_rad_s", path);
    if (p.anchor_error_rad.size() != p.anchor_rate_rad_s.size()) {
      bad(path + ".anchor_rate_rad_s", "must have as many numbers as anchor_error_rad");
    }
  }
  const json& rows = member(j, "satellite_commands", path);
  if (!rows.is_array()) bad(path + ".satellite_commands", "must be an array");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    p.commands.satellites.push_back(numbers_of(rows[k], path + ".satellite_commands[" + std::to_string(k) + "]"));
  }
  const json& sats = member(j, "satellites", path);
  if (!sats.is_array()) bad(path + ".satellites", "must be an array");
  for (std::size_t k = 0; k < sats.size(); ++k) {
    p.satellites.push_back(satellite_of(sats[k], path + ".satellites[" + std::to_string(k) + "]"));
  }
  return p;
}

json history_json(const estimator::BallisticArcHistory& h) {
  json epochs = json::array();
  for (const auto& t : h.epochs) epochs.push_back(epoch_json(t));
  return {{"epochs", epochs},
          {"mean_a_m", numbers_json(h.mean_a_m)},
          {"g_total_kg_m", numbers_json(h.g_total_kg_m)},
          {"high_fraction", numbers_json(h.high_fraction)}};
}

estimator::BallisticArcHistory history_of(const json& j, const std::string& path) {
  estimator::BallisticArcHistory h;
  const json& epochs = member(j, "epochs", path);
  if (!epochs.is_array()) bad(path + ".epochs", "must be an array");
  for (std::size_t k = 0; k < epochs.size(); ++k) h.epochs.push_back(epoch_of(epochs[k], path + ".epochs[" + std::to_string(k) + "]"));
  h.mean_a_m = numbers_at(j, "mean_a_m", path);
  h.g_total_kg_m = numbers_at(j, "g_total_kg_m", path);
  h.high_fraction = numbers_at(j, "high_fraction", path);
  return h;
}

json schedule_json(const HighDragSchedule& s) {
  json windows = json::array();
  for (const auto& w : s.windows()) {
    windows.push_back({{"start", epoch_json(w.start)}, {"end", epoch_json(w.end)}, {"duty", number_json(w.duty)}});
  }
  return {{"duty_period_s", number_json(s.duty_period_s())}, {"windows", windows}};
}

HighDragSchedule schedule_of(const json& j, const std::string& path) {
  std::vector<DragWindow> windows;
  const json& ws = member(j, "windows", path);
  if (!ws.is_array()) bad(path + ".windows", "must be an array");
  for (std::size_t k = 0; k < ws.size(); ++k) {
    const std::string wp = path + ".windows[" + std::to_string(k) + "]";
    windows.push_back({epoch_of(member(ws[k], "start", wp), wp + ".start"), epoch_of(member(ws[k], "end", wp), wp + ".end"),
                       number_at(ws[k], "duty", wp)});
  }
  try {
    return HighDragSchedule(std::move(windows), number_at(j, "duty_period_s", path));
  } catch (const InvalidArgument& e) {
    bad(path, e.what());
  }
}

}  // namespace

json campaign_state_to_json(const PhasingCampaignState& state) {
  json ballistics = json::object();
  for (const auto& [id, b] : state.ballistics) {
    ballistics[id] = {{"bc_low_kg_m2", number_json(b.bc_low_kg_m2)}, {"bc_high_kg_m2", number_json(b.bc_high_kg_m2)}};
  }
  json histories = json::object();
  for (const auto& [id, h] : state.bc_histories) histories[id] = history_json(h);
  json commanded = json::object();
  for (const auto& [id, s] : state.commanded) commanded[id] = schedule_json(s);
  json commanded_until = json::object();
  for (const auto& [id, t] : state.commanded_until) commanded_until[id] = epoch_json(t);
  json availability = json::object();
  for (const auto& [id, f] : state.high_drag_availability) availability[id] = number_json(f);
  return {{"version", kCampaignStateVersion},
          {"plan_in_force", state.plan_in_force ? plan_json(*state.plan_in_force) : json(nullptr)},
          {"plan_q_ref_pa", number_json(state.plan_q_ref_pa)},
          {"plan_reference_mean",
           state.plan_reference_mean ? mean_elements_json(*state.plan_reference_mean) : json(nullptr)},
          {"ballistics", ballistics},
          {"bc_histories", histories},
          {"commanded", commanded},
          {"commanded_until", commanded_until},
          {"full_fleet_epoch", state.full_fleet_epoch ? epoch_json(*state.full_fleet_epoch) : json(nullptr)},
          {"cycles_planned", state.cycles_planned},
          {"high_drag_availability", availability}};
}

PhasingCampaignState campaign_state_from_json(const json& doc) {
  const std::string root = "campaign_state";
  if (!doc.is_object()) bad(root, "must be an object");
  if (integer_at<int>(doc, "version", root) != kCampaignStateVersion) {
    bad(root + ".version", "is " + doc.at("version").dump() + ", this program reads version " +
                               std::to_string(kCampaignStateVersion));
  }
  PhasingCampaignState s;
  if (const json& p = member(doc, "plan_in_force", root); !p.is_null()) s.plan_in_force = plan_of(p, root + ".plan_in_force");
  s.plan_q_ref_pa = number_at(doc, "plan_q_ref_pa", root);
  // (absent in a state written before the BC arcs' drag was sampled again at the next cycle: plan_q_ref_pa)
  if (doc.contains("plan_reference_mean")) {
    if (const json& m = member(doc, "plan_reference_mean", root); !m.is_null()) {
      s.plan_reference_mean = mean_elements_of(m, root + ".plan_reference_mean");
    }
  }
  for (const auto& [id, b] : member(doc, "ballistics", root).items()) {
    const std::string path = root + ".ballistics." + id;
    s.ballistics[id] = {id, number_at(b, "bc_low_kg_m2", path), number_at(b, "bc_high_kg_m2", path)};
  }
  for (const auto& [id, h] : member(doc, "bc_histories", root).items()) {
    s.bc_histories[id] = history_of(h, root + ".bc_histories." + id);
  }
  for (const auto& [id, c] : member(doc, "commanded", root).items()) {
    s.commanded[id] = schedule_of(c, root + ".commanded." + id);
  }
  for (const auto& [id, t] : member(doc, "commanded_until", root).items()) {
    s.commanded_until[id] = epoch_of(t, root + ".commanded_until." + id);
  }
  if (const json& e = member(doc, "full_fleet_epoch", root); !e.is_null()) {
    s.full_fleet_epoch = epoch_of(e, root + ".full_fleet_epoch");
  }
  s.cycles_planned = integer_at<int>(doc, "cycles_planned", root);
  // (absent in a state written before blackouts informed the planner: every satellite at 1)
  if (doc.contains("high_drag_availability")) {
    const json& shares = member(doc, "high_drag_availability", root);
    const std::string path = root + ".high_drag_availability";
    if (!shares.is_object()) bad(path, "must be an object");
    for (auto it = shares.begin(); it != shares.end(); ++it) {
      const double v = number_at(shares, it.key().c_str(), path);
      if (!(v > 0.0 && v <= 1.0)) bad(path + "." + it.key(), "must be in (0, 1]");
      s.high_drag_availability[it.key()] = v;
    }
  }
  return s;
}

}  // namespace dragfleet::controller
