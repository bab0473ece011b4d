#pragma once
// Crossing-free slot assignment (issue 24: close approaches between fleet members). Two satellites of one fleet
// that pass each other along-track while phasing do so at the radial separation their drift-rate difference
// implies (Delta a = -(2/3) a Delta theta_dot / n: 0.15 deg/day at 510 km is ~120 m), far below a 1 km screening
// threshold. For no satellite to pass another, nor the reference, the assignment must keep the fleet's along-track
// order: the satellites, read forward from the reference around the orbit, take the slots in the same order, each
// reaching its slot without going round past the reference. That is necessary, not sufficient: a satellite with a
// weaker brake that has to start braking before a neighbour bound for a nearer slot is overtaken on the way (the
// flip-flops are per pair); the switching-feedback law's keep_order guard (command_gen/switching_feedback.hpp)
// keeps the order in flight.
//
// The order is that of the keys x + theta_dot * lookahead, x the angle ahead of the reference wrapped to
// (-pi, pi]: a deployment cluster, all at x ~ 0, is ordered by drift rate (the order the satellites take within
// hours, once more than ~1 km apart), a spread fleet by its positions. A satellite with key >= 0 is ahead: its
// target is the slot s in (0, 2 pi) reached forward (target x = s); key < 0, behind: s - 2 pi, reached backward.
// Read forward from the reference the order is then: keys >= 0 increasing, then keys < 0 increasing; the slots
// sorted in [0, 2 pi) are filled in that order (an order-preserving injection when there are spare slots).
//
// With the reference fixed and no spare slot there is exactly one such assignment; the choice left is the
// reference (best_crossing_free_reference). The optimum over order-preserving injections minimises the largest
// phasing time, then their sum (dynamic programming over rows x slots).
//
// Pure; no I/O.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "allocator/authority_profile.hpp"
#include "allocator/bottleneck_assignment.hpp"
#include "allocator/flip_flop.hpp"
#include "allocator/phasing_time_matrix.hpp"
#include "astro/core/constants.hpp"

namespace dragfleet::allocator {

/// The order keys: wrap_to_pi(theta) + theta_dot * lookahead_s [rad].
std::vector<double> along_track_keys(const std::vector<PairStart>& satellites, double lookahead_s);

/// Which side of the reference each satellite takes its slot on: sides[i] > 0 ahead, < 0 behind, for a key
/// within kSideHoldBandRad of the reference; otherwise (or with sides[i] = 0, or `sides` empty) by the key's
/// sign. A campaign keeps each satellite's side near the reference: the key of a satellite drifting with the
/// reference sits in the OD noise about zero, and a side taken from it anew each cycle would send that satellite
/// round the orbit the other way (a whole turn between the two targets). On the far half of the orbit the key's
/// sign is the geometry (a satellite passing 180 deg ahead is the nearest one behind the other way round).
inline constexpr double kSideHoldBandRad = 0.5 * astro::constants::kPi;
std::vector<bool> ahead_of_reference(const std::vector<double>& keys, const std::vector<int>& sides);

/// The crossing-free target of a satellite at `slot_rad`, continuous with start.theta_rad (which may be wrapped to
/// [0, 2 pi)): theta + (t - x) with t = slot in (0, 2 pi) ahead of the reference, slot - 2 pi behind it.
double crossing_free_target(const PairStart& start, bool ahead, double slot_rad);

/// Row order (forward from the reference: the satellites ahead by increasing key, then those behind by increasing
/// key) and column order (slots by their angle in [0, 2 pi)).
std::vector<std::size_t> forward_row_order(const std::vector<double>& keys, const std::vector<bool>& ahead);
std::vector<std::size_t> forward_slot_order(const std::vector<double>& slots_rad);

/// The best order-preserving injection of the rows, taken in `row_order`, into the columns, taken in `col_order`:
/// smallest largest cost, then smallest sum. Infeasible (feasible = false) when every injection meets an infinite
/// cost or rows > cols. InvalidArgument when an order is not a permutation of its range.
AssignmentSolution solve_order_preserving_bottleneck(const CostMatrix& costs, const std::vector<std::size_t>& row_order,
                                                     const std::vector<std::size_t>& col_order);

/// Cost matrix of the crossing-free targets: entry (i, j) is the flip-flop time of satellite i to
/// crossing_free_target(i, ahead[i], slot j) (+inf when unreachable); `solutions` (if not null) receives the
/// solutions, row-major.
CostMatrix crossing_free_cost_matrix(const std::vector<PairStart>& satellites, const std::vector<bool>& ahead,
                                     const std::vector<AuthorityProfile>& satellite_authority,
                                     const AuthorityProfile& reference_authority, const std::vector<double>& slots_rad,
                                     FlipFlopMethod method, std::vector<FlipFlopSolution>* solutions = nullptr);

/// A fleet seen from one satellite as the reference: its own id and the others' states relative to it.
struct FleetMember {
  std::string id;
  double theta_rad = 0.0;          //!< ahead of some common reference [rad]
  double theta_dot_rad_s = 0.0;    //!< [rad/s]
  AuthorityProfile authority = AuthorityProfile::constant(1.0);  //!< its high-drag authority (as either partner)
  double theta_dot_sigma_rad_s = 0.0;  //!< 1-sigma of its theta_dot (the OD noise's), for the side's ambiguity
};

/// The reference for the crossing-free assignment: for each member as the reference, the others' states relative
/// to it and the crossing-free optimum of their flip-flop times to `slots_rad`. A member is ranked first by how
/// many others have a key within two sigma of zero (sqrt(sigma_i^2 + sigma_ref^2) x lookahead: their side of the
/// reference is the OD noise's, and a satellite sent to the wrong side passes the reference once it has drifted
/// away from it - a deployment cluster's first days), then by the smallest largest time, then sum, then its place
/// in `fleet`. nullopt when no member gives a feasible assignment.
std::optional<std::string> best_crossing_free_reference(const std::vector<FleetMember>& fleet,
                                                        const std::vector<double>& slots_rad, double lookahead_s,
                                                        FlipFlopMethod method = FlipFlopMethod::kAuto);

}  // namespace dragfleet::allocator
