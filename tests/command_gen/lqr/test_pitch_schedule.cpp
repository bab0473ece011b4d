// Closed loop on the mean model (Mazal Eq. 18 with Eq. 26, 40-42, 63): pitch schedules and convergence.
// References:
//   * the schedule's zero-order-hold propagation against an independent path: RK4 integration of the
//     continuous closed loop w' = A w + B sat(-K w), with the saturation written here as a clamp to Eq. 29;
//   * convergence radius 2 ||PB||/lambda_min eta_bar = 0.01948 (Eq. 39 with Sec. IV A's numbers).
//   * drag-mode blackouts (issue 24): inside a blackout the flown pitch is the minimum-drag attitude, 90 deg (the
//     minimum cross-section of Eq. 4 and 63) - a property over random blackout sets, with the time held at it
//     against the measure of the blackouts' union computed here, and every prediction step against Eq. 18 held
//     exactly with the input Eq. 16-17 gives the flown pair of angles;
// Case I-like numbers: a0 = 6800.01 km, i = 10 deg, rho* = 1.1e-12 kg/m^3, C_D* = 2.2, S1 = 0.06 m^2,
// S2 = 0.01 m^2, m = 5 kg, q~ = 5e-17; start dtheta = -20 deg (M_C = 0, M_T = 20 deg), da = -10 m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "command_gen/lqr/pitch_schedule.hpp"
#include "command_gen/lqr/uncertainty_analysis.hpp"
#include "lqr_test_config.hpp"

using namespace dragfleet::command_gen::lqr;
using dragfleet::InvalidArgument;
namespace constants = dragfleet::astro::constants;

namespace {

constexpr double kDay = 86400.0;

double paper_radius() {
  UncertaintyAnalysisInputs in;
  in.bounds.rho_error_max_kg_m3 = 1.0e-12;
  in.bounds.cb_error_max_m2_kg = 0.005223;
  in.bounds.cb_nominal_max_m2_kg = 0.013382;
  return analyse_uncertainty(test::case_one_config(), in).convergence_radius_normalised;
}

/// Continuous closed loop by RK4 at step h; returns the state at t_end and the first time ||w|| <= radius.
struct ContinuousRun {
  MeanRelativeState end;
  double entry_s = -1.0;
};

ContinuousRun continuous_closed_loop(const LqrController& c, MeanRelativeState w, double t_end, double h,
                                     double radius) {
  const double k1 = c.gain().k1_per_m_rad(), k2 = c.gain().k2_per_m2();
  const double lo = c.limits().nu_min_per_m, hi = c.limits().nu_max_per_m;
  const double p0 = c.plant().p0_rad_per_m_s, b = c.plant().b_m2_per_s;
  auto f = [&](double th, double da, double& dth, double& dda) {
    const double nu = std::clamp(-(k1 * th + k2 * da), lo, hi);
    dth = -p0 * da;
    dda = b * nu;
  };
  ContinuousRun out;
  double t = 0.0;
  while (t < t_end - 1e-9) {
    if (out.entry_s < 0.0 && normalised_norm(w) <= radius) out.entry_s = t;
    double a1, b1, a2, b2, a3, b3, a4, b4;
    f(w.delta_theta_rad, w.delta_a_m, a1, b1);
    f(w.delta_theta_rad + h / 2 * a1, w.delta_a_m + h / 2 * b1, a2, b2);
    f(w.delta_theta_rad + h / 2 * a2, w.delta_a_m + h / 2 * b2, a3, b3);
    f(w.delta_theta_rad + h * a3, w.delta_a_m + h * b3, a4, b4);
    w.delta_theta_rad += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    w.delta_a_m += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
    t += h;
  }
  out.end = w;
  return out;
}

}  // namespace

TEST(PitchSchedule, DefaultIsOneDayInTenMinuteSteps) {
  const LqrController c(test::case_one_config());
  const MeanRelativeState w0{-20.0 * constants::kDegToRad, -10.0};
  const PitchSchedule s = plan_pitch_schedule(c, w0);
  ASSERT_EQ(s.samples.size(), 145u);
  EXPECT_EQ(s.samples.front().t_s, 0.0);
  EXPECT_EQ(s.samples.back().t_s, kDay);
  EXPECT_EQ(s.samples.front().state.delta_theta_rad, w0.delta_theta_rad);
  EXPECT_LT(s.sampled_spectral_radius, 1.0);
  for (std::size_t k = 0; k < s.samples.size(); ++k) {
    const PitchScheduleSample& x = s.samples[k];
    EXPECT_NEAR(x.t_s, 600.0 * static_cast<double>(k), 1e-9);
    const PitchCommand cmd = c.command(x.state);
    EXPECT_EQ(x.beta_chaser_rad, cmd.beta_chaser_rad);
    EXPECT_EQ(x.beta_target_rad, cmd.beta_target_rad);
    EXPECT_EQ(x.nu_applied_per_m, cmd.nu_applied_per_m);
    if (k + 1 < s.samples.size()) {
      const MeanRelativeState next = c.plant().propagate_held_input(x.state, x.nu_applied_per_m, 600.0);
      EXPECT_EQ(next.delta_theta_rad, s.samples[k + 1].state.delta_theta_rad);
      EXPECT_EQ(next.delta_a_m, s.samples[k + 1].state.delta_a_m);
    }
  }
  // First day from 20 deg behind: saturated, chaser at maximum drag, da falling at b nu_min.
  EXPECT_EQ(s.samples.front().saturation, Saturation::kLower);
  EXPECT_NEAR(s.samples[1].state.delta_a_m - w0.delta_a_m, c.plant().b_m2_per_s * c.limits().nu_min_per_m * 600.0,
              1e-9);
}

TEST(PitchSchedule, ShortLastStepAndCustomStep) {
  const LqrController c(test::case_one_config());
  PitchScheduleOptions o;
  o.horizon_s = 1000.0;
  o.step_s = 300.0;
  const PitchSchedule s = plan_pitch_schedule(c, MeanRelativeState{0.01, 3.0}, o);
  ASSERT_EQ(s.samples.size(), 5u);
  EXPECT_EQ(s.samples[3].t_s, 900.0);
  EXPECT_EQ(s.samples[4].t_s, 1000.0);
}

TEST(PitchSchedule, SaturatedClosedLoopConvergesFrom20Degrees) {
  const LqrController c(test::case_one_config());
  const double radius = paper_radius();
  PitchScheduleOptions o;
  o.horizon_s = 450.0 * kDay;
  const MeanRelativeState w0{-20.0 * constants::kDegToRad, -10.0};
  const PitchSchedule s = plan_pitch_schedule(c, w0, o);
  const auto entry = first_entry_time_s(s, radius);
  const auto settle = settling_time_s(s, radius);
  ASSERT_TRUE(entry.has_value());
  ASSERT_TRUE(settle.has_value());
  EXPECT_EQ(*entry, *settle);  // no re-exit
  // Independent path: continuous-time RK4 with 60 s steps.
  const ContinuousRun ref = continuous_closed_loop(c, w0, 450.0 * kDay, 60.0, radius);
  EXPECT_NEAR(*entry / kDay, ref.entry_s / kDay, 0.05);
  RecordProperty("days_to_radius_20deg", std::to_string(*entry / kDay));
  // Converges to the origin: after 450 days ||w|| is ~1e-3 of the radius, monotone decrease of V after saturation.
  const MeanRelativeState end = s.samples.back().state;
  EXPECT_LT(normalised_norm(end), 2e-3 * radius);
  EXPECT_NEAR(end.delta_theta_rad, ref.end.delta_theta_rad, 1e-3 * std::abs(ref.end.delta_theta_rad));
  double v_prev = std::numeric_limits<double>::infinity();
  bool ever_saturated_after_30_days = false;
  for (const PitchScheduleSample& x : s.samples) {
    if (x.t_s > 30.0 * kDay) {
      ever_saturated_after_30_days |= x.saturation != Saturation::kNone;
      const double v = c.gain().lyapunov_value(x.state);
      EXPECT_LE(v, v_prev);
      v_prev = v;
    }
  }
  EXPECT_FALSE(ever_saturated_after_30_days);
  // Mean-model days to reach the radius: 150.7 d (documented in docs/validation/lqr.md).
  EXPECT_GT(*entry / kDay, 100.0);
  EXPECT_LT(*entry / kDay, 200.0);
}

TEST(PitchSchedule, SaturatedClosedLoopConvergesFrom60Degrees) {
  const LqrController c(test::case_one_config());
  const double radius = paper_radius();
  PitchScheduleOptions o;
  o.horizon_s = 450.0 * kDay;
  const MeanRelativeState w0{-60.0 * constants::kDegToRad, -10.0};
  const PitchSchedule s = plan_pitch_schedule(c, w0, o);
  const auto entry = first_entry_time_s(s, radius);
  ASSERT_TRUE(entry.has_value());
  EXPECT_EQ(*entry, *settling_time_s(s, radius));
  const ContinuousRun ref = continuous_closed_loop(c, w0, 450.0 * kDay, 60.0, radius);
  EXPECT_NEAR(*entry / kDay, ref.entry_s / kDay, 0.05);
  RecordProperty("days_to_radius_60deg", std::to_string(*entry / kDay));
  EXPECT_LT(normalised_norm(s.samples.back().state), 1e-2 * radius);
  // Trajectory stays where the linearisation holds: |da| << a0 (about 1 km here).
  double max_da = 0.0;
  for (const PitchScheduleSample& x : s.samples) max_da = std::max(max_da, std::abs(x.state.delta_a_m));
  EXPECT_LT(max_da, 1.5e3);
}

TEST(PitchSchedule, WhatIfTruthDragStillConverges) {
  // The controller keeps its nominal model (rho* = 1.1e-12, C_D* = 2.2) while the plant sees C_D = 2.39 (cases
  // I-II) and a density 90 % above (drho = 1e-12) or 70 % below, or different for the two satellites.
  const LqrController c(test::case_one_config());
  const double radius = paper_radius();
  for (const NominalDensities truth :
       {NominalDensities{2.1e-12, 2.1e-12}, NominalDensities{0.33e-12, 0.33e-12}, NominalDensities{1.5e-12, 1.2e-12}}) {
    PitchScheduleOptions o;
    o.horizon_s = 600.0 * kDay;
    o.truth = TruthDrag{truth, 2.39};
    const PitchSchedule s = plan_pitch_schedule(c, MeanRelativeState{-20.0 * constants::kDegToRad, -10.0}, o);
    const auto settle = settling_time_s(s, radius);
    ASSERT_TRUE(settle.has_value()) << truth.rho_chaser_kg_m3;
    EXPECT_LT(normalised_norm(s.samples.back().state), 0.1 * radius) << truth.rho_chaser_kg_m3;
  }
}

TEST(PitchSchedule, RejectsUnstableStepAndBadInput) {
  const LqrController c(test::case_one_config());
  PitchScheduleOptions o;
  o.step_s = 3600.0;  // b k2 h = 2.65 > 2: the held loop diverges
  try {
    (void)plan_pitch_schedule(c, MeanRelativeState{0.0, 0.0}, o);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("largest stable hold"), std::string::npos) << e.what();
  }
  o.step_s = 1800.0;
  EXPECT_NO_THROW(plan_pitch_schedule(c, MeanRelativeState{0.0, 0.0}, o));
  o = PitchScheduleOptions{};
  o.horizon_s = 0.0;
  EXPECT_THROW(plan_pitch_schedule(c, MeanRelativeState{0.0, 0.0}, o), InvalidArgument);
  o = PitchScheduleOptions{};
  o.step_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(plan_pitch_schedule(c, MeanRelativeState{0.0, 0.0}, o), InvalidArgument);
  EXPECT_THROW(plan_pitch_schedule(c, MeanRelativeState{std::numeric_limits<double>::quiet_NaN(), 0.0}),
               InvalidArgument);
  o = PitchScheduleOptions{};
  o.horizon_s = 1e12;
  o.step_s = 1.0;
  EXPECT_THROW(plan_pitch_schedule(c, MeanRelativeState{0.0, 0.0}, o), InvalidArgument);
}

namespace {

/// The measure of the union of `list` inside [0, horizon], by sorting and merging (independent of the schedule's).
double union_measure(std::vector<PitchBlackout> list, double horizon) {
  for (auto& b : list) {
    b.start_s = std::clamp(b.start_s, 0.0, horizon);
    b.end_s = std::clamp(b.end_s, 0.0, horizon);
  }
  std::sort(list.begin(), list.end(), [](const auto& x, const auto& y) { return x.start_s < y.start_s; });
  double sum = 0.0, lo = 0.0, hi = -1.0;
  for (const auto& b : list) {
    if (!(b.start_s < b.end_s)) continue;
    if (b.start_s > hi) {
      if (hi > lo) sum += hi - lo;
      lo = b.start_s;
      hi = b.end_s;
    } else {
      hi = std::max(hi, b.end_s);
    }
  }
  if (hi > lo) sum += hi - lo;
  return sum;
}

/// Random blackouts of one satellite over a horizon: some before or after it, some on the hold grid, some one
/// second long, some overlapping, starts on whole seconds or not.
std::vector<PitchBlackout> random_blackouts(std::mt19937_64& rng, double horizon, double step) {
  std::uniform_int_distribution<int> count(0, 10), kind(0, 4);
  std::uniform_real_distribution<double> at(-3600.0, horizon + 3600.0), length(1.0, 3.0 * step);
  std::vector<PitchBlackout> out;
  const int n = count(rng);
  for (int i = 0; i < n; ++i) {
    double start = at(rng), len = length(rng);
    switch (kind(rng)) {
      case 0: start = std::round(start / step) * step; len = std::ceil(len / step) * step; break;  // on the grid
      case 1: len = 1.0; start = std::round(start); break;                                          // one second
      case 2: start = std::round(start); len = std::round(len); break;                              // whole seconds
      default: break;                                                                               // anywhere
    }
    out.push_back({start, start + len});
  }
  return out;
}

}  // namespace

TEST(PitchSchedule, NoPieceInsideABlackoutFliesAnythingButTheMinimumDragPitch) {
  const LqrController c(test::case_one_config());
  const DragGeometry& g = c.nominal_geometry();
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> theta(-0.4, 0.4), da(-200.0, 200.0);
  std::size_t pieces_checked = 0, blocked_pieces = 0, splits = 0;
  for (int trial = 0; trial < 400; ++trial) {
    PitchScheduleOptions o;
    o.horizon_s = (trial % 2 == 0) ? 2.0 * kDay : 0.5 * kDay + 250.0;  // also a short last hold
    o.chaser_blackouts = random_blackouts(rng, o.horizon_s, o.step_s);
    o.target_blackouts = random_blackouts(rng, o.horizon_s, o.step_s);
    const MeanRelativeState w0{theta(rng), da(rng)};
    const PitchSchedule s = plan_pitch_schedule(c, w0, o);
    ASSERT_FALSE(s.samples.empty());
    // The hold grid is there, each hold once: t = j step and the horizon.
    std::size_t holds = 0;
    for (const auto& x : s.samples) {
      if (!x.hold_start) continue;
      const double expected = std::min(static_cast<double>(holds) * o.step_s, o.horizon_s);
      ASSERT_EQ(x.t_s, expected) << trial;
      ++holds;
    }
    ASSERT_EQ(holds, static_cast<std::size_t>(std::ceil(o.horizon_s / o.step_s)) + 1) << trial;
    double fixed_c = 0.0, fixed_t = 0.0;
    std::size_t hold = 0;
    for (std::size_t i = 0; i + 1 < s.samples.size(); ++i) {
      const PitchScheduleSample& x = s.samples[i];
      if (x.hold_start) hold = i;
      else ++splits;
      const double t0 = x.t_s, t1 = s.samples[i + 1].t_s;
      ASSERT_GT(t1, t0) << trial << " " << i;
      // Inside or outside each satellite's blackouts throughout the piece (both ends and the middle agree).
      const double e = std::min(1e-5, 0.25 * (t1 - t0));
      for (const auto& [list, flag, beta, commanded] :
           {std::tuple{&o.chaser_blackouts, x.chaser_blackout, x.beta_chaser_rad, &PitchCommand::beta_chaser_rad},
            std::tuple{&o.target_blackouts, x.target_blackout, x.beta_target_rad, &PitchCommand::beta_target_rad}}) {
        const bool inside = in_blackout(*list, 0.5 * (t0 + t1));
        ASSERT_EQ(in_blackout(*list, t0 + e), inside) << trial << " " << i;
        ASSERT_EQ(in_blackout(*list, t1 - e), inside) << trial << " " << i;
        ASSERT_EQ(flag, inside) << trial << " " << i;
        if (inside) {
          ASSERT_EQ(beta, kBlackoutPitchRad) << trial << " " << i;
          ++blocked_pieces;
        } else {
          // Outside: the command of the hold, from the state predicted at its start.
          ASSERT_EQ(beta, c.command(s.samples[hold].state).*commanded) << trial << " " << i;
        }
      }
      if (x.chaser_blackout) fixed_c += t1 - t0;
      if (x.target_blackout) fixed_t += t1 - t0;
      // The prediction flies the angles: the input of Eq. 16-17 for the pair, held exactly over the piece (Eq. 18).
      ASSERT_NEAR(x.nu_applied_per_m, input_from_pitch(g, c.config().densities, x.beta_chaser_rad, x.beta_target_rad),
                  1e-12 * std::abs(c.limits().nu_max_per_m));
      const MeanRelativeState next = c.plant().propagate_held_input(x.state, x.nu_applied_per_m, t1 - t0);
      ASSERT_EQ(s.samples[i + 1].state.delta_theta_rad, next.delta_theta_rad) << trial << " " << i;
      ASSERT_EQ(s.samples[i + 1].state.delta_a_m, next.delta_a_m) << trial << " " << i;
      ++pieces_checked;
    }
    // The time flown at the fixed pitch is the measure of the blackouts inside the horizon.
    EXPECT_NEAR(fixed_c, union_measure(o.chaser_blackouts, o.horizon_s), 1e-6) << trial;
    EXPECT_NEAR(fixed_t, union_measure(o.target_blackouts, o.horizon_s), 1e-6) << trial;
  }
  EXPECT_GT(blocked_pieces, 1000u);
  EXPECT_GT(splits, 1000u);
  RecordProperty("pieces_checked", std::to_string(pieces_checked));
}

TEST(PitchSchedule, BlackoutsOutsideTheHorizonChangeNothing) {
  const LqrController c(test::case_one_config());
  const MeanRelativeState w0{-20.0 * constants::kDegToRad, -10.0};
  const PitchSchedule plain = plan_pitch_schedule(c, w0);
  PitchScheduleOptions o;
  o.chaser_blackouts = {{-7200.0, -1.0}, {86400.5, 90000.0}, {500.0, 500.0}};  // before, after the end, empty
  o.target_blackouts = {{-10.0, 0.0}};
  const PitchSchedule s = plan_pitch_schedule(c, w0, o);
  ASSERT_EQ(s.samples.size(), plain.samples.size());
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    EXPECT_TRUE(s.samples[i].hold_start);
    EXPECT_FALSE(s.samples[i].chaser_blackout || s.samples[i].target_blackout) << i;
    EXPECT_EQ(s.samples[i].beta_chaser_rad, plain.samples[i].beta_chaser_rad) << i;
    EXPECT_EQ(s.samples[i].beta_target_rad, plain.samples[i].beta_target_rad) << i;
    EXPECT_EQ(s.samples[i].state.delta_theta_rad, plain.samples[i].state.delta_theta_rad) << i;
  }
  // The last sample (the horizon, what is held until the next schedule) is inside a blackout that starts there.
  o.chaser_blackouts = {{86400.0, 90000.0}};
  const PitchSchedule end = plan_pitch_schedule(c, w0, o);
  EXPECT_TRUE(end.samples.back().chaser_blackout);
  EXPECT_EQ(end.samples.back().beta_chaser_rad, kBlackoutPitchRad);
  EXPECT_EQ(end.samples.back().state.delta_a_m, plain.samples.back().state.delta_a_m);
}

TEST(PitchSchedule, WithAnEclipseEveryOrbitTheClosedLoopStillConvergesLater) {
  // Both satellites held at 90 deg for 2000 s of every 5580-s orbit (the ~36 % shadow fraction of a 420-km orbit
  // at small beta angle), the target - 20 deg ahead - entering 310 s before the chaser: the mean model from
  // -20 deg still enters the Eq. 39 radius and stays, later than without (150.7 d) since the authority is cut by
  // the shadow fraction while saturated.
  const LqrController c(test::case_one_config());
  const double radius = paper_radius();
  PitchScheduleOptions o;
  o.horizon_s = 450.0 * kDay;
  const double period = 5580.0, shadow = 2000.0;
  for (double t = 1000.0; t < o.horizon_s; t += period) {
    o.chaser_blackouts.push_back({t, t + shadow});
    o.target_blackouts.push_back({t - 310.0, t - 310.0 + shadow});
  }
  const MeanRelativeState w0{-20.0 * constants::kDegToRad, -10.0};
  const PitchSchedule s = plan_pitch_schedule(c, w0, o);
  const auto entry = first_entry_time_s(s, radius);
  const auto settle = settling_time_s(s, radius);
  ASSERT_TRUE(entry.has_value());
  ASSERT_TRUE(settle.has_value());
  const auto plain = first_entry_time_s(plan_pitch_schedule(c, w0, [] {
    PitchScheduleOptions plain_options;
    plain_options.horizon_s = 450.0 * kDay;
    return plain_options;
  }()), radius);
  ASSERT_TRUE(plain.has_value());
  RecordProperty("days_to_radius_eclipse", std::to_string(*entry / kDay));
  RecordProperty("days_settled_eclipse", std::to_string(*settle / kDay));
  RecordProperty("days_to_radius_plain", std::to_string(*plain / kDay));
  std::printf("mean model from -20 deg: radius reached at %.2f d with the eclipse blackouts (settled %.2f d), %.2f d "
              "without\n", *entry / kDay, *settle / kDay, *plain / kDay);
  EXPECT_GT(*entry, *plain);
  EXPECT_LT(*settle, 450.0 * kDay);
  EXPECT_LT(normalised_norm(s.samples.back().state), 0.1 * radius);
}
