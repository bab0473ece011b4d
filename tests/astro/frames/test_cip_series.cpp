// The IAU 2006/2000A X, Y, s series against SOFA's published test values (t_sofa_c.c: iauXy06 and iauS06 at
// JD(TT) 2400000.5 + 53736.0), the parsed tables against their headers, and the interpolator against the series.
#include <gtest/gtest.h>

#include <cmath>

#include "astro/frames/cip_series.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/iers_tables.hpp"

namespace dragfleet::astro {
namespace {

constexpr double kUas = 3.141592653589793 / (180.0 * 3600.0 * 1.0e6);

TEST(CipSeries, MatchesSofaTestValues) {
  const double t = (53736.0 + 2400000.5 - 2451545.0) / 36525.0;
  const CipCoordinates c = cip_coordinates_series(t);
  EXPECT_NEAR(c.x_rad, 0.5791308486706011e-3, 0.01 * kUas);
  EXPECT_NEAR(c.y_rad, 0.4020579816732961e-4, 0.01 * kUas);
  EXPECT_NEAR(c.s_rad, -0.1220032213076463e-7, 0.01 * kUas);
}

TEST(CipSeries, TablesHaveTheTermCountsOfTheirHeaders) {
  const CipSeries x = parse_cip_series(iers_data::kTab52a, "5.2a");
  const CipSeries y = parse_cip_series(iers_data::kTab52b, "5.2b");
  const CipSeries s = parse_cip_series(iers_data::kTab52d, "5.2d");
  EXPECT_EQ(x.terms[0].size(), 1306u);
  EXPECT_EQ(x.terms[1].size(), 253u);
  EXPECT_EQ(y.terms[0].size(), 962u);
  EXPECT_EQ(s.terms[0].size(), 33u);
  EXPECT_DOUBLE_EQ(x.polynomial_uas[0], -16617.0);
  EXPECT_DOUBLE_EQ(x.polynomial_uas[1], 2004191898.0);
  EXPECT_DOUBLE_EQ(y.polynomial_uas[2], -22407274.7);
  EXPECT_DOUBLE_EQ(s.polynomial_uas[3], -72574.11);
}

TEST(CipSeries, RejectsATableWhoseBlockIsShort) {
  std::string text(iers_data::kTab52d);
  text.replace(text.find("Number of terms = 33"), 20, "Number of terms = 34");
  EXPECT_THROW(parse_cip_series(text, "bad"), ParseError);
}

TEST(CipSeries, InterpolationStaysWithinOneMicroarcsecond) {
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Epoch e = Epoch::from_utc(2016, 6, 22) + k * 37231.7;  // 86 days, at odd times of day
    const CipCoordinates a = cip_coordinates(e);
    const CipCoordinates b = cip_coordinates_series(e.julian_centuries_tt());
    worst = std::max({worst, std::abs(a.x_rad - b.x_rad), std::abs(a.y_rad - b.y_rad), std::abs(a.s_rad - b.s_rad)});
  }
  // 1 uas is 0.03 mm at LEO radius.
  EXPECT_LT(worst, 1.0 * kUas) << worst / kUas << " uas";
}

}  // namespace
}  // namespace dragfleet::astro
