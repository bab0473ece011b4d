#pragma once
// Time-optimal two-satellite phasing, the "flip-flop" of Foster et al. (Planet), Fig. 7, Algorithm 1, Appendix B.
//
// Sign convention (estimator/relative_angle.hpp): theta is the satellite's angle AHEAD of the reference [rad].
// When the satellite high-drags (reference low) the pair's relative acceleration is +a_sat(t) > 0; when the
// reference high-drags (satellite low) it is -a_ref(t) < 0 (Planet Eq. 6b). A flip-flop has two phases: one of the
// two high-drags for t_first (Delta t_A), then the other for t_second (Delta t_B), ending at
// (theta_target, theta_dot_target). The order says who goes first:
//   kSatelliteFirst: theta_ddot_A = +a_sat, theta_ddot_B = -a_ref;
//   kReferenceFirst: theta_ddot_A = -a_ref, theta_ddot_B = +a_sat.
// Planet uses one theta_ddot for both; here the satellite's and the reference's authorities may differ
// (Eq. 8-11 hold for any theta_ddot_A, theta_ddot_B of opposite signs).
//
// Two solvers:
//  - closed form (Appendix B, Eq. 8-11), constant authorities: both orders, both roots of Eq. 11, Delta t_B from
//    Eq. 10; of the four couples the one with both durations real and >= 0 is kept (the faster if, on the
//    switching curve, two qualify).
//  - line search (Algorithm 1) for step-wise authority profiles theta_ddot_k: both orders; for each, the end
//    angle after "phase A for t_A, then phase B until theta_dot = theta_dot_target" is monotone in t_A, so the root
//    is bracketed and bisected to ~1e-13 relative. The motion inside a step is integrated exactly (piecewise
//    constant theta_ddot, switching at any sub-step instant), so for a constant profile the two solvers agree to
//    rounding.
// Degenerate cases: already at the target with the target rate -> kAtTarget, zero durations; an authority that is
// never positive in a phase -> kUnreachable. Negative or non-finite inputs -> InvalidArgument.
#include "allocator/authority_profile.hpp"

namespace dragfleet::allocator {

enum class FlipFlopOrder {
  kSatelliteFirst,  //!< the satellite high-drags first (moves ahead first)
  kReferenceFirst,  //!< the reference high-drags first (the satellite falls back first)
  kCoastFirst,      //!< no command for t_first (the pair drifts), then the satellite high-drags for t_second; the
                    //!< reference never fires (solve_coast_then_brake_to_slot)
};

enum class FlipFlopStatus {
  kSolved,       //!< a two-phase (or one-phase) solution was found
  kAtTarget,     //!< already at the target with the target rate: nothing to do
  kUnreachable,  //!< the authority vanishes before the target can be reached
};

enum class FlipFlopMethod {
  kAuto,        //!< closed form when both authorities are constant, line search otherwise
  kClosedForm,  //!< Appendix B; requires constant authorities (InvalidArgument otherwise)
  kLineSearch,  //!< Algorithm 1
};

/// Initial and target relative state of one satellite-reference pair.
struct FlipFlopProblem {
  double theta0_rad = 0.0;
  double theta_dot0_rad_s = 0.0;
  double theta_target_rad = 0.0;
  double theta_dot_target_rad_s = 0.0;
};

struct FlipFlopSolution {
  FlipFlopStatus status = FlipFlopStatus::kUnreachable;
  FlipFlopOrder order = FlipFlopOrder::kSatelliteFirst;
  double t_first_s = 0.0;   //!< Delta t_A [s]
  double t_second_s = 0.0;  //!< Delta t_B [s]
  double total_s = 0.0;     //!< Delta t_phase = Delta t_A + Delta t_B [s]; +inf when unreachable
  int offset_turns = 0;     //!< target = slot + 2 pi offset_turns (set by solve_flip_flop_to_slot)
  double theta_target_rad = 0.0;  //!< the target actually solved for [rad]
  bool extrapolated = false;      //!< the solution runs past the tabulated span of a profile (held value used)
};

/// Appendix B closed form (Eq. 8-11) for constant authorities a_sat, a_ref > 0 [rad/s^2].
FlipFlopSolution solve_flip_flop_closed_form(const FlipFlopProblem& problem, double sat_authority_rad_s2,
                                             double ref_authority_rad_s2);

/// Algorithm 1 line search on the exact motion under step-wise profiles.
FlipFlopSolution solve_flip_flop_line_search(const FlipFlopProblem& problem, const AuthorityProfile& sat_authority,
                                             const AuthorityProfile& ref_authority);

/// Dispatch on `method` (kAuto: closed form iff both profiles are constant).
FlipFlopSolution solve_flip_flop(const FlipFlopProblem& problem, const AuthorityProfile& sat_authority,
                                 const AuthorityProfile& ref_authority, FlipFlopMethod method = FlipFlopMethod::kAuto);

/// Flip-flop to a slot with theta_dot_target = 0, trying the 2 pi multiples of the slot around the angle where the
/// satellite would come to rest if braked at once (Planet: "trying several neighboring 2 pi multiples and
/// selecting the one with lowest phasing time"): offsets m_c - neighbours .. m_c + neighbours. The phasing time
/// grows monotonically with the distance of the target from that rest angle, so neighbours = 1 already brackets
/// the best offset; larger values are a check. The fastest is returned, with offset_turns set.
FlipFlopSolution solve_flip_flop_to_slot(double theta0_rad, double theta_dot0_rad_s, double slot_rad,
                                         const AuthorityProfile& sat_authority, const AuthorityProfile& ref_authority,
                                         FlipFlopMethod method = FlipFlopMethod::kAuto, int neighbours = 1);

/// A pair that falls behind the reference (theta_dot0 < 0) reaches a slot with the satellite's own authority alone:
/// it drifts for t_first, then high-drags until theta_dot = 0 (order kCoastFirst). Braking at once leaves it at its
/// rest angle; every day of drift first moves that end angle back by |theta_dot0| x 1 day, so the target is the
/// largest 2 pi multiple of the slot at or behind the rest angle (any further turn only adds 2 pi / |theta_dot0| of
/// drift) and the drift time is the root of the end angle, monotone in it (bisection on the exact motion under the
/// profile). Not the time optimum - the flip-flop is - but the reference stays in low drag, and in a fleet every
/// day the reference fires is a day lost to every pair that has to mirror it (command_gen/coupled_reachability.hpp).
/// theta_dot0 >= 0 (the satellite cannot brake itself) or a vanishing authority -> kUnreachable.
FlipFlopSolution solve_coast_then_brake_to_slot(double theta0_rad, double theta_dot0_rad_s, double slot_rad,
                                                const AuthorityProfile& sat_authority);

/// The pair's state at time t_s [s] after the start of a flip-flop (phase A then phase B, then no command):
/// an independent evaluation used by the command generator's initial guess and by tests.
struct PairKinematics {
  double theta_rad = 0.0;
  double theta_dot_rad_s = 0.0;
};
PairKinematics flip_flop_state_at(const FlipFlopProblem& problem, const FlipFlopSolution& solution,
                                  const AuthorityProfile& sat_authority, const AuthorityProfile& ref_authority,
                                  double t_s);

}  // namespace dragfleet::allocator
