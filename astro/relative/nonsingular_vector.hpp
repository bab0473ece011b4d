#pragma once
// The nearly-nonsingular element vector of Traub Eq. 11 as a fixed-size Eigen vector on a generic scalar type, with
// named indices, so that the relative-motion dynamics (Traub Eq. 34-37, Appendices A-C) can be written once as
// templates and evaluated on double, long double or Eigen::AutoDiffScalar (for the planner's derivatives).
//
// Order (Traub Eq. 11, identical to NonsingularElements::as_vector()): (a [m], lambda [rad], i [rad], q1 [-],
// q2 [-], Omega [rad]); lambda = M + omega is the MEAN argument of latitude.
//
// Automatic differentiation: use Eigen::AutoDiffScalar with a FIXED-size derivative vector, e.g.
// Eigen::AutoDiffScalar<Eigen::Matrix<double, 12, 1>> (allocation-free). A dynamic-size derivative vector
// (Eigen::VectorXd) is not supported: the formulas contain constants T(1), T(0) whose empty derivative vectors
// Eigen 3.4 cannot combine with sized ones inside compound expressions (it asserts).
#include <Eigen/Core>
#include <type_traits>

#include "astro/core/vector_types.hpp"
#include "astro/elements/orbit_state.hpp"

namespace dragfleet::astro {

/// Element vector (a, lambda, i, q1, q2, Omega) on scalar type T.
template <class T>
using NsVector = Eigen::Matrix<T, 6, 1>;
/// A vector in the LVLH frame of Traub Eq. 9: (radial x, along-track y, cross-track z).
template <class T>
using LvlhVector = Eigen::Matrix<T, 3, 1>;
/// 6x3 input matrix of the Gauss variational equations (element rates per unit LVLH acceleration).
template <class T>
using GveMatrix = Eigen::Matrix<T, 6, 3>;
/// 6x6 Jacobian d(element rates)/d(elements).
template <class T>
using NsJacobian = Eigen::Matrix<T, 6, 6>;

using Mat63 = Eigen::Matrix<double, 6, 3>;

/// The mean elements whose as_vector() is `v` (Traub Eq. 11 order), at `epoch`.
inline MeanNonsingular mean_nonsingular_of(const NsVector<double>& v, const Epoch& epoch,
                                           double mu_m3_s2 = constants::kMuEarth) {
  MeanNonsingular m;
  m.epoch = epoch;
  m.a_m = v(0);
  m.lambda_rad = v(1);
  m.i_rad = v(2);
  m.q1 = v(3);
  m.q2 = v(4);
  m.raan_rad = v(5);
  m.mu_m3_s2 = mu_m3_s2;
  return m;
}

/// Named positions in NsVector (Traub Eq. 11).
namespace ns_index {
inline constexpr int kA = 0;
inline constexpr int kLambda = 1;
inline constexpr int kI = 2;
inline constexpr int kQ1 = 3;
inline constexpr int kQ2 = 4;
inline constexpr int kRaan = 5;
}  // namespace ns_index

/// Named positions in LvlhVector (Traub Eq. 9).
namespace lvlh_index {
inline constexpr int kRadial = 0;
inline constexpr int kAlongTrack = 1;
inline constexpr int kCrossTrack = 2;
}  // namespace lvlh_index

/// The plain value of a scalar: the number itself for arithmetic types, .value() (recursively) for automatic
/// differentiation scalars such as Eigen::AutoDiffScalar. Used for branch decisions and input validation only,
/// never inside a formula that must carry derivatives.
template <class T>
double scalar_value(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else {
    return scalar_value(x.value());
  }
}

/// Element vector of a value type (osculating or mean).
template <class Kind>
Vec6 to_ns_vector(const NonsingularElements<Kind>& e) {
  return e.as_vector();
}

/// Fills the six elements of `e` from a vector, keeping its epoch and mu.
template <class Kind>
NonsingularElements<Kind> with_ns_vector(NonsingularElements<Kind> e, const Vec6& x) {
  e.a_m = x(ns_index::kA);
  e.lambda_rad = x(ns_index::kLambda);
  e.i_rad = x(ns_index::kI);
  e.q1 = x(ns_index::kQ1);
  e.q2 = x(ns_index::kQ2);
  e.raan_rad = x(ns_index::kRaan);
  return e;
}

namespace detail {
/// Throws InvalidArgument (naming `who` and the values) unless a > 0, q1^2 + q2^2 < 1, all elements are finite and
/// mu > 0. `need_inclined` also requires |sin i| > 1e-10 (the nonsingular set is singular for equatorial orbits,
/// Traub Sec. 2.3, and the GVE divide by sin i).
void validate_ns_elements(const char* who, double a_m, double lambda_rad, double i_rad, double q1, double q2,
                          double raan_rad, double mu_m3_s2, bool need_inclined);

template <class T>
void validate_ns_vector(const char* who, const NsVector<T>& e, double mu_m3_s2, bool need_inclined) {
  validate_ns_elements(who, scalar_value(e(ns_index::kA)), scalar_value(e(ns_index::kLambda)),
                       scalar_value(e(ns_index::kI)), scalar_value(e(ns_index::kQ1)), scalar_value(e(ns_index::kQ2)),
                       scalar_value(e(ns_index::kRaan)), mu_m3_s2, need_inclined);
}

/// Throws InvalidArgument naming `who` and `what` unless x is finite.
void require_finite(const char* who, const char* what, double x);
}  // namespace detail

}  // namespace dragfleet::astro
