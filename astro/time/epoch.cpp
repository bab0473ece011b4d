#include "astro/time/epoch.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <vector>

#include "astro/core/errors.hpp"
#include "astro/time/leap_seconds.hpp"

namespace dragfleet::astro {

namespace {

constexpr std::int64_t kSecondsPerDay = 86400;
constexpr double kTtMinusTai = 32.184;  // [s] (IAU 1991 definition of TT)
constexpr double kTaiMinusGps = 19.0;   // [s] GPS time = TAI - 19 s
constexpr double kMjdOf2000 = 51544.0;  // MJD of 2000-01-01T00:00:00
constexpr int kFirstYear = 1972;
constexpr int kLastYear = 2199;

bool is_leap_year(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int days_in_month(int y, int m) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return (m == 2 && is_leap_year(y)) ? 29 : kDays[m - 1];
}

std::string describe(const CalendarTime& t) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%09.6f", t.year, t.month, t.day, t.hour, t.minute,
                t.second);
  return buf;
}

/// The leap-second table with each entry's first UTC day and TAI start, computed once (hot path: every
/// atmosphere call asks for the day of year and seconds of day).
struct LeapStep {
  std::int64_t utc_day;    // days since 2000-01-01 of the step
  std::int64_t tai_start;  // TAI seconds since 2000 at which it takes effect
  int tai_minus_utc;
};

const std::vector<LeapStep>& leap_steps() {
  static const std::vector<LeapStep> steps = [] {
    std::vector<LeapStep> v;
    for (const auto& e : leap_second_table()) {
      const std::int64_t day = days_from_civil(e.year, e.month, 1);
      v.push_back({day, day * kSecondsPerDay + e.tai_minus_utc_s, e.tai_minus_utc_s});
    }
    return v;
  }();
  return steps;
}

/// TAI - UTC in force on a UTC calendar day (days since 2000-01-01).
/// Number of leap steps that have started at the TAI second tai_whole_s (tai_start <= tai_whole_s): the table is
/// sorted, so a binary search (every density evaluation converts its epoch to UTC).
std::size_t steps_started_by(std::int64_t tai_whole_s) {
  // This thread's last answer holds for the TAI seconds between the two steps around it (several calls per
  // right-hand side of a propagation, all in the same interval).
  thread_local std::int64_t memo_from = 1, memo_to = 0;  // empty until the first search
  thread_local std::size_t memo_k = 0;
  if (memo_from <= tai_whole_s && tai_whole_s < memo_to) return memo_k;
  const auto& steps = leap_steps();
  const auto it = std::upper_bound(steps.begin(), steps.end(), tai_whole_s,
                                   [](std::int64_t t, const LeapStep& e) { return t < e.tai_start; });
  const auto k = static_cast<std::size_t>(it - steps.begin());
  memo_from = k == 0 ? std::numeric_limits<std::int64_t>::min() : steps[k - 1].tai_start;
  memo_to = k == steps.size() ? std::numeric_limits<std::int64_t>::max() : steps[k].tai_start;
  memo_k = k;
  return k;
}

int tai_minus_utc_on_utc_day(std::int64_t utc_day) {
  int value = 10;
  for (const auto& e : leap_steps()) {
    if (e.utc_day <= utc_day) value = e.tai_minus_utc;
  }
  return value;
}

/// True when the UTC day ends with a positive leap second (the next day starts a new table entry).
bool utc_day_has_leap_second(std::int64_t utc_day) {
  return tai_minus_utc_on_utc_day(utc_day + 1) != tai_minus_utc_on_utc_day(utc_day);
}

}  // namespace

Epoch Epoch::normalised(std::int64_t whole, double frac) {
  const double fl = std::floor(frac);
  whole += static_cast<std::int64_t>(fl);
  frac -= fl;
  if (frac >= 1.0) {  // floor of a value just below an integer can round up
    whole += 1;
    frac = 0.0;
  }
  return Epoch(whole, frac);
}

Epoch Epoch::from_calendar(const CalendarTime& t, TimeScale scale) {
  if (t.year < kFirstYear || t.year > kLastYear) {
    throw InvalidArgument("epoch " + describe(t) + " outside the supported span 1972-01-01 .. 2199-12-31");
  }
  if (t.month < 1 || t.month > 12 || t.day < 1 || t.day > days_in_month(t.year, t.month) || t.hour < 0 ||
      t.hour > 23 || t.minute < 0 || t.minute > 59 || !(t.second >= 0.0) || !(t.second < 61.0)) {
    throw InvalidArgument("invalid calendar date/time " + describe(t));
  }
  const std::int64_t day = days_from_civil(t.year, t.month, t.day);
  if (t.second >= 60.0) {
    const bool leap_ok = scale == TimeScale::kUtc && t.hour == 23 && t.minute == 59 && utc_day_has_leap_second(day);
    if (!leap_ok) throw InvalidArgument("second 60 at " + describe(t) + " is not a leap second");
  }
  const double whole_sec = std::floor(t.second);
  const std::int64_t naive = day * kSecondsPerDay + t.hour * 3600 + t.minute * 60 + static_cast<std::int64_t>(whole_sec);
  const double frac = t.second - whole_sec;
  switch (scale) {
    case TimeScale::kUtc:
      return normalised(naive + tai_minus_utc_on_utc_day(day), frac);
    case TimeScale::kTai:
      return normalised(naive, frac);
    case TimeScale::kTt:
      return normalised(naive, frac - kTtMinusTai);
    case TimeScale::kGps:
      return normalised(naive, frac + kTaiMinusGps);
  }
  throw InvalidArgument("unknown time scale");
}

Epoch Epoch::from_utc(int year, int month, int day, int hour, int minute, double second) {
  return from_calendar(CalendarTime{year, month, day, hour, minute, second}, TimeScale::kUtc);
}

Epoch Epoch::from_tai_seconds_since_j2000(double seconds) {
  if (!std::isfinite(seconds)) throw InvalidArgument("non-finite TAI seconds");
  const double whole = std::floor(seconds);
  return normalised(static_cast<std::int64_t>(whole), seconds - whole);
}

Epoch Epoch::from_tai_parts(std::int64_t whole_seconds, double fraction_seconds) {
  if (!(fraction_seconds >= 0.0 && fraction_seconds < 1.0)) {
    throw InvalidArgument("TAI fraction of a second " + std::to_string(fraction_seconds) + " outside [0, 1)");
  }
  return Epoch(whole_seconds, fraction_seconds);
}

Epoch Epoch::from_tai_nanoseconds(std::int64_t tai_ns) {
  constexpr std::int64_t kNsPerSecond = 1'000'000'000;
  std::int64_t whole = tai_ns / kNsPerSecond;
  std::int64_t rem = tai_ns % kNsPerSecond;
  if (rem < 0) {
    rem += kNsPerSecond;
    --whole;
  }
  return Epoch(whole, 0.0) + static_cast<double>(rem) * 1e-9;
}

std::int64_t Epoch::to_tai_nanoseconds(NsRounding rounding) const {
  // From the stored parts, not one large double (which keeps only ~0.1 us at 1e9 s).
  const double x = tai_frac_s_ * 1e9;
  const double r = rounding == NsRounding::kDown ? std::floor(x) : rounding == NsRounding::kUp ? std::ceil(x) : std::round(x);
  return tai_whole_s_ * 1'000'000'000 + static_cast<std::int64_t>(r);
}

Epoch Epoch::from_mjd_utc(double mjd_utc) {
  if (!std::isfinite(mjd_utc)) throw InvalidArgument("non-finite MJD");
  const double day_f = std::floor(mjd_utc);
  const auto day = static_cast<std::int64_t>(day_f) - static_cast<std::int64_t>(kMjdOf2000);
  int y = 0, m = 0, d = 0;
  civil_from_days(day, y, m, d);
  const double sod = (mjd_utc - day_f) * 86400.0;
  CalendarTime t{y, m, d, 0, 0, 0.0};
  if (y < kFirstYear || y > kLastYear) {
    throw InvalidArgument("MJD " + std::to_string(mjd_utc) + " outside the supported span 1972-01-01 .. 2199-12-31");
  }
  return from_calendar(t, TimeScale::kUtc) + sod;
}

namespace {

struct Cursor {
  std::string_view text;
  std::size_t pos = 0;
  bool at_end() const { return pos >= text.size(); }
  bool peek(char c) const { return pos < text.size() && text[pos] == c; }
  [[noreturn]] void fail(const char* what) const {
    throw ParseError("invalid ISO-8601 epoch '" + std::string(text) + "': " + what);
  }
  int digits(int n, const char* what) {
    if (pos + static_cast<std::size_t>(n) > text.size()) fail(what);
    int v = 0;
    for (int k = 0; k < n; ++k) {
      const char c = text[pos + static_cast<std::size_t>(k)];
      if (c < '0' || c > '9') fail(what);
      v = v * 10 + (c - '0');
    }
    pos += static_cast<std::size_t>(n);
    return v;
  }
  void expect(char c, const char* what) {
    if (!peek(c)) fail(what);
    ++pos;
  }
};

}  // namespace

Epoch Epoch::parse_iso8601(std::string_view text, TimeScale scale) {
  // Trim surrounding blanks only; anything else must match the grammar exactly.
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
  Cursor c{text};
  CalendarTime t;
  t.year = c.digits(4, "expected a 4-digit year");
  c.expect('-', "expected '-' after the year");
  // Either MM-DD or DDD (day of year, CCSDS 301.0 ASCII time code B).
  std::size_t probe = c.pos;
  while (probe < text.size() && text[probe] >= '0' && text[probe] <= '9') ++probe;
  if (probe - c.pos == 3) {
    const int doy = c.digits(3, "expected a 3-digit day of year");
    const int ndays = is_leap_year(t.year) ? 366 : 365;
    if (doy < 1 || doy > ndays) c.fail("day of year out of range");
    int y = 0;
    civil_from_days(days_from_civil(t.year, 1, 1) + doy - 1, y, t.month, t.day);
  } else {
    t.month = c.digits(2, "expected a 2-digit month");
    c.expect('-', "expected '-' after the month");
    t.day = c.digits(2, "expected a 2-digit day");
  }
  if (!c.at_end() && !c.peek('Z')) {
    if (!c.peek('T') && !c.peek(' ')) c.fail("expected 'T' between date and time");
    ++c.pos;
    t.hour = c.digits(2, "expected a 2-digit hour");
    c.expect(':', "expected ':' after the hour");
    t.minute = c.digits(2, "expected 2-digit minutes");
    c.expect(':', "expected ':' after the minutes");
    const int whole = c.digits(2, "expected 2-digit seconds");
    double frac = 0.0;
    if (c.peek('.')) {
      ++c.pos;
      const std::size_t start = c.pos;
      while (!c.at_end() && text[c.pos] >= '0' && text[c.pos] <= '9') ++c.pos;
      if (c.pos == start) c.fail("expected digits after the decimal point");
      const std::string digits = "0." + std::string(text.substr(start, c.pos - start));
      frac = std::strtod(digits.c_str(), nullptr);
    }
    t.second = whole + frac;
  }
  if (c.peek('Z')) {
    if (scale != TimeScale::kUtc) c.fail("a trailing 'Z' marks UTC but another time scale was requested");
    ++c.pos;
  }
  if (!c.at_end()) c.fail("unexpected trailing characters");
  try {
    return from_calendar(t, scale);
  } catch (const InvalidArgument& e) {
    throw ParseError("invalid ISO-8601 epoch '" + std::string(text) + "': " + e.what());
  }
}

CalendarTime Epoch::to_calendar(TimeScale scale) const {
  std::int64_t day = 0;
  CalendarTime t = to_calendar_fields(scale, day);
  civil_from_days(day, t.year, t.month, t.day);
  return t;
}

CalendarTime Epoch::to_calendar_fields(TimeScale scale, std::int64_t& day) const {
  std::int64_t naive = tai_whole_s_;
  double frac = tai_frac_s_;
  bool in_leap_second = false;
  switch (scale) {
    case TimeScale::kTai:
      break;
    case TimeScale::kTt: {
      const Epoch shifted = normalised(tai_whole_s_, tai_frac_s_ + kTtMinusTai);
      naive = shifted.tai_whole_s_;
      frac = shifted.tai_frac_s_;
      break;
    }
    case TimeScale::kGps: {
      const Epoch shifted = normalised(tai_whole_s_, tai_frac_s_ - kTaiMinusGps);
      naive = shifted.tai_whole_s_;
      frac = shifted.tai_frac_s_;
      break;
    }
    case TimeScale::kUtc: {
      const auto& steps = leap_steps();
      const std::size_t k = steps_started_by(tai_whole_s_);
      const int offset = k == 0 ? 10 : steps[k - 1].tai_minus_utc;
      // The TAI second just before a step is the leap second 23:59:60 of the previous UTC day.
      if (k < steps.size() && tai_whole_s_ == steps[k].tai_start - 1 && steps[k].tai_minus_utc == offset + 1) {
        in_leap_second = true;
      }
      naive = tai_whole_s_ - offset;
      if (in_leap_second) naive -= 1;  // show 23:59:59 + 1 s = 23:59:60
      break;
    }
  }
  day = naive >= 0 ? naive / kSecondsPerDay : -((-naive + kSecondsPerDay - 1) / kSecondsPerDay);
  std::int64_t sod = naive - day * kSecondsPerDay;
  CalendarTime t;
  t.hour = static_cast<int>(sod / 3600);
  t.minute = static_cast<int>((sod % 3600) / 60);
  t.second = static_cast<double>(sod % 60) + frac + (in_leap_second ? 1.0 : 0.0);
  return t;
}

std::string Epoch::to_iso8601_utc(int decimals) const {
  if (decimals < 0 || decimals > 9) throw InvalidArgument("decimals must be 0..9, got " + std::to_string(decimals));
  // Round to the requested resolution first so that 59.9996 s prints as the next minute, not "60.000".
  const double scale = std::pow(10.0, decimals);
  double frac_rounded = std::round(tai_frac_s_ * scale) / scale;
  Epoch rounded = normalised(tai_whole_s_, frac_rounded);
  CalendarTime t = rounded.to_calendar(TimeScale::kUtc);
  const int whole = static_cast<int>(std::floor(t.second + 1e-12));
  const auto frac_digits = static_cast<long long>(std::llround((t.second - whole) * scale));
  char buf[64];
  if (decimals == 0) {
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02dZ", t.year, t.month, t.day, t.hour, t.minute, whole);
  } else {
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%0*lldZ", t.year, t.month, t.day, t.hour, t.minute,
                  whole, decimals, frac_digits);
  }
  return buf;
}

double Epoch::tai_seconds_since_j2000() const { return static_cast<double>(tai_whole_s_) + tai_frac_s_; }

double Epoch::tai_minus_utc() const {
  const auto& steps = leap_steps();
  const auto k = steps_started_by(tai_whole_s_);
  return k == 0 ? 10 : steps[k - 1].tai_minus_utc;
}

double Epoch::mjd_utc() const {
  // The UTC day number straight from the seconds (to_calendar's own split), without the round trip through the
  // civil date (days_from_civil(civil_from_days(d)) = d); the seconds of day summed as to_calendar's fields would
  // be, so the value is the same to the bit. Called for every density and frame rotation of a propagation.
  std::int64_t day = 0;
  const double sod = utc_day_and_seconds(day);
  return kMjdOf2000 + static_cast<double>(day) + sod / 86400.0;
}

double Epoch::jd_utc() const { return mjd_utc() + 2400000.5; }
double Epoch::mjd_tai() const { return kMjdOf2000 + tai_seconds_since_j2000() / 86400.0; }
double Epoch::jd_tt() const { return 2451544.5 + (tai_seconds_since_j2000() + kTtMinusTai) / 86400.0; }
double Epoch::jd_ut1() const { return jd_utc(); }
double Epoch::julian_centuries_tt() const { return (jd_tt() - 2451545.0) / 36525.0; }

int Epoch::day_of_year_utc() const {
  int day_of_year = 0;
  double seconds_of_day = 0.0;
  utc_day_of_year_and_seconds(day_of_year, seconds_of_day);
  return day_of_year;
}

void Epoch::utc_day_of_year_and_seconds(int& day_of_year, double& seconds_of_day) const {
  std::int64_t day = 0;
  seconds_of_day = utc_day_and_seconds(day);
  // The UTC day number is to_calendar's own (days_from_civil of its date gives it back): only the year is needed.
  // The day of year of this thread's last UTC day is kept (the civil-date arithmetic once a day).
  thread_local std::int64_t memo_day = std::numeric_limits<std::int64_t>::min();
  thread_local int memo_day_of_year = 0;
  if (day != memo_day) {
    int year = 0, month = 0, day_of_month = 0;
    civil_from_days(day, year, month, day_of_month);
    memo_day_of_year = static_cast<int>(day - days_from_civil(year, 1, 1)) + 1;
    memo_day = day;
  }
  day_of_year = memo_day_of_year;
}

double Epoch::seconds_of_day_utc() const {
  std::int64_t day = 0;
  return utc_day_and_seconds(day);
}

double Epoch::utc_day_and_seconds(std::int64_t& day) const {
  const CalendarTime t = to_calendar_fields(TimeScale::kUtc, day);
  return t.hour * 3600.0 + t.minute * 60.0 + t.second;
}

double Epoch::operator-(const Epoch& other) const {
  return static_cast<double>(tai_whole_s_ - other.tai_whole_s_) + (tai_frac_s_ - other.tai_frac_s_);
}

Epoch Epoch::operator+(double seconds) const {
  if (!std::isfinite(seconds)) throw InvalidArgument("adding a non-finite number of seconds to an epoch");
  const double whole = std::floor(seconds);
  return normalised(tai_whole_s_ + static_cast<std::int64_t>(whole), tai_frac_s_ + (seconds - whole));
}

}  // namespace dragfleet::astro
