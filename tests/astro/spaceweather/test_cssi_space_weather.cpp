// CssiSpaceWeather: NRLMSISE-00 inputs from the CSSI file. References: the shipped file
// data/spaceweather/SpaceWeather-All-v1.2.txt, whose lines are quoted beside each check (values picked by hand);
// the input conventions of NRLMSISE-00 (Picone et al. 2002 and the comments of its reference code): F10.7 of the
// previous day, 81-day centred F10.7A, ap array of switch 9 = -1.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "astro/core/errors.hpp"
#include "astro/spaceweather/cssi_space_weather.hpp"
#include "astro/time/leap_seconds.hpp"
#include "cssi_test_data.hpp"

using dragfleet::DataUnavailable;
using dragfleet::astro::CssiSpaceWeather;
using dragfleet::astro::CssiSpaceWeatherRecord;
using dragfleet::astro::Epoch;
using dragfleet::astro::parse_cssi_space_weather;
using dragfleet::astro::SpaceWeatherIndices;
using dragfleet::astro::SpaceWeatherSource;
using dragfleet::astro::test::cssi_file_table;

namespace {

const CssiSpaceWeather& shipped() {
  static const CssiSpaceWeather sw(cssi_file_table());
  return sw;
}

const CssiSpaceWeatherRecord& observed_record(int year, int month, int day) {
  const auto& obs = cssi_file_table().observed;
  const auto& first = obs.front();
  const auto index = dragfleet::astro::days_from_civil(year, month, day) -
                     dragfleet::astro::days_from_civil(first.year, first.month, first.day);
  return obs.at(static_cast<std::size_t>(index));
}

}  // namespace

// 2010-04-05 13:30 UTC, during the geomagnetic storm of 5-6 April 2010.
//   line 19197: "2010 04 03 2410 26 ... 167  12   5   5   4   7  18  12   9   9 0.5 2  18  77.4
//   0   79.4  81.6  77.4  79.5  83.2" line 19198: "2010 04 04 2410 27 ... 210  18  12  18   5   6   7  15  22  13 0.7 3
//   25  78.7 0   79.3  81.5  78.7  79.3  83.1" line 19199: "2010 04 05 2411  1 ... 380  15  18  56 179  67  48  32  22
//   55 1.6 7  26  79.3 0   79.2  81.4  79.3  79.1  83.0"
TEST(CssiSpaceWeather, Storm2010April5) {
  const SpaceWeatherIndices s = shipped().at(Epoch::from_utc(2010, 4, 5, 13, 30, 0.0));
  EXPECT_EQ(s.f107_prev_day_sfu, 78.7);  // observed F10.7 of 2010-04-04
  EXPECT_EQ(s.f107a_81d_sfu, 79.1);      // observed Ctr81 of 2010-04-05
  EXPECT_EQ(s.ap_daily, 55.0);
  EXPECT_EQ(s.ap_history[0], 55.0);
  EXPECT_EQ(s.ap_history[1], 67.0);   // 12-15 UT of 04-05
  EXPECT_EQ(s.ap_history[2], 179.0);  // 09-12 UT
  EXPECT_EQ(s.ap_history[3], 56.0);   // 06-09 UT
  EXPECT_EQ(s.ap_history[4], 18.0);   // 03-06 UT
  // 12..33 h before: 04-05 00-03 (15) and 04-04 21-24 .. 03-06 (22 15 7 6 5 18 12): 100/8.
  EXPECT_EQ(s.ap_history[5], 12.5);
  // 36..57 h before: 04-04 00-03 (18) and 04-03 21-24 .. 03-06 (9 12 18 7 4 5 5): 78/8.
  EXPECT_EQ(s.ap_history[6], 9.75);
  EXPECT_EQ(s.source, SpaceWeatherSource::kObserved);
}

// 2016-10-22 00:00 UTC, the epoch of Traub Table 1: the whole ap history lies in the previous days.
//   line 21588: "2016 10 19 2499 14 ... 113  12   7   4   5   4   5   5   3   6 0.3 1   0  75.8
//   0   82.5  88.5  76.5  83.1  87.4" line 21589: "2016 10 20 2499 15 ...  37   5   0   2   0   2   0   5   2   2 0.0 0
//   0  74.0 0   82.4  88.5  74.7  83.0  87.4" line 21590: "2016 10 21 2499 16 ...  13   0   3   2   0   0   0   0   2
//   1 0.0 0   0  77.1 0   82.2  88.5  77.8  82.9  87.5" line 21591: "2016 10 22 2499 17 ...  97   4   0   3   5   4   6
//   9   6   5 0.2 1   0  76.7 0   82.1  88.5  77.5  82.9  87.5"
TEST(CssiSpaceWeather, TraubEpoch2016October22ApHistoryAcrossMidnight) {
  const SpaceWeatherIndices s = shipped().at(Epoch::from_utc(2016, 10, 22));
  EXPECT_EQ(s.f107_prev_day_sfu, 77.8);  // observed F10.7 of 10-21 (adjusted would be 77.1)
  EXPECT_EQ(s.f107a_81d_sfu, 82.9);      // observed Ctr81 of 10-22 (adjusted 82.1, last-81 87.5)
  EXPECT_EQ(s.ap_daily, 5.0);
  EXPECT_EQ(s.ap_history[1], 4.0);  // 00-03 UT of 10-22
  EXPECT_EQ(s.ap_history[2], 2.0);  // 21-24 UT of 10-21
  EXPECT_EQ(s.ap_history[3], 0.0);  // 18-21 UT of 10-21
  EXPECT_EQ(s.ap_history[4], 0.0);  // 15-18 UT of 10-21
  // 10-21 12-15 .. 00-03 (0 0 2 3 0) and 10-20 21-24, 18-21, 15-18 (2 5 0): 12/8.
  EXPECT_EQ(s.ap_history[5], 1.5);
  // 10-20 12-15 .. 00-03 (2 0 2 0 5) and 10-19 21-24, 18-21, 15-18 (3 5 5): 22/8.
  EXPECT_EQ(s.ap_history[6], 2.75);
  // One second earlier the current interval is 21-24 UT of 10-21 and the previous day is 10-20.
  const SpaceWeatherIndices before = shipped().at(Epoch::from_utc(2016, 10, 21, 23, 59, 59.0));
  EXPECT_EQ(before.ap_history[1], 2.0);
  EXPECT_EQ(before.ap_history[2], 0.0);
  EXPECT_EQ(before.ap_daily, 1.0);
  EXPECT_EQ(before.f107_prev_day_sfu, 74.7);
}

// 2017-09-08 01:00 UTC, the storm of 7-8 September 2017.
//   line 21909: "2017 09 05 2511 11 ... 193  27  15   9   6   7   9  12   5  11 0.6 3   0 122.5 0   84.3  82.1
//   120.5  83.1  79.9" line 21910: "2017 09 06 2511 12 ... 150   5   5   5  12  15   6   2  18   8 0.5 2   0 134.9
//   0   84.3  82.8 132.9  83.1  80.6" line 21911: "2017 09 07 2511 13 ... 287  12  22  22  22  12   7  12 179  36 1.4 6
//   0 130.4 0   84.3  83.5 128.5  83.1  81.2" line 21912: "2017 09 08 2511 14 ... 487 207  39  32  48 236 154  94  39
//   106 1.9 8   0 118.5 0   84.3  84.0 116.8  83.1  81.8"
TEST(CssiSpaceWeather, Storm2017September8) {
  const SpaceWeatherIndices s = shipped().at(Epoch::from_utc(2017, 9, 8, 1, 0, 0.0));
  EXPECT_EQ(s.f107_prev_day_sfu, 128.5);  // observed of 09-07 (adjusted 130.4)
  EXPECT_EQ(s.f107a_81d_sfu, 83.1);
  EXPECT_EQ(s.ap_daily, 106.0);
  EXPECT_EQ(s.ap_history[0], 106.0);
  EXPECT_EQ(s.ap_history[1], 207.0);
  EXPECT_EQ(s.ap_history[2], 179.0);
  EXPECT_EQ(s.ap_history[3], 12.0);
  EXPECT_EQ(s.ap_history[4], 7.0);
  EXPECT_EQ(s.ap_history[5], 14.5);  // (12 22 22 22 12) of 09-07 + (18 2 6) of 09-06 = 116/8
  EXPECT_EQ(s.ap_history[6], 8.5);   // (15 12 5 5 5) of 09-06 + (5 12 9) of 09-05 = 68/8
}

TEST(CssiSpaceWeather, ObservedNotAdjustedFlux) {
  // line 16393: "2002 07 30 ... 174 234.1 0  178.5 169.6 208.5 174.4 165.4" (adjusted 234.1, observed 208.5)
  // line 16394: "2002 07 31 ... 148 214.8 0  179.2 169.9 192.6 175.1 165.5" (Ctr81 adjusted 179.2, observed 175.1)
  const SpaceWeatherIndices s = shipped().at(Epoch::from_utc(2002, 7, 31, 12, 0, 0.0));
  EXPECT_EQ(s.f107_prev_day_sfu, 208.5);
  EXPECT_EQ(s.f107a_81d_sfu, 175.1);
}

// A solar radio burst in the noon measurement (the reader's 3 x the 81-day mean rule):
//   line 19534: "2011 03 06 ... 142.5 114.5  90.0" (observed 142.5)
//   line 19535: "2011 03 07 ... 938.6 115.0 100.5" (observed 938.6, 8.2 x its Ctr81; flux qualifier 0)
//   line 19536: "2011 03 08 ... 166.7 115.4 101.6" (observed 166.7)
// 2011-03-07 takes its 81-day mean, 115.0; the days around keep their own.
TEST(CssiSpaceWeather, AFlareBurstDayTakesItsEightyOneDayMean) {
  EXPECT_EQ(observed_record(2011, 3, 7).f107_obs_sfu, 938.6);  // the table keeps what the file says
  EXPECT_EQ(shipped().at(Epoch::from_utc(2011, 3, 8, 12, 0, 0.0)).f107_prev_day_sfu, 115.0);
  EXPECT_EQ(shipped().at(Epoch::from_utc(2011, 3, 7, 12, 0, 0.0)).f107_prev_day_sfu, 142.5);
  EXPECT_EQ(shipped().at(Epoch::from_utc(2011, 3, 9, 12, 0, 0.0)).f107_prev_day_sfu, 166.7);
  EXPECT_EQ(shipped().at(Epoch::from_utc(2011, 3, 8, 12, 0, 0.0)).f107a_81d_sfu, 115.4);
}

TEST(CssiSpaceWeather, PreviousDayConventionAtEveryHourOfTheDay) {
  // Throughout 2016-10-22 the flux is that of 10-21 (77.8); from 10-23 00:00 it is that of 10-22 (77.5).
  for (int h = 0; h < 24; ++h) {
    EXPECT_EQ(shipped().at(Epoch::from_utc(2016, 10, 22, h, 30, 0.0)).f107_prev_day_sfu, 77.8) << h;
  }
  EXPECT_EQ(shipped().at(Epoch::from_utc(2016, 10, 23)).f107_prev_day_sfu, 77.5);
}

TEST(CssiSpaceWeather, F107aIsThe81DayCentredObservedMean) {
  // Independent path: the mean of the 81 daily observed fluxes from 40 days before to 40 days after, from the
  // table. The file rounds to 0.1 sfu, so the column matches the mean to 0.05 sfu; the trailing (last-81-day)
  // average is far off on these dates.
  for (const auto& [y, m, d] : {std::tuple{2010, 4, 5}, std::tuple{2016, 10, 22}, std::tuple{2017, 9, 8}}) {
    const auto& rec = observed_record(y, m, d);
    const std::size_t centre = static_cast<std::size_t>(rec.line_number - 20);
    double sum = 0.0;
    for (std::size_t k = centre - 40; k <= centre + 40; ++k) sum += cssi_file_table().observed[k].f107_obs_sfu;
    const double f107a = shipped().at(Epoch::from_utc(y, m, d, 6, 0, 0.0)).f107a_81d_sfu;
    EXPECT_NEAR(f107a, sum / 81.0, 0.05) << y << "-" << m << "-" << d;
    EXPECT_GT(std::abs(f107a - rec.f107_obs_lst81_sfu), 1.0);
  }
}

TEST(CssiSpaceWeather, DailyPredictions) {
  // line 24593: "2025 01 10 ... 165.0 0  193.9 201.5 170.6 199.9 206.6"  (last observed day)
  // line 24598: "2025 01 11 2610 23 27 27 23 23 23 27 20 23 193  12  12   9   9   9  12   7   9  10 0.6 3 114
  //              165.0 0  194.4 201.3 170.6 200.5 206.6"
  const SpaceWeatherIndices s = shipped().at(Epoch::from_utc(2025, 1, 11, 4, 0, 0.0));
  EXPECT_EQ(s.source, SpaceWeatherSource::kDailyPredicted);
  EXPECT_EQ(s.f107_prev_day_sfu, 170.6);  // observed 01-10
  EXPECT_EQ(s.f107a_81d_sfu, 200.5);
  EXPECT_EQ(s.ap_daily, 10.0);
  EXPECT_EQ(s.ap_history[1], 12.0);  // 03-06 UT
  EXPECT_EQ(s.ap_history[2], 12.0);  // 00-03 UT
  EXPECT_EQ(s.ap_history[3], 12.0);  // 01-10 21-24 UT (observed)
  // The day before is observed throughout: the result is still flagged by its least certain part.
  EXPECT_EQ(shipped().at(Epoch::from_utc(2025, 1, 10, 23, 0, 0.0)).source, SpaceWeatherSource::kObserved);
}

TEST(CssiSpaceWeather, GapBeforeTheFirstPredictedMonthHoldsTheLastDailyPrediction) {
  // line 24641: "2025 02 23 ... 104   5   5   5   5   5   5   5   5   5 0.2 1 169 220.0 0  187.4 196.1 224.7 191.2
  // 202.1" (the last daily prediction); MONTHLY_PREDICTED starts with 2025-03-01, so 02-24..02-28 take 02-23.
  const SpaceWeatherIndices s = shipped().at(Epoch::from_utc(2025, 2, 26));
  EXPECT_EQ(s.f107_prev_day_sfu, 224.7);
  EXPECT_EQ(s.f107a_81d_sfu, 191.2);
  EXPECT_EQ(s.ap_daily, 5.0);
  EXPECT_EQ(s.source, SpaceWeatherSource::kDailyPredicted);
  EXPECT_EQ(shipped().at(Epoch::from_utc(2025, 3, 1)).f107_prev_day_sfu, 224.7);
}

TEST(CssiSpaceWeather, MonthlyPredictions) {
  // line 24646: "2025 03 01 2612 18 26 26 26 26 26 26 26 26 208  11  11  11  11  11  11  11  11  11 0.7 3 150
  //              175.2 0  187.5 196.0 178.5 190.9 201.9"
  const SpaceWeatherIndices s = shipped().at(Epoch::from_utc(2025, 3, 15, 12, 0, 0.0));
  EXPECT_EQ(s.source, SpaceWeatherSource::kMonthlyPredicted);
  EXPECT_EQ(s.f107_prev_day_sfu, 178.5);
  EXPECT_EQ(s.f107a_81d_sfu, 190.9);
  EXPECT_EQ(s.ap_daily, 11.0);
  for (double ap : s.ap_history) EXPECT_EQ(ap, 11.0);
  // 03-31 is still March; 04-01 uses line 24647 "2025 04 01 ... 175.2 0  177.3 186.8 175.5 177.7 190.8".
  EXPECT_EQ(shipped().at(Epoch::from_utc(2025, 3, 31, 23, 0, 0.0)).f107a_81d_sfu, 190.9);
  EXPECT_EQ(shipped().at(Epoch::from_utc(2025, 4, 1, 1, 0, 0.0)).f107a_81d_sfu, 177.7);
  EXPECT_EQ(shipped().at(Epoch::from_utc(2025, 4, 2)).f107_prev_day_sfu, 175.5);
}

TEST(CssiSpaceWeather, HeldLastValuePastThePredictions) {
  // line 24739: "2032 12 01 2717 15 26 ... 208  11  11  11  11  11  11  11  11  11 0.7 3   1  68.2 0   68.2  68.3  70.1
  // 70.0  68.9" line 24740: "2033 01 01 2718 19  0  0  0  0  0  0  0  0   0   0   0   0   0   0   0   0   0   0 0.0 0
  // 1  68.2 0   76.4  68.2  70.5  78.3  69.8" The last month's geomagnetic fields are all zero (no prediction): its Ap
  // is taken from 2032-12 (11).
  const SpaceWeatherIndices jan = shipped().at(Epoch::from_utc(2033, 1, 20));
  EXPECT_EQ(jan.source, SpaceWeatherSource::kMonthlyPredicted);
  EXPECT_EQ(jan.f107_prev_day_sfu, 70.5);
  EXPECT_EQ(jan.f107a_81d_sfu, 78.3);
  EXPECT_EQ(jan.ap_daily, 11.0);
  EXPECT_EQ(shipped().last_covered_day().year, 2033);
  EXPECT_EQ(shipped().last_covered_day().month, 1);
  EXPECT_EQ(shipped().last_covered_day().day, 31);

  const SpaceWeatherIndices later = shipped().at(Epoch::from_utc(2045, 6, 1, 12, 0, 0.0));
  EXPECT_EQ(later.source, SpaceWeatherSource::kHeldLastValue);
  EXPECT_EQ(later.f107_prev_day_sfu, 70.5);
  EXPECT_EQ(later.f107a_81d_sfu, 78.3);
  EXPECT_EQ(later.ap_daily, 11.0);
  for (double ap : later.ap_history) EXPECT_EQ(ap, 11.0);
  // On 2033-02-01 the previous day is still covered but the day itself is held.
  EXPECT_EQ(shipped().at(Epoch::from_utc(2033, 2, 1)).source, SpaceWeatherSource::kHeldLastValue);
}

namespace {
std::string blank(std::string line, std::size_t first_col, std::size_t last_col) {
  line.replace(first_col - 1, last_col - first_col + 1, std::string(last_col - first_col + 1, ' '));
  return line;
}

// A small file starting on 2016-10-19 (lines 21588..21591 of the shipped file), then a daily prediction for 10-23
// made from line 21592 with its 3-hourly Kp and ap, Cp, C9 and Q blanked (Ap = 8 kept), then a monthly prediction
// for November without any geomagnetic value.
std::string small_file() {
  const std::string line_1023 =
      "2016 10 23 2499 18  3 20 27 13 20 20 27 30 160   2   7  12   5   7   7  12  15   8 0.5 2   0  76.0 0   82.1  "
      "88.5  76.9  82.9  87.6 ";
  std::string daily = blank(blank(blank(blank(line_1023, 19, 42), 47, 78), 83, 88), 99, 100);
  const std::string monthly =
      "2016 11 01 2500  1" + std::string(70, ' ') + "   0  80.0    " + " 80.0  80.0  81.0  81.0  81.0 ";
  return "BEGIN OBSERVED\n"
         "2016 10 19 2499 14 27 20 10 13 10 13 13  7 113  12   7   4   5   4   5   5   3   6 0.3 1   0  75.8 0   82.5  "
         "88.5  76.5  83.1  87.4 \n"
         "2016 10 20 2499 15 13  0  3  0  3  0 13  3  37   5   0   2   0   2   0   5   2   2 0.0 0   0  74.0 0   82.4  "
         "88.5  74.7  83.0  87.4 \n"
         "2016 10 21 2499 16  0  7  3  0  0  0  0  3  13   0   3   2   0   0   0   0   2   1 0.0 0   0  77.1 0   82.2  "
         "88.5  77.8  82.9  87.5 \n"
         "2016 10 22 2499 17 10  0  7 13 10 17 23 17  97   4   0   3   5   4   6   9   6   5 0.2 1   0  76.7 0   82.1  "
         "88.5  77.5  82.9  87.5 \n"
         "END OBSERVED\n"
         "BEGIN DAILY_PREDICTED\n" +
         daily + "\nEND DAILY_PREDICTED\nBEGIN MONTHLY_PREDICTED\n" + monthly + "\nEND MONTHLY_PREDICTED\n";
}
}  // namespace

TEST(CssiSpaceWeather, BeforeTheFirstRecordIsDataUnavailable) {
  const CssiSpaceWeather sw(parse_cssi_space_weather(small_file(), "small.txt"));
  EXPECT_THROW(sw.at(Epoch::from_utc(2016, 10, 1)), DataUnavailable);
  EXPECT_THROW(sw.at(Epoch::from_utc(2016, 10, 19, 12, 0, 0.0)), DataUnavailable);  // no previous day
  // 57 h of ap history reach back to 10-19 00:00 only from 10-21 09:00 on.
  EXPECT_THROW(sw.at(Epoch::from_utc(2016, 10, 21, 8, 59, 59.0)), DataUnavailable);
  EXPECT_NO_THROW(sw.at(Epoch::from_utc(2016, 10, 21, 9, 0, 0.0)));
  EXPECT_EQ(sw.first_valid_utc().day, 21);
  EXPECT_EQ(sw.first_valid_utc().hour, 9);
  try {
    sw.at(Epoch::from_utc(2016, 10, 1));
    FAIL();
  } catch (const DataUnavailable& e) {
    EXPECT_NE(std::string(e.what()).find("2016-10-19"), std::string::npos) << e.what();
  }
}

TEST(CssiSpaceWeather, BlankPredictedThreeHourlyApUseTheDailyAp) {
  const CssiSpaceWeather sw(parse_cssi_space_weather(small_file(), "small.txt"));
  const SpaceWeatherIndices s = sw.at(Epoch::from_utc(2016, 10, 23, 7, 0, 0.0));
  EXPECT_EQ(s.source, SpaceWeatherSource::kDailyPredicted);
  EXPECT_EQ(s.ap_daily, 8.0);
  EXPECT_EQ(s.ap_history[1], 8.0);  // 06-09 UT of 10-23: blank, daily Ap used
  EXPECT_EQ(s.ap_history[2], 8.0);
  EXPECT_EQ(s.ap_history[3], 8.0);
  EXPECT_EQ(s.ap_history[4], 6.0);  // 21-24 UT of 10-22, observed
  EXPECT_EQ(s.f107_prev_day_sfu, 77.5);
  EXPECT_EQ(s.f107a_81d_sfu, 82.9);
  // November: no Ap at all in the monthly record -> the daily Ap of the day before (the 10-23 prediction), held
  // through the month; 10-24..10-31 hold the 10-23 prediction.
  const SpaceWeatherIndices nov = sw.at(Epoch::from_utc(2016, 11, 10));
  EXPECT_EQ(nov.source, SpaceWeatherSource::kMonthlyPredicted);
  EXPECT_EQ(nov.ap_daily, 8.0);
  EXPECT_EQ(nov.f107_prev_day_sfu, 81.0);
  EXPECT_EQ(sw.at(Epoch::from_utc(2016, 10, 28)).f107_prev_day_sfu, 76.9);
  EXPECT_EQ(sw.at(Epoch::from_utc(2016, 12, 2)).source, SpaceWeatherSource::kHeldLastValue);
}

// at() keeps the last 3-hour interval per thread. Reference: a table constructed afresh for every query (its first
// lookup cannot hit the cache), for epochs hopping back and forth across interval boundaries (1 ms either side),
// across the positive leap second at the end of 2016 and between two tables.
TEST(CssiSpaceWeather, IntervalCacheChangesNoValue) {
  const CssiSpaceWeather other(cssi_file_table());
  const Epoch base = Epoch::from_utc(2016, 12, 31, 18);
  const double offsets_s[] = {0.0,     -0.001, 10799.999, 10800.0, 10800.001, 21599.5, 21600.0, 21601.0,
                              -3600.0, 5.0,    21600.5,   -0.001,  86400.0 * 40 + 7.0, 3.0};
  for (int pass = 0; pass < 2; ++pass) {
    for (const double dt : offsets_s) {
      const Epoch e = base + dt;
      const CssiSpaceWeather fresh(cssi_file_table());
      const SpaceWeatherIndices want = fresh.at(e);
      for (const CssiSpaceWeather* sw : {&shipped(), &other, &shipped()}) {
        const SpaceWeatherIndices got = sw->at(e);
        EXPECT_EQ(got.f107_prev_day_sfu, want.f107_prev_day_sfu) << e.to_iso8601_utc(3);
        EXPECT_EQ(got.f107a_81d_sfu, want.f107a_81d_sfu) << e.to_iso8601_utc(3);
        EXPECT_EQ(got.ap_daily, want.ap_daily) << e.to_iso8601_utc(3);
        for (std::size_t k = 0; k < want.ap_history.size(); ++k) {
          EXPECT_EQ(got.ap_history[k], want.ap_history[k]) << e.to_iso8601_utc(3) << " ap_history[" << k << "]";
        }
        EXPECT_EQ(got.source, want.source);
      }
    }
  }
}
