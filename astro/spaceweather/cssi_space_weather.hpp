#pragma once
// SpaceWeather from a parsed CSSI table (astro/spaceweather/cssi_space_weather_table.hpp), with the input
// conventions of NRLMSISE-00 (Picone et al. 2002, and the comments of its reference implementation):
//   f107_prev_day_sfu  OBSERVED F10.7 of the UTC day before the epoch's day,
//   f107a_81d_sfu      OBSERVED 81-day centred average F10.7 of the epoch's day (the file's "Obs Ctr81" column),
//   ap_daily           daily Ap of the epoch's day,
//   ap_history         [0] daily Ap, [1] 3-hourly ap of the 3-h interval (00-03 UT, ...) holding the epoch,
//                      [2], [3], [4] the ap of the intervals 3, 6 and 9 h before, [5] mean of the eight 3-hourly ap
//                      of the intervals 12..33 h before, [6] mean of the eight of 36..57 h before; the intervals run
//                      back across midnight into the previous days' records.
//
// Which record a UTC day takes:
//   1. its OBSERVED record; else its DAILY_PREDICTED record;
//   2. else the MONTHLY_PREDICTED record of its month (source kMonthlyPredicted);
//   3. a day inside the covered span without a record of its own (days between the last daily prediction and the
//      first predicted month) takes the latest record before it, with that record's source;
//   4. after the last day covered (the end of the last predicted month) the last day's values are held and the
//      source is kHeldLastValue;
//   5. before the first OBSERVED day, at(epoch) throws DataUnavailable; it also does so when the day before or
//      the 57 h of ap history reach before the first record.
// Gaps in the predictions: a 3-hourly ap left blank in a prediction is replaced by that day's daily Ap; a blank
// daily Ap by the mean of the eight 3-hourly ap if all are present, else by the daily Ap of the day before. A
// predicted record whose geomagnetic fields are all zero (all eight Kp, the Kp sum, all eight ap, Ap and Cp; the
// producer's placeholder for "no prediction", seen in the last MONTHLY_PREDICTED record of the shipped file) is
// treated as blank in the same way. The MONTHLY_FIT block is not used.
// A daily F10.7 above 3 x its centred 81-day mean (a solar radio burst during the noon measurement; the shipped
// file's 2011-03-07, 938.6 sfu) is replaced by that mean.
// The source of a result is the least certain one among the days its values come from.
#include <cstdint>
#include <vector>

#include "astro/spaceweather/cssi_space_weather_table.hpp"
#include "astro/spaceweather/space_weather.hpp"

namespace dragfleet::astro {

class CssiSpaceWeather : public SpaceWeather {
 public:
  /// Builds the day-by-day lookup. Throws InvalidArgument if the table has no OBSERVED record or its daily
  /// predictions do not start right after (or inside) the observed span.
  explicit CssiSpaceWeather(const CssiSpaceWeatherTable& table);

  SpaceWeatherIndices at(const Epoch& epoch) const override;

  /// First UTC day with a record, and the last day covered before values are held (y, m, d).
  CalendarTime first_day() const;
  CalendarTime last_covered_day() const;
  /// Earliest UTC time at which at() can answer: 09:00 UTC of the third day, the first instant whose 57 h of
  /// 3-hourly ap history (the eight intervals 36..57 h before) lie inside the records. (A calendar time, not an
  /// Epoch: the shipped file starts in 1957, before the span of Epoch.)
  CalendarTime first_valid_utc() const;

 private:
  struct Day {
    double f107_obs_sfu = 0.0;
    double f107_obs_ctr81_sfu = 0.0;
    double ap_daily = 0.0;
    std::array<double, 8> ap_3h{};
    SpaceWeatherSource source = SpaceWeatherSource::kObserved;
  };
  /// Day by index from first_day_ (index beyond the end: the last day, flagged as held).
  const Day& day(std::int64_t index, SpaceWeatherSource& worst) const;

  std::int64_t first_day_ = 0;  //!< days since 2000-01-01 (astro/time/leap_seconds.hpp days_from_civil)
  std::vector<Day> days_;
  std::uint64_t generation_ = 0;  //!< distinct per constructed table: at()'s per-thread interval cache keys on it
};

}  // namespace dragfleet::astro
