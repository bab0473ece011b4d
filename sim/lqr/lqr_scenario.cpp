#include "sim/lqr/lqr_scenario.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "astro/core/constants.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "command_gen/lqr/pitch_schedule.hpp"
#include "controller/json_reader.hpp"
#include "controller/lqr_options_codec.hpp"
#include "controller/model_factory.hpp"

namespace dragfleet::sim {

namespace {

using nlohmann::json;
using astro::constants::kDegToRad;

using controller::format_number;
using Reader = controller::JsonObjectReader;

LqrInitialMeanElements read_elements(const json& obj, const std::string& path, std::string_view source,
                                     const LqrInitialMeanElements& fallback) {
  Reader r(obj, path, source);
  LqrInitialMeanElements e;
  // a between 100 km and 2000 km altitude: the LEO range where drag control makes sense.
  e.a_km = r.number("a_km", fallback.a_km, 6478.0, 8378.0);
  e.e = r.number("e", fallback.e, 0.0, 0.05);  // near-circular orbits (Mazal Sec. III)
  e.inclination_deg = r.number("inclination_deg", fallback.inclination_deg, 0.0, 180.0);
  e.raan_deg = r.number("raan_deg", fallback.raan_deg, -360.0, 360.0);
  e.arg_perigee_deg = r.number("arg_perigee_deg", fallback.arg_perigee_deg, -360.0, 360.0);
  e.mean_anomaly_deg = r.number("mean_anomaly_deg", fallback.mean_anomaly_deg, -360.0, 360.0);
  r.finish();
  return e;
}

}  // namespace

bool is_lqr_scenario(std::string_view json_text) {
  try {
    const json doc = json::parse(json_text);
    return doc.is_object() && doc.contains("method") && doc.at("method").is_string() &&
           doc.at("method").get<std::string>() == "lqr";
  } catch (const json::exception&) {
    return false;
  }
}

command_gen::lqr::LqrConfig lqr_controller_config(const LqrScenario& s) {
  const controller::LqrCycleOptions& o = s.controller.options;
  return controller::lqr_config(o, s.satellites.mass_kg, o.a0_m.value_or(1e3 * s.target.a_km),
                                o.inclination_rad.value_or(kDegToRad * s.target.inclination_deg),
                                o.densities.value_or(command_gen::lqr::NominalDensities{}));
}

command_gen::lqr::UncertaintyAnalysisInputs lqr_uncertainty_inputs(const LqrScenario& s) {
  command_gen::lqr::UncertaintyAnalysisInputs in;
  in.bounds.rho_error_max_kg_m3 = s.uncertainty.rho_error_max_kg_m3;
  in.bounds.cb_error_max_m2_kg = s.uncertainty.cb_error_max_m2_kg;
  in.density_scale_height_m = 1e3 * s.uncertainty.density_scale_height_km;
  in.delta_a_check_m = 1e3 * s.uncertainty.delta_a_check_km;
  return in;
}

std::shared_ptr<const astro::SpaceWeather> lqr_constant_space_weather(const LqrScenario& s) {
  if (s.truth.space_weather != "constant") {
    throw InvalidArgument(s.name + ": 'truth.space_weather' is '" + s.truth.space_weather +
                          "', not 'constant': the caller supplies that provider");
  }
  return std::make_shared<astro::ConstantSpaceWeather>(s.truth.constant_f107_sfu, s.truth.constant_f107a_sfu,
                                                      s.truth.constant_ap);
}

void LqrScenario::validate() const {
  auto fail = [this](const std::string& key, const std::string& what) -> void {
    throw ScenarioError(name + ": '" + key + "' " + what, key);
  };
  try {
    satellites.validate();
  } catch (const InvalidArgument& e) {
    fail("satellites", e.what());
  }
  try {
    truth.drag.validate();
  } catch (const InvalidArgument& e) {
    fail("truth.drag_coefficient", e.what());
  }
  if (satellites.s2_m2 > satellites.s1_m2) {
    fail("satellites.s2_m2", "= " + format_number(satellites.s2_m2) + " m^2 exceeds s1_m2 = " +
                                 format_number(satellites.s1_m2) +
                                 " m^2: the allocation of Mazal Eq. 63 holds the minimum cross-section at beta = 90 "
                                 "deg, which needs S2 <= S1 (relabel the faces)");
  }
  if (!controller.options.densities) {
    fail("controller.rho_chaser_kg_m3", "is required: the simulated controller has no density model of its own");
  }
  try {
    controller.options.validate();
    command_gen::lqr::validate(lqr_controller_config(*this));
    (void)command_gen::lqr::analyse_uncertainty(lqr_controller_config(*this), lqr_uncertainty_inputs(*this));
  } catch (const InvalidArgument& e) {
    fail("controller", std::string("is not a valid LQR configuration: ") + e.what());
  }
  // Blackouts: the pair is "chaser" and "target" (what `simulate --against` names them in dragfleetd); an LQR case
  // has no ground stations, so the near-contact rule has nothing to be near.
  if (controller.options.blackouts.near_contact_s > 0.0) {
    fail("controller.no_high_drag_near_contact_min",
         "needs ground stations, which an LQR scenario does not have (use blackout_windows or blackout_rules)");
  }
  for (std::size_t k = 0; k < controller.options.blackouts.windows.size(); ++k) {
    const std::string& id = controller.options.blackouts.windows[k].satellite;
    if (id != "chaser" && id != "target") {
      fail("controller.blackout_windows[" + std::to_string(k) + "].satellite",
           "= '" + id + "' is not one of the pair: 'chaser', 'target'");
    }
  }
  // Brouwer's first-order theory (the controller's mean elements) divides by 1 - 5 cos^2 i.
  for (const auto& [key, e] : {std::pair<const char*, const LqrInitialMeanElements*>{"chaser.inclination_deg", &chaser},
                               {"target.inclination_deg", &target}}) {
    const double c = std::cos(e->inclination_deg * kDegToRad);
    if (std::abs(1.0 - 5.0 * c * c) < astro::kCriticalInclinationBand) {
      fail(key, "= " + format_number(e->inclination_deg) +
                    " deg is at the critical inclination, where the Brouwer mean elements the controller uses are "
                    "undefined");
    }
  }
  const double step_s = controller.options.step_s;
  try {
    // The zero-order hold of each command must keep the sampled closed loop stable (pitch_schedule.hpp).
    const command_gen::lqr::LqrController c(lqr_controller_config(*this));
    command_gen::lqr::PitchScheduleOptions o;
    o.horizon_s = step_s;
    o.step_s = step_s;
    (void)command_gen::lqr::plan_pitch_schedule(c, command_gen::lqr::MeanRelativeState{}, o);
  } catch (const InvalidArgument& e) {
    fail("controller.step_s", e.what());
  }
  const double cycles_per_hold = controller.cycle_interval_s / step_s;
  if (!(cycles_per_hold >= 1.0) || std::abs(cycles_per_hold - std::round(cycles_per_hold)) > 1e-9) {
    fail("controller.cycle_interval_s", "= " + format_number(controller.cycle_interval_s) +
                                            " s must be a positive multiple of controller.step_s = " +
                                            format_number(step_s) + " s");
  }
  if (controller.cycle_interval_s > controller.options.horizon_s * (1.0 + 1e-12)) {
    fail("controller.cycle_interval_s", "= " + format_number(controller.cycle_interval_s) +
                                            " s exceeds the schedule of one cycle (controller.horizon_days = " +
                                            format_number(controller.options.horizon_s / 86400.0) + ")");
  }
  try {
    (void)controller::make_gravity(truth.gravity);
  } catch (const InvalidArgument& e) {
    fail("truth.gravity", e.what());
  }
  if (truth.space_weather == "constant") {
    try {
      (void)lqr_constant_space_weather(*this);
    } catch (const InvalidArgument& e) {
      fail("truth.constant_f107_sfu", e.what());
    }
  }
  const double ratio = output.record_interval_s / step_s;
  if (!(ratio >= 1.0) || std::abs(ratio - std::round(ratio)) > 1e-9) {
    fail("output.record_interval_s", "= " + format_number(output.record_interval_s) +
                                         " s must be a positive multiple of controller.step_s = " +
                                         format_number(step_s) + " s");
  }
  if (output.final_window_days > days) {
    fail("output.final_window_days", "= " + format_number(output.final_window_days) +
                                         " exceeds the simulated span of " + format_number(days) + " days");
  }
  for (double c : output.checkpoint_days) {
    if (!(std::isfinite(c) && c > 0.0)) fail("output.checkpoint_days", "holds " + format_number(c) + ", not > 0");
  }
  astro::PropagatorOptions p;
  p.method = propagation.method;
  p.rel_tolerance = propagation.rel_tolerance;
  p.abs_tolerance = propagation.abs_tolerance_m;
  p.initial_step_s = propagation.initial_step_s;
  p.max_step_s = propagation.max_step_s;
  try {
    p.validate();
  } catch (const InvalidArgument& e) {
    fail("propagation", e.what());
  }
}

LqrScenario parse_lqr_scenario(std::string_view json_text, std::string_view source) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::exception& e) {  // parse errors, and numbers beyond double range (out_of_range)
    throw ScenarioError(std::string(source) + ": not valid JSON: " + e.what(), "");
  }
  LqrScenario s;
  Reader top(doc, "", source);
  (void)top.required_string("method", {"lqr"});
  s.name = top.string("name", std::string(source));
  s.description = top.string("description", "");
  {
    const std::string epoch = top.required_string("epoch");
    try {
      s.epoch = astro::Epoch::parse_iso8601(epoch);
    } catch (const dragfleet::Error& e) {
      top.fail("epoch", std::string("is not a valid UTC epoch: ") + e.what());
    }
  }
  s.days = top.number("days", s.days, 0.0, 2000.0, /*open_lo=*/true);
  s.seed = static_cast<unsigned long long>(top.integer("seed", 1, 0, 9007199254740991LL));

  if (const json* o = top.object("satellites")) {
    Reader r(*o, "satellites", source);
    s.satellites.mass_kg = r.number("mass_kg", s.satellites.mass_kg, 0.0, 1e4, true);
    s.satellites.s1_m2 = r.number("s1_m2", s.satellites.s1_m2, 0.0, 100.0, true);
    s.satellites.s2_m2 = r.number("s2_m2", s.satellites.s2_m2, 0.0, 100.0);
    s.satellites.s3_m2 = r.number("s3_m2", s.satellites.s3_m2, 0.0, 100.0);
    r.finish();
  }
  if (s.satellites.s2_m2 > s.satellites.s1_m2) {  // (before the controller block takes them as its defaults)
    top.fail_at("satellites.s2_m2", "= " + format_number(s.satellites.s2_m2) + " m^2 exceeds s1_m2 = " +
                                        format_number(s.satellites.s1_m2) +
                                        " m^2: the allocation of Mazal Eq. 63 holds the minimum cross-section at "
                                        "beta = 90 deg, which needs S2 <= S1 (relabel the faces)");
  }
  if (const json* o = top.object("chaser")) s.chaser = read_elements(*o, "chaser", source, s.chaser);
  if (const json* o = top.object("target")) s.target = read_elements(*o, "target", source, s.target);

  if (const json* o = top.object("truth")) {
    Reader r(*o, "truth", source);
    s.truth.gravity = r.string("gravity", s.truth.gravity);
    s.truth.atmosphere = r.string("atmosphere", s.truth.atmosphere, {"nrlmsise00"});
    s.truth.space_weather = r.string("space_weather", s.truth.space_weather, {"cssi", "constant"});
    s.truth.constant_f107_sfu = r.number("constant_f107_sfu", s.truth.constant_f107_sfu, 0.0, 1000.0, true);
    s.truth.constant_f107a_sfu = r.number("constant_f107a_sfu", s.truth.constant_f107a_sfu, 0.0, 1000.0, true);
    s.truth.constant_ap = r.number("constant_ap", s.truth.constant_ap, 0.0, 400.0);
    s.truth.max_f107_ratio = r.number("max_f107_ratio", s.truth.max_f107_ratio, 1.0, 100.0, true);
    s.truth.drag.co_rotating_atmosphere = r.boolean("co_rotation", s.truth.drag.co_rotating_atmosphere);
    if (const json* d = r.object("drag_coefficient")) {
      Reader dr(*d, "truth.drag_coefficient", source);
      const std::string model = dr.required_string("model", {"constant", "cook"});
      if (model == "constant") {
        s.truth.drag.model = DragCoefficientModel::kConstant;
        s.truth.drag.cd = dr.number("cd", s.truth.drag.cd, 0.0, 10.0, true);
      } else {
        s.truth.drag.model = DragCoefficientModel::kCook;
        s.truth.drag.wall_temperature_K = dr.number("wall_temperature_K", s.truth.drag.wall_temperature_K, 0.0, 3000.0, true);
        s.truth.drag.mass_ratio = dr.number("mass_ratio", s.truth.drag.mass_ratio, 0.0, 100.0, true);
      }
      dr.finish();
    }
    r.finish();
  }
  if (const json* o = top.object("od")) {
    Reader r(*o, "od", source);
    s.od.position_sigma_m = r.number("position_sigma_m", s.od.position_sigma_m, 0.0, 1e4);
    s.od.velocity_sigma_m_s = r.number("velocity_sigma_m_s", s.od.velocity_sigma_m_s, 0.0, 10.0);
    r.finish();
  }
  // The controller knows the faces (unless its block says otherwise): the codec reads over these defaults.
  s.controller.options.s1_m2 = s.satellites.s1_m2;
  s.controller.options.s2_m2 = s.satellites.s2_m2;
  if (const json* o = top.object("controller")) {
    Reader r(*o, "controller", source);
    controller::read_lqr_controller_members(r, s.controller.options);
    s.controller.cycle_interval_s = r.number("cycle_interval_s", s.controller.options.step_s, 1.0, 30.0 * 86400.0);
    r.finish();
  } else {
    s.controller.cycle_interval_s = s.controller.options.step_s;
  }
  if (const json* o = top.object("uncertainty")) {
    Reader r(*o, "uncertainty", source);
    s.uncertainty.rho_error_max_kg_m3 = r.number("rho_error_max_kg_m3", s.uncertainty.rho_error_max_kg_m3, 0.0, 1e-3);
    s.uncertainty.cb_error_max_m2_kg = r.number("cb_error_max_m2_kg", s.uncertainty.cb_error_max_m2_kg, 0.0, 10.0);
    s.uncertainty.density_scale_height_km =
        r.number("density_scale_height_km", s.uncertainty.density_scale_height_km, 0.0, 1e4, true);
    s.uncertainty.delta_a_check_km = r.number("delta_a_check_km", s.uncertainty.delta_a_check_km, 0.0, 100.0);
    r.finish();
  }
  if (const json* o = top.object("propagation")) {
    Reader r(*o, "propagation", source);
    const std::string m = r.string("method", "rkf78", {"rkf78", "dp54"});
    s.propagation.method =
        m == "rkf78" ? astro::IntegrationMethod::kRungeKuttaFehlberg78 : astro::IntegrationMethod::kDormandPrince54;
    s.propagation.rel_tolerance = r.number("rel_tolerance", s.propagation.rel_tolerance, 1e-15, 1e-3);
    s.propagation.abs_tolerance_m = r.number("abs_tolerance_m", s.propagation.abs_tolerance_m, 1e-12, 1e3);
    s.propagation.initial_step_s = r.number("initial_step_s", s.propagation.initial_step_s, 1e-3, 86400.0);
    s.propagation.max_step_s = r.number("max_step_s", s.propagation.max_step_s, 1e-3, 86400.0);
    s.propagation.parallel = r.boolean("parallel", s.propagation.parallel);
    r.finish();
  }
  if (const json* o = top.object("output")) {
    Reader r(*o, "output", source);
    s.output.record_interval_s = r.number("record_interval_s", s.output.record_interval_s, 1.0, 86400.0 * 30);
    s.output.final_window_days = r.number("final_window_days", s.output.final_window_days, 0.0, 2000.0, true);
    s.output.checkpoint_days = r.numbers("checkpoint_days", 0.0, 2000.0);
    r.finish();
  }
  if (const json* o = top.object("acceptance")) {
    Reader r(*o, "acceptance", source);
    s.acceptance.linearisation_bound_km =
        r.number("linearisation_bound_km", s.acceptance.linearisation_bound_km, 0.0, 1000.0, true);
    s.acceptance.max_final_along_track_km =
        r.number("max_final_along_track_km", s.acceptance.max_final_along_track_km, 0.0, 1e5, true);
    r.finish();
  }
  if (const json* o = top.object("reference")) {
    Reader r(*o, "reference", source);
    s.reference.source = r.string("source", "");
    s.reference.final_distance_km = r.optional_number("final_distance_km", 0.0, 1e5);
    s.reference.out_of_plane_km = r.optional_number("out_of_plane_km", 0.0, 1e5);
    r.finish();
  }
  top.finish();
  s.validate();
  return s;
}

}  // namespace dragfleet::sim
