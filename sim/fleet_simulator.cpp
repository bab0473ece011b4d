#include "sim/fleet_simulator.hpp"

#include <algorithm>
#include <chrono>
#include <atomic>
#include <cmath>
#include <ctime>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "allocator/slot_vector.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/parallel_for.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/forces/ballistic_drag_force.hpp"
#include "astro/frames/frames.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "estimator/linear_fit.hpp"
#include "estimator/relative_angle.hpp"
#include "sim/truth_propagation.hpp"
#include "controller/model_factory.hpp"

namespace dragfleet::sim {

using astro::constants::kDegToRad;
using astro::constants::kRadToDeg;
using astro::constants::kSecondsPerDay;

namespace {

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
  controller::DutyCycle duty;
  std::shared_ptr<controller::HighDragSchedule> schedule = std::make_shared<controller::HighDragSchedule>();
  double commission_day = 0.0;
  double initial_altitude_km = 0.0;  // Brouwer mean a - R_E at deployment
  bool reentered = false;            // its truth propagation hit the propagator's minimum altitude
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

namespace {

/// The sky of the scenario: the truth's density (its base model with the unmodelled fluctuation) and gravity.
struct TruthSky {
  std::shared_ptr<const astro::SpaceWeather> space_weather;
  std::shared_ptr<const astro::Atmosphere> base_atmosphere;  //!< the truth's density model without the fluctuation
  std::shared_ptr<const astro::Atmosphere> atmosphere;
  std::shared_ptr<const astro::GravityModel> gravity;
};

TruthSky truth_sky(const Scenario& scenario, std::shared_ptr<const astro::SpaceWeather> space_weather,
                   std::mt19937_64& rng) {
  TruthSky sky;
  sky.space_weather = space_weather;
  if (scenario.space_weather == "constant") sky.space_weather = std::make_shared<astro::ConstantSpaceWeather>();
  if (!sky.space_weather) throw InvalidArgument("scenario '" + scenario.name + "' needs the CSSI space-weather history");
  const auto base = controller::make_atmosphere(truth_atmosphere_spec(scenario), sky.space_weather);
  sky.base_atmosphere = base;
  std::uniform_real_distribution<double> phase(0.0, astro::constants::kTwoPi);
  sky.atmosphere = std::make_shared<FluctuatingAtmosphere>(base, scenario.mismatch.density_fluctuation_amplitude,
                                                           scenario.mismatch.density_fluctuation_period_s, phase(rng),
                                                           scenario.epoch);
  sky.gravity = controller::make_gravity(scenario.truth_gravity);
  return sky;
}

std::vector<TruthSatellite> deploy_truth(const Scenario& scenario, std::mt19937_64& rng) {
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
  return truth;
}

/// OD of the commissioned satellites at the cycle epoch (their truth plus the scenario's noise).
std::vector<estimator::SatelliteOd> observe(const std::vector<TruthSatellite>& truth, const Scenario& scenario,
                                            double day, std::mt19937_64& rng) {
  std::vector<estimator::SatelliteOd> od;
  for (const auto& t : truth) {
    if (t.commission_day > day + 1e-9) continue;
    if (scenario.od_is_tle(t.id)) {
      od.push_back({t.id, tle_like_od(t.state, scenario.od_tle_error, rng), estimator::OdSource::kTle});
    } else {
      od.push_back({t.id, noisy_od(t.state, scenario.od_position_sigma_m, scenario.od_velocity_sigma_m_s, rng)});
    }
  }
  return od;
}

/// The truth flies the commands over one cycle: every satellite propagated onto the record samples and every
/// drag-mode change; returns each satellite's states at the cycle start and the samples.
std::vector<std::vector<astro::CartesianState>> fly_cycle(std::vector<TruthSatellite>& truth, const TruthSky& sky,
                                                          const Scenario& scenario, const astro::Epoch& t_c,
                                                          double cycle_s) {
  std::vector<astro::Epoch> epochs;
  for (double s = kTruthSampleStepS; s < cycle_s - 1e-6; s += kTruthSampleStepS) epochs.push_back(t_c + s);
  epochs.push_back(t_c + cycle_s);
  const astro::PropagatorOptions popt = truth_propagator_options();
  std::vector<std::vector<astro::CartesianState>> tracks(truth.size());
  astro::parallel_for(truth.size(), [&](std::size_t i) {
    auto& t = truth[i];
    astro::ForceModel force(sky.gravity);
    force.add(std::make_shared<astro::BallisticDragForce>(sky.atmosphere, t.bc));
    const auto law = std::make_shared<controller::ScheduleAttitudeLaw>(t.schedule, t.duty, scenario.epoch);
    force.set_attitude_law(law);
    const astro::TrajectoryResult r = propagate_truth(popt, force, *law, t.state, epochs);
    tracks[i].reserve(epochs.size() + 1);
    tracks[i].push_back(t.state);
    for (const auto& x : r.states) tracks[i].push_back(x);
    if (r.summary.status == astro::PropagationStatus::kSurfaceHit) {
      // Re-entry is an outcome of the run, not a failure of the simulator: the satellite stays where it came down
      // (the track is padded with that state so the day's records keep their shape) and the loop ends the run.
      t.reentered = true;
      t.state = r.summary.final_state;
      while (tracks[i].size() < epochs.size() + 1) tracks[i].push_back(t.state);
      return;
    }
    if (!r.summary.ok()) throw NumericalError("truth propagation of '" + t.id + "' stopped: " + r.summary.message);
    if (r.states.size() != epochs.size()) throw NumericalError("truth propagation of '" + t.id + "' missed a sample epoch");
    t.state = r.states.back();
  });
  return tracks;
}

/// The plan in force and the day it was made.
struct PlanInForce {
  std::optional<controller::PhasingCyclePlan> plan;
  double day = 0.0;
  std::vector<controller::PhasingSatelliteConfig> ballistics;
};

/// One cycle of the controller through the link, and the commands it returned taken into the truth's schedules.
CycleRecord run_controller_cycle(PhasingCampaignLink& link, bool in_process, const astro::Epoch& t_c, double day,
                                 double cycle_s, const std::vector<estimator::SatelliteOd>& od,
                                 std::vector<TruthSatellite>& truth, PlanInForce& in_force) {
  CycleRecord rec;
  rec.day = static_cast<int>(day);
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_seconds();
  controller::PhasingCyclePlan next = link.run_cycle(t_c, od);
  rec.cpu_s = in_process ? thread_cpu_seconds() - cpu0
                         : std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  rec.status = to_string(next.status);
  rec.message = next.message;
  rec.reference_id = next.reference_id;
  rec.seed = next.seed;
  if (!next.ballistics.empty()) in_force.ballistics = next.ballistics;
  rec.ballistics = in_force.ballistics;
  if (next.status != controller::CycleStatus::kPlanned) return rec;
  // The plan's own time when the generator converged; else the prediction's P50, its best finite estimate
  // (issue 21: never inf; prediction_status says which).
  rec.predicted_phasing_days =
      (std::isfinite(next.fleet_phasing_time_s) ? next.fleet_phasing_time_s : next.prediction.p50_s) / kSecondsPerDay;
  rec.lower_bound_days = next.nominal_lower_bound_s / kSecondsPerDay;
  rec.predicted_p10_days = next.prediction.p10_s / kSecondsPerDay;
  rec.predicted_p50_days = next.prediction.p50_s / kSecondsPerDay;
  rec.predicted_p90_days = next.prediction.p90_s / kSecondsPerDay;
  rec.prediction_status = controller::to_string(next.prediction.status);
  if (next.authority_scale.pairs > 0) {
    rec.authority_scale = next.authority_scale.scale;
    rec.authority_scale_sigma = next.authority_scale.sigma;
  }
  rec.earliest_reentry_days = next.earliest_reentry_s / kSecondsPerDay;
  rec.reentry_warning = next.reentry_warning;
  rec.duty_trade = next.duty_trade;
  // Commands take effect as uploaded: from the cycle epoch on, or with uplink at contacts from the end of the
  // upload in the contact the controller chose (before it the satellite flies what it had on board; a satellite no
  // contact reached keeps all of it).
  for (auto& t : truth) {
    if (const controller::SatelliteCommandPlan* sp = next.find(t.id)) {
      if (sp->uplink_missed) {
        ++rec.uplinks_missed;
        continue;
      }
      const astro::Epoch from = sp->uplink ? sp->uplink->effective : t_c;
      if (sp->uplink) rec.uplink_delays_s.push_back(from - t_c);
      t.schedule = std::make_shared<controller::HighDragSchedule>(t.schedule->replaced_from(from, sp->schedule));
      for (const auto& w : sp->schedule.windows()) {  // what this cycle's upload sent for the coming cycle
        if (w.end > from && w.start < t_c + cycle_s) {
          rec.windows.emplace_back(t.id,
                                   controller::DragWindow{std::max(w.start, from), std::min(w.end, t_c + cycle_s), w.duty});
        }
      }
    }
  }
  in_force.plan = std::move(next);
  in_force.day = day;
  return rec;
}

/// The day's records from the truth: mean theta, theta_dot over the cycle relative to the controller's reference.
std::vector<bool> record_day(const std::vector<TruthSatellite>& truth,
                             const std::vector<std::vector<astro::CartesianState>>& tracks, const PlanInForce& in_force,
                             const Scenario& scenario, const astro::Epoch& t_c, double day, double cycle_s,
                             std::vector<DailyRecord>& daily) {
  const auto& plan = in_force.plan;
  const std::string ref_id = plan ? plan->reference_id : truth[0].id;
  std::size_t ref = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i].id == ref_id) ref = i;
  }
  std::vector<double> t_s;
  for (const auto& s : tracks[ref]) t_s.push_back(s.epoch - t_c);
  std::vector<bool> ok_flags;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    DailyRecord d;
    d.day = static_cast<int>(day);
    d.id = truth[i].id;
    double alt = 0.0;
    for (const auto& s : tracks[i]) alt += s.r_eci_m.norm();
    d.altitude_km = (alt / static_cast<double>(tracks[i].size()) - astro::constants::kEarthRadius) / 1e3;
    d.controlled = plan && plan->find(truth[i].id) != nullptr;
    d.high_drag_fraction = truth[i].schedule->high_drag_seconds(t_c, t_c + cycle_s) / cycle_s;
    for (const auto& b : in_force.ballistics) {
      if (b.id == truth[i].id) d.bc_low_estimate_kg_m2 = b.bc_low_kg_m2, d.bc_high_estimate_kg_m2 = b.bc_high_kg_m2;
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
        const controller::SatelliteCommandPlan* sp = plan->find(truth[i].id);
        d.slot_deg = sp->slot_rad * kRadToDeg;
        d.slot_error_deg = estimator::wrap_to_pi(fit.intercept - sp->slot_rad) * kRadToDeg;
        d.predicted_phasing_days = std::max(0.0, sp->phasing_time_s / kSecondsPerDay - (day - in_force.day));
      }
      ok_flags.push_back(d.controlled && std::abs(d.slot_error_deg) < scenario.campaign.slot_tolerance_rad * kRadToDeg &&
                         std::abs(d.theta_dot_deg_per_day) <
                             scenario.campaign.rate_tolerance_rad_s * kRadToDeg * kSecondsPerDay);
    }
    daily.push_back(d);
  }
  return ok_flags;
}

/// Over the run, per satellite and slot: how far past the slot it went. A pass is a change of sign of the slot error
/// between two days with |error| < 30 deg on both (not the wrap at 180 deg); the excursion on the far side counts
/// when the satellite came back across the slot the same way, or was still on the far side within 30 deg at the end
/// (an excursion that wraps around instead is a satellite on its way to a later turn of the slot, not an overshoot).
double max_overshoot_deg(const std::vector<DailyRecord>& daily) {
  constexpr double kPassDeg = 30.0;
  struct Track {
    double slot_deg = -1.0;
    double last_error_deg = 0.0;
    bool far_side = false;     // past the slot since the last pass
    double excursion_deg = 0.0;
  };
  std::map<std::string, Track> tracks;
  double worst = 0.0;
  for (const auto& d : daily) {
    if (d.slot_deg < 0.0) continue;
    Track& t = tracks[d.id];
    const double e = d.slot_error_deg;
    if (t.slot_deg != d.slot_deg) {
      t = Track{d.slot_deg, e, false, 0.0};
      continue;
    }
    const bool pass = (e > 0.0) != (t.last_error_deg > 0.0) && std::abs(e) < kPassDeg &&
                      std::abs(t.last_error_deg) < kPassDeg;
    if (pass) {
      if (t.far_side) worst = std::max(worst, t.excursion_deg);  // came back: the excursion was an overshoot
      t.far_side = !t.far_side;
      t.excursion_deg = std::abs(e);
    } else if ((e > 0.0) != (t.last_error_deg > 0.0)) {
      t.far_side = false;  // wrapped around: on its way to another turn
    } else if (t.far_side) {
      t.excursion_deg = std::max(t.excursion_deg, std::abs(e));
    }
    t.last_error_deg = e;
  }
  for (const auto& [id, t] : tracks) {
    if (t.far_side && std::abs(t.last_error_deg) < kPassDeg) worst = std::max(worst, t.excursion_deg);
  }
  return worst;
}

void summarise(const std::vector<std::vector<bool>>& phased_flags, const std::vector<TruthSatellite>& truth,
               const Scenario& scenario, SimulationResult& result) {
  SimulationSummary& summary = result.summary;
  // Phasing time = first cycle from which every satellite stays within tolerance to the end.
  int first_phased = -1;
  for (int c = static_cast<int>(phased_flags.size()) - 1; c >= 0; --c) {
    const auto& f = phased_flags[static_cast<std::size_t>(c)];
    if (f.empty() || !std::all_of(f.begin(), f.end(), [](bool b) { return b; })) break;
    first_phased = c;
  }
  summary.days = static_cast<int>(std::lround(static_cast<double>(phased_flags.size()) * scenario.cycle_days));
  int streak = 0;
  for (std::size_t c = 0; c < phased_flags.size(); ++c) {
    const auto& f = phased_flags[c];
    const bool all = !f.empty() && std::all_of(f.begin(), f.end(), [](bool b) { return b; });
    streak = all ? streak + 1 : 0;
    if (all && summary.first_phased_day < 0.0) summary.first_phased_day = static_cast<double>(c) * scenario.cycle_days;
    summary.longest_phased_days = std::max(summary.longest_phased_days, streak * scenario.cycle_days);
  }
  summary.phased = first_phased >= 0;
  if (summary.phased) {
    summary.phasing_time_days = first_phased * scenario.cycle_days;
    summary.days_phased_at_end = summary.days - summary.phasing_time_days;
    summary.ratio_to_lower_bound =
        summary.lower_bound_days > 0 ? summary.phasing_time_days / summary.lower_bound_days : 0.0;
    summary.ratio_to_oracle_bound = summary.oracle_lower_bound_days > 0
                                        ? summary.phasing_time_days / summary.oracle_lower_bound_days
                                        : std::numeric_limits<double>::quiet_NaN();
  }
  summary.max_overshoot_deg = max_overshoot_deg(result.daily);
  const std::size_t last = result.daily.size() - truth.size();
  for (std::size_t k = 0; k < result.daily.size(); ++k) {
    const DailyRecord& d = result.daily[k];
    if (d.slot_deg < 0.0) continue;
    if (k >= last) {
      summary.final_max_slot_error_deg = std::max(summary.final_max_slot_error_deg, std::abs(d.slot_error_deg));
      summary.final_max_rate_error_deg_per_day =
          std::max(summary.final_max_rate_error_deg_per_day, std::abs(d.theta_dot_deg_per_day));
    }
    if (summary.phased && d.day >= summary.phasing_time_days) {
      summary.max_slot_error_after_phasing_deg = std::max(summary.max_slot_error_after_phasing_deg, std::abs(d.slot_error_deg));
      summary.max_rate_error_after_phasing_deg_per_day =
          std::max(summary.max_rate_error_after_phasing_deg_per_day, std::abs(d.theta_dot_deg_per_day));
    }
  }
  // Mean altitude (Brouwer mean a - R_E): the osculating radius swings by ~10 km along the orbit.
  double loss_sum = 0.0;
  for (const auto& t : truth) {
    const double loss = t.initial_altitude_km -
                        (astro::cartesian_to_mean_keplerian(t.state).a_m - astro::constants::kEarthRadius) / 1e3;
    summary.altitude_loss_km_max = std::max(summary.altitude_loss_km_max, loss);
    loss_sum += loss;
  }
  summary.altitude_loss_km_mean = loss_sum / static_cast<double>(truth.size());
}

/// The oracle bound (known to the simulator only): the largest flip-flop time of Planet's exact slot assignment
/// (Foster et al. Appendix B costs, no margin) at the scenario epoch, from the true deployment states, with every
/// satellite's TRUE ballistic coefficients and the truth's density model without its fluctuation - what a
/// controller that knew the truth could at best do. NaN when no assignment exists.
double oracle_lower_bound_s(const Scenario& scenario, const std::vector<TruthSatellite>& truth, const TruthSky& sky) {
  std::vector<controller::PhasingSatelliteConfig> fleet;
  std::vector<estimator::SatelliteOd> od;
  for (const auto& t : truth) {
    fleet.push_back({t.id, t.bc.low_drag_kg_m2, t.bc.high_drag_kg_m2});
    od.push_back({t.id, t.state});
  }
  controller::PhasingControllerOptions o = scenario.campaign.controller;
  o.method = controller::PlanningMethod::kAnnealedWindows;
  o.authority_margin = 0.0;
  o.allocation.reference_time_weight = 0.0;
  o.state_filter.enabled = false;
  o.release_unreachable_turn = false;
  o.avoid_crossings = false;  // the unconstrained optimum: what avoiding crossings costs shows against it
  o.feedback_anchor = false;
  o.commands.per_pair_arrival = false;
  o.commands.annealing.k_max = 1;  // only the allocation's bound is read
  o.nominal_bound = true;
  const controller::PhasingController oracle(fleet, scenario_slots(scenario), sky.base_atmosphere, o);
  std::mt19937_64 rng(1);
  const controller::PhasingCyclePlan plan = oracle.run_cycle(scenario.epoch, od, nullptr, rng);
  return plan.status == controller::CycleStatus::kPlanned ? plan.allocation.new_max_phasing_time_s
                                                          : std::numeric_limits<double>::quiet_NaN();
}

/// The truth's close approaches (issue 24): each cycle's tracks screened; a pair's encounter that continues one of
/// the previous cycle (closer than the merge gap to it) is not counted again, nor are the approaches of a pair
/// that has not yet been farther apart than the threshold at the start of a cycle (the deployment cluster, which
/// begins at zero distance: not a crossing).
struct TruthApproaches {
  std::map<std::pair<std::string, std::string>, astro::Epoch> last;
  std::set<std::pair<std::string, std::string>> separated;
  int encounters = 0;
  double min_separation_m = std::numeric_limits<double>::infinity();
};

void screen_truth(const std::vector<TruthSatellite>& truth, const std::vector<std::vector<astro::CartesianState>>& tracks,
                  const controller::CloseApproachOptions& options, TruthApproaches& seen) {
  // A re-entered satellite's track is padded with its last state (fly_cycle): the run ends with this cycle.
  if (std::any_of(truth.begin(), truth.end(), [](const TruthSatellite& t) { return t.reentered; })) return;
  std::vector<controller::SampledTrajectory> trajectories;
  for (std::size_t i = 0; i < truth.size(); ++i) trajectories.push_back({truth[i].id, tracks[i]});
  const controller::CloseApproachScreen screen = controller::screen_close_approaches(trajectories, options);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    for (std::size_t j = i + 1; j < truth.size(); ++j) {
      if ((tracks[j].front().r_eci_m - tracks[i].front().r_eci_m).norm() > options.threshold_m) {
        seen.separated.insert({truth[i].id, truth[j].id});
      }
    }
  }
  for (const auto& c : screen.approaches) {
    const auto key = std::make_pair(c.first_id, c.second_id);
    if (!seen.separated.count(key)) continue;
    seen.min_separation_m = std::min(seen.min_separation_m, c.distance_m);
    const auto it = seen.last.find(key);
    if (it == seen.last.end() || c.epoch - it->second > options.merge_gap_s) ++seen.encounters;
    seen.last[key] = c.epoch;
  }
}

/// The predictions served at day 0 and day 30 into the summary (issue 21), as days since the scenario epoch.
void score_predictions(SimulationResult& result) {
  SimulationSummary& s = result.summary;
  bool day0 = false, day30 = false;
  for (const CycleRecord& c : result.cycles) {
    if (c.status != to_string(controller::CycleStatus::kPlanned) || !std::isfinite(c.predicted_p50_days)) continue;
    if (c.reentry_warning) ++s.cycles_reentry_warning;
    if (!day0) {
      day0 = true;
      s.prediction_day0_p10_days = c.day + c.predicted_p10_days;
      s.prediction_day0_p50_days = c.day + c.predicted_p50_days;
      s.prediction_day0_p90_days = c.day + c.predicted_p90_days;
      s.prediction_day0_status = c.prediction_status;
      s.duty_trade_day0 = c.duty_trade;
    }
    if (!day30 && c.day >= 30) {
      day30 = true;
      s.prediction_day30_p10_days = c.day + c.predicted_p10_days;
      s.prediction_day30_p50_days = c.day + c.predicted_p50_days;
      s.prediction_day30_p90_days = c.day + c.predicted_p90_days;
      s.prediction_day30_status = c.prediction_status;
    }
  }
}

/// The satellites that re-entered in the cycle just flown, into the summary; true if any did.
bool record_reentries(const std::vector<TruthSatellite>& truth, const Scenario& scenario, SimulationSummary& summary) {
  bool any = false;
  for (const auto& t : truth) {
    if (!t.reentered) continue;
    const bool known = std::any_of(summary.reentries.begin(), summary.reentries.end(),
                                   [&](const Reentry& r) { return r.satellite == t.id; });
    if (known) continue;
    summary.reentries.push_back({t.id, (t.state.epoch - scenario.epoch) / kSecondsPerDay,
                                 (t.state.r_eci_m.norm() - astro::constants::kEarthRadius) / 1e3});
    any = true;
  }
  if (any) summary.status = "reentry";
  return any;
}


}  // namespace

controller::PhasingCampaignOptions scenario_campaign_options(const Scenario& scenario, unsigned long long seed) {
  controller::PhasingCampaignOptions o = scenario.campaign;
  o.seed = seed;
  if ((o.uplink.enabled || o.blackouts.near_contact_s > 0.0) && o.uplink.stations.empty()) {
    o.uplink.stations = scenario_ground_stations(scenario, std::string(DRAGFLEET_DATA_DIR) + "/groundstations");
  }
  return o;
}

SimulationResult run_phasing_simulation(const Scenario& scenario, std::shared_ptr<const astro::SpaceWeather> space_weather,
                                        int days, std::optional<unsigned long long> seed, const ProgressFn& progress,
                                        PhasingCampaignLink* link) {
  scenario.validate();
  int n_days = days > 0 ? days : scenario.days;
  const unsigned long long run_seed = seed.value_or(scenario.seed);
  std::mt19937_64 rng(run_seed);  // the truth's: deployment, true BCs, density phase, OD noise
  const TruthSky sky = truth_sky(scenario, space_weather, rng);
  std::vector<TruthSatellite> truth = deploy_truth(scenario, rng);

  // The controller: told the fleet with its prior BCs, never the truth.
  std::vector<controller::PhasingSatelliteConfig> fleet;
  for (const auto& t : truth) fleet.push_back({t.id, scenario.bc_low_kg_m2, scenario.bc_high_kg_m2});
  InProcessPhasingCampaign in_process(sky.space_weather);
  PhasingCampaignLink& controller = link ? *link : in_process;
  controller.configure(fleet, scenario_slots(scenario), scenario_campaign_options(scenario, run_seed));

  SimulationResult result;
  SimulationSummary& summary = result.summary;
  summary.scenario = scenario.name;
  summary.satellites = scenario.satellites;
  summary.seed = run_seed;
  summary.oracle_lower_bound_days = oracle_lower_bound_s(scenario, truth, sky) / kSecondsPerDay;
  if (days <= 0 && scenario.span_over_oracle_bound > 0.0 && std::isfinite(summary.oracle_lower_bound_days)) {
    n_days = static_cast<int>(std::min(2000.0, std::max<double>(
        n_days, std::ceil(scenario.span_over_oracle_bound * summary.oracle_lower_bound_days))));
  }
  PlanInForce in_force;
  in_force.ballistics = fleet;
  std::vector<std::vector<bool>> phased_flags;
  double cpu_sum = 0.0, uplink_delay_sum_s = 0.0;
  TruthApproaches approaches;
  bool lower_bound_set = false;
  const double cycle_s = scenario.cycle_days * kSecondsPerDay;
  const int n_cycles = static_cast<int>(std::ceil(n_days / scenario.cycle_days - 1e-9));
  for (int c = 0; c < n_cycles; ++c) {
    const astro::Epoch t_c = scenario.epoch + c * cycle_s;
    const double day = c * scenario.cycle_days;
    const std::vector<estimator::SatelliteOd> od = observe(truth, scenario, day, rng);
    CycleRecord rec = run_controller_cycle(controller, link == nullptr, t_c, day, cycle_s, od, truth, in_force);
    ++summary.cycles;
    cpu_sum += rec.cpu_s;
    summary.controller_cpu_s_max = std::max(summary.controller_cpu_s_max, rec.cpu_s);
    if (rec.status == to_string(controller::CycleStatus::kPlanned)) {
      if (!lower_bound_set && od.size() == truth.size()) {
        summary.lower_bound_days = day + rec.lower_bound_days;
        lower_bound_set = true;
      }
    } else if (rec.status == to_string(controller::CycleStatus::kRefusedStale)) {
      ++summary.cycles_refused;
    } else {
      ++summary.cycles_failed;
    }
    if (rec.message.find("close approaches:") != std::string::npos) ++summary.cycles_warning_close_approach;
    for (const double d : rec.uplink_delays_s) {
      uplink_delay_sum_s += d;
      summary.uplink_delay_h_max = std::max(summary.uplink_delay_h_max, d / 3600.0);
    }
    summary.uplinks += static_cast<int>(rec.uplink_delays_s.size());
    summary.uplinks_missed += rec.uplinks_missed;
    result.cycles.push_back(std::move(rec));
    const auto tracks = fly_cycle(truth, sky, scenario, t_c, cycle_s);
    screen_truth(truth, tracks, scenario.campaign.close_approach.approach, approaches);
    phased_flags.push_back(record_day(truth, tracks, in_force, scenario, t_c, day, cycle_s, result.daily));
    if (progress) progress(static_cast<int>(std::min<double>(n_days, (c + 1) * scenario.cycle_days)), n_days);
    if (record_reentries(truth, scenario, summary)) break;  // the run ends with the day of the re-entry
  }
  summary.controller_cpu_s_mean = summary.cycles > 0 ? cpu_sum / summary.cycles : 0.0;
  summary.uplink_at_contacts = scenario.campaign.uplink.enabled;
  summary.uplink_delay_h_mean = summary.uplinks > 0 ? uplink_delay_sum_s / 3600.0 / summary.uplinks : 0.0;
  summary.close_approach_threshold_m = scenario.campaign.close_approach.approach.threshold_m;
  summary.close_approaches = approaches.encounters;
  summary.min_separation_m = approaches.min_separation_m;
  summarise(phased_flags, truth, scenario, result);
  score_predictions(result);
  return result;
}

}  // namespace dragfleet::sim
