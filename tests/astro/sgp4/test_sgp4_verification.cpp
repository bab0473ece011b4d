// The verification set of Vallado, Crawford, Hujsak & Kelso, "Revisiting Spacetrack Report #3" (AIAA 2006-6753):
// 33 element sets (near-earth, deep-space, 12-h and 24-h resonant, Lyddane and Kepler-solver edge cases, decaying
// and invalid sets) propagated over their listed times with WGS-72 in the improved mode, against the paper's C++
// output tcppver.out (tests/data/sgp4, provenance in its README.md). Acceptance (issue 23): every printed state
// within 1 mm and 1e-6 km/s; the error cases return their codes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "astro/sgp4/sgp4_propagator.hpp"
#include "astro/sgp4/tle.hpp"
#include "tests/astro/sgp4/sgp4_verification_data.hpp"

namespace dragfleet::astro::sgp4 {
namespace {

using test::read_verification_cases;
using test::read_verification_output;
using test::VerificationBlock;
using test::VerificationCase;

constexpr double kPositionToleranceM = 1.0e-3;    // 1 mm
constexpr double kVelocityToleranceMS = 1.0e-3;   // 1e-6 km/s

/// The catalogue numbers whose element sets were edited by hand without recomputing the checksum.
bool hand_edited(int catalog_number) { return catalog_number >= 33333 && catalog_number <= 33335; }

GpElementSet read_case(const VerificationCase& c) {
  return parse_tle_lines("", c.line1, c.line2, TleParseOptions{.verify_checksum = false});
}

/// The times the paper's driver evaluates: t = 0, then start, start + step, ... up to stop, and stop itself when
/// the steps do not land on it (start = 0 is not repeated).
std::vector<double> driver_times(const VerificationCase& c) {
  std::vector<double> t{0.0};
  double tsince = c.start_min;
  while (tsince <= c.stop_min) {
    if (!(tsince == 0.0 && c.start_min == 0.0)) t.push_back(tsince);
    tsince += c.step_min;
  }
  if (tsince - c.stop_min < c.step_min - 1e-6) t.push_back(c.stop_min);
  return t;
}

/// Where the output of a case stops early, the code SGP4 returns at the next time of its list (block index in
/// tcppver.out -> code). 33334 fails at epoch: its printed t = 0 row is the previous case's state.
const std::map<std::pair<int, std::size_t>, Sgp4Status>& expected_errors() {
  static const std::map<std::pair<int, std::size_t>, Sgp4Status> kErrors = {
      {{22312, 11}, Sgp4Status::kMeanEccentricityOutOfRange},  // decays: e >= 1 after 474 min of drag
      {{28350, 22}, Sgp4Status::kMeanEccentricityOutOfRange},  // perigee 127 km: e >= 1 after 1440 min
      {{28872, 25}, Sgp4Status::kDecayed},                     // sub-orbital at epoch, lost in 50 min
      {{29141, 26}, Sgp4Status::kDecayed},                     // last stage of decay, r < 1 ER at 440 min
      {{33333, 29}, Sgp4Status::kSemiLatusRectumNegative},     // e = 0.995: p < 0 at 25 min (code 4)
      {{33334, 30}, Sgp4Status::kPerturbedEccentricityOutOfRange},  // n = 1e-5 rev/day: code 3 at epoch
      {{20413, 32}, Sgp4Status::kDecayed},                     // 3.5 years after epoch: r < 1 ER
  };
  return kErrors;
}

TEST(Sgp4Verification, ListsEveryCase) {
  const auto cases = read_verification_cases();
  const auto blocks = read_verification_output();
  ASSERT_EQ(cases.size(), 33u);
  ASSERT_EQ(blocks.size(), cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    EXPECT_EQ(read_case(cases[k]).catalog_number, blocks[k].catalog_number);
  }
}

TEST(Sgp4Verification, ChecksumsHoldExceptForTheHandEditedErrorCases) {
  for (const auto& c : read_verification_cases()) {
    const int catalog = read_case(c).catalog_number;
    if (hand_edited(catalog)) {
      try {
        parse_tle_lines("", c.line1, c.line2);
        ADD_FAILURE() << catalog << " parsed with its stale checksum";
      } catch (const TleParseError& e) {
        EXPECT_EQ(e.field(), "checksum") << e.what();
        EXPECT_EQ(e.first_column(), 69);
      }
    } else {
      EXPECT_NO_THROW(parse_tle_lines("", c.line1, c.line2)) << catalog;
    }
  }
}

TEST(Sgp4Verification, EveryPrintedStateWithinOneMillimetre) {
  const auto cases = read_verification_cases();
  const auto blocks = read_verification_output();
  ASSERT_EQ(blocks.size(), cases.size());
  double max_dr = 0.0, max_dv = 0.0;
  int compared = 0, worst_case = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Sgp4Propagator prop(read_case(cases[k]));
    const VerificationBlock& block = blocks[k];
    SCOPED_TRACE("case " + std::to_string(block.catalog_number));
    for (const auto& row : block.rows) {
      const TemeState s = prop.propagate_minutes(row.tsince_min);
      if (block.catalog_number == 33334) {
        // Not a state of 33334 (the driver repeats its previous line): SGP4 fails at epoch, code 3.
        EXPECT_EQ(s.status, Sgp4Status::kPerturbedEccentricityOutOfRange);
        continue;
      }
      ASSERT_TRUE(s.ok()) << "t = " << row.tsince_min << " min: " << to_string(s.status);
      const double dr = (s.r_teme_m - row.r_km * 1000.0).norm();
      const double dv = (s.v_teme_m_s - row.v_km_s * 1000.0).norm();
      EXPECT_LE(dr, kPositionToleranceM) << "t = " << row.tsince_min << " min";
      EXPECT_LE(dv, kVelocityToleranceMS) << "t = " << row.tsince_min << " min";
      if (dr > max_dr) worst_case = block.catalog_number;
      max_dr = std::max(max_dr, dr);
      max_dv = std::max(max_dv, dv);
      ++compared;
    }
  }
  // 32 cases (33334 has no state), 666 printed states: the figure of docs/VALIDATION.md.
  EXPECT_EQ(compared, 666);
  std::printf("SGP4 verification: %d states of 32 cases; max |dr| = %.3e m (case %d), max |dv| = %.3e m/s\n",
              compared, max_dr, worst_case, max_dv);
  RecordProperty("max_position_error_m", std::to_string(max_dr));
  RecordProperty("max_velocity_error_m_s", std::to_string(max_dv));
}

TEST(Sgp4Verification, ErrorCasesReturnTheirCodes) {
  const auto cases = read_verification_cases();
  const auto blocks = read_verification_output();
  int errors = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Sgp4Propagator prop(read_case(cases[k]));
    const std::vector<double> times = driver_times(cases[k]);
    const auto& rows = blocks[k].rows;
    SCOPED_TRACE("case " + std::to_string(blocks[k].catalog_number) + " (block " + std::to_string(k) + ")");
    const auto it = expected_errors().find({blocks[k].catalog_number, k});
    if (it == expected_errors().end()) {
      // A complete case: the output holds every time of the driver's list.
      EXPECT_EQ(rows.size(), times.size());
      continue;
    }
    ++errors;
    if (blocks[k].catalog_number == 33334) {
      EXPECT_EQ(prop.epoch_status(), it->second);
      EXPECT_EQ(prop.propagate_minutes(0.0).status, it->second);
      continue;
    }
    // The output stops early; the next time of the list gives the code, the last printed one is fine.
    ASSERT_LT(rows.size(), times.size());
    EXPECT_TRUE(prop.propagate_minutes(times[rows.size() - 1]).ok());
    const TemeState s = prop.propagate_minutes(times[rows.size()]);
    EXPECT_EQ(s.status, it->second) << "t = " << times[rows.size()] << " min: " << to_string(s.status);
    EXPECT_TRUE(std::isnan(s.r_teme_m.x()));
  }
  EXPECT_EQ(errors, 7);
}

}  // namespace
}  // namespace dragfleet::astro::sgp4
