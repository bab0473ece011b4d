// The IERS finals2000A reader (data/iers/finals.all.iau2000.txt, IERS Rapid Service/Prediction Center):
// values at the daily nodes equal the file's columns; interpolation; leap seconds; predictions; the span.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "astro/core/errors.hpp"
#include "astro/time/earth_orientation_parameters.hpp"

namespace dragfleet::astro {
namespace {

constexpr double kArcsec = 3.141592653589793 / (180.0 * 3600.0);

const EopTable& table() {
  static const EopTable t = [] {
    std::ifstream in(std::string(DRAGFLEET_DATA_DIR) + "/iers/finals.all.iau2000.txt");
    std::stringstream ss;
    ss << in.rdbuf();
    return EopTable::parse_iers_finals(ss.str(), "finals.all.iau2000.txt");
  }();
  return t;
}

TEST(EopTable, NodeValuesAreTheFilesColumns) {
  // Row " 4 4 6 53101.00 I -0.140722 ... 0.333536 ... I-0.4399498 ... 1.5244 ... I -0.104 ... -0.042".
  const EarthOrientationValues v = table().at(Epoch::from_utc(2004, 4, 6));
  EXPECT_NEAR(v.x_pole_rad, -0.140722 * kArcsec, 1e-15);
  EXPECT_NEAR(v.y_pole_rad, 0.333536 * kArcsec, 1e-15);
  EXPECT_NEAR(v.ut1_minus_utc_s, -0.4399498, 1e-9);
  EXPECT_NEAR(v.lod_s, 1.5244e-3, 1e-12);
  EXPECT_NEAR(v.dx_rad, -0.104e-3 * kArcsec, 1e-16);
  EXPECT_NEAR(v.dy_rad, -0.042e-3 * kArcsec, 1e-16);
  EXPECT_FALSE(v.predicted);
  EXPECT_TRUE(v.from_data);
}

TEST(EopTable, InterpolatesBetweenDays) {
  // Vallado Example 3-14's epoch: between the rows of 2004-04-06 and -07, close to the linear value.
  const EarthOrientationValues v = table().at(Epoch::from_utc(2004, 4, 6, 7, 51, 28.386009));
  const double f = (7.0 * 3600 + 51 * 60 + 28.386009) / 86400.0;
  EXPECT_NEAR(v.ut1_minus_utc_s, -0.4399498 + f * (-0.4414071 + 0.4399498), 2e-5);
  EXPECT_NEAR(v.x_pole_rad / kArcsec, -0.140722 + f * (-0.140160 + 0.140722), 2e-5);
}

TEST(EopTable, LeapSecondIsAStepInUt1MinusUtcOnly) {
  // 2016-12-31T23:59:60 UTC: UT1 - UTC jumps by +1 s, UT1 itself is continuous.
  const Epoch before = Epoch::from_utc(2016, 12, 31, 23, 59, 59.0);
  const Epoch after = Epoch::from_utc(2017, 1, 1, 0, 0, 0.5);
  const double jump = table().at(after).ut1_minus_utc_s - table().at(before).ut1_minus_utc_s;
  EXPECT_NEAR(jump, 1.0, 1e-5);
  // The interpolant across the step is smooth: midday values on either side are close to their rows.
  EXPECT_NEAR(table().at(Epoch::from_utc(2016, 12, 31, 12)).ut1_minus_utc_s, -0.4082, 2e-3);
  EXPECT_NEAR(table().at(Epoch::from_utc(2017, 1, 1, 12)).ut1_minus_utc_s, 0.5905, 2e-3);
}

TEST(EopTable, SpanPredictionsAndFallback) {
  EXPECT_EQ(table().first_epoch(), Epoch::from_utc(1973, 1, 2));
  ASSERT_TRUE(table().first_predicted_epoch().has_value());
  EXPECT_TRUE(table().at(table().last_epoch() - 86400.0).predicted);
  EXPECT_THROW(table().at(table().last_epoch() + 86400.0), DataUnavailable);
  const EarthOrientationValues zero = table().at(table().last_epoch() + 86400.0, EopFallback::kZero);
  EXPECT_FALSE(zero.from_data);
  EXPECT_EQ(zero.ut1_minus_utc_s, 0.0);
}

TEST(EopTable, MalformedRowsNameTheirLine) {
  const std::string good =
      " 4 4 6 53101.00 I -0.140722 0.000071  0.333536 0.000057  I-0.4399498 0.0000028  1.5244 0.0019  I    -0.104    0.151    -0.042    0.166\n";
  std::string bad = good;
  bad.replace(19, 8, "-0.1x072");
  try {
    (void)EopTable::parse_iers_finals(good + bad, "f.txt");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("f.txt line 2: x_p"), std::string::npos) << e.what();
  }
  EXPECT_THROW(EopTable::parse_iers_finals("", "empty.txt"), ParseError);
}

}  // namespace
}  // namespace dragfleet::astro
