#include "allocator/allocate.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <unordered_map>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::allocator {

namespace {

std::string sat_field(std::size_t i, const char* name) {
  return "satellites[" + std::to_string(i) + "]." + name;
}

void check_authority(double scalar, const std::vector<double>& profile, const std::string& prefix) {
  if (profile.empty()) {
    if (!std::isfinite(scalar) || scalar <= 0.0) {
      throw InvalidArgument(prefix + ".theta_ddot_rad_s2 = " + std::to_string(scalar) +
                            " must be finite and > 0 (no control authority)");
    }
    return;
  }
  bool any_positive = false;
  for (std::size_t k = 0; k < profile.size(); ++k) {
    if (!std::isfinite(profile[k]) || profile[k] < 0.0) {
      throw InvalidArgument(prefix + ".theta_ddot_profile_rad_s2[" + std::to_string(k) + "] = " +
                            std::to_string(profile[k]) + " must be finite and >= 0");
    }
    any_positive = any_positive || profile[k] > 0.0;
  }
  if (!any_positive) {
    throw InvalidArgument(prefix + ".theta_ddot_profile_rad_s2 is zero everywhere (no control authority)");
  }
}

AuthorityProfile make_profile(double scalar, const std::vector<double>& profile, double step_s, const char* field) {
  return profile.empty() ? AuthorityProfile::constant(scalar) : AuthorityProfile(step_s, profile, field);
}

}  // namespace

void validate(const AllocationProblem& problem, const AllocationOptions& options) {
  const auto& sats = problem.satellites;
  if (problem.reference.id.empty()) {
    throw InvalidArgument("reference.id is empty");
  }
  check_authority(problem.reference.theta_ddot_rad_s2, problem.reference.theta_ddot_profile_rad_s2, "reference");
  if (!(options.reference_time_weight >= 0.0) || !std::isfinite(options.reference_time_weight)) {
    throw InvalidArgument("reference_time_weight = " + std::to_string(options.reference_time_weight) +
                          " must be finite and >= 0");
  }
  std::set<std::string> ids;
  bool any_profile = !problem.reference.theta_ddot_profile_rad_s2.empty();
  for (std::size_t i = 0; i < sats.size(); ++i) {
    const auto& s = sats[i];
    if (s.id.empty()) {
      throw InvalidArgument(sat_field(i, "id") + " is empty");
    }
    if (s.id == problem.reference.id) {
      throw InvalidArgument(sat_field(i, "id") + " = \"" + s.id + "\" is the reference's id");
    }
    if (!ids.insert(s.id).second) {
      throw InvalidArgument(sat_field(i, "id") + " = \"" + s.id + "\" is a duplicate satellite id");
    }
    if (!std::isfinite(s.theta_rad)) {
      throw InvalidArgument(sat_field(i, "theta_rad") + " = " + std::to_string(s.theta_rad) + " is not finite");
    }
    if (!std::isfinite(s.theta_dot_rad_s)) {
      throw InvalidArgument(sat_field(i, "theta_dot_rad_s") + " = " + std::to_string(s.theta_dot_rad_s) +
                            " is not finite");
    }
    check_authority(s.theta_ddot_rad_s2, s.theta_ddot_profile_rad_s2, "satellites[" + std::to_string(i) + "]");
    any_profile = any_profile || !s.theta_ddot_profile_rad_s2.empty();
  }
  if (problem.slots_rad.size() < sats.size()) {
    throw InvalidArgument("slots_rad has " + std::to_string(problem.slots_rad.size()) + " slots, fewer than the " +
                          std::to_string(sats.size()) + " satellites");
  }
  std::vector<std::pair<double, std::size_t>> wrapped;
  for (std::size_t j = 0; j < problem.slots_rad.size(); ++j) {
    const double v = problem.slots_rad[j];
    if (!std::isfinite(v)) {
      throw InvalidArgument("slots_rad[" + std::to_string(j) + "] = " + std::to_string(v) + " is not finite");
    }
    double w = std::fmod(v, astro::constants::kTwoPi);
    if (w < 0.0) {
      w += astro::constants::kTwoPi;
    }
    wrapped.emplace_back(w, j);
  }
  std::sort(wrapped.begin(), wrapped.end());
  for (std::size_t k = 1; k < wrapped.size(); ++k) {
    if (wrapped[k].first - wrapped[k - 1].first < 1e-9) {
      throw InvalidArgument("slots_rad[" + std::to_string(wrapped[k].second) + "] duplicates slots_rad[" +
                            std::to_string(wrapped[k - 1].second) + "]");
    }
  }
  if (any_profile && (!std::isfinite(problem.profile_step_s) || problem.profile_step_s <= 0.0)) {
    throw InvalidArgument("profile_step_s = " + std::to_string(problem.profile_step_s) + " must be > 0");
  }
  if (options.offset_neighbours < 0 || options.offset_neighbours > 1000) {
    throw InvalidArgument("offset_neighbours = " + std::to_string(options.offset_neighbours) +
                          " must be in [0, 1000]");
  }
  if (!std::isfinite(options.crossing_free_lookahead_s) || options.crossing_free_lookahead_s < 0.0) {
    throw InvalidArgument("crossing_free_lookahead_s = " + std::to_string(options.crossing_free_lookahead_s) +
                          " must be finite and >= 0");
  }
  const auto& h = options.hysteresis;
  if (!(h.min_relative_improvement >= 0.0) || !std::isfinite(h.min_relative_improvement)) {
    throw InvalidArgument("hysteresis.min_relative_improvement = " + std::to_string(h.min_relative_improvement) +
                          " must be finite and >= 0");
  }
  if (!(h.min_absolute_improvement_s >= 0.0) || !std::isfinite(h.min_absolute_improvement_s)) {
    throw InvalidArgument("hysteresis.min_absolute_improvement_s = " + std::to_string(h.min_absolute_improvement_s) +
                          " must be finite and >= 0");
  }
  std::set<std::size_t> used;
  std::set<std::string> prev_ids;
  for (std::size_t k = 0; k < h.previous.size(); ++k) {
    if (h.previous[k].slot_index >= problem.slots_rad.size()) {
      throw InvalidArgument("hysteresis.previous[" + std::to_string(k) + "].slot_index = " +
                            std::to_string(h.previous[k].slot_index) + " is out of range (" +
                            std::to_string(problem.slots_rad.size()) + " slots)");
    }
    if (!used.insert(h.previous[k].slot_index).second) {
      throw InvalidArgument("hysteresis.previous[" + std::to_string(k) + "].slot_index = " +
                            std::to_string(h.previous[k].slot_index) + " is used twice");
    }
    if (!prev_ids.insert(h.previous[k].satellite_id).second) {
      throw InvalidArgument("hysteresis.previous[" + std::to_string(k) + "].satellite_id = \"" +
                            h.previous[k].satellite_id + "\" appears twice");
    }
  }
  if (options.method == AllocationMethod::kSimulatedAnnealing) {
    if (!(options.annealing.t0 > 0.0) || !std::isfinite(options.annealing.t0)) {
      throw InvalidArgument("annealing.t0 = " + std::to_string(options.annealing.t0) + " must be finite and > 0");
    }
    if (!(options.annealing.cost_unit > 0.0) || !std::isfinite(options.annealing.cost_unit)) {
      throw InvalidArgument("annealing.cost_unit = " + std::to_string(options.annealing.cost_unit) + " must be > 0");
    }
  }
}

namespace {
PairCosting costing_of(const AllocationOptions& options) {
  return {options.flip_flop, options.offset_neighbours, options.reference_time_weight};
}
}  // namespace

namespace {
std::vector<PairStart> pair_starts(const AllocationProblem& problem) {
  std::vector<PairStart> starts;
  starts.reserve(problem.satellites.size());
  for (const auto& s : problem.satellites) starts.push_back({s.theta_rad, s.theta_dot_rad_s});
  return starts;
}

std::vector<AuthorityProfile> satellite_profiles(const AllocationProblem& problem) {
  std::vector<AuthorityProfile> profiles;
  profiles.reserve(problem.satellites.size());
  for (const auto& s : problem.satellites) {
    profiles.push_back(make_profile(s.theta_ddot_rad_s2, s.theta_ddot_profile_rad_s2, problem.profile_step_s,
                                    "satellites[].theta_ddot_profile_rad_s2"));
  }
  return profiles;
}

AuthorityProfile reference_profile(const AllocationProblem& problem) {
  return make_profile(problem.reference.theta_ddot_rad_s2, problem.reference.theta_ddot_profile_rad_s2,
                      problem.profile_step_s, "reference.theta_ddot_profile_rad_s2");
}
}  // namespace

PhasingTimeMatrix phasing_time_matrix(const AllocationProblem& problem, const AllocationOptions& options) {
  validate(problem, options);
  return build_phasing_time_matrix(pair_starts(problem), satellite_profiles(problem), reference_profile(problem),
                                   problem.slots_rad, costing_of(options));
}

AllocationResult allocate(const AllocationProblem& problem, const AllocationOptions& options, std::mt19937_64& rng) {
  validate(problem, options);
  const std::vector<PairStart> starts = pair_starts(problem);
  const std::vector<AuthorityProfile> profiles = satellite_profiles(problem);
  const AuthorityProfile ref = reference_profile(problem);
  // Crossing-free: the solutions of every (satellite, slot) are kept for the report (their targets are forced).
  std::vector<double> keys;
  std::vector<bool> ahead;
  std::vector<FlipFlopSolution> forced;
  CostMatrix costs;
  if (options.crossing_free) {
    keys = along_track_keys(starts, options.crossing_free_lookahead_s);
    std::vector<int> sides;
    for (const auto& s : problem.satellites) sides.push_back(s.crossing_free_side);
    ahead = ahead_of_reference(keys, sides);
    costs = crossing_free_cost_matrix(starts, ahead, profiles, ref, problem.slots_rad, options.flip_flop, &forced);
  } else {
    costs = build_phasing_time_matrix(starts, profiles, ref, problem.slots_rad, costing_of(options)).times_s;
  }
  AllocationResult out;
  out.method = options.method;

  AssignmentSolution solution;
  if (options.crossing_free) {
    solution = solve_order_preserving_bottleneck(costs, forward_row_order(keys, ahead), forward_slot_order(problem.slots_rad));
  } else if (options.method == AllocationMethod::kExact) {
    solution = solve_lexicographic_bottleneck(costs);
    out.certified_optimal = solution.feasible;
  } else {
    const AnnealingResult sa = anneal_assignment(costs, options.annealing, rng);
    solution = sa.solution;
    out.seed = sa.seed;
    out.sa_iterations = sa.iterations;
    out.sa_accepted = sa.accepted;
  }
  if (!solution.feasible) {
    out.status = AllocationStatus::kInfeasible;
    return out;
  }
  out.status = AllocationStatus::kAssigned;
  out.new_max_phasing_time_s = solution.max_cost();

  // Hysteresis.
  const auto& h = options.hysteresis;
  if (!h.previous.empty()) {
    std::unordered_map<std::string, std::size_t> prev;
    for (const auto& p : h.previous) {
      prev.emplace(p.satellite_id, p.slot_index);
    }
    std::vector<std::size_t> prev_cols;
    for (const auto& s : problem.satellites) {
      const auto it = prev.find(s.id);
      if (it == prev.end()) {
        break;
      }
      prev_cols.push_back(it->second);
    }
    out.previous_complete = prev_cols.size() == problem.satellites.size();
    if (out.previous_complete) {
      const std::vector<double> prev_sorted = sorted_assignment_costs(costs, prev_cols);
      out.previous_max_phasing_time_s = prev_sorted.empty() ? 0.0 : prev_sorted.front();
      const double improvement = out.previous_max_phasing_time_s - out.new_max_phasing_time_s;
      const double threshold =
          std::max(h.min_relative_improvement * out.previous_max_phasing_time_s, h.min_absolute_improvement_s);
      if (std::isfinite(out.previous_max_phasing_time_s) && improvement <= threshold) {
        solution.col_of_row = prev_cols;
        solution.sorted_costs = prev_sorted;
        out.status = AllocationStatus::kKeptPrevious;
        out.certified_optimal = false;
      }
    }
  }

  // Report: the full flip-flop solution of each assigned pair (recomputed, or the crossing-free one kept).
  out.assignments.reserve(problem.satellites.size());
  for (std::size_t i = 0; i < problem.satellites.size(); ++i) {
    const auto& s = problem.satellites[i];
    const std::size_t j = solution.col_of_row[i];
    const FlipFlopSolution ff =
        options.crossing_free
            ? forced[i * problem.slots_rad.size() + j]
            : solve_pair_to_slot(starts[i], problem.slots_rad[j], profiles[i], ref, costing_of(options)).solution;
    SlotAssignment a;
    a.satellite_id = s.id;
    a.slot_index = j;
    a.slot_rad = problem.slots_rad[j];
    a.target_theta_rad = ff.theta_target_rad;
    a.phasing_time_s = ff.total_s;
    a.flip_flop = ff;
    out.assignments.push_back(std::move(a));
  }
  out.sorted_phasing_times_s = solution.sorted_costs;
  out.max_phasing_time_s = solution.max_cost();
  return out;
}

}  // namespace dragfleet::allocator
