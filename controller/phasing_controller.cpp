#include "controller/phasing_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "allocator/crossing_free_assignment.hpp"
#include "astro/forces/ballistic_drag_force.hpp"
#include "estimator/authority_scale_filter.hpp"
#include "estimator/relative_angle.hpp"
#include "controller/numerical_trajectory_source.hpp"
#include "controller/model_factory.hpp"

namespace dragfleet::controller {

const char* to_string(CycleStatus status) {
  switch (status) {
    case CycleStatus::kPlanned: return "planned";
    case CycleStatus::kRefusedStale: return "refused_stale_od";
    case CycleStatus::kFailed: return "failed";
  }
  return "unknown";
}

const char* to_string(PlanningMethod method) {
  switch (method) {
    case PlanningMethod::kAnnealedWindows: return "annealed_windows";
    case PlanningMethod::kFractionalDuty: return "fractional_duty";
    case PlanningMethod::kSwitchingFeedback: return "switching_feedback";
  }
  return "unknown";
}

estimator::OdNoiseModel PhasingControllerOptions::od_noise_of(const std::string& id,
                                                              estimator::OdSource source) const {
  if (const auto it = od_noise.by_satellite.find(id); it != od_noise.by_satellite.end()) return it->second;
  if (const auto it = od_noise.by_source.find(source); it != od_noise.by_source.end()) return it->second;
  const double p = state_filter.od_position_sigma_m;
  return estimator::default_od_noise(source, {p, p, p, state_filter.od_velocity_sigma_m_s, 0.0});
}

void PhasingControllerOptions::validate() const {
  fit.validate();
  for (const auto& [source, m] : od_noise.by_source) m.validate();
  for (const auto& [id, m] : od_noise.by_satellite) m.validate();
  if (!(step_s > 0.0)) throw InvalidArgument("controller: step_s must be > 0");
  if (horizon_steps < 2) throw InvalidArgument("controller: horizon_steps must be >= 2");
  if (!(max_od_age_s > 0.0)) throw InvalidArgument("controller: max_od_age_s must be > 0");
  if (authority_samples_per_orbit < 4) throw InvalidArgument("controller: authority_samples_per_orbit must be >= 4");
  if (!(authority_margin >= 0.0 && authority_margin < 0.9)) {
    throw InvalidArgument("controller: authority_margin = " + std::to_string(authority_margin) + " must be in [0, 0.9)");
  }
  if (partial_duty_pulses_per_orbit < 1 || partial_duty_pulses_per_orbit > 64) {
    throw InvalidArgument("controller: partial_duty_pulses_per_orbit = " + std::to_string(partial_duty_pulses_per_orbit) +
                          " must be in [1, 64]");
  }
  if (!(allocation.reference_time_weight >= 0.0 && allocation.reference_time_weight <= 1e6)) {
    throw InvalidArgument("controller: reference_time_weight = " + std::to_string(allocation.reference_time_weight) +
                          " must be in [0, 1e6]");
  }
  const bool feedback = method == PlanningMethod::kSwitchingFeedback;
  if (feedback) command_gen::validate(commands.feedback);  // a bad base duty fails here, not mid-cycle
  for (const double d : duty_trade) {
    if (!(d > 0.0 && d < 1.0)) {
      throw InvalidArgument("controller: duty_trade has " + std::to_string(d) + " (each base duty must be in (0, 1))");
    }
  }
  if (feedback && release_unreachable_turn && !keep_target_turn) {
    throw InvalidArgument("controller: release_unreachable_turn needs keep_target_turn");
  }
  if (commands.per_pair_arrival && feedback) {
    throw InvalidArgument("controller: per_pair_arrival does not apply to the switching_feedback planner (every pair "
                          "arrives on its own there)");
  }
  // (feedback_anchor and release_unreachable_turn are switching_feedback's, the other planners ignore them;
  // avoid_crossings keeps the reference at its base duty whatever feedback_anchor says)
  if (max_turn_releases < 0) {
    throw InvalidArgument("controller: max_turn_releases = " + std::to_string(max_turn_releases) + " must be >= 0");
  }
  if (!(turn_release_gain_s >= 0.0 && turn_release_gain_s < 1e9)) {
    throw InvalidArgument("controller: turn_release_gain_s = " + std::to_string(turn_release_gain_s) +
                          " must be in [0, 1e9)");
  }
  const auto& f = state_filter;
  if (!(f.od_position_sigma_m >= 0.0 && f.od_position_sigma_m < 1e5) ||
      !(f.od_velocity_sigma_m_s >= 0.0 && f.od_velocity_sigma_m_s < 1e2) ||
      !(f.authority_uncertainty >= 0.0 && f.authority_uncertainty < 10.0) ||
      !(f.accel_sigma_fraction >= 0.0 && f.accel_sigma_fraction < 10.0)) {
    throw InvalidArgument("controller: state_filter sigmas (od_position_sigma_m = " +
                          std::to_string(f.od_position_sigma_m) + ", od_velocity_sigma_m_s = " +
                          std::to_string(f.od_velocity_sigma_m_s) + ") and uncertainties must be finite and >= 0");
  }
}

const SatelliteCommandPlan* PhasingCyclePlan::find(const std::string& id) const {
  for (const auto& s : satellites) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

PhasingController::PhasingController(std::vector<PhasingSatelliteConfig> satellites, std::vector<double> slots_rad,
                                     std::shared_ptr<const astro::Atmosphere> atmosphere,
                                     PhasingControllerOptions options)
    : satellites_(std::move(satellites)),
      slots_rad_(std::move(slots_rad)),
      atmosphere_(std::move(atmosphere)),
      options_(std::move(options)) {
  options_.validate();
  // The planning method decides the generator's mode flags.
  options_.commands.switching_feedback = options_.method == PlanningMethod::kSwitchingFeedback;
  options_.commands.fractional_duty = options_.method == PlanningMethod::kFractionalDuty;
  options_.commands.station_keeping.fractional_duty = options_.commands.fractional_duty;
  if (!atmosphere_) throw InvalidArgument("controller: null atmosphere");
  if (satellites_.size() < 2) throw InvalidArgument("controller: a fleet needs at least two satellites");
  if (slots_rad_.size() + 1 < satellites_.size()) {
    throw InvalidArgument("controller: " + std::to_string(slots_rad_.size()) + " slots for " +
                          std::to_string(satellites_.size() - 1) + " non-reference satellites");
  }
  std::set<std::string> ids;
  for (const auto& s : satellites_) {
    if (!ids.insert(s.id).second) throw InvalidArgument("controller: duplicate satellite '" + s.id + "'");
    set_ballistics(s.id, s.bc_low_kg_m2, s.bc_high_kg_m2);
  }
  gravity_ = make_gravity(options_.gravity);
}

void PhasingController::set_high_drag_availability(const std::string& id, double fraction) {
  if (!(fraction > 0.0 && fraction <= 1.0)) {
    throw InvalidArgument("controller: high-drag availability of '" + id + "' = " + std::to_string(fraction) +
                          " must be in (0, 1]");
  }
  config(id);  // an unknown satellite throws
  if (fraction == 1.0) {
    availability_.erase(id);
  } else {
    availability_[id] = fraction;
  }
}

void PhasingController::set_ballistics(const std::string& id, double bc_low_kg_m2, double bc_high_kg_m2) {
  if (!(bc_low_kg_m2 > bc_high_kg_m2) || !(bc_high_kg_m2 > 0.0) || !std::isfinite(bc_low_kg_m2)) {
    throw InvalidArgument("controller: satellite '" + id + "' needs BC_L > BC_H > 0");
  }
  for (auto& s : satellites_) {
    if (s.id == id) {
      s.bc_low_kg_m2 = bc_low_kg_m2;
      s.bc_high_kg_m2 = bc_high_kg_m2;
      return;
    }
  }
  throw InvalidArgument("controller: unknown satellite '" + id + "'");
}

const PhasingSatelliteConfig& PhasingController::config(const std::string& id) const {
  for (const auto& s : satellites_) {
    if (s.id == id) return s;
  }
  throw InvalidArgument("controller: OD for unknown satellite '" + id + "'");
}

namespace {

/// avoid_crossings: the along-track order is read a day ahead (x + theta_dot x 1 day): a deployment cluster, all
/// within a few km, by its drift rates (0.5 m/s of spread is ~1 deg/day); a spread fleet by its positions.
constexpr double kCrossingFreeLookaheadS = 86400.0;

/// Previous commands shifted to the new epoch by whole steps, in the order of the new problem's satellites; empty
/// when the previous plan does not cover the same satellites.
std::optional<command_gen::CommandSchedule> shifted_commands(const PhasingCyclePlan& previous, const astro::Epoch& epoch,
                                                             const std::string& reference_id,
                                                             const std::vector<std::string>& satellite_ids,
                                                             double step_s) {
  if (previous.status != CycleStatus::kPlanned || previous.reference_id != reference_id) return std::nullopt;
  const double shift = (epoch - previous.epoch) / step_s;
  const long k0 = std::lround(shift);
  if (std::abs(shift - static_cast<double>(k0)) > 1e-6 || k0 < 0) return std::nullopt;
  auto shift_row = [k0](const std::vector<double>& row) {
    std::vector<double> out;
    for (std::size_t k = static_cast<std::size_t>(k0); k < row.size(); ++k) out.push_back(row[k]);
    return out;
  };
  // Previous rows follow previous.satellites (reference first, then the non-reference ones in order).
  command_gen::CommandSchedule out;
  out.reference = shift_row(previous.commands.reference);
  for (const auto& id : satellite_ids) {
    std::size_t row = previous.commands.satellites.size();
    std::size_t j = 0;
    for (const auto& s : previous.satellites) {
      if (s.is_reference) continue;
      if (s.id == id) row = j;
      ++j;
    }
    if (row >= previous.commands.satellites.size()) return std::nullopt;
    out.satellites.push_back(shift_row(previous.commands.satellites[row]));
  }
  return out;
}

HighDragSchedule to_schedule(const std::vector<command_gen::HighDragWindow>& windows, const astro::Epoch& epoch,
                             double orbit_period_s) {
  std::vector<DragWindow> out;
  for (const auto& w : windows) out.push_back({epoch + w.start_s, epoch + w.end_s, w.duty});
  return HighDragSchedule(std::move(out), orbit_period_s);
}

/// release_unreachable_turn (PhasingControllerOptions): the switching-feedback plan is decoupled pair by pair (the
/// reference flies the base duty whatever the targets), so one plan with every kept target and one with every kept
/// target a turn further along its pair's motion give each pair's arrival at both turns. Both are run with the
/// estimated authorities (no planning margin) on copies of the generator, so the caller's random sequence does not
/// depend on the option. A kept target moves to the further turn where that arrives earlier by more than gain_s
/// (an arrival beyond the horizon counts as infinitely late) and the pair has been released fewer than max_releases
/// times before (`releases`, counted up here). Returns how many moved.
std::size_t release_unreachable_turns(command_gen::PhasingProblem& pp, const std::vector<bool>& kept,
                                      std::vector<int>& releases, int max_releases,
                                      const std::vector<double>& reference_authority,
                                      const std::vector<std::vector<double>>& satellite_authority,
                                      const command_gen::CommandGenOptions& cg, double gain_s,
                                      const std::mt19937_64& rng) {
  command_gen::PhasingProblem probe = pp;
  probe.reference.theta_ddot_rad_s2 = reference_authority;
  bool any = false;
  std::vector<double> further(pp.satellites.size());
  for (std::size_t i = 0; i < pp.satellites.size(); ++i) {
    auto& s = probe.satellites[i];
    s.theta_ddot_rad_s2 = satellite_authority[i];
    const double toward = s.target_theta_rad - s.theta_rad;
    // Only a pair moving towards its kept target can pass it; the further turn lies on along that motion.
    const bool candidate =
        kept[i] && releases[i] < max_releases && toward != 0.0 && s.theta_dot_rad_s * toward > 0.0;
    further[i] = candidate ? s.target_theta_rad + std::copysign(astro::constants::kTwoPi, toward) : s.target_theta_rad;
    any = any || candidate;
  }
  if (!any) return 0;
  std::mt19937_64 g1 = rng;
  const command_gen::PhasingPlan at_kept = command_gen::generate_phasing_plan(probe, cg, g1);
  for (std::size_t i = 0; i < probe.satellites.size(); ++i) probe.satellites[i].target_theta_rad = further[i];
  std::mt19937_64 g2 = rng;
  const command_gen::PhasingPlan at_further = command_gen::generate_phasing_plan(probe, cg, g2);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < pp.satellites.size(); ++i) {
    if (further[i] == pp.satellites[i].target_theta_rad) continue;
    if (at_further.satellites[i].phasing_time_s + gain_s < at_kept.satellites[i].phasing_time_s) {
      pp.satellites[i].target_theta_rad = further[i];
      ++releases[i];
      ++moved;
    }
  }
  return moved;
}

/// The settled-turn test (keep_target_turn, 4b below) on one pair with rate v, its 1-sigma sigma_v and
/// the law's accelerations `law`: the law stops the pair at theta + s(v), s(v) = v |v| / (2 b(v)), b the braking
/// acceleration (forward when v < 0, backward when v > 0); settled when s(v + 2 sigma_v) - s(v - 2 sigma_v) < pi.
bool turn_is_settled(double rate_rad_s, double sigma_rate_rad_s, const command_gen::PairAuthority& law) {
  auto stop = [&](double v) {
    const double brake = v < 0.0 ? law.forward_rad_s2 : law.backward_rad_s2;
    if (!(brake > 0.0)) return std::copysign(std::numeric_limits<double>::infinity(), v);
    return v * std::abs(v) / (2.0 * brake);
  };
  const double sigma = std::max(0.0, sigma_rate_rad_s);
  return stop(rate_rad_s + 2.0 * sigma) - stop(rate_rad_s - 2.0 * sigma) < astro::constants::kPi;
}

/// The law's accelerations (PairAuthority, times the curve factor) of a pair at its first step.
command_gen::PairAuthority law_authority(double satellite_rad_s2, double reference_rad_s2, double drift_rad_s2,
                                         const command_gen::SwitchingFeedbackOptions& fb) {
  command_gen::PairAuthority pa = command_gen::pair_authority(satellite_rad_s2, reference_rad_s2, drift_rad_s2, fb);
  pa.forward_rad_s2 *= fb.curve_factor;
  pa.backward_rad_s2 *= fb.curve_factor;
  return pa;
}

/// The anchor's min-max problem of a command problem: each pair's state, target and law accelerations at the first
/// step (a pair without a profile has none: skipped by the min-max), and the reference's own (choose_feedback_anchor).
struct AnchorProblem {
  std::vector<command_gen::PairState> x;
  std::vector<double> targets;
  std::vector<command_gen::PairAuthority> pairs;
  command_gen::PairAuthority reference;
};

AnchorProblem anchor_problem(const command_gen::PhasingProblem& pp, const command_gen::SwitchingFeedbackOptions& fb) {
  const double r0 = pp.reference.theta_ddot_rad_s2.front();
  AnchorProblem out;
  out.reference = law_authority(r0, r0, 0.0, fb);
  for (const auto& s : pp.satellites) {
    out.x.push_back({s.theta_rad, s.theta_dot_rad_s});
    out.targets.push_back(s.target_theta_rad);
    out.pairs.push_back(s.theta_ddot_rad_s2.empty()
                            ? command_gen::PairAuthority{0.0, 0.0}
                            : law_authority(s.theta_ddot_rad_s2.front(), r0,
                                            s.drift_theta_ddot_rad_s2.empty() ? 0.0 : s.drift_theta_ddot_rad_s2.front(), fb));
  }
  return out;
}

/// The cycle's phasing-time prediction (controller/phasing_time_prediction.hpp) from its command problem: each
/// pair's state, target and planning authority, the plan's own arrivals, the pair filter's covariance (else the
/// fit's sigmas), the planner's law.
/// `reference_duty`: switching feedback only, the law's base duty d0 to predict with (the duty trade); the plan's own
/// d0 when absent.
PhasingTimePrediction predict_plan(const PhasingCyclePlan& plan, const command_gen::PhasingProblem& pp,
                                   const std::map<std::string, estimator::PairEstimate>& filtered,
                                   const std::vector<double>& slots_rad, const PhasingControllerOptions& options,
                                   std::optional<double> reference_duty = std::nullopt) {
  PredictionProblem q;
  q.step_s = options.step_s;
  q.horizon_steps = static_cast<std::size_t>(options.horizon_steps);
  q.reference_authority_rad_s2 = pp.reference.theta_ddot_rad_s2;
  q.reference_authority_sigma = options.prediction_satellite_authority_sigma;
  if (options.method == PlanningMethod::kSwitchingFeedback) {
    q.reference_duty = reference_duty.value_or(options.commands.feedback.reference_duty);
    q.curve_factor = options.commands.feedback.curve_factor;
  }
  q.seed = plan.seed;
  q.slots_rad = slots_rad;
  q.reassignment_authority_scale = 1.0 / (1.0 - options.authority_margin);
  // The law's rollout on the authority the closed loop sees (PhasingProblem::flown_authority_scale), when there is
  // one: each pair calibrated on it and the samples centred on that authority.
  const bool rollout = pp.flown_authority_scale > 0.0 &&
                       std::all_of(plan.satellites.begin(), plan.satellites.end(), [](const SatelliteCommandPlan& s) {
                         return s.is_reference || !std::isnan(s.closed_loop_time_s);
                       });
  if (rollout) q.authority_factor = pp.flown_authority_scale;
  q.flip_flop_authority_factor = rollout ? pp.flown_authority_scale : q.reassignment_authority_scale;
  for (const auto& s : pp.satellites) {
    PredictionPair pair;
    pair.id = s.id;
    // (feedback_anchor: the law's frame - the pair's state shifted by the reference's there)
    pair.theta_rad = s.theta_rad + (pp.anchor ? pp.anchor->reference_error_rad : 0.0);
    pair.theta_dot_rad_s = s.theta_dot_rad_s + (pp.anchor ? pp.anchor->reference_rate_rad_s : 0.0);
    pair.target_theta_rad = s.target_theta_rad;
    pair.authority_rad_s2 = s.theta_ddot_rad_s2;
    pair.authority_sigma = options.prediction_satellite_authority_sigma;
    const SatelliteCommandPlan* sp = plan.find(s.id);
    pair.planned_time_s = sp ? (rollout ? sp->closed_loop_time_s : sp->phasing_time_s)
                             : std::numeric_limits<double>::infinity();
    pair.slot_frame_theta_rad = sp ? sp->theta_rad : s.theta_rad;
    pair.slot_frame_theta_dot_rad_s = sp ? sp->theta_dot_rad_s : s.theta_dot_rad_s;
    if (const auto f = filtered.find(s.id); f != filtered.end()) {
      pair.p_tt = f->second.p_tt;
      pair.p_tv = f->second.p_tv;
      pair.p_vv = f->second.p_vv;
    } else {
      for (const auto& e : plan.estimate.satellites) {
        if (e.id != s.id) continue;
        pair.p_tt = e.theta_sigma_rad * e.theta_sigma_rad;
        pair.p_vv = e.theta_dot_sigma_rad_s * e.theta_dot_sigma_rad_s;
      }
    }
    // A turn the rate's uncertainty could still change is the controller's to re-choose on a better estimate
    // (keep_target_turn holds only settled turns): each sample then takes the turn it reaches first.
    if (options.keep_target_turn && !s.theta_ddot_rad_s2.empty() && !pp.reference.theta_ddot_rad_s2.empty()) {
      const command_gen::PairAuthority law =
          law_authority(s.theta_ddot_rad_s2.front(), pp.reference.theta_ddot_rad_s2.front(),
                        s.drift_theta_ddot_rad_s2.empty() ? 0.0 : s.drift_theta_ddot_rad_s2.front(), options.commands.feedback);
      pair.free_turn = !turn_is_settled(s.theta_dot_rad_s, std::sqrt(pair.p_vv), law);
    }
    q.pairs.push_back(std::move(pair));
  }
  // (the spread stays the authority's whole uncertainty, not the measured scale's sigma: the closed loop leaves
  // its rollout by +-25 % at day 30, and an interval from the scale's 3-7 % alone contained the actual day in 8 of
  // 29 family runs against 22 of 29 with it; docs/HISTORY.md, session 20)
  PredictionOptions po = options.prediction;
  po.common_authority_sigma = options.state_filter.authority_uncertainty;
  return predict_phasing_time(q, po);
}

/// Mean of a duty row over its first `steps` entries (all of it for steps = 0 or beyond its end), in [0, 1].
double mean_duty(const std::vector<double>& row, std::size_t steps = 0) {
  const std::size_t n = steps == 0 ? row.size() : std::min(steps, row.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) sum += row[k];
  return n == 0 ? 0.0 : std::clamp(sum / static_cast<double>(n), 0.0, 1.0);
}

/// One satellite's decay as the lifetime model takes it: its low/high-drag rates, its planned duty per step and
/// the altitude it starts from (its estimated mean a minus the equatorial radius).
struct SatelliteDecay {
  command_gen::DecayRates rates;
  const std::vector<double>* duties = nullptr;  //!< the plan's duty per step (null: none planned, duty 0)
  double altitude_m = 0.0;
  /// da/dt [m/s] (<= 0) at the planned mean duty over the first `steps` steps (0: the horizon) shifted by
  /// duty_shift, clamped to [0, 1].
  double rate_m_s(double duty_shift = 0.0, std::size_t steps = 0) const {
    const double d = std::clamp((duties ? mean_duty(*duties, steps) : 0.0) + duty_shift, 0.0, 1.0);
    return std::min(0.0, decay_rate_at_duty(rates.da_dt_low_m_s, rates.da_dt_high_m_s, d));
  }
};

/// The altitude the decay rates were measured at: the middle of the reference's modelled mean a over the horizon.
double decay_rate_altitude_m(const PhasingCyclePlan& plan) {
  const auto& a_ref = plan.authority.reference_a_m;
  return 0.5 * (a_ref.front() + a_ref.back()) - astro::constants::kEarthRadius;
}

/// plan.satellites[k]'s decay (call with a non-empty authority profile).
SatelliteDecay satellite_decay(const PhasingCyclePlan& plan, const command_gen::PhasingProblem& pp, std::size_t k) {
  const SatelliteCommandPlan& sp = plan.satellites[k];
  SatelliteDecay out{pp.reference.decay, &plan.commands.reference, decay_rate_altitude_m(plan)};
  if (!sp.is_reference) {
    for (std::size_t i = 0; i < pp.satellites.size(); ++i) {
      if (pp.satellites[i].id != sp.id) continue;
      out.rates = pp.satellites[i].decay;
      out.duties = i < plan.commands.satellites.size() ? &plan.commands.satellites[i] : nullptr;
    }
  }
  for (const auto& e : plan.estimate.satellites) {
    if (e.id == sp.id && e.mean_a_m > 0.0) out.altitude_m = e.mean_a_m - astro::constants::kEarthRadius;
  }
  return out;
}

/// Each satellite's remaining lifetime at the plan's mean duty (controller/decay_lifetime.hpp), the earliest, and
/// the warning when it comes before the prediction's P90.
void predict_lifetimes(PhasingCyclePlan& plan, const command_gen::PhasingProblem& pp, const LifetimeOptions& options) {
  if (plan.authority.reference_a_m.empty()) return;
  const double rate_altitude = decay_rate_altitude_m(plan);
  for (std::size_t k = 0; k < plan.satellites.size(); ++k) {
    SatelliteCommandPlan& sp = plan.satellites[k];
    const SatelliteDecay d = satellite_decay(plan, pp, k);
    sp.remaining_lifetime_s = remaining_lifetime_s(d.altitude_m, d.rate_m_s(), rate_altitude, options);
    if (sp.remaining_lifetime_s < plan.earliest_reentry_s) {
      plan.earliest_reentry_s = sp.remaining_lifetime_s;
      plan.earliest_reentry_id = sp.id;
    }
  }
  plan.reentry_warning = plan.earliest_reentry_s < plan.prediction.p90_s;
}

/// The phasing-time / altitude trade (PhasingCyclePlan::duty_trade): for each base duty d of options.duty_trade and
/// the law's own d0, highest first, the prediction with the law at d and every satellite's decay at its planned duty
/// shifted by d - d0.
std::vector<DutyTradeOption> trade_duties(const PhasingCyclePlan& plan, const command_gen::PhasingProblem& pp,
                                          const std::map<std::string, estimator::PairEstimate>& filtered,
                                          const std::vector<double>& slots_rad,
                                          const PhasingControllerOptions& options) {
  std::vector<DutyTradeOption> out;
  if (options.method != PlanningMethod::kSwitchingFeedback || options.duty_trade.empty() ||
      plan.authority.reference_a_m.empty()) {
    return out;
  }
  const double d0 = options.commands.feedback.reference_duty;
  const double rate_altitude = decay_rate_altitude_m(plan);
  std::vector<SatelliteDecay> decays;
  for (std::size_t k = 0; k < plan.satellites.size(); ++k) decays.push_back(satellite_decay(plan, pp, k));
  std::vector<double> duties = options.duty_trade;
  if (std::find(duties.begin(), duties.end(), d0) == duties.end()) duties.push_back(d0);
  std::sort(duties.begin(), duties.end(), std::greater<>());
  duties.erase(std::unique(duties.begin(), duties.end()), duties.end());
  for (const double d : duties) {
    const PhasingTimePrediction p = d == d0 ? plan.prediction : predict_plan(plan, pp, filtered, slots_rad, options, d);
    DutyTradeOption o;
    o.reference_duty = d;
    o.in_force = d == d0;
    o.p10_s = p.p10_s;
    o.p50_s = p.p50_s;
    o.p90_s = p.p90_s;
    // The loss until the P50: at the plan's duty over that time (a manoeuvre flies more high drag than the station
    // keeping after it), with the density level of that time - the reference's own modelled low-drag decay over it
    // (NRLMSISE-00 with the forecast, through the altitudes it passes) against the horizon's mean the rates are
    // scaled from, measured at the middle of that descent; the table only shapes the satellite's own extra descent.
    // The lifetime at the horizon's mean.
    const auto p50_steps = static_cast<std::size_t>(std::max(1.0, std::ceil(p.p50_s / options.step_s)));
    const auto& a_ref = plan.authority.reference_a_m;
    const std::size_t span = std::min(p50_steps, a_ref.size() - 1);
    double span_factor = 1.0, span_altitude = rate_altitude;
    if (span >= 1 && pp.reference.decay.da_dt_low_m_s < 0.0) {
      span_factor = (a_ref[span] - a_ref[0]) / (static_cast<double>(span) * options.step_s) /
                    pp.reference.decay.da_dt_low_m_s;
      span_altitude = 0.5 * (a_ref[0] + a_ref[span]) - astro::constants::kEarthRadius;
    }
    for (std::size_t k = 0; k < decays.size(); ++k) {
      const SatelliteDecay& s = decays[k];
      const double rate = s.rate_m_s(d - d0);
      const double loss = s.altitude_m - altitude_after_m(s.altitude_m, span_factor * s.rate_m_s(d - d0, p50_steps),
                                                          span_altitude, p.p50_s);
      if (loss > o.altitude_loss_m || o.altitude_loss_id.empty()) {
        o.altitude_loss_m = loss;
        o.altitude_loss_id = plan.satellites[k].id;
      }
      const double life = remaining_lifetime_s(s.altitude_m, rate, rate_altitude, options.lifetime);
      if (life < o.earliest_reentry_s || o.earliest_reentry_id.empty()) {
        o.earliest_reentry_s = life;
        o.earliest_reentry_id = plan.satellites[k].id;
      }
    }
    o.reentry_before_phasing = o.earliest_reentry_s < o.p90_s;
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace

/// The working state of one cycle, stage to stage.
struct PhasingController::Cycle {
  const astro::Epoch& epoch;
  const std::vector<estimator::SatelliteOd>& od;
  const PhasingCyclePlan* previous;
  PhasingCyclePlan& plan;
  astro::MeanKeplerian reference_mean;
  bool same_reference = false;  //!< the previous plan continues this one (filter, slot hysteresis, target turn)
  std::map<std::string, estimator::PairEstimate> filtered;
  std::map<std::string, estimator::AuthorityScaleEstimate> authority_scale;  //!< per pair (state filter on)
  FleetAuthorityScale fleet_scale;                                          //!< ... over the fleet
  allocator::AllocationProblem allocation;  //!< the slot problem (non-reference satellites, planning authority)
  std::vector<std::string> non_reference;
  command_gen::PhasingProblem commands;
  command_gen::PhasingPlan generated;
  std::optional<std::string> crossing_free_reference;  //!< avoid_crossings: the first cycle's chosen reference

  /// The model's authority profile of satellite `id` (Eq. 2-5).
  const std::vector<double>& model_authority(const std::string& id) const {
    for (std::size_t i = 0; i < plan.authority.ids.size(); ++i) {
      if (plan.authority.ids[i] == id) return plan.authority.theta_ddot_rad_s2[i];
    }
    throw Error("no authority profile for '" + id + "'");
  }
};

FleetAuthorityScale fleet_authority_scale(const std::vector<estimator::AuthorityScaleEstimate>& pairs) {
  FleetAuthorityScale out;
  double w_sum = 0.0, ws_sum = 0.0, v_sum = 0.0;
  std::vector<double> s;
  for (const auto& e : pairs) {
    const double v = e.satellite_scale_sigma() * e.satellite_scale_sigma();
    if (!(v > 0.0) || !std::isfinite(e.satellite_scale())) continue;
    w_sum += 1.0 / v;
    ws_sum += e.satellite_scale() / v;
    v_sum += v;
    s.push_back(e.satellite_scale());
  }
  out.pairs = s.size();
  if (s.empty()) return out;
  out.scale = ws_sum / w_sum;
  out.sigma = 1.0 / std::sqrt(w_sum);
  if (s.size() > 1) {
    double ss = 0.0;
    for (double x : s) ss += (x - out.scale) * (x - out.scale);
    out.spread = std::sqrt(std::max(0.0, ss / static_cast<double>(s.size() - 1) - v_sum / static_cast<double>(s.size())));
  }
  return out;
}

/// The authority-scale filter's prior on a pair's free relative acceleration d, as a fraction of the satellite's
/// authority: a 10 % scatter of BC_L (the BC estimator's pooled prior sigma) moves a Dove pair with BC_L / BC_H = 3
/// by 0.1 / (3 - 1) = 5 % of its authority in low drag; twice that as 1 sigma.
constexpr double kFreeAccelPriorFraction = 0.1;
/// The fleet's authority scale counts as measured once its sigma is below this fraction of its prior's (the pairs'
/// priors combined): the data, not the count of pairs, must have narrowed it.
constexpr double kMeasuredScaleFraction = 0.5;

/// The modelled low-drag drift's effect over the plan's first k steps (Eq. 6's zero-order hold).
static PlannedEffect modelled_drift(const SatelliteCommandPlan& p, std::size_t k, double step_s) {
  PlannedEffect d;
  for (std::size_t j = 0; j < k && j < p.drift_theta_ddot_rad_s2.size(); ++j) {
    d.theta_rad += p.drift_theta_ddot_rad_s2[j] * step_s * step_s * (static_cast<double>(k - j) - 0.5);
    d.theta_dot_rad_s += p.drift_theta_ddot_rad_s2[j] * step_s;
  }
  return d;
}
/// commanded_effect_at_model with the plan's modelled drift over the k steps (modelled_drift) given.
static PlannedEffect commanded_effect_at_model(const SatelliteCommandPlan& p, std::size_t k, double elapsed_s,
                                               const PlannedEffect& d, double authority_margin) {
  const double scale = 1.0 / (1.0 - authority_margin);
  return {(p.predicted_theta_rad[k] - p.theta_rad - elapsed_s * p.theta_dot_rad_s - d.theta_rad) * scale + d.theta_rad,
          (p.predicted_theta_dot_rad_s[k] - p.theta_dot_rad_s - d.theta_dot_rad_s) * scale + d.theta_dot_rad_s};
}
PlannedEffect commanded_effect_at_model(const SatelliteCommandPlan& p, std::size_t k, double elapsed_s, double step_s,
                                        double authority_margin) {
  return commanded_effect_at_model(p, k, elapsed_s, modelled_drift(p, k, step_s), authority_margin);
}

double forward_curve_scale(const estimator::AuthorityScaleEstimate& seen, double planning_share) {
  if (!(planning_share > 0.0 && planning_share <= 1.0)) {
    throw InvalidArgument("forward_curve_scale: planning share " + std::to_string(planning_share) + " not in (0, 1]");
  }
  const double low = seen.satellite_scale() - seen.satellite_scale_sigma();
  return std::clamp(low / planning_share, 0.2, 1.0);
}

/// The duty row satellite `id` flew under `plan` (its commands, rows in the order of its non-reference satellites),
/// or nullptr.
static const std::vector<double>* command_row(const PhasingCyclePlan& plan, const std::string& id) {
  std::size_t row = 0;
  for (const auto& s : plan.satellites) {
    if (s.is_reference) continue;
    if (s.id == id) return row < plan.commands.satellites.size() ? &plan.commands.satellites[row] : nullptr;
    ++row;
  }
  return nullptr;
}

/// The planning authority over the model's: less the margin, times the satellite's high-drag availability.
double PhasingController::planning_share(const std::string& id) const {
  const auto share = availability_.find(id);
  return (1.0 - options_.authority_margin) * (share == availability_.end() ? 1.0 : share->second);
}

/// The planning authority: the model's times planning_share.
std::vector<double> PhasingController::planning_authority(const Cycle& c, const std::string& id) const {
  std::vector<double> a = c.model_authority(id);
  const double f = planning_share(id);
  for (double& x : a) x *= f;
  return a;
}

/// Free relative acceleration in low drag (model_low_drag_differential): Eq. 5 with the pair's two low-drag BCs,
/// d_k = theta_ddot_k (1/BC_L,i - 1/BC_L,ref) / (1/BC_H,i - 1/BC_L,i); no margin (it is not a command).
std::vector<double> PhasingController::low_drag_drift(const Cycle& c, const std::string& id) const {
  std::vector<double> d;
  if (!options_.model_low_drag_differential || id == c.plan.reference_id) return d;
  const auto& s = config(id);
  const double ratio = (1.0 / s.bc_low_kg_m2 - 1.0 / config(c.plan.reference_id).bc_low_kg_m2) /
                       (1.0 / s.bc_high_kg_m2 - 1.0 / s.bc_low_kg_m2);
  d = c.model_authority(id);
  for (double& x : d) x *= ratio;
  return d;
}

/// Mean decay of the reference in low drag over the horizon; the others scale with their BC_L, BC_H.
command_gen::DecayRates PhasingController::decay_rates(const Cycle& c, const std::string& id) const {
  const auto& a_ref = c.plan.authority.reference_a_m;
  const double horizon_s = options_.step_s * (a_ref.size() - 1);
  const double ref_dadt_low = horizon_s > 0 ? (a_ref.back() - a_ref.front()) / horizon_s : 0.0;
  const auto& s = config(id);
  command_gen::DecayRates d;
  d.da_dt_low_m_s = std::min(0.0, ref_dadt_low * config(c.plan.reference_id).bc_low_kg_m2 / s.bc_low_kg_m2);
  d.da_dt_high_m_s = d.da_dt_low_m_s * s.bc_low_kg_m2 / s.bc_high_kg_m2;
  return d;
}

// 1. Mean relative state from OD, with the controller's force model, every satellite in low drag over the fit span
//    so that the fit sees the free relative motion (the commanded accelerations enter through Eq. 6).
void PhasingController::estimate_state(Cycle& c) const {
  NumericalTrajectorySource source(fit_propagator_options());
  for (const auto& s : c.od) {
    const auto& cfg = config(s.id);
    astro::ModeBallisticCoefficients bc{cfg.bc_low_kg_m2, cfg.bc_high_kg_m2,
                                        2.0 / (1.0 / cfg.bc_low_kg_m2 + 1.0 / cfg.bc_high_kg_m2)};
    auto force = std::make_shared<astro::ForceModel>(gravity_);
    force->add(std::make_shared<astro::BallisticDragForce>(atmosphere_, bc));
    source.set_force_model(s.id, force);
  }
  estimator::RelativeStateOptions fit = options_.fit;
  const PhasingCyclePlan* previous = c.previous;
  if (previous && previous->status == CycleStatus::kPlanned &&
      std::any_of(c.od.begin(), c.od.end(), [&](const auto& s) { return s.id == previous->reference_id; })) {
    fit.reference_id = previous->reference_id;
  } else if (c.crossing_free_reference) {
    fit.reference_id = c.crossing_free_reference;
  }
  c.plan.estimate = estimator::estimate_relative_state(c.od, c.epoch, source, fit);
  c.plan.reference_id = c.plan.estimate.reference_id;
  const auto ref_od = std::find_if(c.od.begin(), c.od.end(), [&](const auto& s) { return s.id == c.plan.reference_id; });
  const astro::CartesianState ref_now = source.propagate(ref_od->id, ref_od->state, {c.epoch}).front();
  c.reference_mean = astro::cartesian_to_mean_keplerian(ref_now);
  c.same_reference = previous && previous->status == CycleStatus::kPlanned &&
                     previous->reference_id == c.plan.reference_id;
}

// 1b. avoid_crossings, first cycle: the reference with the fewest satellites whose side of it is within the OD
//     noise, then the cheapest crossing-free assignment (allocator::best_crossing_free_reference), from the states
//     relative to the estimator's reference and each satellite's planning authority standing for both roles. True
//     when it differs from the estimate's.
bool PhasingController::choose_crossing_free_reference(Cycle& c) const {
  std::vector<allocator::FleetMember> fleet;
  for (const auto& s : c.plan.estimate.satellites) {
    // Its rate's 1-sigma from its OD noise (the pair filter's measurement model, two equal satellites: / sqrt 2).
    const estimator::OdNoiseModel m = options_.od_noise_of(s.id, s.od_source);
    const double sigma = estimator::measurement_from_od_noise(0.0, 0.0, m, m, c.reference_mean.a_m).sigma_theta_dot_rad_s /
                         std::sqrt(2.0);
    fleet.push_back({s.id, s.theta_rad, s.theta_dot_rad_s,
                     allocator::AuthorityProfile(options_.step_s, planning_authority(c, s.id), "planning authority"),
                     sigma});
  }
  const auto best = allocator::best_crossing_free_reference(fleet, slots_rad_, kCrossingFreeLookaheadS);
  if (!best || *best == c.plan.reference_id) return false;
  c.crossing_free_reference = *best;
  return true;
}

// 2. Control authority over the horizon (Eq. 2-5) for every satellite under control.
void PhasingController::model_authority(Cycle& c) const {
  std::vector<estimator::SatelliteBallistics> ballistics;
  for (const auto& s : c.plan.estimate.satellites) {
    const auto& cfg = config(s.id);
    ballistics.push_back({s.id, cfg.bc_low_kg_m2, cfg.bc_high_kg_m2});
  }
  c.plan.authority = estimator::compute_control_authority(c.reference_mean, config(c.plan.reference_id).bc_low_kg_m2,
                                                          *atmosphere_, ballistics,
                                                          authority_options(options_.horizon_steps));
}

estimator::ControlAuthorityOptions PhasingController::authority_options(int steps) const {
  estimator::ControlAuthorityOptions ca;
  ca.step_s = options_.step_s;
  ca.steps = steps;
  ca.samples_per_orbit = options_.authority_samples_per_orbit;
  ca.floor_altitude_m = options_.lifetime.reentry_altitude_m;
  return ca;
}

double PhasingController::hindcast_q_ref_pa(const astro::MeanKeplerian& reference_mean) const {
  // The reference's BC only sets the modelled decay to the next step, which one step does not use.
  return estimator::compute_control_authority(reference_mean, 1.0, *atmosphere_, {}, authority_options(1))
      .q_ref_pa.front();
}

// 2b. Filter the pairs' states with the model of the commands flown since the previous plan.
void PhasingController::filter_pairs(Cycle& c) const {
  const auto& sf = options_.state_filter;
  const PhasingCyclePlan* previous = c.same_reference ? c.previous : nullptr;
  const double elapsed_s = previous ? c.epoch - previous->epoch : 0.0;
  const auto k = static_cast<std::size_t>(std::max(0.0, std::round(elapsed_s / (previous ? previous->step_s : 1.0))));
  estimator::OdNoiseModel reference_noise;
  for (const auto& s : c.plan.estimate.satellites) {
    if (s.id == c.plan.reference_id) reference_noise = options_.od_noise_of(s.id, s.od_source);
  }
  const double model_r = c.model_authority(c.plan.reference_id).front();  // the authority-scale filter's reference
  for (auto& s : c.plan.estimate.satellites) {
    if (s.id == c.plan.reference_id) continue;
    // The OD states' noise and the fit's own leftover of the short-period motion (with_fit_sigmas).
    const estimator::PairMeasurement z = estimator::with_fit_sigmas(
        estimator::measurement_from_od_noise(s.theta_rad, s.theta_dot_rad_s, options_.od_noise_of(s.id, s.od_source),
                                             reference_noise, c.reference_mean.a_m),
        s.theta_sigma_rad, s.theta_dot_sigma_rad_s);
    estimator::PairEstimate e = estimator::initial_estimate(z);
    std::optional<estimator::AuthorityScaleEstimate> seen;
    const double model_a = c.model_authority(s.id).front();
    const SatelliteCommandPlan* p = previous ? previous->find(s.id) : nullptr;
    if (p && p->filtered && k < p->predicted_theta_rad.size() && k < p->predicted_theta_dot_rad_s.size() &&
        std::abs(elapsed_s - static_cast<double>(k) * previous->step_s) < 1.0) {
      const double ds = previous->step_s;
      const PlannedEffect drift = modelled_drift(*p, k, ds);  // the pair filter's and the authority-scale filter's
      const PlannedEffect ce = commanded_effect_at_model(*p, k, elapsed_s, drift, options_.authority_margin);
      estimator::PairProcessModel m;
      m.interval_s = elapsed_s;
      m.commanded_theta_rad = ce.theta_rad;
      m.commanded_theta_dot_rad_s = ce.theta_dot_rad_s;
      m.authority_uncertainty = sf.authority_uncertainty;
      m.accel_sigma_rad_s2 = sf.accel_sigma_fraction * model_a;
      e = estimator::filter_pair(*p->filtered, m, z);
      if (p->authority_scale) {
        // The satellite's and the reference's commands over the interval, each at the model's authority the scales
        // refer to: Eq. 6's effect of a duty u_j held over step j on the state at step k (zero-order hold),
        // dtheta = a u_j dt^2 (k - j - 1/2), dtheta_dot = a u_j dt.
        const std::vector<double>* u_sat = command_row(*previous, s.id);
        const std::vector<double>& u_ref = previous->commands.reference;
        if (u_sat && u_sat->size() >= k && u_ref.size() >= k) {
          const auto& prior = *p->authority_scale;
          estimator::AuthorityScaleProcess sm;
          sm.interval_s = elapsed_s;
          for (std::size_t j = 0; j < k; ++j) {
            const double lever = ds * ds * (static_cast<double>(k - j) - 0.5);
            sm.satellite_theta_rad += prior.satellite_authority_rad_s2 * (*u_sat)[j] * lever;
            sm.satellite_theta_dot_rad_s += prior.satellite_authority_rad_s2 * (*u_sat)[j] * ds;
            sm.reference_theta_rad += prior.reference_authority_rad_s2 * u_ref[j] * lever;
            sm.reference_theta_dot_rad_s += prior.reference_authority_rad_s2 * u_ref[j] * ds;
          }
          sm.drift_theta_rad = drift.theta_rad;
          sm.drift_theta_dot_rad_s = drift.theta_dot_rad_s;
          sm.accel_sigma_rad_s2 = m.accel_sigma_rad_s2;
          sm.scale_walk_sigma_per_day = sf.authority_scale_walk_per_day;
          sm.fluctuation_sigma = sf.authority_uncertainty;
          seen = estimator::filter_authority_scale(prior, sm, z);
        }
      }
    }
    // The authority the closed loop sees (estimator/authority_scale_filter.hpp), carried to this cycle's BCs.
    const auto inverse_bc_delta = [&](const std::string& id) {
      const auto& cfg = config(id);
      return 1.0 / cfg.bc_high_kg_m2 - 1.0 / cfg.bc_low_kg_m2;
    };
    const double delta_sat = inverse_bc_delta(s.id), delta_ref = inverse_bc_delta(c.plan.reference_id);
    if (!seen) {
      estimator::AuthorityScalePriors priors;
      priors.scale_sigma = sf.authority_uncertainty;
      priors.free_accel_sigma_rad_s2 = kFreeAccelPriorFraction * model_a;
      seen = estimator::initial_authority_scale(z, priors);
      seen->satellite_inverse_bc_delta_m2_kg = delta_sat;
      seen->reference_inverse_bc_delta_m2_kg = delta_ref;
    } else if (delta_sat > 0.0 && delta_ref > 0.0) {
      seen = estimator::rescale(*seen, delta_sat, delta_ref);
    }
    seen->satellite_authority_rad_s2 = model_a;
    seen->reference_authority_rad_s2 = model_r;
    c.authority_scale[s.id] = *seen;
    s.theta_rad = estimator::wrap_to_two_pi(e.theta_rad);
    s.theta_dot_rad_s = e.theta_dot_rad_s;
    e.theta_rad = s.theta_rad;
    c.filtered[s.id] = e;
  }
  std::vector<estimator::AuthorityScaleEstimate> scales;
  for (const auto& [id, e] : c.authority_scale) scales.push_back(e);
  c.fleet_scale = fleet_authority_scale(scales);
}

// 3. Slot allocation (exact by default) with hysteresis against the previous assignment.
void PhasingController::allocate_slots(Cycle& c, std::mt19937_64& rng) const {
  allocator::AllocationProblem& problem = c.allocation;
  problem.slots_rad = slots_rad_;
  problem.profile_step_s = options_.step_s;
  problem.reference = {c.plan.reference_id, 0.0, planning_authority(c, c.plan.reference_id)};
  // switching_feedback: the reference flies the base duty d0, so a pair's two accelerations are a_i - d0 r
  // (forward, its own high drag) and d0 r (backward): the flip-flop costs of the law (command_gen/
  // switching_feedback.hpp), with the reference's profile standing for the backward one, both scaled by the
  // law's curve factor - the turn of each slot is then chosen with the room the law's early braking needs.
  const bool feedback = options_.method == PlanningMethod::kSwitchingFeedback;
  const double d0 = options_.commands.feedback.reference_duty;
  const double curve = options_.commands.feedback.curve_factor;
  for (const auto& s : c.plan.estimate.satellites) {
    if (s.id == c.plan.reference_id) continue;
    c.non_reference.push_back(s.id);
    std::vector<double> a = planning_authority(c, s.id);
    if (feedback) {
      const auto& r = problem.reference.theta_ddot_profile_rad_s2;
      for (std::size_t k = 0; k < a.size(); ++k) a[k] = curve * std::max(0.05 * a[k], a[k] - d0 * r[std::min(k, r.size() - 1)]);
    }
    // avoid_crossings: each satellite keeps the side of the reference its slot was first assigned on.
    int side = 0;
    if (const SatelliteCommandPlan* p = c.same_reference ? c.previous->find(s.id) : nullptr;
        p && !p->is_reference && std::isfinite(p->target_theta_rad)) {
      const double target_x = estimator::wrap_to_pi(p->theta_rad) + (p->target_theta_rad - p->theta_rad);
      side = target_x > 0.0 ? 1 : -1;
    }
    problem.satellites.push_back({s.id, s.theta_rad, s.theta_dot_rad_s, 0.0, std::move(a), side});
  }
  if (feedback) {
    for (double& x : problem.reference.theta_ddot_profile_rad_s2) x *= curve * d0;
  }
  allocator::AllocationOptions alloc_opt = options_.allocation;
  alloc_opt.crossing_free = options_.avoid_crossings;
  alloc_opt.crossing_free_lookahead_s = kCrossingFreeLookaheadS;
  // avoid_crossings: no hysteresis - the crossing-free assignment follows the order as the estimates firm up (the
  // first days' rates of a deployment cluster are within the OD noise of each other), and it is unique.
  if (c.same_reference && !options_.avoid_crossings) {
    for (const auto& s : c.previous->satellites) {
      if (!s.is_reference && std::find(c.non_reference.begin(), c.non_reference.end(), s.id) != c.non_reference.end()) {
        alloc_opt.hysteresis.previous.push_back({s.id, s.slot_index});
      }
    }
  }
  c.plan.allocation = allocator::allocate(problem, alloc_opt, rng);
  if (c.plan.allocation.status == allocator::AllocationStatus::kInfeasible) {
    throw Error("slot allocation infeasible: some satellite can reach no free slot");
  }
  c.plan.nominal_lower_bound_s = c.plan.allocation.new_max_phasing_time_s;
  if (!options_.nominal_bound) {
    c.plan.nominal_lower_bound_s = std::numeric_limits<double>::quiet_NaN();
  } else if (options_.authority_margin > 0.0 || alloc_opt.reference_time_weight > 0.0 || alloc_opt.crossing_free) {
    // The bound with the model as it is (no margin, no hysteresis, Planet's flip-flop costs, crossings allowed):
    // what an ideal controller could do.
    allocator::AllocationProblem nominal = problem;
    nominal.reference.theta_ddot_profile_rad_s2 = c.model_authority(c.plan.reference_id);
    for (auto& s : nominal.satellites) s.theta_ddot_profile_rad_s2 = c.model_authority(s.id);
    allocator::AllocationOptions nominal_opt = options_.allocation;
    nominal_opt.hysteresis.previous.clear();
    nominal_opt.reference_time_weight = 0.0;
    c.plan.nominal_lower_bound_s = allocator::allocate(nominal, nominal_opt, rng).new_max_phasing_time_s;
  }
}

// 4a. feedback_anchor: the previous plan's anchor at this epoch (same reference, whole steps since, within its
//     memory), corrected by the fleet's common motion against that plan; else the one that minimises the
//     bottleneck of this problem with the law's accelerations (the allocator's: times the curve factor) at the
//     first step. The anchor is carried only while the targets it was chosen for hold (targets_held: every
//     satellite of the previous plan keeps its slot and turn, keep_target_turn); a new target - a slot changed, a
//     turn re-chosen or released - chooses it again, since the anchor that balanced the old targets' bottleneck
//     steers the whole fleet towards them (a fleet whose first turns were chosen on rates within kilometre-level
//     OD noise, 8 turns back, carried that anchor and flew every satellite, the reference too, at high drag for
//     200 days: docs/HISTORY.md, session 17). A satellite joining the fleet keeps the anchor (flock3p's
//     commissioning: re-chosen on every join it did worse, session 16).
//     The correction: the plan moved the anchor with the modelled authorities, and a reference whose true
//     authority differs (flock2p: 40 % below) would drag every other pair with the difference, (r_model - r_true)
//     u_ref, as a common acceleration the law fights with its own authority (an anchor carried uncorrected
//     overshot slots by 11 deg). Each satellite's innovation - its state now less the plan's prediction for now,
//     the reference's 0 among them - is taken out of the anchor as the fleet's mean, so that the fleet's mean state
//     in the anchor frame is the one the plan predicted and the model's errors show only in the pairs' differences.
command_gen::FeedbackAnchor PhasingController::anchor_of(const Cycle& c, const command_gen::CommandGenOptions& cg,
                                                          bool targets_held, bool* carried) const {
  const command_gen::PhasingProblem& pp = c.commands;
  if (carried) *carried = false;
  if (const PhasingCyclePlan* p = c.same_reference && targets_held ? c.previous : nullptr; p) {
    const double elapsed_s = c.epoch - p->epoch;
    const auto k = static_cast<std::size_t>(std::max(0.0, std::round(elapsed_s / p->step_s)));
    if (k < p->anchor_error_rad.size() && k < p->anchor_rate_rad_s.size() &&
        std::abs(elapsed_s - static_cast<double>(k) * p->step_s) < 1.0) {
      double d_theta = 0.0, d_rate = 0.0;
      std::size_t members = 1;  // the reference, whose innovation is 0
      for (const auto& s : pp.satellites) {
        const SatelliteCommandPlan* q = p->find(s.id);
        if (!q || q->is_reference || k >= q->predicted_theta_rad.size() || k >= q->predicted_theta_dot_rad_s.size()) {
          continue;
        }
        d_theta += std::remainder(s.theta_rad - q->predicted_theta_rad[k], astro::constants::kTwoPi);
        d_rate += s.theta_dot_rad_s - q->predicted_theta_dot_rad_s[k];
        ++members;
      }
      const double n = static_cast<double>(members);
      if (carried) *carried = true;
      return {p->anchor_error_rad[k] - d_theta / n, p->anchor_rate_rad_s[k] - d_rate / n};
    }
  }
  const AnchorProblem ap = anchor_problem(pp, cg.feedback);
  return command_gen::choose_feedback_anchor(ap.x, ap.targets, ap.pairs, ap.reference);
}

// 4c. A fresh anchor and the targets' whole turns, chosen together. The allocator chose each target's turn in the
//     reference's frame (the reference at its base duty, the pair with the law's accelerations); the anchor's
//     min-max then moves the frame over those fixed targets, and where the fleet has a group drifting fast against
//     the reference the optimum can lie whole turns away: flock3p's second group, -3 to -5 deg/day with turns 2-5
//     back, drew the anchor to -660 deg at +1.6 deg/day during commissioning, where the reference was 1.8 turns
//     behind its own slot and flew full high drag to chase it - widening the gap it was meant to close - and the
//     first group had to stop from +1.6 to +3 deg/day on the weakest acceleration, c d0 r (docs/HISTORY.md,
//     session 19). So a fresh anchor is chosen again with every target's turn free
//     (command_gen::choose_feedback_anchor_and_turns: the same min-max, each term at the turn it reaches first), and
//     taken with those turns when that lowers the min-max; each slot stays the allocator's.
// A carried anchor and a target the allocator chose afresh (a satellite joining the fleet, or one that changed slot):
// the allocator chose its turn in the reference's frame, and the carried frame can be turns away from it (flock3p's
// commissioning carried an anchor at -660 deg and +1.6 deg/day, and a joining satellite drifting at -4.2 deg/day got
// a target 800 deg out in it, more than two turns beyond where it could stop); the turn is taken again in the frame.
void PhasingController::wrap_new_targets_to_anchor(Cycle& c, const command_gen::CommandGenOptions& cg,
                                                   const std::vector<bool>& kept) const {
  command_gen::PhasingProblem& pp = c.commands;
  if (!pp.anchor || pp.reference.theta_ddot_rad_s2.empty()) return;
  const AnchorProblem ap = anchor_problem(pp, cg.feedback);
  for (std::size_t i = 0; i < pp.satellites.size(); ++i) {
    const command_gen::PairAuthority& pa = ap.pairs[i];
    if (kept[i] || !(pa.forward_rad_s2 > 0.0) || !(pa.backward_rad_s2 > 0.0)) continue;
    pp.satellites[i].target_theta_rad = command_gen::turn_reached_first(ap.x[i], ap.targets[i], *pp.anchor, pa);
  }
}

void PhasingController::settle_anchor_frame(Cycle& c, const command_gen::CommandGenOptions& cg) const {
  command_gen::PhasingProblem& pp = c.commands;
  if (!pp.anchor || pp.satellites.empty() || pp.reference.theta_ddot_rad_s2.empty()) return;
  const AnchorProblem ap = anchor_problem(pp, cg.feedback);
  if (!(ap.reference.forward_rad_s2 > 0.0) || !(ap.reference.backward_rad_s2 > 0.0)) return;
  const double fixed = command_gen::anchor_bottleneck_s(ap.x, ap.targets, ap.pairs, ap.reference, *pp.anchor);
  std::vector<double> turned = ap.targets;
  const command_gen::FeedbackAnchor joint =
      command_gen::choose_feedback_anchor_and_turns(ap.x, turned, ap.pairs, ap.reference);
  if (!(command_gen::anchor_bottleneck_s(ap.x, turned, ap.pairs, ap.reference, joint) < fixed * (1.0 - 1e-9))) return;
  pp.anchor = joint;
  for (std::size_t i = 0; i < turned.size(); ++i) pp.satellites[i].target_theta_rad = turned[i];
}

// 4b. The settled turn (keep_target_turn, turn_is_settled): the previous cycle chose its target's turn on its rate estimate; that choice
//     is a decision worth holding only if the rate's uncertainty then could not have moved it. The law brakes a
//     pair from rate v with its braking acceleration b (forward when v < 0, backward when v > 0, times the curve
//     factor: PairAuthority), so it stops at theta + v |v| / (2 b(v)). Over the previous filter's 2-sigma rate
//     interval the stopping point moves by
//         spread = s(v + 2 sigma_v) - s(v - 2 sigma_v),   s(v) = v |v| / (2 b(v)),
//     and the turn is settled when spread < pi: within half a turn every rate of the interval leads to the same or
//     an adjacent turn (targets are a turn apart). A settled turn is then held whatever the allocator says later
//     (the hysteresis keep_target_turn is for); an unsettled one is left to the allocator, on the filter's better
//     estimate. Why: a fleet's first OD under kilometre-level noise gave rates of -4.2 and -0.9 deg/day to
//     satellites at rest; the turns chosen on them were 8 and 1 turns back, and kept, the satellites flew away from
//     their slots for the rest of the run (docs/HISTORY.md, session 16). The filter's covariance is the
//     controller's own knowledge of that noise (state_filter: od_*_sigma). Without a filter (no covariance) every
//     turn counts as settled, as before. (Tried and not kept: the turn the law's two-satellite optimum reaches first
//     compared at both ends of the interval - near-ties of fast pairs flickered, each flicker re-chose the fleet's
//     anchor, and flock2p seed 2017 ended 133 deg off: docs/HISTORY.md, session 17.)
// 4. The command problem: each pair from its estimated state to its slot's target, with the planning authority,
//    decay and modelled drift; keep_target_turn and release_unreachable_turn choose the target's whole turn.
std::vector<int> PhasingController::command_problem(Cycle& c, const command_gen::CommandGenOptions& cg,
                                                    const std::mt19937_64& rng) const {
  command_gen::PhasingProblem& pp = c.commands;
  const auto& sats = c.allocation.satellites;
  pp.reference = {c.plan.reference_id, planning_authority(c, c.plan.reference_id), decay_rates(c, c.plan.reference_id)};
  std::vector<bool> kept(sats.size(), false);
  std::vector<int> releases(sats.size(), 0);
  for (std::size_t i = 0; i < sats.size(); ++i) {
    const auto& a = c.plan.allocation.assignments[i];
    double target = a.target_theta_rad;
    // keep_target_turn: the same slot keeps the same point of the unwrapped relative angle, T = slot + 2 pi k with
    // the previous cycle's k; theta is reported wrapped, so the new target is theta + (T_prev - theta_prev) - delta
    // with delta the wrapped motion since (|delta| < pi: a day's drift is a few degrees).
    const SatelliteCommandPlan* p = c.previous ? c.previous->find(a.satellite_id) : nullptr;
    // A satellite's releases are counted over the campaign, whatever happened to its slot or the reference.
    if (p) releases[i] = p->turn_releases;
    std::vector<double> authority = planning_authority(c, sats[i].id);
    std::vector<double> drift = low_drag_drift(c, sats[i].id);
    // (a previous plan restored without its target has NaN there: not kept; a turn chosen on a rate the filter
    // did not know yet is not kept either: 4b; without a filter's covariance every turn counts as settled)
    auto settled = [&] {
      const auto& r = pp.reference.theta_ddot_rad_s2;
      if (!p->filtered || authority.empty() || r.empty()) return true;
      return turn_is_settled(p->filtered->theta_dot_rad_s, std::sqrt(std::max(0.0, p->filtered->p_vv)),
                             law_authority(authority.front(), r.front(), drift.empty() ? 0.0 : drift.front(), cg.feedback));
    };
    if (options_.keep_target_turn && c.same_reference && p && !p->is_reference && p->slot_index == a.slot_index &&
        std::isfinite(p->target_theta_rad) && settled()) {
      const double delta = std::remainder(sats[i].theta_rad - p->theta_rad, astro::constants::kTwoPi);
      target = sats[i].theta_rad + (p->target_theta_rad - p->theta_rad) - delta;
      kept[i] = true;
    }
    pp.satellites.push_back({sats[i].id, sats[i].theta_rad, sats[i].theta_dot_rad_s, target, std::move(authority),
                             decay_rates(c, sats[i].id), std::move(drift)});
  }
  const bool anchored =
      options_.method == PlanningMethod::kSwitchingFeedback && options_.feedback_anchor && !options_.avoid_crossings;
  // (without keep_target_turn every turn is the allocator's each cycle and the anchor is carried as before)
  bool targets_held = true;
  for (std::size_t i = 0; options_.keep_target_turn && i < sats.size(); ++i) {
    if (!kept[i] && c.previous && c.previous->find(sats[i].id)) targets_held = false;
  }
  if (anchored) {
    bool carried = false;
    pp.anchor = anchor_of(c, cg, targets_held, &carried);
    if (carried) {
      wrap_new_targets_to_anchor(c, cg, kept);
    } else {
      settle_anchor_frame(c, cg);
    }
  }
  // (avoid_crossings: no release - a turn further passes every satellite on the way)
  if (options_.method == PlanningMethod::kSwitchingFeedback && options_.release_unreachable_turn &&
      !options_.avoid_crossings) {
    std::vector<std::vector<double>> estimated(pp.satellites.size());
    for (std::size_t i = 0; i < pp.satellites.size(); ++i) estimated[i] = c.model_authority(pp.satellites[i].id);
    const std::size_t moved =
        release_unreachable_turns(pp, kept, releases, options_.max_turn_releases, c.model_authority(c.plan.reference_id),
                                  estimated, cg, options_.turn_release_gain_s, rng);
    if (anchored && moved > 0) {
      pp.anchor = anchor_of(c, cg, false);
      settle_anchor_frame(c, cg);
    }
  }
  // The braking curve never assumes more forward authority than the closed loop has measured for the satellite: the
  // lower 1-sigma bound of its authority scale (estimator/authority_scale_filter.hpp; true over modelled, from the
  // duties commanded) against the planning share. A satellite that has not flown high drag yet has the prior's sigma.
  if (options_.method == PlanningMethod::kSwitchingFeedback && !c.authority_scale.empty()) {
    pp.forward_curve_scale.assign(pp.satellites.size(), 1.0);
    for (std::size_t i = 0; i < pp.satellites.size(); ++i) {
      const auto it = c.authority_scale.find(pp.satellites[i].id);
      if (it != c.authority_scale.end()) {
        pp.forward_curve_scale[i] = forward_curve_scale(it->second, planning_share(pp.satellites[i].id));
      }
    }
  }
  // The rollout for the prediction: the law flown on the authority the closed loop sees, over the planning one -
  // once the fleet's scale is measured (its sigma below half that of its pairs' priors combined, u / sqrt(n);
  // before, the plan's own arrivals stand).
  if (options_.method == PlanningMethod::kSwitchingFeedback && c.fleet_scale.pairs > 0 &&
      c.fleet_scale.sigma < kMeasuredScaleFraction * options_.state_filter.authority_uncertainty /
                                std::sqrt(static_cast<double>(c.fleet_scale.pairs))) {
    pp.flown_authority_scale = std::clamp(c.fleet_scale.scale / (1.0 - options_.authority_margin), 0.2, 3.0);
  }
  return releases;
}

// 5. The plan per satellite: windows at UTC epochs, predictions, slot, the filter's memory.
void PhasingController::fill_plan(Cycle& c, const std::vector<int>& releases) const {
  PhasingCyclePlan& plan = c.plan;
  const command_gen::PhasingPlan& cmd = c.generated;
  plan.command_status = cmd.status;
  plan.fleet_phasing_time_s = cmd.fleet_phasing_time_s;
  plan.lower_bound_s = cmd.lower_bound_s;
  plan.seed = cmd.seed;
  plan.phasing_steps = cmd.phasing_steps;
  plan.commands = cmd.commands;
  for (const command_gen::PairState& x : cmd.anchor_track) {
    plan.anchor_error_rad.push_back(x.theta_rad);
    plan.anchor_rate_rad_s.push_back(x.theta_dot_rad_s);
  }
  const double a = c.reference_mean.a_m;
  const double period = astro::constants::kTwoPi * std::sqrt(a * a * a / astro::constants::kMuEarth);
  auto fill = [&](const command_gen::SatellitePlan& sp, bool is_ref) {
    SatelliteCommandPlan out;
    out.id = sp.id;
    out.is_reference = is_ref;
    out.target_theta_rad = sp.target_theta_rad;
    out.phasing_time_s = sp.phasing_time_s;
    out.closed_loop_time_s = sp.closed_loop_time_s;
    out.flip_flop_time_s = sp.flip_flop_time_s;
    out.altitude_lost_m = sp.decay.altitude_lost_m;
    out.schedule = to_schedule(sp.windows, c.epoch, period / options_.partial_duty_pulses_per_orbit);
    out.predicted_theta_rad = sp.theta_rad;
    out.predicted_theta_dot_rad_s = sp.theta_dot_rad_s;
    return out;
  };
  plan.satellites.push_back(fill(cmd.reference, true));
  for (std::size_t i = 0; i < cmd.satellites.size(); ++i) {
    SatelliteCommandPlan s = fill(cmd.satellites[i], false);
    s.slot_index = plan.allocation.assignments[i].slot_index;
    s.slot_rad = plan.allocation.assignments[i].slot_rad;
    s.theta_rad = c.allocation.satellites[i].theta_rad;
    s.theta_dot_rad_s = c.allocation.satellites[i].theta_dot_rad_s;
    s.drift_theta_ddot_rad_s2 = c.commands.satellites[i].drift_theta_ddot_rad_s2;
    s.turn_releases = releases[i];
    if (const auto f = c.filtered.find(s.id); f != c.filtered.end()) s.filtered = f->second;
    if (const auto f = c.authority_scale.find(s.id); f != c.authority_scale.end()) s.authority_scale = f->second;
    plan.satellites.push_back(std::move(s));
  }
  plan.authority_scale = c.fleet_scale;
  plan.status = CycleStatus::kPlanned;
  plan.message = "command generator: ";
  plan.message += cmd.status == command_gen::PlanStatus::kConverged ? "converged" : "best effort (not converged)";
  if (plan.authority.reentry_step >= 0) {
    char note[200];
    std::snprintf(note, sizeof note,
                  "; the reference's modelled orbit reaches the re-entry altitude (%.0f km) on day %.0f of the horizon: "
                  "its authority is held at its last value beyond",
                  options_.lifetime.reentry_altitude_m / 1e3, plan.authority.reentry_step * options_.step_s / 86400.0);
    plan.message += note;
  }
  // Honest predictions (issue 21): the interval, and the lifetimes against it.
  try {
    plan.prediction = predict_plan(plan, c.commands, c.filtered, slots_rad_, options_);
  } catch (const std::exception& e) {  // a prediction never fails the cycle: it says so, at the cap
    plan.prediction = {};
    plan.prediction.status = PredictionStatus::kUnreachable;
    plan.prediction.message = std::string("no prediction: ") + e.what();
    plan.prediction.cap_s = options_.prediction.cap_horizons * options_.horizon_steps * options_.step_s;
    plan.prediction.p10_s = plan.prediction.p50_s = plan.prediction.p90_s = plan.prediction.nominal_s =
        plan.prediction.cap_s;
  }
  predict_lifetimes(plan, c.commands, options_.lifetime);
  if (plan.prediction.samples > 0) {
    try {
      plan.duty_trade = trade_duties(plan, c.commands, c.filtered, slots_rad_, options_);
    } catch (const std::exception&) {  // the trade is advice: without it the cycle's plan stands
      plan.duty_trade.clear();
    }
  }
  char buf[256];
  std::snprintf(buf, sizeof buf, "; predicted phasing time P10/P50/P90 %.1f / %.1f / %.1f days (%s)",
                plan.prediction.p10_s / 86400.0, plan.prediction.p50_s / 86400.0, plan.prediction.p90_s / 86400.0,
                to_string(plan.prediction.status));
  plan.message += buf;
  if (plan.reentry_warning) {
    std::snprintf(buf, sizeof buf,
                  "; re-entry warning: '%s' reaches %.0f km in %.1f days at its planned duty, before the fleet's P90 "
                  "phasing time of %.1f days",
                  plan.earliest_reentry_id.c_str(), options_.lifetime.reentry_altitude_m / 1e3,
                  plan.earliest_reentry_s / 86400.0, plan.prediction.p90_s / 86400.0);
    plan.message += buf;
    // The trade's fastest option that phases before any re-entry, if one does.
    const DutyTradeOption* best = nullptr;
    for (const auto& o : plan.duty_trade) {
      if (!o.reentry_before_phasing && (!best || o.p90_s < best->p90_s)) best = &o;
    }
    if (best) {
      std::snprintf(buf, sizeof buf,
                    "; with reference_duty %.2f: P50 %.1f days, %.1f km lost, earliest re-entry in %.1f days",
                    best->reference_duty, best->p50_s / 86400.0, best->altitude_loss_m / 1e3,
                    best->earliest_reentry_s / 86400.0);
      plan.message += buf;
    }
  }
}

PhasingCyclePlan PhasingController::run_cycle(const astro::Epoch& epoch, const std::vector<estimator::SatelliteOd>& od,
                                              const PhasingCyclePlan* previous, std::mt19937_64& rng) const {
  PhasingCyclePlan plan;
  plan.epoch = epoch;
  plan.step_s = options_.step_s;
  try {
    if (od.size() < 2) throw InvalidArgument("fewer than two satellites with OD under control");
    for (const auto& s : od) {
      const double age = epoch - s.state.epoch;
      if (age > options_.max_od_age_s) {
        plan.status = CycleStatus::kRefusedStale;
        plan.message = "OD of '" + s.id + "' is " + std::to_string(age / 3600.0) + " h old (limit " +
                       std::to_string(options_.max_od_age_s / 3600.0) + " h): no new commands";
        return plan;
      }
    }
    Cycle c{epoch, od, previous, plan, {}, false, {}, {}, {}, {}, {}, {}, {}, {}};
    estimate_state(c);
    model_authority(c);
    if (options_.avoid_crossings && !previous && choose_crossing_free_reference(c)) {
      c.plan.authority = {};
      estimate_state(c);
      model_authority(c);
    }
    if (options_.state_filter.enabled) filter_pairs(c);
    allocate_slots(c, rng);
    command_gen::CommandGenOptions cg = options_.commands;
    cg.step_s = options_.step_s;
    cg.horizon_steps = static_cast<std::size_t>(options_.horizon_steps);
    if (options_.avoid_crossings) cg.feedback.keep_order_gap_rad = options_.crossing_gap_m / c.reference_mean.a_m;
    const std::vector<int> releases = command_problem(c, cg, rng);
    // Part of the fleet not under control yet (commissioning): its satellites feel the reference's high drag and
    // cannot answer it, so the reference holds low drag whenever the others can do without it.
    cg.hold_reference = options_.commands.hold_reference || od.size() < satellites_.size();
    if (previous) {
      if (auto prev = shifted_commands(*previous, epoch, plan.reference_id, c.non_reference, options_.step_s)) {
        cg.initial = command_gen::InitialSchedule::kPreviousPlan;
        cg.previous = std::move(*prev);
      }
    }
    c.generated = command_gen::generate_phasing_plan(c.commands, cg, rng);
    fill_plan(c, releases);
  } catch (const std::exception& e) {
    plan.status = CycleStatus::kFailed;
    plan.message = e.what();
  }
  return plan;
}

}  // namespace dragfleet::controller
