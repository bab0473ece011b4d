// The second-order forward AD scalar (planner3d/second_order_scalar.hpp) against nested Eigen::AutoDiffScalar
// (forward over forward: an independent implementation of the same derivatives), on a function that uses every
// operation the type defines, and on the Traub plant: the structured Hessian of traub_rates_hessian (second-order
// scalar, chief and deputy halves) against the plain nested-AD Hessian of w^T f over all 14 aerodynamic inputs.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "planner3d/second_order_scalar.hpp"
#include "planner3d/traub_dynamics.hpp"
#include "tests/planner3d/traub_test_support.hpp"

namespace dragfleet::planner3d {
namespace {

template <int N>
using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
template <int N>
using Nested = Eigen::AutoDiffScalar<Eigen::Matrix<Inner<N>, N, 1>>;

template <int N>
Nested<N> nested_variable(double value, int k) {
  Eigen::Matrix<Inner<N>, N, 1> d;
  for (int j = 0; j < N; ++j) d(j) = Inner<N>(j == k ? 1.0 : 0.0, Eigen::Matrix<double, N, 1>::Zero());
  return Nested<N>(Inner<N>(value, N, k), d);
}

/// Uses + - * / (scalar and double on both sides), sin, cos, sqrt, exp, asin, atan2 (abs: below; Eigen's nested
/// AutoDiffScalar has no working abs).
template <class T>
T composite(const T& x, const T& y, const T& z) {
  using std::asin;
  using std::atan2;
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  const T a = sin(x) * cos(y) + 2.0 * z - x / 3.0;
  const T b = sqrt(T(1.5) + x * x + y * z) / (T(2.0) + cos(z));
  const T c = exp(T(0.3) * y - z) + asin(T(0.4) * sin(x * y)) - 1.0 / (T(2.5) + y);
  const T d = atan2(a - T(0.2), b + z) * (T(3.0) - c) + (T(1.0) - a) * b;
  return d * c - a / b;
}

TEST(SecondOrderScalar, MatchesNestedAutoDiffOnEveryOperation) {
  constexpr int n = 3;
  const double v[n] = {0.7, -0.4, 1.3};
  const SecondOrderScalar<n> s =
      composite(SecondOrderScalar<n>::variable(v[0], 0), SecondOrderScalar<n>::variable(v[1], 1),
                SecondOrderScalar<n>::variable(v[2], 2));
  const Nested<n> r = composite(nested_variable<n>(v[0], 0), nested_variable<n>(v[1], 1), nested_variable<n>(v[2], 2));
  EXPECT_NEAR(s.value(), r.value().value(), 1e-14 * std::abs(r.value().value()));
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(s.gradient(i), r.value().derivatives()(i), 1e-13 * (1.0 + std::abs(r.value().derivatives()(i))));
    for (int j = 0; j < n; ++j) {
      const double ref = r.derivatives()(i).derivatives()(j);
      EXPECT_NEAR(s.hessian(i, j), ref, 1e-12 * (1.0 + std::abs(ref))) << i << " " << j;
    }
  }
}

TEST(SecondOrderScalar, AbsFlipsTheSignOfEveryDerivativeForNegativeValues) {
  const SecondOrderScalar<2> x = SecondOrderScalar<2>::variable(-0.5, 0);
  const SecondOrderScalar<2> y = SecondOrderScalar<2>::variable(2.0, 1);
  const SecondOrderScalar<2> p = x * y * y;  // -2: gradient (4, -2), Hessian [[0, 4], [4, -1]]
  const SecondOrderScalar<2> a = abs(p);
  EXPECT_EQ(a.value(), 2.0);
  EXPECT_EQ(a.gradient(0), -4.0);
  EXPECT_EQ(a.gradient(1), 2.0);
  EXPECT_EQ(a.hessian(0, 1), -4.0);
  EXPECT_EQ(a.hessian(1, 1), 1.0);
  EXPECT_EQ(abs(y).gradient(1), 1.0);
}

TEST(SecondOrderScalar, TraubHessianMatchesPlainNestedAutoDiff) {
  using namespace traub_index;
  const TraubModel model = test::simple_model();
  const Eigen::Matrix<double, 16, 1> x = test::sample_state();
  Eigen::Matrix<double, 16, 1> w;
  for (int r = 0; r < 16; ++r) w(r) = std::cos(0.7 * r + 0.1) * (r < 12 ? 1e3 : 1.0);
  Eigen::Matrix<double, 18, 18> hess;
  traub_rates_hessian(model, x, Eigen::Vector2d::Zero(), w, hess);

  // Reference: nested AD over the 14 inputs (delta E, E_C, psi_C, psi_D) of w^T f, no structure used.
  constexpr int n = kAeroInputs;
  astro::NsVector<Nested<n>> delta_e, chief;
  for (int k = 0; k < 6; ++k) {
    delta_e(k) = nested_variable<n>(x(kDeltaE + k), k);
    chief(k) = nested_variable<n>(x(kChief + k), 6 + k);
  }
  const Eigen::Matrix<Nested<n>, 12, 1> f =
      traub_orbital_rates(model, delta_e, chief, nested_variable<n>(x(kPsiC), 12), nested_variable<n>(x(kPsiD), 13));
  Nested<n> lw = Nested<n>(0.0);
  for (int r = 0; r < 12; ++r) lw += Nested<n>(w(r)) * f(r);
  // Entries compared after scaling by typical input changes (1 m in delta a, 10 m in a_C, 1e-5 rad in the angles and
  // q's), relative to the largest scaled entry: every block (chief, deputy, coupling, A term) is then visible.
  const int state_of[n] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, kPsiC, kPsiD};
  Eigen::Matrix<double, n, 1> d;
  d << 1.0, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 10.0, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5;
  double scale = 0.0;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) scale = std::max(scale, std::abs(d(a) * lw.derivatives()(a).derivatives()(b) * d(b)));
  }
  ASSERT_GT(scale, 0.0);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      EXPECT_NEAR(d(a) * hess(state_of[a], state_of[b]) * d(b), d(a) * lw.derivatives()(a).derivatives()(b) * d(b),
                  1e-10 * scale)
          << a << " " << b;
    }
  }
}

}  // namespace
}  // namespace dragfleet::planner3d
