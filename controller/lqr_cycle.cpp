#include "controller/lqr_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/elements/angle_wrap.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/propagation/force_model.hpp"
#include "astro/propagation/propagator.hpp"
#include "controller/model_factory.hpp"
#include "controller/numerical_trajectory_source.hpp"

namespace dragfleet::controller {

namespace lqr = command_gen::lqr;

namespace {

std::string number(double x) {
  std::ostringstream os;
  os.precision(10);
  os << x;
  return os.str();
}

void require_positive_finite(double x, const char* name) {
  if (!(std::isfinite(x) && x > 0.0)) throw InvalidArgument(std::string("lqr option ") + name + " = " + number(x) + " must be > 0");
}

/// The cycle's orbit model outside the mean dynamics: J2 alone (no drag: the controller's drag model is the nominal
/// one of the mean dynamics; the OD gap is at most max_od_age_s and the blackout prediction one horizon).
const std::shared_ptr<const astro::GravityModel>& cycle_gravity() {
  static const std::shared_ptr<const astro::GravityModel> j2 = make_gravity("j2");
  return j2;
}

/// The OD state at the cycle epoch: as it is when it was taken then, else propagated with cycle_gravity().
astro::PropagationResult to_cycle_epoch(const astro::CartesianState& od, const astro::Epoch& epoch) {
  if (od.epoch == epoch) {
    astro::PropagationResult r;
    r.status = astro::PropagationStatus::kOk;
    r.final_state = od;
    return r;
  }
  const astro::ForceModel force(cycle_gravity());
  const astro::Propagator propagator;
  return propagator.propagate(force, od, epoch);
}

/// int_0^T u(beta(t)) dt over the held angles of an arc [m^2 s/kg]: angle j is held over [j step, (j+1) step]
/// (the last hold ends at the horizon), or with sample times `t_s` over [t_s[j], t_s[j+1]]. Empty when T lies
/// beyond the arc's schedule.
std::optional<double> held_ballistic_integral(const lqr::DragGeometry& nominal, const std::vector<double>& beta_rad,
                                              const std::vector<double>& t_s, double step_s, double horizon_s,
                                              double t_end_s) {
  if (!(t_end_s > 0.0) || t_end_s > horizon_s * (1.0 + 1e-12) || beta_rad.size() < 2) return std::nullopt;
  if (!t_s.empty() && t_s.size() != beta_rad.size()) return std::nullopt;
  double sum = 0.0;
  for (std::size_t j = 0; j + 1 < beta_rad.size(); ++j) {
    const double t0 = t_s.empty() ? static_cast<double>(j) * step_s : t_s[j];
    if (t0 >= t_end_s) break;
    const double t1 = std::min({t_s.empty() ? t0 + step_s : t_s[j + 1], horizon_s, t_end_s});
    sum += nominal.ballistic_coefficient(beta_rad[j]) * (t1 - t0);
  }
  return sum;
}

/// Each satellite's blackouts intersecting [epoch, epoch + horizon) (lqr_cycle.hpp): the rules on its trajectory
/// from `state` (at `epoch`), its contacts, the operator's windows; the open-ended ones end at the horizon. A
/// prediction that fails is said in `error` (satellite_blackouts then gives "prediction_failed").
void predict_blackouts(const LqrCycleOptions& o, const astro::Epoch& epoch, const astro::CartesianState (&state)[2],
                       const std::string (&id)[2], std::vector<Blackout> (&out)[2], std::string& error) {
  const BlackoutOptions& b = o.blackouts;
  std::vector<SampledTrajectory> tracks;
  if (b.needs_trajectories()) {
    const double span_s = std::min(b.span_s, o.horizon_s);
    std::vector<astro::Epoch> epochs;  // as controller/plan_screening.cpp samples a plan's trajectories
    const auto n = static_cast<std::size_t>(std::ceil(span_s / b.sample_step_s - 1e-9));
    for (std::size_t k = 0; k <= n; ++k) epochs.push_back(epoch + std::min(span_s, static_cast<double>(k) * b.sample_step_s));
    NumericalTrajectorySource source(fit_propagator_options());
    const auto force = std::make_shared<astro::ForceModel>(cycle_gravity());
    std::vector<estimator::TrajectorySource::Request> requests;
    for (int k = 0; k < 2; ++k) {
      source.set_force_model(id[k], force);
      requests.push_back({id[k], state[k]});
    }
    try {
      const auto states = source.propagate_many(requests, epochs);
      for (int k = 0; k < 2; ++k) tracks.push_back({id[k], states[static_cast<std::size_t>(k)]});
    } catch (const Error& e) {
      error = e.what();
      tracks.clear();
    }
  }
  const auto earth = astro::EarthOrientation::standard();
  const astro::Epoch end = epoch + o.horizon_s;
  for (int k = 0; k < 2; ++k) {
    const SampledTrajectory* trajectory = tracks.empty() ? nullptr : &tracks[static_cast<std::size_t>(k)];
    std::vector<Contact> contacts;
    if (trajectory && b.near_contact_s > 0.0) contacts = predict_contacts(*trajectory, o.stations, *earth);
    std::vector<Blackout> list = satellite_blackouts(id[k], epoch, trajectory, contacts, b, *earth);
    std::erase_if(list, [&](const Blackout& x) { return !(x.start < end) || !(epoch < x.end) || !(x.start < x.end); });
    for (auto& x : list) {
      if (x.reason == "unpredicted" || x.reason == "prediction_failed") x.end = std::min(x.end, end);
    }
    out[k] = std::move(list);
  }
}

std::vector<lqr::PitchBlackout> pitch_blackouts(const std::vector<Blackout>& list, const astro::Epoch& epoch) {
  std::vector<lqr::PitchBlackout> out;
  for (const auto& x : list) out.push_back({x.start - epoch, x.end - epoch});
  return out;
}

}  // namespace

const char* to_string(LqrRelativeAngle angle) {
  switch (angle) {
    case LqrRelativeAngle::kArgumentOfLatitude: return "argument_of_latitude";
    case LqrRelativeAngle::kRelativeMeanLongitude: return "relative_mean_longitude";
  }
  return "argument_of_latitude";
}

const char* to_string(LqrCycleStatus status) {
  switch (status) {
    case LqrCycleStatus::kPlanned: return "planned";
    case LqrCycleStatus::kRefusedStale: return "refused_stale";
    case LqrCycleStatus::kFailed: return "failed";
  }
  return "failed";
}

lqr::MeanRelativeState lqr_relative_state(const astro::MeanKeplerian& chaser, const astro::MeanKeplerian& target,
                                          LqrRelativeAngle angle) {
  lqr::MeanRelativeState w = lqr::mean_relative_state(chaser, target);  // Eq. 11-12
  if (angle == LqrRelativeAngle::kRelativeMeanLongitude) {
    // D'Amico (2010) Eq. 2.2: delta lambda = Delta u + cos(i) Delta Omega.
    w.delta_theta_rad = astro::wrap_pi(w.delta_theta_rad +
                                       std::cos(target.i_rad) * astro::wrap_pi(chaser.raan_rad - target.raan_rad));
  }
  return w;
}

void LqrCycleOptions::validate() const {
  require_positive_finite(s1_m2, "s1_m2");
  if (!(std::isfinite(s2_m2) && s2_m2 >= 0.0)) throw InvalidArgument("lqr option s2_m2 = " + number(s2_m2) + " must be >= 0");
  if (s2_m2 > s1_m2) {
    throw InvalidArgument("lqr option s2_m2 = " + number(s2_m2) + " m^2 exceeds s1_m2 = " + number(s1_m2) +
                          " m^2: the allocation of Mazal Eq. 63 holds the minimum cross-section at beta = 90 deg, "
                          "which needs S2 <= S1 (relabel the faces)");
  }
  require_positive_finite(cd_nominal, "cd");
  require_positive_finite(weights.q1_tilde, "q1");
  require_positive_finite(weights.q2_tilde, "q2");
  if (densities) {
    require_positive_finite(densities->rho_chaser_kg_m3, "rho_chaser_kg_m3");
    require_positive_finite(densities->rho_target_kg_m3, "rho_target_kg_m3");
  }
  if (a0_m && !(std::isfinite(*a0_m) && *a0_m > astro::constants::kEarthRadius)) {
    throw InvalidArgument("lqr option a0 = " + number(*a0_m) + " m must lie above the Earth's radius");
  }
  if (inclination_rad && !(std::isfinite(*inclination_rad) && *inclination_rad >= 0.0 &&
                           *inclination_rad <= astro::constants::kPi)) {
    throw InvalidArgument("lqr option inclination = " + number(*inclination_rad) + " rad must lie in [0, pi]");
  }
  require_positive_finite(step_s, "step_s");
  require_positive_finite(horizon_s, "horizon");
  if (!(std::isfinite(settle_radius_normalised) && settle_radius_normalised >= 0.0)) {
    throw InvalidArgument("lqr option settle_radius = " + number(settle_radius_normalised) + " must be >= 0");
  }
  require_positive_finite(max_od_age_s, "max_od_age");
  if (!(std::isfinite(density_estimate_gain) && density_estimate_gain > 0.0 && density_estimate_gain <= 1.0)) {
    throw InvalidArgument("lqr option density_estimate_gain = " + number(density_estimate_gain) + " must be in (0, 1]");
  }
  blackouts.validate();
  for (const auto& s : stations) s.validate();
}

bool LqrCycleState::operator==(const LqrCycleState& o) const {
  const auto same_densities = [](const std::optional<lqr::NominalDensities>& a,
                                 const std::optional<lqr::NominalDensities>& b) {
    if (a.has_value() != b.has_value()) return false;
    return !a || (a->rho_chaser_kg_m3 == b->rho_chaser_kg_m3 && a->rho_target_kg_m3 == b->rho_target_kg_m3);
  };
  return a0_m == o.a0_m && inclination_rad == o.inclination_rad && reference_epoch == o.reference_epoch &&
         last_cycle_epoch == o.last_cycle_epoch && cycles_planned == o.cycles_planned && arc == o.arc &&
         same_densities(density_estimate, o.density_estimate);
}

lqr::LqrConfig lqr_config(const LqrCycleOptions& options, double mass_kg, double a0_m, double inclination_rad,
                          const lqr::NominalDensities& densities) {
  lqr::LqrConfig c;
  c.plant.a0_m = a0_m;
  c.plant.inclination_rad = inclination_rad;
  c.geometry.s1_m2 = options.s1_m2;
  c.geometry.s2_m2 = options.s2_m2;
  c.geometry.mass_kg = mass_kg;
  c.cd_nominal = options.cd_nominal;
  c.densities = densities;
  c.weights = options.weights;
  return c;
}

double orbit_average_density(const astro::Atmosphere& atmosphere, const astro::MeanKeplerian& mean) {
  double sum = 0.0;
  constexpr int kN = 36;
  for (int k = 0; k < kN; ++k) {
    astro::MeanKeplerian m = mean;
    m.M_rad = mean.M_rad + astro::constants::kTwoPi * k / kN;
    sum += atmosphere.density(mean.epoch, astro::mean_to_cartesian(m).r_eci_m);
  }
  return sum / kN;
}

LqrRendezvous::LqrRendezvous(LqrCycleOptions options, double mass_kg, std::shared_ptr<const astro::Atmosphere> atmosphere,
                             LqrCycleState state)
    : options_(std::move(options)), mass_kg_(mass_kg), atmosphere_(std::move(atmosphere)), state_(std::move(state)) {
  options_.validate();
  require_positive_finite(mass_kg_, "mass_kg");
  if (!options_.densities && !atmosphere_) {
    throw InvalidArgument("lqr: the options give no nominal densities (rho_chaser_kg_m3, rho_target_kg_m3) and no "
                          "atmosphere model was supplied to average them");
  }
  if (options_.blackouts.near_contact_s > 0.0 && options_.stations.empty()) {
    throw InvalidArgument("lqr: no_high_drag_near_contact_min needs the deployment's ground stations, none given");
  }
}

LqrCyclePlan LqrRendezvous::run_cycle(const astro::Epoch& epoch, const astro::CartesianState& chaser_od,
                                      const astro::CartesianState& target_od, const LqrPairIds& ids) {
  if (ids.chaser.empty() || ids.target.empty() || ids.chaser == ids.target) {
    throw InvalidArgument("lqr: the chaser and target need two distinct ids, got '" + ids.chaser + "' and '" +
                          ids.target + "'");
  }
  if (state_.last_cycle_epoch && epoch < *state_.last_cycle_epoch) {
    throw InvalidArgument("lqr: cycle epoch " + epoch.to_iso8601_utc(3) + " is before the last planned cycle (" +
                          state_.last_cycle_epoch->to_iso8601_utc(3) + ")");
  }
  LqrCyclePlan plan;
  plan.epoch = epoch;

  // 1. Both OD states at the cycle epoch, then Brouwer mean elements (Mazal Sec. IV).
  astro::MeanKeplerian mean[2];
  astro::CartesianState at_epoch[2];
  const astro::CartesianState* od[2] = {&chaser_od, &target_od};
  const char* role[2] = {"chaser", "target"};
  for (int k = 0; k < 2; ++k) {
    const double age_s = epoch - od[k]->epoch;
    if (age_s < 0.0) {
      throw InvalidArgument(std::string("lqr: the ") + role[k] + "'s OD (" + od[k]->epoch.to_iso8601_utc(3) +
                            ") is after the cycle epoch " + epoch.to_iso8601_utc(3));
    }
    if (age_s > options_.max_od_age_s) {
      plan.status = LqrCycleStatus::kRefusedStale;
      plan.message = std::string("OD of the ") + role[k] + " is " + number(age_s / 3600.0) + " h old (limit " +
                     number(options_.max_od_age_s / 3600.0) + " h): no new commands";
      return plan;
    }
    const astro::PropagationResult r = to_cycle_epoch(*od[k], epoch);
    if (!r.ok()) {
      plan.status = LqrCycleStatus::kFailed;
      plan.message = std::string("propagating the ") + role[k] + "'s OD to the cycle epoch: " + r.message;
      return plan;
    }
    at_epoch[k] = r.final_state;
    try {
      mean[k] = astro::cartesian_to_mean_keplerian(r.final_state);
    } catch (const NumericalError& e) {
      plan.status = LqrCycleStatus::kFailed;
      plan.message = std::string("mean elements of the ") + role[k] + " failed: " + e.what();
      return plan;
    }
  }
  plan.chaser_mean = mean[0];
  plan.target_mean = mean[1];
  plan.w = lqr_relative_state(plan.chaser_mean, plan.target_mean, options_.relative_angle);  // Eq. 11-12

  // 2. The controller: the linearisation reference of the manoeuvre (Mazal: a0 = a_bar_T(t0), i = i_bar_T(t0)),
  //    the nominal densities, the closed-form gain (Eq. 22-25).
  const double a0_m = options_.a0_m.value_or(state_.a0_m.value_or(plan.target_mean.a_m));
  const double inclination_rad = options_.inclination_rad.value_or(state_.inclination_rad.value_or(plan.target_mean.i_rad));
  lqr::NominalDensities densities;
  std::optional<lqr::NominalDensities> estimate = state_.density_estimate;
  if (options_.estimate_density && state_.arc && state_.arc->epoch < epoch) {
    // Mazal Eq. 16 inverted per satellite: rho = -(a_bar(t) - a_bar(t_arc)) / (2 sqrt(mu a0) int u(beta) dt).
    const LqrCycleState::DecayArc& arc = *state_.arc;
    const lqr::DragGeometry nominal = lqr::make_drag_geometry(
        lqr::SatelliteGeometry{options_.s1_m2, options_.s2_m2, mass_kg_}, options_.cd_nominal);
    const double t_s = epoch - arc.epoch;
    const auto u_c = held_ballistic_integral(nominal, arc.beta_chaser_rad, arc.t_s, arc.step_s, arc.horizon_s, t_s);
    const auto u_t = held_ballistic_integral(nominal, arc.beta_target_rad, arc.t_s, arc.step_s, arc.horizon_s, t_s);
    if (u_c && u_t) {
      const double k = 2.0 * std::sqrt(lqr::LqrPlantParameters{}.mu_m3_s2 * a0_m);
      const double rho_c = -(plan.chaser_mean.a_m - arc.a_mean_chaser_m) / (k * *u_c);
      const double rho_t = -(plan.target_mean.a_m - arc.a_mean_target_m) / (k * *u_t);
      if (std::isfinite(rho_c) && std::isfinite(rho_t) && rho_c > 0.0 && rho_t > 0.0) {
        plan.arc_densities = lqr::NominalDensities{rho_c, rho_t};
        const double g = options_.density_estimate_gain;
        estimate = estimate ? lqr::NominalDensities{(1.0 - g) * estimate->rho_chaser_kg_m3 + g * rho_c,
                                                    (1.0 - g) * estimate->rho_target_kg_m3 + g * rho_t}
                            : *plan.arc_densities;
      }
    }
  }
  if (options_.estimate_density && estimate) {
    densities = *estimate;
    plan.density_source = "decay estimate";
  } else if (options_.densities) {
    densities = *options_.densities;
    plan.density_source = "options";
  } else {
    densities.rho_chaser_kg_m3 = orbit_average_density(*atmosphere_, plan.chaser_mean);
    densities.rho_target_kg_m3 = orbit_average_density(*atmosphere_, plan.target_mean);
    plan.density_source = "NRLMSISE-00 orbit average";
  }
  plan.config = lqr_config(options_, mass_kg_, a0_m, inclination_rad, densities);
  const lqr::LqrController controller(plan.config);  // validates (gains, authority in both directions)
  plan.k1_per_m_rad = controller.gain().k1_per_m_rad();
  plan.k2_per_m2 = controller.gain().k2_per_m2();

  // 3. The held pitch schedule over the horizon on the controller's own mean model (Eq. 18, exact over each hold).
  //    Blackouts: the pitch fixed at the minimum-drag attitude inside each, in the prediction as in the commands.
  lqr::PitchScheduleOptions so;
  so.step_s = options_.step_s;
  so.horizon_s = options_.horizon_s;
  std::string blackout_error;
  if (options_.blackouts.any()) {
    const std::string id[2] = {ids.chaser, ids.target};
    std::vector<Blackout> list[2];
    predict_blackouts(options_, epoch, at_epoch, id, list, blackout_error);
    plan.chaser_blackouts = std::move(list[0]);
    plan.target_blackouts = std::move(list[1]);
    so.chaser_blackouts = pitch_blackouts(plan.chaser_blackouts, epoch);
    so.target_blackouts = pitch_blackouts(plan.target_blackouts, epoch);
  }
  plan.schedule = lqr::plan_pitch_schedule(controller, plan.w, so);
  plan.settling_time_s = lqr::settling_time_s(plan.schedule, options_.settle_radius_normalised);
  std::size_t holds = 0;
  double fixed_s[2] = {0.0, 0.0};
  for (std::size_t j = 0; j < plan.schedule.samples.size(); ++j) {
    const auto& s = plan.schedule.samples[j];
    if (s.hold_start) ++holds;
    if (s.hold_start && s.saturation != lqr::Saturation::kNone) ++plan.saturated_steps;
    if (j + 1 < plan.schedule.samples.size()) {
      const double dt = plan.schedule.samples[j + 1].t_s - s.t_s;
      if (s.chaser_blackout) fixed_s[0] += dt;
      if (s.target_blackout) fixed_s[1] += dt;
    }
  }
  plan.status = LqrCycleStatus::kPlanned;
  plan.message = "pitch schedule over " + number(options_.horizon_s / 3600.0) + " h, " +
                 std::to_string(plan.saturated_steps) + " of " + std::to_string(holds) + " steps saturated";
  if (options_.blackouts.any()) {
    plan.message += "; blackouts: " + std::to_string(plan.chaser_blackouts.size()) + " chaser, " +
                    std::to_string(plan.target_blackouts.size()) + " target intervals (pitch fixed at 90 deg for " +
                    number(fixed_s[0] / 3600.0) + " h and " + number(fixed_s[1] / 3600.0) + " h)";
    if (!blackout_error.empty()) {
      plan.message += "; blackouts: trajectory prediction failed (" + blackout_error + "), pitch fixed under the rules";
    }
  }

  // The state the next cycle continues from.
  if (!state_.a0_m) {
    state_.a0_m = a0_m;
    state_.inclination_rad = inclination_rad;
    state_.reference_epoch = epoch;
  }
  state_.last_cycle_epoch = epoch;
  ++state_.cycles_planned;
  if (options_.estimate_density) {
    LqrCycleState::DecayArc arc;
    arc.epoch = epoch;
    arc.a_mean_chaser_m = plan.chaser_mean.a_m;
    arc.a_mean_target_m = plan.target_mean.a_m;
    arc.step_s = options_.step_s;
    arc.horizon_s = options_.horizon_s;
    const bool split = std::any_of(plan.schedule.samples.begin(), plan.schedule.samples.end(),
                                   [](const lqr::PitchScheduleSample& s) { return !s.hold_start; });
    for (const auto& s : plan.schedule.samples) {
      arc.beta_chaser_rad.push_back(s.beta_chaser_rad);
      arc.beta_target_rad.push_back(s.beta_target_rad);
      if (split) arc.t_s.push_back(s.t_s);
    }
    state_.arc = std::move(arc);
    state_.density_estimate = estimate;
  }
  return plan;
}

}  // namespace dragfleet::controller
