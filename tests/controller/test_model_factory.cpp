// The model factory's planning space weather (controller/model_factory.hpp): the one mapping of the
// space_weather_forecast setting that dragfleetd and the simulator both use. References: the shipped CSSI file
// itself ("file" is that history, the same object) and astro::IssuedSpaceWeather built directly (an independent
// construction of the persistence forecast, bit for bit).
#include <gtest/gtest.h>

#include <memory>

#include "astro/core/errors.hpp"
#include "astro/spaceweather/cssi_space_weather.hpp"
#include "astro/spaceweather/issued_space_weather.hpp"
#include "controller/model_factory.hpp"
#include "tests/astro/spaceweather/cssi_test_data.hpp"

namespace dragfleet::controller {
namespace {

std::shared_ptr<const astro::SpaceWeather> shipped() {
  static const auto sw = std::make_shared<const astro::CssiSpaceWeather>(astro::test::cssi_file_table());
  return sw;
}

void expect_same(const astro::SpaceWeatherIndices& a, const astro::SpaceWeatherIndices& b) {
  EXPECT_EQ(a.f107_prev_day_sfu, b.f107_prev_day_sfu);
  EXPECT_EQ(a.f107a_81d_sfu, b.f107a_81d_sfu);
  EXPECT_EQ(a.ap_daily, b.ap_daily);
  EXPECT_EQ(a.ap_history, b.ap_history);
  EXPECT_EQ(a.source, b.source);
}

TEST(ModelFactory, TheFileForecastIsTheHistoryItself) {
  const PlanningSpaceWeather w = make_planning_space_weather("file", shipped());
  EXPECT_EQ(w.weather, shipped());
  EXPECT_EQ(w.issued, nullptr);
}

TEST(ModelFactory, PersistenceIsTheSpaceWeatherAsKnownAtTheIssueEpochAndReissuesThroughItsHandle) {
  const astro::Epoch t0 = astro::Epoch::from_utc(2016, 6, 22, 6);
  const astro::Epoch t1 = t0 + 40.0 * 86400.0;
  const PlanningSpaceWeather w = make_planning_space_weather("persistence", shipped(), &t0);
  ASSERT_NE(w.issued, nullptr);
  EXPECT_EQ(w.weather.get(), w.issued.get());
  const astro::IssuedSpaceWeather direct(shipped(), t0);
  for (const double dt_days : {-30.0, 0.0, 10.0, 200.0})
    expect_same(w.weather->at(t0 + dt_days * 86400.0), direct.at(t0 + dt_days * 86400.0));
  // The simulator's form: not issued yet, then issued at each cycle through the handle.
  const PlanningSpaceWeather later = make_planning_space_weather("persistence", shipped());
  ASSERT_NE(later.issued, nullptr);
  EXPECT_THROW((void)later.weather->at(t0), InvalidArgument);
  later.issued->reissue(t1);
  const astro::IssuedSpaceWeather direct1(shipped(), t1);
  for (const double dt_days : {-30.0, 0.0, 10.0, 200.0})
    expect_same(later.weather->at(t1 + dt_days * 86400.0), direct1.at(t1 + dt_days * 86400.0));
}

TEST(ModelFactory, AModelWithoutSpaceWeatherGetsNoneAndAnUnknownForecastIsRefused) {
  EXPECT_EQ(make_planning_space_weather("persistence", nullptr).weather, nullptr);
  EXPECT_EQ(make_planning_space_weather("file", nullptr).weather, nullptr);
  EXPECT_THROW((void)make_planning_space_weather("mcnish_lincoln", shipped()), InvalidArgument);
  EXPECT_THROW(check_space_weather_forecast("File"), InvalidArgument);
  EXPECT_NO_THROW(check_space_weather_forecast("file"));
  EXPECT_NO_THROW(check_space_weather_forecast("persistence"));
}

}  // namespace
}  // namespace dragfleet::controller
