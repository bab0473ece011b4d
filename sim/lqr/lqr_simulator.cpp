#include "sim/lqr/lqr_simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <random>
#include <thread>

#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/elements/angle_wrap.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/frames/frames.hpp"
#include "astro/propagation/propagator.hpp"
#include "command_gen/lqr/lqr_units.hpp"
#include "sim/lqr/flare_filtered_space_weather.hpp"
#include "sim/lqr/pitch_attitude.hpp"
#include "sim/lqr/pitch_box_drag_force.hpp"
#include "controller/lqr_options_codec.hpp"
#include "controller/model_factory.hpp"
#include "sim/truth_model.hpp"

namespace dragfleet::sim {

namespace {

using astro::constants::kDegToRad;
using astro::constants::kRadToDeg;
using astro::constants::kSecondsPerDay;
namespace lqr = command_gen::lqr;

astro::MeanKeplerian initial_mean(const LqrInitialMeanElements& e, const astro::Epoch& epoch, double mu) {
  astro::MeanKeplerian m;
  m.epoch = epoch;
  m.a_m = 1e3 * e.a_km;
  m.e = e.e;
  m.i_rad = kDegToRad * e.inclination_deg;
  m.raan_rad = kDegToRad * e.raan_deg;
  m.argp_rad = kDegToRad * e.arg_perigee_deg;
  m.M_rad = kDegToRad * e.mean_anomaly_deg;
  m.mu_m3_s2 = mu;
  return m;
}

/// Out-of-plane amplitude of the relative motion from the mean elements: the angle between the two orbital planes,
/// to first order sqrt(di^2 + (sin i dOmega)^2), times the target's a [m].
double out_of_plane_amplitude_m(const astro::MeanKeplerian& c, const astro::MeanKeplerian& t) {
  const double di = c.i_rad - t.i_rad;
  const double dnode = std::sin(t.i_rad) * astro::wrap_pi(c.raan_rad - t.raan_rad);
  return t.a_m * std::sqrt(di * di + dnode * dnode);
}

/// Distance statistics over a window [start, end] of update times and the snapshot at its end.
struct SnapshotWindow {
  double start_s = 0.0;
  double end_s = 0.0;
  double distance_sum_km = 0.0;
  std::int64_t samples = 0;
  bool taken = false;
  LqrSnapshot snapshot;

  void add(const LqrStepRecord& r) {
    if (taken || r.t_s < start_s - 1e-6 || r.t_s > end_s + 1e-6) return;
    const double d_km = 1e-3 * r.distance_m;
    LqrSnapshot& s = snapshot;
    if (samples == 0) s.window_distance_min_km = s.window_distance_max_km = d_km;
    s.window_distance_min_km = std::min(s.window_distance_min_km, d_km);
    s.window_distance_max_km = std::max(s.window_distance_max_km, d_km);
    s.out_of_plane_amplitude_km = std::max(s.out_of_plane_amplitude_km, 1e-3 * std::abs(r.cross_track_m));
    distance_sum_km += d_km;
    ++samples;
  }

  /// The instant itself (the last sample of the window).
  void take(const LqrStepRecord& r, double a0_m, double a_initial_chaser_m, double a_initial_target_m) {
    LqrSnapshot& s = snapshot;
    s.day = r.t_s / kSecondsPerDay;
    s.distance_km = 1e-3 * r.distance_m;
    s.radial_km = 1e-3 * r.radial_m;
    s.along_track_km = 1e-3 * r.along_track_m;
    s.cross_track_km = 1e-3 * r.cross_track_m;
    s.delta_theta_deg = kRadToDeg * r.delta_theta_rad;
    s.delta_a_m = r.delta_a_m;
    s.along_track_offset_km = 1e-3 * r.delta_theta_rad * a0_m;
    s.w_norm = r.w_norm;
    if (samples == 0) {  // a run stopped before the window: the instant alone
      s.window_distance_min_km = s.window_distance_max_km = s.distance_km;
      s.out_of_plane_amplitude_km = std::abs(s.cross_track_km);
    }
    s.window_distance_mean_km = samples > 0 ? distance_sum_km / static_cast<double>(samples) : s.distance_km;
    s.out_of_plane_amplitude_mean_elements_km = 1e-3 * r.out_of_plane_amplitude_m;
    s.decay_chaser_km = 1e-3 * (a_initial_chaser_m - r.a_mean_chaser_m);
    s.decay_target_km = 1e-3 * (a_initial_target_m - r.a_mean_target_m);
    taken = true;
  }
};

/// One satellite over one controller interval with its pitch held (the zero-order hold of the command).
astro::PropagationResult propagate_held(const astro::Propagator& propagator,
                                        const std::shared_ptr<const astro::GravityModel>& gravity,
                                        const std::shared_ptr<const PitchBoxDragForce>& drag,
                                        const astro::CartesianState& state, double beta_rad,
                                        const astro::Epoch& until) {
  astro::ForceModel force(gravity);
  force.add(drag);
  force.set_attitude_law(std::make_shared<HeldPitchAttitude>(beta_rad));
  return propagator.propagate(force, state, until);
}

}  // namespace

controller::LqrCycleOptions lqr_run_options(const LqrScenario& sc) {
  return controller::decode_lqr_options(controller::encode_lqr_options(sc.controller.options), sc.name);
}

LqrSimulationResult run_lqr_simulation(const LqrScenario& sc, const astro::SpaceWeather& space_weather,
                                       const LqrProgressFn& progress, ExternalLqrController* external) {
  sc.validate();
  const auto wall_start = std::chrono::steady_clock::now();

  // --- The truth: gravity (Eq. 65), NRLMSISE-00 driven by the caller's space weather, the box drag (Eq. 64).
  const std::shared_ptr<const astro::GravityModel> gravity = controller::make_gravity(sc.truth.gravity);
  const std::shared_ptr<const astro::SpaceWeather> caller_weather(std::shared_ptr<const astro::SpaceWeather>{},
                                                                  &space_weather);  // non-owning: the caller keeps it
  const auto weather = std::make_shared<FlareFilteredSpaceWeather>(caller_weather, sc.truth.max_f107_ratio);
  const auto atmosphere = std::make_shared<astro::Nrlmsise00Atmosphere>(weather);
  const auto drag = std::make_shared<PitchBoxDragForce>(atmosphere, sc.satellites, sc.truth.drag);
  const double mu = gravity->mu();

  astro::PropagatorOptions popt;
  popt.method = sc.propagation.method;
  popt.rel_tolerance = sc.propagation.rel_tolerance;
  popt.abs_tolerance = sc.propagation.abs_tolerance_m;
  popt.initial_step_s = sc.propagation.initial_step_s;
  popt.max_step_s = sc.propagation.max_step_s;
  const astro::Propagator propagator(popt);

  // --- The controller: the LQR cycle with its own nominal model (Mazal Sec. IV), in process or external; and the
  //     analysis of Sec. III C-D with the configuration before the first cycle (its gain also gives the records'
  //     Lyapunov values).
  const controller::LqrCycleOptions options = lqr_run_options(sc);
  std::optional<controller::LqrRendezvous> rendezvous;
  if (external) {
    external->configure(options, sc.satellites.mass_kg, sc.controller.cycle_interval_s);
  } else {
    rendezvous.emplace(options, sc.satellites.mass_kg);
  }
  const lqr::LqrConfig config = lqr_controller_config(sc);
  const lqr::LqrController analysis(config);
  LqrSimulationResult result;
  result.epoch = sc.epoch;
  result.uncertainty = lqr::analyse_uncertainty(config, lqr_uncertainty_inputs(sc));
  const double a0_m = config.plant.a0_m;
  const double radius = result.uncertainty.convergence_radius_normalised;

  // --- Initial states: Table 1 mean elements -> osculating (Brouwer, first order) -> Cartesian (Mazal Sec. IV).
  astro::CartesianState chaser = astro::mean_to_cartesian(initial_mean(sc.chaser, sc.epoch, mu));
  astro::CartesianState target = astro::mean_to_cartesian(initial_mean(sc.target, sc.epoch, mu));

  const double span_s = sc.days * kSecondsPerDay;
  const double dt_s = options.step_s;
  const auto steps_per_cycle = std::max<std::int64_t>(1, std::llround(sc.controller.cycle_interval_s / dt_s));
  const auto n_updates = static_cast<std::int64_t>(std::ceil(span_s / dt_s - 1e-9));
  const auto record_every = static_cast<std::int64_t>(std::llround(sc.output.record_interval_s / dt_s));
  const double window_s = sc.output.final_window_days * kSecondsPerDay;
  // Checkpoints on the update grid (the first update at or after each requested day).
  std::vector<SnapshotWindow> checkpoints;
  for (double day : sc.output.checkpoint_days) {
    if (day * kSecondsPerDay > span_s + 1e-6) continue;  // beyond the span (e.g. a shortened run)
    SnapshotWindow w;
    w.end_s = std::min(span_s, std::ceil(day * kSecondsPerDay / dt_s - 1e-9) * dt_s);
    w.start_s = w.end_s - window_s;
    checkpoints.push_back(w);
  }
  SnapshotWindow final_window;
  final_window.end_s = span_s;
  final_window.start_s = span_s - window_s;
  const bool od_noise = sc.od.position_sigma_m > 0.0 || sc.od.velocity_sigma_m_s > 0.0;
  std::mt19937_64 rng(sc.seed);

  LqrSimulationSummary& sum = result.summary;
  sum.scenario = sc.name;
  sum.controller = external ? external->name() : "in process";
  sum.cycle_interval_s = sc.controller.cycle_interval_s;
  sum.seed = sc.seed;
  sum.reference = sc.reference;
  sum.linearisation_bound_km = sc.acceptance.linearisation_bound_km;
  sum.eta_bar_normalised = result.uncertainty.eta_bar_normalised;
  sum.pb_over_lambda_min = result.uncertainty.lyapunov.pb_norm_over_lambda_min;
  sum.convergence_radius_normalised = radius;
  sum.delta_a_min_region_iv_km = 1e-3 * result.uncertainty.delta_a_min_region_iv_m;
  sum.delta_a_max_region_ii_km = 1e-3 * result.uncertainty.delta_a_max_region_ii_m;
  sum.desaturation_guaranteed = result.uncertainty.desaturation_guaranteed;
  sum.space_weather_substituted_days = weather->substituted_days(sc.epoch, sc.epoch + sc.days * kSecondsPerDay);

  double min_delta_a_m = 0.0, max_delta_a_m = 0.0;
  std::optional<double> last_outside_s;  // last update time with ||w|| above the radius
  std::optional<double> first_inside_s;
  int last_progress_day = 0;
  LqrStepRecord last;
  controller::LqrCyclePlan plan;  // the schedule being flown
  std::int64_t plan_step = 0;     // the hold step at which it was planned
  std::size_t hold_index = 0;     // the sample of the hold being flown in plan.schedule

  for (std::int64_t k = 0; k <= n_updates; ++k) {
    const double t_s = std::min(static_cast<double>(k) * dt_s, span_s);
    const astro::Epoch now = sc.epoch + t_s;

    // The truth's mean elements, for the record.
    astro::MeanKeplerian mean_c, mean_t;
    try {
      mean_c = astro::cartesian_to_mean_keplerian(chaser);
      mean_t = astro::cartesian_to_mean_keplerian(target);
    } catch (const dragfleet::NumericalError& e) {
      sum.status = "stopped";
      sum.message = std::string("mean elements failed at t = ") + std::to_string(t_s / kSecondsPerDay) +
                    " days: " + e.what();
      break;
    }
    // A cycle (not at the end: nothing is flown after it): OD (truth plus noise, if any) at the cycle epoch.
    if (k % steps_per_cycle == 0 && k < n_updates) {
      astro::CartesianState od_c = chaser, od_t = target;
      if (od_noise) {
        od_c = noisy_od(chaser, sc.od.position_sigma_m, sc.od.velocity_sigma_m_s, rng);
        od_t = noisy_od(target, sc.od.position_sigma_m, sc.od.velocity_sigma_m_s, rng);
      }
      plan = external ? external->run_cycle(now, od_c, od_t) : rendezvous->run_cycle(now, od_c, od_t);
      plan_step = k;
      if (plan.status != controller::LqrCycleStatus::kPlanned) {
        sum.status = "stopped";
        sum.message = "cycle at day " + std::to_string(t_s / kSecondsPerDay) + " planned nothing (" +
                      controller::to_string(plan.status) + "): " + plan.message;
        break;
      }
      ++sum.cycles;
      sum.blackout_intervals += static_cast<std::int64_t>(plan.chaser_blackouts.size() + plan.target_blackouts.size());
    }
    // The command held over this step: the schedule's hold j steps after its cycle (its sample with hold_start;
    // the samples after it without are the blackout boundaries inside the hold).
    const auto j = static_cast<std::size_t>(k - plan_step);
    const auto& samples = plan.schedule.samples;
    if (j == 0) hold_index = 0;
    while (sum.cycles > 0 && hold_index < samples.size() &&
           (!samples[hold_index].hold_start || samples[hold_index].t_s < static_cast<double>(j) * dt_s - 1e-6)) {
      ++hold_index;
    }
    if (sum.cycles == 0 || hold_index >= samples.size() ||
        std::abs(samples[hold_index].t_s - static_cast<double>(j) * dt_s) > 1e-6) {
      sum.status = "stopped";
      sum.message = "the schedule of the cycle at day " + std::to_string(plan_step * dt_s / kSecondsPerDay) +
                    " has no command " + std::to_string(j) + " holds of " + std::to_string(dt_s) + " s after it";
      break;
    }
    const lqr::PitchScheduleSample& cmd = samples[hold_index];
    const lqr::MeanRelativeState w = controller::lqr_relative_state(mean_c, mean_t, options.relative_angle);  // truth

    // What happened (truth), at this step.
    LqrStepRecord rec;
    rec.t_s = t_s;
    rec.delta_theta_rad = w.delta_theta_rad;
    rec.delta_a_m = w.delta_a_m;
    rec.w_norm = lqr::normalised_norm(w);
    rec.lyapunov = analysis.gain().lyapunov_value(w);
    rec.beta_chaser_rad = cmd.beta_chaser_rad;
    rec.beta_target_rad = cmd.beta_target_rad;
    rec.nu_desired_per_m = cmd.nu_desired_per_m;
    rec.nu_applied_per_m = cmd.nu_applied_per_m;
    rec.saturation = cmd.saturation;
    const astro::Vec3 dr = chaser.r_eci_m - target.r_eci_m;
    const astro::Vec3 dr_lvlh = astro::dcm_lvlh_eci(target.r_eci_m, target.v_eci_m_s) * dr;
    rec.distance_m = dr.norm();
    rec.radial_m = dr_lvlh.x();
    rec.along_track_m = dr_lvlh.y();
    rec.cross_track_m = dr_lvlh.z();
    rec.a_mean_chaser_m = mean_c.a_m;
    rec.a_mean_target_m = mean_t.a_m;
    rec.out_of_plane_amplitude_m = out_of_plane_amplitude_m(mean_c, mean_t);
    {
      const HeldPitchAttitude law_c(cmd.beta_chaser_rad), law_t(cmd.beta_target_rad);
      const PitchBoxDragSample sc_c = drag->evaluate(now, chaser.r_eci_m, chaser.v_eci_m_s,
                                                     law_c.attitude(now, chaser.r_eci_m, chaser.v_eci_m_s));
      const PitchBoxDragSample sc_t = drag->evaluate(now, target.r_eci_m, target.v_eci_m_s,
                                                     law_t.attitude(now, target.r_eci_m, target.v_eci_m_s));
      rec.rho_chaser_kg_m3 = sc_c.density_kg_m3;
      rec.rho_target_kg_m3 = sc_t.density_kg_m3;
      rec.u_chaser_m2_kg = sc_c.ballistic_coefficient_m2_kg;
      rec.u_target_m2_kg = sc_t.ballistic_coefficient_m2_kg;
      rec.nu_true_per_m = -sc_c.density_kg_m3 * sc_c.ballistic_coefficient_m2_kg +
                          sc_t.density_kg_m3 * sc_t.ballistic_coefficient_m2_kg;  // Eq. 16-17 with the truth
    }

    // Running statistics.
    if (k == 0) {
      sum.a_mean_initial_chaser_km = 1e-3 * mean_c.a_m;
      sum.a_mean_initial_target_km = 1e-3 * mean_t.a_m;
    }
    min_delta_a_m = std::min(min_delta_a_m, w.delta_a_m);
    max_delta_a_m = std::max(max_delta_a_m, w.delta_a_m);
    sum.max_relative_a_offset = std::max({sum.max_relative_a_offset, std::abs(mean_c.a_m - a0_m) / a0_m,
                                          std::abs(mean_t.a_m - a0_m) / a0_m});
    sum.max_out_of_plane_km = std::max(sum.max_out_of_plane_km, 1e-3 * std::abs(rec.cross_track_m));
    sum.max_abs_eta_normalised =
        std::max(sum.max_abs_eta_normalised, std::abs(lqr::units::nu_to_normalised(rec.nu_true_per_m - rec.nu_applied_per_m)));
    if (rec.w_norm <= radius) {
      if (!first_inside_s) first_inside_s = t_s;
    } else {
      last_outside_s = t_s;
    }
    for (SnapshotWindow& c : checkpoints) {
      c.add(rec);
      if (!c.taken && t_s >= c.end_s - 1e-6) c.take(rec, a0_m, 1e3 * sum.a_mean_initial_chaser_km, 1e3 * sum.a_mean_initial_target_km);
    }
    final_window.add(rec);
    if (k % record_every == 0 || k == n_updates) result.records.push_back(rec);
    last = rec;
    sum.days_simulated = t_s / kSecondsPerDay;
    if (k == n_updates) break;

    // Fly the command: both satellites over [t_k, t_k+1] with their pitch held (one propagate() call each).
    ++sum.controller_updates;
    const double t_next_s = std::min(static_cast<double>(k + 1) * dt_s, span_s);
    const astro::Epoch next = sc.epoch + t_next_s;
    if (cmd.saturation != lqr::Saturation::kNone) {
      sum.days_saturated += (t_next_s - t_s) / kSecondsPerDay;
      sum.last_saturated_day = t_s / kSecondsPerDay;
    }
    // The pieces of the hold as the schedule says they are flown: from each of its samples to the next (a blackout
    // boundary inside the hold changes one satellite's pitch); one piece without blackouts.
    const astro::Epoch plan_epoch = sc.epoch + static_cast<double>(plan_step) * dt_s;
    bool stopped = false;
    for (std::size_t p = hold_index; !stopped; ++p) {
      const bool last_piece = p + 1 >= samples.size() || samples[p + 1].hold_start;
      const astro::Epoch until = last_piece ? next : std::min(next, plan_epoch + samples[p + 1].t_s);
      const double beta_c = samples[p].beta_chaser_rad, beta_t = samples[p].beta_target_rad;
      const double piece_s = until - (p == hold_index ? now : plan_epoch + samples[p].t_s);
      if (samples[p].chaser_blackout) sum.blackout_hours_chaser += piece_s / 3600.0;
      if (samples[p].target_blackout) sum.blackout_hours_target += piece_s / 3600.0;
      astro::PropagationResult res_c, res_t;
      if (sc.propagation.parallel) {
        std::exception_ptr error_t;
        std::thread worker([&] {
          try {
            res_t = propagate_held(propagator, gravity, drag, target, beta_t, until);
          } catch (...) {
            error_t = std::current_exception();
          }
        });
        std::exception_ptr error_c;
        try {
          res_c = propagate_held(propagator, gravity, drag, chaser, beta_c, until);
        } catch (...) {
          error_c = std::current_exception();
        }
        worker.join();
        if (error_c) std::rethrow_exception(error_c);
        if (error_t) std::rethrow_exception(error_t);
      } else {
        res_c = propagate_held(propagator, gravity, drag, chaser, beta_c, until);
        res_t = propagate_held(propagator, gravity, drag, target, beta_t, until);
      }
      sum.steps_accepted += res_c.steps_accepted + res_t.steps_accepted;
      sum.force_evaluations += res_c.rhs_evaluations + res_t.rhs_evaluations;
      if (!res_c.ok() || !res_t.ok()) {
        sum.status = "stopped";
        sum.message = !res_c.ok() ? "chaser: " + res_c.message : "target: " + res_t.message;
        stopped = true;
        break;
      }
      chaser = res_c.final_state;
      target = res_t.final_state;
      if (last_piece || !(until < next)) break;
    }
    if (stopped) break;

    const int day = static_cast<int>(std::floor(t_next_s / kSecondsPerDay + 1e-9));
    if (progress && day > last_progress_day) {
      last_progress_day = day;
      progress(t_next_s / kSecondsPerDay, sc.days);
    }
  }
  if (progress && sum.status == "completed" && last_progress_day < static_cast<int>(std::floor(sc.days + 1e-9))) {
    progress(sc.days, sc.days);
  }

  // --- Summary at the end.
  final_window.take(last, a0_m, 1e3 * sum.a_mean_initial_chaser_km, 1e3 * sum.a_mean_initial_target_km);
  sum.final = final_window.snapshot;
  for (const SnapshotWindow& c : checkpoints) {
    if (c.taken) sum.checkpoints.push_back(c.snapshot);
  }
  sum.max_abs_delta_a_km = 1e-3 * std::max(-min_delta_a_m, max_delta_a_m);
  sum.within_linearisation_bound = sum.max_abs_delta_a_km <= sc.acceptance.linearisation_bound_km;
  sum.within_saturation_analysis = min_delta_a_m > result.uncertainty.delta_a_min_region_iv_m &&
                                   max_delta_a_m < result.uncertainty.delta_a_max_region_ii_m;
  if (first_inside_s) sum.days_to_convergence_radius = *first_inside_s / kSecondsPerDay;
  if (last.w_norm <= radius) {
    // Settled from the first update after the last one outside the radius (or from the start).
    double settled_s = 0.0;
    if (last_outside_s) settled_s = std::min(*last_outside_s + dt_s, last.t_s);
    sum.days_settled = settled_s / kSecondsPerDay;
  }
  sum.converged = sum.status == "completed" && sum.days_settled.has_value() &&
                  std::abs(last.delta_theta_rad) * a0_m <= 1e3 * sc.acceptance.max_final_along_track_km;
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace dragfleet::sim
