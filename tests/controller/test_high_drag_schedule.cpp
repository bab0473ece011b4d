// High-drag windows and the attitude law that flies them (Planet's binary modes, the 25 % station-keeping duty,
// and the imaging/downlink duty cycle of Foster et al. "Results").
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "astro/core/errors.hpp"
#include "controller/high_drag_schedule.hpp"

using namespace dragfleet;
using namespace dragfleet::controller;

namespace {
const astro::Epoch t0 = astro::Epoch::from_utc(2016, 6, 22);
}

TEST(HighDragSchedule, MergesAndLooksUp) {
  const HighDragSchedule s({{t0 + 3600, t0 + 7200}, {t0, t0 + 3600}, {t0 + 10000, t0 + 11000}});
  ASSERT_EQ(s.windows().size(), 2u);
  EXPECT_TRUE(s.high_drag_at(t0));
  EXPECT_TRUE(s.high_drag_at(t0 + 7199));
  EXPECT_FALSE(s.high_drag_at(t0 + 7200));
  EXPECT_FALSE(s.high_drag_at(t0 - 1));
  EXPECT_TRUE(s.high_drag_at(t0 + 10500));
  EXPECT_DOUBLE_EQ(s.high_drag_seconds(t0 - 100, t0 + 20000), 8200.0);
  EXPECT_THROW(HighDragSchedule({{t0 + 10, t0}}), InvalidArgument);
}

TEST(HighDragSchedule, PartialDutySpreadsOverEachPeriod) {
  const HighDragSchedule s({{t0, t0 + 86400, 0.25}}, 5400.0);  // 16 whole periods in the window
  EXPECT_TRUE(s.high_drag_at(t0 + 100));
  EXPECT_TRUE(s.high_drag_at(t0 + 5400 + 1300));
  EXPECT_FALSE(s.high_drag_at(t0 + 5400 + 1400));
  EXPECT_DOUBLE_EQ(s.high_drag_seconds(t0, t0 + 86400), 21600.0);
  int high = 0;
  for (int k = 0; k < 86400; k += 10) high += s.high_drag_at(t0 + k) ? 1 : 0;
  EXPECT_NEAR(high / 8640.0, 0.25, 0.01);
}

TEST(HighDragSchedule, NewPlanReplacesTheFuture) {
  const HighDragSchedule old({{t0, t0 + 5 * 86400.0}});
  const HighDragSchedule fresh({{t0 + 86400.0 * 3, t0 + 86400.0 * 4}});
  const HighDragSchedule s = old.replaced_from(t0 + 2 * 86400.0, fresh);
  EXPECT_TRUE(s.high_drag_at(t0 + 86400.0));
  EXPECT_FALSE(s.high_drag_at(t0 + 2.5 * 86400.0));
  EXPECT_TRUE(s.high_drag_at(t0 + 3.5 * 86400.0));
  EXPECT_FALSE(s.high_drag_at(t0 + 4.5 * 86400.0));
}

TEST(ScheduleAttitudeLaw, DutyCycleTakesTimeOutOfBothModes) {
  auto sched = std::make_shared<HighDragSchedule>(std::vector<DragWindow>{{t0, t0 + 86400}});
  DutyCycle duty{5000.0, 0.1, 0.0};
  const ScheduleAttitudeLaw law(sched, duty, t0);
  const astro::Vec3 r(7e6, 0, 0), v(0, 7.5e3, 0);
  EXPECT_EQ(law.attitude(t0 + 100, r, v).mode, astro::DragMode::kNeither);
  EXPECT_EQ(law.attitude(t0 + 600, r, v).mode, astro::DragMode::kHigh);
  EXPECT_EQ(law.attitude(t0 + 86400 + 600, r, v).mode, astro::DragMode::kLow);
  EXPECT_THROW(ScheduleAttitudeLaw(sched, DutyCycle{5000.0, 1.5, 0.0}, t0), InvalidArgument);
}

// The mode-change epochs the truth propagation steps onto, against the law itself sampled every second over a day
// (a full-duty window, a partial-duty one that starts and ends mid-pulse, a window across the end of the span and
// a duty cycle): every change between two samples brackets a listed epoch; a listed epoch may be no change (a
// window that ends between pulses, a switch inside a duty-cycle window), but only a few are.
TEST(ScheduleAttitudeLaw, SwitchEpochsAreExactlyTheModeChanges) {
  const astro::Epoch t0 = astro::Epoch::from_utc(2017, 2, 15);
  const double period = 5677.0;
  auto schedule = std::make_shared<HighDragSchedule>(
      std::vector<DragWindow>{{t0 + 1000.5, t0 + 4000.25, 1.0},
                              {t0 + 20000.0, t0 + 20000.0 + 3.6 * period, 0.3},
                              {t0 + 80000.0, t0 + 90000.0, 1.0}},
      period);
  DutyCycle busy;
  busy.period_s = period;
  busy.fraction = 0.1;
  busy.phase_s = 777.0;
  const astro::Epoch ref = t0 - 12345.0;
  const ScheduleAttitudeLaw law(schedule, busy, ref);
  const astro::Epoch t1 = t0 + 86400.0;
  const std::vector<astro::Epoch> switches = law.switch_epochs(t0, t1);
  ASSERT_FALSE(switches.empty());
  for (std::size_t i = 1; i < switches.size(); ++i) EXPECT_LT(switches[i - 1], switches[i]);
  const astro::Vec3 r(7e6, 0.0, 0.0), v(0.0, 7.6e3, 0.0);
  auto mode = [&](const astro::Epoch& t) { return law.attitude(t, r, v).mode; };
  std::size_t changes = 0;
  for (double s = 0.0; s < 86400.0; s += 1.0) {
    const astro::Epoch a = t0 + s, b = t0 + (s + 1.0);
    const auto inside = std::count_if(switches.begin(), switches.end(),
                                      [&](const astro::Epoch& e) { return a < e && !(b < e); });
    if (mode(a) != mode(b)) {
      ++changes;
      EXPECT_EQ(inside, 1) << "mode change in second " << s << " not listed once";
    }
  }
  EXPECT_GT(changes, 40u);
  EXPECT_GE(switches.size(), changes);
  EXPECT_LE(switches.size(), changes + 6);
  // The first and last listed epochs of the partial window: its start and a pulse end inside its last period.
  EXPECT_TRUE(std::find(switches.begin(), switches.end(), t0 + 20000.0) != switches.end());
  EXPECT_TRUE(law.switch_epochs(t0 + 86400.0, t0 + 86400.0).empty());
}
