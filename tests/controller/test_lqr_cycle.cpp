// The LQR rendezvous cycle (controller/lqr_cycle.hpp), the one code path of dragfleetd's lqr runner and the sim/lqr
// closed loop, on Mazal et al. (JGCD 2016) case I geometry:
//   * w is Eq. 11-12 of the Brouwer mean elements of the OD (or the relative mean longitude, D'Amico Eq. 2.2);
//   * the schedule is the controller's own closed loop on its mean model (command_gen/lqr/pitch_schedule.hpp) with
//     the gain at the linearisation reference, and its first command is Eq. 41 for a chaser 20 deg behind;
//   * the reference a0 = a_bar_T(t0) is fixed at the first cycle and carried (Mazal Sec. III A), unless given;
//   * OD older than the cycle is brought to it with J2 alone; stale OD is refused without touching the state;
//   * the decay estimate inverts Eq. 16 over the angles the previous cycle commanded;
//   * a rendezvous rebuilt every cycle from its state's JSON plans exactly as one that kept it in memory;
//   * blackouts (issue 24): the eclipse rule's intervals are the Earth's shadow (conical penumbra of
//     astro/ephemeris, Montenbruck & Gill 3.4.2) along an independent J2 propagation of each OD at 1e-12, inside
//     every interval and 2 s outside its ends; the schedule flies 90 deg inside each; operator windows follow the
//     satellites' ids; the near-contact rule needs stations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/ephemeris/eclipse.hpp"
#include "astro/ephemeris/sun_position.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/propagation/force_model.hpp"
#include "astro/propagation/propagator.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "controller/lqr_cycle.hpp"
#include "controller/lqr_cycle_state.hpp"
#include "controller/model_factory.hpp"

namespace dragfleet::controller {
namespace {

namespace lqr = command_gen::lqr;
using astro::constants::kDegToRad;
constexpr double kDay = 86400.0;

const astro::Epoch kT0 = astro::Epoch::from_utc(2010, 1, 11, 12, 23, 0.0);

/// Mazal Sec. IV, Table 1 case I: mean elements at t (the target 20 deg ahead, 10 m higher).
astro::MeanKeplerian mean_of(bool target, const astro::Epoch& t, double da_m = 0.0, double dm_rad = 0.0) {
  astro::MeanKeplerian m;
  m.epoch = t;
  m.a_m = (target ? 6800.01e3 : 6800.0e3) + da_m;
  m.e = target ? 0.001 : 0.0005;
  m.i_rad = 10.0 * kDegToRad;
  m.M_rad = (target ? 20.0 * kDegToRad : 0.0) + dm_rad;
  return m;
}

astro::CartesianState od_of(bool target, const astro::Epoch& t, double da_m = 0.0, double dm_rad = 0.0) {
  return astro::mean_to_cartesian(mean_of(target, t, da_m, dm_rad));
}

LqrCycleOptions case_one() {
  LqrCycleOptions o;
  o.densities = lqr::NominalDensities{};  // rho* = 1.1e-12 both (Mazal Sec. IV)
  return o;
}

TEST(LqrCycle, PlansTheControllersOwnPredictionFromTheMeanElementsOfTheOd) {
  LqrRendezvous r(case_one(), 5.0);
  const astro::CartesianState c = od_of(false, kT0), t = od_of(true, kT0);
  const LqrCyclePlan plan = r.run_cycle(kT0, c, t);
  ASSERT_EQ(plan.status, LqrCycleStatus::kPlanned) << plan.message;
  // w of Eq. 11-12 from the Brouwer mean elements of the OD.
  const astro::MeanKeplerian mc = astro::cartesian_to_mean_keplerian(c), mt = astro::cartesian_to_mean_keplerian(t);
  const lqr::MeanRelativeState w = lqr::mean_relative_state(mc, mt);
  EXPECT_EQ(plan.w.delta_theta_rad, w.delta_theta_rad);
  EXPECT_EQ(plan.w.delta_a_m, w.delta_a_m);
  EXPECT_NEAR(plan.w.delta_theta_rad, -20.0 * kDegToRad, 1e-9);
  // The controller at a0 = a_bar_T(t0), i_T (Mazal Sec. IV), with the options' geometry and nominal model.
  EXPECT_EQ(plan.config.plant.a0_m, mt.a_m);
  EXPECT_EQ(plan.config.plant.inclination_rad, mt.i_rad);
  EXPECT_EQ(plan.config.geometry.mass_kg, 5.0);
  EXPECT_EQ(plan.config.densities.rho_chaser_kg_m3, 1.1e-12);
  EXPECT_EQ(plan.density_source, "options");
  // The schedule is plan_pitch_schedule of that controller, sample for sample.
  const lqr::LqrController controller(plan.config);
  EXPECT_EQ(plan.k1_per_m_rad, controller.gain().k1_per_m_rad());
  lqr::PitchScheduleOptions so;
  so.step_s = 600.0;
  so.horizon_s = kDay;
  const lqr::PitchSchedule expected = lqr::plan_pitch_schedule(controller, w, so);
  ASSERT_EQ(plan.schedule.samples.size(), 145u);
  for (std::size_t j = 0; j < expected.samples.size(); ++j) {
    EXPECT_EQ(plan.schedule.samples[j].t_s, expected.samples[j].t_s);
    EXPECT_EQ(plan.schedule.samples[j].beta_chaser_rad, expected.samples[j].beta_chaser_rad) << j;
    EXPECT_EQ(plan.schedule.samples[j].beta_target_rad, expected.samples[j].beta_target_rad) << j;
  }
  // Chaser 20 deg behind: the lower saturation of Eq. 41, beta_C = psi, beta_T = 90 deg, all day long.
  EXPECT_EQ(plan.schedule.samples[0].saturation, lqr::Saturation::kLower);
  EXPECT_NEAR(plan.schedule.samples[0].beta_chaser_rad, std::atan(0.01 / 0.06), 1e-15);
  EXPECT_NEAR(plan.schedule.samples[0].beta_target_rad, 0.5 * astro::constants::kPi, 1e-15);
  EXPECT_EQ(plan.saturated_steps, 145u);
  EXPECT_FALSE(plan.settling_time_s.has_value());
}

TEST(LqrCycle, TheLinearisationReferenceIsFixedAtTheFirstCycleAndCarried) {
  LqrRendezvous r(case_one(), 5.0);
  const LqrCyclePlan first = r.run_cycle(kT0, od_of(false, kT0), od_of(true, kT0));
  ASSERT_TRUE(r.state().a0_m.has_value());
  EXPECT_EQ(*r.state().a0_m, first.target_mean.a_m);
  EXPECT_EQ(*r.state().inclination_rad, first.target_mean.i_rad);
  EXPECT_EQ(*r.state().reference_epoch, kT0);
  // A day later both have decayed 25 m: the plant keeps a0 = a_bar_T(t0).
  const astro::Epoch t1 = kT0 + kDay;
  const LqrCyclePlan second = r.run_cycle(t1, od_of(false, t1, -25.0), od_of(true, t1, -25.0));
  ASSERT_EQ(second.status, LqrCycleStatus::kPlanned);
  EXPECT_LT(second.target_mean.a_m, first.target_mean.a_m - 20.0);
  EXPECT_EQ(second.config.plant.a0_m, first.config.plant.a0_m);
  EXPECT_EQ(r.state().cycles_planned, 2);
  EXPECT_EQ(*r.state().last_cycle_epoch, t1);
  // Options fix them instead.
  LqrCycleOptions o = case_one();
  o.a0_m = 6790e3;
  o.inclination_rad = 0.2;
  LqrRendezvous fixed(o, 5.0);
  const LqrCyclePlan p = fixed.run_cycle(kT0, od_of(false, kT0), od_of(true, kT0));
  EXPECT_EQ(p.config.plant.a0_m, 6790e3);
  EXPECT_EQ(p.config.plant.inclination_rad, 0.2);
}

TEST(LqrCycle, OlderOdIsPropagatedWithJ2AndStaleOdIsRefused) {
  LqrRendezvous r(case_one(), 5.0);
  const astro::Epoch t_od = kT0 - 3600.0;
  const astro::CartesianState c = od_of(false, t_od), t = od_of(true, t_od);
  const LqrCyclePlan plan = r.run_cycle(kT0, c, t);
  ASSERT_EQ(plan.status, LqrCycleStatus::kPlanned) << plan.message;
  const astro::ForceModel force(make_gravity("j2"));
  const astro::Propagator propagator;
  const astro::MeanKeplerian mc = astro::cartesian_to_mean_keplerian(propagator.propagate(force, c, kT0).final_state);
  const astro::MeanKeplerian mt = astro::cartesian_to_mean_keplerian(propagator.propagate(force, t, kT0).final_state);
  EXPECT_EQ(plan.chaser_mean.a_m, mc.a_m);
  EXPECT_EQ(plan.w.delta_theta_rad, lqr::mean_relative_state(mc, mt).delta_theta_rad);
  // 3 days and a second: refused, the state as it was.
  const LqrCycleState before = r.state();
  const astro::Epoch late = kT0 + 3.0 * kDay + 1.0;
  const LqrCyclePlan stale = r.run_cycle(late, od_of(false, late), od_of(true, kT0));
  EXPECT_EQ(stale.status, LqrCycleStatus::kRefusedStale);
  EXPECT_NE(stale.message.find("target"), std::string::npos) << stale.message;
  EXPECT_TRUE(r.state() == before);
  // OD after the cycle epoch, and a cycle before the last planned one, are broken contracts.
  EXPECT_THROW((void)r.run_cycle(kT0 + 10.0, od_of(false, kT0 + 20.0), od_of(true, kT0)), InvalidArgument);
  EXPECT_THROW((void)r.run_cycle(kT0 - 10.0, od_of(false, kT0 - 10.0), od_of(true, kT0 - 10.0)), InvalidArgument);
}

TEST(LqrCycle, RelativeMeanLongitudeAddsTheNodeDifference) {
  // D'Amico (2010) Eq. 2.2: delta lambda = Delta u + cos(i) Delta Omega; Mazal Eq. 11 is Delta u alone.
  astro::MeanKeplerian c, t;
  c.a_m = t.a_m = 6800e3;
  c.i_rad = t.i_rad = 10.0 * kDegToRad;
  c.raan_rad = 1e-3;
  c.argp_rad = 0.2;
  c.M_rad = 0.1;
  t.argp_rad = 0.25;
  t.M_rad = 0.05;
  const lqr::MeanRelativeState paper = lqr_relative_state(c, t, LqrRelativeAngle::kArgumentOfLatitude);
  const lqr::MeanRelativeState rml = lqr_relative_state(c, t, LqrRelativeAngle::kRelativeMeanLongitude);
  EXPECT_NEAR(paper.delta_theta_rad, 0.0, 1e-15);
  EXPECT_NEAR(rml.delta_theta_rad, std::cos(10.0 * kDegToRad) * 1e-3, 1e-15);
  EXPECT_EQ(rml.delta_a_m, paper.delta_a_m);
}

/// int_0^T C_B0* cos(beta - psi) dt over held angles (Mazal Eq. 4 written out: S0 = sqrt(S1^2 + S2^2), psi =
/// atan(S2/S1), C_B0* = C_D* S0 / 2m), independent of command_gen's DragGeometry.
double held_u_integral(const lqr::PitchSchedule& s, bool chaser, double t_end_s) {
  const double s0 = std::hypot(0.06, 0.01), psi = std::atan2(0.01, 0.06), cb0 = 2.2 * s0 / (2.0 * 5.0);
  double sum = 0.0;
  for (std::size_t j = 0; j + 1 < s.samples.size(); ++j) {
    const double t0 = s.samples[j].t_s, t1 = std::min(s.samples[j + 1].t_s, t_end_s);
    if (t1 <= t0) break;
    sum += cb0 * std::cos((chaser ? s.samples[j].beta_chaser_rad : s.samples[j].beta_target_rad) - psi) * (t1 - t0);
  }
  return sum;
}

TEST(LqrCycle, TheDensityEstimateInvertsEquation16OverTheCommandedAngles) {
  LqrCycleOptions o = case_one();
  o.estimate_density = true;
  o.density_estimate_gain = 0.5;
  LqrRendezvous r(o, 5.0);
  // Day 0: the chaser 1 deg behind, 40 m low, so that the day's schedule is not saturated throughout.
  const LqrCyclePlan p0 = r.run_cycle(kT0, od_of(false, kT0, -40.0, 19.0 * kDegToRad), od_of(true, kT0));
  ASSERT_EQ(p0.status, LqrCycleStatus::kPlanned);
  EXPECT_EQ(p0.density_source, "options");  // nothing observed yet
  ASSERT_TRUE(r.state().arc.has_value());
  EXPECT_FALSE(r.state().density_estimate.has_value());
  // Day 1: each satellite has lost what Eq. 16 says for rho_C = 2.0e-12 and rho_T = 1.5e-12 under the angles
  // the day-0 schedule commanded. The Brouwer round trip of the test's states costs ~1 cm of a_bar.
  const double a0 = p0.config.plant.a0_m, k = 2.0 * std::sqrt(astro::constants::kMuEarth * a0);
  const double da_c = -k * 2.0e-12 * held_u_integral(p0.schedule, true, kDay);
  const double da_t = -k * 1.5e-12 * held_u_integral(p0.schedule, false, kDay);
  const astro::Epoch t1 = kT0 + kDay;
  const LqrCyclePlan p1 = r.run_cycle(t1, od_of(false, t1, -40.0 + da_c, 19.0 * kDegToRad), od_of(true, t1, da_t));
  ASSERT_EQ(p1.status, LqrCycleStatus::kPlanned);
  ASSERT_TRUE(p1.arc_densities.has_value());
  const double obs_c = -(p1.chaser_mean.a_m - p0.chaser_mean.a_m) / (k * held_u_integral(p0.schedule, true, kDay));
  EXPECT_NEAR(p1.arc_densities->rho_chaser_kg_m3, obs_c, 1e-9 * obs_c);  // Eq. 16 inverted, to rounding
  EXPECT_NEAR(p1.arc_densities->rho_chaser_kg_m3, 2.0e-12, 2e-3 * 2.0e-12);  // what the test imposed
  EXPECT_NEAR(p1.arc_densities->rho_target_kg_m3, 1.5e-12, 2e-3 * 1.5e-12);
  // The first estimate is the arc's own; the controller plans with it (the gain does not depend on it).
  EXPECT_EQ(p1.density_source, "decay estimate");
  EXPECT_EQ(p1.config.densities.rho_chaser_kg_m3, p1.arc_densities->rho_chaser_kg_m3);
  EXPECT_EQ(p1.k2_per_m2, p0.k2_per_m2);
  // Day 2 with rho_C = 3e-12: blended with gain 0.5.
  const double da_c2 = -k * 3.0e-12 * held_u_integral(p1.schedule, true, kDay);
  const double da_t2 = -k * 1.5e-12 * held_u_integral(p1.schedule, false, kDay);
  const astro::Epoch t2 = t1 + kDay;
  const LqrCyclePlan p2 =
      r.run_cycle(t2, od_of(false, t2, -40.0 + da_c + da_c2, 19.0 * kDegToRad), od_of(true, t2, da_t + da_t2));
  ASSERT_TRUE(p2.arc_densities.has_value());
  EXPECT_NEAR(p2.arc_densities->rho_chaser_kg_m3, 3.0e-12, 2e-3 * 3.0e-12);
  EXPECT_DOUBLE_EQ(p2.config.densities.rho_chaser_kg_m3,
                   0.5 * p1.config.densities.rho_chaser_kg_m3 + 0.5 * p2.arc_densities->rho_chaser_kg_m3);
  // An arc longer than the schedule that was flown says nothing: the estimate stays.
  const astro::Epoch t4 = t2 + 2.0 * kDay;
  const LqrCyclePlan p4 = r.run_cycle(t4, od_of(false, t4, -100.0, 19.0 * kDegToRad), od_of(true, t4, -100.0));
  EXPECT_FALSE(p4.arc_densities.has_value());
  EXPECT_EQ(p4.config.densities.rho_chaser_kg_m3, p2.config.densities.rho_chaser_kg_m3);
}

TEST(LqrCycle, ARendezvousRebuiltFromItsJsonStateEveryCyclePlansExactlyTheSame) {
  // What dragfleetd does: the state goes into the plan's details as JSON text and the next cycle starts from it.
  LqrCycleOptions o = case_one();
  o.estimate_density = true;
  LqrRendezvous kept(o, 5.0);
  LqrCycleState stored;
  for (int day = 0; day < 6; ++day) {
    const astro::Epoch t = kT0 + day * kDay;
    const astro::CartesianState c = od_of(false, t, -30.0 * day, 19.5 * kDegToRad + 1e-4 * day);
    const astro::CartesianState g = od_of(true, t, -28.0 * day);
    LqrRendezvous rebuilt(o, 5.0, {}, lqr_state_from_json(nlohmann::json::parse(lqr_state_to_json(stored).dump())));
    const LqrCyclePlan a = kept.run_cycle(t, c, g);
    const LqrCyclePlan b = rebuilt.run_cycle(t, c, g);
    stored = rebuilt.state();
    ASSERT_EQ(a.status, LqrCycleStatus::kPlanned);
    EXPECT_TRUE(kept.state() == rebuilt.state()) << day;
    EXPECT_EQ(a.config.densities.rho_chaser_kg_m3, b.config.densities.rho_chaser_kg_m3) << day;
    ASSERT_EQ(a.schedule.samples.size(), b.schedule.samples.size());
    for (std::size_t j = 0; j < a.schedule.samples.size(); ++j) {
      EXPECT_EQ(a.schedule.samples[j].beta_chaser_rad, b.schedule.samples[j].beta_chaser_rad) << day << " " << j;
      EXPECT_EQ(a.schedule.samples[j].beta_target_rad, b.schedule.samples[j].beta_target_rad) << day << " " << j;
    }
  }
  EXPECT_EQ(stored.cycles_planned, 6);
  EXPECT_TRUE(stored.density_estimate.has_value());
}

TEST(LqrCycle, WithoutDensitiesTheNrlmsise00OrbitAverageIsTheNominalModel) {
  auto atm = std::make_shared<astro::Nrlmsise00Atmosphere>(std::make_shared<astro::ConstantSpaceWeather>(150.0, 150.0, 15.0));
  LqrCycleOptions o;  // no densities
  EXPECT_THROW(LqrRendezvous(o, 5.0), InvalidArgument);  // and no model to average
  LqrRendezvous r(o, 5.0, atm);
  const LqrCyclePlan p = r.run_cycle(kT0, od_of(false, kT0), od_of(true, kT0));
  ASSERT_EQ(p.status, LqrCycleStatus::kPlanned);
  EXPECT_EQ(p.density_source, "NRLMSISE-00 orbit average");
  EXPECT_EQ(p.config.densities.rho_chaser_kg_m3, orbit_average_density(*atm, p.chaser_mean));
  EXPECT_EQ(p.config.densities.rho_target_kg_m3, orbit_average_density(*atm, p.target_mean));
  EXPECT_GT(p.config.densities.rho_chaser_kg_m3, 1e-13);
  EXPECT_LT(p.config.densities.rho_chaser_kg_m3, 1e-11);
  // One mass for both satellites, and options that cannot make a controller, are refused up front.
  EXPECT_THROW(LqrRendezvous(case_one(), 0.0), InvalidArgument);
  LqrCycleOptions bad = case_one();
  bad.s2_m2 = 0.07;
  EXPECT_THROW(LqrRendezvous(bad, 5.0), InvalidArgument);
}

/// [rad] The penumbra margin of the satellite at t, its OD propagated with J2 at tight tolerances (> 0 sunlit).
double shadow_margin(const astro::CartesianState& od, const astro::Epoch& t) {
  astro::PropagatorOptions po;
  po.rel_tolerance = 1e-12;
  po.abs_tolerance = 1e-6;
  const astro::ForceModel force(make_gravity("j2"));
  const auto r = astro::Propagator(po).propagate(force, od, t);
  EXPECT_TRUE(r.ok()) << r.message;
  return astro::conical_shadow(r.final_state.r_eci_m,
                               astro::sun_position_gcrf_m(t, *astro::EarthOrientation::standard()))
      .penumbra_margin_rad;
}

TEST(LqrCycle, TheEclipseRuleFixesThePitchInEveryShadowPassOfThePredictedOrbit) {
  LqrCycleOptions o = case_one();
  o.blackouts.rules = {BlackoutRule::kNoHighDragInEclipse};
  LqrRendezvous r(o, 5.0);
  const astro::CartesianState od[2] = {od_of(false, kT0), od_of(true, kT0)};
  const LqrCyclePlan plan = r.run_cycle(kT0, od[0], od[1]);
  ASSERT_EQ(plan.status, LqrCycleStatus::kPlanned) << plan.message;
  EXPECT_NE(plan.message.find("blackouts: "), std::string::npos) << plan.message;
  const astro::Epoch end = kT0 + kDay;
  for (int k = 0; k < 2; ++k) {
    const std::vector<Blackout>& list = k == 0 ? plan.chaser_blackouts : plan.target_blackouts;
    // One shadow pass per 93.0-min orbit: 15 or 16 in a day, each ~35 min at this beta angle.
    EXPECT_GE(list.size(), 15u) << k;
    EXPECT_LE(list.size(), 16u) << k;
    for (const Blackout& b : list) {
      EXPECT_EQ(b.reason, "eclipse");
      const bool clipped = b.start <= kT0 || b.end >= end;
      if (!clipped) {
        EXPECT_GT(b.end - b.start, 30.0 * 60.0);
        EXPECT_LT(b.end - b.start, 40.0 * 60.0);
        EXPECT_GT(shadow_margin(od[k], b.start - 2.0), 0.0) << b.start.to_iso8601_utc(3);
        EXPECT_GT(shadow_margin(od[k], b.end + 2.0), 0.0) << b.end.to_iso8601_utc(3);
      }
      for (int q = 1; q < 8; ++q) {
        const astro::Epoch t = b.start + (b.end - b.start) * q / 8.0;
        EXPECT_LT(shadow_margin(od[k], t), 0.0) << t.to_iso8601_utc(3);
      }
    }
  }
  // The schedule flies 90 deg in every piece inside a blackout, the command elsewhere; the blackout boundaries
  // inside a hold are samples of their own.
  std::size_t inside = 0, splits = 0;
  for (std::size_t j = 0; j + 1 < plan.schedule.samples.size(); ++j) {
    const auto& x = plan.schedule.samples[j];
    const astro::Epoch mid = kT0 + 0.5 * (x.t_s + plan.schedule.samples[j + 1].t_s);
    const auto covers = [&](const std::vector<Blackout>& list) {
      return std::any_of(list.begin(), list.end(), [&](const Blackout& b) { return b.start <= mid && mid < b.end; });
    };
    EXPECT_EQ(x.chaser_blackout, covers(plan.chaser_blackouts)) << j;
    EXPECT_EQ(x.target_blackout, covers(plan.target_blackouts)) << j;
    if (x.chaser_blackout) EXPECT_EQ(x.beta_chaser_rad, lqr::kBlackoutPitchRad) << j;
    if (x.target_blackout) EXPECT_EQ(x.beta_target_rad, lqr::kBlackoutPitchRad) << j;
    inside += x.chaser_blackout;
    splits += !x.hold_start;
  }
  EXPECT_GT(inside, 40u);
  EXPECT_GT(splits, 40u);
  // Chaser 20 deg behind (Eq. 41: chaser at psi, target at 90 deg): in its shadow the chaser too is at 90 deg.
  EXPECT_EQ(plan.saturated_steps, 145u);
}

TEST(LqrCycle, OperatorWindowsFollowTheSatellitesIdsAndTheArcKeepsTheSplitTimes) {
  LqrCycleOptions o = case_one();
  o.estimate_density = true;
  o.blackouts.windows = {{"sat-b", kT0 + 3630.0, kT0 + 7200.0}, {"sat-c", kT0, kT0 + kDay}};
  LqrRendezvous r(o, 5.0);
  const LqrCyclePlan plan = r.run_cycle(kT0, od_of(false, kT0), od_of(true, kT0), {"sat-a", "sat-b"});
  ASSERT_EQ(plan.status, LqrCycleStatus::kPlanned) << plan.message;
  EXPECT_TRUE(plan.chaser_blackouts.empty());
  ASSERT_EQ(plan.target_blackouts.size(), 1u);
  EXPECT_EQ(plan.target_blackouts[0].reason, "operator");
  double fixed_s = 0.0;
  for (std::size_t j = 0; j + 1 < plan.schedule.samples.size(); ++j) {
    const auto& x = plan.schedule.samples[j];
    EXPECT_FALSE(x.chaser_blackout);
    if (x.target_blackout) {
      EXPECT_EQ(x.beta_target_rad, lqr::kBlackoutPitchRad);
      fixed_s += plan.schedule.samples[j + 1].t_s - x.t_s;
    }
    if (!x.hold_start) EXPECT_EQ(x.t_s, 3630.0);  // the window starts 30 s into the 7th hold
  }
  EXPECT_EQ(fixed_s, 3570.0);
  // The decay arc keeps the split sample times, and the state's JSON keeps them exactly.
  ASSERT_TRUE(r.state().arc.has_value());
  EXPECT_EQ(r.state().arc->t_s.size(), plan.schedule.samples.size());
  EXPECT_EQ(lqr_state_from_json(nlohmann::json::parse(lqr_state_to_json(r.state()).dump())), r.state());
  EXPECT_THROW(r.run_cycle(kT0 + kDay, od_of(false, kT0 + kDay), od_of(true, kT0 + kDay), {"x", "x"}), InvalidArgument);
}

TEST(LqrCycle, TheNearContactRuleNeedsGroundStations) {
  LqrCycleOptions o = case_one();
  o.blackouts.near_contact_s = 600.0;
  EXPECT_THROW(LqrRendezvous(o, 5.0), InvalidArgument);
  o.stations = {GroundStation{"Svalbard", 78.23 * kDegToRad, 15.39 * kDegToRad, 500.0, 5.0 * kDegToRad}};
  EXPECT_NO_THROW(LqrRendezvous(o, 5.0));
}

}  // namespace
}  // namespace dragfleet::controller
