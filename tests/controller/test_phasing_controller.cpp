// The phasing controller's model of the pairs' free drift in low drag (PhasingControllerOptions::
// model_low_drag_differential). References:
//  - the drift of Eq. 5 with the two low-drag BCs, d_k = 3 q_ref,k / a_ref (1/BC_L,i - 1/BC_L,ref), recomputed here
//    from the plan's own dynamic pressures (Foster et al., Planet, Eq. 2 and 5);
//  - the plan's predicted trajectories against an independent step-by-step integration of Eq. 6 with that drift
//    (zero-order hold: theta += dt theta_dot + dt^2 / 2 g, theta_dot += dt g).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>

#include "allocator/slot_vector.hpp"
#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/spaceweather/cssi_space_weather.hpp"
#include "astro/core/constants.hpp"
#include "controller/phasing_controller.hpp"

using namespace dragfleet;
using namespace dragfleet::controller;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::shared_ptr<const astro::SpaceWeather> cssi() {
  static const auto sw = [] {
    std::ifstream in(std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt");
    std::ostringstream text;
    text << in.rdbuf();
    return std::make_shared<astro::CssiSpaceWeather>(astro::parse_cssi_space_weather(text.str(), "SpaceWeather-All-v1.2.txt"));
  }();
  return sw;
}

const astro::Epoch kEpoch = astro::Epoch::from_utc(2016, 6, 22);

/// `n` satellites released together on a circular orbit at `altitude_km` (i = 97.4 deg) at kEpoch with along-track
/// delta-v evenly spread over [-spread/2, spread/2] (the simulator's "uniform" deployment), ids sat-01...
std::vector<estimator::SatelliteOd> deployed(int n, double altitude_km, double spread_m_s) {
  astro::MeanKeplerian m;
  m.epoch = kEpoch;
  m.a_m = astro::constants::kEarthRadius + altitude_km * 1e3;
  m.e = 0.0;
  m.i_rad = 97.4 * kDeg;
  const astro::CartesianState c = astro::mean_to_cartesian(m);
  std::vector<estimator::SatelliteOd> out;
  for (int k = 0; k < n; ++k) {
    astro::CartesianState st = c;
    st.v_eci_m_s += spread_m_s * (static_cast<double>(k) / (n - 1) - 0.5) * c.v_eci_m_s.normalized();
    out.push_back({"sat-0" + std::to_string(k + 1), st});
  }
  return out;
}

struct Cycle {
  PhasingCyclePlan plan;
  std::vector<PhasingSatelliteConfig> configs;
};

// Four satellites just deployed at 450 km; the second and fourth have a 10 % lower / higher BC_L.
Cycle run(bool model_drift, bool keep_turn = false, const PhasingCyclePlan* previous = nullptr, bool feedback = false) {
  std::mt19937_64 rng(1);
  const auto od = deployed(4, 450.0, 0.1);
  Cycle c;
  const double bc_low[] = {60.0, 54.0, 60.0, 66.0};
  for (std::size_t i = 0; i < od.size(); ++i) c.configs.push_back({od[i].id, bc_low[i], 20.0});
  PhasingControllerOptions opt;
  opt.horizon_steps = 120;
  opt.model_low_drag_differential = model_drift;
  opt.keep_target_turn = keep_turn;
  // Planned with the model as it is and the reference at its base duty (the predictions are checked against Eq. 6
  // with the model's authorities and the reference's row).
  opt.authority_margin = 0.0;
  opt.feedback_anchor = false;
  opt.release_unreachable_turn = keep_turn;
  opt.method = feedback ? PlanningMethod::kSwitchingFeedback : PlanningMethod::kFractionalDuty;
  auto atmosphere = std::make_shared<astro::Nrlmsise00Atmosphere>(cssi());
  const PhasingController controller(c.configs, allocator::fixed_spacing_slots(4, 10.0 * kDeg), atmosphere, opt);
  c.plan = controller.run_cycle(kEpoch + 3600.0, od, previous, rng);
  return c;
}

const PhasingSatelliteConfig& config_of(const Cycle& c, const std::string& id) {
  for (const auto& s : c.configs) {
    if (s.id == id) return s;
  }
  throw std::runtime_error("no config " + id);
}

}  // namespace

TEST(PhasingController, LowDragDifferentialIsEq5WithTheTwoLowDragBCs) {
  const Cycle c = run(true);
  ASSERT_EQ(c.plan.status, CycleStatus::kPlanned) << c.plan.message;
  const auto& auth = c.plan.authority;
  const double bc_ref = config_of(c, c.plan.reference_id).bc_low_kg_m2;
  std::size_t checked = 0;
  double largest = 0.0;
  for (std::size_t i = 1; i < c.plan.satellites.size(); ++i) {
    const SatelliteCommandPlan& sp = c.plan.satellites[i];
    ASSERT_FALSE(sp.is_reference);
    const double bc = config_of(c, sp.id).bc_low_kg_m2;
    ASSERT_FALSE(sp.drift_theta_ddot_rad_s2.empty()) << sp.id;
    for (std::size_t k = 0; k < auth.q_ref_pa.size() && k < sp.drift_theta_ddot_rad_s2.size(); ++k) {
      const double expect = 3.0 * auth.q_ref_pa[k] / auth.reference_mean_a_m * (1.0 / bc - 1.0 / bc_ref);
      EXPECT_NEAR(sp.drift_theta_ddot_rad_s2[k], expect, 1e-9 * std::abs(expect) + 1e-30) << sp.id << " step " << k;
      largest = std::max(largest, std::abs(expect));
      ++checked;
    }
    // The predictions are Eq. 6 with that drift: integrate the plan's duties independently.
    std::size_t row = 0;
    for (std::size_t j = 0; j < c.plan.allocation.assignments.size(); ++j) {
      if (c.plan.allocation.assignments[j].satellite_id == sp.id) row = j;
    }
    std::size_t a_row = 0;
    for (std::size_t j = 0; j < auth.ids.size(); ++j) {
      if (auth.ids[j] == sp.id) a_row = j;
    }
    std::size_t r_row = 0;
    for (std::size_t j = 0; j < auth.ids.size(); ++j) {
      if (auth.ids[j] == c.plan.reference_id) r_row = j;
    }
    double th = sp.predicted_theta_rad.front(), v = sp.predicted_theta_dot_rad_s.front();
    const double dt = c.plan.step_s;
    for (std::size_t k = 0; k + 1 < sp.predicted_theta_rad.size(); ++k) {
      const double g = sp.drift_theta_ddot_rad_s2[k] + auth.theta_ddot_rad_s2[a_row][k] * c.plan.commands.satellites[row][k] -
                       auth.theta_ddot_rad_s2[r_row][k] * c.plan.commands.reference[k];
      th += dt * v + 0.5 * dt * dt * g;
      v += dt * g;
      ASSERT_NEAR(sp.predicted_theta_rad[k + 1], th, 1e-9) << sp.id << " step " << k + 1;
      ASSERT_NEAR(sp.predicted_theta_dot_rad_s[k + 1], v, 1e-15) << sp.id << " step " << k + 1;
    }
  }
  EXPECT_GT(checked, 0u);
  EXPECT_GT(largest, 0.0);
  RecordProperty("largest_drift_deg_per_day2", std::to_string(largest / kDeg * 86400.0 * 86400.0));
  // Off (Planet's Eq. 6 as published): no drift rows.
  const Cycle off = run(false);
  ASSERT_EQ(off.plan.status, CycleStatus::kPlanned) << off.plan.message;
  for (const auto& sp : off.plan.satellites) EXPECT_TRUE(sp.drift_theta_ddot_rad_s2.empty()) << sp.id;
}

TEST(PhasingController, KeepTargetTurnHoldsTheWholeTurnOfTheSlot) {
  // A previous plan whose targets lie one turn ahead of the allocator's choice (a turn chosen cycles ago): with
  // keep_target_turn the next cycle (same state, no motion since) keeps those targets, slot for slot; without it the
  // allocator's own turn comes back. The slot itself (target mod 2 pi) is the same either way.
  const Cycle first = run(false);
  ASSERT_EQ(first.plan.status, CycleStatus::kPlanned) << first.plan.message;
  PhasingCyclePlan shifted = first.plan;
  for (auto& sp : shifted.satellites) {
    if (!sp.is_reference) sp.target_theta_rad += 2.0 * 3.14159265358979323846;
  }
  const Cycle kept = run(false, true, &shifted);
  const Cycle free = run(false, false, &shifted);
  ASSERT_EQ(kept.plan.status, CycleStatus::kPlanned) << kept.plan.message;
  ASSERT_EQ(free.plan.status, CycleStatus::kPlanned) << free.plan.message;
  std::size_t checked = 0;
  for (const auto& sp : kept.plan.satellites) {
    if (sp.is_reference) continue;
    const SatelliteCommandPlan* before = shifted.find(sp.id);
    const SatelliteCommandPlan* allocator_choice = free.plan.find(sp.id);
    ASSERT_NE(before, nullptr);
    ASSERT_NE(allocator_choice, nullptr);
    ASSERT_EQ(sp.slot_index, before->slot_index) << sp.id;
    EXPECT_NEAR(sp.target_theta_rad, before->target_theta_rad, 1e-9) << sp.id;
    EXPECT_NEAR(allocator_choice->target_theta_rad, before->target_theta_rad - 2.0 * 3.14159265358979323846, 1e-9)
        << sp.id;
    ++checked;
  }
  EXPECT_EQ(checked, 3u);
}

TEST(PhasingController, ATurnChosenOnAnUnsettledRateIsNotKept) {
  // keep_target_turn holds a turn only when the previous cycle's rate estimate could not have moved it: the law's
  // stopping point over the previous filter's 2-sigma rate interval spans less than half a turn
  // (turn_is_settled in controller/phasing_controller.cpp). The same previous plan as
  // KeepTargetTurnHoldsTheWholeTurnOfTheSlot (targets a turn ahead of the allocator's) with its filter's rate sigma
  // set to 1 deg/day - the first day's estimate under kilometre-level OD noise, against pair accelerations of a few
  // 0.01 deg/day^2 - gives the allocator's own turn back; with the filter's own sigma (GPS-grade OD) the turn is kept (the test above).
  const double two_pi = 2.0 * 3.14159265358979323846;
  const Cycle first = run(false);
  ASSERT_EQ(first.plan.status, CycleStatus::kPlanned) << first.plan.message;
  PhasingCyclePlan unsettled = first.plan;
  std::size_t with_filter = 0;
  for (auto& sp : unsettled.satellites) {
    if (sp.is_reference) continue;
    sp.target_theta_rad += two_pi;
    ASSERT_TRUE(sp.filtered.has_value()) << sp.id;  // the state filter is on by default
    const double sigma = 1.0 * kDeg / 86400.0;
    sp.filtered->p_vv = sigma * sigma;
    ++with_filter;
  }
  ASSERT_EQ(with_filter, 3u);
  const Cycle kept = run(false, true, &unsettled);
  const Cycle free = run(false, false, &unsettled);
  ASSERT_EQ(kept.plan.status, CycleStatus::kPlanned) << kept.plan.message;
  ASSERT_EQ(free.plan.status, CycleStatus::kPlanned) << free.plan.message;
  for (const auto& sp : kept.plan.satellites) {
    if (sp.is_reference) continue;
    const SatelliteCommandPlan* allocator_choice = free.plan.find(sp.id);
    ASSERT_NE(allocator_choice, nullptr);
    EXPECT_NEAR(sp.target_theta_rad, allocator_choice->target_theta_rad, 1e-9) << sp.id;
    EXPECT_NEAR(sp.target_theta_rad, unsettled.find(sp.id)->target_theta_rad - two_pi, 1e-9) << sp.id;
  }
}

TEST(PhasingController, SwitchingFeedbackFliesTheReferenceAtItsBaseDutyAndKeepsAFarTurn) {
  // switching_feedback: the reference's row is the base duty on every step; with keep_target_turn a previous target
  // a turn further along each pair's motion is kept (the law coasts and brakes later).
  const Cycle first = run(false, false, nullptr, true);
  ASSERT_EQ(first.plan.status, CycleStatus::kPlanned) << first.plan.message;
  for (double u : first.plan.commands.reference) {
    EXPECT_DOUBLE_EQ(u, PhasingControllerOptions{}.commands.feedback.reference_duty);
  }
  PhasingCyclePlan far = first.plan;
  for (std::size_t i = 0; i < first.plan.satellites.size(); ++i) {
    const auto& sp = first.plan.satellites[i];
    if (sp.is_reference) continue;
    far.satellites[i].target_theta_rad = sp.theta_rad + (sp.theta_dot_rad_s >= 0.0 ? 1.0 : -1.0) * 2.0 * 3.14159265358979323846;
  }
  const Cycle kept = run(false, true, &far, true);
  ASSERT_EQ(kept.plan.status, CycleStatus::kPlanned) << kept.plan.message;
  std::size_t checked = 0;
  for (const auto& sp : kept.plan.satellites) {
    if (sp.is_reference) continue;
    EXPECT_NEAR(sp.target_theta_rad, far.find(sp.id)->target_theta_rad, 1e-9) << sp.id;
    ++checked;
  }
  EXPECT_EQ(checked, 3u);
}

namespace {

// Four satellites deployed at 450 km with a 2.5 m/s along-track spread, switching feedback with kept turns and no
// planning margin over a 500-day horizon.
Cycle run_release(const PhasingCyclePlan* previous, bool release) {
  std::mt19937_64 rng(1);
  const auto od = deployed(4, 450.0, 2.5);
  Cycle c;
  for (const auto& o : od) c.configs.push_back({o.id, 60.0, 20.0});
  PhasingControllerOptions opt;
  opt.horizon_steps = 500;
  opt.authority_margin = 0.0;
  opt.keep_target_turn = true;
  opt.method = PlanningMethod::kSwitchingFeedback;
  opt.feedback_anchor = false;  // the release is checked against the reference at its base duty
  opt.release_unreachable_turn = release;
  auto atmosphere = std::make_shared<astro::Nrlmsise00Atmosphere>(cssi());
  const PhasingController controller(c.configs, allocator::fixed_spacing_slots(4, 10.0 * kDeg), atmosphere, opt);
  c.plan = controller.run_cycle(kEpoch + 3600.0, od, previous, rng);
  return c;
}

}  // namespace

TEST(PhasingController, AKeptTurnOutOfTheLawsReachIsReleasedForTheNextOneOnlyWhenThatArrivesEarlier) {
  // Reference: the option's definition, checked against the controller's own plans without the option. Each pair's
  // kept target is put 5 deg ahead along its motion: the fast pairs cannot stop inside 5 deg, pass the slot and
  // take long to come back (measured: 285 and 436 days against 155 and 144 at the next turn), the slowest comes back
  // sooner than it would reach the next turn (143 against 208 days). With the option, a target moves a turn further
  // exactly where the plan at that turn (no option) arrives more than 30 days earlier than the plan at the kept one;
  // elsewhere it stays.
  const double two_pi = 2.0 * 3.14159265358979323846;
  const Cycle first = run_release(nullptr, false);
  ASSERT_EQ(first.plan.status, CycleStatus::kPlanned) << first.plan.message;
  PhasingCyclePlan near = first.plan, far = first.plan;
  for (std::size_t i = 0; i < first.plan.satellites.size(); ++i) {
    const auto& sp = first.plan.satellites[i];
    if (sp.is_reference) continue;
    const double along = sp.theta_dot_rad_s >= 0.0 ? 1.0 : -1.0;
    near.satellites[i].target_theta_rad = sp.theta_rad + along * 5.0 * kDeg;
    far.satellites[i].target_theta_rad = near.satellites[i].target_theta_rad + along * two_pi;
  }
  const Cycle at_near = run_release(&near, false);
  const Cycle at_far = run_release(&far, false);
  const Cycle released = run_release(&near, true);
  ASSERT_EQ(at_near.plan.status, CycleStatus::kPlanned) << at_near.plan.message;
  ASSERT_EQ(at_far.plan.status, CycleStatus::kPlanned) << at_far.plan.message;
  ASSERT_EQ(released.plan.status, CycleStatus::kPlanned) << released.plan.message;
  std::size_t moved = 0, stayed = 0;
  for (const auto& sp : released.plan.satellites) {
    if (sp.is_reference) continue;
    const SatelliteCommandPlan* n = at_near.plan.find(sp.id);
    const SatelliteCommandPlan* f = at_far.plan.find(sp.id);
    ASSERT_NE(n, nullptr);
    ASSERT_NE(f, nullptr);
    EXPECT_NEAR(n->target_theta_rad, near.find(sp.id)->target_theta_rad, 1e-9) << sp.id;
    const bool expect_move = f->phasing_time_s + 30.0 * 86400.0 < n->phasing_time_s;
    EXPECT_NEAR(sp.target_theta_rad, expect_move ? f->target_theta_rad : n->target_theta_rad, 1e-9) << sp.id;
    // The plan flown is the one at the chosen turn.
    EXPECT_DOUBLE_EQ(sp.phasing_time_s, expect_move ? f->phasing_time_s : n->phasing_time_s) << sp.id;
    (expect_move ? moved : stayed) += 1;
    RecordProperty(sp.id + "_days_kept_further",
                   std::to_string(n->phasing_time_s / 86400.0) + " " + std::to_string(f->phasing_time_s / 86400.0));
  }
  // The fixture has both kinds of pair (the fast ones released, the slow one kept).
  EXPECT_GE(moved, 1u);
  EXPECT_GE(stayed, 1u);
  // Each release is counted in the plan, and a satellite released max_turn_releases (1) times before keeps its turn.
  PhasingCyclePlan used = near;
  for (auto& sp : used.satellites) {
    if (sp.is_reference) continue;
    const SatelliteCommandPlan* r = released.plan.find(sp.id);
    const bool was_moved = std::abs(r->target_theta_rad - sp.target_theta_rad) > 1.0;
    EXPECT_EQ(r->turn_releases, was_moved ? 1 : 0) << sp.id;
    sp.turn_releases = 1;
  }
  const Cycle capped = run_release(&used, true);
  ASSERT_EQ(capped.plan.status, CycleStatus::kPlanned) << capped.plan.message;
  for (const auto& sp : capped.plan.satellites) {
    if (sp.is_reference) continue;
    EXPECT_NEAR(sp.target_theta_rad, near.find(sp.id)->target_theta_rad, 1e-9) << sp.id;
    EXPECT_EQ(sp.turn_releases, 1) << sp.id;
  }
}

namespace {

// Four satellites deployed at 450 km (0.3 m/s of spread), slots all round; the options of `tune` on the
// switching-feedback planner.
PhasingCyclePlan plan_with(const std::function<void(PhasingControllerOptions&)>& tune, double availability = 1.0,
                           const PhasingCyclePlan* previous = nullptr, double epoch_offset_s = 3600.0) {
  std::mt19937_64 rng(1);
  const auto od = deployed(5, 450.0, 0.3);
  std::vector<PhasingSatelliteConfig> configs;
  for (const auto& s : od) configs.push_back({s.id, 60.0, 20.0});
  PhasingControllerOptions opt;
  opt.horizon_steps = 300;
  opt.method = PlanningMethod::kSwitchingFeedback;
  opt.commands.feedback.reference_duty = 0.3;
  tune(opt);
  auto atmosphere = std::make_shared<astro::Nrlmsise00Atmosphere>(cssi());
  PhasingController controller(configs, allocator::equally_spaced_slots(5), atmosphere, opt);
  for (const auto& s : od) controller.set_high_drag_availability(s.id, availability);
  return controller.run_cycle(kEpoch + epoch_offset_s, od, previous, rng);
}

}  // namespace

// feedback_anchor: the previous plan's anchor is carried while the targets it was chosen for hold, and chosen
// again when one of them changes (PhasingController::anchor_of). Reference: the fresh choice of the same cycle
// without a previous plan, and the previous plan's own anchor track.
TEST(PhasingController, TheAnchorIsCarriedWhileItsTargetsHoldAndChosenAgainWhenOneChanges) {
  const double two_pi = 2.0 * 3.14159265358979323846;
  auto tune = [](PhasingControllerOptions& o) {
    o.feedback_anchor = true;
    o.keep_target_turn = true;
    o.release_unreachable_turn = false;
  };
  const PhasingCyclePlan fresh = plan_with(tune);
  ASSERT_EQ(fresh.status, CycleStatus::kPlanned) << fresh.message;
  ASSERT_FALSE(fresh.anchor_error_rad.empty());
  // The previous plan's anchor 20 deg away from the fresh choice: carried, it shows.
  PhasingCyclePlan moved = fresh;
  for (double& e : moved.anchor_error_rad) e += 20.0 * kDeg;
  const PhasingCyclePlan held = plan_with(tune, 1.0, &moved);
  ASSERT_EQ(held.status, CycleStatus::kPlanned) << held.message;
  EXPECT_NEAR(held.anchor_error_rad.front(), moved.anchor_error_rad.front(), 0.5 * kDeg);
  // One satellite's turn re-chosen (its previous target a turn away, chosen on a rate the filter did not know): the
  // anchor is chosen again, as without a previous plan.
  PhasingCyclePlan changed = moved;
  for (auto& sp : changed.satellites) {
    if (sp.is_reference) continue;
    sp.target_theta_rad += two_pi;
    ASSERT_TRUE(sp.filtered.has_value());
    sp.filtered->p_vv = std::pow(1.0 * kDeg / 86400.0, 2);
    break;
  }
  const PhasingCyclePlan rechosen = plan_with(tune, 1.0, &changed);
  ASSERT_EQ(rechosen.status, CycleStatus::kPlanned) << rechosen.message;
  EXPECT_NEAR(rechosen.anchor_error_rad.front(), fresh.anchor_error_rad.front(), 0.5 * kDeg);
  RecordProperty("anchor_deg_fresh_held_rechosen",
                 std::to_string(fresh.anchor_error_rad.front() / kDeg) + " " +
                     std::to_string(held.anchor_error_rad.front() / kDeg) + " " +
                     std::to_string(rechosen.anchor_error_rad.front() / kDeg));
}

// The high-drag availability (the blackout rules' recurring share, issue 24) scales the planning authority: a plan
// with availability f and no margin is the plan with availability 1 and margin 1 - f (reference: the margin's own
// definition, planning authority = (1 - margin) x model).
TEST(PhasingController, HighDragAvailabilityScalesThePlanningAuthorityLikeTheMargin) {
  const PhasingCyclePlan a = plan_with([](PhasingControllerOptions& o) { o.authority_margin = 0.0; }, 0.6);
  const PhasingCyclePlan m = plan_with([](PhasingControllerOptions& o) { o.authority_margin = 0.4; }, 1.0);
  const PhasingCyclePlan full = plan_with([](PhasingControllerOptions& o) { o.authority_margin = 0.0; }, 1.0);
  ASSERT_EQ(a.status, CycleStatus::kPlanned) << a.message;
  ASSERT_EQ(m.status, CycleStatus::kPlanned) << m.message;
  ASSERT_EQ(a.satellites.size(), m.satellites.size());
  for (std::size_t i = 0; i < a.satellites.size(); ++i) {
    EXPECT_EQ(a.satellites[i].slot_index, m.satellites[i].slot_index);
    ASSERT_EQ(a.satellites[i].predicted_theta_rad.size(), m.satellites[i].predicted_theta_rad.size());
    for (std::size_t k = 0; k < a.satellites[i].predicted_theta_rad.size(); ++k) {
      ASSERT_NEAR(a.satellites[i].predicted_theta_rad[k], m.satellites[i].predicted_theta_rad[k], 1e-12);
    }
  }
  EXPECT_NEAR(a.fleet_phasing_time_s, m.fleet_phasing_time_s, 1.0);
  EXPECT_GT(a.fleet_phasing_time_s, full.fleet_phasing_time_s);  // less authority: a longer plan
  std::mt19937_64 rng(1);
  PhasingController c({{"a", 60.0, 20.0}, {"b", 60.0, 20.0}}, {1.0}, std::make_shared<astro::Nrlmsise00Atmosphere>(cssi()), {});
  EXPECT_THROW(c.set_high_drag_availability("a", 0.0), InvalidArgument);
  EXPECT_THROW(c.set_high_drag_availability("a", 1.01), InvalidArgument);
  EXPECT_THROW(c.set_high_drag_availability("nobody", 0.5), InvalidArgument);
}

// avoid_crossings (issue 24): the slots are taken in the fleet's along-track order read forward from the reference
// (allocator/crossing_free_assignment.hpp), the nominal bound stays the unconstrained optimum, and the plan's
// predicted trajectories keep every neighbour more than the gap apart once they have separated (reference: the
// predictions, pair by pair; without the option the same deployment's plan crosses).
TEST(PhasingController, AvoidCrossingsTakesTheSlotsInTheFleetsOrderAndThePredictionsDoNotCross) {
  auto crossings = [](const PhasingCyclePlan& p) {
    int n = 0;
    const double gap = 1000.0 / (astro::constants::kEarthRadius + 450e3);
    std::vector<std::vector<double>> x;
    for (const auto& s : p.satellites) {
      if (s.is_reference) {
        x.push_back(std::vector<double>(p.satellites.back().predicted_theta_rad.size(), 0.0));
      } else {
        x.push_back(s.predicted_theta_rad);
        for (double& v : x.back()) v = v - s.theta_rad + std::remainder(s.theta_rad, 2.0 * astro::constants::kPi);
      }
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (std::size_t j = i + 1; j < x.size(); ++j) {
        int side = 0;
        for (std::size_t k = 0; k < x[i].size() && k < x[j].size(); ++k) {
          const double d = std::remainder(x[i][k] - x[j][k], 2.0 * astro::constants::kPi);
          if (std::abs(d) < gap) continue;
          const int s = d > 0 ? 1 : -1;
          // (a sign change through +-180 deg, the far side of the orbit, is not a pass)
          if (side != 0 && s != side && std::abs(d) < 0.5 * astro::constants::kPi) ++n;
          side = s;
        }
      }
    }
    return n;
  };
  const PhasingCyclePlan free_plan = plan_with([](PhasingControllerOptions&) {}, 1.0, nullptr, 86400.0);
  const PhasingCyclePlan plan =
      plan_with([](PhasingControllerOptions& o) { o.avoid_crossings = true; }, 1.0, nullptr, 86400.0);
  ASSERT_EQ(plan.status, CycleStatus::kPlanned) << plan.message;
  ASSERT_EQ(free_plan.status, CycleStatus::kPlanned) << free_plan.message;
  EXPECT_GT(crossings(free_plan), 0);
  EXPECT_EQ(crossings(plan), 0);
  EXPECT_GE(plan.allocation.max_phasing_time_s, plan.nominal_lower_bound_s * (1.0 - 1e-9));
  // Targets in the order of theta + theta_dot x 1 day, read forward from the reference.
  std::vector<std::pair<double, double>> key_target;
  for (const auto& s : plan.satellites) {
    if (s.is_reference) continue;
    const double x = std::remainder(s.theta_rad, 2.0 * astro::constants::kPi);
    key_target.push_back({x + s.theta_dot_rad_s * 86400.0, x + s.target_theta_rad - s.theta_rad});
  }
  std::sort(key_target.begin(), key_target.end());
  for (std::size_t k = 1; k < key_target.size(); ++k) EXPECT_LT(key_target[k - 1].second, key_target[k].second);
  for (const auto& [key, target] : key_target) EXPECT_EQ(key >= 0.0, target > 0.0);
}


// commanded_effect_at_model: a plan predicted with (1 - margin) x the model's authority, its commanded part taken
// back to the model's authority. Reference: Eq. 6 integrated step by step at the model's authority itself
// (zero-order hold: theta += dt theta_dot + dt^2 / 2 g, theta_dot += dt g, g = a u_j + d_j), the drift unscaled.
TEST(PhasingController, ThePlansCommandedEffectAtTheModelsAuthorityIsEq6FlownAtIt) {
  const double dt = 3.2 * 3600.0, a = 2.5e-14, margin = 0.2;
  const std::vector<double> duty{1.0, 1.0, 0.3, 0.0, 0.7, 1.0, 0.5, 0.0};
  const std::vector<double> drift{1e-15, 1.2e-15, 0.8e-15, 1e-15, 1.1e-15, 0.9e-15, 1e-15, 1e-15};
  auto fly = [&](double authority, std::vector<double>& th, std::vector<double>& v) {
    double x = 0.3, xd = -2e-7;
    th.assign(1, x);
    v.assign(1, xd);
    for (std::size_t j = 0; j < duty.size(); ++j) {
      const double g = authority * duty[j] + drift[j];
      x += dt * xd + 0.5 * dt * dt * g;
      xd += dt * g;
      th.push_back(x);
      v.push_back(xd);
    }
  };
  SatelliteCommandPlan p;
  p.theta_rad = 0.3;
  p.theta_dot_rad_s = -2e-7;
  p.drift_theta_ddot_rad_s2 = drift;
  fly((1.0 - margin) * a, p.predicted_theta_rad, p.predicted_theta_dot_rad_s);
  std::vector<double> th, v;
  fly(a, th, v);
  for (std::size_t k = 0; k <= duty.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    const PlannedEffect e = commanded_effect_at_model(p, k, t, dt, margin);
    EXPECT_NEAR(p.theta_rad + t * p.theta_dot_rad_s + e.theta_rad, th[k], 1e-12) << k;
    EXPECT_NEAR(p.theta_dot_rad_s + e.theta_dot_rad_s, v[k], 1e-19) << k;
    // No margin: the plan's own prediction.
    const PlannedEffect same = commanded_effect_at_model(p, k, t, dt, 0.0);
    EXPECT_NEAR(p.theta_rad + t * p.theta_dot_rad_s + same.theta_rad, p.predicted_theta_rad[k], 1e-12) << k;
  }
}

// forward_curve_scale: the braking curve's forward factor is the lower 1-sigma bound of the measured authority scale
// over the planning share (reference: its definition, s - sigma over the share, clamped to [0.2, 1]).
TEST(PhasingController, TheForwardCurveScaleIsTheMeasuredAuthoritysLowerBoundOverThePlanningShare) {
  auto seen = [](double scale, double sigma) {
    estimator::AuthorityScaleEstimate e;
    e.x[3] = scale;
    e.p[3 * 5 + 3] = sigma * sigma;
    return e;
  };
  EXPECT_NEAR(forward_curve_scale(seen(1.0, 0.3), 0.8), 0.7 / 0.8, 1e-12);   // the prior: not flown yet
  EXPECT_NEAR(forward_curve_scale(seen(0.6, 0.05), 0.8), 0.55 / 0.8, 1e-12);  // measured short of the share
  EXPECT_EQ(forward_curve_scale(seen(1.15, 0.02), 0.8), 1.0);                 // measured above it: the law's own
  EXPECT_EQ(forward_curve_scale(seen(0.1, 0.05), 0.8), 0.2);                  // the floor
  EXPECT_NEAR(forward_curve_scale(seen(0.7, 0.0), 1.0), 0.7, 1e-12);          // no margin: the scale itself
  // A margin of 0.4 and an availability of 0.6 with no margin are the same share (a blackout's share shows in
  // the measured scale, which is taken from the duties commanded).
  EXPECT_EQ(forward_curve_scale(seen(0.5, 0.05), 0.6), forward_curve_scale(seen(0.5, 0.05), 1.0 * 0.6));
  EXPECT_THROW(forward_curve_scale(seen(1.0, 0.3), 0.0), InvalidArgument);
  EXPECT_THROW(forward_curve_scale(seen(1.0, 0.3), 1.5), InvalidArgument);
}
