#include "sim/fleet_simulator.hpp"

#include <algorithm>
#include <chrono>
#include <atomic>
#include <cmath>
#include <ctime>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "allocator/slot_vector.hpp"
#include "astro/atmosphere/exponential_atmosphere.hpp"
#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/parallel_for.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/forces/ballistic_drag_force.hpp"
#include "astro/frames/frames.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "estimator/linear_fit.hpp"
#include "estimator/relative_angle.hpp"
#include "sim/fleet_ballistic_estimator.hpp"
#include "sim/numerical_trajectory_source.hpp"
#include "sim/setup/model_setup.hpp"

namespace dragfleet::sim {

using astro::constants::kDegToRad;
using astro::constants::kRadToDeg;
using astro::constants::kSecondsPerDay;

namespace {

constexpr double kFitSampleStepS = 300.0;    // theta_osc samples of the controller's one-day fits
constexpr double kTruthSampleStepS = 900.0;  // truth samples for the records (mean theta, altitude per cycle)

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string satellite_id(int k, int n) {
  const int width = n >= 100 ? 3 : 2;
  std::string num = std::to_string(k + 1);
  while (static_cast<int>(num.size()) < width) num = "0" + num;
  return "sat-" + num;
}

struct TruthSatellite {
  std::string id;
  astro::CartesianState state;
  astro::ModeBallisticCoefficients bc;
  DutyCycle duty;
  std::shared_ptr<HighDragSchedule> schedule = std::make_shared<HighDragSchedule>();
  double commission_day = 0.0;
  double initial_altitude_km = 0.0;  // Brouwer mean a - R_E at deployment
};

}  // namespace

std::vector<double> scenario_slots(const Scenario& s) {
  const auto n = static_cast<std::size_t>(s.satellites);
  switch (s.slots.kind) {
    case SlotPlanKind::kEqual: return allocator::equally_spaced_slots(n);
    case SlotPlanKind::kEqualWithPair: return allocator::flock_2p_slots(n, s.slots.pair_spacing_deg * kDegToRad);
    case SlotPlanKind::kFixedSpacing: return allocator::fixed_spacing_slots(n, s.slots.spacing_deg * kDegToRad);
    case SlotPlanKind::kCustom: {
      std::vector<double> rad;
      for (double d : s.slots.angles_deg) rad.push_back(d * kDegToRad);
      return allocator::custom_slots(rad);
    }
  }
  throw InvalidArgument("unknown slot plan");
}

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

std::vector<estimator::SatelliteOd> deployment_states(const Scenario& s, std::mt19937_64& rng) {
  astro::MeanKeplerian m;
  m.epoch = s.epoch;
  m.a_m = astro::constants::kEarthRadius + s.altitude_km * 1e3;
  m.e = s.eccentricity;
  m.i_rad = s.inclination_deg * kDegToRad;
  m.raan_rad = s.raan_deg * kDegToRad;
  m.argp_rad = 0.0;
  m.M_rad = s.arg_latitude_deg * kDegToRad;
  const astro::CartesianState c = astro::mean_to_cartesian(m);
  const astro::Vec3 v_hat = c.v_eci_m_s.normalized();
  const int n = s.satellites;
  const double w = s.deployment_spread_m_s;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<estimator::SatelliteOd> out;
  for (int k = 0; k < n; ++k) {
    const double x = n > 1 ? static_cast<double>(k) / (n - 1) : 0.5;  // 0..1
    double dv = 0.0;
    switch (s.deployment) {
      case DeploymentPattern::kUniform: dv = w * (x - 0.5); break;
      case DeploymentPattern::kRandom: dv = w * (u01(rng) - 0.5); break;
      case DeploymentPattern::kTwoGroups: {
        // Two groups of equal size at the ends of the range, the middle third empty.
        const int half = n / 2;
        const double f = k < half ? (half > 1 ? static_cast<double>(k) / (half - 1) : 0.5)
                                  : (n - half > 1 ? static_cast<double>(k - half) / (n - half - 1) : 0.5);
        dv = k < half ? w * (-0.5 + f / 3.0) : w * (1.0 / 6.0 + f / 3.0);
        break;
      }
      case DeploymentPattern::kNone: dv = 0.0; break;
    }
    astro::CartesianState st = c;
    st.v_eci_m_s += dv * v_hat;
    out.push_back({satellite_id(k, n), st});
  }
  return out;
}

SimulationResult run_phasing_simulation(const Scenario& scenario, std::shared_ptr<const astro::SpaceWeather> space_weather,
                                        int days, std::optional<unsigned long long> seed, const ProgressFn& progress,
                                        ExternalPhasingController* external) {
  scenario.validate();
  const int n_days = days > 0 ? days : scenario.days;
  const unsigned long long run_seed = seed.value_or(scenario.seed);
  std::mt19937_64 rng(run_seed);

  // --- The sky. ---
  std::shared_ptr<const astro::SpaceWeather> sw = space_weather;
  if (scenario.space_weather == "constant") sw = std::make_shared<astro::ConstantSpaceWeather>();
  if (!sw) throw InvalidArgument("scenario '" + scenario.name + "' needs the CSSI space-weather history");
  std::shared_ptr<const astro::Atmosphere> base_atmosphere;
  if (scenario.truth_atmosphere == "exponential") {
    if (scenario.exponential_match_density_kg_m3 && scenario.exponential_match_orbit_average) {
      base_atmosphere = std::make_shared<astro::ExponentialAtmosphere>(orbit_averaged_exponential_scale(
          *scenario.exponential_match_density_kg_m3, astro::constants::kEarthRadius + scenario.altitude_km * 1e3,
          scenario.inclination_deg * kDegToRad));
    } else if (scenario.exponential_match_density_kg_m3) {
      base_atmosphere = std::make_shared<astro::ExponentialAtmosphere>(astro::ExponentialAtmosphere::matched_to(
          *scenario.exponential_match_density_kg_m3, *scenario.exponential_match_altitude_km * 1e3));
    } else {
      base_atmosphere = std::make_shared<astro::ExponentialAtmosphere>();
    }
  } else {
    base_atmosphere = std::make_shared<astro::Nrlmsise00Atmosphere>(sw);
  }
  std::uniform_real_distribution<double> phase(0.0, astro::constants::kTwoPi);
  auto truth_atmosphere = std::make_shared<FluctuatingAtmosphere>(
      base_atmosphere, scenario.mismatch.density_fluctuation_amplitude, scenario.mismatch.density_fluctuation_period_s,
      phase(rng), scenario.epoch);
  const auto truth_gravity = make_gravity(scenario.truth_gravity);

  const std::vector<estimator::SatelliteOd> deployed = deployment_states(scenario, rng);
  const int n = scenario.satellites;
  std::vector<TruthSatellite> truth(static_cast<std::size_t>(n));
  const double period = astro::constants::kTwoPi * std::sqrt(std::pow(deployed[0].state.r_eci_m.norm(), 3) /
                                                             astro::constants::kMuEarth);
  std::uniform_real_distribution<double> duty_phase(0.0, period);
  for (int k = 0; k < n; ++k) {
    auto& t = truth[static_cast<std::size_t>(k)];
    t.id = deployed[static_cast<std::size_t>(k)].id;
    t.state = deployed[static_cast<std::size_t>(k)].state;
    t.bc = draw_true_ballistics(scenario.bc_low_kg_m2, scenario.bc_high_kg_m2, scenario.mismatch, rng);
    t.duty = scenario.duty;
    t.duty.period_s = period;
    t.duty.phase_s = duty_phase(rng);
    t.commission_day = n > 1 ? scenario.commissioning_stagger_days * k / (n - 1) : 0.0;
    t.initial_altitude_km = (astro::cartesian_to_mean_keplerian(t.state).a_m - astro::constants::kEarthRadius) / 1e3;
  }

  // --- The controller: nominal models only. ---
  std::vector<PhasingSatelliteConfig> configs;
  for (const auto& t : truth) configs.push_back({t.id, scenario.bc_low_kg_m2, scenario.bc_high_kg_m2});
  PhasingControllerOptions copt;
  copt.gravity = scenario.controller_gravity;
  copt.fit.sample_step_s = kFitSampleStepS;
  copt.horizon_steps = scenario.horizon_days;
  copt.step_s = kSecondsPerDay;
  copt.commands.annealing.k_max = static_cast<std::uint64_t>(scenario.annealing_iterations);
  copt.commands.station_keeping.duty_cycle = scenario.station_keeping_duty;
  copt.partial_duty_pulses_per_orbit = scenario.partial_duty_pulses_per_orbit;
  copt.commands.station_keeping.segment_steps = static_cast<std::size_t>(scenario.station_keeping_segment_days);
  copt.authority_margin = scenario.authority_margin;
  copt.plan_continuity = scenario.plan_continuity;
  copt.commands.per_pair_arrival = scenario.per_pair_arrival;
  copt.commands.fractional_duty = scenario.fractional_duty;
  copt.state_filter.enabled = scenario.state_filter;
  copt.state_filter.od_position_sigma_m = scenario.od_position_sigma_m;
  copt.state_filter.od_velocity_sigma_m_s = scenario.od_velocity_sigma_m_s;
  copt.state_filter.authority_uncertainty = scenario.state_filter_authority_uncertainty;
  copt.state_filter.accel_sigma_fraction = scenario.state_filter_accel_sigma_fraction;
  copt.commands.station_keeping.fractional_duty = scenario.fractional_duty;
  copt.allocation.hysteresis.min_relative_improvement = scenario.reallocation_min_gain_fraction;
  copt.allocation.hysteresis.min_absolute_improvement_s = scenario.reallocation_min_gain_days * kSecondsPerDay;
  copt.allocation.reference_time_weight = scenario.reference_time_weight;
  copt.model_low_drag_differential = scenario.low_drag_differential;
  copt.keep_target_turn = scenario.keep_target_turn;
  copt.release_unreachable_turn = scenario.release_unreachable_turn;
  copt.turn_release_gain_s = scenario.turn_release_gain_days * kSecondsPerDay;
  copt.max_turn_releases = scenario.max_turn_releases;
  copt.commands.joint_turns = scenario.joint_turns;
  copt.commands.switching_feedback = scenario.switching_feedback;
  copt.commands.feedback.reference_duty = scenario.reference_duty;
  copt.commands.feedback.curve_factor = scenario.feedback_curve_factor;
  copt.commands.station_keeping.box_half_width_rad = 0.5 * scenario.slot_tolerance_deg * kDegToRad;
  copt.commands.station_keeping.box_rate_rad_s =
      0.5 * scenario.rate_tolerance_deg_per_day * kDegToRad / kSecondsPerDay;
  PhasingController controller(configs, scenario_slots(scenario), base_atmosphere, copt);
  if (external) external->configure(configs, scenario_slots(scenario), copt);

  SimulationResult result;
  auto& summary = result.summary;
  summary.scenario = scenario.name;
  summary.satellites = n;
  summary.days = n_days;
  summary.seed = run_seed;

  std::optional<PhasingCyclePlan> plan;  // the plan in force
  double plan_day = 0.0;                 // day of the plan in force
  std::vector<std::vector<bool>> phased_flags;
  double cpu_sum = 0.0;
  bool lower_bound_set = false;
  const double cycle_s = scenario.cycle_days * kSecondsPerDay;
  const int n_cycles = static_cast<int>(std::ceil(n_days / scenario.cycle_days - 1e-9));
  const astro::PropagatorOptions popt = truth_propagator_options();
  // 1-sigma of one cycle's mean a: OD noise (radial position error x 2, along-track velocity error x 2 a^2 v / mu)
  // propagated through the fit, plus a floor for the model error of the fit.
  const double nominal_a_m = astro::constants::kEarthRadius + scenario.altitude_km * 1e3;  // the scenario's orbit
  const double sigma_od_a =
      std::hypot(2.0 * scenario.od_position_sigma_m,
                                  2.0 * std::sqrt(astro::constants::kMuEarth / nominal_a_m) * nominal_a_m * nominal_a_m *
                                      scenario.od_velocity_sigma_m_s /
                                      astro::constants::kMuEarth,
                                  10.0);
  FleetBallisticOptions bopt;
  bopt.nominal_bc_low_kg_m2 = scenario.bc_low_kg_m2;
  bopt.nominal_bc_high_kg_m2 = scenario.bc_high_kg_m2;
  bopt.window_arcs = static_cast<std::size_t>(scenario.bc_window_days);
  bopt.arc_sigma_m = sigma_od_a;
  bopt.pooled_relative_sigma = std::max(0.1, 2.0 * scenario.mismatch.bc_scatter);
  bopt.weighted_pooling = scenario.bc_weighted_pooling;
  FleetBallisticEstimator ballistics(bopt);

  for (int c = 0; c < n_cycles; ++c) {
    const astro::Epoch t_c = scenario.epoch + c * cycle_s;
    const double day_c = c * scenario.cycle_days;
    // 1. OD of the commissioned satellites.
    std::vector<estimator::SatelliteOd> od;
    for (auto& t : truth) {
      if (t.commission_day > day_c + 1e-9) continue;
      const astro::CartesianState measured =
          noisy_od(t.state, scenario.od_position_sigma_m, scenario.od_velocity_sigma_m_s, rng);
      od.push_back({t.id, measured});
    }

    // 2. The controller cycle.
    CycleRecord rec;
    rec.day = static_cast<int>(day_c);
    PhasingCyclePlan next;
    if (external) {
      const auto wall0 = std::chrono::steady_clock::now();
      next = external->run_cycle(t_c, od);
      rec.cpu_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    } else {
      const double cpu0 = thread_cpu_seconds();
      next = controller.run_cycle(t_c, od, plan ? &*plan : nullptr, rng);
      rec.cpu_s = thread_cpu_seconds() - cpu0;
    }
    // Ballistic-coefficient estimation (Planet's mitigation): each satellite's numerically averaged mean a at
    // this cycle (from the controller's own fit propagation of its OD) against the modelled drag integrals of the
    // commands it flew since the previous cycle; a batch fit over the window updates the controller's BCs for
    // the next cycle.
    if (!external && !next.estimate.satellites.empty()) {
      const bool modelled = plan && plan->status == CycleStatus::kPlanned && !plan->authority.q_ref_pa.empty();
      for (const auto& est : next.estimate.satellites) {
        const TruthSatellite* t = nullptr;
        for (const auto& x : truth) {
          if (x.id == est.id) t = &x;
        }
        double g_total = -1.0, high_fraction = 0.0;
        if (const auto previous = ballistics.last_record(est.id)) {
          const double arc = t_c - *previous;
          // G = integral (a^2/mu) rho |v_rel| (v . v_rel) dt ~ 2 q a^1.5 / sqrt(mu) T (circular, v_rel ~ v).
          if (modelled) {
            g_total = 2.0 * plan->authority.q_ref_pa.front() * std::pow(est.mean_a_m, 1.5) /
                      std::sqrt(astro::constants::kMuEarth) * arc;
          }
          high_fraction = t->schedule->high_drag_seconds(*previous, t_c) / arc;
        }
        ballistics.record(est.id, t_c, est.mean_a_m, g_total, high_fraction);
      }
      if (scenario.bc_estimation) {
        // A day's worth of drag integral: a mode flown for more than two of them counts as flown in the window.
        const double day_g = 2.0 * (plan && !plan->authority.q_ref_pa.empty() ? plan->authority.q_ref_pa.front() : 0.0) *
                             std::pow(next.estimate.reference_mean_radius_m, 1.5) /
                             std::sqrt(astro::constants::kMuEarth) * kSecondsPerDay;
        for (const auto& u : ballistics.estimate(day_g)) controller.set_ballistics(u.id, u.bc_low_kg_m2, u.bc_high_kg_m2);
      }
    }
    rec.status = to_string(next.status);
    rec.message = next.message;
    rec.reference_id = next.reference_id;
    rec.seed = next.seed;
    ++summary.cycles;
    cpu_sum += rec.cpu_s;
    summary.controller_cpu_s_max = std::max(summary.controller_cpu_s_max, rec.cpu_s);
    if (next.status == CycleStatus::kPlanned) {
      rec.predicted_phasing_days = next.fleet_phasing_time_s / kSecondsPerDay;
      rec.lower_bound_days = next.nominal_lower_bound_s / kSecondsPerDay;
      if (!lower_bound_set && static_cast<int>(od.size()) == n) {
        summary.lower_bound_days = day_c + next.nominal_lower_bound_s / kSecondsPerDay;
        lower_bound_set = true;
        controller.set_nominal_bound(false);  // the summary's bound is set; cycles.csv shows nan from here
      }
      // Commands take effect as uploaded, from the cycle epoch on.
      for (auto& t : truth) {
        if (const SatelliteCommandPlan* sp = next.find(t.id)) {
          t.schedule = std::make_shared<HighDragSchedule>(t.schedule->replaced_from(t_c, sp->schedule));
          for (const auto& w : sp->schedule.windows()) {
            if (w.start < t_c + cycle_s) rec.windows.emplace_back(t.id, DragWindow{w.start, std::min(w.end, t_c + cycle_s), w.duty});
          }
        }
      }
      plan = std::move(next);
      plan_day = day_c;
    } else if (next.status == CycleStatus::kRefusedStale) {
      ++summary.cycles_refused;
    } else {
      ++summary.cycles_failed;
    }
    result.cycles.push_back(std::move(rec));

    // 3. The truth flies the commands over the cycle.
    std::vector<astro::Epoch> epochs;
    for (double s = kTruthSampleStepS; s < cycle_s - 1e-6; s += kTruthSampleStepS) epochs.push_back(t_c + s);
    epochs.push_back(t_c + cycle_s);
    std::vector<std::vector<astro::CartesianState>> tracks(truth.size());
    astro::parallel_for(truth.size(), [&](std::size_t i) {
      auto& t = truth[i];
      astro::ForceModel force(truth_gravity);
      force.add(std::make_shared<astro::BallisticDragForce>(truth_atmosphere, t.bc));
      const auto law = std::make_shared<ScheduleAttitudeLaw>(t.schedule, t.duty, scenario.epoch);
      force.set_attitude_law(law);
      // Onto the samples and every change of drag mode (commands and duty cycle) between them.
      const astro::TrajectoryResult r = propagate_truth(popt, force, *law, t.state, epochs);
      if (!r.summary.ok()) throw NumericalError("truth propagation of '" + t.id + "' stopped: " + r.summary.message);
      if (r.states.size() != epochs.size()) {
        throw NumericalError("truth propagation of '" + t.id + "' missed a sample epoch");
      }
      tracks[i].reserve(epochs.size() + 1);
      tracks[i].push_back(t.state);
      for (const auto& s : r.states) tracks[i].push_back(s);
      t.state = r.states.back();
    });

    // 4. Records from the truth: mean theta, theta_dot over the cycle relative to the controller's reference.
    const std::string ref_id = plan ? plan->reference_id : truth[0].id;
    std::size_t ref = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (truth[i].id == ref_id) ref = i;
    }
    std::vector<double> t_s;
    for (const auto& s : tracks[ref]) t_s.push_back(s.epoch - t_c);
    std::vector<bool> day_flags;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      DailyRecord d;
      d.day = static_cast<int>(day_c);
      d.id = truth[i].id;
      double alt = 0.0;
      for (const auto& s : tracks[i]) alt += s.r_eci_m.norm();
      d.altitude_km = (alt / static_cast<double>(tracks[i].size()) - astro::constants::kEarthRadius) / 1e3;
      d.controlled = plan && plan->find(truth[i].id) != nullptr;
      d.high_drag_fraction = truth[i].schedule->high_drag_seconds(t_c, t_c + cycle_s) / cycle_s;
      for (const auto& cfg : controller.satellites()) {
        if (cfg.id == truth[i].id) {
          d.bc_low_estimate_kg_m2 = cfg.bc_low_kg_m2;
          d.bc_high_estimate_kg_m2 = cfg.bc_high_kg_m2;
        }
      }
      if (i != ref) {
        std::vector<double> theta;
        for (std::size_t k = 0; k < tracks[i].size(); ++k) {
          theta.push_back(estimator::relative_angle(tracks[ref][k].r_eci_m, tracks[ref][k].v_eci_m_s, tracks[i][k].r_eci_m));
        }
        const auto fit = estimator::fit_line(t_s, estimator::unwrap_angles(theta), 0.0);
        d.theta_deg = estimator::wrap_to_two_pi(fit.intercept) * kRadToDeg;
        d.theta_dot_deg_per_day = fit.slope * kRadToDeg * kSecondsPerDay;
        if (d.controlled) {
          const SatelliteCommandPlan* sp = plan->find(truth[i].id);
          d.slot_deg = sp->slot_rad * kRadToDeg;
          d.slot_error_deg = estimator::wrap_to_pi(fit.intercept - sp->slot_rad) * kRadToDeg;
          d.predicted_phasing_days = std::max(0.0, sp->phasing_time_s / kSecondsPerDay - (day_c - plan_day));
        }
        const bool ok = d.controlled && std::abs(d.slot_error_deg) < scenario.slot_tolerance_deg &&
                        std::abs(d.theta_dot_deg_per_day) < scenario.rate_tolerance_deg_per_day;
        day_flags.push_back(ok);
      }
      result.daily.push_back(d);
    }
    phased_flags.push_back(day_flags);
    if (progress) progress(static_cast<int>(std::min<double>(n_days, (c + 1) * scenario.cycle_days)), n_days);
  }

  // Summary: phasing time = first cycle from which every satellite stays within tolerance to the end.
  int first_phased = -1;
  for (int c = static_cast<int>(phased_flags.size()) - 1; c >= 0; --c) {
    const auto& f = phased_flags[static_cast<std::size_t>(c)];
    const bool all = !f.empty() && std::all_of(f.begin(), f.end(), [](bool b) { return b; });
    if (!all) break;
    first_phased = c;
  }
  summary.phased = first_phased >= 0;
  if (summary.phased) {
    summary.phasing_time_days = first_phased * scenario.cycle_days;
    summary.days_phased_at_end = n_days - summary.phasing_time_days;
    summary.ratio_to_lower_bound =
        summary.lower_bound_days > 0 ? summary.phasing_time_days / summary.lower_bound_days : 0.0;
  }
  summary.controller_cpu_s_mean = summary.cycles > 0 ? cpu_sum / summary.cycles : 0.0;
  // End-of-run errors and altitude loss per satellite.
  const std::size_t last = result.daily.size() - truth.size();
  double loss_sum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const DailyRecord& d = result.daily[last + i];
    if (d.slot_deg >= 0.0) {
      summary.max_slot_error_deg = std::max(summary.max_slot_error_deg, std::abs(d.slot_error_deg));
      summary.max_rate_error_deg_per_day = std::max(summary.max_rate_error_deg_per_day, std::abs(d.theta_dot_deg_per_day));
    }
    // Mean altitude (Brouwer mean a - R_E): the osculating radius swings by ~10 km along the orbit.
    const double loss = truth[i].initial_altitude_km -
                        (astro::cartesian_to_mean_keplerian(truth[i].state).a_m - astro::constants::kEarthRadius) / 1e3;
    summary.altitude_loss_km_max = std::max(summary.altitude_loss_km_max, loss);
    loss_sum += loss;
  }
  summary.altitude_loss_km_mean = loss_sum / static_cast<double>(truth.size());
  return result;
}

}  // namespace dragfleet::sim
