#include "sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "astro/atmosphere/exponential_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/frames.hpp"
#include "controller/ground_station_network.hpp"
#include "controller/model_factory.hpp"
#include "controller/phasing_options_codec.hpp"

namespace dragfleet::sim {

namespace {

using nlohmann::json;
using ObjectReader = controller::JsonObjectReader;

// Scale factor of the exponential table that makes its mean density over a circular orbit (radius r_m, inclination
// i_rad; 720 points in argument of latitude) equal density_kg_m3. The geodetic altitude of a point depends only on
// its distance and latitude, so the orbit's node and the Earth's rotation do not matter.
double orbit_averaged_exponential_scale(double density_kg_m3, double r_m, double i_rad) {
  constexpr int kSamples = 720;
  double mean = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double u = astro::constants::kTwoPi * (static_cast<double>(k) + 0.5) / kSamples;
    const astro::Vec3 r{r_m * std::cos(u), r_m * std::sin(u) * std::cos(i_rad), r_m * std::sin(u) * std::sin(i_rad)};
    mean += astro::ExponentialAtmosphere::table_density(astro::ecef_to_geodetic(r).altitude_m) / kSamples;
  }
  return density_kg_m3 / mean;
}

std::string exponential_truth_spec(const Scenario& s) {
  if (s.exponential_match_density_kg_m3 && s.exponential_match_orbit_average) {
    return controller::exponential_atmosphere_spec(orbit_averaged_exponential_scale(
        *s.exponential_match_density_kg_m3, astro::constants::kEarthRadius + s.altitude_km * 1e3,
        s.inclination_deg * astro::constants::kDegToRad));
  }
  if (s.exponential_match_density_kg_m3 && s.exponential_match_altitude_km) {
    return controller::exponential_atmosphere_spec(
        astro::ExponentialAtmosphere::matched_to(*s.exponential_match_density_kg_m3, *s.exponential_match_altitude_km * 1e3)
            .scale_factor());
  }
  return "exponential";
}

}  // namespace

std::string truth_atmosphere_spec(const Scenario& s) {
  return s.truth_atmosphere == "exponential" ? exponential_truth_spec(s) : s.truth_atmosphere;
}

bool Scenario::od_is_tle(const std::string& id) const {
  return od_all_tle || std::find(od_tle_satellites.begin(), od_tle_satellites.end(), id) != od_tle_satellites.end();
}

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

namespace {

/// "orbit": the common deployment orbit.
void read_orbit(ObjectReader& top, Scenario& s) {
  const std::string_view source = top.source();
  if (const json* o = top.object("orbit")) {
    ObjectReader r(*o, "orbit", source);
    s.altitude_km = r.number("altitude_km", s.altitude_km, 150.0, 1000.0);
    s.inclination_deg = r.number("inclination_deg", s.inclination_deg, 0.0, 180.0);
    s.raan_deg = r.number("raan_deg", s.raan_deg, -360.0, 360.0);
    s.arg_latitude_deg = r.number("arg_latitude_deg", s.arg_latitude_deg, -360.0, 360.0);
    s.eccentricity = r.number("eccentricity", s.eccentricity, 0.0, 0.05);
    r.finish();
  }
}

/// "fleet": size, mass and the prior BCs (or C_D with the two cross-sections).
void read_fleet(ObjectReader& top, Scenario& s) {
  const std::string_view source = top.source();
  {
    const json* o = top.object("fleet");
    if (!o) top.fail("fleet", "is required");
    ObjectReader r(*o, "fleet", source);
    s.satellites = static_cast<int>(r.integer("satellites", s.satellites, 2, 2000));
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
}

/// "deployment": the release pattern and the commissioning stagger.
void read_deployment(ObjectReader& top, Scenario& s) {
  const std::string_view source = top.source();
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
}

/// "truth": the sky (gravity, density model and its match, space weather) and its mismatch with the controller.
void read_truth(ObjectReader& top, Scenario& s) {
  const std::string_view source = top.source();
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
}

/// "od": the OD products' noise.
void read_od(ObjectReader& top, Scenario& s) {
  const std::string_view source = top.source();
  if (const json* o = top.object("od")) {
    ObjectReader r(*o, "od", source);
    s.od_position_sigma_m = r.number("position_sigma_m", s.od_position_sigma_m, 0.0, 1e4);
    s.od_velocity_sigma_m_s = r.number("velocity_sigma_m_s", s.od_velocity_sigma_m_s, 0.0, 10.0);
    s.od_all_tle = r.string("source", "gps", {"gps", "tle"}) == "tle";
    if (const json* list = r.object("tle_satellites")) {
      if (!list->is_array()) r.fail("tle_satellites", "must be an array of satellite ids (\"sat-1\", ...)");
      for (const auto& id : *list) {
        if (!id.is_string()) r.fail("tle_satellites", "must be an array of satellite ids (\"sat-1\", ...)");
        s.od_tle_satellites.push_back(id.get<std::string>());
      }
    }
    if (const json* e = r.object("tle_error")) {
      if (!e->is_object()) r.fail("tle_error", "must be an object");
      ObjectReader er(*e, "od.tle_error", source);
      auto& t = s.od_tle_error;
      t.radial_m = er.number("radial_m", t.radial_m, 0.0, 1e5);
      t.along_track_m = er.number("along_track_m", t.along_track_m, 0.0, 1e5);
      t.cross_track_m = er.number("cross_track_m", t.cross_track_m, 0.0, 1e5);
      t.semi_major_axis_m = er.number("semi_major_axis_m", t.semi_major_axis_m, 0.0, 1e4);
      er.finish();
    }
    r.finish();
  }
}

/// "ground_stations": the deployment's network for uplink at contacts.
void read_ground_stations(ObjectReader& top, Scenario& s) {
  const json* o = top.object("ground_stations");
  if (!o) return;
  ObjectReader r(*o, "ground_stations", top.source());
  s.ground_station_network = r.string("network", s.ground_station_network, {"ksat", "ssc", "aws"});
  if (const json* list = r.object("stations")) {
    if (!list->is_array() || list->empty()) r.fail("stations", "must be a non-empty array of station names");
    for (const auto& n : *list) {
      if (!n.is_string()) r.fail("stations", "must be a non-empty array of station names");
      s.ground_station_names.push_back(n.get<std::string>());
    }
  }
  s.ground_station_min_elevation_deg =
      r.number("min_elevation_deg", s.ground_station_min_elevation_deg, 0.0, 45.0);
  r.finish();
}

/// "controller": the cycle, the slot plan and the campaign's options (controller/phasing_options_codec.hpp).
void read_controller(ObjectReader& top, Scenario& s) {
  const std::string_view source = top.source();
  {
    const json empty = json::object();
    const json* o = top.object("controller");
    ObjectReader r(o ? *o : empty, "controller", source);
    s.cycle_days = r.number("cycle_days", s.cycle_days, 0.25, 30.0);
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
    // The OD products' noise is what the controller assumes unless the block says otherwise, and its density model
    // is the truth's base model when that is the exponential one (a scaled table the controller is told of).
    if (r.has("seed")) r.fail("seed", "is the scenario's top-level 'seed' (it seeds the truth and the controller)");
    controller::PhasingCampaignOptions defaults;
    defaults.od_position_sigma_m = s.od_position_sigma_m;
    defaults.od_velocity_sigma_m_s = s.od_velocity_sigma_m_s;
    if (s.truth_atmosphere == "exponential") defaults.atmosphere = exponential_truth_spec(s);
    s.campaign = controller::read_phasing_options(r, defaults);
    r.finish();
  }
}

}  // namespace

std::vector<controller::GroundStation> scenario_ground_stations(const Scenario& scenario,
                                                                const std::string& groundstations_dir) {
  const std::string path = groundstations_dir + "/" + scenario.ground_station_network + ".json";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(scenario.name + ": 'ground_stations.network': cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  try {
    auto network = controller::parse_ground_station_network(
        text.str(), path, scenario.ground_station_min_elevation_deg * astro::constants::kDegToRad);
    if (scenario.ground_station_names.empty()) return network;
    return controller::select_ground_stations(network, scenario.ground_station_names,
                                              scenario.name + ": 'ground_stations.stations'");
  } catch (const InvalidArgument& e) {
    throw ScenarioError(e.what());
  }
}

Scenario parse_scenario(std::string_view json_text, std::string_view source) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::exception& e) {  // parse errors, and numbers beyond double range (out_of_range)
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
  s.days = static_cast<int>(top.integer("days", s.days, 1, 2000));
  s.span_over_oracle_bound = top.number("span_over_oracle_bound", 0.0, 0.0, 20.0);
  s.seed = static_cast<unsigned long long>(top.integer("seed", 1, 0, 2147483647));
  if (!top.has("fleet")) top.fail("fleet", "is required");
  read_orbit(top, s);
  read_fleet(top, s);
  read_deployment(top, s);
  read_truth(top, s);
  read_od(top, s);  // before the controller block, whose OD noise model defaults to it
  read_ground_stations(top, s);
  read_controller(top, s);

  top.finish();
  s.validate();
  return s;
}

}  // namespace dragfleet::sim
