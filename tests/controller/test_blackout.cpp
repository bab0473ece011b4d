// Drag-mode blackouts (controller/blackout.hpp). References: the shadow boundaries of a circular orbit with beta
// angle 0 in closed form (tests/astro/ephemeris/test_eclipse.cpp: the shadow is entered at b + a + R_E/d from the
// anti-Sun direction, b = asin(R_E / r), a = asin(R_sun / d)), and an independent search on the exact two-body
// positions every 10 ms; the property the operations issue asks for (issue 24) over random plans: no flown
// high-drag instant inside a blackout, the flown schedule unchanged outside them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/ephemeris/eclipse.hpp"
#include "astro/ephemeris/sun_position.hpp"
#include "controller/blackout.hpp"

namespace dragfleet::controller {
namespace {

constexpr double kPi = astro::constants::kPi;
const astro::Epoch kT0 = astro::Epoch::from_utc(2024, 3, 1);

/// A circular two-body orbit whose plane holds the Sun's direction at kT0 (beta angle 0 then).
struct CircularOrbit {
  double r_m, n_rad_s;
  astro::Vec3 p, q;  // in-plane unit vectors: p towards the Sun at kT0
  explicit CircularOrbit(double alt_m, const astro::EarthOrientation& earth)
      : r_m(astro::constants::kWgs84A + alt_m), n_rad_s(std::sqrt(astro::constants::kMuEarth / (r_m * r_m * r_m))) {
    p = astro::sun_position_gcrf_m(kT0, earth).normalized();
    q = p.cross(astro::Vec3(0.3, -0.2, 1.0)).normalized();  // any direction normal to p
  }
  astro::CartesianState at(double t_s) const {
    const double u = n_rad_s * t_s;
    astro::CartesianState s;
    s.epoch = kT0 + t_s;
    s.r_eci_m = r_m * (std::cos(u) * p + std::sin(u) * q);
    s.v_eci_m_s = r_m * n_rad_s * (-std::sin(u) * p + std::cos(u) * q);
    return s;
  }
  SampledTrajectory sampled(double span_s, double step_s) const {
    SampledTrajectory t{"sat-01", {}};
    for (double x = 0.0; x <= span_s + 1e-9; x += step_s) t.states.push_back(at(x));
    return t;
  }
};

TEST(BlackoutShadow, BetaZeroOrbitEntryAndExitToTheClosedFormAndABruteForceSearch) {
  const auto earth = astro::EarthOrientation::standard();
  const CircularOrbit orbit(500e3, *earth);
  const double period_s = 2.0 * kPi / orbit.n_rad_s;
  const auto shadows = shadow_intervals(orbit.sampled(6.0 * 3600.0, 60.0), *earth, 1e-3);
  ASSERT_GE(shadows.size(), 3u);
  const double b = std::asin(astro::constants::kWgs84A / orbit.r_m);
  const double a = std::asin(astro::kSunRadiusM / astro::kAstronomicalUnitM);
  const double closed_form_s = period_s * (b + a + std::asin(astro::constants::kWgs84A / astro::kAstronomicalUnitM)) / kPi;
  const auto in_shadow = [&](double t_s) {
    const astro::CartesianState s = orbit.at(t_s);
    return astro::conical_shadow(s.r_eci_m, astro::sun_position_gcrf_m(s.epoch, *earth)).in_eclipse();
  };
  for (const auto& sh : shadows) {
    EXPECT_EQ(sh.reason, "eclipse");
    // The Sun's apparent motion (0.99 deg/day) changes the satellite's angular rate relative to the Sun by up to
    // 2e-7 / 1.1e-3 = 1.8e-4 of n (0.4 s of a 36-min shadow; measured 0.30 s for this plane), and the plane drifts
    // off the Sun by 0.04 deg an orbit (beta^2 effect, < 1 ms).
    EXPECT_NEAR(sh.end - sh.start, closed_form_s, 0.4);
    // The sign change of the exact shadow within 10 ms of each root (the Hermite interpolation of 60-s samples
    // and TOMS 748 to 1 ms).
    for (const auto& [t, entering] : {std::pair{sh.start, true}, std::pair{sh.end, false}}) {
      const double x = t - kT0;
      EXPECT_EQ(in_shadow(x - 0.01), !entering) << t.to_iso8601_utc(3);
      EXPECT_EQ(in_shadow(x + 0.01), entering) << t.to_iso8601_utc(3);
    }
  }
  // At 500 km: 35.8 min of shadow per 94.6-min orbit.
  EXPECT_NEAR(closed_form_s / 60.0, 35.8, 0.1);
}

TEST(SatelliteBlackouts, RulesContactsAndOperatorWindows) {
  const auto earth = astro::EarthOrientation::standard();
  const CircularOrbit orbit(500e3, *earth);
  const SampledTrajectory track = orbit.sampled(86400.0, 60.0);
  BlackoutOptions o;
  o.span_s = 6.0 * 3600.0;
  o.rules = {BlackoutRule::kNoHighDragInEclipse};
  o.windows = {{"sat-01", kT0 + 100.0, kT0 + 200.0}, {"sat-02", kT0 + 300.0, kT0 + 400.0}};
  auto bl = satellite_blackouts("sat-01", kT0, &track, {}, o, *earth);
  const auto shadows = shadow_intervals(track, *earth);
  int eclipses = 0;
  for (const auto& x : bl) {
    if (x.reason == "eclipse") {
      ++eclipses;
      EXPECT_EQ(x.start.tai_fraction_seconds(), 0.0);  // widened to whole seconds
      EXPECT_EQ(x.end.tai_fraction_seconds(), 0.0);
    }
  }
  int within_span = 0;
  for (const auto& s : shadows) within_span += s.start < kT0 + o.span_s;
  EXPECT_EQ(eclipses, within_span);
  EXPECT_EQ(std::count_if(bl.begin(), bl.end(), [](const auto& x) { return x.reason == "operator"; }), 1);
  ASSERT_TRUE(std::any_of(bl.begin(), bl.end(), [&](const auto& x) {
    return x.reason == "unpredicted" && x.start == kT0 + o.span_s;
  }));
  // Sunlight: the complement over the span - with the eclipses, every instant of the span once.
  o.rules = {BlackoutRule::kNoHighDragInSunlight};
  o.windows.clear();
  const auto sun = satellite_blackouts("sat-01", kT0, &track, {}, o, *earth);
  for (double x = 0.5; x < o.span_s - 2.0; x += 7.3) {
    const astro::Epoch t = kT0 + x;
    const auto covers = [&](const std::vector<Blackout>& v, const char* reason) {
      return std::count_if(v.begin(), v.end(), [&](const auto& b) { return b.reason == reason && b.start <= t && t < b.end; });
    };
    const auto n = covers(bl, "eclipse") + covers(sun, "sunlight");
    EXPECT_TRUE(n == 1 || (n == 2 && std::any_of(shadows.begin(), shadows.end(), [&](const auto& s) {
                  return std::abs(s.start - t) < 1.0 || std::abs(s.end - t) < 1.0;  // the widened second
                }))) << x;
  }
  // Near contacts: [rise - N, set + N]; contacts after the span do not count.
  o.rules.clear();
  o.near_contact_s = 600.0;
  Contact c;
  c.station = "Svalbard";
  c.rise = kT0 + 3000.5;
  c.set = kT0 + 3500.0;
  Contact late = c;
  late.rise = kT0 + 7.0 * 3600.0, late.set = late.rise + 400.0;
  const auto near = satellite_blackouts("sat-01", kT0, &track, {c, late}, o, *earth);
  ASSERT_EQ(near.size(), 2u);
  EXPECT_EQ(near[0].reason, "contact Svalbard");
  EXPECT_DOUBLE_EQ(near[0].start - kT0, 2400.0);
  EXPECT_DOUBLE_EQ(near[0].end - kT0, 4100.0);
  EXPECT_EQ(near[1].reason, "unpredicted");
  // A trajectory that could not be predicted: no high drag from the epoch on.
  const auto failed = satellite_blackouts("sat-01", kT0, nullptr, {}, o, *earth);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0].reason, "prediction_failed");
  EXPECT_EQ(failed[0].start, kT0);
  // Operator windows only: no trajectory needed.
  BlackoutOptions ops;
  ops.windows = {{"sat-01", kT0 + 10.0, kT0 + 20.0}};
  EXPECT_EQ(satellite_blackouts("sat-01", kT0, nullptr, {}, ops, *earth).size(), 1u);
  EXPECT_TRUE(satellite_blackouts("sat-02", kT0, nullptr, {}, ops, *earth).empty());
}

TEST(BlackoutOptions, Validate) {
  BlackoutOptions o;
  EXPECT_NO_THROW(o.validate());
  EXPECT_FALSE(o.any());
  o.windows = {{"sat-01", kT0 + 20.0, kT0 + 10.0}};
  EXPECT_THROW(o.validate(), InvalidArgument);
  o.windows.clear();
  o.near_contact_s = -1.0;
  EXPECT_THROW(o.validate(), InvalidArgument);
  EXPECT_EQ(blackout_rule_of("no_high_drag_in_eclipse"), BlackoutRule::kNoHighDragInEclipse);
  EXPECT_THROW(blackout_rule_of("eclipse_only"), InvalidArgument);
}

TEST(WithoutBlackouts, SplitsAWindowAroundEachBlackoutAndKeepsThePulsePhase) {
  const HighDragSchedule s({{kT0, kT0 + 1000.0, 1.0}, {kT0 + 2000.0, kT0 + 2000.0 + 10.0 * 600.0, 0.25}}, 600.0);
  const HighDragSchedule f = without_blackouts(s, {{kT0 + 400.0, kT0 + 500.0, "eclipse"},
                                                   {kT0 + 3250.0, kT0 + 3300.0, "operator"}});
  EXPECT_TRUE(f.high_drag_at(kT0 + 399.0));
  EXPECT_FALSE(f.high_drag_at(kT0 + 450.0));
  EXPECT_TRUE(f.high_drag_at(kT0 + 500.0));
  // The partial-duty window's third pulse [3200, 3350) loses [3250, 3300); the others are as before.
  EXPECT_TRUE(f.high_drag_at(kT0 + 3249.0));
  EXPECT_FALSE(f.high_drag_at(kT0 + 3260.0));
  EXPECT_TRUE(f.high_drag_at(kT0 + 3310.0));
  EXPECT_FALSE(f.high_drag_at(kT0 + 3360.0));
  EXPECT_TRUE(f.high_drag_at(kT0 + 3810.0));
  EXPECT_DOUBLE_EQ(s.high_drag_seconds(kT0, kT0 + 1e5) - f.high_drag_seconds(kT0, kT0 + 1e5), 150.0);
}

TEST(BlackoutProperty, NoFlownHighDragInsideABlackoutAndNothingChangedOutside) {
  std::mt19937_64 rng(20240301);  // seeded: reproducible
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double period_s = 600.0 + 5000.0 * u(rng);
    std::vector<DragWindow> windows;
    double t = 3000.0 * u(rng);
    const int n = static_cast<int>(8.0 * u(rng));
    for (int k = 0; k < n; ++k) {
      const double len = 20000.0 * u(rng) + 1.0;
      windows.push_back({kT0 + t, kT0 + t + len, u(rng) < 0.4 ? 0.05 + 0.9 * u(rng) : 1.0});
      t += len + 5000.0 * u(rng);  // gaps may be small: windows of different duty touch
    }
    const HighDragSchedule planned(windows, period_s);
    std::vector<Blackout> blackouts;
    const int m = static_cast<int>(12.0 * u(rng));
    for (int k = 0; k < m; ++k) {
      const double a = (t + 5000.0) * u(rng) - 2000.0;
      blackouts.push_back({kT0 + a, kT0 + a + 8000.0 * u(rng) + 0.5, "operator"});  // overlaps allowed
    }
    const HighDragSchedule flown = without_blackouts(planned, blackouts);
    for (int k = 0; k < 400; ++k) {
      const astro::Epoch x = kT0 + ((t + 6000.0) * u(rng) - 3000.0);
      const bool inside = std::any_of(blackouts.begin(), blackouts.end(),
                                      [&](const auto& b) { return b.start <= x && x < b.end; });
      if (inside) {
        ASSERT_FALSE(flown.high_drag_at(x)) << trial << " " << (x - kT0);
      } else {
        ASSERT_EQ(flown.high_drag_at(x), planned.high_drag_at(x)) << trial << " " << (x - kT0);
      }
    }
    for (const auto& w : flown.windows()) {  // no window starts inside a blackout either
      for (const auto& b : blackouts) {
        ASSERT_FALSE(b.start <= w.start && w.start < b.end)
            << trial << " window " << (w.start - kT0) << ".." << (w.end - kT0) << " duty " << w.duty << " blackout "
            << (b.start - kT0) << ".." << (b.end - kT0);
      }
    }
  }
}

}  // namespace
}  // namespace dragfleet::controller
