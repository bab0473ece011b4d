#pragma once
// The celestial intermediate pole (CIP) coordinates X, Y and the CIO locator s of the IAU 2006/2000A
// precession-nutation (IERS Conventions 2010 Sec. 5.5.4, Eq. 5.16; Tables 5.2a, 5.2b, 5.2d), evaluated from
// the full series (1600 + 1275 + 66 terms, cut-off 0.1 microarcsecond), and a cached interpolator for the hot path.
#include <string_view>
#include <vector>

#include "astro/frames/fundamental_arguments.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::astro {

/// X, Y of the CIP in the GCRS and the CIO locator s [rad] (celestial pole offsets dX, dY not included).
struct CipCoordinates {
  double x_rad = 0.0;
  double y_rad = 0.0;
  double s_rad = 0.0;
};

/// Direct evaluation of the series at t Julian centuries of TT since J2000.0 (~0.2 ms).
CipCoordinates cip_coordinates_series(double t_tt_centuries);

/// The same values interpolated (4-point Lagrange) between nodes every 6 h of TT evaluated with the series and
/// cached for the process (thread-safe). Measured against the series over 86 days: 0.54 microarcsecond at worst
/// (0.02 mm at LEO radius; tests/astro/frames/test_cip_series.cpp). This is what the frame transformations use.
CipCoordinates cip_coordinates(const Epoch& epoch);

/// One of the three tables, parsed: the polynomial part and the rows of the non-polynomial part per power of t.
/// Exposed for the tests (term counts are checked against the tables' headers).
struct CipSeriesTerm {
  double sin_coefficient_uas;  //!< [microarcsecond]
  double cos_coefficient_uas;  //!< [microarcsecond]
  int multipliers[14];         //!< of the fundamental arguments, table column order
};
struct CipSeries {
  double polynomial_uas[6] = {};       //!< [microarcsecond] coefficients of t^0 .. t^5
  std::vector<CipSeriesTerm> terms[5];  //!< rows multiplying t^0 .. t^4
  double evaluate_uas(double t, const FundamentalArguments& f) const;
};
/// Parses a table in the layout of data/iers/conventions2010_tab5.2*.txt. Throws ParseError naming the line.
CipSeries parse_cip_series(std::string_view text, std::string_view name);

}  // namespace dragfleet::astro
