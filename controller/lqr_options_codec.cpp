#include "controller/lqr_options_codec.hpp"

#include <string>

#include "astro/core/constants.hpp"
#include "controller/blackout_options_codec.hpp"

namespace dragfleet::controller {

using nlohmann::json;

namespace {

constexpr double kKm = 1e3;                                // [m/km]
constexpr double kDay = astro::constants::kSecondsPerDay;  // [s/day]

}  // namespace

void read_lqr_controller_members(JsonObjectReader& r, LqrCycleOptions& o) {
  o.s1_m2 = r.number("s1_m2", o.s1_m2, 0.0, 100.0, /*open_lo=*/true);
  o.s2_m2 = r.number("s2_m2", o.s2_m2, 0.0, 100.0);
  if (o.s2_m2 > o.s1_m2) {
    r.fail(r.has("s2_m2") ? "s2_m2" : "s1_m2",
           "gives S2 = " + format_number(o.s2_m2) + " m^2 > S1 = " + format_number(o.s1_m2) +
               " m^2: the allocation of Mazal Eq. 63 holds the minimum cross-section at beta = 90 deg, which needs "
               "S2 <= S1 (relabel the faces)");
  }
  o.cd_nominal = r.number("cd", o.cd_nominal, 0.0, 10.0, true);
  o.weights.q1_tilde = r.number("q1", o.weights.q1_tilde, 0.0, 1.0, true);
  o.weights.q2_tilde = r.number("q2", o.weights.q2_tilde, 0.0, 1.0, true);
  const bool has_c = r.has("rho_chaser_kg_m3"), has_t = r.has("rho_target_kg_m3");
  if (has_c != has_t) {
    r.fail(has_c ? "rho_target_kg_m3" : "rho_chaser_kg_m3",
           std::string("is required with '") + r.key(has_c ? "rho_chaser_kg_m3" : "rho_target_kg_m3") +
               "' (the nominal densities come as a pair; neither: NRLMSISE-00 orbit averages)");
  }
  const auto rho_c = r.optional_number("rho_chaser_kg_m3", 0.0, 1e-3, true);
  const auto rho_t = r.optional_number("rho_target_kg_m3", 0.0, 1e-3, true);
  if (rho_c) o.densities = command_gen::lqr::NominalDensities{*rho_c, *rho_t};
  // a between 100 km and 2000 km altitude: the LEO range where drag control makes sense.
  if (const auto a0_km = r.optional_number("a0_km", 6478.0, 8378.0)) o.a0_m = *a0_km * kKm;
  if (const auto i_deg = r.optional_number("inclination_deg", 0.0, 180.0)) o.inclination_rad = from_settings_unit(*i_deg, kDegrees);
  o.relative_angle = r.string("relative_angle", to_string(o.relative_angle),
                              {"argument_of_latitude", "relative_mean_longitude"}) == "argument_of_latitude"
                         ? LqrRelativeAngle::kArgumentOfLatitude
                         : LqrRelativeAngle::kRelativeMeanLongitude;
  o.step_s = r.number("step_s", o.step_s, 1.0, kDay);
  if (const auto days = r.optional_number("horizon_days", 0.0, 30.0, true)) o.horizon_s = from_settings_unit(*days, kDays);
  o.settle_radius_normalised = r.number("settle_radius", o.settle_radius_normalised, 0.0, 10.0);
  o.estimate_density = r.boolean("estimate_density", o.estimate_density);
  o.density_estimate_gain = r.number("density_estimate_gain", o.density_estimate_gain, 0.0, 1.0, true);
  read_blackout_options(r, o.blackouts);  // the phasing codec's keys, the same reader
}

json encode_lqr_controller_members(const LqrCycleOptions& o) {
  json j = {{"s1_m2", o.s1_m2},
            {"s2_m2", o.s2_m2},
            {"cd", o.cd_nominal},
            {"q1", o.weights.q1_tilde},
            {"q2", o.weights.q2_tilde},
            {"relative_angle", to_string(o.relative_angle)},
            {"step_s", o.step_s},
            {"horizon_days", to_settings_unit(o.horizon_s, kDays)},
            {"settle_radius", o.settle_radius_normalised},
            {"estimate_density", o.estimate_density},
            {"density_estimate_gain", o.density_estimate_gain}};
  if (o.densities) {
    j["rho_chaser_kg_m3"] = o.densities->rho_chaser_kg_m3;
    j["rho_target_kg_m3"] = o.densities->rho_target_kg_m3;
  }
  if (o.a0_m) j["a0_km"] = *o.a0_m / kKm;
  if (o.inclination_rad) j["inclination_deg"] = to_settings_unit(*o.inclination_rad, kDegrees);
  j.update(blackout_options_json(o.blackouts));
  return j;
}

LqrCycleOptions decode_lqr_options(const json& settings, std::string_view source) {
  JsonObjectReader top(settings, "", source);
  LqrCycleOptions o;
  if (const auto days = top.optional_number("max_od_age_days", 0.0, 30.0, true)) o.max_od_age_s = from_settings_unit(*days, kDays);
  if (const json* lqr = top.object("lqr")) {
    JsonObjectReader r(*lqr, top.key("lqr"), source);
    read_lqr_controller_members(r, o);
    r.finish();
  }
  top.finish();
  try {
    o.validate();  // everything above is range-checked; this is the last word on the combination
  } catch (const OptionsError&) {
    throw;
  } catch (const InvalidArgument& e) {
    top.fail_at("lqr", std::string("is not a valid LQR configuration: ") + e.what());
  }
  return o;
}

json encode_lqr_options(const LqrCycleOptions& o) {
  return {{"max_od_age_days", to_settings_unit(o.max_od_age_s, kDays)}, {"lqr", encode_lqr_controller_members(o)}};
}

}  // namespace dragfleet::controller
