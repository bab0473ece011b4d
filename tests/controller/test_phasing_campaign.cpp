// The phasing campaign (controller/phasing_campaign.hpp): its state survives a JSON round trip exactly (a campaign
// restored from its serialised state after every cycle plans bit for bit as the one that ran straight through),
// the BC estimator learns from the commands it gave, and the per-cycle seed depends only on the campaign seed and
// the epoch. The options codec (controller/phasing_options_codec.hpp): every key round-trips, every key reaches
// the options, unknown and misplaced keys are refused with their path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "allocator/slot_vector.hpp"
#include "astro/core/constants.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/forces/ballistic_drag_force.hpp"
#include "astro/propagation/propagator.hpp"
#include "controller/model_factory.hpp"
#include "controller/phasing_campaign.hpp"
#include "controller/phasing_campaign_state.hpp"
#include "controller/phasing_options_codec.hpp"

namespace dragfleet::controller {
namespace {

using nlohmann::json;
constexpr double kDeg = astro::constants::kDegToRad;
constexpr double kDay = astro::constants::kSecondsPerDay;
const astro::Epoch kEpoch = astro::Epoch::from_utc(2016, 6, 22);

/// Three satellites released at 380 km with a 0.05 m/s along-track spread; their "truth" is the controller's own
/// exponential atmosphere with BCs 40 % below the prior (so the estimator has something to learn) and flies the
/// commanded windows.
struct MiniFleet {
  std::vector<PhasingSatelliteConfig> priors;
  std::vector<astro::CartesianState> states;
  std::vector<std::shared_ptr<HighDragSchedule>> schedules;
  std::shared_ptr<const astro::Atmosphere> atmosphere = make_atmosphere("exponential", nullptr);

  explicit MiniFleet(double raan_rad = 0.0) {
    astro::MeanKeplerian m;
    m.epoch = kEpoch;
    m.a_m = astro::constants::kEarthRadius + 380e3;
    m.i_rad = 97.0 * kDeg;
    m.raan_rad = raan_rad;
    const astro::CartesianState c = astro::mean_to_cartesian(m);
    for (int k = 0; k < 3; ++k) {
      astro::CartesianState s = c;
      s.v_eci_m_s += 0.05 * (0.5 * k - 0.5) * c.v_eci_m_s.normalized();
      states.push_back(s);
      priors.push_back({"sat-0" + std::to_string(k + 1), 90.0, 30.0});
      schedules.push_back(std::make_shared<HighDragSchedule>());
    }
  }
  std::vector<estimator::SatelliteOd> od() const {
    std::vector<estimator::SatelliteOd> out;
    for (std::size_t i = 0; i < states.size(); ++i) out.push_back({priors[i].id, states[i]});
    return out;
  }
  void fly(const PhasingCyclePlan& plan, const astro::Epoch& t0) {
    astro::PropagatorOptions po;
    po.method = astro::IntegrationMethod::kRungeKuttaFehlberg78;
    po.rel_tolerance = 1e-10;
    po.max_step_s = 300.0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      if (const auto* sp = plan.find(priors[i].id)) {
        schedules[i] = std::make_shared<HighDragSchedule>(schedules[i]->replaced_from(t0, sp->schedule));
      }
      astro::ForceModel force(make_gravity("j2"));
      force.add(std::make_shared<astro::BallisticDragForce>(atmosphere, astro::ModeBallisticCoefficients{54.0, 18.0, 27.0}));
      force.set_attitude_law(std::make_shared<ScheduleAttitudeLaw>(schedules[i]));
      states[i] = astro::Propagator(po).propagate_to(force, states[i], {t0 + kDay}).states.back();
    }
  }
};

PhasingCampaignOptions mini_options() {
  PhasingCampaignOptions o;
  o.atmosphere = "exponential";
  o.seed = 42;
  o.controller.gravity = "j2";
  o.controller.horizon_steps = 60;
  o.controller.commands.annealing.k_max = 20000;
  o.slot_tolerance_rad = 1.0 * kDeg;
  o.rate_tolerance_rad_s = 0.2 * kDeg / kDay;
  o.bc_estimation = true;
  return o;
}

std::string windows_text(const PhasingCyclePlan& p) {
  std::string out;
  for (const auto& s : p.satellites) {
    for (const auto& w : s.schedule.windows()) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s %.17g %.17g %.17g;", s.id.c_str(), w.start - kEpoch, w.end - kEpoch, w.duty);
      out += buf;
    }
  }
  return out;
}

/// Runs nine cycles twice - straight through, and restored from the JSON of the state before every cycle - and
/// checks the plans and states agree to the bit; `final` receives the state of the campaign that ran through.
void expect_restored_plans_bit_for_bit(const PhasingCampaignOptions& options, PhasingCampaignState& final,
                                       double raan_rad = 0.0) {
  const std::vector<double> slots = allocator::fixed_spacing_slots(3, 15.0 * kDeg);
  MiniFleet fleet(raan_rad);
  PhasingCampaign straight(fleet.priors, slots, fleet.atmosphere, options);
  PhasingCampaignState carried;
  bool learnt = false;
  for (int day = 0; day < 9; ++day) {
    const astro::Epoch t = kEpoch + day * kDay;
    const auto od = fleet.od();
    const PhasingCyclePlan a = straight.run_cycle(t, od);
    // The other campaign lives one cycle: built from the state the previous one left, as text.
    const std::string text = campaign_state_to_json(carried).dump();
    PhasingCampaign restored(fleet.priors, slots, fleet.atmosphere, options, campaign_state_from_json(json::parse(text)));
    const PhasingCyclePlan b = restored.run_cycle(t, od);
    carried = restored.state();
    ASSERT_EQ(a.status, CycleStatus::kPlanned) << a.message;
    ASSERT_EQ(b.status, CycleStatus::kPlanned) << b.message;
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.fleet_phasing_time_s, b.fleet_phasing_time_s) << "day " << day;
    EXPECT_EQ(windows_text(a), windows_text(b)) << "day " << day;
    ASSERT_EQ(a.ballistics.size(), b.ballistics.size());
    for (std::size_t i = 0; i < a.ballistics.size(); ++i) {
      EXPECT_EQ(a.ballistics[i].bc_low_kg_m2, b.ballistics[i].bc_low_kg_m2) << "day " << day;
      EXPECT_EQ(a.ballistics[i].bc_high_kg_m2, b.ballistics[i].bc_high_kg_m2) << "day " << day;
      learnt = learnt || a.ballistics[i].bc_low_kg_m2 != 90.0;
    }
    EXPECT_EQ(campaign_state_to_json(straight.state()).dump(), campaign_state_to_json(restored.state()).dump());
    fleet.fly(a, t);
  }
  // Six records are needed before the first estimate: by day 8 the estimator has moved off the prior.
  EXPECT_TRUE(learnt);
  final = straight.state();
}

TEST(PhasingCampaign, AStateRestoredFromJsonAfterEveryCyclePlansBitForBitAsTheCampaignThatRanThrough) {
  PhasingCampaignState state;
  expect_restored_plans_bit_for_bit(mini_options(), state);
  EXPECT_EQ(state.cycles_planned, 9);
  // The window keeps only what the estimator reads.
  for (const auto& [id, h] : state.bc_histories) EXPECT_LE(h.epochs.size(), 31u) << id;
}

TEST(PhasingCampaign, TheBcArcsDragIsSampledAgainFromTheReferenceOrbitTheStateCarries) {
  PhasingCampaignState state;
  expect_restored_plans_bit_for_bit(mini_options(), state);  // the elements round-trip through the JSON to the bit
  ASSERT_TRUE(state.plan_reference_mean.has_value());
  ASSERT_TRUE(state.plan_in_force.has_value());
  EXPECT_EQ(state.plan_reference_mean->epoch, state.plan_in_force->epoch);
  // With the same space weather the hindcast is the plan's own step 0, bit for bit (the file forecast's runs do
  // not change).
  MiniFleet fleet;
  PhasingCampaign campaign(fleet.priors, allocator::fixed_spacing_slots(3, 15.0 * kDeg), fleet.atmosphere,
                           mini_options());
  const PhasingCyclePlan plan = campaign.run_cycle(kEpoch, fleet.od());
  ASSERT_EQ(plan.status, CycleStatus::kPlanned) << plan.message;
  EXPECT_EQ(campaign.controller().hindcast_q_ref_pa(plan.authority.reference_mean), plan.authority.q_ref_pa.front());
  // A state written before the elements were kept reads (the arcs then take plan_q_ref_pa); a broken one is refused.
  json doc = campaign_state_to_json(state);
  doc.erase("plan_reference_mean");
  EXPECT_FALSE(campaign_state_from_json(doc).plan_reference_mean.has_value());
  doc = campaign_state_to_json(state);
  doc["plan_reference_mean"]["e"] = 1.5;
  try {
    (void)campaign_state_from_json(doc);
    FAIL() << "accepted e = 1.5";
  } catch (const OptionsError& e) {
    EXPECT_NE(std::string(e.what()).find("plan_reference_mean"), std::string::npos) << e.what();
  }
}

/// The exponential model, refusing epochs before `from` (a space-weather source that no longer covers them).
class AtmosphereFrom final : public astro::Atmosphere {
 public:
  explicit AtmosphereFrom(std::shared_ptr<const astro::Atmosphere> base) : base_(std::move(base)) {}
  astro::AtmosphereSample sample(const astro::Epoch& epoch, const astro::Vec3& r) const override {
    if (epoch < from) throw DataUnavailable("no space weather before the cut");
    return base_->sample(epoch, r);
  }
  astro::Epoch from = kEpoch - 100.0 * kDay;

 private:
  std::shared_ptr<const astro::Atmosphere> base_;
};

TEST(PhasingCampaign, BcArcsWhoseSpaceWeatherIsGoneTakeThePreviousPlansForecastAndSaySo) {
  MiniFleet fleet;
  const auto atmosphere = std::make_shared<AtmosphereFrom>(fleet.atmosphere);
  PhasingCampaign campaign(fleet.priors, allocator::fixed_spacing_slots(3, 15.0 * kDeg), atmosphere, mini_options());
  const PhasingCyclePlan first = campaign.run_cycle(kEpoch, fleet.od());
  ASSERT_EQ(first.status, CycleStatus::kPlanned) << first.message;
  fleet.fly(first, kEpoch);
  atmosphere->from = kEpoch + 0.5 * kDay;  // the previous plan's first orbit is no longer covered
  const PhasingCyclePlan second = campaign.run_cycle(kEpoch + kDay, fleet.od());
  EXPECT_EQ(second.status, CycleStatus::kPlanned) << second.message;
  EXPECT_NE(second.message.find("BC arcs on the previous plan's forecast: no space weather before the cut"),
            std::string::npos)
      << second.message;
  EXPECT_EQ(first.message.find("BC arcs"), std::string::npos) << first.message;
}

TEST(PhasingCampaign, TheFleetsAnchorIsCarriedThroughTheStateAndMovesTheReference) {
  PhasingCampaignOptions o = mini_options();
  o.controller.method = PlanningMethod::kSwitchingFeedback;
  o.controller.state_filter.enabled = true;
  o.controller.keep_target_turn = true;
  o.controller.feedback_anchor = true;
  o.finalise();
  PhasingCampaignState state;
  expect_restored_plans_bit_for_bit(o, state);
  // ... and with the eclipse rule in an orbit with eclipses (the share of high drag left carried too).
  PhasingCampaignOptions eclipse = o;
  eclipse.blackouts.rules = {BlackoutRule::kNoHighDragInEclipse};
  PhasingCampaignState eclipse_state;
  expect_restored_plans_bit_for_bit(eclipse, eclipse_state, 93.0 * kDeg);
  const auto& plan = state.plan_in_force;
  ASSERT_TRUE(plan.has_value());
  // The memory holds the anchor over the filter's span; the reference does not fly the base duty throughout.
  EXPECT_EQ(plan->anchor_error_rad.size(), kFilterMemorySteps + 1);
  EXPECT_EQ(plan->anchor_rate_rad_s.size(), kFilterMemorySteps + 1);
  // The authority-scale filter is carried through the state too (the JSON above compared whole), and nine cycles of
  // commands have narrowed every satellite's scale below its prior (the state filter's authority uncertainty).
  for (const auto& s : plan->satellites) {
    if (s.is_reference) continue;
    ASSERT_TRUE(s.authority_scale.has_value()) << s.id;
    EXPECT_LT(s.authority_scale->satellite_scale_sigma(), o.controller.state_filter.authority_uncertainty) << s.id;
  }
  // A state whose authority scale is cut short is refused with its path, not read as a prior.
  json doc = campaign_state_to_json(state);
  doc["plan_in_force"]["satellites"][1]["authority_scale"] = json::array({1.0, 2.0, 3.0});
  try {
    (void)campaign_state_from_json(doc);
    FAIL() << "accepted an authority scale of 3 numbers";
  } catch (const OptionsError& e) {
    EXPECT_NE(std::string(e.what()).find("plan_in_force.satellites[1].authority_scale"), std::string::npos) << e.what();
  }
  const auto& ref = plan->commands.reference;
  EXPECT_TRUE(std::any_of(ref.begin(), ref.end(), [&](double d) {
    return std::abs(d - o.controller.commands.feedback.reference_duty) > 0.05;
  }));
}

TEST(PhasingCampaign, WithUplinkAtContactsEachSatelliteFliesItsOnBoardCommandsUntilItsUploadEnds) {
  const std::vector<double> slots = allocator::fixed_spacing_slots(3, 15.0 * kDeg);
  MiniFleet fleet;
  PhasingCampaignOptions o = mini_options();
  o.uplink.enabled = true;
  o.uplink.latency_s = 1800.0;
  o.uplink.uplink_duration_s = 120.0;
  GroundStation svalbard{"Svalbard", 78.23 * kDeg, 15.4 * kDeg, 500.0, 5.0 * kDeg};
  EXPECT_THROW(PhasingCampaign(fleet.priors, slots, fleet.atmosphere, o), InvalidArgument);  // no stations
  o.uplink.stations = {svalbard};
  PhasingCampaign campaign(fleet.priors, slots, fleet.atmosphere, o);
  std::map<std::string, HighDragSchedule> on_board;
  for (int day = 0; day < 3; ++day) {
    const astro::Epoch t = kEpoch + day * kDay;
    const PhasingCyclePlan plan = campaign.run_cycle(t, fleet.od());
    ASSERT_EQ(plan.status, CycleStatus::kPlanned) << plan.message;
    for (const auto& sp : plan.satellites) {
      ASSERT_TRUE(sp.uplink.has_value()) << sp.id << " day " << day << ": " << plan.message;  // Svalbard sees a 97 deg orbit every revolution
      EXPECT_EQ(sp.uplink->station, "Svalbard");
      EXPECT_GE(sp.uplink->effective - t, 1800.0 + 120.0 - 1e-6);
      EXPECT_LE(sp.uplink->effective - t, 1800.0 + 120.0 + 2.0 * 5700.0);  // within two revolutions of ready
      // Before the upload ends: what the previous cycle left on board (nothing on day 0).
      for (double x = 0.0; x < sp.uplink->effective - t; x += 60.0) {
        const bool before = on_board.count(sp.id) ? on_board[sp.id].high_drag_at(t + x) : false;
        EXPECT_EQ(sp.schedule.high_drag_at(t + x), before) << sp.id << " day " << day << " +" << x << " s";
      }
      on_board[sp.id] = sp.schedule;
    }
    fleet.fly(plan, t);
  }
  // A network that cannot reach the fleet within the search span: the on-board commands stay, the plan says so.
  o.uplink.stations = {GroundStation{"Equator", 0.0, 0.0, 0.0, 80.0 * kDeg}};
  o.uplink.search_span_s = 3600.0;
  PhasingCampaign blind(fleet.priors, slots, fleet.atmosphere, o, campaign.state());
  const PhasingCyclePlan plan = blind.run_cycle(kEpoch + 3 * kDay, fleet.od());
  ASSERT_EQ(plan.status, CycleStatus::kPlanned) << plan.message;
  EXPECT_NE(plan.message.find("uplink: no usable contact"), std::string::npos) << plan.message;
  for (const auto& sp : plan.satellites) {
    EXPECT_TRUE(sp.uplink_missed);
    for (double x = 0.0; x < 2.0 * kDay; x += 600.0) {
      EXPECT_EQ(sp.schedule.high_drag_at(kEpoch + 3 * kDay + x), on_board[sp.id].high_drag_at(kEpoch + 3 * kDay + x));
    }
  }
}

TEST(PhasingCampaign, WithBlackoutsTheFlownScheduleIsThePlannedOneMinusTheBlackouts) {
  // RAAN 93 deg on 2016-06-22: the Sun (RA 90, dec 23.4 deg) lies in the 97-deg orbit plane (beta ~ 0), so the
  // satellites are in shadow (b + a) / pi = 39.4 % of every orbit at 380 km (asin(R_E / r) = 70.7 deg).
  const std::vector<double> slots = allocator::fixed_spacing_slots(3, 15.0 * kDeg);
  MiniFleet fleet(93.0 * kDeg);
  PhasingCampaignOptions plain = mini_options();
  PhasingCampaignOptions o = plain;
  o.blackouts.rules = {BlackoutRule::kNoHighDragInEclipse};
  o.blackouts.windows = {{"sat-02", kEpoch + 7200.0, kEpoch + 5.0 * 3600.0}};
  PhasingCampaign without(fleet.priors, slots, fleet.atmosphere, plain);
  PhasingCampaign with(fleet.priors, slots, fleet.atmosphere, o);
  const PhasingCyclePlan planned = without.run_cycle(kEpoch, fleet.od());
  const PhasingCyclePlan flown = with.run_cycle(kEpoch, fleet.od());
  ASSERT_EQ(flown.status, CycleStatus::kPlanned) << flown.message;
  ASSERT_EQ(planned.status, CycleStatus::kPlanned) << planned.message;
  std::size_t high_planned = 0, high_flown = 0;
  for (const auto& sp : flown.satellites) {
    const SatelliteCommandPlan* p = planned.find(sp.id);
    ASSERT_NE(p, nullptr);
    double eclipse_s = 0.0;
    for (const auto& b : sp.blackouts) {
      if (b.reason == "eclipse" && b.start < kEpoch + kDay) eclipse_s += std::min(b.end, kEpoch + kDay) - b.start;
    }
    EXPECT_NEAR(eclipse_s / kDay, 0.394, 0.01) << sp.id;
    EXPECT_EQ(std::count_if(sp.blackouts.begin(), sp.blackouts.end(), [](const auto& b) { return b.reason == "operator"; }),
              sp.id == "sat-02" ? 1 : 0);
    for (double x = 0.5; x < 4.0 * kDay; x += 13.0) {
      const astro::Epoch t = kEpoch + x;
      const bool blacked = std::any_of(sp.blackouts.begin(), sp.blackouts.end(),
                                       [&](const auto& b) { return b.start <= t && t < b.end; });
      if (blacked) {
        ASSERT_FALSE(sp.schedule.high_drag_at(t)) << sp.id << " +" << x;
      } else {
        ASSERT_EQ(sp.schedule.high_drag_at(t), p->schedule.high_drag_at(t)) << sp.id << " +" << x;
      }
      if (x > 2.0 * kDay) {
        ASSERT_TRUE(blacked) << sp.id << " +" << x;  // beyond the rules' span: unpredicted
      }
      high_planned += p->schedule.high_drag_at(t);
      high_flown += sp.schedule.high_drag_at(t);
    }
  }
  EXPECT_GT(high_planned, 0u);
  EXPECT_GT(high_flown, 0u);
  EXPECT_LT(high_flown, high_planned);
  EXPECT_NE(flown.message.find("blackouts:"), std::string::npos);
  // The near-contact rule needs the deployment's stations.
  o.blackouts.near_contact_s = 600.0;
  EXPECT_THROW(PhasingCampaign(fleet.priors, slots, fleet.atmosphere, o), InvalidArgument);
}

// The eclipse rule tells the next plan the share of high drag it leaves (issue 24): in the beta ~ 0 orbit above the
// satellites are in shadow 39.4 % of each orbit (closed form, as above), so the next cycle plans with 60.6 % of
// the authority; the share survives the state's JSON round trip and the restored campaign plans as the one that
// ran through.
TEST(PhasingCampaign, AnEclipseRuleTellsTheNextPlanTheShareOfHighDragLeft) {
  const std::vector<double> slots = allocator::fixed_spacing_slots(3, 15.0 * kDeg);
  MiniFleet fleet(93.0 * kDeg);
  PhasingCampaignOptions o = mini_options();
  o.blackouts.rules = {BlackoutRule::kNoHighDragInEclipse};
  PhasingCampaign straight(fleet.priors, slots, fleet.atmosphere, o);
  const PhasingCyclePlan first = straight.run_cycle(kEpoch, fleet.od());
  ASSERT_EQ(first.status, CycleStatus::kPlanned) << first.message;
  ASSERT_EQ(straight.state().high_drag_availability.size(), fleet.priors.size());
  for (const auto& [id, share] : straight.state().high_drag_availability) EXPECT_NEAR(share, 1.0 - 0.394, 0.01) << id;
  const json text = campaign_state_to_json(straight.state());
  const PhasingCampaignState back = campaign_state_from_json(json::parse(text.dump()));
  EXPECT_EQ(back.high_drag_availability, straight.state().high_drag_availability);
  fleet.fly(first, kEpoch);
  PhasingCampaign restored(fleet.priors, slots, fleet.atmosphere, o, back);
  const PhasingCyclePlan a = straight.run_cycle(kEpoch + kDay, fleet.od());
  const PhasingCyclePlan b = restored.run_cycle(kEpoch + kDay, fleet.od());
  ASSERT_EQ(a.status, CycleStatus::kPlanned) << a.message;
  EXPECT_EQ(windows_text(a), windows_text(b));
  // A state written before the share existed reads as every satellite at 1; a share out of (0, 1] is refused.
  json old = text;
  old.erase("high_drag_availability");
  EXPECT_TRUE(campaign_state_from_json(old).high_drag_availability.empty());
  json bad = text;
  bad["high_drag_availability"]["sat-01"] = 0.0;
  EXPECT_THROW(campaign_state_from_json(bad), OptionsError);
}

// Uplink and blackouts together: a blackout posted after the previous upload cannot change what is on board, so it
// applies from the new commands' effective instant on (before it the satellite flies its on-board commands).
TEST(PhasingCampaign, ABlackoutAppliesFromTheUplinkOnNotToTheCommandsOnBoard) {
  const std::vector<double> slots = allocator::fixed_spacing_slots(3, 15.0 * kDeg);
  MiniFleet fleet;
  PhasingCampaignOptions o = mini_options();
  o.uplink.enabled = true;
  o.uplink.stations = {GroundStation{"Svalbard", 78.23 * kDeg, 15.4 * kDeg, 500.0, 5.0 * kDeg}};
  PhasingCampaign first(fleet.priors, slots, fleet.atmosphere, o);
  const PhasingCyclePlan day0 = first.run_cycle(kEpoch, fleet.od());
  ASSERT_EQ(day0.status, CycleStatus::kPlanned) << day0.message;
  fleet.fly(day0, kEpoch);
  // Day 1: every satellite blacked out for the whole day.
  const astro::Epoch t1 = kEpoch + kDay;
  for (const auto& p : fleet.priors) o.blackouts.windows.push_back({p.id, t1, t1 + kDay});
  PhasingCampaign second(fleet.priors, slots, fleet.atmosphere, o, first.state());
  const PhasingCyclePlan day1 = second.run_cycle(t1, fleet.od());
  ASSERT_EQ(day1.status, CycleStatus::kPlanned) << day1.message;
  bool on_board_high = false;
  for (const auto& sp : day1.satellites) {
    ASSERT_TRUE(sp.uplink.has_value()) << sp.id;
    const SatelliteCommandPlan* before = day0.find(sp.id);
    ASSERT_NE(before, nullptr);
    for (double x = 0.0; x < kDay; x += 30.0) {
      const astro::Epoch t = t1 + x;
      if (t < sp.uplink->effective) {
        EXPECT_EQ(sp.schedule.high_drag_at(t), before->schedule.high_drag_at(t)) << sp.id << " +" << x;
        on_board_high = on_board_high || before->schedule.high_drag_at(t);
      } else {
        EXPECT_FALSE(sp.schedule.high_drag_at(t)) << sp.id << " +" << x << " inside the operator's blackout";
      }
    }
    for (const auto& b : sp.blackouts) EXPECT_GE(b.start, sp.uplink->effective) << sp.id;
  }
  EXPECT_TRUE(on_board_high) << "no on-board high drag before an upload: the case was not exercised";
}

TEST(PhasingCampaign, ACycleThatPlansNothingLeavesTheStateAsItWas) {
  MiniFleet fleet;
  PhasingCampaign campaign(fleet.priors, allocator::fixed_spacing_slots(3, 15.0 * kDeg), fleet.atmosphere,
                           mini_options());
  ASSERT_EQ(campaign.run_cycle(kEpoch, fleet.od()).status, CycleStatus::kPlanned);
  const std::string before = campaign_state_to_json(campaign.state()).dump();
  // OD five days old at the cycle epoch: refused (max_od_age 3 days), no new commands.
  const PhasingCyclePlan stale = campaign.run_cycle(kEpoch + 5.0 * kDay, fleet.od());
  EXPECT_EQ(stale.status, CycleStatus::kRefusedStale);
  EXPECT_EQ(campaign_state_to_json(campaign.state()).dump(), before);
}

TEST(PhasingCampaign, TheCycleSeedDependsOnlyOnTheCampaignSeedAndTheEpoch) {
  EXPECT_EQ(cycle_seed(7, kEpoch), cycle_seed(7, kEpoch));
  EXPECT_NE(cycle_seed(7, kEpoch), cycle_seed(8, kEpoch));
  EXPECT_NE(cycle_seed(7, kEpoch), cycle_seed(7, kEpoch + 1e-9 * 1000.0));
  EXPECT_NE(cycle_seed(7, kEpoch), cycle_seed(7, kEpoch + kDay));
}

TEST(CampaignState, MalformedDocumentsAreRefusedWithThePath) {
  json doc = campaign_state_to_json(PhasingCampaignState{});
  doc["version"] = 99;
  EXPECT_THROW((void)campaign_state_from_json(doc), OptionsError);
  doc = campaign_state_to_json(PhasingCampaignState{});
  doc["bc_histories"] = {{"sat-01", {{"epochs", json::array({json::array({1, 2.5})})}}}};
  try {
    (void)campaign_state_from_json(doc);
    FAIL() << "accepted a fraction of 2.5 s";
  } catch (const OptionsError& e) {
    EXPECT_NE(std::string(e.what()).find("bc_histories.sat-01.epochs[0]"), std::string::npos) << e.what();
  }
}

/// Options with every key away from its default (switching feedback, so its keys are in the encoding).
json non_default_settings() {
  return {{"gravity", "zonal:4"}, {"atmosphere", "exponential:1.5"}, {"space_weather_forecast", "persistence"},
          {"seed", 99}, {"horizon_days", 321},
          {"annealing_iterations", 12345}, {"max_od_age_days", 2.0}, {"fit_sample_step_s", 120.0},
          {"slot_tolerance_deg", 0.75}, {"rate_tolerance_deg_per_day", 0.125}, {"planner", "switching_feedback"},
          {"reference_duty", 0.25}, {"feedback_curve_factor", 0.875}, {"release_unreachable_turn", false},
          {"turn_release_gain_days", 45.0}, {"max_turn_releases", 3}, {"feedback_anchor", "reference"},
          {"feedback_approach_days", 7.0}, {"authority_margin", 0.125},
          {"keep_target_turn", false}, {"low_drag_differential", true}, {"reference_time_weight", 2.0},
          {"reallocation_min_gain_fraction", 0.5}, {"reallocation_min_gain_days", 30.0},
          {"station_keeping_duty", 0.375}, {"station_keeping_segment_days", 12},
          {"partial_duty_pulses_per_orbit", 2}, {"state_filter", false}, {"state_filter_authority_uncertainty", 0.5},
          {"state_filter_accel_sigma_fraction", 0.25}, {"od_position_sigma_m", 20.0},
          {"od_velocity_sigma_m_s", 0.02}, {"bc_estimation", false}, {"bc_window_days", 90},
          {"bc_weighted_pooling", true}, {"bc_prior_relative_sigma", 0.25}, {"close_approach_threshold_m", 500.0},
          {"avoid_crossings", true},
          {"close_approach_span_days", 1.5}, {"close_approach_sample_step_s", 120.0},
          {"uplink_at_contacts", true}, {"uplink_latency_min", 30.0}, {"uplink_duration_s", 120.0},
          {"uplink_search_hours", 36.0}, {"uplink_sample_step_s", 30.0},
          {"blackout_rules", {"no_high_drag_in_eclipse", "no_high_drag_in_sunlight"}},
          {"no_high_drag_near_contact_min", 10.0},
          {"blackout_windows", {{{"satellite", "sat-02"}, {"start", "2016-06-23T01:00:00.000000Z"},
                                 {"end", "2016-06-23T02:30:00.500000Z"}}}},
          {"blackout_span_hours", 36.0}, {"blackout_sample_step_s", 30.0}};
}

TEST(PhasingOptionsCodec, SettingsToOptionsToSettingsIsTheIdentityForEveryKey) {
  const json settings = non_default_settings();
  EXPECT_EQ(encode_phasing_options(decode_phasing_options(settings)), settings);
  // The other planners' keys too.
  json annealed = settings;
  for (const char* k : {"reference_duty", "feedback_curve_factor", "release_unreachable_turn", "turn_release_gain_days",
                        "max_turn_releases", "feedback_anchor", "feedback_approach_days"}) {
    annealed.erase(k);
  }
  annealed["planner"] = "fractional_duty";
  annealed["per_pair_arrival"] = true;
  EXPECT_EQ(encode_phasing_options(decode_phasing_options(annealed)), annealed);
  // The fleet's anchor (not with avoid_crossings) and the approach from the tolerance (0).
  json anchored = settings;
  anchored["avoid_crossings"] = false;
  anchored["feedback_anchor"] = "fleet";
  anchored["feedback_approach_days"] = 0.0;
  EXPECT_EQ(encode_phasing_options(decode_phasing_options(anchored)), anchored);
  EXPECT_TRUE(decode_phasing_options(anchored).controller.feedback_anchor);
  EXPECT_EQ(decode_phasing_options(anchored).controller.commands.feedback.approach_distance_rad, 0.75 * kDeg);
  EXPECT_EQ(decode_phasing_options(settings).controller.commands.feedback.approach_distance_rad, 0.0);
  // Every key reaches the options: changing one alone changes the options' encoding.
  const json defaults = encode_phasing_options(decode_phasing_options(json::object()));
  for (const auto& [key, value] : settings.items()) {
    if (key == "planner" || !defaults.contains(key)) continue;
    json one = json::object();
    one[key] = value;
    // (kept turns are what the default release of an unreachable turn needs)
    if (key == "release_unreachable_turn" || key == "keep_target_turn") continue;
    EXPECT_NE(encode_phasing_options(decode_phasing_options(one)), defaults) << key;
  }
}

// Issue 21: per_pair_arrival is on by default with annealed_windows (the common arrival step never phased flock2p
// in closed loop) and off with fractional_duty; an explicit value is kept and round-trips.
TEST(PhasingOptionsCodec, PerPairArrivalIsTheAnnealedPlannersDefault) {
  // (the default planner is the switching feedback, which has no per-pair arrival: every pair arrives on its own)
  EXPECT_FALSE(decode_phasing_options(json::object()).controller.commands.per_pair_arrival);
  EXPECT_TRUE(decode_phasing_options({{"planner", "annealed_windows"}}).controller.commands.per_pair_arrival);
  EXPECT_FALSE(decode_phasing_options({{"planner", "fractional_duty"}}).controller.commands.per_pair_arrival);
  const json off = {{"planner", "annealed_windows"}, {"per_pair_arrival", false}};
  const PhasingCampaignOptions o = decode_phasing_options(off);
  EXPECT_FALSE(o.controller.commands.per_pair_arrival);
  EXPECT_EQ(encode_phasing_options(decode_phasing_options(encode_phasing_options(o))), encode_phasing_options(o));
  EXPECT_FALSE(decode_phasing_options(encode_phasing_options(o)).controller.commands.per_pair_arrival);
}

// Found by fuzz_options_codec (tests/fuzz/corpus/options_codec/regression_rate_tolerance_5_15.json): a value in a
// scaled unit came back one ulp off (5.15 deg/day -> 5.1499999999999995 -> 5.149999999999999), so stored settings
// drifted at every round trip. Every scaled key now gives the operator's decimal back, and stays there.
TEST(PhasingOptionsCodec, ScaledValuesComeBackAsTheOperatorWroteThem) {
  const json settings = {{"rate_tolerance_deg_per_day", 5.15}, {"slot_tolerance_deg", 0.37}, {"max_od_age_days", 2.7},
                         {"reallocation_min_gain_days", 13.3}, {"close_approach_span_days", 1.1},
                         {"uplink_latency_min", 7.7}, {"uplink_search_hours", 30.3}};
  const json once = encode_phasing_options(decode_phasing_options(settings));
  for (const auto& [key, value] : settings.items()) EXPECT_EQ(once.at(key), value) << key;
  EXPECT_EQ(encode_phasing_options(decode_phasing_options(once)), once);
  for (const double x : {5.15, 0.1, 1.0 / 3.0, 7.123456789012345, 1e-5}) {
    for (const SettingsUnit u : {kDays, kMinutes, kHours, kDegrees, kDegreesPerDay}) {
      const double si = from_settings_unit(x, u);
      EXPECT_EQ(from_settings_unit(to_settings_unit(si, u), u), si) << x;
    }
  }
}

TEST(PhasingOptionsCodec, UnknownMistypedAndMisplacedKeysAreRefusedWithTheirPath) {
  auto refused = [](const json& settings, const std::string& path) {
    try {
      (void)decode_phasing_options(settings);
      ADD_FAILURE() << "accepted " << settings.dump();
    } catch (const OptionsError& e) {
      EXPECT_EQ(e.path(), path) << e.what();
    }
  };
  refused({{"horizon_dayz", 100}}, "horizon_dayz");
  refused({{"horizon_days", "100"}}, "horizon_days");
  refused({{"horizon_days", 100.5}}, "horizon_days");
  refused({{"authority_margin", 0.95}}, "authority_margin");
  refused({{"planner", "plan_continuity"}}, "planner");
  refused({{"planner", "annealed_windows"}, {"reference_duty", 0.2}}, "reference_duty");  // no base duty there
  refused({{"planner", "switching_feedback"}, {"per_pair_arrival", true}}, "per_pair_arrival");
  refused({{"planner", "switching_feedback"}, {"feedback_anchor", "fleet"}, {"avoid_crossings", true}}, "feedback_anchor");
  refused({{"planner", "switching_feedback"}, {"feedback_anchor", "satellite"}}, "feedback_anchor");
  refused({{"planner", "annealed_windows"}, {"feedback_anchor", "fleet"}}, "feedback_anchor");  // nor an anchor
  refused({{"gravity", "egm2008"}}, "gravity");
  refused({{"atmosphere", "exponential:-1"}}, "atmosphere");
  refused({{"space_weather_forecast", "oracle"}}, "space_weather_forecast");
  refused({{"space_weather_forecast", true}}, "space_weather_forecast");
  refused({{"plan_continuity", true}}, "plan_continuity");  // removed: measured worse
  refused({{"joint_turns", true}}, "joint_turns");
  refused({{"blackout_rules", {"eclipse_only"}}}, "blackout_rules");
  refused({{"blackout_rules", "no_high_drag_in_eclipse"}}, "blackout_rules");
  refused({{"blackout_rules", {"no_high_drag_in_eclipse", "no_high_drag_in_eclipse"}}}, "blackout_rules");
  refused({{"no_high_drag_near_contact_min", -5}}, "no_high_drag_near_contact_min");
  refused({{"blackout_windows", {{{"satellite", "sat-01"}, {"start", "2016-06-23T01:00:00Z"}}}}},
          "blackout_windows[0].end");
  refused({{"blackout_windows", {{{"satellite", "sat-01"}, {"start", "2016-06-23T01:00:00Z"},
                                  {"end", "2016-06-23T00:00:00Z"}}}}},
          "blackout_windows[0].end");
  refused({{"blackout_windows", {{{"satellite", "sat-01"}, {"start", "yesterday"}, {"end", "2016-06-23T00:00:00Z"}}}}},
          "blackout_windows[0].start");
  refused({{"blackout_windows", {{{"satellite", "sat-01"}, {"start", "2016-06-23T01:00:00Z"},
                                  {"end", "2016-06-23T02:00:00Z"}, {"mode", "low"}}}}},
          "blackout_windows[0].mode");
}

}  // namespace
}  // namespace dragfleet::controller
