#include "astro/spaceweather/cssi_space_weather.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <string>

#include "astro/core/errors.hpp"
#include "astro/time/leap_seconds.hpp"

namespace dragfleet::astro {
namespace {

constexpr int kIntervalsPerDay = 8;
constexpr double kSecondsPerInterval = 10800.0;  // [s] 3 h
// ap history of NRLMSISE-00: the oldest interval used is 19 intervals (57 h) before the current one.
constexpr int kOldestIntervalBack = 19;

int certainty_rank(SpaceWeatherSource s) {
  switch (s) {
    case SpaceWeatherSource::kConstant:
      return 0;
    case SpaceWeatherSource::kObserved:
      return 1;
    case SpaceWeatherSource::kDailyPredicted:
      return 2;
    case SpaceWeatherSource::kMonthlyPredicted:
      return 3;
    case SpaceWeatherSource::kHeldLastValue:
      return 4;
  }
  return 4;
}

void keep_worst(SpaceWeatherSource& worst, SpaceWeatherSource s) {
  if (certainty_rank(s) > certainty_rank(worst)) worst = s;
}

std::int64_t day_number(const CssiSpaceWeatherRecord& r) { return days_from_civil(r.year, r.month, r.day); }

std::string date_text(std::int64_t day) {
  int y = 0, m = 0, d = 0;
  civil_from_days(day, y, m, d);
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", y, m, d);
  return buf;
}

/// True for a prediction whose geomagnetic fields are all zero: the producer's placeholder for "no prediction".
bool geomagnetic_placeholder(const CssiSpaceWeatherRecord& r) {
  if (r.block == CssiBlock::kObserved) return false;
  auto zero = [](const std::optional<double>& v) { return v && *v == 0.0; };
  for (const auto& kp : r.kp)
    if (!zero(kp)) return false;
  for (const auto& ap : r.ap_3h)
    if (!zero(ap)) return false;
  return zero(r.kp_sum) && zero(r.ap_daily) && zero(r.cp);
}

SpaceWeatherSource source_of(CssiBlock b) {
  switch (b) {
    case CssiBlock::kObserved:
      return SpaceWeatherSource::kObserved;
    case CssiBlock::kDailyPredicted:
      return SpaceWeatherSource::kDailyPredicted;
    case CssiBlock::kMonthlyPredicted:
    case CssiBlock::kMonthlyFit:
      return SpaceWeatherSource::kMonthlyPredicted;
  }
  return SpaceWeatherSource::kMonthlyPredicted;
}

}  // namespace

namespace {
// The indices are constant over a 3-hour UTC interval, and a propagator asks for them thousands of times inside one
// (flock3p: the calendar conversion and the record lookup were 9 % of a closed-loop run). One interval per thread,
// keyed by the object and its data generation, bounded by the interval's start and end epochs.
struct IntervalCache {
  const void* owner = nullptr;
  std::uint64_t generation = 0;
  Epoch start, end;
  SpaceWeatherIndices value;
};
std::atomic<std::uint64_t> next_generation{1};
}  // namespace

CssiSpaceWeather::CssiSpaceWeather(const CssiSpaceWeatherTable& table) {
  if (table.observed.empty()) {
    throw InvalidArgument("CssiSpaceWeather: table '" + table.source_name + "' has no OBSERVED record");
  }
  generation_ = next_generation.fetch_add(1);
  first_day_ = day_number(table.observed.front());

  // Effective values of one record; `previous` supplies a daily Ap the record lacks (see the header).
  auto make_day = [](const CssiSpaceWeatherRecord& r, const Day* previous) {
    Day d;
    d.f107_obs_sfu = r.f107_obs_sfu;
    d.f107_obs_ctr81_sfu = r.f107_obs_ctr81_sfu;
    d.source = source_of(r.block);
    const bool placeholder = geomagnetic_placeholder(r);
    std::optional<double> ap_daily = placeholder ? std::nullopt : r.ap_daily;
    bool all_3h = !placeholder;
    double sum_3h = 0.0;
    for (const auto& ap : r.ap_3h) {
      all_3h = all_3h && ap.has_value();
      if (ap) sum_3h += *ap;
    }
    if (!ap_daily && all_3h) ap_daily = sum_3h / kIntervalsPerDay;
    if (!ap_daily) {
      if (previous == nullptr) {
        throw InvalidArgument("CssiSpaceWeather: record of line " + std::to_string(r.line_number) +
                              " has no daily Ap and no earlier record to take it from");
      }
      ap_daily = previous->ap_daily;
    }
    d.ap_daily = *ap_daily;
    for (std::size_t k = 0; k < 8; ++k) {
      d.ap_3h[k] = (!placeholder && r.ap_3h[k]) ? *r.ap_3h[k] : d.ap_daily;
    }
    return d;
  };

  // Observed and daily-predicted records: one per day (the parser guarantees consecutive days per block).
  for (const auto* block : {&table.observed, &table.daily_predicted}) {
    for (const auto& r : *block) {
      const std::int64_t index = day_number(r) - first_day_;
      if (index < static_cast<std::int64_t>(days_.size())) continue;  // observed wins over an overlapping prediction
      if (index != static_cast<std::int64_t>(days_.size())) {
        throw InvalidArgument("CssiSpaceWeather: " + table.source_name + " line " + std::to_string(r.line_number) +
                              ": daily predictions do not continue the observed days (gap before " +
                              date_text(day_number(r)) + ")");
      }
      days_.push_back(make_day(r, days_.empty() ? nullptr : &days_.back()));
    }
  }

  // Flare bursts: a daily F10.7 above 3 x its centred 81-day mean is a noon measurement taken during a solar radio
  // burst, not the slowly varying EUV proxy NRLMSISE-00 is fitted to (the shipped file's 2011-03-07, the X1.5 flare:
  // 938.6 sfu against a mean of 115.0, flux qualifier 0; it drives the model's exospheric temperature to -1500 K and
  // stopped every run through that day). Such a day takes its 81-day mean, the thermosphere's response to the quiet
  // flux. Even the strongest active-region growth keeps a genuine day below about twice its mean (the file's
  // largest otherwise: 2.2 x).
  constexpr double kBurstOverMean = 3.0;
  for (Day& d : days_) {
    if (d.f107_obs_ctr81_sfu > 0.0 && d.f107_obs_sfu > kBurstOverMean * d.f107_obs_ctr81_sfu) d.f107_obs_sfu = d.f107_obs_ctr81_sfu;
  }

  // Monthly predictions: every day of the record's month that has no daily record; days between the last daily
  // record and the first predicted month hold the latest record before them.
  for (const auto& r : table.monthly_predicted) {
    const std::int64_t month_first = day_number(r);
    int ny = r.year, nm = r.month + 1;
    if (nm == 13) {
      nm = 1;
      ++ny;
    }
    const std::int64_t month_end = days_from_civil(ny, nm, 1);                        // exclusive
    if (month_end - first_day_ <= static_cast<std::int64_t>(days_.size())) continue;  // month already covered
    const Day monthly = make_day(r, &days_.back());
    while (first_day_ + static_cast<std::int64_t>(days_.size()) < month_first) {
      days_.push_back(days_.back());  // gap day: the latest record before it
    }
    while (first_day_ + static_cast<std::int64_t>(days_.size()) < month_end) days_.push_back(monthly);
  }
}

const CssiSpaceWeather::Day& CssiSpaceWeather::day(std::int64_t index, SpaceWeatherSource& worst) const {
  if (index >= static_cast<std::int64_t>(days_.size())) {
    keep_worst(worst, SpaceWeatherSource::kHeldLastValue);
    return days_.back();
  }
  const Day& d = days_[static_cast<std::size_t>(index)];
  keep_worst(worst, d.source);
  return d;
}


SpaceWeatherIndices CssiSpaceWeather::at(const Epoch& epoch) const {
  thread_local IntervalCache cache;
  if (cache.owner == this && cache.generation == generation_ && !(epoch < cache.start) && epoch < cache.end) {
    return cache.value;
  }
  const CalendarTime utc = epoch.to_calendar(TimeScale::kUtc);
  const std::int64_t index = days_from_civil(utc.year, utc.month, utc.day) - first_day_;
  const double seconds_of_day = utc.hour * 3600.0 + utc.minute * 60.0 + utc.second;
  // A positive leap second (23:59:60) belongs to the last interval of the day.
  const int interval =
      std::min(kIntervalsPerDay - 1, static_cast<int>(std::floor(seconds_of_day / kSecondsPerInterval)));
  const std::int64_t current = index * kIntervalsPerDay + interval;  // 3-h interval count from the first record
  if (index < 1 || current - kOldestIntervalBack < 0) {
    throw DataUnavailable("CssiSpaceWeather: epoch " + epoch.to_iso8601_utc(0) +
                          " needs the previous day's F10.7 and 57 h of 3-hourly ap, but the records start on " +
                          date_text(first_day_) + " (first usable time " + date_text(first_day_ + 2) + "T09:00:00Z)");
  }

  SpaceWeatherIndices out;
  SpaceWeatherSource worst = SpaceWeatherSource::kObserved;
  out.f107_prev_day_sfu = day(index - 1, worst).f107_obs_sfu;
  const Day& today = day(index, worst);
  out.f107a_81d_sfu = today.f107_obs_ctr81_sfu;
  out.ap_daily = today.ap_daily;

  auto ap_at = [&](std::int64_t interval_count) {
    const std::int64_t d = interval_count / kIntervalsPerDay;  // interval_count >= 0 here
    return day(d, worst).ap_3h[static_cast<std::size_t>(interval_count % kIntervalsPerDay)];
  };
  out.ap_history[0] = today.ap_daily;
  for (int back = 0; back <= 3; ++back) out.ap_history[static_cast<std::size_t>(1 + back)] = ap_at(current - back);
  double sum_12_33 = 0.0, sum_36_57 = 0.0;
  for (int back = 4; back <= 11; ++back) sum_12_33 += ap_at(current - back);
  for (int back = 12; back <= kOldestIntervalBack; ++back) sum_36_57 += ap_at(current - back);
  out.ap_history[5] = sum_12_33 / 8.0;
  out.ap_history[6] = sum_36_57 / 8.0;
  out.source = worst;
  CalendarTime t0;
  civil_from_days(first_day_ + index, t0.year, t0.month, t0.day);
  t0.hour = 3 * interval;
  const Epoch start = Epoch::from_calendar(t0, TimeScale::kUtc);
  CalendarTime t1;
  if (interval + 1 < kIntervalsPerDay) {
    t1 = t0;
    t1.hour = 3 * (interval + 1);
  } else {
    civil_from_days(first_day_ + index + 1, t1.year, t1.month, t1.day);  // 00:00 of the next day (leap second inside)
  }
  cache = {this, generation_, start, Epoch::from_calendar(t1, TimeScale::kUtc), out};
  return out;
}

CalendarTime CssiSpaceWeather::first_day() const {
  CalendarTime t;
  civil_from_days(first_day_, t.year, t.month, t.day);
  return t;
}

CalendarTime CssiSpaceWeather::last_covered_day() const {
  CalendarTime t;
  civil_from_days(first_day_ + static_cast<std::int64_t>(days_.size()) - 1, t.year, t.month, t.day);
  return t;
}

CalendarTime CssiSpaceWeather::first_valid_utc() const {
  // Interval 3 (09-12 UT) of day index 2: 2*8 + 3 - 19 = 0, the first interval of the records.
  CalendarTime t;
  civil_from_days(first_day_ + 2, t.year, t.month, t.day);
  t.hour = 9;
  return t;
}

}  // namespace dragfleet::astro
