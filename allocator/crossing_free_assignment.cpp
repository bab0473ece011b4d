#include "allocator/crossing_free_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/core/parallel_for.hpp"

namespace dragfleet::allocator {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// x in (-pi, pi] (std::remainder gives [-pi, pi]; -pi is moved to +pi).
double wrap_to_pi(double a) {
  const double w = std::remainder(a, astro::constants::kTwoPi);
  return w <= -astro::constants::kPi ? w + astro::constants::kTwoPi : w;
}

double wrap_to_two_pi(double a) {
  double w = std::fmod(a, astro::constants::kTwoPi);
  if (w < 0.0) w += astro::constants::kTwoPi;
  return w;
}

void check_permutation(const std::vector<std::size_t>& order, std::size_t n, const char* name) {
  std::vector<bool> seen(n, false);
  if (order.size() != n) {
    throw InvalidArgument(std::string(name) + " has " + std::to_string(order.size()) + " entries for " +
                          std::to_string(n));
  }
  for (std::size_t k : order) {
    if (k >= n || seen[k]) {
      throw InvalidArgument(std::string(name) + " is not a permutation (entry " + std::to_string(k) + ")");
    }
    seen[k] = true;
  }
}

/// A partial assignment's value: the largest cost, then the sum (compared in that order).
struct Value {
  double max = kInf;
  double sum = kInf;
  bool operator<(const Value& o) const { return max < o.max || (max == o.max && sum < o.sum); }
};

}  // namespace

std::vector<double> along_track_keys(const std::vector<PairStart>& satellites, double lookahead_s) {
  if (!std::isfinite(lookahead_s) || lookahead_s < 0.0) {
    throw InvalidArgument("crossing-free assignment: lookahead_s = " + std::to_string(lookahead_s) +
                          " must be finite and >= 0");
  }
  std::vector<double> keys;
  keys.reserve(satellites.size());
  for (const auto& s : satellites) keys.push_back(wrap_to_pi(s.theta_rad) + s.theta_dot_rad_s * lookahead_s);
  return keys;
}

std::vector<bool> ahead_of_reference(const std::vector<double>& keys, const std::vector<int>& sides) {
  if (!sides.empty() && sides.size() != keys.size()) {
    throw InvalidArgument("crossing-free assignment: " + std::to_string(sides.size()) + " sides for " +
                          std::to_string(keys.size()) + " satellites");
  }
  std::vector<bool> ahead(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const int side = sides.empty() || std::abs(keys[i]) >= kSideHoldBandRad ? 0 : sides[i];
    ahead[i] = side > 0 || (side == 0 && keys[i] >= 0.0);
  }
  return ahead;
}

double crossing_free_target(const PairStart& start, bool ahead, double slot_rad) {
  const double s = wrap_to_two_pi(slot_rad);
  const double t = ahead ? s : s - astro::constants::kTwoPi;
  return start.theta_rad + (t - wrap_to_pi(start.theta_rad));
}

std::vector<std::size_t> forward_row_order(const std::vector<double>& keys, const std::vector<bool>& ahead) {
  if (ahead.size() != keys.size()) throw InvalidArgument("forward_row_order: sides and keys differ in size");
  std::vector<std::size_t> order(keys.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Ahead before behind; within each, increasing key; ties by index (deterministic).
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (ahead[a] != ahead[b]) return static_cast<bool>(ahead[a]);
    return keys[a] < keys[b];
  });
  return order;
}

std::vector<std::size_t> forward_slot_order(const std::vector<double>& slots_rad) {
  std::vector<std::size_t> order(slots_rad.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return wrap_to_two_pi(slots_rad[a]) < wrap_to_two_pi(slots_rad[b]);
  });
  return order;
}

namespace {

/// One pass of the order-preserving dynamic programme: rows in row_order, columns in col_order, the value of a
/// partial assignment combined by `combine` (max for the bottleneck, + for the sum), entries above `cap` excluded.
/// Returns the columns of the rows (empty when infeasible).
template <class Combine>
std::vector<std::size_t> order_preserving_pass(const CostMatrix& costs, const std::vector<std::size_t>& row_order,
                                               const std::vector<std::size_t>& col_order, double cap,
                                               Combine combine) {
  const std::size_t q = costs.rows, m = costs.cols;
  // f[r][c]: the best value of rows 0..r with row r at column c (positions in the orders); from: row r-1's column.
  std::vector<std::vector<double>> f(q, std::vector<double>(m, kInf));
  std::vector<std::vector<std::size_t>> from(q, std::vector<std::size_t>(m, m));
  for (std::size_t r = 0; r < q; ++r) {
    double best_before = r == 0 ? 0.0 : kInf;  // prefix minimum of f[r-1][0..c-1]
    std::size_t best_col = m;
    for (std::size_t c = 0; c < m; ++c) {
      if (r > 0 && c > 0 && f[r - 1][c - 1] < best_before) {
        best_before = f[r - 1][c - 1];
        best_col = c - 1;
      }
      const double cost = costs.at(row_order[r], col_order[c]);
      if (!std::isfinite(best_before) || !std::isfinite(cost) || cost > cap) continue;
      f[r][c] = combine(best_before, cost);
      from[r][c] = best_col;
    }
  }
  std::size_t c = m;
  for (std::size_t k = 0; k < m; ++k) {
    if (std::isfinite(f[q - 1][k]) && (c == m || f[q - 1][k] < f[q - 1][c])) c = k;
  }
  if (c == m) return {};
  std::vector<std::size_t> col_of_row(q, m);
  for (std::size_t r = q; r-- > 0;) {
    col_of_row[row_order[r]] = col_order[c];
    c = from[r][c];
  }
  return col_of_row;
}

}  // namespace

AssignmentSolution solve_order_preserving_bottleneck(const CostMatrix& costs, const std::vector<std::size_t>& row_order,
                                                     const std::vector<std::size_t>& col_order) {
  check_permutation(row_order, costs.rows, "row_order");
  check_permutation(col_order, costs.cols, "col_order");
  AssignmentSolution out;
  if (costs.rows == 0) {
    out.feasible = true;
    return out;
  }
  if (costs.rows > costs.cols) return out;
  // Exact in two passes: the smallest largest cost, then the smallest sum among the assignments within it (one
  // pass on (max, sum) pairs is not: a smaller maximum early can lose to a smaller sum later).
  const auto by_max = order_preserving_pass(costs, row_order, col_order, kInf,
                                            [](double a, double b) { return std::max(a, b); });
  if (by_max.empty()) return out;
  const double bottleneck = sorted_assignment_costs(costs, by_max).front();
  out.col_of_row = order_preserving_pass(costs, row_order, col_order, bottleneck,
                                         [](double a, double b) { return a + b; });
  out.feasible = true;
  out.sorted_costs = sorted_assignment_costs(costs, out.col_of_row);
  return out;
}

CostMatrix crossing_free_cost_matrix(const std::vector<PairStart>& satellites, const std::vector<bool>& ahead,
                                     const std::vector<AuthorityProfile>& satellite_authority,
                                     const AuthorityProfile& reference_authority, const std::vector<double>& slots_rad,
                                     FlipFlopMethod method, std::vector<FlipFlopSolution>* solutions) {
  if (ahead.size() != satellites.size() || satellite_authority.size() != satellites.size()) {
    throw InvalidArgument("crossing-free cost matrix: " + std::to_string(satellites.size()) + " satellites, " +
                          std::to_string(ahead.size()) + " sides, " + std::to_string(satellite_authority.size()) +
                          " authority profiles");
  }
  CostMatrix costs;
  costs.rows = satellites.size();
  costs.cols = slots_rad.size();
  costs.values.assign(costs.rows * costs.cols, kInf);
  if (solutions) solutions->assign(costs.values.size(), FlipFlopSolution{});
  astro::parallel_for(satellites.size(), [&](std::size_t i) {
    for (std::size_t j = 0; j < slots_rad.size(); ++j) {
      const FlipFlopProblem p{satellites[i].theta_rad, satellites[i].theta_dot_rad_s,
                              crossing_free_target(satellites[i], ahead[i], slots_rad[j]), 0.0};
      FlipFlopSolution s = solve_flip_flop(p, satellite_authority[i], reference_authority, method);
      s.theta_target_rad = p.theta_target_rad;
      s.offset_turns = static_cast<int>(std::lround((p.theta_target_rad - slots_rad[j]) / astro::constants::kTwoPi));
      costs.values[i * costs.cols + j] = s.status == FlipFlopStatus::kSolved ? s.total_s : kInf;
      if (solutions) (*solutions)[i * costs.cols + j] = s;
    }
  });
  return costs;
}

std::optional<std::string> best_crossing_free_reference(const std::vector<FleetMember>& fleet,
                                                        const std::vector<double>& slots_rad, double lookahead_s,
                                                        FlipFlopMethod method) {
  std::optional<std::string> best;
  Value best_value;
  std::size_t best_ambiguous = 0;
  for (const auto& ref : fleet) {
    std::vector<PairStart> starts;
    std::vector<AuthorityProfile> profiles;
    std::size_t ambiguous = 0;
    for (const auto& s : fleet) {
      if (&s == &ref) continue;
      starts.push_back({wrap_to_two_pi(s.theta_rad - ref.theta_rad), s.theta_dot_rad_s - ref.theta_dot_rad_s});
      profiles.push_back(s.authority);
      const double key = wrap_to_pi(starts.back().theta_rad) + starts.back().theta_dot_rad_s * lookahead_s;
      const double sigma = std::hypot(s.theta_dot_sigma_rad_s, ref.theta_dot_sigma_rad_s) * lookahead_s;
      if (std::abs(key) < 2.0 * sigma) ++ambiguous;
    }
    if (starts.size() > slots_rad.size()) {
      throw InvalidArgument("best_crossing_free_reference: " + std::to_string(starts.size()) +
                            " satellites for " + std::to_string(slots_rad.size()) + " slots");
    }
    const std::vector<double> keys = along_track_keys(starts, lookahead_s);
    const std::vector<bool> ahead = ahead_of_reference(keys, {});
    const CostMatrix costs = crossing_free_cost_matrix(starts, ahead, profiles, ref.authority, slots_rad, method);
    const AssignmentSolution a =
        solve_order_preserving_bottleneck(costs, forward_row_order(keys, ahead), forward_slot_order(slots_rad));
    if (!a.feasible) continue;
    Value v{a.max_cost(), 0.0};
    for (double x : a.sorted_costs) v.sum += x;
    if (!best || ambiguous < best_ambiguous || (ambiguous == best_ambiguous && v < best_value)) {
      best = ref.id;
      best_value = v;
      best_ambiguous = ambiguous;
    }
  }
  return best;
}

}  // namespace dragfleet::allocator
