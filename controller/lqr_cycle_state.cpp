#include "controller/lqr_cycle_state.hpp"

#include <string>

#include "astro/core/constants.hpp"
#include "controller/json_reader.hpp"

namespace dragfleet::controller {

using nlohmann::json;

namespace {

constexpr long long kMaxExactInteger = 9007199254740991LL;  // 2^53 - 1: what every JSON reader keeps exactly

json epoch_json(const astro::Epoch& t) {
  return {{"utc", t.to_iso8601_utc(9)}, {"tai_whole_s", t.tai_whole_seconds()}, {"tai_fraction_s", t.tai_fraction_seconds()}};
}

std::optional<astro::Epoch> read_epoch(JsonObjectReader& parent, const char* key) {
  const json* member = parent.object(key);
  if (member == nullptr) return std::nullopt;
  JsonObjectReader r(*member, parent.key(key), parent.source());
  (void)r.string("utc", "");  // for people; the parts are the value
  if (!r.has("tai_whole_s")) r.fail("tai_whole_s", "is required");
  if (!r.has("tai_fraction_s")) r.fail("tai_fraction_s", "is required");
  const long long whole = r.integer("tai_whole_s", 0, -kMaxExactInteger, kMaxExactInteger);
  const double fraction = r.number("tai_fraction_s", 0.0, 0.0, 1.0);
  if (!(fraction < 1.0)) r.fail("tai_fraction_s", "must be in [0, 1)");
  r.finish();
  return astro::Epoch::from_tai_parts(whole, fraction);
}

json numbers_json(const std::vector<double>& xs) {
  json a = json::array();
  for (double x : xs) a.push_back(x);
  return a;
}

}  // namespace

bool is_lqr_state(const json& j) {
  return j.is_object() && j.contains("kind") && j.at("kind").is_string() && j.at("kind").get<std::string>() == kLqrStateKind;
}

json lqr_state_to_json(const LqrCycleState& s) {
  json j = {{"kind", kLqrStateKind}};
  if (s.a0_m) j["a0_m"] = *s.a0_m;
  if (s.inclination_rad) j["inclination_rad"] = *s.inclination_rad;
  if (s.reference_epoch) j["reference_epoch"] = epoch_json(*s.reference_epoch);
  if (s.last_cycle_epoch) j["last_cycle_epoch"] = epoch_json(*s.last_cycle_epoch);
  j["cycles_planned"] = s.cycles_planned;
  if (s.arc) {
    j["arc"] = {{"epoch", epoch_json(s.arc->epoch)},
                {"a_mean_chaser_m", s.arc->a_mean_chaser_m},
                {"a_mean_target_m", s.arc->a_mean_target_m},
                {"step_s", s.arc->step_s},
                {"horizon_s", s.arc->horizon_s},
                {"beta_chaser_rad", numbers_json(s.arc->beta_chaser_rad)},
                {"beta_target_rad", numbers_json(s.arc->beta_target_rad)}};
    if (!s.arc->t_s.empty()) j["arc"]["t_s"] = numbers_json(s.arc->t_s);  // a schedule split at blackouts
  }
  if (s.density_estimate) {
    j["density_estimate"] = {{"rho_chaser_kg_m3", s.density_estimate->rho_chaser_kg_m3},
                             {"rho_target_kg_m3", s.density_estimate->rho_target_kg_m3}};
  }
  return j;
}

LqrCycleState lqr_state_from_json(const json& doc, std::string_view path, std::string_view source) {
  JsonObjectReader r(doc, std::string(path), source);
  (void)r.required_string("kind", {kLqrStateKind});
  LqrCycleState s;
  s.a0_m = r.optional_number("a0_m", astro::constants::kEarthRadius, 1e9, /*open_lo=*/true);
  s.inclination_rad = r.optional_number("inclination_rad", 0.0, astro::constants::kPi);
  s.reference_epoch = read_epoch(r, "reference_epoch");
  s.last_cycle_epoch = read_epoch(r, "last_cycle_epoch");
  s.cycles_planned = r.integer("cycles_planned", 0, 0, kMaxExactInteger);
  if (const json* a = r.object("arc")) {
    JsonObjectReader ar(*a, r.key("arc"), source);
    LqrCycleState::DecayArc arc;
    const auto epoch = read_epoch(ar, "epoch");
    if (!epoch) ar.fail("epoch", "is required");
    arc.epoch = *epoch;
    for (const char* k : {"a_mean_chaser_m", "a_mean_target_m", "step_s", "horizon_s"}) {
      if (!ar.has(k)) ar.fail(k, "is required");
    }
    arc.a_mean_chaser_m = ar.number("a_mean_chaser_m", 0.0, 0.0, 1e9, true);
    arc.a_mean_target_m = ar.number("a_mean_target_m", 0.0, 0.0, 1e9, true);
    arc.step_s = ar.number("step_s", 0.0, 0.0, 1e9, true);
    arc.horizon_s = ar.number("horizon_s", 0.0, 0.0, 1e9, true);
    arc.beta_chaser_rad = ar.numbers("beta_chaser_rad");
    arc.beta_target_rad = ar.numbers("beta_target_rad");
    if (arc.beta_chaser_rad.size() != arc.beta_target_rad.size()) {
      ar.fail("beta_target_rad", "must have as many angles as beta_chaser_rad");
    }
    if (ar.has("t_s")) {
      arc.t_s = ar.numbers("t_s");
      if (arc.t_s.size() != arc.beta_chaser_rad.size()) ar.fail("t_s", "must have as many times as beta_chaser_rad");
      for (std::size_t k = 1; k < arc.t_s.size(); ++k) {
        if (!(arc.t_s[k] > arc.t_s[k - 1])) ar.fail("t_s", "must increase");
      }
    }
    ar.finish();
    s.arc = std::move(arc);
  }
  if (const json* d = r.object("density_estimate")) {
    JsonObjectReader dr(*d, r.key("density_estimate"), source);
    for (const char* k : {"rho_chaser_kg_m3", "rho_target_kg_m3"}) {
      if (!dr.has(k)) dr.fail(k, "is required");
    }
    command_gen::lqr::NominalDensities e;
    e.rho_chaser_kg_m3 = dr.number("rho_chaser_kg_m3", 0.0, 0.0, 1.0, true);
    e.rho_target_kg_m3 = dr.number("rho_target_kg_m3", 0.0, 0.0, 1.0, true);
    dr.finish();
    s.density_estimate = e;
  }
  r.finish();
  return s;
}

}  // namespace dragfleet::controller
