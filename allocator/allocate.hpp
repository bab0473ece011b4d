#pragma once
// Slot allocation of a fleet (Foster et al., Planet, "Slot Allocator"): phasing-time matrix from flip-flop
// solutions, then the assignment of satellites to slots that minimises the largest phasing time, the
// next-largest on ties, and so on (Algorithm 2's objective). Pure function: no parsing, no I/O, no clock (the
// caller times it). The `dragfleet allocate` CLI and the service are thin adapters over allocate().
//
// Sign convention (estimator/relative_angle.hpp): theta is ahead of the reference; theta_ddot > 0 is the
// authority of a satellite in high drag relative to a low-drag partner (Planet Eq. 5), so the pair's relative
// acceleration is +theta_ddot_sat when the satellite high-drags and -theta_ddot_ref when the reference does.
//
// Methods: kExact (default): certified lexicographic bottleneck optimum (allocator/bottleneck_assignment.hpp).
// kSimulatedAnnealing: Algorithm 2 as published, Eq. 7, k_max and t0 options, seed logged in the result.
// Hysteresis: with a previous assignment covering every satellite, it is kept unless the new optimum lowers the
// largest phasing time by more than max(min_relative_improvement * previous max, min_absolute_improvement_s).
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "allocator/annealing_assignment.hpp"
#include "allocator/crossing_free_assignment.hpp"
#include "allocator/flip_flop.hpp"
#include "allocator/phasing_time_matrix.hpp"
#include "astro/core/errors.hpp"  // InvalidArgument, thrown for broken contracts

namespace dragfleet::allocator {

/// One non-reference satellite. Authority: the constant theta_ddot_rad_s2 (> 0), or, when
/// theta_ddot_profile_rad_s2 is not empty, that step-wise profile (step AllocationProblem::profile_step_s, entries
/// >= 0, not all zero, last value held).
struct AllocationSatellite {
  std::string id;
  double theta_rad = 0.0;        //!< ahead of the reference [rad]
  double theta_dot_rad_s = 0.0;  //!< [rad/s]
  double theta_ddot_rad_s2 = 0.0;
  std::vector<double> theta_ddot_profile_rad_s2;
  /// AllocationOptions::crossing_free: the side of the reference its slot is on, +1 ahead, -1 behind, 0 from its
  /// order key (allocator/crossing_free_assignment.hpp, ahead_of_reference).
  int crossing_free_side = 0;
};

/// The reference (theta = theta_dot = 0 by definition) and its own high-drag authority.
struct AllocationReference {
  std::string id;
  double theta_ddot_rad_s2 = 0.0;
  std::vector<double> theta_ddot_profile_rad_s2;
};

struct AllocationProblem {
  std::vector<AllocationSatellite> satellites;
  AllocationReference reference;
  std::vector<double> slots_rad;       //!< slot vector (allocator/slot_vector.hpp), size >= satellites
  double profile_step_s = 86400.0;     //!< step of the authority profiles [s]
};

enum class AllocationMethod { kExact, kSimulatedAnnealing };

struct PreviousAssignment {
  std::string satellite_id;
  std::size_t slot_index = 0;
};

struct HysteresisOptions {
  std::vector<PreviousAssignment> previous;  //!< empty: no hysteresis
  double min_relative_improvement = 0.05;    //!< e.g. 5 % of the previous largest phasing time
  double min_absolute_improvement_s = 0.0;   //!< e.g. 0.5 day = 43200 s
};

struct AllocationOptions {
  AllocationMethod method = AllocationMethod::kExact;
  AnnealingOptions annealing;                        //!< k_max, t0 (Planet: 1e6, 100 days)
  FlipFlopMethod flip_flop = FlipFlopMethod::kAuto;  //!< closed form for constant authorities
  int offset_neighbours = 1;                         //!< 2 pi offsets tried on each side of the rest angle
  /// 0 (Planet): the cost of a pair is its flip-flop time. > 0: a flip-flop is charged w x its reference phase on
  /// top, and drifting then braking with the satellite's own authority is allowed (allocator/phasing_time_matrix.hpp,
  /// PairCosting). The assignment's reported times are then the manoeuvres' own times; the costs are in
  /// sorted_phasing_times_s / new_max_phasing_time_s.
  double reference_time_weight = 0.0;
  /// Crossing-free (allocator/crossing_free_assignment.hpp): the satellites keep their along-track order (keys
  /// wrapped theta + theta_dot x crossing_free_lookahead_s), each slot reached without passing the reference; the
  /// best order-preserving assignment of the flip-flop times to those targets (method, offsets and
  /// reference_time_weight do not apply). The hysteresis compares on the same costs.
  bool crossing_free = false;
  double crossing_free_lookahead_s = 86400.0;
  HysteresisOptions hysteresis;
};

enum class AllocationStatus {
  kAssigned,      //!< the new assignment of `method`
  kKeptPrevious,  //!< hysteresis kept the previous assignment
  kInfeasible,    //!< some satellite can reach no free slot (vanishing authority): no complete assignment
};

struct SlotAssignment {
  std::string satellite_id;
  std::size_t slot_index = 0;
  double slot_rad = 0.0;
  double target_theta_rad = 0.0;  //!< slot + 2 pi * flip_flop.offset_turns, continuous with theta_rad
  double phasing_time_s = 0.0;
  FlipFlopSolution flip_flop;     //!< order, t_first_s, t_second_s, offset_turns
};

struct AllocationResult {
  AllocationStatus status = AllocationStatus::kInfeasible;
  AllocationMethod method = AllocationMethod::kExact;
  std::vector<SlotAssignment> assignments;  //!< in the order of problem.satellites
  double max_phasing_time_s = 0.0;
  std::vector<double> sorted_phasing_times_s;  //!< decreasing
  bool certified_optimal = false;              //!< true for kExact (the lexicographic optimum)
  std::uint64_t seed = 0;                      //!< SA: seed of the run (replay with std::mt19937_64(seed))
  std::uint64_t sa_iterations = 0;
  std::uint64_t sa_accepted = 0;
  // Hysteresis report.
  bool previous_complete = false;       //!< the previous assignment covered every satellite
  double previous_max_phasing_time_s = 0.0;
  double new_max_phasing_time_s = 0.0;  //!< the optimum of `method` before the hysteresis decision
};

/// Validates the problem (InvalidArgument naming the field: duplicate or empty ids, fewer slots than satellites,
/// non-finite angles or rates, zero/negative/NaN authority, duplicate slots, bad options or previous slots).
void validate(const AllocationProblem& problem, const AllocationOptions& options);

/// The phasing-time matrix of the problem (validated).
PhasingTimeMatrix phasing_time_matrix(const AllocationProblem& problem, const AllocationOptions& options);

/// Allocation. The generator is used only by kSimulatedAnnealing (one draw: the seed of the run).
AllocationResult allocate(const AllocationProblem& problem, const AllocationOptions& options, std::mt19937_64& rng);

}  // namespace dragfleet::allocator
