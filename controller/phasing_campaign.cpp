#include "controller/phasing_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::controller {

namespace {

constexpr double kMu = astro::constants::kMuEarth;

// SplitMix64 finaliser (Steele, Lea & Flood 2014): a well-mixed 64-bit hash step.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// The fleet's prior for the BC estimator: the satellites' common prior, or the mean in 1/BC when they differ.
std::pair<double, double> fleet_prior(const std::vector<PhasingSatelliteConfig>& fleet) {
  const bool equal = std::all_of(fleet.begin(), fleet.end(), [&](const auto& s) {
    return s.bc_low_kg_m2 == fleet.front().bc_low_kg_m2 && s.bc_high_kg_m2 == fleet.front().bc_high_kg_m2;
  });
  if (equal) return {fleet.front().bc_low_kg_m2, fleet.front().bc_high_kg_m2};
  double xl = 0.0, xh = 0.0;
  for (const auto& s : fleet) xl += 1.0 / s.bc_low_kg_m2, xh += 1.0 / s.bc_high_kg_m2;
  const auto n = static_cast<double>(fleet.size());
  return {n / xl, n / xh};
}

/// The windows of `schedule` that end after `after` and start before `before` (either bound optional).
HighDragSchedule windows_between(const HighDragSchedule& schedule, std::optional<astro::Epoch> after,
                                 std::optional<astro::Epoch> before) {
  std::vector<DragWindow> kept;
  for (const auto& w : schedule.windows()) {
    if ((!after || w.end > *after) && (!before || w.start < *before)) kept.push_back(w);
  }
  return HighDragSchedule(std::move(kept), schedule.duty_period_s());
}

}  // namespace

void PhasingCampaignOptions::finalise() {
  if (!(slot_tolerance_rad > 0.0) || !(rate_tolerance_rad_s > 0.0)) {
    throw InvalidArgument("campaign: slot and rate tolerances must be > 0");
  }
  if (bc_window_arcs < 2) throw InvalidArgument("campaign: bc_window_days must be >= 2");
  close_approach.validate();
  uplink.validate();
  blackouts.validate();
  if (!(bc_prior_relative_sigma > 0.0 && bc_prior_relative_sigma < 10.0)) {
    throw InvalidArgument("campaign: bc_prior_relative_sigma must be in (0, 10)");
  }
  if (!(od_position_sigma_m >= 0.0 && od_position_sigma_m < 1e5) ||
      !(od_velocity_sigma_m_s >= 0.0 && od_velocity_sigma_m_s < 1e2)) {
    throw InvalidArgument("campaign: OD sigmas must be finite and >= 0");
  }
  // Station keeping holds each satellite inside half the phasing tolerances (the box of Planet's station keeping).
  controller.commands.station_keeping.box_half_width_rad = 0.5 * slot_tolerance_rad;
  controller.commands.station_keeping.box_rate_rad_s = 0.5 * rate_tolerance_rad_s;
  controller.state_filter.od_position_sigma_m = od_position_sigma_m;
  controller.state_filter.od_velocity_sigma_m_s = od_velocity_sigma_m_s;
  controller.crossing_gap_m = 2.0 * close_approach.approach.threshold_m;
  // The switching feedback's linear zone from the tolerance (SwitchingFeedbackOptions::approach_distance_rad),
  // unless a fixed time constant was asked for.
  controller.commands.feedback.approach_distance_rad = feedback_approach_fixed ? 0.0 : slot_tolerance_rad;
  controller.validate();
}

PhasingCyclePlan memory_of(const PhasingCyclePlan& plan) {
  PhasingCyclePlan m;
  m.epoch = plan.epoch;
  m.status = plan.status;
  m.reference_id = plan.reference_id;
  m.step_s = plan.step_s;
  m.phasing_steps = plan.phasing_steps;
  m.commands = plan.commands;
  const auto head = [](const std::vector<double>& v) {
    return std::vector<double>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(v.size(), kFilterMemorySteps + 1)));
  };
  m.anchor_error_rad = head(plan.anchor_error_rad);
  m.anchor_rate_rad_s = head(plan.anchor_rate_rad_s);
  for (const auto& s : plan.satellites) {
    SatelliteCommandPlan k;
    k.id = s.id;
    k.is_reference = s.is_reference;
    k.slot_index = s.slot_index;
    k.slot_rad = s.slot_rad;
    k.theta_rad = s.theta_rad;
    k.theta_dot_rad_s = s.theta_dot_rad_s;
    k.target_theta_rad = s.target_theta_rad;
    k.turn_releases = s.turn_releases;
    k.filtered = s.filtered;
    k.authority_scale = s.authority_scale;
    if (s.filtered) {  // the filter's prediction: only read with a filtered state, at the elapsed step
      k.predicted_theta_rad = head(s.predicted_theta_rad);
      k.predicted_theta_dot_rad_s = head(s.predicted_theta_dot_rad_s);
    }
    k.drift_theta_ddot_rad_s2 = head(s.drift_theta_ddot_rad_s2);
    m.satellites.push_back(std::move(k));
  }
  return m;
}

std::uint64_t cycle_seed(std::uint64_t campaign_seed, const astro::Epoch& epoch) {
  const auto ns = static_cast<std::uint64_t>(epoch.tai_whole_seconds()) * 1'000'000'000ull +
                  static_cast<std::uint64_t>(std::llround(epoch.tai_fraction_seconds() * 1e9));
  return mix(mix(campaign_seed) ^ ns);
}

static PhasingCampaignOptions finalised(PhasingCampaignOptions options) {
  options.finalise();
  return options;
}

PhasingCampaign::PhasingCampaign(std::vector<PhasingSatelliteConfig> fleet, std::vector<double> slots_rad,
                                 std::shared_ptr<const astro::Atmosphere> atmosphere, PhasingCampaignOptions options,
                                 PhasingCampaignState state)
    : fleet_(std::move(fleet)),
      options_(finalised(std::move(options))),
      state_(std::move(state)),
      // Validates the fleet (at least two satellites, BC_L > BC_H > 0), the slots and the atmosphere.
      controller_(ballistics(), std::move(slots_rad), std::move(atmosphere), options_.controller) {
  if (options_.uplink.enabled && options_.uplink.stations.empty()) {
    throw InvalidArgument("campaign: uplink_at_contacts needs the deployment's ground stations, none given");
  }
  if (options_.blackouts.near_contact_s > 0.0 && options_.uplink.stations.empty()) {
    throw InvalidArgument("campaign: no_high_drag_near_contact_min needs the deployment's ground stations, none given");
  }
}

std::vector<PhasingSatelliteConfig> PhasingCampaign::ballistics() const {
  std::vector<PhasingSatelliteConfig> out = fleet_;
  for (auto& s : out) {
    if (const auto it = state_.ballistics.find(s.id); it != state_.ballistics.end()) s = it->second;
  }
  return out;
}

estimator::FleetBallisticOptions PhasingCampaign::ballistic_options(
    double mean_a_m, const std::vector<estimator::SatelliteRelativeState>& sources) const {
  estimator::FleetBallisticOptions b;
  std::tie(b.nominal_bc_low_kg_m2, b.nominal_bc_high_kg_m2) = fleet_prior(fleet_);
  b.window_arcs = options_.bc_window_arcs;
  // 1-sigma of one cycle's mean a: the OD noise (radial position error x 2, along-track velocity error
  // x 2 a^2 v / mu) propagated through the fit, and a floor of 10 m for the model error of the fit.
  const double v = std::sqrt(kMu / mean_a_m);
  b.arc_sigma_m = std::hypot(2.0 * options_.od_position_sigma_m,
                             2.0 * v * mean_a_m * mean_a_m * options_.od_velocity_sigma_m_s / kMu, 10.0);
  // A satellite whose OD is noisier than the fleet's GPS (a TLE) weighs its records by its own sigma of a.
  const double p = options_.od_position_sigma_m;
  const estimator::OdNoiseModel gps{p, p, p, options_.od_velocity_sigma_m_s, 0.0};
  for (const auto& s : sources) {
    const estimator::OdNoiseModel m = options_.controller.od_noise_of(s.id, s.od_source);
    if (m != gps) b.arc_sigma_by_satellite_m[s.id] = std::hypot(estimator::semi_major_axis_sigma_m(m, mean_a_m), 10.0);
  }
  b.pooled_relative_sigma = options_.bc_prior_relative_sigma;
  b.weighted_pooling = options_.bc_weighted_pooling;
  return b;
}

PhasingCyclePlan PhasingCampaign::run_cycle(const astro::Epoch& epoch, const std::vector<estimator::SatelliteOd>& od) {
  for (const auto& s : ballistics()) {
    controller_.set_ballistics(s.id, s.bc_low_kg_m2, s.bc_high_kg_m2);
    const auto share = state_.high_drag_availability.find(s.id);
    controller_.set_high_drag_availability(s.id, share == state_.high_drag_availability.end() ? 1.0 : share->second);
  }
  controller_.set_nominal_bound(!state_.full_fleet_epoch.has_value());
  std::mt19937_64 rng(cycle_seed(options_.seed, epoch));
  const PhasingCyclePlan* previous = state_.plan_in_force ? &*state_.plan_in_force : nullptr;
  PhasingCyclePlan plan = controller_.run_cycle(epoch, od, previous, rng);
  if (plan.status != CycleStatus::kPlanned) {
    plan.ballistics = ballistics();
    return plan;
  }
  std::string track_error;
  const std::vector<SampledTrajectory> tracks = predict_tracks(plan, od, track_error);
  if (options_.uplink.enabled) apply_uplink(plan, tracks, track_error);
  if (options_.blackouts.any()) state_.high_drag_availability = apply_blackouts(plan, tracks, track_error);
  if (options_.bc_estimation) update_ballistics(plan);
  record_commanded(plan);
  if (options_.close_approach.span_s > 0.0) screen(plan, od);
  if (!state_.full_fleet_epoch && od.size() == fleet_.size()) state_.full_fleet_epoch = epoch;
  state_.plan_in_force = memory_of(plan);
  state_.plan_q_ref_pa = plan.authority.q_ref_pa.empty() ? 0.0 : plan.authority.q_ref_pa.front();
  state_.plan_reference_mean = plan.authority.q_ref_pa.empty() ? std::nullopt
                                                               : std::optional(plan.authority.reference_mean);
  ++state_.cycles_planned;
  plan.ballistics = ballistics();
  return plan;
}

// Planet's re-estimation: each satellite's numerically averaged mean a at this cycle (from the controller's own fit
// of its OD) against the modelled drag integral of the commands it was given since its previous record; a batch
// fit over the window updates the BCs the next cycle plans with.
void PhasingCampaign::update_ballistics(PhasingCyclePlan& plan) {
  // The drag the arcs met: the plan in force's first orbit again, with the space weather as known at this cycle
  // (observed over the arc where the forecast is reissued each cycle). With the plan's own forecast instead, the BC
  // estimates absorbed each day's forecast error: under a persistence forecast they wandered by +-40 % and most
  // plans did not converge (docs/validation/phasing.md).
  double q_prev = 0.0;
  if (state_.plan_in_force) {
    q_prev = state_.plan_q_ref_pa;
    if (state_.plan_reference_mean) {
      try {
        q_prev = controller_.hindcast_q_ref_pa(*state_.plan_reference_mean);
      } catch (const Error& e) {
        // (a space-weather source that no longer covers the arc): the plan's own forecast, said in the message
        plan.message += std::string("; BC arcs on the previous plan's forecast: ") + e.what();
      }
    }
  }
  estimator::FleetBallisticEstimator estimator(ballistic_options(plan.estimate.reference_mean_radius_m,
                                                                 plan.estimate.satellites),
                                               state_.bc_histories);
  for (const auto& est : plan.estimate.satellites) {
    double g_total = -1.0, high_fraction = 0.0;
    if (const auto last = estimator.last_record(est.id)) {
      const double arc = plan.epoch - *last;
      if (!(arc > 0.0)) continue;  // a second cycle at the same epoch (a re-run) adds no arc
      // G = integral (a^2/mu) rho |v_rel| (v . v_rel) dt ~ 2 q a^1.5 / sqrt(mu) T (circular, v_rel ~ v); an arc past
      // the remembered commands has no model.
      const auto until = state_.commanded_until.find(est.id);
      const bool remembered = until == state_.commanded_until.end() || plan.epoch <= until->second;
      if (q_prev > 0.0 && remembered) g_total = 2.0 * q_prev * std::pow(est.mean_a_m, 1.5) / std::sqrt(kMu) * arc;
      const auto c = state_.commanded.find(est.id);
      high_fraction = c == state_.commanded.end() ? 0.0 : c->second.high_drag_seconds(*last, plan.epoch) / arc;
    }
    estimator.record(est.id, plan.epoch, est.mean_a_m, g_total, high_fraction);
  }
  // A day's worth of drag integral: a mode flown for more than two of them counts as flown in the window.
  const double day_g = 2.0 * q_prev * std::pow(plan.estimate.reference_mean_radius_m, 1.5) / std::sqrt(kMu) *
                       astro::constants::kSecondsPerDay;
  for (const auto& u : estimator.estimate(day_g)) {
    state_.ballistics[u.id] = {u.id, u.bc_low_kg_m2, u.bc_high_kg_m2};
  }
  state_.bc_histories = estimator.histories();
  // The commanded windows are needed from each satellite's last record on.
  for (auto& [id, schedule] : state_.commanded) {
    if (const auto last = estimator.last_record(id)) schedule = windows_between(schedule, *last, std::nullopt);
  }
}

// What each satellite was commanded (flies), from the plan's epoch on: the BC estimator's high-drag share of the
// next arcs and, with uplink at contacts, the on-board commands the next plan flies until its own uplink. Without
// BC estimation the past is not needed (kept from the epoch on).
void PhasingCampaign::record_commanded(const PhasingCyclePlan& plan) {
  if (!options_.bc_estimation && !options_.uplink.enabled) return;
  const astro::Epoch until = plan.epoch + kCommandMemoryS;
  const std::optional<astro::Epoch> after =
      options_.bc_estimation ? std::nullopt : std::optional<astro::Epoch>(plan.epoch);
  for (const auto& s : plan.satellites) {
    HighDragSchedule& commanded = state_.commanded[s.id];
    commanded = windows_between(commanded.replaced_from(plan.epoch, s.schedule), after, until);
    state_.commanded_until[s.id] = until;
  }
}

// One prediction serves the uplink and the blackouts: each satellite's OD propagated flying the new plan (the drag
// mode changes pass and shadow times by well under a second over a day), over the longer of the two spans, sampled
// at the uplink's step when it is on (so that an uplink without blackouts sees what it saw alone).
std::vector<SampledTrajectory> PhasingCampaign::predict_tracks(const PhasingCyclePlan& plan,
                                                               const std::vector<estimator::SatelliteOd>& od,
                                                               std::string& error) const {
  const UplinkOptions& u = options_.uplink;
  const BlackoutOptions& b = options_.blackouts;
  if (!u.enabled && !b.needs_trajectories()) return {};
  double span_s = u.enabled ? u.search_span_s : b.span_s;
  if (u.enabled && b.needs_trajectories()) span_s = std::max(span_s, b.span_s);
  const double step_s = u.enabled ? u.sample_step_s : b.sample_step_s;
  try {
    return predict_plan_trajectories(plan, od, controller_.satellites(), controller_.gravity(),
                                     controller_.atmosphere(), span_s, step_s);
  } catch (const Error& e) {
    error = e.what();
    return {};
  }
}

// Uplink at contacts (issue 24): each satellite's contacts over the search span, the first contact the upload fits
// in after the commands are ready, and what it flies: the on-board commands until the upload ends, the plan's from
// then on. A satellite no contact reaches keeps its on-board commands (said in the message); a search that cannot
// be done (a propagation that re-enters) keeps them for the whole fleet.
void PhasingCampaign::apply_uplink(PhasingCyclePlan& plan, const std::vector<SampledTrajectory>& all_tracks,
                                   const std::string& track_error) const {
  const UplinkOptions& u = options_.uplink;
  if (!track_error.empty()) {
    plan.message += std::string("; uplink: contact search failed (") + track_error + "), on-board commands kept";
  }
  // The contact search looks no further than its own span (the blackouts' may be longer).
  std::vector<SampledTrajectory> tracks = all_tracks;
  for (auto& t : tracks) {
    std::erase_if(t.states, [&](const astro::CartesianState& s) { return s.epoch - plan.epoch > u.search_span_s + 1e-6; });
  }
  const auto earth = astro::EarthOrientation::standard();
  const astro::Epoch ready = plan.epoch + u.latency_s;
  std::vector<std::string> missed;
  for (auto& sp : plan.satellites) {
    const auto track = std::find_if(tracks.begin(), tracks.end(), [&](const auto& t) { return t.id == sp.id; });
    if (track != tracks.end()) sp.uplink = choose_uplink(predict_contacts(*track, u.stations, *earth), ready, u.uplink_duration_s);
    const auto on_board = state_.commanded.find(sp.id);
    const HighDragSchedule none({}, sp.schedule.duty_period_s());
    const HighDragSchedule flown =
        flown_after_uplink(on_board == state_.commanded.end() ? none : on_board->second, sp.schedule, sp.uplink);
    // The plan's commands start at its epoch, like those of a plan without uplink (the command store serves a plan's
    // commands from its epoch on): an on-board window running at the epoch is listed from there.
    sp.schedule = none.replaced_from(plan.epoch, flown);
    sp.uplink_missed = !sp.uplink.has_value();
    if (sp.uplink_missed) missed.push_back(sp.id);
  }
  if (!missed.empty() && !tracks.empty()) {
    std::string list;
    for (const auto& id : missed) list += (list.empty() ? "" : ", ") + id;
    plan.message += "; uplink: no usable contact within " + std::to_string(std::lround(u.search_span_s / 3600.0)) +
                    " h for " + list + " (on-board commands kept)";
  }
}

namespace {

/// The share of [from, to] outside the recurring rule blackouts (eclipse, sunlight, near contact): what a long
/// high-drag window keeps of its length. Operator windows are one-offs and the open-ended blackouts beyond the
/// prediction say nothing of the share: neither counts.
double rule_availability(const std::vector<Blackout>& blackouts, const astro::Epoch& from, const astro::Epoch& to) {
  const double span = to - from;
  if (!(span > 0.0)) return 1.0;
  std::vector<std::pair<double, double>> cut;
  for (const auto& x : blackouts) {
    if (x.reason == "operator" || x.reason == "unpredicted" || x.reason == "prediction_failed") continue;
    const double a = std::max(0.0, x.start - from), e = std::min(span, x.end - from);
    if (e > a) cut.emplace_back(a, e);
  }
  std::sort(cut.begin(), cut.end());
  double covered = 0.0, reach = 0.0;
  for (const auto& [a, e] : cut) {
    if (e <= reach) continue;
    covered += e - std::max(a, reach);
    reach = e;
  }
  return 1.0 - covered / span;
}

}  // namespace

// Blackouts (issue 24): each satellite's blackouts from the plan's epoch on - the rules on its predicted
// trajectory (shadow, contacts with the deployment's stations), the operator's windows - cut out of what it flies
// (with uplink at contacts from the upload's effective instant on: the on-board part is what the previous plan
// sent, its own blackouts already cut out). A prediction that failed leaves a satellite under a rule in low
// drag (said in the message). The open-ended blackouts ("unpredicted", "prediction_failed") are recorded up to the
// end of the plan's horizon. Returns each satellite's high-drag availability for the next plan
// (rule_availability).
std::map<std::string, double> PhasingCampaign::apply_blackouts(PhasingCyclePlan& plan,
                                                               const std::vector<SampledTrajectory>& tracks,
                                                               const std::string& track_error) const {
  const BlackoutOptions& b = options_.blackouts;
  const auto earth = astro::EarthOrientation::standard();
  const astro::Epoch horizon_end = plan.epoch + plan.step_s * options_.controller.horizon_steps;
  std::map<std::string, double> availability;
  std::size_t count = 0;
  for (auto& sp : plan.satellites) {
    const auto track = std::find_if(tracks.begin(), tracks.end(), [&](const auto& t) { return t.id == sp.id; });
    const SampledTrajectory* trajectory = track == tracks.end() ? nullptr : &*track;
    std::vector<Contact> contacts;
    if (trajectory && b.near_contact_s > 0.0) contacts = predict_contacts(*trajectory, options_.uplink.stations, *earth);
    std::vector<Blackout> blackouts = satellite_blackouts(sp.id, plan.epoch, trajectory, contacts, b, *earth);
    if (trajectory && b.needs_trajectories()) {
      const astro::Epoch to = std::min(trajectory->states.back().epoch, plan.epoch + b.span_s);
      const double share = rule_availability(blackouts, plan.epoch, to);
      if (share > 0.0 && share < 1.0) availability[sp.id] = share;
    }
    // What is on board cannot be changed before the new commands are: with uplink at contacts the blackouts are
    // applied from the uplink's effective instant (the on-board commands had the previous plan's), and not at all
    // to a satellite no contact reached.
    if (options_.uplink.enabled && sp.uplink_missed) blackouts.clear();
    const astro::Epoch from = options_.uplink.enabled && sp.uplink ? sp.uplink->effective : plan.epoch;
    std::erase_if(blackouts, [&](const Blackout& x) { return !(from < x.end); });
    for (auto& x : blackouts) x.start = std::max(x.start, from);
    astro::Epoch last = horizon_end;
    if (!sp.schedule.windows().empty()) last = std::max(last, sp.schedule.windows().back().end);
    for (auto& x : blackouts) {
      if (x.reason == "unpredicted" || x.reason == "prediction_failed") x.end = std::max(x.start, std::min(x.end, last));
    }
    sp.schedule = without_blackouts(sp.schedule, blackouts);
    count += blackouts.size();
    sp.blackouts = std::move(blackouts);
  }
  if (b.needs_trajectories() && !track_error.empty()) {
    plan.message += "; blackouts: trajectory prediction failed (" + track_error + "), no high drag under the rules";
  }
  plan.message += "; blackouts: " + std::to_string(count) + " intervals";
  return availability;
}

// Close approaches between the satellites of the new plan (issue 24), screened with the BCs it was planned with. A
// screening that cannot be done (a propagation that re-enters) is said in the message; the plan stands.
void PhasingCampaign::screen(PhasingCyclePlan& plan, const std::vector<estimator::SatelliteOd>& od) const {
  try {
    plan.close_approaches = screen_plan(plan, od, controller_.satellites(), controller_.gravity(),
                                        controller_.atmosphere(), options_.close_approach);
    const std::string warning = close_approach_warning(plan.close_approaches);
    if (!warning.empty()) plan.message += "; warning: " + warning;
  } catch (const Error& e) {
    plan.message += std::string("; close-approach screening failed: ") + e.what();
  }
}

}  // namespace dragfleet::controller
