#pragma once
// True argument of latitude u(lambda, q1, q2) from Kepler's equation in nearly-nonsingular elements (Traub Appendix
// A uses u while the state carries the mean lambda), with derivatives exact to SECOND order for second-order
// forward automatic differentiation (nested Eigen::AutoDiffScalar or second_order_scalar.hpp).
//
// astro/relative/argument_of_latitude.hpp solves lambda = F - q1 sin F + q2 cos F (K1) by Newton on plain values and
// takes ONE final Newton step on the scalar type: that carries exact first derivatives (the implicit function
// theorem), but the second derivatives of one step from a derivative-free start are wrong (the step's error is
// O(delta^2) as a function of the inputs). The planner's exact Hessian (second_order_scalar.hpp) needs two
// steps: the error is then O(delta^4), exact through third derivatives. tests/planner3d/test_traub_dynamics.cpp
// shows the difference on the Hessian. The value and the position map (K2) are those of the astro header:
//     X/a = (1 - q2^2 beta) cos F + q1 q2 beta sin F - q1,   Y/a = (1 - q1^2 beta) sin F + q1 q2 beta cos F - q2,
//     u = atan2(Y, X) in the revolution of lambda,           beta = 1 / (1 + sqrt(1 - q1^2 - q2^2)).
#include <cmath>

#include "astro/relative/argument_of_latitude.hpp"
#include "astro/relative/nonsingular_vector.hpp"

namespace dragfleet::planner3d {

/// Eccentric argument of latitude F of (K1), value from astro's solver, derivatives by two Newton steps on T.
template <class T>
T eccentric_argument_of_latitude_2nd(const T& lambda_rad, const T& q1, const T& q2) {
  using std::cos;
  using std::sin;
  const double f0 = astro::solve_eccentric_argument_of_latitude<double>(
      astro::scalar_value(lambda_rad), astro::scalar_value(q1), astro::scalar_value(q2));
  T f = T(f0);
  for (int step = 0; step < 2; ++step) {
    const T g = f - q1 * sin(f) + q2 * cos(f) - lambda_rad;
    const T dg = T(1) - q1 * cos(f) - q2 * sin(f);
    f = f - g / dg;
  }
  return f;
}

/// True argument of latitude [rad] in the revolution of lambda (|u - lambda| < pi).
template <class T>
T true_argument_of_latitude_2nd(const T& lambda_rad, const T& q1, const T& q2) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T f = eccentric_argument_of_latitude_2nd(lambda_rad, q1, q2);
  const T eta = sqrt(T(1) - q1 * q1 - q2 * q2);
  const T beta = T(1) / (T(1) + eta);
  const T sf = sin(f), cf = cos(f);
  const T x = (T(1) - q2 * q2 * beta) * cf + q1 * q2 * beta * sf - q1;
  const T y = (T(1) - q1 * q1 * beta) * sf + q1 * q2 * beta * cf - q2;
  const T u = atan2(y, x);
  const double two_pi = 2.0 * std::acos(-1.0);
  const double rev = std::round((astro::scalar_value(lambda_rad) - astro::scalar_value(u)) / two_pi);
  return u + T(rev * two_pi);
}

}  // namespace dragfleet::planner3d
