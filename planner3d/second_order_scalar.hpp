#pragma once
// A forward-mode automatic-differentiation scalar that carries the value, the gradient and the Hessian (packed lower
// triangle) with respect to N inputs: the "second-order forward mode" or truncated Taylor arithmetic of Griewank &
// Walther, Evaluating Derivatives (2nd ed., SIAM 2008), Ch. 13 (univariate Taylor propagation; here the multivariate
// second-order form with the full Hessian carried along). For a unary phi and an input x with gradient g_x and
// Hessian H_x:
//     y = phi(x):  g_y = phi'(x) g_x,   H_y = phi'(x) H_x + phi''(x) g_x g_x^T;
//     y = a b:     g_y = a g_b + b g_a,  H_y = a H_b + b H_a + g_a g_b^T + g_b g_a^T;
// and for atan2(y, x) the chain rule with the first and second partial derivatives of atan2.
//
// Why: the planner's exact Lagrangian Hessian was nested Eigen::AutoDiffScalar<AutoDiffScalar> (64 doubles per
// scalar for N = 7, the mixed second derivatives computed twice, and expression temporaries at every operation);
// this type carries 1 + N + N(N+1)/2 = 36 doubles for N = 7 in fixed arrays. Same derivatives to rounding
// (tests/planner3d/test_second_order_scalar.cpp checks it against the nested AutoDiffScalar).
//
// Only what the Traub plant needs is defined: + - * / with itself and double, sin, cos, sqrt, exp, asin, atan2,
// abs and the comparisons (on values, for branch decisions). value() makes astro::scalar_value work.
#include <Eigen/Core>
#include <array>
#include <cmath>

namespace dragfleet::planner3d {

template <int N>
class SecondOrderScalar {
 public:
  static constexpr int kPacked = N * (N + 1) / 2;
  /// Packed index of the lower-triangle entry (i, j), i >= j.
  static constexpr int packed(int i, int j) { return i * (i + 1) / 2 + j; }

  SecondOrderScalar() : v_(0.0) {
    g_.fill(0.0);
    h_.fill(0.0);
  }
  /// A constant (zero derivatives); implicit like a double literal.
  SecondOrderScalar(double value) : v_(value) {  // NOLINT(google-explicit-constructor)
    g_.fill(0.0);
    h_.fill(0.0);
  }
  /// Input number k (0 <= k < N) at the given value: gradient e_k, Hessian zero.
  static SecondOrderScalar variable(double value, int k) {
    SecondOrderScalar s(value);
    s.g_[static_cast<std::size_t>(k)] = 1.0;
    return s;
  }

  double value() const { return v_; }
  double gradient(int i) const { return g_[static_cast<std::size_t>(i)]; }
  /// d^2 / dx_i dx_j (symmetric).
  double hessian(int i, int j) const {
    return i >= j ? h_[static_cast<std::size_t>(packed(i, j))] : h_[static_cast<std::size_t>(packed(j, i))];
  }

  /// phi(x) from phi(x0), phi'(x0), phi''(x0) at x0 = value().
  SecondOrderScalar apply(double f0, double f1, double f2) const {
    SecondOrderScalar y(f0);
    for (int i = 0; i < N; ++i) y.g_[i] = f1 * g_[i];
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j <= i; ++j) y.h_[packed(i, j)] = f1 * h_[packed(i, j)] + f2 * g_[i] * g_[j];
    }
    return y;
  }

  SecondOrderScalar operator-() const {
    SecondOrderScalar y(-v_);
    for (int i = 0; i < N; ++i) y.g_[i] = -g_[i];
    for (int k = 0; k < kPacked; ++k) y.h_[k] = -h_[k];
    return y;
  }
  SecondOrderScalar& operator+=(const SecondOrderScalar& b) {
    v_ += b.v_;
    for (int i = 0; i < N; ++i) g_[i] += b.g_[i];
    for (int k = 0; k < kPacked; ++k) h_[k] += b.h_[k];
    return *this;
  }
  SecondOrderScalar& operator-=(const SecondOrderScalar& b) {
    v_ -= b.v_;
    for (int i = 0; i < N; ++i) g_[i] -= b.g_[i];
    for (int k = 0; k < kPacked; ++k) h_[k] -= b.h_[k];
    return *this;
  }
  SecondOrderScalar& operator*=(const SecondOrderScalar& b) { return *this = *this * b; }
  SecondOrderScalar& operator/=(const SecondOrderScalar& b) { return *this = *this / b; }
  SecondOrderScalar& operator+=(double b) {
    v_ += b;
    return *this;
  }
  SecondOrderScalar& operator-=(double b) {
    v_ -= b;
    return *this;
  }
  SecondOrderScalar& operator*=(double b) {
    v_ *= b;
    for (int i = 0; i < N; ++i) g_[i] *= b;
    for (int k = 0; k < kPacked; ++k) h_[k] *= b;
    return *this;
  }
  SecondOrderScalar& operator/=(double b) { return *this *= 1.0 / b; }

  friend SecondOrderScalar operator*(const SecondOrderScalar& a, const SecondOrderScalar& b) {
    SecondOrderScalar y(a.v_ * b.v_);
    for (int i = 0; i < N; ++i) y.g_[i] = a.v_ * b.g_[i] + b.v_ * a.g_[i];
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j <= i; ++j) {
        const int k = packed(i, j);
        y.h_[k] = a.v_ * b.h_[k] + b.v_ * a.h_[k] + a.g_[i] * b.g_[j] + a.g_[j] * b.g_[i];
      }
    }
    return y;
  }
  friend SecondOrderScalar operator/(const SecondOrderScalar& a, const SecondOrderScalar& b) {
    const double r = 1.0 / b.v_;
    return a * b.apply(r, -r * r, 2.0 * r * r * r);  // 1/x: -1/x^2, 2/x^3
  }
  friend SecondOrderScalar operator+(SecondOrderScalar a, const SecondOrderScalar& b) { return a += b; }
  friend SecondOrderScalar operator-(SecondOrderScalar a, const SecondOrderScalar& b) { return a -= b; }
  friend SecondOrderScalar operator+(SecondOrderScalar a, double b) { return a += b; }
  friend SecondOrderScalar operator+(double a, SecondOrderScalar b) { return b += a; }
  friend SecondOrderScalar operator-(SecondOrderScalar a, double b) { return a -= b; }
  friend SecondOrderScalar operator-(double a, const SecondOrderScalar& b) { return (-b) += a; }
  friend SecondOrderScalar operator*(SecondOrderScalar a, double b) { return a *= b; }
  friend SecondOrderScalar operator*(double a, SecondOrderScalar b) { return b *= a; }
  friend SecondOrderScalar operator/(SecondOrderScalar a, double b) { return a /= b; }
  friend SecondOrderScalar operator/(double a, const SecondOrderScalar& b) {
    const double r = 1.0 / b.v_;
    return b.apply(a * r, -a * r * r, 2.0 * a * r * r * r);
  }

  friend bool operator<(const SecondOrderScalar& a, const SecondOrderScalar& b) { return a.v_ < b.v_; }
  friend bool operator>(const SecondOrderScalar& a, const SecondOrderScalar& b) { return a.v_ > b.v_; }
  friend bool operator<=(const SecondOrderScalar& a, const SecondOrderScalar& b) { return a.v_ <= b.v_; }
  friend bool operator>=(const SecondOrderScalar& a, const SecondOrderScalar& b) { return a.v_ >= b.v_; }
  friend bool operator==(const SecondOrderScalar& a, const SecondOrderScalar& b) { return a.v_ == b.v_; }
  friend bool operator!=(const SecondOrderScalar& a, const SecondOrderScalar& b) { return a.v_ != b.v_; }

  friend SecondOrderScalar sin(const SecondOrderScalar& x) {
    const double s = std::sin(x.v_), c = std::cos(x.v_);
    return x.apply(s, c, -s);
  }
  friend SecondOrderScalar cos(const SecondOrderScalar& x) {
    const double s = std::sin(x.v_), c = std::cos(x.v_);
    return x.apply(c, -s, -c);
  }
  friend SecondOrderScalar sqrt(const SecondOrderScalar& x) {
    const double r = std::sqrt(x.v_);
    return x.apply(r, 0.5 / r, -0.25 / (r * x.v_));
  }
  friend SecondOrderScalar exp(const SecondOrderScalar& x) {
    const double e = std::exp(x.v_);
    return x.apply(e, e, e);
  }
  friend SecondOrderScalar asin(const SecondOrderScalar& x) {
    const double q = 1.0 - x.v_ * x.v_;
    const double d1 = 1.0 / std::sqrt(q);
    return x.apply(std::asin(x.v_), d1, x.v_ * d1 / q);
  }
  friend SecondOrderScalar abs(const SecondOrderScalar& x) { return x.v_ < 0.0 ? -x : x; }
  /// atan2(y, x): partials x / r^2, -y / r^2; second partials -2xy / r^4 (yy), 2xy / r^4 (xx), (y^2 - x^2) / r^4.
  friend SecondOrderScalar atan2(const SecondOrderScalar& y, const SecondOrderScalar& x) {
    const double r2 = x.v_ * x.v_ + y.v_ * y.v_, r4 = r2 * r2;
    const double py = x.v_ / r2, px = -y.v_ / r2;
    const double pyy = -2.0 * x.v_ * y.v_ / r4, pxx = -pyy, pxy = (y.v_ * y.v_ - x.v_ * x.v_) / r4;
    SecondOrderScalar out(std::atan2(y.v_, x.v_));
    for (int i = 0; i < N; ++i) out.g_[i] = py * y.g_[i] + px * x.g_[i];
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j <= i; ++j) {
        const int k = packed(i, j);
        out.h_[k] = py * y.h_[k] + px * x.h_[k] + pyy * y.g_[i] * y.g_[j] + pxx * x.g_[i] * x.g_[j] +
                    pxy * (y.g_[i] * x.g_[j] + x.g_[i] * y.g_[j]);
      }
    }
    return out;
  }

 private:
  double v_;
  std::array<double, N> g_;
  std::array<double, kPacked> h_;
};

}  // namespace dragfleet::planner3d

namespace Eigen {

template <int N>
struct NumTraits<dragfleet::planner3d::SecondOrderScalar<N>>
    : GenericNumTraits<dragfleet::planner3d::SecondOrderScalar<N>> {
  using Real = dragfleet::planner3d::SecondOrderScalar<N>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N + N * (N + 1) / 2,
    AddCost = 1 + N + N * (N + 1) / 2,
    MulCost = 3 * (1 + N + N * (N + 1) / 2),
  };
  static Real epsilon() { return Real(NumTraits<double>::epsilon()); }
  static Real dummy_precision() { return Real(NumTraits<double>::dummy_precision()); }
  static Real highest() { return Real(NumTraits<double>::highest()); }
  static Real lowest() { return Real(NumTraits<double>::lowest()); }
  static int digits10() { return NumTraits<double>::digits10(); }
};

template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<dragfleet::planner3d::SecondOrderScalar<N>, double, BinaryOp> {
  using ReturnType = dragfleet::planner3d::SecondOrderScalar<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, dragfleet::planner3d::SecondOrderScalar<N>, BinaryOp> {
  using ReturnType = dragfleet::planner3d::SecondOrderScalar<N>;
};

}  // namespace Eigen
