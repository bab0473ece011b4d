// dragfleet aero: drag and lift coefficients and ballistic coefficients of a named shape at an angle of attack.
#include <cmath>

#include "astro/aero/ballistic_coefficients.hpp"
#include "astro/aero/flow_conditions.hpp"
#include "astro/aero/named_shapes.hpp"
#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/frames.hpp"
#include "services/cli/cli_common.hpp"
#include "services/cli/space_weather_option.hpp"

namespace dragfleet::cli {

namespace {

struct AeroArgs {
  std::string shape, aoa, alt = "300", epoch = "2016-10-22T00:00:00.000Z", space_weather;
};

void run(const AeroArgs& a) {
  astro::SpacecraftShape shape;
  try {
    shape = astro::spacecraft_shape_by_name(a.shape);
  } catch (const dragfleet::InvalidArgument& e) {
    throw UsageError(std::string("option --shape: ") + e.what());
  }
  const double aoa_deg = parse_finite("--aoa-deg", a.aoa);
  if (std::abs(aoa_deg) > 180.0) throw UsageError("option --aoa-deg: must be within [-180, 180]");
  const double alt_km = parse_finite("--alt-km", a.alt);
  if (alt_km < 100.0 || alt_km > 1000.0) throw UsageError("option --alt-km: must be within [100, 1000]");
  const astro::Epoch epoch = parse_epoch("--epoch", a.epoch);
  // Flow: NRLMSISE-00 at the sub-solar-independent point (0 N, 0 E) of the epoch, speed of a circular orbit
  // relative to the co-rotating atmosphere (equatorial prograde).
  const auto sw = load_cssi("--space-weather", a.space_weather.empty() ? default_space_weather_file() : a.space_weather);
  const astro::Nrlmsise00Atmosphere atm(sw);
  const astro::Vec3 r_ecef = astro::geodetic_to_ecef({0.0, 0.0, alt_km * 1e3});
  const astro::Vec3 r_eci = astro::ecef_to_eci_position(r_ecef, epoch, atm.earth_orientation());
  const double v_circ = std::sqrt(astro::constants::kMuEarth / r_eci.norm());
  const double speed = v_circ - astro::constants::kEarthRotationRate * r_eci.norm();
  const astro::FlowConditions flow = astro::flow_conditions_from_sample(atm.sample(epoch, r_eci), speed);
  const astro::AeroCoefficients c = astro::aero_coefficients(shape, aoa_deg * astro::constants::kDegToRad, flow);
  nlohmann::json out;
  out["shape"] = a.shape;
  out["mass_kg"] = shape.mass_kg;
  out["aoa_deg"] = aoa_deg;
  out["model"] = "panel method, Sentman with SESAM accommodation";
  out["flow"] = {{"speed_m_s", flow.speed_m_s}, {"temperature_K", flow.temperature_K},
                 {"mean_molecular_mass_kg", flow.mean_molecular_mass_kg}, {"n_O_m3", flow.n_O_m3},
                 {"alt_km", alt_km}, {"epoch", epoch.to_iso8601_utc(3)}};
  out["C_D"] = c.drag_coefficient;
  out["C_L"] = c.lift_coefficient;
  out["reference_area_m2"] = c.reference_area_m2;
  out["beta_kg_m2"] = c.beta_kg_m2;
  out["beta_L_kg_m2"] = c.beta_lift_kg_m2 ? nlohmann::json(*c.beta_lift_kg_m2) : nlohmann::json(nullptr);
  out["inverse_beta_m2_kg"] = c.inverse_beta_m2_kg;
  out["inverse_beta_L_m2_kg"] = c.inverse_beta_lift_m2_kg;
  out["accommodation"] = c.accommodation;
  print_json(out);
}

}  // namespace

void register_aero(CLI::App& app) {
  auto a = std::make_shared<AeroArgs>();
  CLI::App* sub = app.add_subcommand("aero", "Aerodynamic and ballistic coefficients of a shape");
  sub->add_option("--shape", a->shape, "traub-3u | mazal-box | planet-dove")->required();
  sub->add_option("--aoa-deg", a->aoa, "Angle of attack [deg]")->required();
  sub->add_option("--alt-km", a->alt, "Altitude of the flow conditions [km] (default 300)");
  sub->add_option("--epoch", a->epoch, "Epoch of the flow conditions (default 2016-10-22)");
  sub->add_option("--space-weather", a->space_weather, "CSSI file (default: bundled)");
  sub->callback([a] { run(*a); });
}

}  // namespace dragfleet::cli
