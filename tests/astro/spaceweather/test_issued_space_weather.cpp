// IssuedSpaceWeather: the space weather as known at an issue epoch. References: the shipped CSSI file
// (data/spaceweather/SpaceWeather-All-v1.2.txt) - its own last-81-day average of the observed flux
// (F10.7_OBS_LAST81, CelesTrak's column) for the persistence flux, its daily Ap summed independently for the Ap;
// the history itself, bit for bit, up to the issue epoch and wherever it has no observation.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "astro/core/errors.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "astro/spaceweather/cssi_space_weather.hpp"
#include "astro/spaceweather/issued_space_weather.hpp"
#include "astro/time/leap_seconds.hpp"
#include "cssi_test_data.hpp"

using namespace dragfleet;
using namespace dragfleet::astro;
using dragfleet::astro::test::cssi_file_table;

namespace {

std::shared_ptr<const CssiSpaceWeather> shipped() {
  static const auto sw = std::make_shared<const CssiSpaceWeather>(cssi_file_table());
  return sw;
}

const CssiSpaceWeatherRecord& observed_record(int year, int month, int day) {
  const auto& obs = cssi_file_table().observed;
  const auto& first = obs.front();
  const auto index = days_from_civil(year, month, day) - days_from_civil(first.year, first.month, first.day);
  return obs.at(static_cast<std::size_t>(index));
}

void expect_same(const SpaceWeatherIndices& a, const SpaceWeatherIndices& b) {
  EXPECT_EQ(a.f107_prev_day_sfu, b.f107_prev_day_sfu);
  EXPECT_EQ(a.f107a_81d_sfu, b.f107a_81d_sfu);
  EXPECT_EQ(a.ap_daily, b.ap_daily);
  EXPECT_EQ(a.ap_history, b.ap_history);
  EXPECT_EQ(a.source, b.source);
}

}  // namespace

TEST(IssuedSpaceWeather, UpToTheIssueEpochItIsTheHistoryBitForBit) {
  const Epoch t0 = Epoch::from_utc(2016, 6, 22, 6);
  const IssuedSpaceWeather known(shipped(), t0);
  for (const double dt_h : {-24.0 * 400, -24.0 * 30, -25.0, -3.0, -0.5, 0.0}) {
    const Epoch t = t0 + dt_h * 3600.0;
    expect_same(known.at(t), shipped()->at(t));
  }
}

TEST(IssuedSpaceWeather, BeyondItTheObservedRecordIsReplacedByPersistenceOfWhatWasKnown) {
  // 2016-06-22, flock2p's start, in the declining cycle 24: F10.7 fell from ~90 to ~75 sfu over the year after.
  const Epoch t0 = Epoch::from_utc(2016, 6, 22, 6);
  const IssuedSpaceWeather known(shipped(), t0);
  // The flux: the previous-day fluxes of the 81 days ending on 2016-06-22, i.e. the observed fluxes of the 81 days
  // ending on 2016-06-21 - CelesTrak's own last-81-day average of that day (printed to 0.1 sfu).
  const double lst81 = observed_record(2016, 6, 21).f107_obs_lst81_sfu;
  EXPECT_NEAR(known.persistence().f107_prev_day_sfu, lst81, 0.051);
  EXPECT_EQ(known.persistence().f107a_81d_sfu, known.persistence().f107_prev_day_sfu);
  // Ap: the daily Ap of the 27 days before 2016-06-22 (2016-05-26 .. 2016-06-21), summed here from the records.
  double ap = 0.0;
  for (int k = 0; k < 27; ++k) {
    int y = 0, m = 0, d = 0;
    civil_from_days(days_from_civil(2016, 5, 26) + k, y, m, d);
    ap += *observed_record(y, m, d).ap_daily;
  }
  EXPECT_NEAR(known.persistence().ap_daily, ap / 27.0, 1e-12);
  for (const double ap_k : known.persistence().ap_history) EXPECT_EQ(ap_k, known.persistence().ap_daily);
  // Every later epoch the file observed gets that forecast, flagged as held; the truth there differs.
  for (const double dt_days : {0.01, 1.0, 30.0, 300.0}) {
    const Epoch t = t0 + dt_days * 86400.0;
    const SpaceWeatherIndices s = known.at(t);
    EXPECT_EQ(s.source, SpaceWeatherSource::kHeldLastValue);
    EXPECT_EQ(s.f107_prev_day_sfu, known.persistence().f107_prev_day_sfu);
    EXPECT_EQ(s.ap_daily, known.persistence().ap_daily);
  }
  EXPECT_GT(std::abs(shipped()->at(t0 + 300.0 * 86400.0).f107a_81d_sfu - known.persistence().f107a_81d_sfu), 5.0);
  // Issued again a year later: the forecast moves with what was known then.
  IssuedSpaceWeather later(shipped(), t0);
  later.reissue(t0 + 365.0 * 86400.0);
  EXPECT_NEAR(later.persistence().f107_prev_day_sfu, observed_record(2017, 6, 21).f107_obs_lst81_sfu, 0.051);
  expect_same(later.at(t0 + 200.0 * 86400.0), shipped()->at(t0 + 200.0 * 86400.0));
}

TEST(IssuedSpaceWeather, WhereTheHistoryHasNoObservationItsOwnForecastStands) {
  // In real time the file's observations end before the cycle: its daily and monthly predictions are the forecast.
  const auto& obs = cssi_file_table().observed;
  const auto& last = obs.back();
  const Epoch t0 = Epoch::from_utc(last.year, last.month, last.day, 12);
  const IssuedSpaceWeather known(shipped(), t0);
  for (const double dt_days : {2.0, 20.0, 200.0}) {
    const Epoch t = t0 + dt_days * 86400.0;
    ASSERT_NE(shipped()->at(t).source, SpaceWeatherSource::kObserved);
    expect_same(known.at(t), shipped()->at(t));
  }
  // A constant source is its own forecast.
  const auto constant = std::make_shared<const ConstantSpaceWeather>(100.0, 110.0, 7.0);
  const IssuedSpaceWeather held(constant, Epoch::from_utc(2016, 1, 1));
  expect_same(held.at(Epoch::from_utc(2017, 1, 1)), constant->at(Epoch::from_utc(2017, 1, 1)));
}

namespace {

/// A history that starts on 2000-01-01 with a flux rising 1 sfu a day from 100 and Ap = 10 + the day number.
class StartsIn2000 final : public SpaceWeather {
 public:
  SpaceWeatherIndices at(const Epoch& epoch) const override {
    const double day = std::floor((epoch - Epoch::from_utc(2000, 1, 1)) / 86400.0);
    if (day < 0.0) throw DataUnavailable("StartsIn2000: before the first record");
    SpaceWeatherIndices s;
    s.f107_prev_day_sfu = 100.0 + day;
    s.f107a_81d_sfu = 100.0;
    s.ap_daily = 10.0 + day;
    s.ap_history.fill(s.ap_daily);
    s.source = SpaceWeatherSource::kObserved;
    return s;
  }
};

}  // namespace

TEST(IssuedSpaceWeather, DaysBeforeTheFirstRecordAreLeftOutOfTheMeans) {
  // Issued on day 10 (2000-01-11 06:00): fluxes of days 0..10 (mean 105), Ap of days 0..9 (mean 14.5).
  const auto history = std::make_shared<const StartsIn2000>();
  const IssuedSpaceWeather known(history, Epoch::from_utc(2000, 1, 11, 6));
  EXPECT_DOUBLE_EQ(known.persistence().f107_prev_day_sfu, 105.0);
  EXPECT_DOUBLE_EQ(known.persistence().ap_daily, 14.5);
  EXPECT_DOUBLE_EQ(known.at(Epoch::from_utc(2000, 6, 1)).f107a_81d_sfu, 105.0);
  // Issued on day 100: the full windows, days 20..100 and 73..99.
  const IssuedSpaceWeather later(history, Epoch::from_utc(2000, 1, 1, 6) + 100.0 * 86400.0);
  EXPECT_DOUBLE_EQ(later.persistence().f107_prev_day_sfu, 160.0);
  EXPECT_DOUBLE_EQ(later.persistence().ap_daily, 96.0);
}

TEST(IssuedSpaceWeather, RefusesANullHistoryAReadBeforeItIsIssuedAndAnEpochBeforeTheRecord) {
  EXPECT_THROW(IssuedSpaceWeather(nullptr), InvalidArgument);
  const IssuedSpaceWeather not_yet(shipped());
  EXPECT_THROW(not_yet.at(Epoch::from_utc(2016, 1, 1)), InvalidArgument);
  EXPECT_THROW(IssuedSpaceWeather(std::make_shared<const StartsIn2000>(), Epoch::from_utc(1999, 12, 31)),
               DataUnavailable);
}
