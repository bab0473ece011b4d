#pragma once
// Bounds of a polynomial on a whole interval from its Bernstein form, for path constraints that must hold BETWEEN
// the collocation points, not only at them.
//
// On [a, b] a polynomial of degree n has the Bernstein form
//     p(t) = sum_{k=0..n} c_k B_k^n(s),   s = (t - a) / (b - a),   B_k^n(s) = C(n, k) s^k (1 - s)^(n - k),
// and since the B_k^n are non-negative on [0, 1] and sum to one (Farouki, "The Bernstein polynomial basis: a
// centennial retrospective", Comput. Aided Geom. Design 29 (2012) 379-419, Sec. 2-3: convex-hull property)
//     min_k c_k <= p(t) <= max_k c_k   for every t in [a, b],   c_0 = p(a), c_n = p(b).
// The c_k are linear in the values of p at any n + 1 support points, so "all c_k within [lo, hi]" is a LINEAR,
// SUFFICIENT condition for lo <= p <= hi on the whole of [a, b]. It is conservative by the distance between the
// control polygon and the polynomial, which shrinks quadratically with the piece length under subdivision
// (Dahmen, "Subdivision algorithms converge quadratically", J. Comput. Appl. Math. 16 (1986) 145-158); the
// coefficients of a sub-piece are convex combinations of those of the piece (de Casteljau), so a bound proved on a
// piece holds on every sub-piece.
//
// The coefficient matrix is formed without solving a (notoriously ill-conditioned) Bernstein-Vandermonde system:
// each Lagrange basis polynomial is a product of the linear factors (t - s_m) / (s_j - s_m), and multiplying a
// degree-d Bernstein form by alpha (1 - s) + beta s gives the degree-(d+1) coefficients
//     r_k = (alpha (d + 1 - k) q_k + beta k q_{k-1}) / (d + 1)   (q_{-1} = q_{d+1} = 0),
// which follows from (1 - s) B_k^d = (d + 1 - k)/(d + 1) B_k^{d+1} and s B_k^d = (k + 1)/(d + 1) B_{k+1}^{d+1}.
#include <Eigen/Core>

#include "planner3d/collocated_trajectory.hpp"

namespace dragfleet::planner3d {

/// (n+1) x (n+1) matrix M with c = M y: the Bernstein coefficients on [a, b] of the polynomial (degree n) that takes
/// the values y at the n + 1 distinct support points. Throws InvalidArgument for repeated support points or b <= a.
Eigen::MatrixXd bernstein_coefficient_matrix(const Eigen::VectorXd& support, double a, double b);

/// Range of one component of a collocated trajectory, evaluated piece by piece: every gap between consecutive state
/// support points of every mesh interval (its LGR points and +1; the control polynomial's breaks are the same
/// points) is cut into ceil(min_pieces_per_interval / N_k) equal pieces.
struct PolynomialRange {
  double sampled_min = 0.0, sampled_max = 0.0;      //!< at the piece ends (a dense grid including every node)
  double enclosure_min = 0.0, enclosure_max = 0.0;  //!< Bernstein bounds: the polynomial lies within on every piece
  int samples = 0;                                  //!< grid points (interval ends counted in both intervals)
};

enum class TrajectoryComponent {
  kState,          //!< the state polynomial (degree N_k through the N_k LGR points and +1)
  kControl,        //!< the control polynomial (degree N_k - 1 through the LGR points, extrapolated to +1)
  kStateTimeRate,  //!< d/dt of the state polynomial (degree N_k - 1), in state units per second
};

/// Throws InvalidArgument for an index out of range or min_pieces_per_interval < 1.
PolynomialRange polynomial_range(const CollocatedTrajectory& trajectory, TrajectoryComponent component, int index,
                                 int min_pieces_per_interval = 20);

}  // namespace dragfleet::planner3d
