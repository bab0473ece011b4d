#include "astro/frames/iau76_fk5.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/elementary_rotations.hpp"
#include "astro/frames/fundamental_arguments.hpp"
#include "astro/frames/iers_tables.hpp"

namespace dragfleet::astro {

namespace {

constexpr double kArcsecToRad = constants::kPi / (180.0 * 3600.0);
constexpr double kTableUnitToRad = 1.0e-4 * kArcsecToRad;  // Table 5.1 coefficients are in 0.0001"
constexpr std::size_t kIau1980Terms = 106;

struct NutationTerm {
  int multipliers[5];  // l, l', F, D, Omega
  double a, a_t, b, b_t;  // [0.0001"], [0.0001"/century]
};

/// Rows "l l' F D Om period A A' B B'" of the table; the header and prose lines have another shape.
std::vector<NutationTerm> parse_iau1980_table(std::string_view text) {
  std::vector<NutationTerm> rows;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    double v[10];
    int n = 0;
    bool numeric = true;
    std::size_t i = 0;
    while (i < line.size() && numeric) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      if (i >= line.size()) break;
      const std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
      if (n == 10) {
        numeric = false;
        break;
      }
      const auto r = std::from_chars(line.data() + start, line.data() + i, v[n]);
      numeric = r.ec == std::errc() && r.ptr == line.data() + i;
      ++n;
    }
    if (!numeric || n != 10) continue;
    NutationTerm t{};
    for (int k = 0; k < 5; ++k) t.multipliers[k] = static_cast<int>(v[k]);
    t.a = v[6];
    t.a_t = v[7];
    t.b = v[8];
    t.b_t = v[9];
    rows.push_back(t);
  }
  if (rows.size() != kIau1980Terms) {
    throw ParseError("conventions1996_tab5.1_iau1980_nutation.txt: " + std::to_string(rows.size()) +
                     " rows, the IAU 1980 theory has " + std::to_string(kIau1980Terms));
  }
  return rows;
}

const std::vector<NutationTerm>& iau1980_terms() {
  static const std::vector<NutationTerm> terms = parse_iau1980_table(iers_data::kIau1980Nutation);
  return terms;
}

}  // namespace

Mat3 precession_iau76(double t) {
  // Vallado Eq. 3-89 [arcsec].
  const double zeta = (2306.2181 * t + 0.30188 * t * t + 0.017998 * t * t * t) * kArcsecToRad;
  const double theta = (2004.3109 * t - 0.42665 * t * t - 0.041833 * t * t * t) * kArcsecToRad;
  const double z = (2306.2181 * t + 1.09468 * t * t + 0.018203 * t * t * t) * kArcsecToRad;
  return rot3(zeta) * rot2(-theta) * rot3(z);
}

NutationIau1980 nutation_iau1980(double t, double dpsi_correction_rad, double deps_correction_rad) {
  const auto f = fundamental_arguments_iau1980(t);
  double dpsi = 0.0, deps = 0.0;
  // Smallest terms first, for a better-conditioned sum.
  const auto& terms = iau1980_terms();
  for (auto it = terms.rbegin(); it != terms.rend(); ++it) {
    double arg = 0.0;
    for (int k = 0; k < 5; ++k) arg += it->multipliers[k] * f[k];
    dpsi += (it->a + it->a_t * t) * std::sin(arg);
    deps += (it->b + it->b_t * t) * std::cos(arg);
  }
  NutationIau1980 n;
  n.dpsi_uncorrected_rad = dpsi * kTableUnitToRad;
  n.deps_uncorrected_rad = deps * kTableUnitToRad;
  n.dpsi_rad = n.dpsi_uncorrected_rad + dpsi_correction_rad;
  n.deps_rad = n.deps_uncorrected_rad + deps_correction_rad;
  // Vallado Eq. 3-81 [arcsec].
  n.mean_obliquity_rad = (84381.448 - 46.8150 * t - 0.00059 * t * t + 0.001813 * t * t * t) * kArcsecToRad;
  n.omega_rad = f[4];
  return n;
}

Mat3 nutation_matrix(double mean_obliquity_rad, double dpsi_rad, double deps_rad) {
  return rot1(-mean_obliquity_rad) * rot3(dpsi_rad) * rot1(mean_obliquity_rad + deps_rad);
}

double equation_of_equinoxes(const NutationIau1980& n, bool kinematic_terms) {
  double eq = n.dpsi_rad * std::cos(n.mean_obliquity_rad);
  if (kinematic_terms) {
    eq += (0.00264 * std::sin(n.omega_rad) + 0.000063 * std::sin(2.0 * n.omega_rad)) * kArcsecToRad;
  }
  return eq;
}

}  // namespace dragfleet::astro
