// Frames: ECI <-> ECEF, WGS-84 geodetic, LVLH / Frenet / body yaw triads (Traub Eq. 9-10, Sec. 2.2.4-2.2.5).
// References: Vallado 4th ed. Example 3-3 (ECEF (6524.834, 6862.875, 6448.296) km -> geodetic latitude
// 34.352496 deg, longitude 46.4464 deg, height 5085.22 km); closed-form round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "astro/core/constants.hpp"
#include "astro/frames/frames.hpp"

using namespace dragfleet::astro;

TEST(Frames, GeodeticMatchesValladoExample3_3) {
  const Geodetic g = ecef_to_geodetic(Vec3(6524.834e3, 6862.875e3, 6448.296e3));
  EXPECT_NEAR(g.latitude_rad * constants::kRadToDeg, 34.352496, 1e-6);
  EXPECT_NEAR(g.longitude_rad * constants::kRadToDeg, 46.4464, 1e-4);
  EXPECT_NEAR(g.altitude_m / 1e3, 5085.22, 1e-2);
}

TEST(Frames, GeodeticRoundTrip) {
  std::mt19937_64 rng(20161022);
  std::uniform_real_distribution<double> lat(-constants::kPi / 2, constants::kPi / 2), lon(-constants::kPi, constants::kPi),
      alt(-1.0e3, 2.0e6);
  for (int k = 0; k < 10000; ++k) {
    const Geodetic g{lat(rng), lon(rng), alt(rng)};
    const Geodetic back = ecef_to_geodetic(geodetic_to_ecef(g));
    EXPECT_NEAR(back.latitude_rad, g.latitude_rad, 1e-12);
    EXPECT_NEAR(back.altitude_m, g.altitude_m, 1e-6);
    if (std::abs(g.latitude_rad) < constants::kPi / 2 - 1e-9) {
      EXPECT_NEAR(std::remainder(back.longitude_rad - g.longitude_rad, constants::kTwoPi), 0.0, 1e-12);
    }
  }
  const Geodetic pole = ecef_to_geodetic(Vec3(0.0, 0.0, 6356752.314245 + 400e3));
  EXPECT_NEAR(pole.latitude_rad, constants::kPi / 2, 1e-12);
  EXPECT_NEAR(pole.altitude_m, 400e3, 1e-6);
}

TEST(Frames, EciEcefRoundTripAndCorotation) {
  const Epoch e = Epoch::from_utc(2016, 10, 22, 3, 0, 0);
  const EarthOrientation& earth = *EarthOrientation::without_eop();
  const Vec3 r(6678137.0, 1000.0, -2000.0), v(10.0, 7000.0, 2500.0);
  EXPECT_LT((ecef_to_eci_position(eci_to_ecef_position(r, e, earth), e, earth) - r).norm(), 1e-8);
  EXPECT_LT((ecef_to_eci_velocity(eci_to_ecef_position(r, e, earth), eci_to_ecef_velocity(r, v, e, earth), e, earth) -
             v).norm(),
            1e-10);
  // A point fixed on the Earth has zero ECEF velocity, and moves at omega x r in ECI (omega along the true pole,
  // within 0.4 deg of the GCRF z axis: the co-rotating atmosphere's simplification).
  const Vec3 r_ecef = eci_to_ecef_position(r, e, earth);
  const Vec3 v_fixed = ecef_to_eci_velocity(r_ecef, Vec3::Zero(), e, earth);
  EXPECT_LT(eci_to_ecef_velocity(r, v_fixed, e, earth).norm(), 1e-10);
  EXPECT_NEAR(v_fixed.norm(), constants::kEarthRotationRate * r.head<2>().norm(), 3.0);
  EXPECT_LT(velocity_relative_to_atmosphere_eci(r, v_fixed).norm(), 3.0);
  const Mat3 m = dcm_ecef_eci(e, earth);
  EXPECT_NEAR((m * m.transpose() - Mat3::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
}

TEST(Frames, OrbitTriadsFollowTraubDefinitions) {
  const Vec3 r(7000e3, 0, 0), v(0, 7000.0, 1000.0);
  const Mat3 lvlh = dcm_lvlh_eci(r, v);
  EXPECT_LT((lvlh.row(0).transpose() - Vec3::UnitX()).norm(), 1e-15);                // radial
  EXPECT_NEAR(lvlh.row(1).dot(v.normalized()), 1.0, 1e-15);  // along-track: v is perpendicular to r here
  EXPECT_NEAR((lvlh * lvlh.transpose() - Mat3::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(lvlh.determinant(), 1.0, 1e-15);
  const Mat3 tnw = dcm_tnw_eci(r, v);
  EXPECT_LT((tnw.row(0).transpose() - v.normalized()).norm(), 1e-15);
  EXPECT_LT((tnw.row(2).transpose() - lvlh.row(2).transpose()).norm(), 1e-15);  // W parallel to z
  // Traub Eq. 10 defines N = T x W, so the ordered triad (T, N, W) is left-handed: T x N = -W.
  EXPECT_NEAR(tnw.determinant(), -1.0, 1e-15);
  EXPECT_LT((tnw.row(1).transpose() - Vec3::UnitX()).norm(), 1e-12);  // N = +radial for this state
}

TEST(Frames, BodyYawRotatesAboutMinusN) {
  const Vec3 r(7000e3, 0, 0), v(0, 7500.0, 0);
  const Mat3 b0 = dcm_body_eci(r, v, 0.0);
  EXPECT_LT((b0.row(0).transpose() - Vec3::UnitY()).norm(), 1e-15);  // x_BF = T
  EXPECT_LT((b0.row(2).transpose() + Vec3::UnitX()).norm(), 1e-15);  // z_BF = -N, N = T x W = +radial: nadir
  EXPECT_NEAR(b0.determinant(), 1.0, 1e-15);
  const double psi = 0.3;
  const Mat3 b = dcm_body_eci(r, v, psi);
  EXPECT_NEAR(b.row(0).dot(v.normalized()), std::cos(psi), 1e-15);  // angle between x_BF and T is psi
  EXPECT_LT((b.row(2) - b0.row(2)).norm(), 1e-15);                   // yaw axis unchanged
  EXPECT_NEAR(b.determinant(), 1.0, 1e-15);
}
