// The TLE text format: field values of a known set, the three-line forms, Alpha-5, and each refusal naming its
// field and columns (issue 23: wrong checksum, truncated line, mean motion <= 0, unparsable number; e >= 1 cannot
// be written in a TLE's seven implied-decimal digits, so it is tested on the OMM readers).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "astro/core/constants.hpp"
#include "astro/sgp4/tle.hpp"
#include "tests/astro/sgp4/tle_test_lines.hpp"

namespace dragfleet::astro::sgp4 {
namespace {

using test::edited;
using test::kVanguardLine1;
using test::kVanguardLine2;
using test::with_checksum;

TleParseError parse_error(const std::string& l1, const std::string& l2) {
  try {
    parse_tle_lines("", l1, l2);
  } catch (const TleParseError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed:\n" << l1 << "\n" << l2;
  return TleParseError(0, 0, "", 0, 0, "");
}

TEST(Tle, ReadsEveryFieldOfVanguard1) {
  const GpElementSet s = parse_tle_lines("", kVanguardLine1, kVanguardLine2);
  EXPECT_EQ(s.catalog_number, 5);
  EXPECT_EQ(s.classification, 'U');
  EXPECT_EQ(s.object_id, "1958-002B");
  EXPECT_EQ(s.object_name, "");
  // Day 179.78495062 of 2000 (leap year) = 27 June, 0.78495062 d = 18:50:19.733568 UTC.
  EXPECT_EQ(s.epoch, round_to_microsecond(Epoch::parse_iso8601("2000-06-27T18:50:19.733568Z")));
  EXPECT_NEAR(s.epoch - Epoch::parse_iso8601("2000-06-27T18:50:19.733568Z"), 0.0, 1e-12);
  const GpElementsInTleUnits p = tle_units_of(s);
  EXPECT_NEAR(p.mean_motion_dot_over_2_rev_day2, 0.00000023, 1e-20);
  EXPECT_EQ(p.mean_motion_ddot_over_6_rev_day3, 0.0);
  EXPECT_EQ(s.bstar_per_earth_radius, 0.28098e-4);  // the printed digits, parsed once
  EXPECT_EQ(s.eccentricity, 0.1859667);
  EXPECT_NEAR(p.inclination_deg, 34.2682, 1e-12);
  EXPECT_NEAR(p.raan_deg, 348.7242, 1e-12);
  EXPECT_NEAR(p.arg_perigee_deg, 331.7664, 1e-12);
  EXPECT_NEAR(p.mean_anomaly_deg, 19.3264, 1e-12);
  EXPECT_NEAR(p.mean_motion_rev_day, 10.82419157, 1e-12);
  EXPECT_NEAR(s.mean_motion_rad_s, 10.82419157 * constants::kTwoPi / 86400.0, 1e-18);
  EXPECT_EQ(s.rev_at_epoch, 41366);
  EXPECT_EQ(s.element_set_number, 475);
  EXPECT_EQ(s.ephemeris_type, 0);
}

TEST(Tle, NegativeImpliedExponentFields) {
  // 16925 of the verification set: (d2n/dt2)/6 = -0.30915e-6, B* = 0.18784e-3.
  const std::string l1 = "1 16925U 86065D   06151.67415771  .02550794 -30915-6  18784-3 0  4486";
  const std::string l2 = "2 16925  62.0906 295.0239 5596327 245.1593  47.9690  4.88511875148616";
  const GpElementSet s = parse_tle_lines("", l1, l2);
  EXPECT_NEAR(tle_units_of(s).mean_motion_ddot_over_6_rev_day3, -0.30915e-6, 1e-18);
  EXPECT_EQ(s.bstar_per_earth_radius, 0.18784e-3);
  EXPECT_NEAR(tle_units_of(s).mean_motion_dot_over_2_rev_day2, 0.02550794, 1e-15);
}

TEST(Tle, ThreeLineFormsGiveTheSameElementsWithTheName) {
  const GpElementSet two = parse_tle_lines("", kVanguardLine1, kVanguardLine2);
  for (const std::string name_line : {"VANGUARD 1", "0 VANGUARD 1", "VANGUARD 1              "}) {
    const auto sets = parse_tle_text(name_line + "\n" + kVanguardLine1 + "\r\n" + kVanguardLine2 + "\n");
    ASSERT_EQ(sets.size(), 1u);
    EXPECT_EQ(sets[0].object_name, "VANGUARD 1");
    GpElementSet named = two;
    named.object_name = "VANGUARD 1";
    EXPECT_EQ(sets[0], named);
  }
}

TEST(Tle, TextWithSeveralSetsAndBlankLines) {
  const std::string text = "\n" + kVanguardLine1 + "\n" + kVanguardLine2 + "\n\nISS (ZARYA)\n" +
                           "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927\n" +
                           "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537\n";
  const auto sets = parse_tle_text(text);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].catalog_number, 5);
  EXPECT_EQ(sets[1].catalog_number, 25544);
  EXPECT_EQ(sets[1].object_name, "ISS (ZARYA)");
  EXPECT_EQ(sets[1].object_id, "1998-067A");
  EXPECT_EQ(sets[1].bstar_per_earth_radius, -0.11606e-4);
  EXPECT_NEAR(tle_units_of(sets[1]).mean_motion_dot_over_2_rev_day2, -0.00002182, 1e-18);
}

TEST(Tle, ErrorsNameTheTextLine) {
  const std::string text = "ISS\n" + kVanguardLine1 + "\n" + edited(kVanguardLine2, 27, "18a9667") + "\n";
  try {
    parse_tle_text("\n\n" + text);
    FAIL();
  } catch (const TleParseError& e) {
    EXPECT_EQ(e.text_line(), 5);
    EXPECT_EQ(e.tle_line(), 2);
    EXPECT_EQ(e.field(), "eccentricity");
  }
  EXPECT_THROW(parse_tle_text("NAME ONLY\n" + kVanguardLine1 + "\n"), TleParseError);
}

TEST(Tle, Alpha5CatalogueNumbers) {
  EXPECT_EQ(parse_alpha5("00005"), 5);
  EXPECT_EQ(parse_alpha5("99999"), 99999);
  EXPECT_EQ(parse_alpha5("A0001"), 100001);
  EXPECT_EQ(parse_alpha5("H9999"), 179999);
  EXPECT_EQ(parse_alpha5("J0000"), 180000);  // I is skipped
  EXPECT_EQ(parse_alpha5("P0000"), 230000);  // O is skipped
  EXPECT_EQ(parse_alpha5("Z9999"), 339999);
  EXPECT_THROW(parse_alpha5("I0001"), ParseError);
  EXPECT_THROW(parse_alpha5("O0001"), ParseError);
  EXPECT_THROW(parse_alpha5("a0001"), ParseError);
  EXPECT_THROW(parse_alpha5("A00X1"), ParseError);
  const GpElementSet s = parse_tle_lines("", edited(kVanguardLine1, 3, "A0001"), edited(kVanguardLine2, 3, "A0001"));
  EXPECT_EQ(s.catalog_number, 100001);
}

TEST(Tle, EpochCentury) {
  // 57-99 -> 19xx, 00-56 -> 20xx.
  EXPECT_EQ(parse_tle_lines("", edited(kVanguardLine1, 19, "56"), kVanguardLine2).epoch.to_calendar().year, 2056);
  EXPECT_EQ(parse_tle_lines("", edited(kVanguardLine1, 19, "99"), kVanguardLine2).epoch.to_calendar().year, 1999);
  EXPECT_EQ(parse_tle_lines("", edited(kVanguardLine1, 19, "80"), kVanguardLine2).epoch.to_calendar().year, 1980);
  // 1957 .. 1971 are before the leap-second era astro::Epoch supports: refused, naming the field.
  const TleParseError e = parse_error(edited(kVanguardLine1, 19, "57"), kVanguardLine2);
  EXPECT_EQ(e.field(), "epoch year");
  EXPECT_EQ(e.first_column(), 19);
  // Day 366 of a common year.
  EXPECT_EQ(parse_error(edited(kVanguardLine1, 19, "01366"), kVanguardLine2).field(), "epoch day");
}

TEST(Tle, WrongChecksum) {
  std::string l2 = kVanguardLine2;
  l2[68] = '8';
  const TleParseError e = parse_error(kVanguardLine1, l2);
  EXPECT_EQ(e.field(), "checksum");
  EXPECT_EQ(e.tle_line(), 2);
  EXPECT_EQ(e.first_column(), 69);
  EXPECT_NE(std::string(e.what()).find("column"), std::string::npos);
}

TEST(Tle, TruncatedLineNamesTheFirstMissingField) {
  const TleParseError e = parse_error(kVanguardLine1, kVanguardLine2.substr(0, 50));
  EXPECT_EQ(e.tle_line(), 2);
  EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos);
  const TleParseError e1 = parse_error(kVanguardLine1.substr(0, 40), kVanguardLine2);
  EXPECT_EQ(e1.tle_line(), 1);
  EXPECT_EQ(e1.field(), "checksum");  // column 69 is checked first
  EXPECT_NE(std::string(e1.what()).find("truncated"), std::string::npos);
}

TEST(Tle, MeanMotionMustBePositive) {
  const TleParseError e = parse_error(kVanguardLine1, edited(kVanguardLine2, 53, " 0.00000000"));
  EXPECT_EQ(e.field(), "mean_motion");
  EXPECT_EQ(e.first_column(), 53);
  EXPECT_EQ(e.last_column(), 63);
  EXPECT_EQ(parse_error(kVanguardLine1, edited(kVanguardLine2, 53, "-1.00000000")).field(), "mean_motion");
}

TEST(Tle, UnparsableNumbersNameTheirField) {
  EXPECT_EQ(parse_error(kVanguardLine1, edited(kVanguardLine2, 9, " 34.2a82")).field(), "inclination");
  EXPECT_EQ(parse_error(kVanguardLine1, edited(kVanguardLine2, 27, "1.85966")).field(), "eccentricity");
  EXPECT_EQ(parse_error(edited(kVanguardLine1, 54, " 28098x4"), kVanguardLine2).field(), "bstar");
  EXPECT_EQ(parse_error(edited(kVanguardLine1, 34, " .000x0023"), kVanguardLine2).field(), "mean_motion_dot");
  EXPECT_EQ(parse_error(edited(kVanguardLine1, 21, "179.7849x062"), kVanguardLine2).field(), "epoch day");
}

TEST(Tle, LineNumbersAndCatalogueNumbersMustMatch) {
  EXPECT_EQ(parse_error(kVanguardLine2, kVanguardLine1).field(), "line number");
  EXPECT_EQ(parse_error(kVanguardLine1, edited(kVanguardLine2, 3, "00006")).field(), "catalog_number");
}

TEST(Tle, LongerLinesAreRefused) {
  EXPECT_EQ(parse_error(kVanguardLine1, kVanguardLine2 + "  0.0 1440.0 360.0").field(), "line length");
  // Trailing blanks and CR are not content.
  EXPECT_NO_THROW(parse_tle_lines("", kVanguardLine1 + "  \r", kVanguardLine2 + " "));
}

TEST(Tle, RandomEditsEitherParseOrNameAField) {
  // 20 000 random edits (a character replaced, removed or inserted) of a valid pair: each parses into a set SGP4
  // accepts or is refused with a TleParseError naming a field - never another exception.
  std::mt19937 rng(20061);  // seeded: reproducible
  const std::string alphabet = "0123456789 .-+AZaz#";
  int parsed = 0, refused = 0;
  for (int k = 0; k < 20000; ++k) {
    std::string l[2] = {kVanguardLine1, kVanguardLine2};
    std::string& line = l[rng() % 2];
    const std::size_t at = rng() % line.size();
    const char c = alphabet[rng() % alphabet.size()];
    switch (rng() % 3) {
      case 0: line[at] = c; break;
      case 1: line.erase(at, 1); break;
      default: line.insert(at, 1, c); break;
    }
    try {
      const GpElementSet s = parse_tle_lines("", l[0], l[1]);
      EXPECT_GE(s.eccentricity, 0.0);
      EXPECT_LT(s.eccentricity, 1.0);
      EXPECT_GT(s.mean_motion_rad_s, 0.0);
      ++parsed;
    } catch (const TleParseError& e) {
      EXPECT_FALSE(e.field().empty());
      ++refused;
    }
  }
  EXPECT_GT(parsed, 100);  // the checksum lets through edits of blanks and same-sum edits
  EXPECT_GT(refused, 15000);
}

}  // namespace
}  // namespace dragfleet::astro::sgp4
