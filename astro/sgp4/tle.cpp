#include "astro/sgp4/tle.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "astro/core/text_lines.hpp"

namespace dragfleet::astro::sgp4 {

TleParseError::TleParseError(int text_line, int tle_line, std::string field, int first_column, int last_column,
                             const std::string& what)
    : ParseError("TLE text line " + std::to_string(text_line) + " (line " + std::to_string(tle_line) +
                 "), columns " + std::to_string(first_column) + "-" + std::to_string(last_column) + " (" + field +
                 "): " + what),
      text_line_(text_line),
      tle_line_(tle_line),
      field_(std::move(field)),
      first_column_(first_column),
      last_column_(last_column) {}

namespace {

constexpr int kLineLength = 69;

std::string_view trim_right(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) {
    s.remove_suffix(1);
  }
  return s;
}

std::string_view trim(std::string_view s) { return trim_blanks(s); }

bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// Concatenation by append: GCC 12 warns falsely (-Wrestrict, PR 105329) on "'" + std::string(s) + "'".
std::string concat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const auto p : parts) out.append(p);
  return out;
}

std::string quoted(std::string_view s) { return concat({"'", s, "'"}); }

/// One line of the pair, with the location of each field for the errors.
class TleLine {
 public:
  TleLine(std::string_view text, int tle_line, int text_line) : tle_line_(tle_line), text_line_(text_line) {
    text_ = trim_right(text);
  }

  [[noreturn]] void fail(std::string field, int first, int last, const std::string& what) const {
    throw TleParseError(text_line_, tle_line_, std::move(field), first, last, what);
  }

  /// Columns first..last (1-based, inclusive); a line too short for them is truncated.
  std::string_view field(const char* name, int first, int last) const {
    if (static_cast<int>(text_.size()) < last) {
      fail(name, first, last,
           "truncated line: " + std::to_string(text_.size()) + " characters, a TLE line has " +
               std::to_string(kLineLength));
    }
    return text_.substr(static_cast<std::size_t>(first - 1), static_cast<std::size_t>(last - first + 1));
  }

  /// A decimal number (blanks around it allowed, '+' allowed); an all-blank field when `blank_is_zero`.
  double number(const char* name, int first, int last, bool blank_is_zero = false) const {
    std::string_view s = trim(field(name, first, last));
    if (s.empty() && blank_is_zero) return 0.0;
    return parse(name, first, last, s);
  }

  /// The implied-decimal exponent form "SNNNNNSE" = S 0.NNNNN x 10^(SE) (B*, (d2n/dt2)/6).
  double implied_exponent(const char* name, int first, int last) const {
    const std::string_view raw = field(name, first, last);
    std::string_view s = trim(raw);
    if (s.empty()) return 0.0;
    std::string text;
    if (s.front() == '-' || s.front() == '+') {
      if (s.front() == '-') text.push_back('-');
      s.remove_prefix(1);
    }
    // Mantissa digits, then the exponent's sign and digit.
    std::size_t k = 0;
    while (k < s.size() && is_digit(s[k])) ++k;
    if (k == 0 || k + 2 != s.size() || (s[k] != '-' && s[k] != '+') || !is_digit(s[k + 1])) {
      fail(name, first, last, quoted(raw) + " is not an implied-decimal number like ' 12345-4'");
    }
    text += "0.";
    text.append(s.substr(0, k));
    text.push_back('e');
    text.append(s.substr(k));
    return parse(name, first, last, text);
  }

  /// Digits with an implied leading decimal point (eccentricity).
  double implied_fraction(const char* name, int first, int last) const {
    const std::string_view raw = field(name, first, last);
    const std::string_view s = trim(raw);
    bool ok = !s.empty();
    for (const char c : s) ok = ok && is_digit(c);
    if (!ok) fail(name, first, last, quoted(raw) + " is not a run of digits");
    return parse(name, first, last, concat({"0.", s}));
  }

  long integer(const char* name, int first, int last, bool blank_is_zero) const {
    const std::string_view raw = field(name, first, last);
    const std::string_view s = trim(raw);
    if (s.empty() && blank_is_zero) return 0;
    long v = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) {
      fail(name, first, last, quoted(raw) + " is not an integer");
    }
    return v;
  }

  void check_checksum(bool verify) const {
    const std::string_view c = field("checksum", kLineLength, kLineLength);
    if (!is_digit(c[0])) fail("checksum", kLineLength, kLineLength, quoted(c) + " is not a digit");
    if (static_cast<int>(text_.size()) > kLineLength) {
      fail("line length", kLineLength + 1, static_cast<int>(text_.size()),
           "a TLE line has 69 characters; this one has " + std::to_string(text_.size()));
    }
    const int expected = tle_checksum(text_);
    if (verify && c[0] - '0' != expected) {
      fail("checksum", kLineLength, kLineLength,
           "checksum " + std::string(c) + " does not match the line (mod-10 sum " + std::to_string(expected) + ")");
    }
  }

  void check_line_number(char expected) const {
    const std::string_view n = field("line number", 1, 1);
    if (n[0] != expected) {
      fail("line number", 1, 1, "expected '" + std::string(1, expected) + "', found '" + std::string(n) + "'");
    }
  }

 private:
  double parse(const char* name, int first, int last, std::string_view s) const {
    std::string_view t = s;
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) {
      fail(name, first, last, quoted(s) + " is not a number");
    }
    return v;
  }

  std::string_view text_;
  int tle_line_, text_line_;
};

bool is_leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

/// The epoch from columns 19-32: two-digit year (57-99 -> 19xx, else 20xx) and the day of year with its fraction,
/// kept to the microsecond (8 decimals of a day are whole microseconds).
Epoch parse_epoch(const TleLine& l1) {
  const long yy = l1.integer("epoch year", 19, 20, false);
  const std::string_view day_field = trim(l1.field("epoch day", 21, 32));
  const int year = static_cast<int>(yy >= 57 ? 1900 + yy : 2000 + yy);
  const std::size_t dot = day_field.find('.');
  const std::string_view whole = day_field.substr(0, dot);
  int doy = 0;
  const auto [ptr, ec] = std::from_chars(whole.data(), whole.data() + whole.size(), doy);
  bool ok = !whole.empty() && ec == std::errc() && ptr == whole.data() + whole.size();
  double fraction = 0.0;
  if (ok && dot != std::string_view::npos) {
    const std::string frac_text = concat({"0", day_field.substr(dot)});
    const auto [p2, e2] = std::from_chars(frac_text.data(), frac_text.data() + frac_text.size(), fraction);
    ok = e2 == std::errc() && p2 == frac_text.data() + frac_text.size() && frac_text.size() > 2;
  }
  if (!ok) l1.fail("epoch day", 21, 32, quoted(day_field) + " is not a day of year ddd.dddddddd");
  const int days_in_year = is_leap(year) ? 366 : 365;
  if (doy < 1 || doy > days_in_year) {
    l1.fail("epoch day", 21, 32,
            "day " + std::to_string(doy) + " outside 1.." + std::to_string(days_in_year) + " of " +
                std::to_string(year));
  }
  // Day of year -> month and day.
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  int month = 1, day = doy;
  while (true) {
    const int len = kDays[month - 1] + (month == 2 && is_leap(year) ? 1 : 0);
    if (day <= len) break;
    day -= len;
    ++month;
  }
  const auto us_of_day = static_cast<std::int64_t>(std::llround(fraction * 86400.0e6));
  CalendarTime t;
  t.year = year;
  t.month = month;
  t.day = day;
  try {
    return round_to_microsecond(Epoch::from_calendar(t, TimeScale::kUtc) +
                                static_cast<double>(us_of_day) / 1e6);
  } catch (const InvalidArgument& e) {
    l1.fail("epoch year", 19, 20, e.what());
  }
}

/// The columns of each element of line 2 and 1 for a range violation reported by element_range_violation.
void fail_range(const TleLine& l1, const TleLine& l2, const ElementRangeViolation& v) {
  struct Where {
    const char* field;
    bool line1;
    int first, last;
  };
  static constexpr Where kWhere[] = {
      {"mean_motion", false, 53, 63},     {"eccentricity", false, 27, 33},   {"inclination", false, 9, 16},
      {"ra_of_asc_node", false, 18, 25},  {"arg_of_pericenter", false, 35, 42}, {"mean_anomaly", false, 44, 51},
      {"mean_motion_dot", true, 34, 43},  {"mean_motion_ddot", true, 45, 52}, {"bstar", true, 54, 61}};
  for (const auto& w : kWhere) {
    if (v.field == w.field) (w.line1 ? l1 : l2).fail(v.field, w.first, w.last, v.message);
  }
  l2.fail(v.field, 1, kLineLength, v.message);
}

}  // namespace

int tle_checksum(std::string_view line) {
  int sum = 0;
  const std::size_t n = std::min<std::size_t>(line.size(), kLineLength - 1);
  for (std::size_t k = 0; k < n; ++k) {
    if (is_digit(line[k])) sum += line[k] - '0';
    else if (line[k] == '-') sum += 1;
  }
  return sum % 10;
}

int parse_alpha5(std::string_view field) {
  const std::string_view s = trim(field);
  const auto fail = [&]() -> int {
    throw ParseError("catalogue number '" + std::string(field) + "': expected 5 digits or Alpha-5 (A0001)");
  };
  if (s.empty() || s.size() > 5) return fail();
  for (std::size_t k = 1; k < s.size(); ++k) {
    if (!is_digit(s[k])) return fail();
  }
  int head = 0;
  if (is_digit(s[0])) {
    head = s[0] - '0';
  } else if (s.size() == 5 && s[0] >= 'A' && s[0] <= 'Z' && s[0] != 'I' && s[0] != 'O') {
    // A = 10 .. H = 17, J = 18 .. N = 22, P = 23 .. Z = 33 (I and O skipped: they read as 1 and 0).
    head = 10 + (s[0] - 'A') - (s[0] > 'I' ? 1 : 0) - (s[0] > 'O' ? 1 : 0);
  } else {
    return fail();
  }
  int rest = 0;
  for (std::size_t k = 1; k < s.size(); ++k) rest = rest * 10 + (s[k] - '0');
  int scale = 1;
  for (std::size_t k = 1; k < s.size(); ++k) scale *= 10;
  return head * scale + rest;
}

namespace {

GpElementSet parse_pair(std::string_view name_line, const TleLine& l1, const TleLine& l2,
                        const TleParseOptions& options) {
  l1.check_line_number('1');
  l2.check_line_number('2');
  l1.check_checksum(options.verify_checksum);
  l2.check_checksum(options.verify_checksum);

  GpElementSet set;
  std::string_view name = trim(name_line);
  if (name.size() >= 2 && name[0] == '0' && name[1] == ' ') name = trim(name.substr(2));  // Space-Track 3LE
  set.object_name = std::string(name);
  const auto catalog = [](const TleLine& l) {
    try {
      return parse_alpha5(l.field("catalog_number", 3, 7));
    } catch (const TleParseError&) {
      throw;
    } catch (const ParseError& e) {
      l.fail("catalog_number", 3, 7, e.what());
    }
  };
  set.catalog_number = catalog(l1);
  if (catalog(l2) != set.catalog_number) {
    l2.fail("catalog_number", 3, 7,
            "catalogue number " + std::to_string(catalog(l2)) + " differs from line 1's " +
                std::to_string(set.catalog_number));
  }
  const char cls = l1.field("classification", 8, 8)[0];
  set.classification = cls == ' ' ? 'U' : cls;
  if (set.classification != 'U' && set.classification != 'C' && set.classification != 'S') {
    l1.fail("classification", 8, 8, "expected U, C or S, found '" + std::string(1, cls) + "'");
  }
  try {
    set.object_id = omm_object_id_from_tle_designator(l1.field("international_designator", 10, 17));
  } catch (const ParseError& e) {
    l1.fail("international_designator", 10, 17, e.what());
  }
  set.epoch = parse_epoch(l1);

  GpElementsInTleUnits p;
  p.mean_motion_dot_over_2_rev_day2 = l1.number("mean_motion_dot", 34, 43);
  p.mean_motion_ddot_over_6_rev_day3 = l1.implied_exponent("mean_motion_ddot", 45, 52);
  p.bstar_per_earth_radius = l1.implied_exponent("bstar", 54, 61);
  set.ephemeris_type = static_cast<int>(l1.integer("ephemeris_type", 63, 63, true));
  set.element_set_number = static_cast<int>(l1.integer("element_set_no", 65, 68, true));

  p.inclination_deg = l2.number("inclination", 9, 16);
  p.raan_deg = l2.number("ra_of_asc_node", 18, 25);
  p.eccentricity = l2.implied_fraction("eccentricity", 27, 33);
  p.arg_perigee_deg = l2.number("arg_of_pericenter", 35, 42);
  p.mean_anomaly_deg = l2.number("mean_anomaly", 44, 51);
  p.mean_motion_rev_day = l2.number("mean_motion", 53, 63);
  set.rev_at_epoch = l2.integer("rev_at_epoch", 64, 68, true);
  if (const auto v = element_range_violation(p)) fail_range(l1, l2, *v);
  set_elements_from_tle_units(set, p);
  return set;
}

}  // namespace

GpElementSet parse_tle_lines(std::string_view name_line, std::string_view line1, std::string_view line2,
                             const TleParseOptions& options, int first_text_line) {
  const int n1 = first_text_line + (trim(name_line).empty() ? 0 : 1);
  return parse_pair(name_line, TleLine(line1, 1, n1), TleLine(line2, 2, n1 + 1), options);
}

std::vector<GpElementSet> parse_tle_text(std::string_view text, const TleParseOptions& options) {
  std::vector<NumberedLine> lines;
  const std::vector<NumberedLine> all = numbered_lines(text);
  for (const NumberedLine& l : all) {
    if (!trim(l.text).empty()) lines.push_back(l);
  }
  const int number = all.empty() ? 1 : all.back().number;
  std::vector<GpElementSet> out;
  const auto starts = [](std::string_view l, char c) { return l.size() >= 2 && l[0] == c && l[1] == ' '; };
  std::size_t k = 0;
  while (k < lines.size()) {
    std::string_view name;
    if (!starts(lines[k].text, '1')) name = lines[k++].text;
    if (k + 1 >= lines.size()) {
      throw TleParseError(number, k < lines.size() ? 2 : 1, "line", 1, kLineLength,
                          "element set incomplete at the end of the text: expected a line 1 and a line 2");
    }
    out.push_back(parse_pair(name, TleLine(lines[k].text, 1, lines[k].number),
                             TleLine(lines[k + 1].text, 2, lines[k + 1].number), options));
    k += 2;
  }
  return out;
}

}  // namespace dragfleet::astro::sgp4
