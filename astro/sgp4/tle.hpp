#pragma once
// The two-line element set text format (NORAD / Space-Track, as described in Hoots & Roehrich, Spacetrack Report
// #3, and CelesTrak's "NORAD Two-Line Element Set Format"), with the optional name line (three-line form, with or
// without Space-Track's "0 " prefix) and Alpha-5 catalogue numbers. A pure parser: text in, GpElementSet out.
//
// Columns (1-based), line 1: 1 line number, 3-7 catalogue number, 8 classification, 10-17 international designator,
// 19-20 epoch year (57-99 -> 19xx, else 20xx), 21-32 epoch day of year (UTC), 34-43 (dn/dt)/2 [rev/day^2],
// 45-52 (d2n/dt2)/6 [rev/day^3] and 54-61 B* [1/earth radii] with an implied leading decimal point and a power of
// ten ("-11606-4" = -0.11606e-4), 63 ephemeris type, 65-68 element set number, 69 checksum. Line 2: 1 line number,
// 3-7 catalogue number, 9-16 inclination [deg], 18-25 RAAN [deg], 27-33 eccentricity (implied leading decimal
// point), 35-42 argument of perigee [deg], 44-51 mean anomaly [deg], 53-63 mean motion [rev/day], 64-68 revolution
// number at epoch, 69 checksum. Checksum: the sum of the digits of columns 1-68, minus signs counting 1, mod 10.
//
// Anything else is refused with a TleParseError naming the field and its columns: a wrong checksum, a truncated
// line, a number that does not parse, e outside [0, 1), a mean motion <= 0, catalogue numbers of the two lines that
// differ, an epoch day outside the year.
#include <string>
#include <string_view>
#include <vector>

#include "astro/core/errors.hpp"
#include "astro/sgp4/gp_element_set.hpp"

namespace dragfleet::astro::sgp4 {

class TleParseError : public ParseError {
 public:
  TleParseError(int text_line, int tle_line, std::string field, int first_column, int last_column,
                const std::string& what);
  int text_line() const { return text_line_; }        //!< 1-based line of the text that was parsed
  int tle_line() const { return tle_line_; }          //!< 0 (name), 1 or 2
  const std::string& field() const { return field_; }  //!< e.g. "eccentricity", "checksum"
  int first_column() const { return first_column_; }  //!< 1-based
  int last_column() const { return last_column_; }

 private:
  int text_line_, tle_line_;
  std::string field_;
  int first_column_, last_column_;
};

struct TleParseOptions {
  /// Refuse a line whose checksum (column 69) does not match. Only hand-edited test sets need it off.
  bool verify_checksum = true;
};

/// One element set from a name line (may be empty) and its two lines. `first_text_line` numbers the lines in
/// error messages (the name line's number when there is one).
GpElementSet parse_tle_lines(std::string_view name_line, std::string_view line1, std::string_view line2,
                             const TleParseOptions& options = {}, int first_text_line = 1);

/// Every element set of a text in two- or three-line form (blank lines ignored; a line that is not "1 ..." or
/// "2 ..." before a line 1 is that set's name).
std::vector<GpElementSet> parse_tle_text(std::string_view text, const TleParseOptions& options = {});

/// Alpha-5 catalogue numbers: "12345" -> 12345, "A0001" -> 100001, "Z9999" -> 339999 (letters I and O unused).
/// Throws ParseError for anything else.
int parse_alpha5(std::string_view field);

/// The mod-10 checksum of the first 68 columns (digits count their value, '-' counts 1).
int tle_checksum(std::string_view line);

}  // namespace dragfleet::astro::sgp4
