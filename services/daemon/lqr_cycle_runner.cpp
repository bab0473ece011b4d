#include "services/daemon/lqr_cycle_runner.hpp"

#include <cmath>
#include <memory>

#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "command_gen/lqr/pitch_allocation.hpp"
#include "controller/lqr_cycle.hpp"
#include "controller/lqr_cycle_state.hpp"
#include "controller/lqr_options_codec.hpp"

namespace dragfleet::service {

namespace lqr = command_gen::lqr;
using nlohmann::json;

namespace {

constexpr double kDeg = astro::constants::kDegToRad;

const char* saturation_name(lqr::Saturation s) {
  switch (s) {
    case lqr::Saturation::kNone: return "none";
    case lqr::Saturation::kUpper: return "upper";
    case lqr::Saturation::kLower: return "lower";
  }
  return "none";
}

/// The state stored with the plan in force, or a new manoeuvre's when there is none or it is another
/// controller's (the fleet's method was changed). A malformed LQR state fails the cycle (OptionsError).
controller::LqrCycleState previous_state(const FleetCycleRequest& request) {
  if (!request.campaign_state || !controller::is_lqr_state(*request.campaign_state)) return {};
  return controller::lqr_state_from_json(*request.campaign_state, "campaign_state", "the plan in force");
}

/// Per satellite, its blackouts over the horizon (controller/lqr_cycle.hpp): the pitch fixed at the minimum-drag
/// attitude in [start, end). The phasing runner's document with the LQR's drag mode.
json blackouts_json(const controller::LqrCyclePlan& plan, const controller::BlackoutOptions& options,
                    const std::string& chaser, const std::string& target) {
  json rules = json::array();
  for (const auto r : options.rules) rules.push_back(controller::to_string(r));
  json sats = json::object();
  for (const auto& [id, list] : {std::pair<const std::string&, const std::vector<controller::Blackout>&>{chaser, plan.chaser_blackouts},
                                 {target, plan.target_blackouts}}) {
    json items = json::array();
    for (const auto& b : list) {
      items.push_back({{"start", b.start.to_iso8601_utc(3)},
                       {"end", b.end.to_iso8601_utc(3)},
                       {"reason", b.reason},
                       {"duration_s", b.end - b.start}});
    }
    sats[id] = items;
  }
  return {{"cycle_epoch", plan.epoch.to_iso8601_utc(3)},
          {"drag_mode", "pitch"},
          {"fixed_pitch_deg", lqr::kBlackoutPitchRad / kDeg},
          {"rules", rules},
          {"near_contact_min", options.near_contact_s / 60.0},
          {"span_hours", options.span_s / 3600.0},
          {"satellites", sats}};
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
  // The one codec of the lqr settings (strict: OptionsError naming 'lqr.<key>' fails the cycle with that message).
  controller::LqrCycleOptions options = controller::decode_lqr_options(request.settings, "fleet settings");
  if (options.blackouts.near_contact_s > 0.0) {
    if (stations_.empty()) {
      out.message = "lqr.no_high_drag_near_contact_min needs the deployment's ground stations ([ground_stations]); "
                    "none are loaded";
      return out;
    }
    options.stations = stations_;
  }
  const double m_t = request.satellites[target_index].mass_kg, m_c = request.satellites[chaser_index].mass_kg;
  if (!(m_t > 0.0) || std::abs(m_t - m_c) > 1e-9 * m_t) {
    out.message = "the LQR controller assumes one mass for both satellites (Mazal Sec. II): configured " +
                  std::to_string(m_c) + " and " + std::to_string(m_t) + " kg";
    return out;
  }
  std::shared_ptr<const astro::Atmosphere> atmosphere;
  if (!options.densities) {
    control.report_progress({{"stage", "nominal densities (NRLMSISE-00)"}});
    atmosphere = std::make_shared<astro::Nrlmsise00Atmosphere>(space_weather_.get());
  }
  controller::LqrRendezvous rendezvous(options, m_t, atmosphere, previous_state(request));
  control.report_progress({{"stage", "pitch schedule"}});
  const controller::LqrCyclePlan plan =
      rendezvous.run_cycle(request.cycle_epoch, request.od[chaser_index].state, request.od[target_index].state,
                           {request.satellites[chaser_index].id, request.satellites[target_index].id});
  if (plan.status != controller::LqrCycleStatus::kPlanned) {
    out.message = plan.message;
    return out;
  }
  const lqr::PitchSchedule& schedule = plan.schedule;

  // One pitch window per satellite over the horizon with the held angles; the prediction and the schedule's
  // inputs in the details (the simulator's records read them: `simulate --against`).
  json chaser_profile = json::array(), target_profile = json::array();
  json t_s = json::array(), d_theta = json::array(), d_a = json::array(), nu_des = json::array(),
       nu_app = json::array(), saturation = json::array(), hold_start = json::array(),
       blackout_c = json::array(), blackout_t = json::array();
  SatellitePrediction pred;
  pred.satellite = request.satellites[chaser_index].id;
  for (const auto& s : schedule.samples) {
    const astro::Epoch t = request.cycle_epoch + s.t_s;
    const std::string iso = t.to_iso8601_utc(3);
    json c = {{"t", iso}, {"angle_deg", s.beta_chaser_rad / kDeg}};
    json g = {{"t", iso}, {"angle_deg", s.beta_target_rad / kDeg}};
    if (s.chaser_blackout) c["blackout"] = true;
    if (s.target_blackout) g["blackout"] = true;
    chaser_profile.push_back(std::move(c));
    target_profile.push_back(std::move(g));
    hold_start.push_back(s.hold_start);
    blackout_c.push_back(s.chaser_blackout);
    blackout_t.push_back(s.target_blackout);
    pred.theta.push_back({t, s.state.delta_theta_rad});
    t_s.push_back(s.t_s);
    d_theta.push_back(s.state.delta_theta_rad);
    d_a.push_back(s.state.delta_a_m);
    nu_des.push_back(s.nu_desired_per_m);
    nu_app.push_back(s.nu_applied_per_m);
    saturation.push_back(saturation_name(s.saturation));
  }
  const astro::Epoch end = request.cycle_epoch + options.horizon_s;
  for (std::size_t k : {chaser_index, target_index}) {
    SatelliteCommands c;
    c.satellite = request.satellites[k].id;
    CommandWindow cw;
    cw.start = request.cycle_epoch;
    cw.end = end;
    cw.kind = CommandKind::kPitch;
    cw.profile = {{"hold_s", options.step_s}, {"samples", k == chaser_index ? chaser_profile : target_profile}};
    c.windows.push_back(std::move(cw));
    out.commands.push_back(std::move(c));
  }
  out.predictions.push_back(std::move(pred));
  if (plan.settling_time_s) out.phasing_time_s = *plan.settling_time_s;
  const auto& last = schedule.samples.back();
  out.status = CycleStatus::kSucceeded;
  out.message = plan.message;
  const lqr::LqrConfig& cfg = plan.config;
  out.details["relative_state"] = {{"epoch", request.cycle_epoch.to_iso8601_utc(3)},
                                   {"chaser", request.satellites[chaser_index].id},
                                   {"target", request.satellites[target_index].id},
                                   {"relative_angle", controller::to_string(options.relative_angle)},
                                   {"delta_theta_deg", plan.w.delta_theta_rad / kDeg},
                                   {"delta_a_m", plan.w.delta_a_m},
                                   {"along_track_km", plan.w.delta_theta_rad * plan.target_mean.a_m / 1e3}};
  out.details["predicted_end"] = {{"delta_theta_deg", last.state.delta_theta_rad / kDeg},
                                  {"delta_a_m", last.state.delta_a_m}};
  out.details["controller"] = {{"k1_per_m_rad", plan.k1_per_m_rad},
                               {"k2_per_m2", plan.k2_per_m2},
                               {"a0_m", cfg.plant.a0_m},
                               {"inclination_deg", cfg.plant.inclination_rad / kDeg},
                               {"rho_chaser_kg_m3", cfg.densities.rho_chaser_kg_m3},
                               {"rho_target_kg_m3", cfg.densities.rho_target_kg_m3},
                               {"density_source", plan.density_source},
                               {"sampled_spectral_radius", schedule.sampled_spectral_radius},
                               {"settle_radius_normalised", options.settle_radius_normalised}};
  out.details["schedule"] = {{"t_s", t_s},
                             {"delta_theta_rad", d_theta},
                             {"delta_a_m", d_a},
                             {"nu_desired_per_m", nu_des},
                             {"nu_applied_per_m", nu_app},
                             {"saturation", saturation}};
  if (options.blackouts.any()) {
    out.details["schedule"]["hold_start"] = hold_start;
    out.details["schedule"]["blackout_chaser"] = blackout_c;
    out.details["schedule"]["blackout_target"] = blackout_t;
    out.details["blackouts"] = blackouts_json(plan, options.blackouts, request.satellites[chaser_index].id,
                                              request.satellites[target_index].id);
  }
  out.campaign_state = controller::lqr_state_to_json(rendezvous.state());
  return out;
}

}  // namespace dragfleet::service
