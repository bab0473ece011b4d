// FlareFilteredSpaceWeather: a previous-day F10.7 above max_ratio x F10.7A is replaced by F10.7A, every other index
// kept. The CSSI reader already replaces the one such day of the shipped file (2011-03-07: F10.7 obs 938.6 sfu,
// Ctr81 obs 115.0 sfu; astro/spaceweather/cssi_space_weather.hpp), so the wrapper is checked here on providers
// that carry a burst: constant indices with the file's values of that day. NRLMSISE-00 fails on them (negative
// exospheric temperature).
#include <gtest/gtest.h>

#include <cmath>

#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/errors.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "sim/lqr/flare_filtered_space_weather.hpp"
#include "tests/sim/lqr/lqr_test_support.hpp"

namespace dragfleet::sim {
namespace {

std::shared_ptr<const astro::SpaceWeather> cssi_ptr() {
  return std::shared_ptr<const astro::SpaceWeather>(std::shared_ptr<const astro::SpaceWeather>{}, &test::cssi());
}

std::shared_ptr<const astro::SpaceWeather> burst() {  // the 2011-03-07 burst and its 81-day mean
  return std::make_shared<astro::ConstantSpaceWeather>(938.6, 115.0, 7.0);  // Ap 7: a quiet day
}

TEST(FlareFilteredSpaceWeather, ReplacesABurstOnly) {
  const astro::Epoch t = astro::Epoch::from_utc(2011, 3, 8, 6);
  const FlareFilteredSpaceWeather filtered(burst());
  const astro::SpaceWeatherIndices x = filtered.at(t);
  EXPECT_DOUBLE_EQ(x.f107_prev_day_sfu, 115.0);  // replaced by the 81-day centred mean
  EXPECT_DOUBLE_EQ(x.f107a_81d_sfu, 115.0);
  EXPECT_DOUBLE_EQ(x.ap_daily, 7.0);
  ASSERT_EQ(filtered.substituted_days(t, t + 2 * 86400.0).size(), 3u);
  // 2.9 x the mean is kept.
  const FlareFilteredSpaceWeather high(std::make_shared<astro::ConstantSpaceWeather>(333.5, 115.0, 7.0));
  EXPECT_DOUBLE_EQ(high.at(t).f107_prev_day_sfu, 333.5);
  EXPECT_TRUE(high.substituted_days(t, t + 2 * 86400.0).empty());
  // The shipped file through the reader: nothing left to replace in the Mazal cases' span.
  EXPECT_TRUE(FlareFilteredSpaceWeather(cssi_ptr())
                  .substituted_days(astro::Epoch::from_utc(2010, 1, 11, 12, 23), astro::Epoch::from_utc(2011, 12, 31))
                  .empty());
}

TEST(FlareFilteredSpaceWeather, KeepsNrlmsise00InsideItsDomain) {
  const astro::Epoch t = astro::Epoch::from_utc(2011, 3, 8, 0, 23);
  const astro::Vec3 r(6800e3, 0.0, 0.0);
  EXPECT_THROW(astro::Nrlmsise00Atmosphere(burst()).sample(t, r), NumericalError);
  const auto filtered = std::make_shared<FlareFilteredSpaceWeather>(burst());
  const double rho = astro::Nrlmsise00Atmosphere(filtered).density(t, r);
  EXPECT_GT(rho, 1e-13);
  EXPECT_LT(rho, 1e-11);
  // The shipped file through the reader, which replaced the burst itself: inside the domain too.
  const double rho_file = astro::Nrlmsise00Atmosphere(cssi_ptr()).density(t, r);
  EXPECT_GT(rho_file, 1e-13);
  EXPECT_LT(rho_file, 1e-11);
}

TEST(FlareFilteredSpaceWeather, RefusesBadInput) {
  EXPECT_THROW(FlareFilteredSpaceWeather(nullptr), InvalidArgument);
  EXPECT_THROW(FlareFilteredSpaceWeather(cssi_ptr(), 1.0), InvalidArgument);
  EXPECT_THROW(FlareFilteredSpaceWeather(cssi_ptr(), std::nan("")), InvalidArgument);
}

}  // namespace
}  // namespace dragfleet::sim
