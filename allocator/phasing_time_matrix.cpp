#include "allocator/phasing_time_matrix.hpp"

#include <cmath>
#include <string>

#include "astro/core/errors.hpp"
#include "astro/core/parallel_for.hpp"

namespace dragfleet::allocator {

PairToSlot solve_pair_to_slot(const PairStart& start, double slot_rad, const AuthorityProfile& sat_authority,
                              const AuthorityProfile& ref_authority, const PairCosting& costing) {
  if (!(costing.reference_time_weight >= 0.0) || std::isnan(costing.reference_time_weight)) {
    throw InvalidArgument("reference_time_weight = " + std::to_string(costing.reference_time_weight) +
                          " must be >= 0");
  }
  PairToSlot out;
  out.solution = solve_flip_flop_to_slot(start.theta_rad, start.theta_dot_rad_s, slot_rad, sat_authority,
                                         ref_authority, costing.method, costing.neighbours);
  out.cost_s = out.solution.total_s;
  if (costing.reference_time_weight == 0.0) {
    return out;
  }
  const FlipFlopSolution& ff = out.solution;
  const double ref_phase_s = ff.status != FlipFlopStatus::kSolved              ? 0.0
                             : ff.order == FlipFlopOrder::kReferenceFirst ? ff.t_first_s
                                                                            : ff.t_second_s;
  if (ref_phase_s > 0.0) {
    out.cost_s += costing.reference_time_weight * ref_phase_s;
  }
  const FlipFlopSolution own =
      solve_coast_then_brake_to_slot(start.theta_rad, start.theta_dot_rad_s, slot_rad, sat_authority);
  if (own.status == FlipFlopStatus::kSolved && own.total_s < out.cost_s) {
    out.solution = own;
    out.cost_s = own.total_s;
  }
  return out;
}

PhasingTimeMatrix build_phasing_time_matrix(const std::vector<PairStart>& satellites,
                                            const std::vector<AuthorityProfile>& satellite_authority,
                                            const AuthorityProfile& reference_authority,
                                            const std::vector<double>& slots_rad, const PairCosting& costing) {
  if (satellite_authority.size() != satellites.size()) {
    throw InvalidArgument("phasing-time matrix: " + std::to_string(satellite_authority.size()) +
                          " authority profiles for " + std::to_string(satellites.size()) + " satellites");
  }
  PhasingTimeMatrix out;
  out.times_s.rows = satellites.size();
  out.times_s.cols = slots_rad.size();
  out.times_s.values.resize(satellites.size() * slots_rad.size());
  out.offset_turns.resize(out.times_s.values.size());
  // Every entry is its own pair problem: the rows on up to two threads, each writing only its own entries, so the
  // matrix does not depend on the interleaving (88 x 88 line searches are the allocator's cost; flock3p).
  astro::parallel_for(satellites.size(), [&](std::size_t i) {
    for (std::size_t j = 0; j < slots_rad.size(); ++j) {
      const PairToSlot s =
          solve_pair_to_slot(satellites[i], slots_rad[j], satellite_authority[i], reference_authority, costing);
      out.times_s.values[i * slots_rad.size() + j] = s.cost_s;
      out.offset_turns[i * slots_rad.size() + j] = s.solution.offset_turns;
    }
  });
  return out;
}

}  // namespace dragfleet::allocator
