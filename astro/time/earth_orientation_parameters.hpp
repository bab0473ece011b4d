#pragma once
// Earth orientation parameters (EOP) from the IERS Rapid Service/Prediction Center's finals file
// (finals2000A: data/iers/finals.all.iau2000.txt, format of readme.finals2000A), interpolated to any epoch.
// The values are parsed from text handed in by the caller: the numerical core reads no file.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "astro/time/epoch.hpp"

namespace dragfleet::astro {

/// The EOP at one epoch. Angles in rad, times in s.
struct EarthOrientationValues {
  double x_pole_rad = 0.0;        //!< x_p, polar motion (IERS Conventions 2010 Sec. 5.4.1)
  double y_pole_rad = 0.0;        //!< y_p
  double ut1_minus_utc_s = 0.0;   //!< [s] UT1 - UTC
  double lod_s = 0.0;             //!< [s] excess length of day
  double dx_rad = 0.0;            //!< celestial pole offset dX w.r.t. IAU 2006/2000A
  double dy_rad = 0.0;            //!< dY
  double dpsi_rad = 0.0;          //!< celestial pole offset dPsi w.r.t. IAU 1980 (IAU-76/FK5 only; finals2000A has none)
  double deps_rad = 0.0;          //!< dEps
  bool predicted = false;         //!< any value interpolated from a predicted (not yet observed) row
  bool from_data = false;         //!< false: zero values of the "no EOP" fallback
};

/// What EopTable::at does outside the file's span (or for a table-less EarthOrientation).
enum class EopFallback {
  kThrow,  //!< DataUnavailable naming the epoch and the span (the default: a silent zero is a 30 m error)
  kZero,   //!< all values zero, from_data = false (precession-nutation still exact; polar motion, UT1 neglected)
};

/// One day of the finals file: values at 0h UTC of `mjd_utc`.
struct EopRow {
  double mjd_utc = 0.0;
  double x_pole_arcsec = 0.0, y_pole_arcsec = 0.0;
  double ut1_minus_utc_s = 0.0;
  double lod_ms = 0.0;
  double dx_mas = 0.0, dy_mas = 0.0;
  bool polar_motion_predicted = false, ut1_predicted = false, nutation_predicted = false;
  bool lod_missing = false, nutation_missing = false;  //!< blank columns (predictions): taken as 0
};

class EopTable {
 public:
  /// Parses a finals2000A file (IERS fixed columns; rows without x_p/y_p/UT1-UTC end the usable span).
  /// Throws ParseError naming `source_name`, the line and the field on a malformed row, and for an empty file.
  static EopTable parse_iers_finals(std::string_view text, std::string source_name);
  explicit EopTable(std::vector<EopRow> rows, std::string source_name);

  /// Values at the epoch: 4-point Lagrange interpolation of the daily rows (IERS Conventions 2010 Sec. 5.5.1
  /// recommends it over linear), UT1 - UTC interpolated as UT1 - TAI so that a leap second inside the window
  /// is not smeared. Outside [first_epoch, last_epoch] the fallback applies.
  EarthOrientationValues at(const Epoch& epoch, EopFallback fallback = EopFallback::kThrow) const;

  Epoch first_epoch() const;
  Epoch last_epoch() const;
  /// First day whose polar motion or UT1 is a prediction (nullopt if none).
  std::optional<Epoch> first_predicted_epoch() const;
  const std::string& source_name() const { return source_name_; }
  std::size_t size() const { return rows_.size(); }
  const std::vector<EopRow>& rows() const { return rows_; }

 private:
  std::vector<EopRow> rows_;
  std::vector<double> ut1_minus_tai_s_;  //!< per row, continuous across leap seconds
  std::string source_name_;
};

}  // namespace dragfleet::astro
