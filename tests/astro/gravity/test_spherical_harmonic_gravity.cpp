// SphericalHarmonicGravity (normalised Cunningham V/W recursion, Montenbruck & Gill Sec. 3.2) on EGM96.
// References, all independent code paths:
//   - degree 2 order 0 vs the closed-form J2 acceleration with J2 = -sqrt(5) Cbar_20 and the field's GM, Re;
//   - degree n order 0 vs ZonalGravity (Legendre polynomials of z/r, Mazal Eq. 65) for n = 2..8;
//   - degree/order 70 vs central finite differences of the potential
//       U = GM/r sum_{n,m} (Re/r)^n Pbar_nm(sin phi) (Cbar_nm cos m lambda + Sbar_nm sin m lambda)
//     with Pbar_nm from libstdc++'s std::assoc_legendre times the normalisation
//     sqrt((2 - delta_m0)(2n+1)(n-m)!/(n+m)!) (Lemoine et al. 1998 Eq. 2.1-2.2), no recursion shared with the model.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/frames.hpp"
#include "astro/gravity/egm96.hpp"
#include "astro/gravity/j2_gravity.hpp"
#include "astro/gravity/spherical_harmonic_gravity.hpp"
#include "astro/gravity/zonal_gravity.hpp"

using namespace dragfleet;
using namespace dragfleet::astro;

namespace {

const std::vector<Vec3> kPositions = {
    Vec3(6878137.0, 0.0, 0.0),
    Vec3(1200e3, -3400e3, 5800e3),
    Vec3(-2500e3, 4100e3, -5300e3),
    Vec3(-4100e3, -4400e3, 3300e3),
    Vec3(3.0, -2.0, 6778e3),       // next to the north pole
    Vec3(0.0, 0.0, -6900e3),       // on the south pole
    Vec3(26000e3, 12000e3, 9000e3),
};

double relative_error(const Vec3& a, const Vec3& b) { return (a - b).norm() / b.norm(); }

// Non-central part of the potential (n >= 2) at an ECEF position, straight from the definition.
double disturbing_potential(const Vec3& r_m, const GravityField& f, int degree) {
  const double r = r_m.norm();
  const double sin_phi = r_m.z() / r;
  const double lambda = std::atan2(r_m.y(), r_m.x());
  double sum = 0.0;
  for (int n = degree; n >= 2; --n) {
    double inner = 0.0;
    for (int m = 0; m <= n; ++m) {
      // std::assoc_legendre omits the Condon-Shortley phase, as the geodetic convention does.
      const double p = std::assoc_legendre(static_cast<unsigned>(n), static_cast<unsigned>(m), sin_phi);
      const double log_norm = 0.5 * (std::log((m == 0 ? 1.0 : 2.0) * (2.0 * n + 1.0)) + std::lgamma(n - m + 1.0) -
                                     std::lgamma(n + m + 1.0));
      inner += std::exp(log_norm) * p * (f.cbar(n, m) * std::cos(m * lambda) + f.sbar(n, m) * std::sin(m * lambda));
    }
    sum += std::pow(f.radius() / r, n) * inner;
  }
  return f.gm() / r * sum;
}

}  // namespace

TEST(SphericalHarmonicGravity, Degree2Order0EqualsClosedFormJ2) {
  const GravityField& f = egm96();
  const SphericalHarmonicGravity sh(f, 2, 0);
  const double j2 = -std::sqrt(5.0) * f.cbar(2, 0);
  for (const Vec3& r : kPositions) {
    const Vec3 expected = j2_closed_form_acceleration(r, f.gm(), j2, f.radius());
    EXPECT_LT(relative_error(sh.acceleration_ecef(r), expected), 1e-12) << r.transpose();
  }
}

TEST(SphericalHarmonicGravity, ZonalTruncationsEqualZonalGravity) {
  const GravityField& f = egm96();
  const Epoch epoch = Epoch::from_utc(2024, 3, 20, 6, 30, 0);
  for (int n = 2; n <= 8; ++n) {
    const SphericalHarmonicGravity sh(f, n, 0);
    const ZonalGravity zonal = ZonalGravity::from_field(f, n);
    for (const Vec3& r : kPositions) {
      const Vec3 expected = zonal.acceleration_eci(epoch, r);
      EXPECT_LT(relative_error(sh.acceleration_ecef(r), expected), 1e-12) << "n = " << n << " at " << r.transpose();
      // A zonal field is symmetric about the true pole (the ITRF z axis, 0.1 deg from GCRF's in 2024): in ECI it
      // is the zonal formula evaluated in the Earth-fixed axes, whatever the Earth's rotation angle.
      const Mat3 dcm = dcm_ecef_eci(epoch, sh.earth_orientation());
      EXPECT_LT(relative_error(sh.acceleration_eci(epoch, dcm.transpose() * r), dcm.transpose() * expected), 1e-12)
          << "n = " << n;
    }
    // The non-central part alone, so that the comparison is not dominated by GM/r^2.
    const Vec3 r = kPositions[2];
    const Vec3 central = -f.gm() / std::pow(r.norm(), 3) * r;
    EXPECT_LT(relative_error(sh.acceleration_ecef(r) - central, zonal.acceleration_eci(epoch, r) - central), 1e-10)
        << "n = " << n;
  }
}

TEST(SphericalHarmonicGravity, Degree0IsThePointMass) {
  const SphericalHarmonicGravity sh(egm96(), 0, 0);
  for (const Vec3& r : kPositions) {
    const Vec3 expected = -egm96().gm() / std::pow(r.norm(), 3) * r;
    EXPECT_LT(relative_error(sh.acceleration_ecef(r), expected), 1e-15);
  }
}

TEST(SphericalHarmonicGravity, FullField70MatchesFiniteDifferencesOfThePotential) {
  // Off the poles: within metres of the pole sin(phi) = z/r rounds so close to 1 that the reference's
  // (1 - sin^2 phi)^(m/2) loses its digits (the model, written in x, y, z, does not); the pole has its own test.
  // The 89.9 deg point keeps cos(phi) ~ 1.7e-3, where the reference is still good to ~1e-12 m/s^2.
  const double lat = 89.9 * constants::kDegToRad;
  const std::vector<Vec3> positions = {kPositions[0], kPositions[1], kPositions[2], kPositions[3], kPositions[6],
                                       Vec3(6.9e6 * std::cos(lat) * 0.6, 6.9e6 * std::cos(lat) * 0.8,
                                            6.9e6 * std::sin(lat))};
  const GravityField& f = egm96();
  for (int degree : {10, 70}) {
    const SphericalHarmonicGravity sh(f, degree, degree);
    for (const Vec3& r : positions) {
      const double h = 10.0;  // [m]
      Vec3 grad;
      for (int i = 0; i < 3; ++i) {
        Vec3 p = r, m = r;
        p[i] += h;
        m[i] -= h;
        grad[i] = (disturbing_potential(p, f, degree) - disturbing_potential(m, f, degree)) / (2.0 * h);
      }
      const Vec3 a_pert = sh.acceleration_ecef(r) + f.gm() / std::pow(r.norm(), 3) * r;
      // |a_pert| ~ 1e-2 m/s^2 in LEO; terms of degree 11..70 contribute ~1e-5 m/s^2, so 1e-10 m/s^2 checks them.
      EXPECT_LT((a_pert - grad).norm(), 1e-10) << "degree " << degree << " at " << r.transpose();
    }
  }
}

TEST(SphericalHarmonicGravity, PolesAreRegular) {
  // The Cartesian recursion has no 1/cos(phi): at the pole the acceleration is finite and equals the mean of
  // four points 1 m around it (the field is smooth: the mean differs by O(d^2 |grad^2 a|) ~ 1e-19 m/s^2, far
  // below the rounding of the sums).
  const SphericalHarmonicGravity sh(egm96(), 70, 70);
  for (double z : {6900e3, -6700e3}) {
    const Vec3 pole(0.0, 0.0, z);
    const Vec3 a = sh.acceleration_ecef(pole);
    ASSERT_TRUE(a.allFinite());
    const Vec3 mean = 0.25 * (sh.acceleration_ecef(Vec3(1.0, 0.0, z)) + sh.acceleration_ecef(Vec3(-1.0, 0.0, z)) +
                              sh.acceleration_ecef(Vec3(0.0, 1.0, z)) + sh.acceleration_ecef(Vec3(0.0, -1.0, z)));
    EXPECT_LT((a - mean).norm(), 1e-12) << z;  // ~1e-13 relative to |a| ~ 8.4 m/s^2: rounding
  }
}

TEST(SphericalHarmonicGravity, TesseralTermsChangeTheAcceleration) {
  // Guards against silently dropping m > 0: 10x10 and 10x0 differ by the tesseral/sectorial part (~1e-5 m/s^2
  // in LEO, dominated by C22/S22).
  const Vec3 r = kPositions[1];
  const Vec3 full = SphericalHarmonicGravity(egm96(), 10, 10).acceleration_ecef(r);
  const Vec3 zonal = SphericalHarmonicGravity(egm96(), 10, 0).acceleration_ecef(r);
  EXPECT_GT((full - zonal).norm(), 1e-6);
  EXPECT_LT((full - zonal).norm(), 1e-3);
}

TEST(SphericalHarmonicGravity, EarthFixedEvaluationRotatesWithTheEarth) {
  // a_eci(epoch, r_eci) = R^T a_ecef(R r_eci) with R the model's ITRF <- GCRF rotation (astro/frames).
  const SphericalHarmonicGravity sh(egm96(), 10, 10);
  const Epoch epoch = Epoch::from_utc(2024, 3, 20, 6, 30, 0);
  const Mat3 dcm = dcm_ecef_eci(epoch, sh.earth_orientation());
  const Vec3 r_eci = kPositions[3];
  const Vec3 expected = dcm.transpose() * sh.acceleration_ecef(dcm * r_eci);
  EXPECT_LT(relative_error(sh.acceleration_eci(epoch, r_eci), expected), 1e-15);
  // Six hours later the Earth has turned by ~90 deg: the tesseral part seen in ECI changes.
  EXPECT_GT((sh.acceleration_eci(epoch + 21600.0, r_eci) - sh.acceleration_eci(epoch, r_eci)).norm(), 1e-7);
}

TEST(SphericalHarmonicGravity, DegreeAndOrderAreChecked) {
  EXPECT_THROW(SphericalHarmonicGravity(egm96(), 71, 0), InvalidArgument);
  EXPECT_THROW(SphericalHarmonicGravity(egm96(), 10, 11), InvalidArgument);
  EXPECT_THROW(SphericalHarmonicGravity(egm96(), -1, 0), InvalidArgument);
  EXPECT_THROW(SphericalHarmonicGravity(egm96(), 10, -1), InvalidArgument);
  const SphericalHarmonicGravity def(egm96());
  EXPECT_EQ(def.degree(), 10);
  EXPECT_EQ(def.order(), 10);
  EXPECT_EQ(def.mu(), egm96().gm());
  EXPECT_THROW(def.acceleration_ecef(Vec3::Zero()), InvalidArgument);
  EXPECT_THROW(def.acceleration_ecef(Vec3(INFINITY, 0.0, 0.0)), InvalidArgument);
}
