#include "astro/frames/cip_series.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>
#include <unordered_map>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/iers_tables.hpp"

namespace dragfleet::astro {

namespace {

constexpr double kUasToRad = constants::kPi / (180.0 * 3600.0 * 1.0e6);

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

bool to_double(std::string_view word, double& value) {
  const auto r = std::from_chars(word.data(), word.data() + word.size(), value);
  return r.ec == std::errc() && r.ptr == word.data() + word.size();
}

bool to_int(std::string_view word, int& value) {
  const auto r = std::from_chars(word.data(), word.data() + word.size(), value);
  return r.ec == std::errc() && r.ptr == word.data() + word.size();
}

[[noreturn]] void fail(std::string_view name, int line_no, const std::string& what) {
  throw ParseError(std::string(name) + " line " + std::to_string(line_no) + ": " + what);
}

/// "- 16617. + 2004191898. t - 429782.9 t^2 ..." -> coefficients of t^0..t^5.
void parse_polynomial(std::string_view line, std::string_view name, int line_no, double (&out)[6]) {
  double sign = 1.0;
  bool pending = false;
  double value = 0.0;
  int power = 0;
  const auto commit = [&] {
    if (pending) out[power] = value;
    pending = false;
  };
  for (const auto word : split_words(line)) {
    if (word == "-" || word == "+") {
      commit();
      sign = word == "-" ? -1.0 : 1.0;
    } else if (word == "t") {
      power = 1;
    } else if (word.size() == 3 && word.substr(0, 2) == "t^" && word[2] >= '2' && word[2] <= '5') {
      power = word[2] - '0';
    } else {
      commit();
      double v = 0.0;
      std::string_view number = word;
      if (!number.empty() && number.back() == '.') number.remove_suffix(1);  // "16617." form
      if (!to_double(number, v)) fail(name, line_no, "unreadable polynomial coefficient '" + std::string(word) + "'");
      value = sign * v;
      sign = 1.0;
      power = 0;
      pending = true;
    }
  }
  commit();
}

}  // namespace

double CipSeries::evaluate_uas(double t, const FundamentalArguments& f) const {
  double poly = 0.0;
  for (int k = 5; k >= 0; --k) poly = poly * t + polynomial_uas[k];
  double sum = 0.0;
  double tj = 1.0;
  for (const auto& block : terms) {
    double block_sum = 0.0;
    for (const auto& term : block) {
      double arg = 0.0;
      for (int k = 0; k < 14; ++k) {
        if (term.multipliers[k] != 0) arg += term.multipliers[k] * f[k];
      }
      block_sum += term.sin_coefficient_uas * std::sin(arg) + term.cos_coefficient_uas * std::cos(arg);
    }
    sum += block_sum * tj;
    tj *= t;
  }
  return poly + sum;
}

CipSeries parse_cip_series(std::string_view text, std::string_view name) {
  CipSeries series;
  bool polynomial_seen = false, expecting_polynomial = false;
  int power = -1;
  std::size_t expected = 0;
  int line_no = 0;
  const auto close_block = [&] {
    if (power >= 0 && series.terms[power].size() != expected) {
      fail(name, line_no,
           "block j = " + std::to_string(power) + " has " + std::to_string(series.terms[power].size()) +
               " rows, its header says " + std::to_string(expected));
    }
  };
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.find("Polynomial part") != std::string_view::npos) {
      expecting_polynomial = true;
      continue;
    }
    const auto words = split_words(line);
    if (words.empty()) continue;
    if (expecting_polynomial) {
      parse_polynomial(line, name, line_no, series.polynomial_uas);
      expecting_polynomial = false;
      polynomial_seen = true;
      continue;
    }
    if (words.size() >= 7 && words[0] == "j" && words[1] == "=") {
      close_block();
      int j = -1, n = -1;
      if (!to_int(words[2], j) || j < 0 || j > 4 || !to_int(words.back(), n) || n < 0) {
        fail(name, line_no, "unreadable block header");
      }
      power = j;
      expected = static_cast<std::size_t>(n);
      continue;
    }
    if (power < 0 || words.size() != 17) continue;  // headings and rules
    int index = 0;
    if (!to_int(words[0], index)) continue;
    CipSeriesTerm term{};
    if (!to_double(words[1], term.sin_coefficient_uas) || !to_double(words[2], term.cos_coefficient_uas)) {
      fail(name, line_no, "unreadable coefficient");
    }
    for (int k = 0; k < 14; ++k) {
      if (!to_int(words[3 + k], term.multipliers[k])) fail(name, line_no, "unreadable argument multiplier");
    }
    series.terms[power].push_back(term);
  }
  close_block();
  if (!polynomial_seen) throw ParseError(std::string(name) + ": no polynomial part");
  return series;
}

namespace {

struct Tables {
  CipSeries x = parse_cip_series(iers_data::kTab52a, "conventions2010_tab5.2a.txt");
  CipSeries y = parse_cip_series(iers_data::kTab52b, "conventions2010_tab5.2b.txt");
  CipSeries s_xy2 = parse_cip_series(iers_data::kTab52d, "conventions2010_tab5.2d.txt");
};

const Tables& tables() {
  static const Tables t;
  return t;
}

// Interpolation grid: nodes every 6 h of TT since J2000.0 TT, evaluated once per process.
constexpr double kNodeSpacingDays = 0.25;
constexpr double kDaysPerCentury = 36525.0;

struct NodeCache {
  std::mutex mutex;
  std::unordered_map<std::int64_t, CipCoordinates> nodes;
};

CipCoordinates node_value(std::int64_t index) {
  static NodeCache cache;
  {
    std::lock_guard lock(cache.mutex);
    if (const auto it = cache.nodes.find(index); it != cache.nodes.end()) return it->second;
  }
  const CipCoordinates value =
      cip_coordinates_series(static_cast<double>(index) * kNodeSpacingDays / kDaysPerCentury);
  std::lock_guard lock(cache.mutex);
  cache.nodes.emplace(index, value);
  return value;
}

}  // namespace

CipCoordinates cip_coordinates_series(double t) {
  const Tables& tab = tables();
  const FundamentalArguments f = fundamental_arguments_iers2010(t);
  CipCoordinates c;
  c.x_rad = tab.x.evaluate_uas(t, f) * kUasToRad;
  c.y_rad = tab.y.evaluate_uas(t, f) * kUasToRad;
  // Table 5.2d gives s + XY/2 (IERS 2010 Eq. 5.16).
  c.s_rad = tab.s_xy2.evaluate_uas(t, f) * kUasToRad - 0.5 * c.x_rad * c.y_rad;
  return c;
}

CipCoordinates cip_coordinates(const Epoch& epoch) {
  // Days of TT since J2000.0 TT, split so that the node index and the fraction are exact.
  const double days = epoch.julian_centuries_tt() * kDaysPerCentury;
  const double u = days / kNodeSpacingDays;
  const std::int64_t i1 = static_cast<std::int64_t>(std::floor(u));
  const double p = u - static_cast<double>(i1);  // in [0, 1): between nodes i1 and i1 + 1
  // The last interval a thread used is kept: consecutive calls (an integrator's steps) hit it.
  thread_local std::int64_t memo_index = INT64_MIN;
  thread_local std::array<CipCoordinates, 4> memo{};
  if (memo_index != i1) {
    for (int k = 0; k < 4; ++k) memo[k] = node_value(i1 - 1 + k);
    memo_index = i1;
  }
  // 4-point Lagrange on nodes at -1, 0, 1, 2.
  const double w0 = -p * (p - 1.0) * (p - 2.0) / 6.0;
  const double w1 = (p + 1.0) * (p - 1.0) * (p - 2.0) / 2.0;
  const double w2 = -(p + 1.0) * p * (p - 2.0) / 2.0;
  const double w3 = (p + 1.0) * p * (p - 1.0) / 6.0;
  CipCoordinates c;
  c.x_rad = w0 * memo[0].x_rad + w1 * memo[1].x_rad + w2 * memo[2].x_rad + w3 * memo[3].x_rad;
  c.y_rad = w0 * memo[0].y_rad + w1 * memo[1].y_rad + w2 * memo[2].y_rad + w3 * memo[3].y_rad;
  c.s_rad = w0 * memo[0].s_rad + w1 * memo[1].s_rad + w2 * memo[2].s_rad + w3 * memo[3].s_rad;
  return c;
}

}  // namespace dragfleet::astro
