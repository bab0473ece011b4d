// dragfleet propagate: numerical propagation of one ECI state under a chosen force model.
#include <cmath>

#include "astro/aero/cannonball.hpp"
#include "astro/aero/named_shapes.hpp"
#include "astro/aero/sentman.hpp"
#include "astro/atmosphere/exponential_atmosphere.hpp"
#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/forces/aerodynamic_force.hpp"
#include "astro/forces/cannonball_drag_force.hpp"
#include "astro/forces/yaw_attitude_law.hpp"
#include "astro/propagation/propagator.hpp"
#include "services/cli/space_weather_option.hpp"
#include "services/cli/cli_common.hpp"
#include "controller/model_factory.hpp"

namespace dragfleet::cli {

namespace {

struct PropagateArgs {
  std::string epoch, r, v, gravity = "egm96:10x10", method = "dp54";
  std::string duration_s, step_output_s, rel_tol = "1e-11", abs_tol = "1e-6";
  std::string atmosphere = "none", mass_kg, cd, area_m2, shape, attitude, space_weather;
};

/// The drag force asked for on the command line (none when --atmosphere none).
std::shared_ptr<const astro::SurfaceForce> drag_force(const PropagateArgs& a, std::shared_ptr<const astro::AttitudeLaw>& law) {
  if (a.atmosphere == "none") {
    if (!a.mass_kg.empty() || !a.cd.empty() || !a.area_m2.empty() || !a.shape.empty()) {
      throw UsageError("options --mass-kg/--cd/--area-m2/--shape need --atmosphere exponential|nrlmsise00");
    }
    return nullptr;
  }
  // The one factory of model names (controller/model_factory.hpp): nrlmsise00, exponential, exponential:S.
  std::shared_ptr<const astro::Atmosphere> atm;
  try {
    controller::check_atmosphere_spec(a.atmosphere);
    atm = controller::make_atmosphere(
        a.atmosphere, a.atmosphere == "nrlmsise00" ? load_cssi("--space-weather", a.space_weather.empty()
                                                                                      ? default_space_weather_file()
                                                                                      : a.space_weather)
                                                   : nullptr);
  } catch (const dragfleet::InvalidArgument& e) {
    throw UsageError(std::string("option --atmosphere: ") + e.what() + " (or none)");
  }
  if (!a.shape.empty()) {
    if (!a.cd.empty() || !a.area_m2.empty()) throw UsageError("option --shape excludes --cd and --area-m2");
    astro::SpacecraftShape shape;
    try {
      shape = astro::spacecraft_shape_by_name(a.shape);
    } catch (const dragfleet::InvalidArgument& e) {
      throw UsageError(std::string("option --shape: ") + e.what());
    }
    if (!a.mass_kg.empty()) shape.mass_kg = parse_finite("--mass-kg", a.mass_kg);
    if (!(shape.mass_kg > 0.0)) throw UsageError("option --mass-kg: must be > 0");
    double yaw_deg = 0.0;
    if (!a.attitude.empty()) {
      if (a.attitude.rfind("yaw:", 0) != 0) throw UsageError("option --attitude: expected yaw:DEG, got '" + a.attitude + "'");
      yaw_deg = parse_finite("--attitude", a.attitude.substr(4));
    }
    law = std::make_shared<astro::YawProfileAttitudeLaw>(yaw_deg * astro::constants::kDegToRad);
    return std::make_shared<astro::AerodynamicForce>(atm, shape,
                                                     std::make_shared<astro::SentmanModel>(astro::SentmanModel::with_sesam()));
  }
  if (a.mass_kg.empty() || a.cd.empty() || a.area_m2.empty()) {
    throw UsageError("drag needs --mass-kg, --cd and --area-m2 (cannonball) or --shape NAME [--attitude yaw:DEG]");
  }
  astro::Cannonball ball;
  ball.drag_coefficient = parse_finite("--cd", a.cd);
  ball.area_m2 = parse_finite("--area-m2", a.area_m2);
  ball.mass_kg = parse_finite("--mass-kg", a.mass_kg);
  if (!(ball.drag_coefficient > 0.0)) throw UsageError("option --cd: must be > 0");
  if (!(ball.area_m2 > 0.0)) throw UsageError("option --area-m2: must be > 0");
  if (!(ball.mass_kg > 0.0)) throw UsageError("option --mass-kg: must be > 0");
  return std::make_shared<astro::CannonballDragForce>(atm, ball);
}

nlohmann::json state_json(const astro::CartesianState& s, const astro::Epoch& t0) {
  return {{"epoch", s.epoch.to_iso8601_utc(3)}, {"t_s", s.epoch - t0}, {"r_eci_m", to_json(s.r_eci_m)},
          {"v_eci_m_s", to_json(s.v_eci_m_s)}};
}

void run(const PropagateArgs& args) {
  astro::CartesianState s;
  s.epoch = parse_epoch("--epoch", args.epoch);
  s.r_eci_m = parse_vec3("--r-eci-m", args.r);
  s.v_eci_m_s = parse_vec3("--v-eci-m-s", args.v);
  const double duration = parse_finite("--duration-s", args.duration_s);
  astro::PropagatorOptions opt;
  if (args.method == "dp54") {
    opt.method = astro::IntegrationMethod::kDormandPrince54;
  } else if (args.method == "rkf78") {
    opt.method = astro::IntegrationMethod::kRungeKuttaFehlberg78;
  } else {
    throw UsageError("option --method: unknown integrator '" + args.method + "' (expected dp54 or rkf78)");
  }
  opt.rel_tolerance = parse_finite("--rel-tol", args.rel_tol);
  opt.abs_tolerance = parse_finite("--abs-tol", args.abs_tol);
  try {
    opt.validate();
  } catch (const dragfleet::InvalidArgument& e) {
    throw UsageError(std::string("integrator options: ") + e.what());
  }
  std::shared_ptr<const astro::GravityModel> gravity;
  try {
    gravity = controller::make_gravity(args.gravity);
  } catch (const dragfleet::InvalidArgument& e) {
    throw UsageError(std::string("option --gravity: ") + e.what());
  }
  s.mu_m3_s2 = gravity->mu();
  astro::ForceModel force(gravity);
  std::shared_ptr<const astro::AttitudeLaw> law;
  if (auto drag = drag_force(args, law)) force.add(drag);
  if (law) force.set_attitude_law(law);
  const astro::Propagator propagator(opt);
  nlohmann::json out;
  out["units"] = "SI: metres, seconds";
  out["frame"] = "EME2000 (ECI)";
  out["gravity"] = args.gravity;
  out["integrator"] = args.method;
  out["atmosphere"] = args.atmosphere;
  astro::PropagationResult summary;
  if (!args.step_output_s.empty()) {
    const double step = parse_finite("--step-output-s", args.step_output_s);
    if (!(step > 0.0)) throw UsageError("option --step-output-s: must be > 0");
    const astro::TrajectoryResult traj = propagator.sample(force, s, s.epoch + duration, step);
    summary = traj.summary;
    out["samples"] = nlohmann::json::array();
    for (const auto& st : traj.states) out["samples"].push_back(state_json(st, s.epoch));
  } else {
    summary = propagator.propagate(force, s, s.epoch + duration);
  }
  out["status"] = astro::to_string(summary.status);
  if (!summary.ok()) out["message"] = summary.message;
  out["final"] = state_json(summary.final_state, s.epoch);
  out["r_eci_m"] = to_json(summary.final_state.r_eci_m);
  out["v_eci_m_s"] = to_json(summary.final_state.v_eci_m_s);
  out["steps_accepted"] = summary.steps_accepted;
  out["steps_rejected"] = summary.steps_rejected;
  print_json(out);
  if (!summary.ok()) throw dragfleet::NumericalError("propagation stopped: " + summary.message);
}

}  // namespace

void register_propagate(CLI::App& app) {
  auto args = std::make_shared<PropagateArgs>();
  CLI::App* sub = app.add_subcommand("propagate", "Propagate an ECI state numerically");
  sub->add_option("--epoch", args->epoch, "Initial epoch, ISO-8601 UTC")->required();
  sub->add_option("--r-eci-m", args->r, "Initial position in ECI [m]: x,y,z")->required();
  sub->add_option("--v-eci-m-s", args->v, "Initial velocity in ECI [m/s]: vx,vy,vz")->required();
  sub->add_option("--duration-s", args->duration_s, "Span to propagate [s] (negative: backwards)")->required();
  sub->add_option("--gravity", args->gravity, "point | j2 | zonal:N | egm96:NxM (default egm96:10x10)");
  sub->add_option("--step-output-s", args->step_output_s, "Also output samples every DT seconds");
  sub->add_option("--method", args->method, "Integrator: dp54 (default) or rkf78");
  sub->add_option("--rel-tol", args->rel_tol, "Relative tolerance (default 1e-11)");
  sub->add_option("--abs-tol", args->abs_tol, "Absolute tolerance [m, m/s] (default 1e-6)");
  sub->add_option("--atmosphere", args->atmosphere, "none (default) | exponential | nrlmsise00");
  sub->add_option("--mass-kg", args->mass_kg, "Spacecraft mass [kg]");
  sub->add_option("--cd", args->cd, "Cannonball drag coefficient");
  sub->add_option("--area-m2", args->area_m2, "Cannonball drag area [m^2]");
  sub->add_option("--shape", args->shape, "Panel shape: traub-3u | mazal-box | planet-dove");
  sub->add_option("--attitude", args->attitude, "yaw:DEG (body yawed from the Frenet frame; with --shape)");
  sub->add_option("--space-weather", args->space_weather, "CSSI file for NRLMSISE-00 (default: bundled)");
  sub->callback([args] { run(*args); });
}

}  // namespace dragfleet::cli
