#include "services/daemon/lqr_cycle_runner.hpp"

#include <cmath>
#include <set>

#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/propagation/propagator.hpp"
#include "command_gen/lqr/lqr_controller.hpp"
#include "command_gen/lqr/lqr_units.hpp"
#include "command_gen/lqr/mean_relative_state.hpp"
#include "command_gen/lqr/pitch_schedule.hpp"
#include "services/daemon/fleet_settings.hpp"
#include "sim/setup/model_setup.hpp"

namespace dragfleet::service {

namespace lqr = command_gen::lqr;
using nlohmann::json;

namespace {

constexpr double kDeg = astro::constants::kDegToRad;
constexpr double kDay = 86400.0;


/// Orbit-averaged density over the mean orbit (36 points in mean anomaly) [kg/m^3].
double orbit_average_density(const astro::Atmosphere& atm, const astro::MeanKeplerian& mean) {
  double sum = 0.0;
  constexpr int kN = 36;
  for (int k = 0; k < kN; ++k) {
    astro::MeanKeplerian m = mean;
    m.M_rad = mean.M_rad + astro::constants::kTwoPi * k / kN;
    sum += atm.density(mean.epoch, astro::mean_to_cartesian(m).r_eci_m);
  }
  return sum / kN;
}

}  // namespace

CycleOutcome LqrCycleRunner::run(const FleetCycleRequest& request, JobControl& control) {
  CycleOutcome out;
  if (request.satellites.size() != 2) {
    out.message = "an lqr fleet is a pair (chaser and target); this cycle has " +
                  std::to_string(request.satellites.size()) + " satellites with OD";
    return out;
  }
  const std::size_t target_index =
      request.reference_satellite && request.satellites[1].id == *request.reference_satellite ? 1 : 0;
  const std::size_t chaser_index = 1 - target_index;
  const json lqr_settings = request.settings.is_object() && request.settings.contains("lqr")
                                ? request.settings.at("lqr")
                                : json::object();
  if (!lqr_settings.is_object()) throw InvalidArgument("fleet setting 'lqr' must be an object");
  static const std::set<std::string> known = {"s1_m2", "s2_m2", "cd", "q1", "q2", "step_s", "horizon_days",
                                              "rho_chaser_kg_m3", "rho_target_kg_m3", "settle_radius"};
  for (const auto& [key, value] : lqr_settings.items()) {
    if (known.count(key) == 0) throw InvalidArgument("unknown fleet setting 'lqr." + key + "'");
  }
  const double max_age_s = number_setting(request.settings, "max_od_age_days", 3.0) * kDay;

  // 1. Mean elements of both at the cycle epoch.
  const astro::ForceModel force(sim::make_gravity("j2"));
  const astro::Propagator propagator;
  astro::MeanKeplerian mean[2];
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& od = request.od[k];
    const double age = request.cycle_epoch - od.state.epoch;
    if (age > max_age_s) {
      out.message = "OD of '" + od.id + "' is " + std::to_string(age / 3600.0) + " h old (limit " +
                    std::to_string(max_age_s / 3600.0) + " h): no new commands";
      return out;
    }
    const auto r = propagator.propagate(force, od.state, request.cycle_epoch);
    if (!r.ok()) throw NumericalError("propagating the OD of '" + od.id + "' to the cycle epoch: " + r.message);
    mean[k] = astro::cartesian_to_mean_keplerian(r.final_state);
  }
  const astro::MeanKeplerian& target = mean[target_index];
  const astro::MeanKeplerian& chaser = mean[chaser_index];
  const lqr::MeanRelativeState w = lqr::mean_relative_state(chaser, target);  // Eq. 11-12

  // 2. The controller and its schedule.
  lqr::LqrConfig cfg;
  cfg.plant.a0_m = target.a_m;
  cfg.plant.inclination_rad = target.i_rad;
  cfg.geometry.s1_m2 = number_setting(lqr_settings, "s1_m2", 0.06, "lqr.");
  cfg.geometry.s2_m2 = number_setting(lqr_settings, "s2_m2", 0.01, "lqr.");
  const double m_t = request.satellites[target_index].mass_kg, m_c = request.satellites[chaser_index].mass_kg;
  if (!(m_t > 0.0) || std::abs(m_t - m_c) > 1e-9 * m_t) {
    out.message = "the LQR controller assumes one mass for both satellites (Mazal Sec. II): configured " +
                  std::to_string(m_c) + " and " + std::to_string(m_t) + " kg";
    return out;
  }
  cfg.geometry.mass_kg = m_t;
  cfg.cd_nominal = number_setting(lqr_settings, "cd", 2.2, "lqr.");
  cfg.weights.q1_tilde = number_setting(lqr_settings, "q1", 5e-17, "lqr.");
  cfg.weights.q2_tilde = number_setting(lqr_settings, "q2", 5e-17, "lqr.");
  std::string density_source = "fleet settings";
  if (lqr_settings.contains("rho_chaser_kg_m3") || lqr_settings.contains("rho_target_kg_m3")) {
    cfg.densities.rho_chaser_kg_m3 = number_setting(lqr_settings, "rho_chaser_kg_m3", 0.0, "lqr.");
    cfg.densities.rho_target_kg_m3 = number_setting(lqr_settings, "rho_target_kg_m3", 0.0, "lqr.");
  } else {
    control.report_progress({{"stage", "nominal densities (NRLMSISE-00)"}});
    const astro::Nrlmsise00Atmosphere atm(space_weather_.get());
    cfg.densities.rho_chaser_kg_m3 = orbit_average_density(atm, chaser);
    cfg.densities.rho_target_kg_m3 = orbit_average_density(atm, target);
    density_source = "NRLMSISE-00 orbit average (CSSI space weather)";
  }
  const lqr::LqrController controller(cfg);  // validates the configuration
  lqr::PitchScheduleOptions so;
  so.step_s = number_setting(lqr_settings, "step_s", 600.0, "lqr.");
  so.horizon_s = number_setting(lqr_settings, "horizon_days", 1.0, "lqr.") * kDay;
  control.report_progress({{"stage", "pitch schedule"}});
  const lqr::PitchSchedule schedule = lqr::plan_pitch_schedule(controller, w, so);

  // 3. Outcome: one pitch window per satellite with the held angles.
  json chaser_profile = json::array(), target_profile = json::array();
  SatellitePrediction pred;
  pred.satellite = request.satellites[chaser_index].id;
  std::size_t saturated = 0;
  for (const auto& s : schedule.samples) {
    const astro::Epoch t = request.cycle_epoch + s.t_s;
    const std::string iso = t.to_iso8601_utc(3);
    chaser_profile.push_back({{"t", iso}, {"angle_deg", s.beta_chaser_rad / kDeg}});
    target_profile.push_back({{"t", iso}, {"angle_deg", s.beta_target_rad / kDeg}});
    pred.theta.push_back({t, s.state.delta_theta_rad});
    if (s.saturation != lqr::Saturation::kNone) ++saturated;
  }
  const astro::Epoch end = request.cycle_epoch + so.horizon_s;
  for (std::size_t k : {chaser_index, target_index}) {
    SatelliteCommands c;
    c.satellite = request.satellites[k].id;
    CommandWindow cw;
    cw.start = request.cycle_epoch;
    cw.end = end;
    cw.kind = CommandKind::kPitch;
    cw.profile = {{"hold_s", so.step_s}, {"samples", k == chaser_index ? chaser_profile : target_profile}};
    c.windows.push_back(std::move(cw));
    out.commands.push_back(std::move(c));
  }
  out.predictions.push_back(std::move(pred));
  // Time from which the nominal prediction stays inside the settling radius (Mazal's Eq. 39 bound is 0.0195 in
  // the normalised [rad, km] norm for the paper's set-up; the default 0.02 is that), if inside the horizon.
  const double radius = number_setting(lqr_settings, "settle_radius", 0.02, "lqr.");
  if (const auto settled = lqr::settling_time_s(schedule, radius)) out.phasing_time_s = *settled;
  const auto& last = schedule.samples.back();
  out.status = CycleStatus::kSucceeded;
  out.message = "pitch schedule over " + std::to_string(so.horizon_s / 3600.0) + " h, " +
                std::to_string(saturated) + " of " + std::to_string(schedule.samples.size()) + " steps saturated";
  out.details["relative_state"] = {{"epoch", request.cycle_epoch.to_iso8601_utc(3)},
                                   {"chaser", request.satellites[chaser_index].id},
                                   {"target", request.satellites[target_index].id},
                                   {"delta_theta_deg", w.delta_theta_rad / kDeg},
                                   {"delta_a_m", w.delta_a_m},
                                   {"along_track_km", w.delta_theta_rad * target.a_m / 1e3}};
  out.details["predicted_end"] = {{"delta_theta_deg", last.state.delta_theta_rad / kDeg},
                                  {"delta_a_m", last.state.delta_a_m}};
  out.details["controller"] = {{"k1_per_m_rad", controller.gain().k1_per_m_rad()},
                               {"k2_per_m2", controller.gain().k2_per_m2()},
                               {"rho_chaser_kg_m3", cfg.densities.rho_chaser_kg_m3},
                               {"rho_target_kg_m3", cfg.densities.rho_target_kg_m3},
                               {"density_source", density_source},
                               {"sampled_spectral_radius", schedule.sampled_spectral_radius},
                               {"settle_radius_normalised", radius}};
  return out;
}

}  // namespace dragfleet::service
