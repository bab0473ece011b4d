#pragma once
// Phasing-time matrix: the flip-flop time of every satellite to every slot, minimised over the neighbouring
// 2 pi offsets of the slot (Foster et al., Planet, "Optimizer": "one also solves for which 2 pi offset to use by
// trying several neighboring 2 pi multiples and selecting the one with lowest phasing time").
// Entry (i, j) is +infinity when satellite i cannot reach slot j (authority that vanishes for good).
#include <cstddef>
#include <vector>

#include "allocator/authority_profile.hpp"
#include "allocator/bottleneck_assignment.hpp"
#include "allocator/flip_flop.hpp"

namespace dragfleet::allocator {

/// Initial relative state of one satellite [rad, rad/s] (ahead of the reference).
struct PairStart {
  double theta_rad = 0.0;
  double theta_dot_rad_s = 0.0;
};

struct PhasingTimeMatrix {
  CostMatrix times_s;             //!< phasing time [s] per (satellite, slot)
  std::vector<int> offset_turns;  //!< the best 2 pi offset per (satellite, slot), row-major
};

/// How a pair is costed for the assignment. reference_time_weight = 0 (Planet): the flip-flop time. w > 0 (a fleet
/// view of the coupling): a day of reference high drag is paid for by every pair that has to mirror it, so a
/// flip-flop is charged its time + w x its reference phase, and a pair falling behind may instead drift and brake
/// with its own authority (solve_coast_then_brake_to_slot, charged its time); the cheaper of the two is used.
/// With a large w the reference fires only for pairs that cannot do without it (ahead of it, or drifting too
/// slowly to get anywhere): flock3p's bound fell from ~1.2 x to the flip-flop bound (docs/HISTORY.md).
struct PairCosting {
  FlipFlopMethod method = FlipFlopMethod::kAuto;
  int neighbours = 1;
  double reference_time_weight = 0.0;
};

struct PairToSlot {
  FlipFlopSolution solution;  //!< the manoeuvre (flip-flop or coast-then-brake), offset_turns and target set
  double cost_s = 0.0;        //!< its assignment cost [s] (= solution.total_s when reference_time_weight = 0)
};

PairToSlot solve_pair_to_slot(const PairStart& start, double slot_rad, const AuthorityProfile& sat_authority,
                              const AuthorityProfile& ref_authority, const PairCosting& costing);

/// Builds the matrix with solve_pair_to_slot for every pair (entries: cost_s). Sizes must agree
/// (InvalidArgument).
PhasingTimeMatrix build_phasing_time_matrix(const std::vector<PairStart>& satellites,
                                            const std::vector<AuthorityProfile>& satellite_authority,
                                            const AuthorityProfile& reference_authority,
                                            const std::vector<double>& slots_rad, const PairCosting& costing);

/// Planet's matrix (flip-flop times).
inline PhasingTimeMatrix build_phasing_time_matrix(const std::vector<PairStart>& satellites,
                                                   const std::vector<AuthorityProfile>& satellite_authority,
                                                   const AuthorityProfile& reference_authority,
                                                   const std::vector<double>& slots_rad,
                                                   FlipFlopMethod method = FlipFlopMethod::kAuto, int neighbours = 1) {
  return build_phasing_time_matrix(satellites, satellite_authority, reference_authority, slots_rad,
                                   PairCosting{method, neighbours, 0.0});
}

}  // namespace dragfleet::allocator
