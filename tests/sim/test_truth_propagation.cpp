// The truth model's propagator settings (sim/truth_propagation.hpp) against tight runs of the same problems.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/forces/ballistic_drag_force.hpp"
#include "astro/propagation/propagator.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "estimator/relative_state_estimator.hpp"
#include "controller/high_drag_schedule.hpp"
#include "sim/truth_propagation.hpp"
#include "controller/model_factory.hpp"

namespace dragfleet::sim {
using controller::HighDragSchedule;
using controller::ScheduleAttitudeLaw;
using controller::DragWindow;
using controller::DutyCycle;
using controller::make_gravity;
namespace {
// Two Doves one day at 505 km with EGM96 10x10, NRLMSISE-00 and flock3p-like commands (four high-drag pulses per
// orbit of 20 / 40 % duty, a 10 % duty cycle in neither mode): the truth settings, stepping onto the 900 s samples
// and onto every mode change of controller::ScheduleAttitudeLaw::switch_epochs (propagate_truth, as the simulator), against the same stops
// at rel 1e-13 and steps <= 30 s (the propagator then integrates each constant-mode piece exactly; an independent
// check of that is Propagator.AForceThatJumpsOnAnOutputEpochIsIntegratedFromEachSide). Requirement: the relative
// along-track position - what the phasing controller steers - well below the 10 m OD noise; the absolute error
// (mostly the integrator's common along-track phase) within 15 m a day. Measured (session 9): 7 m absolute,
// 0.1-0.5 m relative; the pre-session-9 settings (rel 1e-10, 300 s samples, across the switches): 10-30 m relative.
TEST(TruthPropagatorOptions, OneDayOfSwitchedDragAgreesWithATightRunInTheRelativePosition) {
  auto atm = std::make_shared<astro::Nrlmsise00Atmosphere>(std::make_shared<astro::ConstantSpaceWeather>());
  auto gravity = controller::make_gravity("egm96:10x10");
  const astro::Epoch t0 = astro::Epoch::from_utc(2017, 2, 15);
  const double period = 5677.0;
  struct Sat {
    astro::CartesianState x0;
    std::shared_ptr<astro::ForceModel> force;
    std::shared_ptr<controller::ScheduleAttitudeLaw> law;
  };
  std::vector<Sat> sats;
  for (int k = 0; k < 2; ++k) {
    astro::MeanKeplerian m;
    m.epoch = t0;
    m.a_m = astro::constants::kEarthRadius + 505e3 + 3000.0 * k;
    m.e = 0.001;
    m.i_rad = 97.4 * astro::constants::kDegToRad;
    m.M_rad = 1.5 * k;
    std::vector<controller::DragWindow> windows;
    const double duty = 0.2 + 0.2 * k;
    for (double t = 0.0; t < 86400.0; t += period / 4.0) {
      windows.push_back({t0 + (t + 100.0 * k), t0 + (t + 100.0 * k + duty * period / 4.0), 1.0});
    }
    controller::DutyCycle busy;
    busy.period_s = period;
    busy.fraction = 0.1;
    busy.phase_s = 1000.0 + 700.0 * k;
    auto law = std::make_shared<controller::ScheduleAttitudeLaw>(std::make_shared<controller::HighDragSchedule>(windows, period), busy, t0);
    auto force = std::make_shared<astro::ForceModel>(gravity);
    force->add(std::make_shared<astro::BallisticDragForce>(atm, astro::ModeBallisticCoefficients{60.0, 20.0, 30.0}));
    force->set_attitude_law(law);
    sats.push_back({astro::mean_to_cartesian(m), force, law});
  }
  std::vector<astro::Epoch> samples;
  for (double t = 900.0; t <= 86400.0 + 1e-6; t += 900.0) samples.push_back(t0 + t);
  auto run = [&](const Sat& s, const astro::PropagatorOptions& o, std::int64_t* rhs) {
    const astro::TrajectoryResult r = propagate_truth(o, *s.force, *s.law, s.x0, samples);
    EXPECT_TRUE(r.summary.ok()) << r.summary.message;
    if (rhs) *rhs += r.summary.rhs_evaluations;
    for (std::size_t i = 0; i < r.states.size(); ++i) EXPECT_EQ(r.states[i].epoch, samples[i]);
    return r.states;
  };
  astro::PropagatorOptions tight = truth_propagator_options();
  tight.rel_tolerance = 1e-13;
  tight.abs_tolerance = 1e-7;
  tight.max_step_s = 30.0;
  std::int64_t rhs = 0;
  const auto a = run(sats[0], truth_propagator_options(), &rhs);
  const auto b = run(sats[1], truth_propagator_options(), &rhs);
  const auto a_ref = run(sats[0], tight, nullptr);
  const auto b_ref = run(sats[1], tight, nullptr);
  ASSERT_EQ(a.size(), samples.size());
  ASSERT_EQ(b.size(), samples.size());
  double worst_abs = 0.0, worst_rel = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    worst_abs = std::max({worst_abs, (a[i].r_eci_m - a_ref[i].r_eci_m).norm(), (b[i].r_eci_m - b_ref[i].r_eci_m).norm()});
    // Relative along-track: the difference of the two satellites' along-track errors (each along its own velocity).
    const double ea = (a[i].r_eci_m - a_ref[i].r_eci_m).dot(a_ref[i].v_eci_m_s.normalized());
    const double eb = (b[i].r_eci_m - b_ref[i].r_eci_m).dot(b_ref[i].v_eci_m_s.normalized());
    worst_rel = std::max(worst_rel, std::abs(eb - ea));
  }
  RecordProperty("absolute_m", std::to_string(worst_abs));
  RecordProperty("relative_along_track_m", std::to_string(worst_rel));
  EXPECT_LT(worst_abs, 15.0);
  EXPECT_LT(worst_rel, 1.0);
  EXPECT_LT(rhs / 2, 7000);  // the point of the choice: fewer evaluations than the 7 500 of the settings before
}

}  // namespace
}  // namespace dragfleet::sim
