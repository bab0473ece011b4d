// Epoch: UTC/TAI/TT/GPS scales, leap seconds, Julian dates, ISO-8601.
// References: IERS Bulletin C (leap seconds); Vallado, Fundamentals of Astrodynamics and Applications, 4th ed.,
// Example 3-4 (Julian date); the J2000.0 definition (2000-01-01T12:00:00 TT = 11:58:55.816 UTC).
#include <gtest/gtest.h>

#include "astro/core/errors.hpp"
#include "astro/time/epoch.hpp"
#include "astro/time/leap_seconds.hpp"

using dragfleet::InvalidArgument;
using dragfleet::ParseError;
using dragfleet::astro::Epoch;
using dragfleet::astro::TimeScale;

TEST(Epoch, Iso8601RoundTrip) {
  const Epoch e = Epoch::parse_iso8601("2016-10-22T00:00:00.000Z");
  EXPECT_EQ(e.to_iso8601_utc(), "2016-10-22T00:00:00.000Z");
  EXPECT_EQ(Epoch::parse_iso8601("2010-01-11T12:23:00.125Z").to_iso8601_utc(3), "2010-01-11T12:23:00.125Z");
  EXPECT_EQ(Epoch::parse_iso8601("2017-02-15 06:07:08.5").to_iso8601_utc(1), "2017-02-15T06:07:08.5Z");
  EXPECT_EQ(Epoch::parse_iso8601("2016-10-22").to_iso8601_utc(0), "2016-10-22T00:00:00Z");
}

TEST(Epoch, DayOfYearFormIsCcsdsTimeCodeB) {
  EXPECT_EQ(Epoch::parse_iso8601("2016-296T00:00:00"), Epoch::parse_iso8601("2016-10-22T00:00:00"));
  EXPECT_EQ(Epoch::parse_iso8601("2016-10-22T00:00:00Z").day_of_year_utc(), 296);
}

TEST(Epoch, RoundingCarriesIntoTheNextMinute) {
  const Epoch e = Epoch::from_utc(2016, 12, 31, 23, 58, 59.9996);
  EXPECT_EQ(e.to_iso8601_utc(3), "2016-12-31T23:59:00.000Z");
}

TEST(Epoch, TaiMinusUtcFollowsBulletinC) {
  EXPECT_DOUBLE_EQ(Epoch::from_utc(1972, 1, 1).tai_minus_utc(), 10.0);
  EXPECT_DOUBLE_EQ(Epoch::from_utc(1972, 6, 30, 23, 59, 59).tai_minus_utc(), 10.0);
  EXPECT_DOUBLE_EQ(Epoch::from_utc(1972, 7, 1).tai_minus_utc(), 11.0);
  EXPECT_DOUBLE_EQ(Epoch::from_utc(2016, 12, 31, 12).tai_minus_utc(), 36.0);
  EXPECT_DOUBLE_EQ(Epoch::from_utc(2017, 1, 1).tai_minus_utc(), 37.0);
  EXPECT_DOUBLE_EQ(Epoch::from_utc(2026, 12, 13).tai_minus_utc(), 37.0);
}

TEST(Epoch, LeapSecondIsARealSecond) {
  const Epoch before = Epoch::from_utc(2016, 12, 31, 23, 59, 59);
  const Epoch leap = Epoch::parse_iso8601("2016-12-31T23:59:60Z");
  const Epoch after = Epoch::from_utc(2017, 1, 1);
  EXPECT_DOUBLE_EQ(leap - before, 1.0);
  EXPECT_DOUBLE_EQ(after - before, 2.0);
  EXPECT_EQ(leap.to_iso8601_utc(), "2016-12-31T23:59:60.000Z");
  EXPECT_EQ((leap + 0.5).to_iso8601_utc(), "2016-12-31T23:59:60.500Z");
  EXPECT_THROW(Epoch::parse_iso8601("2016-06-30T23:59:60Z"), ParseError);  // no leap second that day
  EXPECT_NO_THROW(Epoch::parse_iso8601("2015-06-30T23:59:60Z"));
}

TEST(Epoch, JulianDates) {
  // Vallado Example 3-4: 1996 October 26, 14:20:00 UT -> JD 2450383.09722222.
  EXPECT_NEAR(Epoch::from_utc(1996, 10, 26, 14, 20, 0).jd_utc(), 2450383.09722222, 1e-8);
  EXPECT_DOUBLE_EQ(Epoch::from_utc(2000, 1, 1, 12).mjd_utc(), 51544.5);
  // J2000.0 = 2000-01-01T12:00:00 TT = 11:58:55.816 UTC (TAI - UTC = 32 s, TT - TAI = 32.184 s).
  const Epoch j2000 = Epoch::from_utc(2000, 1, 1, 11, 58, 55.816);
  EXPECT_NEAR(j2000.jd_tt(), 2451545.0, 1e-9);
  EXPECT_NEAR(j2000.julian_centuries_tt(), 0.0, 1e-12);
  EXPECT_EQ(Epoch::from_calendar({2000, 1, 1, 12, 0, 0.0}, TimeScale::kTt), j2000);
}

TEST(Epoch, GpsAndTaiScales) {
  // GPS time started 1980-01-06T00:00:00 UTC, when TAI - UTC = 19 s = TAI - GPS.
  const Epoch gps0 = Epoch::from_calendar({1980, 1, 6, 0, 0, 0.0}, TimeScale::kGps);
  EXPECT_EQ(gps0, Epoch::from_utc(1980, 1, 6));
  const Epoch e = Epoch::parse_iso8601("2016-10-22T00:00:37", TimeScale::kTai);
  EXPECT_EQ(e, Epoch::from_utc(2016, 10, 22, 0, 0, 1.0));
  const auto cal = e.to_calendar(TimeScale::kGps);
  EXPECT_EQ(cal.hour, 0);
  EXPECT_EQ(cal.minute, 0);
  EXPECT_NEAR(cal.second, 18.0, 1e-9);
  EXPECT_THROW(Epoch::parse_iso8601("2016-10-22T00:00:37Z", TimeScale::kTai), ParseError);
}

TEST(Epoch, ArithmeticKeepsSubMicrosecondResolutionOverDecades) {
  const Epoch a = Epoch::from_utc(1975, 3, 1);
  const Epoch far = a + 1.0e9;  // 31.7 years later
  const Epoch b = far + 1.0e-7;
  EXPECT_NEAR(b - far, 1.0e-7, 1e-13);             // the stored fraction keeps the 100 ns step
  EXPECT_NEAR((b - 1.0e9) - a, 1.0e-7, 1e-13);
  EXPECT_LT(a, b);
}

TEST(Epoch, SecondsOfDayAndDayOfYear) {
  const Epoch e = Epoch::from_utc(2016, 12, 31, 6, 30, 15.25);
  EXPECT_EQ(e.day_of_year_utc(), 366);
  EXPECT_DOUBLE_EQ(e.seconds_of_day_utc(), 6 * 3600 + 30 * 60 + 15.25);
}

TEST(Epoch, InvalidTextIsAnErrorQuotingIt) {
  for (const char* bad : {"", "abc", "2016-13-01", "2016-02-30", "2016-10-22T24:00:00", "2016-10-22T00:60:00",
                          "2016-10-22T00:00:00.Z", "2016-10-22X00:00:00", "2016-10-22T00:00:00Zjunk", "1969-12-31",
                          "2300-01-01", "2015-366T00:00:00"}) {
    try {
      Epoch::parse_iso8601(bad);
      FAIL() << "accepted '" << bad << "'";
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(Epoch::from_utc(1971, 12, 31), InvalidArgument);
  EXPECT_THROW(Epoch::from_utc(2016, 2, 30), InvalidArgument);
}

TEST(Epoch, MjdAndSecondsOfDayAreTheCalendarFieldsToTheBit) {
  // Reference: the definitions through the civil calendar (to_calendar's fields, then days_from_civil), which
  // mjd_utc / seconds_of_day_utc skip for speed; compared bit for bit over 60 years in steps of 1 day + 1234.567 s,
  // and through the leap second at the end of 2016.
  const auto reference_mjd = [](const Epoch& e) {
    const auto t = e.to_calendar(TimeScale::kUtc);
    const double sod = t.hour * 3600.0 + t.minute * 60.0 + t.second;
    return 51544.0 + static_cast<double>(dragfleet::astro::days_from_civil(t.year, t.month, t.day)) + sod / 86400.0;
  };
  std::size_t checked = 0;
  for (Epoch e = Epoch::from_utc(1975, 3, 1, 0); e < Epoch::from_utc(2035, 1, 1, 0); e = e + 87634.567) {
    const auto t = e.to_calendar(TimeScale::kUtc);
    ASSERT_EQ(e.mjd_utc(), reference_mjd(e)) << e.to_iso8601_utc(6);
    ASSERT_EQ(e.seconds_of_day_utc(), t.hour * 3600.0 + t.minute * 60.0 + t.second) << e.to_iso8601_utc(6);
    // The combined form the density model calls (its day of year kept per thread): the same two values.
    int day_of_year = 0;
    double seconds_of_day = 0.0;
    e.utc_day_of_year_and_seconds(day_of_year, seconds_of_day);
    ASSERT_EQ(day_of_year, static_cast<int>(dragfleet::astro::days_from_civil(t.year, t.month, t.day) -
                                            dragfleet::astro::days_from_civil(t.year, 1, 1)) + 1)
        << e.to_iso8601_utc(6);
    ASSERT_EQ(day_of_year, e.day_of_year_utc());
    ASSERT_EQ(seconds_of_day, e.seconds_of_day_utc());
    ++checked;
  }
  EXPECT_GT(checked, 20000u);
  const Epoch leap = Epoch::from_utc(2016, 12, 31, 23, 59, 60.25);
  EXPECT_EQ(leap.mjd_utc(), reference_mjd(leap));
  EXPECT_DOUBLE_EQ(leap.seconds_of_day_utc(), 86400.25);
  int day_of_year = 0;
  double seconds_of_day = 0.0;
  leap.utc_day_of_year_and_seconds(day_of_year, seconds_of_day);
  EXPECT_EQ(day_of_year, 366);
  EXPECT_DOUBLE_EQ(seconds_of_day, 86400.25);
}

TEST(Epoch, TheLeapSecondLookupKeptPerThreadFollowsEveryJump) {
  // The thread's last leap-second interval is reused (epoch.cpp, steps_started_by): epochs taken in turn on either
  // side of steps, and on the leap second itself, must each get Bulletin C's value.
  const Epoch a = Epoch::from_utc(2016, 12, 31, 23, 59, 59.5);
  const Epoch leap = Epoch::parse_iso8601("2016-12-31T23:59:60.5Z");
  const Epoch b = Epoch::from_utc(2017, 1, 1, 0, 0, 0.5);
  const Epoch early = Epoch::from_utc(1972, 6, 30, 12);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(a.tai_minus_utc(), 36.0);
    EXPECT_DOUBLE_EQ(b.tai_minus_utc(), 37.0);
    EXPECT_EQ(leap.to_iso8601_utc(1), "2016-12-31T23:59:60.5Z");
    EXPECT_DOUBLE_EQ(early.tai_minus_utc(), 10.0);
    EXPECT_DOUBLE_EQ(leap.seconds_of_day_utc(), 86400.5);
    EXPECT_DOUBLE_EQ(b.seconds_of_day_utc(), 0.5);
  }
}

// The integer TAI nanoseconds the daemon stores and serves (storage/epoch_codec) and the blackout cuts lie on: a
// round trip through from_tai_nanoseconds is exact either side of J2000 (to the nearest: the fraction is a double),
// and the directed roundings bracket an instant that is off the grid.
TEST(Epoch, TaiNanosecondsRoundTripAndDirectedRounding) {
  for (const std::int64_t ns : {std::int64_t{0}, std::int64_t{1}, std::int64_t{-1}, std::int64_t{-1'000'000'001},
                                std::int64_t{851'472'000'123'456'789}, std::int64_t{-315'619'200'999'999'999}}) {
    const Epoch t = Epoch::from_tai_nanoseconds(ns);
    EXPECT_EQ(t.to_tai_nanoseconds(), ns);
  }
  const Epoch off = Epoch::from_tai_parts(851'472'000, 0.25e-9 + 7e-9);  // 7.25 ns past a whole second
  EXPECT_EQ(off.to_tai_nanoseconds(), 851'472'000'000'000'007);
  EXPECT_EQ(off.to_tai_nanoseconds(Epoch::NsRounding::kDown), 851'472'000'000'000'007);
  EXPECT_EQ(off.to_tai_nanoseconds(Epoch::NsRounding::kUp), 851'472'000'000'000'008);
}
