#include "astro/gravity/spherical_harmonic_gravity.hpp"

#include <array>
#include <cmath>
#include <string>

#include "astro/core/errors.hpp"
#include "astro/frames/frames.hpp"
#include "astro/gravity/position_check.hpp"

namespace dragfleet::astro {
namespace {

constexpr int idx(int n, int m) { return n * (n + 1) / 2 + m; }

// Fields up to this degree are evaluated with stack scratch space; larger ones allocate.
constexpr int kStackDegree = 40;
constexpr int kStackSize = idx(kStackDegree + 2, 0);

}  // namespace

SphericalHarmonicGravity::SphericalHarmonicGravity(const GravityField& field, int degree, int order)
    : gm_(field.gm()), radius_m_(field.radius()), degree_(degree), order_(order) {
  if (degree < 0 || degree > field.max_degree()) {
    throw InvalidArgument("SphericalHarmonicGravity: degree must be in 0.." + std::to_string(field.max_degree()) +
                          " (the field's maximum), got " + std::to_string(degree));
  }
  if (order < 0 || order > degree) {
    throw InvalidArgument("SphericalHarmonicGravity: order must be in 0..degree (" + std::to_string(degree) +
                          "), got " + std::to_string(order));
  }
  const auto ncoef = static_cast<std::size_t>(idx(degree, degree) + 1);
  c_.assign(ncoef, 0.0);
  s_.assign(ncoef, 0.0);
  k_sect_up_.assign(ncoef, 0.0);
  k_sect_down_.assign(ncoef, 0.0);
  k_zonal_.assign(ncoef, 0.0);
  for (int n = 0; n <= degree; ++n) {
    const double f = (2.0 * n + 1.0) / (2.0 * n + 3.0);
    for (int m = 0; m <= std::min(n, order); ++m) {
      const auto k = static_cast<std::size_t>(idx(n, m));
      c_[k] = field.cbar(n, m);
      s_[k] = field.sbar(n, m);
      // Ratios of normalisation factors applied to Montenbruck & Gill Eq. 3.33:
      //   x, y (m = 0): N_n0 / N_{n+1,1}                      = sqrt(f (n+1)(n+2) / 2)
      //   x, y (m > 0): N_nm / N_{n+1,m+1}                    = sqrt(f (n+m+1)(n+m+2))
      //                 (n-m+2)!/(n-m)! N_nm / N_{n+1,m-1}     = sqrt(f (n-m+1)(n-m+2) (m == 1 ? 2 : 1))
      //   z:            (n-m+1) N_nm / N_{n+1,m}               = sqrt(f (n+m+1)(n-m+1))
      if (m == 0) {
        k_sect_up_[k] = std::sqrt(f * (n + 1.0) * (n + 2.0) / 2.0);
      } else {
        k_sect_up_[k] = std::sqrt(f * (n + m + 1.0) * (n + m + 2.0));
        k_sect_down_[k] = std::sqrt(f * (n - m + 1.0) * (n - m + 2.0) * (m == 1 ? 2.0 : 1.0));
      }
      k_zonal_[k] = std::sqrt(f * (n + m + 1.0) * (n - m + 1.0));
    }
  }
  // Recursion of Vbar/Wbar to degree N + 1 (Montenbruck & Gill Eq. 3.30-3.31 scaled by N_nm):
  //   sectorial  Vbar_mm = s_m [x~ Vbar_{m-1,m-1} - y~ Wbar_{m-1,m-1}],  s_1 = sqrt(3), s_m = sqrt((2m+1)/(2m));
  //   column     Vbar_nm = a_nm z~ Vbar_{n-1,m} - b_nm rho^2 Vbar_{n-2,m},
  //              a_nm = sqrt((2n+1)(2n-1) / ((n-m)(n+m))),
  //              b_nm = sqrt((2n+1)(n+m-1)(n-m-1) / ((2n-3)(n+m)(n-m))),
  // with x~ = x R/r^2 (likewise y~, z~) and rho = R/r.
  const int nv = degree + 1;
  const auto nrec = static_cast<std::size_t>(idx(nv, nv) + 1);
  rec_a_.assign(nrec, 0.0);
  rec_b_.assign(nrec, 0.0);
  rec_sect_.assign(static_cast<std::size_t>(nv + 1), 0.0);
  for (int m = 1; m <= nv; ++m) {
    rec_sect_[static_cast<std::size_t>(m)] = (m == 1) ? std::sqrt(3.0) : std::sqrt((2.0 * m + 1.0) / (2.0 * m));
  }
  for (int n = 1; n <= nv; ++n) {
    for (int m = 0; m < n; ++m) {
      const auto k = static_cast<std::size_t>(idx(n, m));
      rec_a_[k] = std::sqrt((2.0 * n + 1.0) * (2.0 * n - 1.0) / ((n - m) * (n + m + 0.0)));
      if (n - m >= 2) {
        rec_b_[k] = std::sqrt((2.0 * n + 1.0) * (n + m - 1.0) * (n - m - 1.0) /
                              ((2.0 * n - 3.0) * (n + m + 0.0) * (n - m + 0.0)));
      }
    }
  }
}

Vec3 SphericalHarmonicGravity::acceleration_eci(const Epoch& epoch, const Vec3& r_eci_m) const {
  const Mat3 dcm = earth_->dcm_itrf_gcrf(epoch);
  return dcm.transpose() * acceleration_ecef(dcm * r_eci_m);
}

Vec3 SphericalHarmonicGravity::acceleration_ecef(const Vec3& r_ecef_m) const {
  double out[3];
  const int nv = degree_ + 1;
  const int size = idx(nv, nv) + 1;
  if (nv <= kStackDegree + 1) {
    std::array<VwPair, kStackSize> vw;
    accelerate(r_ecef_m, vw.data(), out);
  } else {
    std::vector<VwPair> vw(static_cast<std::size_t>(size));
    accelerate(r_ecef_m, vw.data(), out);
  }
  return {out[0], out[1], out[2]};
}

namespace {

using Pair = double __attribute__((vector_size(16)));

/// (b, a) from (a, b).
inline Pair swapped(Pair p) {
#if defined(__clang__)
  return __builtin_shufflevector(p, p, 1, 0);
#else
  using Mask = long long __attribute__((vector_size(16)));
  return __builtin_shuffle(p, Mask{1, 0});
#endif
}

inline Pair splat(double a) { return Pair{a, a}; }

}  // namespace

void SphericalHarmonicGravity::accelerate(const Vec3& r_m, VwPair* vw, double out[3]) const {
  const double r2 = gravity_detail::checked_radius_squared(r_m, "SphericalHarmonicGravity");
  const double re = radius_m_;
  const double x = r_m.x() * re / r2;
  const double y = r_m.y() * re / r2;
  const double z = r_m.z() * re / r2;
  const double rho2 = re * re / r2;
  const int nv = degree_ + 1;      // V/W are needed one degree above the field
  const int mv = order_ + 1;       // and one order above it

  // Lane 0 is V, lane 1 is W. Negations and sums with a negated operand are exact, so
  // (x V - y W, x W + y V) = x (V, W) + (-y, y) (W, V) lane for lane.
  const Pair sect_x = splat(x);
  const Pair sect_y = Pair{-y, y};
  // Vbar_00 = R/r, Wbar_00 = 0.
  // The sectorial terms and the first subdiagonal (a chain along m), then the columns (each a chain along n)
  // two at a time, so that the two chains overlap; every term is computed by the same operations as before.
  vw[0] = Pair{std::sqrt(rho2), 0.0};
  for (int m = 0; m <= mv; ++m) {
    const int kmm = idx(m, m);
    if (m > 0) {
      const Pair p = vw[idx(m - 1, m - 1)];
      vw[kmm] = splat(rec_sect_[static_cast<std::size_t>(m)]) * (sect_x * p + sect_y * swapped(p));
    }
    if (m + 1 <= nv) {
      const int k1 = idx(m + 1, m);
      vw[k1] = splat(rec_a_[static_cast<std::size_t>(k1)] * z) * vw[kmm];
    }
  }
  const auto column_term = [&](int n, int m) {
    const int k = idx(n, m);
    const Pair a = splat(rec_a_[static_cast<std::size_t>(k)] * z);
    const Pair b = splat(rec_b_[static_cast<std::size_t>(k)] * rho2);
    vw[k] = a * vw[idx(n - 1, m)] - b * vw[idx(n - 2, m)];
  };
  int col = 0;  // the order m of the columns filled (its own name: the sum below loops over m)
  for (; col + 1 <= mv; col += 2) {
    int n = col + 2;
    for (; n + 1 <= nv; ++n) {  // column m at n, column m + 1 at n + 1 (same length, one row lower)
      column_term(n, col);
      column_term(n + 1, col + 1);
    }
    for (; n <= nv; ++n) column_term(n, col);
  }
  for (; col <= mv; ++col) {
    for (int n = col + 2; n <= nv; ++n) column_term(n, col);
  }

  // Montenbruck & Gill Eq. 3.33 in normalised form, summed from the highest degree down (small terms first).
  // x and y in the lanes of one pair:
  //   m = 0: (ax, ay) -= k_up C (V_up, W_up)
  //   m > 0: (ax, ay) += 0.5 (k_up [(-C) (V_up, W_up) + S (-W_up, V_up)] + k_down [(C, -C) (V_dn, W_dn) + S (W_dn, V_dn)])
  const Pair flip = Pair{-1.0, 1.0};
  Pair axy = splat(0.0);
  double az = 0.0;
  for (int n = degree_; n >= 0; --n) {
    const int m_top = std::min(n, order_);
    for (int m = m_top; m >= 0; --m) {
      const auto k = static_cast<std::size_t>(idx(n, m));
      const double c = c_[k];
      const double s = s_[k];
      const Pair up = vw[idx(n + 1, m + 1)];
      const Pair same = vw[idx(n + 1, m)];
      if (m == 0) {
        axy -= splat(k_sect_up_[k] * c) * up;
      } else {
        const Pair down = vw[idx(n + 1, m - 1)];
        const Pair u = splat(-c) * up + splat(s) * (swapped(up) * flip);
        const Pair d = Pair{c, -c} * down + splat(s) * swapped(down);
        axy += splat(0.5) * (splat(k_sect_up_[k]) * u + splat(k_sect_down_[k]) * d);
      }
      az += k_zonal_[k] * (-c * same[0] - s * same[1]);
    }
  }
  const double scale = gm_ / (re * re);
  out[0] = scale * axy[0];
  out[1] = scale * axy[1];
  out[2] = scale * az;
}

}  // namespace dragfleet::astro
