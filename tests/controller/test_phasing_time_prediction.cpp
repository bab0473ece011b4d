// The phasing-time prediction (controller/phasing_time_prediction.hpp) and the remaining lifetime
// (controller/decay_lifetime.hpp). References:
//  - constant and equal authorities a, from rest to a target D ahead: the flip-flop of Foster et al. (Planet)
//    Appendix B is T = 2 sqrt(D / (f a)) for an authority factor f, monotone in f, so with a fleet-wide factor
//    f = 1 + s z (z standard normal) the time's q-quantile is T(1 + s z_{1-q}) in closed form;
//  - the switching-feedback law's flip-flop against allocator::solve_flip_flop_closed_form (Eq. 8-11) with the law's
//    accelerations c (a - d0 r) and c d0 r;
//  - the lifetime against t = H / |k| (1 - exp(-(h0 - h_re) / H)) inside one band of Vallado Table 8-4, and against
//    Simpson's rule on 1 / rho of astro::ExponentialAtmosphere::table_density over the whole descent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>

#include "allocator/flip_flop.hpp"
#include "allocator/slot_vector.hpp"
#include "astro/atmosphere/exponential_atmosphere.hpp"
#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/spaceweather/cssi_space_weather.hpp"
#include "controller/decay_lifetime.hpp"
#include "controller/phasing_controller.hpp"
#include "controller/phasing_time_prediction.hpp"

using namespace dragfleet;
using namespace dragfleet::controller;

namespace {

constexpr double kDay = 86400.0;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kZ90 = 1.2815515655446004;  // standard normal 0.9 quantile
const double kInf = std::numeric_limits<double>::infinity();

/// One pair per distance, from rest, constant authority a for the satellite and the reference, the plan's own times
/// the closed form (kappa = 1), no state noise, no individual authority error.
PredictionProblem from_rest(const std::vector<double>& distances_rad, double a, std::size_t horizon_steps = 400) {
  PredictionProblem p;
  p.step_s = kDay;
  p.horizon_steps = horizon_steps;
  p.reference_authority_rad_s2 = {a};
  p.reference_authority_sigma = 0.0;
  p.seed = 7;
  for (std::size_t i = 0; i < distances_rad.size(); ++i) {
    PredictionPair q;
    q.id = "sat-" + std::to_string(i);
    q.target_theta_rad = distances_rad[i];
    q.authority_rad_s2 = {a};
    q.authority_sigma = 0.0;
    q.planned_time_s = 2.0 * std::sqrt(distances_rad[i] / a);
    p.pairs.push_back(q);
  }
  return p;
}

const double kA = 0.2 * kDeg / kDay / kDay;  // 0.2 deg/day^2

}  // namespace

TEST(PhasingTimePrediction, QuantilesMatchTheFlipFlopClosedFormUnderAFleetWideAuthorityFactor) {
  const double d = 60.0 * kDeg;
  PredictionProblem p = from_rest({20.0 * kDeg, d, 35.0 * kDeg}, kA);
  PredictionOptions o;
  o.samples = 4000;
  o.common_authority_sigma = 0.3;
  const PhasingTimePrediction r = predict_phasing_time(p, o);
  // The fleet's time is its farthest pair's; T decreases with f, so P10 of T is T at f's P90.
  auto t = [&](double f) { return 2.0 * std::sqrt(d / (kA * f)); };
  EXPECT_NEAR(r.p50_s / t(1.0), 1.0, 0.02);
  EXPECT_NEAR(r.p10_s / t(1.0 + 0.3 * kZ90), 1.0, 0.02);
  EXPECT_NEAR(r.p90_s / t(1.0 - 0.3 * kZ90), 1.0, 0.02);
  EXPECT_NEAR(r.nominal_s / t(1.0), 1.0, 1e-6);
  EXPECT_EQ(r.status, PredictionStatus::kConverged) << r.message;
  EXPECT_EQ(r.capped_samples, 0);
  RecordProperty("p10_p50_p90_days", std::to_string(r.p10_s / kDay) + " " + std::to_string(r.p50_s / kDay) + " " +
                                         std::to_string(r.p90_s / kDay));
}

TEST(PhasingTimePrediction, ThePlansOwnArrivalCalibratesTheLaw) {
  // The plan arrives 1.5 x later than the flip-flop: the prediction scales every sample by that.
  PredictionProblem p = from_rest({40.0 * kDeg}, kA);
  p.pairs[0].planned_time_s *= 1.5;
  PredictionOptions o;
  o.samples = 2000;
  const PhasingTimePrediction r = predict_phasing_time(p, o);
  const double t = 1.5 * 2.0 * std::sqrt(40.0 * kDeg / kA);
  EXPECT_NEAR(r.nominal_s / t, 1.0, 1e-6);
  EXPECT_NEAR(r.p50_s / t, 1.0, 0.02);
}

TEST(PhasingTimePrediction, TheSwitchingFeedbackLawIsTheFlipFlopOfItsOwnAccelerations) {
  const double d0 = 0.3, c = 0.8;
  PredictionProblem p = from_rest({30.0 * kDeg}, kA);
  p.reference_duty = d0;
  p.curve_factor = c;
  const allocator::FlipFlopSolution ff = allocator::solve_flip_flop_closed_form(
      {0.0, 0.0, 30.0 * kDeg, 0.0}, c * (kA - d0 * kA), c * d0 * kA);
  ASSERT_EQ(ff.status, allocator::FlipFlopStatus::kSolved);
  p.pairs[0].planned_time_s = ff.total_s;  // kappa = 1 if the law is the closed form
  PredictionOptions o;
  o.common_authority_sigma = 0.0;
  const PhasingTimePrediction r = predict_phasing_time(p, o);
  EXPECT_NEAR(r.nominal_s / ff.total_s, 1.0, 1e-6);
  EXPECT_NEAR(r.p10_s / ff.total_s, 1.0, 1e-6);
  EXPECT_NEAR(r.p90_s / ff.total_s, 1.0, 1e-6);
}

TEST(PhasingTimePrediction, TheMeanAuthorityClosedFormAgainstAlgorithm1OnAVaryingProfile) {
  // The law in closed form with the authorities' means over the manoeuvre, against Algorithm 1's line search on the
  // step-wise profiles themselves (allocator::solve_flip_flop_line_search, exact motion inside the steps): a
  // +-30 % authority ramp over 200 days, targets 20-120 deg from rest and from a drift. No plan arrival (kappa 1).
  double worst = 0.0;
  for (const double d_deg : {20.0, 60.0, 120.0}) {
    for (const double rate : {0.0, -0.3 * kDeg / kDay}) {
      PredictionProblem p = from_rest({d_deg * kDeg}, kA, 200);
      p.reference_authority_rad_s2.clear();
      p.pairs[0].authority_rad_s2.clear();
      for (int k = 0; k < 200; ++k) {
        p.reference_authority_rad_s2.push_back(kA * (0.7 + 0.6 * k / 199.0));
        p.pairs[0].authority_rad_s2.push_back(kA * (1.3 - 0.6 * k / 199.0));
      }
      p.pairs[0].theta_dot_rad_s = rate;
      p.pairs[0].planned_time_s = kInf;  // beyond the horizon: the flip-flop times a factor, here 1
      PredictionOptions o;
      o.common_authority_sigma = 0.0;
      o.beyond_horizon_factor_median = 1.0;
      o.beyond_horizon_factor_sigma = 0.0;
      const PhasingTimePrediction r = predict_phasing_time(p, o);
      const allocator::FlipFlopSolution ls = allocator::solve_flip_flop_line_search(
          {0.0, rate, d_deg * kDeg, 0.0}, allocator::AuthorityProfile(kDay, p.pairs[0].authority_rad_s2),
          allocator::AuthorityProfile(kDay, p.reference_authority_rad_s2));
      ASSERT_EQ(ls.status, allocator::FlipFlopStatus::kSolved);
      worst = std::max(worst, std::abs(r.nominal_s / ls.total_s - 1.0));
    }
  }
  RecordProperty("worst_relative_difference", std::to_string(worst));
  EXPECT_LT(worst, 0.05);
}

TEST(PhasingTimePrediction, APlanThatDidNotConvergeGetsAFiniteIntervalBeyondItsHorizon) {
  // A 150 deg target with a 100-day horizon at a tenth of the authority: the flip-flop needs
  // 2 sqrt(150 / 0.02) = 173 days; the plan says inf (not reached). That pair's time is the closed loop's factor over
  // the flip-flop (beyond_horizon_factor_median) at the authority the closed loop is expected to get
  // (flip_flop_authority_factor, here 0.8), not the reached pair's calibration (kappa 1.2).
  PredictionProblem p = from_rest({150.0 * kDeg, 10.0 * kDeg}, 0.1 * kA, 100);
  p.pairs[0].planned_time_s = kInf;
  p.pairs[1].planned_time_s *= 1.2;  // reached, kappa 1.2
  p.flip_flop_authority_factor = 0.8;
  p.pairs[0].p_tt = std::pow(0.5 * kDeg, 2);
  p.pairs[0].p_vv = std::pow(0.01 * kDeg / kDay, 2);
  p.pairs[0].p_tv = 0.3 * std::sqrt(p.pairs[0].p_tt * p.pairs[0].p_vv);
  p.pairs[0].authority_sigma = 0.1;
  const PredictionOptions o;
  const double flip_flop = 2.0 * std::sqrt(150.0 * kDeg / (0.8 * 0.1 * kA));
  const PhasingTimePrediction r = predict_phasing_time(p, o);
  EXPECT_EQ(r.status, PredictionStatus::kBeyondHorizon) << r.message;
  EXPECT_EQ(r.pairs_beyond_horizon, 1u);
  for (const double v : {r.p10_s, r.p50_s, r.p90_s, r.nominal_s}) EXPECT_TRUE(std::isfinite(v));
  EXPECT_LE(r.p10_s, r.p50_s);
  EXPECT_LE(r.p50_s, r.p90_s);
  EXPECT_NEAR(r.nominal_s / (o.beyond_horizon_factor_median * flip_flop), 1.0, 1e-6);
  EXPECT_GT(r.p50_s, 100.0 * kDay);
  EXPECT_NE(r.message.find("beyond") == std::string::npos ? r.message.find("horizon") : 0u, std::string::npos);

  // Without any spread every sample is that nominal; the factor's own log sigma then spreads it log-normally:
  // P90 / P10 = exp(2 z90 sigma) (the authority and the state held).
  p.pairs[0].p_tt = p.pairs[0].p_vv = p.pairs[0].p_tv = 0.0;
  p.pairs[0].authority_sigma = 0.0;
  PredictionOptions still = o;
  still.common_authority_sigma = 0.0;
  still.beyond_horizon_factor_sigma = 0.0;
  const PhasingTimePrediction r0 = predict_phasing_time(p, still);
  EXPECT_NEAR(r0.p10_s / r0.nominal_s, 1.0, 1e-9);
  EXPECT_NEAR(r0.p90_s / r0.nominal_s, 1.0, 1e-9);
  PredictionOptions spread = still;
  spread.samples = 20000;
  spread.beyond_horizon_factor_sigma = 0.18;
  const PhasingTimePrediction r1 = predict_phasing_time(p, spread);
  EXPECT_NEAR(r1.p50_s / r1.nominal_s, 1.0, 0.01);
  EXPECT_NEAR(r1.p90_s / r1.p10_s, std::exp(2.0 * kZ90 * 0.18), 0.02);
}

TEST(PhasingTimePrediction, NoAuthorityIsUnreachableAtTheCapNeverInfinite) {
  PredictionProblem p = from_rest({30.0 * kDeg}, kA, 50);
  p.pairs[0].authority_rad_s2 = {0.0};  // the satellite can never move ahead
  p.pairs[0].planned_time_s = kInf;
  const PhasingTimePrediction r = predict_phasing_time(p);
  EXPECT_EQ(r.status, PredictionStatus::kUnreachable) << r.message;
  EXPECT_EQ(r.pairs_unreachable, 1u);
  EXPECT_DOUBLE_EQ(r.p50_s, r.cap_s);
  EXPECT_DOUBLE_EQ(r.cap_s, 10.0 * 50.0 * kDay);
  EXPECT_EQ(r.capped_samples, r.samples);
}

TEST(PhasingTimePrediction, OrderedAndDeterministicPerSeedOverRandomProblems) {
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    PredictionProblem p;
    p.horizon_steps = 200;
    p.seed = g();
    p.reference_duty = trial % 2 ? 0.2 : 0.0;
    p.curve_factor = trial % 2 ? 0.85 : 1.0;
    for (int k = 0; k < 20; ++k) p.reference_authority_rad_s2.push_back(kA * (0.5 + u(g)));
    for (int i = 0; i < 5; ++i) {
      PredictionPair q;
      q.id = std::to_string(i);
      q.theta_rad = 360.0 * kDeg * u(g);
      q.theta_dot_rad_s = (u(g) - 0.5) * 2.0 * kDeg / kDay;
      q.target_theta_rad = q.theta_rad + (u(g) - 0.5) * 400.0 * kDeg;
      for (int k = 0; k < 20; ++k) q.authority_rad_s2.push_back(kA * (0.5 + u(g)));
      q.planned_time_s = u(g) < 0.3 ? kInf : 200.0 * kDay * u(g);
      q.p_vv = std::pow(0.02 * kDeg / kDay, 2);
      p.pairs.push_back(q);
    }
    const PhasingTimePrediction a = predict_phasing_time(p);
    const PhasingTimePrediction b = predict_phasing_time(p);
    for (const double v : {a.p10_s, a.p50_s, a.p90_s}) ASSERT_TRUE(std::isfinite(v)) << trial;
    EXPECT_LE(a.p10_s, a.p50_s) << trial;
    EXPECT_LE(a.p50_s, a.p90_s) << trial;
    EXPECT_LE(a.p90_s, a.cap_s) << trial;
    EXPECT_EQ(a.p10_s, b.p10_s);
    EXPECT_EQ(a.p50_s, b.p50_s);
    EXPECT_EQ(a.p90_s, b.p90_s);
    EXPECT_EQ(a.message, b.message);
  }
}

TEST(PhasingTimePrediction, AFreeTurnTakesTheTurnEachSampleReachesFirst) {
  // A pair from rest 10 deg behind its slot, its target on the long way (350 deg ahead). Reference: the flip-flop
  // closed form, 2 sqrt(D / a) from rest: with free_turn (its turn unsettled, the controller's to re-choose) every
  // sample takes the 10-deg turn back - the median is the problem with that target, 2 sqrt(10 deg / a); without it,
  // 2 sqrt(350 deg / a). Planned times not finite: beyond the horizon, the flip-flop times a factor, here 1.
  const double a = 0.02 * kDeg / (kDay * kDay);
  PredictionProblem p = from_rest({350.0 * kDeg}, a, 2000);
  p.pairs[0].planned_time_s = kInf;
  PredictionOptions o;
  o.common_authority_sigma = 0.0;
  o.beyond_horizon_factor_median = 1.0;
  o.beyond_horizon_factor_sigma = 0.0;
  const PhasingTimePrediction kept = predict_phasing_time(p, o);
  p.pairs[0].free_turn = true;
  const PhasingTimePrediction free = predict_phasing_time(p, o);
  EXPECT_NEAR(kept.p50_s, 2.0 * std::sqrt(350.0 * kDeg / a), 1.0);
  EXPECT_NEAR(free.p50_s, 2.0 * std::sqrt(10.0 * kDeg / a), 1.0);
  EXPECT_NEAR(free.p10_s, free.p90_s, 1.0);
}

namespace {

/// Three pairs in the slots' frame with their turns unsettled (free_turn), slots at 5, 10 and -5 deg: the
/// re-assignment's problem. No authority or closed-loop spread, so only the rates are drawn.
PredictionProblem unsettled(const std::vector<double>& rates_rad_s, double p_vv) {
  PredictionProblem p = from_rest({720.0 * kDeg, 725.0 * kDeg, 735.0 * kDeg}, kA, 2000);  // targets two turns out
  p.slots_rad = {5.0 * kDeg, 10.0 * kDeg, -5.0 * kDeg};
  p.reassignment_authority_scale = 1.25;
  for (std::size_t i = 0; i < p.pairs.size(); ++i) {
    auto& q = p.pairs[i];
    q.planned_time_s = kInf;
    q.free_turn = true;
    q.theta_dot_rad_s = q.slot_frame_theta_dot_rad_s = rates_rad_s[i];
    q.p_vv = p_vv;
  }
  return p;
}

PredictionOptions no_spread() {
  PredictionOptions o;
  o.common_authority_sigma = 0.0;
  o.closed_loop_factor_sigma = 0.0;
  return o;
}

}  // namespace

TEST(PhasingTimePrediction, UnsettledTurnsReSolveTheAssignmentUnderTheRatesPosterior) {
  // Rate estimates that all agree (0, as the reference's) under a 3 deg/day noise: the sample variance is no larger
  // than the noise, every draw of the prior's spread tau is 0, every satellite is drawn at the common rate and the
  // pairs are at rest. Reference: the bottleneck of Planet's flip-flop from rest, some pair must reach the 10-deg
  // slot, 2 sqrt(10 deg / (1.25 a)) at the model's authority (the planning one over 1 - 0.2), times the closed
  // loop's median factor. With the slot vector withheld, the held targets two turns out (free_turn takes one turn
  // back: 360 deg and more) give 2 sqrt(>= 360 deg / a).
  const double noise = std::pow(3.0 * kDeg / kDay, 2);
  PredictionProblem p = unsettled({0.0, 0.0, 0.0}, noise);
  const PredictionOptions o = no_spread();
  const PhasingTimePrediction r = predict_phasing_time(p, o);
  const double bottleneck = 2.0 * std::sqrt(10.0 * kDeg / (1.25 * kA));
  EXPECT_TRUE(r.reassigned);
  EXPECT_EQ(r.rate_prior_sigma_rad_s, 0.0);
  EXPECT_NEAR(r.p10_s / (o.closed_loop_factor_median * bottleneck), 1.0, 1e-9);
  EXPECT_NEAR(r.p90_s / (o.closed_loop_factor_median * bottleneck), 1.0, 1e-9);
  EXPECT_NE(r.message.find("re-solved"), std::string::npos) << r.message;
  p.slots_rad.clear();
  const PhasingTimePrediction held = predict_phasing_time(p, o);
  EXPECT_FALSE(held.reassigned);
  EXPECT_GT(held.p50_s, 2.0 * std::sqrt(360.0 * kDeg / kA) * 0.999);
  RecordProperty("reassigned_vs_held_p50_days", std::to_string(r.p50_s / kDay) + " " + std::to_string(held.p50_s / kDay));
}

TEST(PhasingTimePrediction, AFleetSpreadFarAboveItsNoiseKeepsItsRatesInTheReAssignment) {
  // Rates of +-0.3 deg/day known to 1e-4 deg/day: tau >> s, B ~ 0, the posterior is the estimates. Reference: an
  // independent brute force - every permutation of the three pairs over the three slots, each pair's Planet
  // flip-flop (allocator::solve_flip_flop_closed_form) to the slot at the nearest turn and one either side, the
  // smallest maximum - against the sampled prediction's (Hopcroft-Karp bottleneck) median.
  const double r = 0.3 * kDeg / kDay;
  const std::vector<double> rates{r, -r, 0.5 * r};
  const PredictionProblem p = unsettled(rates, std::pow(1e-4 * kDeg / kDay, 2));
  const PredictionOptions o = no_spread();
  const PhasingTimePrediction got = predict_phasing_time(p, o);
  ASSERT_TRUE(got.reassigned);
  // the sample sd of {r, -r, r/2, 0} (the reference's 0 among them): sqrt(2.1875 / 3) r
  EXPECT_NEAR(got.rate_prior_sigma_rad_s / r, std::sqrt(2.1875 / 3.0), 1e-3);
  const double a = 1.25 * kA;
  auto cost = [&](std::size_t i, std::size_t j) {
    double best = kInf;
    const double slot = p.slots_rad[j];
    const double nearest = slot + 2.0 * M_PI * std::round((0.0 - slot) / (2.0 * M_PI));
    for (const double turn : {-2.0 * M_PI, 0.0, 2.0 * M_PI}) {
      const auto s = allocator::solve_flip_flop_closed_form({0.0, rates[i], nearest + turn, 0.0}, a, a);
      if (s.status == allocator::FlipFlopStatus::kSolved) best = std::min(best, s.total_s);
    }
    return best;
  };
  std::vector<std::size_t> perm{0, 1, 2};
  double best = kInf;
  do {
    best = std::min(best, std::max({cost(0, perm[0]), cost(1, perm[1]), cost(2, perm[2])}));
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_NEAR(got.p50_s / (o.closed_loop_factor_median * best), 1.0, 1e-3);
}

TEST(PhasingTimePrediction, SettledTurnsKeepThePlansTargetsWhateverTheSlots) {
  // No free turn: the slot vector changes nothing, to the bit.
  PredictionProblem p = unsettled({0.0, 0.0, 0.0}, 1e-20);
  for (auto& q : p.pairs) q.free_turn = false;
  const PhasingTimePrediction with_slots = predict_phasing_time(p);
  p.slots_rad.clear();
  const PhasingTimePrediction without = predict_phasing_time(p);
  EXPECT_FALSE(with_slots.reassigned);
  EXPECT_EQ(with_slots.p10_s, without.p10_s);
  EXPECT_EQ(with_slots.p50_s, without.p50_s);
  EXPECT_EQ(with_slots.p90_s, without.p90_s);
}

TEST(PhasingTimePrediction, RefusesBadInput) {
  PredictionProblem p = from_rest({30.0 * kDeg}, kA);
  PredictionOptions o;
  o.samples = 2;
  EXPECT_THROW(predict_phasing_time(p, o), InvalidArgument);
  p.pairs[0].p_tt = -1.0;
  EXPECT_THROW(predict_phasing_time(p), InvalidArgument);
  p = from_rest({30.0 * kDeg}, kA);
  p.pairs[0].authority_rad_s2.clear();
  EXPECT_THROW(predict_phasing_time(p), InvalidArgument);
  p = from_rest({30.0 * kDeg}, kA);
  p.reference_duty = 1.0;
  EXPECT_THROW(predict_phasing_time(p), InvalidArgument);
  p = from_rest({30.0 * kDeg}, kA);
  p.flip_flop_authority_factor = 0.0;
  EXPECT_THROW(predict_phasing_time(p), InvalidArgument);
  p.flip_flop_authority_factor = std::nan("");
  EXPECT_THROW(predict_phasing_time(p), InvalidArgument);
  p = from_rest({30.0 * kDeg}, kA);
  o = PredictionOptions{};
  o.beyond_horizon_factor_median = 0.0;
  EXPECT_THROW(predict_phasing_time(p, o), InvalidArgument);
  o = PredictionOptions{};
  o.beyond_horizon_factor_sigma = -0.1;
  EXPECT_THROW(predict_phasing_time(p, o), InvalidArgument);
}

TEST(DecayLifetime, InsideOneBandItIsTheExponentialClosedForm) {
  // 420 -> 405 km lies in the 400 km band (H = 58.515 km); rate given at the start altitude.
  const double H = 58.515e3, k = -2.0 / kDay;  // 2 m/day
  LifetimeOptions o;
  o.reentry_altitude_m = 405e3;
  const double t = remaining_lifetime_s(420e3, k, 420e3, o);
  EXPECT_NEAR(t / (H / -k * (1.0 - std::exp(-15e3 / H))), 1.0, 1e-12);
  // The same rate measured 10 km lower, where the density is exp(10 / H) higher, is a rate smaller by as much at
  // 420 km: the lifetime longer by exp(10 / H).
  EXPECT_NEAR(remaining_lifetime_s(420e3, k, 410e3, o) / t, std::exp(10e3 / H), 1e-12);
}

TEST(DecayLifetime, OverTheWholeDescentItIsTheQuadratureOfTheTablesInverseDensity) {
  // t = rho(h_k) / |k| integral_{200 km}^{500 km} dh / rho(h), the integral by Simpson's rule on the table's
  // density as astro::ExponentialAtmosphere evaluates it (1 m panels inside each band: the table is discontinuous
  // at the band edges, so each band is integrated on its own).
  const double k = -5.0 / kDay;
  const double h0 = 500e3, hk = 480e3;
  double integral = 0.0;
  const double edges[] = {200e3, 250e3, 300e3, 350e3, 400e3, 450e3, 500e3};
  for (int b = 0; b + 1 < 7; ++b) {
    const int n = 50000;
    const double lo = edges[b], hi = edges[b + 1], dh = (hi - lo) / n;
    auto f = [&](double h) { return 1.0 / astro::ExponentialAtmosphere::table_density(std::min(h, hi - 1e-6)); };
    double s = f(lo) + f(hi);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(lo + i * dh);
    integral += s * dh / 3.0;
  }
  const double expected = astro::ExponentialAtmosphere::table_density(hk) / -k * integral;
  const double t = remaining_lifetime_s(h0, k, hk);
  EXPECT_NEAR(t / expected, 1.0, 1e-6);
  RecordProperty("lifetime_days", std::to_string(t / kDay));
  EXPECT_EQ(remaining_lifetime_s(190e3, k, hk), 0.0);
  EXPECT_EQ(remaining_lifetime_s(h0, 0.0, hk), kInf);
  EXPECT_THROW(remaining_lifetime_s(h0, 1e-3, hk), InvalidArgument);
  EXPECT_DOUBLE_EQ(decay_rate_at_duty(-1.0, -3.0, 0.25), -1.5);
}

TEST(DecayLifetime, TheAltitudeAfterATimeInvertsTheLifetime) {
  // Inside one band (the 400 km band, H = 58.515 km, rate given at the start): h(t) = h0 + H ln(1 - |k| t / H),
  // the closed form of dh/dt = k exp(-(h - h0) / H).
  const double H = 58.515e3, k = -2.0 / kDay;
  const double t = 5.0 * kDay;
  EXPECT_NEAR(altitude_after_m(420e3, k, 420e3, t), 420e3 + H * std::log(1.0 - -k * t / H), 1e-6);
  // Across bands: the altitude after the model's own lifetime down to h1 is h1 (500 -> 260 km, five bands).
  const double k5 = -5.0 / kDay, hk = 480e3;
  for (const double h1 : {480e3, 451e3, 399.5e3, 300e3, 260e3}) {
    LifetimeOptions to_h1;
    to_h1.reentry_altitude_m = h1;
    const double life = remaining_lifetime_s(500e3, k5, hk, to_h1);
    EXPECT_NEAR(altitude_after_m(500e3, k5, hk, life), h1, 1e-3) << h1;
  }
  // An independent path: dh/dt = k rho(h) / rho(h_k) by classical RK4 on the table density (1-minute steps) over
  // 60 days at 1 km/day (at 480 km), down through the band edge at 450 km (to 424 km).
  const double k300 = -1000.0 / kDay;
  double h = 500e3;
  const double dt = 60.0, rho_k = astro::ExponentialAtmosphere::table_density(hk);
  auto f = [&](double x) { return k300 * astro::ExponentialAtmosphere::table_density(x) / rho_k; };
  for (int i = 0; i < 60 * 1440; ++i) {
    const double a = f(h), b = f(h + 0.5 * dt * a), c = f(h + 0.5 * dt * b), d = f(h + dt * c);
    h += dt / 6.0 * (a + 2.0 * b + 2.0 * c + d);
  }
  EXPECT_LT(h, 450e3);
  EXPECT_NEAR(altitude_after_m(500e3, k300, hk, 60.0 * kDay), h, 1.0);
  RecordProperty("altitude_after_60_days_km", std::to_string(h / 1e3));
  RecordProperty("altitude_after_60_days_error_m", std::to_string(altitude_after_m(500e3, k300, hk, 60.0 * kDay) - h));
  EXPECT_EQ(altitude_after_m(500e3, 0.0, hk, 60.0 * kDay), 500e3);
  EXPECT_EQ(altitude_after_m(500e3, k5, hk, 1e12), 0.0);  // past the table's bottom: floored
  EXPECT_THROW(altitude_after_m(500e3, k5, hk, -1.0), InvalidArgument);
  EXPECT_THROW(altitude_after_m(500e3, 1e-3, hk, 1.0), InvalidArgument);
}

namespace {

std::shared_ptr<const astro::SpaceWeather> cssi() {
  static const auto sw = [] {
    std::ifstream in(std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt");
    std::ostringstream text;
    text << in.rdbuf();
    return std::make_shared<astro::CssiSpaceWeather>(
        astro::parse_cssi_space_weather(text.str(), "SpaceWeather-All-v1.2.txt"));
  }();
  return sw;
}

/// Four satellites released together at altitude_km with a 2 m/s along-track spread (as test_phasing_controller).
std::vector<estimator::SatelliteOd> deployed(const astro::Epoch& epoch, double altitude_km) {
  astro::MeanKeplerian m;
  m.epoch = epoch;
  m.a_m = astro::constants::kEarthRadius + altitude_km * 1e3;
  m.i_rad = 97.4 * kDeg;
  const astro::CartesianState c = astro::mean_to_cartesian(m);
  std::vector<estimator::SatelliteOd> out;
  for (int k = 0; k < 4; ++k) {
    astro::CartesianState st = c;
    st.v_eci_m_s += 2.0 * (k / 3.0 - 0.5) * c.v_eci_m_s.normalized();
    out.push_back({"sat-0" + std::to_string(k + 1), st});
  }
  return out;
}

PhasingCyclePlan cycle(double altitude_km, int horizon_steps, PlanningMethod method, double bc_high_kg_m2 = 20.0,
                       double reference_duty = 0.5) {
  const astro::Epoch epoch = astro::Epoch::from_utc(2016, 6, 22);
  std::vector<PhasingSatelliteConfig> configs;
  for (int k = 1; k <= 4; ++k) configs.push_back({"sat-0" + std::to_string(k), 60.0, bc_high_kg_m2});
  PhasingControllerOptions opt;
  opt.horizon_steps = horizon_steps;
  opt.method = method;
  opt.nominal_bound = false;
  opt.commands.feedback.reference_duty = reference_duty;
  auto atmosphere = std::make_shared<astro::Nrlmsise00Atmosphere>(cssi());
  const PhasingController controller(configs, allocator::fixed_spacing_slots(4, 20.0 * kDeg), atmosphere, opt);
  std::mt19937_64 rng(1);
  return controller.run_cycle(epoch + 3600.0, deployed(epoch, altitude_km), nullptr, rng);
}

}  // namespace

TEST(PhasingTimePrediction, ACyclePlanTheGeneratorDidNotConvergeCarriesAFiniteInterval) {
  // A 30-day horizon is far too short for 2 m/s of spread: the generator's fleet time is +inf, the prediction is
  // finite, ordered and beyond the horizon.
  const PhasingCyclePlan plan = cycle(450.0, 30, PlanningMethod::kSwitchingFeedback);
  ASSERT_EQ(plan.status, CycleStatus::kPlanned) << plan.message;
  EXPECT_FALSE(std::isfinite(plan.fleet_phasing_time_s));
  const auto& r = plan.prediction;
  for (const double v : {r.p10_s, r.p50_s, r.p90_s}) EXPECT_TRUE(std::isfinite(v));
  EXPECT_LE(r.p10_s, r.p50_s);
  EXPECT_LE(r.p50_s, r.p90_s);
  EXPECT_GT(r.p50_s, 30.0 * kDay);
  EXPECT_EQ(r.status, PredictionStatus::kBeyondHorizon) << r.message;
  EXPECT_NE(plan.message.find("P10/P50/P90"), std::string::npos) << plan.message;
  RecordProperty("p10_p50_p90_days", std::to_string(r.p10_s / kDay) + " " + std::to_string(r.p50_s / kDay) + " " +
                                         std::to_string(r.p90_s / kDay));
}

TEST(PhasingTimePrediction, AConvergedCyclePlansMedianIsThePlansOwnArrival) {
  const PhasingCyclePlan plan = cycle(450.0, 400, PlanningMethod::kSwitchingFeedback);
  ASSERT_EQ(plan.status, CycleStatus::kPlanned) << plan.message;
  ASSERT_TRUE(std::isfinite(plan.fleet_phasing_time_s)) << plan.message;
  const auto& r = plan.prediction;
  EXPECT_EQ(r.status, PredictionStatus::kConverged) << r.message;
  EXPECT_NEAR(r.nominal_s, plan.fleet_phasing_time_s, 1e-6 * plan.fleet_phasing_time_s);
  EXPECT_LT(r.p10_s, plan.fleet_phasing_time_s);
  EXPECT_GT(r.p90_s, plan.fleet_phasing_time_s);
  EXPECT_NEAR(r.p50_s / plan.fleet_phasing_time_s, 1.0, 0.15);
}

TEST(PhasingTimePrediction, EverySatellitesLifetimeAndTheReentryWarning) {
  // At 450 km in 2016 a 60 kg/m^2 Dove lasts years; at 280 km weeks, before a fleet whose high drag is only 5 % more than its low drag (BC_H = 57 kg/m^2) would be phased (a 20-day
  // horizon: the controller's authority model needs the reference to stay up over it).
  const PhasingCyclePlan high = cycle(450.0, 100, PlanningMethod::kFractionalDuty);
  ASSERT_EQ(high.status, CycleStatus::kPlanned) << high.message;
  for (const auto& s : high.satellites) {
    EXPECT_GT(s.remaining_lifetime_s, 365.0 * kDay) << s.id;
    EXPECT_TRUE(std::isfinite(s.remaining_lifetime_s)) << s.id;
  }
  EXPECT_FALSE(high.reentry_warning) << high.message;
  // The lifetime model against the controller's own propagation (the authority model's mean a of the reference in
  // low drag, NRLMSISE-00 with the forecast, over the horizon): the time the model takes from the first to the last
  // altitude, at the mean rate of that propagation attributed to the mid altitude, is the horizon.
  const PhasingCyclePlan mid = cycle(300.0, 60, PlanningMethod::kFractionalDuty);
  ASSERT_EQ(mid.status, CycleStatus::kPlanned) << mid.message;
  const auto& a = mid.authority.reference_a_m;
  const double span = (a.size() - 1) * kDay;
  const double h_first = a.front() - astro::constants::kEarthRadius, h_last = a.back() - astro::constants::kEarthRadius;
  LifetimeOptions to_last;
  to_last.reentry_altitude_m = h_last;
  const double t = remaining_lifetime_s(h_first, (a.back() - a.front()) / span, 0.5 * (h_first + h_last), to_last);
  RecordProperty("horizon_descent_km", std::to_string((h_first - h_last) / 1e3));
  RecordProperty("model_over_propagation", std::to_string(t / span));
  EXPECT_NEAR(t / span, 1.0, 0.1);
  const PhasingCyclePlan low = cycle(280.0, 20, PlanningMethod::kFractionalDuty, 57.0);
  ASSERT_EQ(low.status, CycleStatus::kPlanned) << low.message;
  EXPECT_TRUE(low.reentry_warning) << low.message;
  EXPECT_LT(low.earliest_reentry_s, low.prediction.p90_s);
  EXPECT_NE(low.message.find("re-entry warning"), std::string::npos) << low.message;
  RecordProperty("earliest_reentry_days_280km", std::to_string(low.earliest_reentry_s / kDay));
  RecordProperty("earliest_reentry_days_450km", std::to_string(high.earliest_reentry_s / kDay));
}

TEST(PhasingTimePrediction, TheDutyTradeReportsTimeAndAltitudeAtEachBaseDuty) {
  // Switching feedback at 300 km (kilometres of decay per day of high drag): each base duty d of the trade predicts
  // the campaign with the law at d. The law's own duty (0.5) reproduces the plan's prediction and lifetimes exactly.
  // A lower d sinks every satellite more slowly, so each lifetime grows; its phasing time need not (the law's forward
  // acceleration c (a - d r) grows as its backward c d r shrinks, and which one bounds a pair depends on its state),
  // so the trade is reported, not assumed monotone.
  const PhasingCyclePlan plan = cycle(300.0, 60, PlanningMethod::kSwitchingFeedback);
  ASSERT_EQ(plan.status, CycleStatus::kPlanned) << plan.message;
  ASSERT_EQ(plan.duty_trade.size(), 4u);
  const DutyTradeOption& own = plan.duty_trade.front();
  EXPECT_EQ(own.reference_duty, 0.5);
  EXPECT_TRUE(own.in_force);
  for (std::size_t i = 1; i < plan.duty_trade.size(); ++i) EXPECT_FALSE(plan.duty_trade[i].in_force);
  EXPECT_EQ(own.p10_s, plan.prediction.p10_s);
  EXPECT_EQ(own.p50_s, plan.prediction.p50_s);
  EXPECT_EQ(own.p90_s, plan.prediction.p90_s);
  EXPECT_EQ(own.earliest_reentry_s, plan.earliest_reentry_s);
  EXPECT_EQ(own.earliest_reentry_id, plan.earliest_reentry_id);
  // Every option is a finite, ordered interval with a loss (the loss model itself:
  // DecayLifetime.TheAltitudeAfterATimeInvertsTheLifetime).
  for (const auto& o : plan.duty_trade) {
    EXPECT_GT(o.altitude_loss_m, 1e3) << o.reference_duty;
    EXPECT_LE(o.p10_s, o.p50_s);
    EXPECT_LE(o.p50_s, o.p90_s);
    EXPECT_EQ(o.reentry_before_phasing, o.earliest_reentry_s < o.p90_s);
    RecordProperty("trade_d" + std::to_string(static_cast<int>(o.reference_duty * 100 + 0.5)),
                   std::to_string(o.p50_s / kDay) + " d, " + std::to_string(o.altitude_loss_m / 1e3) + " km, re-entry " +
                       std::to_string(o.earliest_reentry_s / kDay) + " d");
  }
  for (std::size_t i = 1; i < plan.duty_trade.size(); ++i) {
    ASSERT_LT(plan.duty_trade[i].reference_duty, plan.duty_trade[i - 1].reference_duty);
    EXPECT_GT(plan.duty_trade[i].earliest_reentry_s, plan.duty_trade[i - 1].earliest_reentry_s) << i;
  }
  // At this altitude the default duty is not the cheapest in altitude: a lower one loses less by the P50.
  EXPECT_LT(plan.duty_trade[2].altitude_loss_m, own.altitude_loss_m);
  // An operator's own base duty not among the trade's is added in its place, in force.
  const PhasingCyclePlan own_duty = cycle(300.0, 60, PlanningMethod::kSwitchingFeedback, 20.0, 0.3);
  ASSERT_EQ(own_duty.duty_trade.size(), 5u);
  EXPECT_EQ(own_duty.duty_trade[2].reference_duty, 0.3);
  EXPECT_TRUE(own_duty.duty_trade[2].in_force);
  EXPECT_EQ(own_duty.duty_trade[2].p50_s, own_duty.prediction.p50_s);
  // Not for the coupled planners.
  EXPECT_TRUE(cycle(450.0, 30, PlanningMethod::kFractionalDuty).duty_trade.empty());
}
