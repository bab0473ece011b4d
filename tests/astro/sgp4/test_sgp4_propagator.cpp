// Sgp4Propagator beyond the verification set: the error codes the set cannot reach (2 and 5), epochs, the
// immutability of the deep-space integration, the operation modes and the gravity models.
#include <gtest/gtest.h>

#include <cmath>

#include "astro/sgp4/sgp4_propagator.hpp"
#include "astro/sgp4/tle.hpp"
#include "tests/astro/sgp4/tle_test_lines.hpp"

namespace dragfleet::astro::sgp4 {
namespace {

using test::kVanguardLine1;
using test::kVanguardLine2;

// Molniya 2-14 (8195, 12-h resonant) and the sub-orbital Minotaur R/B (28872) of the verification set.
GpElementSet molniya() {
  return parse_tle_lines("", "1 08195U 75081A   06176.33215444  .00000099  00000-0  11873-3 0   813",
                         "2 08195  64.1586 279.0717 6877146 264.7651  20.2257  2.00491383225656");
}
GpElementSet minotaur() {
  return parse_tle_lines("", "1 28872U 05037B   05333.02012661  .25992681  00000-0  24476-3 0  1534",
                         "2 28872  96.4736 157.9986 0303955 244.0492 110.6523 16.46015938 10708");
}
GpElementSet geo_low_inclination() {  // XM-3 (28626): 24-h resonant, Lyddane branch (i < 0.2 rad)
  return parse_tle_lines("", "1 28626U 05008A   06176.46683397 -.00000205  00000-0  10000-3 0  2190",
                         "2 28626   0.0019 286.9433 0000335  13.7918  55.6504  1.00270176  4891");
}

TEST(Sgp4Propagator, VanguardAtAnEpochEqualsTheMinutesSinceEpoch) {
  const Sgp4Propagator prop(parse_tle_lines("", kVanguardLine1, kVanguardLine2));
  // tcppver.out: t = 2520 min is 2000-06-29 12:50:19.733571 (printed to the microsecond), state
  // 5579.55640116 -3995.61396789 -1518.82108966 km.
  const TemeState by_epoch = prop.propagate(Epoch::parse_iso8601("2000-06-29T12:50:19.733568Z"));
  const TemeState by_minutes = prop.propagate_minutes(2520.0);
  EXPECT_NEAR(by_epoch.tsince_min, 2520.0, 1e-9);
  EXPECT_LT((by_epoch.r_teme_m - by_minutes.r_teme_m).norm(), 1e-3);
  EXPECT_LT((by_minutes.r_teme_m - Vec3(5579.55640116, -3995.61396789, -1518.82108966) * 1000.0).norm(), 1e-4);
  EXPECT_EQ(by_minutes.epoch, prop.elements().epoch + 2520.0 * 60.0);
  EXPECT_FALSE(prop.deep_space());
}

TEST(Sgp4Propagator, DeepSpaceResultDoesNotDependOnEarlierCalls) {
  const Sgp4Propagator prop(molniya());
  ASSERT_TRUE(prop.deep_space());
  const TemeState fresh = prop.propagate_minutes(1440.0);
  prop.propagate_minutes(2880.0);
  prop.propagate_minutes(-720.0);
  const TemeState again = prop.propagate_minutes(1440.0);
  EXPECT_EQ(fresh.r_teme_m, again.r_teme_m);
  EXPECT_EQ(fresh.v_teme_m_s, again.v_teme_m_s);
}

TEST(Sgp4Propagator, MeanMotionNotPositiveIsCode2AtEveryTime) {
  GpElementSet s = molniya();
  s.mean_motion_rad_s = 0.0;
  const Sgp4Propagator prop(s);
  EXPECT_EQ(prop.epoch_status(), Sgp4Status::kMeanMotionNegative);
  EXPECT_EQ(prop.propagate_minutes(10.0).status, Sgp4Status::kMeanMotionNegative);
  EXPECT_EQ(code(Sgp4Status::kMeanMotionNegative), 2);
  EXPECT_TRUE(std::isnan(prop.propagate_minutes(10.0).v_teme_m_s.z()));
}

TEST(Sgp4Propagator, EccentricityOutsideTheUnitIntervalIsCode1) {
  GpElementSet s = molniya();
  s.eccentricity = 1.0;
  EXPECT_EQ(Sgp4Propagator(s).propagate_minutes(0.0).status, Sgp4Status::kMeanEccentricityOutOfRange);
  s.eccentricity = -0.1;
  EXPECT_EQ(Sgp4Propagator(s).epoch_status(), Sgp4Status::kMeanEccentricityOutOfRange);
}

TEST(Sgp4Propagator, SubOrbitalEpochIsCode5WhenAsked) {
  // The paper's code propagates 28872 (perigee 51 km below the surface) until it decays; on request the epoch
  // elements are refused as sub-orbital.
  EXPECT_TRUE(Sgp4Propagator(minotaur()).propagate_minutes(5.0).ok());
  const Sgp4Propagator strict(minotaur(), Sgp4Options{.refuse_sub_orbital_epoch = true});
  EXPECT_EQ(strict.propagate_minutes(5.0).status, Sgp4Status::kEpochElementsSubOrbital);
  const Sgp4Propagator vanguard(parse_tle_lines("", kVanguardLine1, kVanguardLine2),
                                Sgp4Options{.refuse_sub_orbital_epoch = true});
  EXPECT_TRUE(vanguard.propagate_minutes(5.0).ok());
}

TEST(Sgp4Propagator, NonFiniteInputsAreBrokenContracts) {
  GpElementSet s = molniya();
  s.inclination_rad = std::nan("");
  EXPECT_THROW(Sgp4Propagator{s}, InvalidArgument);
  EXPECT_THROW(Sgp4Propagator(molniya()).propagate_minutes(INFINITY), InvalidArgument);
}

TEST(Sgp4Propagator, AfspcModeChangesOnlyWhatItShould) {
  // Near-earth SGP4 uses neither the sidereal angle nor dpper: both modes agree to the bit.
  const GpElementSet v = parse_tle_lines("", kVanguardLine1, kVanguardLine2);
  const TemeState i = Sgp4Propagator(v).propagate_minutes(4320.0);
  const TemeState a = Sgp4Propagator(v, Sgp4Options{.opsmode = OpsMode::kAfspc}).propagate_minutes(4320.0);
  EXPECT_EQ(i.r_teme_m, a.r_teme_m);
  // Deep space: the AFSPC sidereal angle (1970-based FK5 rate) is within 3e-10 rad of IAU-82 GMST and the
  // resonance terms see only that difference (theta cancels from the mean anomaly), so the resonant orbits agree
  // to well below a metre; a wrong angle in either mode would move them by kilometres.
  for (const GpElementSet& s : {geo_low_inclination(), molniya()}) {
    const TemeState di = Sgp4Propagator(s).propagate_minutes(2880.0);
    const TemeState da = Sgp4Propagator(s, Sgp4Options{.opsmode = OpsMode::kAfspc}).propagate_minutes(2880.0);
    EXPECT_LT((di.r_teme_m - da.r_teme_m).norm(), 0.01) << s.catalog_number;
  }
}

TEST(Sgp4Propagator, GravityModels) {
  const GravityConstants w72 = gravity_constants(GravityModel::kWgs72);
  const GravityConstants w84 = gravity_constants(GravityModel::kWgs84);
  const GravityConstants old = gravity_constants(GravityModel::kWgs72Old);
  // xke = 60 / sqrt(R^3 / mu) [1/min] (AIAA 2006-6753 Table 1).
  EXPECT_NEAR(w72.xke, 0.07436691613317342, 1e-15);
  EXPECT_NEAR(w84.xke, 60.0 / std::sqrt(6378.137 * 6378.137 * 6378.137 / 398600.5), 1e-16);
  EXPECT_EQ(old.xke, 0.0743669161);
  EXPECT_NEAR(w72.tumin * w72.xke, 1.0, 1e-15);
  // Same element set, other constants: a different but close orbit (km level after a day).
  const GpElementSet v = parse_tle_lines("", kVanguardLine1, kVanguardLine2);
  const double d = (Sgp4Propagator(v).propagate_minutes(1440.0).r_teme_m -
                    Sgp4Propagator(v, Sgp4Options{.gravity = GravityModel::kWgs84}).propagate_minutes(1440.0).r_teme_m)
                       .norm();
  EXPECT_GT(d, 1.0);
  EXPECT_LT(d, 20000.0);
}

}  // namespace
}  // namespace dragfleet::astro::sgp4
