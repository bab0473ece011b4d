#pragma once
// One epoch type for all of dragfleet: an instant on the TAI scale, with conversions to UTC (leap-second table,
// astro/time/leap_seconds.hpp), TT, GPS and UT1 ~ UTC. Stored as whole TAI seconds since 2000-01-01T00:00:00 TAI
// plus a fraction, so that differences of epochs decades apart keep sub-nanosecond resolution.
//
// Supported span: 1972-01-01 UTC (start of the leap-second era) to 2199-12-31; outside it the constructors throw
// InvalidArgument naming the offending date.
#include <cstdint>
#include <string>
#include <string_view>

namespace dragfleet::astro {

enum class TimeScale { kUtc, kTai, kTt, kGps };

/// Broken-down calendar date and time of day in some scale (UTC unless said otherwise).
struct CalendarTime {
  int year = 2000;
  int month = 1;
  int day = 1;
  int hour = 0;
  int minute = 0;
  double second = 0.0;  //!< [s] in [0, 61) (60.x only inside a positive leap second, UTC)
};

class Epoch {
 public:
  /// 2000-01-01T00:00:00 TAI.
  Epoch() = default;

  /// From a calendar date/time in the given scale. Throws InvalidArgument for impossible dates (month 13,
  /// Feb 30, second 61, a :60 second that is not a leap second) and dates outside the supported span.
  static Epoch from_calendar(const CalendarTime& t, TimeScale scale = TimeScale::kUtc);
  static Epoch from_utc(int year, int month, int day, int hour = 0, int minute = 0, double second = 0.0);

  /// ISO-8601 "YYYY-MM-DDTHH:MM:SS[.fff...][Z]" (also "YYYY-MM-DD HH:MM:SS", and "YYYY-DDDTHH:MM:SS" day-of-year
  /// form used by CCSDS). Interpreted in `scale`; a trailing 'Z' is accepted only for UTC.
  /// Throws ParseError quoting the text on any malformed input.
  static Epoch parse_iso8601(std::string_view text, TimeScale scale = TimeScale::kUtc);

  /// From a modified Julian date in UTC (fractional days; days containing a leap second are treated as 86400 s
  /// long by this convenience constructor).
  static Epoch from_mjd_utc(double mjd_utc);
  static Epoch from_tai_seconds_since_j2000(double seconds);
  /// From the stored representation (tai_whole_seconds(), tai_fraction_seconds()): exact, for serialising an epoch
  /// without loss. Throws InvalidArgument for a fraction outside [0, 1) or not finite.
  static Epoch from_tai_parts(std::int64_t whole_seconds, double fraction_seconds);
  /// From integer TAI nanoseconds since J2000 TAI (how the daemon stores and serves epochs: storage/epoch_codec).
  static Epoch from_tai_nanoseconds(std::int64_t tai_ns);
  /// Integer TAI nanoseconds since J2000 TAI, the grid the daemon stores and serves epochs on: to the nearest
  /// nanosecond, or down / up (a cut that must not grow a window past its bound).
  enum class NsRounding { kNearest, kDown, kUp };
  std::int64_t to_tai_nanoseconds(NsRounding rounding = NsRounding::kNearest) const;
  std::int64_t tai_whole_seconds() const { return tai_whole_s_; }  //!< [s] whole TAI seconds since J2000 TAI
  double tai_fraction_seconds() const { return tai_frac_s_; }      //!< [s] in [0, 1)

  /// "YYYY-MM-DDTHH:MM:SS.sssZ" in UTC with `decimals` digits of the second (0..9).
  std::string to_iso8601_utc(int decimals = 3) const;

  CalendarTime to_calendar(TimeScale scale = TimeScale::kUtc) const;

  /// TAI seconds since 2000-01-01T00:00:00 TAI (double: ~1e-7 s resolution over decades; use operator- for
  /// precise differences).
  double tai_seconds_since_j2000() const;

  /// TAI - UTC at this instant [s] (10 s before 1972-07-01 ... 37 s since 2017-01-01).
  double tai_minus_utc() const;

  double mjd_utc() const;  //!< modified Julian date, UTC
  double jd_utc() const;   //!< Julian date, UTC
  double mjd_tai() const;
  double jd_tt() const;    //!< Julian date, TT = TAI + 32.184 s
  double jd_ut1() const;   //!< UT1 taken equal to UTC (|UT1 - UTC| < 0.9 s, far below what drag allows)

  /// Julian centuries of TT since J2000.0 (2000-01-01T12:00:00 TT).
  double julian_centuries_tt() const;

  int day_of_year_utc() const;        //!< 1..366
  double seconds_of_day_utc() const;  //!< [s] 0..86401
  /// Both at once (one calendar split instead of two: every density evaluation needs them), the same values.
  void utc_day_of_year_and_seconds(int& day_of_year, double& seconds_of_day) const;

  /// Seconds from `other` to this epoch (TAI, exact to the stored resolution).
  double operator-(const Epoch& other) const;
  Epoch operator+(double seconds) const;
  Epoch operator-(double seconds) const { return *this + (-seconds); }
  Epoch& operator+=(double seconds) { return *this = *this + seconds; }

  auto operator<=>(const Epoch& other) const = default;
  bool operator==(const Epoch& other) const = default;

 private:
  /// to_calendar without the civil date: hour, minute, second filled, `day` = days since 2000-01-01 of the scale.
  CalendarTime to_calendar_fields(TimeScale scale, std::int64_t& day) const;
  /// UTC seconds of day as to_calendar's fields sum them, and the UTC day number.
  double utc_day_and_seconds(std::int64_t& day) const;
  Epoch(std::int64_t whole, double frac) : tai_whole_s_(whole), tai_frac_s_(frac) {}
  static Epoch normalised(std::int64_t whole, double frac);

  std::int64_t tai_whole_s_ = 0;  //!< [s] whole TAI seconds since 2000-01-01T00:00:00 TAI
  double tai_frac_s_ = 0.0;       //!< [s] in [0, 1)
};

}  // namespace dragfleet::astro
