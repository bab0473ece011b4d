// The GCRF <-> ITRF chain against Vallado (4th ed.) Example 3-14 (IAU-76/FK5) and the IAU 2006/2000A CIO-based
// chain of SOFA with the same EOP, values quoted in issue 22; round trips; the other frames' definitions.
#include <gtest/gtest.h>

#include <cmath>

#include "astro/core/constants.hpp"
#include "astro/frames/elementary_rotations.hpp"
#include "astro/frames/frame.hpp"
#include "astro/frames/iau76_fk5.hpp"
#include "astro/time/earth_rotation.hpp"

namespace dragfleet::astro {
namespace {

constexpr double kArcsec = constants::kPi / (180.0 * 3600.0);

Epoch example_3_14_epoch() { return Epoch::from_utc(2004, 4, 6, 7, 51, 28.386009); }

EarthOrientationValues example_3_14_eop() {
  EarthOrientationValues v;
  v.x_pole_rad = -0.140682 * kArcsec;
  v.y_pole_rad = 0.333309 * kArcsec;
  v.ut1_minus_utc_s = -0.4399619;
  v.lod_s = 0.0015563;
  v.dpsi_rad = -0.052195 * kArcsec;
  v.deps_rad = -0.003875 * kArcsec;
  v.dx_rad = -0.000205 * kArcsec;
  v.dy_rad = -0.000136 * kArcsec;
  return v;
}

const Vec3 kRItrf(-1033479.3830, 7901295.2754, 6380356.5958);  // [m]
const Vec3 kVItrf(-3225.636520, -2872.451450, 5531.924446);    // [m/s]

TEST(EarthOrientation, Iau76Fk5MatchesValladoExample3_14) {
  // Vallado, Fundamentals of Astrodynamics and Applications, 4th ed., Example 3-14 (GCRF via IAU-76/FK5).
  const auto earth = EarthOrientation::with_constant_values(example_3_14_eop(), EarthOrientationTheory::kIau76Fk5);
  const StateTransform t = frame_transform(Frame::kItrf, Frame::kGcrf, example_3_14_epoch(), earth);
  const Vec3 r = t.position(kRItrf), v = t.velocity(kRItrf, kVItrf);
  const Vec3 r_book(5102508.958, 6123011.401, 6378136.928), v_book(-4743.220157, 790.536497, 5533.755727);
  EXPECT_LT((r - r_book).norm(), 0.01) << (r - r_book).transpose();
  RecordProperty("position_error_m", std::to_string((r - r_book).norm()));
  RecordProperty("velocity_error_m_s", std::to_string((v - v_book).cwiseAbs().maxCoeff()));
  EXPECT_LT((v - v_book).cwiseAbs().maxCoeff(), 1.0e-3) << (v - v_book).transpose();
}

TEST(EarthOrientation, Iers2010CioMatchesSofaOnExample3_14) {
  // SOFA's IAU 2006/2000A CIO-based chain (iauC2t06a inverse) with the same EOP and dX, dY (issue 22).
  const auto earth = EarthOrientation::with_constant_values(example_3_14_eop());
  const StateTransform t = frame_transform(Frame::kItrf, Frame::kGcrf, example_3_14_epoch(), earth);
  const Vec3 r = t.position(kRItrf), v = t.velocity(kRItrf, kVItrf);
  const Vec3 r_sofa(5102508.9595, 6123011.3930, 6378136.9344), v_sofa(-4743.2202, 790.5365, 5533.7557);
  EXPECT_LT((r - r_sofa).norm(), 0.01) << (r - r_sofa).transpose();
  RecordProperty("position_error_m", std::to_string((r - r_sofa).norm()));
  RecordProperty("velocity_error_m_s", std::to_string((v - v_sofa).cwiseAbs().maxCoeff()));
  // SOFA's velocity is quoted to 1e-7 km/s.
  EXPECT_LT((v - v_sofa).cwiseAbs().maxCoeff(), 1.0e-3) << (v - v_sofa).transpose();
  // The two theories agree to the ~1 cm that separates them (with the celestial pole offsets of each).
  const auto fk5 = EarthOrientation::with_constant_values(example_3_14_eop(), EarthOrientationTheory::kIau76Fk5);
  EXPECT_LT((frame_transform(Frame::kItrf, Frame::kGcrf, example_3_14_epoch(), fk5).position(kRItrf) - r).norm(),
            0.02);
}

TEST(EarthOrientation, RoundTripsAreExact) {
  const auto earth = EarthOrientation::with_constant_values(example_3_14_eop());
  const Epoch e = example_3_14_epoch();
  const StateTransform g2i = frame_transform(Frame::kGcrf, Frame::kItrf, e, earth);
  const StateTransform i2g = frame_transform(Frame::kItrf, Frame::kGcrf, e, earth);
  const Vec3 r = i2g.position(kRItrf), v = i2g.velocity(kRItrf, kVItrf);
  EXPECT_LT((g2i.position(r) - kRItrf).norm(), 1.0e-9);
  EXPECT_LT((g2i.velocity(r, v) - kVItrf).norm(), 1.0e-12 * 1.0e3);
  for (const Frame f : {Frame::kEme2000, Frame::kMod, Frame::kTod, Frame::kTeme, Frame::kTirs}) {
    const StateTransform there = frame_transform(Frame::kGcrf, f, e, earth);
    const StateTransform back = frame_transform(f, Frame::kGcrf, e, earth);
    EXPECT_LT((back.position(there.position(r)) - r).norm(), 1.0e-8) << frame_name(f);
    EXPECT_LT((back.velocity(there.position(r), there.velocity(r, v)) - v).norm(), 1.0e-11) << frame_name(f);
  }
}

TEST(EarthOrientation, TemeIsDefinedByGmstAndMatchesTheTrueOfDateFrame) {
  // Vallado, Crawford, Hujsak & Kelso (2006): r_PEF = R3(GMST82(UT1)) r_TEME, and TEME differs from TOD by the
  // equation of the equinoxes of IAU 1980 without the kinematic terms: r_TEME = R3(-Eq_eq) ... r_TOD.
  const EarthOrientationValues eop = example_3_14_eop();
  const auto earth = EarthOrientation::with_constant_values(eop, EarthOrientationTheory::kIau76Fk5);
  const Epoch e = example_3_14_epoch();
  const Vec3 r_teme(5094180.16210, 6127644.65950, 6380344.53270);  // Vallado Example 3-15's TEME position [m]
  const double gmst = gmst_iau82(ut1_days_since_j2000(e, eop.ut1_minus_utc_s));
  const Vec3 r_pef = rot3(gmst) * r_teme;
  const Mat3 w0 = rot2(eop.x_pole_rad) * rot1(eop.y_pole_rad);
  EXPECT_LT((frame_transform(Frame::kTeme, Frame::kItrf, e, earth).position(r_teme) - w0.transpose() * r_pef).norm(),
            1.0e-3);
  // Through TOD: r_TOD = R3(-Eq_eq) r_TEME with Eq_eq = dpsi cos(eps_bar) (no kinematic terms, no dPsi correction),
  // then TOD -> GCRF by the FK5 P N without corrections.
  const NutationIau1980 n = nutation_iau1980(e.julian_centuries_tt(), 0.0, 0.0);
  const double eq = n.dpsi_rad * std::cos(n.mean_obliquity_rad);
  const Vec3 r_tod = rot3(-eq) * r_teme;
  const Vec3 via_tod = precession_iau76(e.julian_centuries_tt()) *
                       nutation_matrix(n.mean_obliquity_rad, n.dpsi_rad, n.deps_rad) * r_tod;
  EarthOrientationValues no_offsets = eop;
  no_offsets.dpsi_rad = no_offsets.deps_rad = 0.0;
  const auto fk5_plain = EarthOrientation::with_constant_values(no_offsets, EarthOrientationTheory::kIau76Fk5);
  const Vec3 via_itrf = frame_transform(Frame::kTeme, Frame::kGcrf, e, fk5_plain).position(r_teme);
  // The two definitions differ only by the kinematic terms of GAST (0.0026" here: ~9 cm at this radius).
  const double kinematic = equation_of_equinoxes(n, true) - equation_of_equinoxes(n, false);
  EXPECT_NEAR((via_tod - via_itrf).norm(), std::abs(kinematic) * r_teme.head<2>().norm(), 1.0e-3);
  // Vallado Example 3-15: the GCRF position of that TEME state, (5102508.959, 6123011.403, 6378136.925) m.
  const auto cio = EarthOrientation::with_constant_values(eop);
  const Vec3 gcrf = frame_transform(Frame::kTeme, Frame::kGcrf, e, cio).position(r_teme);
  EXPECT_LT((gcrf - Vec3(5102508.959, 6123011.403, 6378136.925)).norm(), 0.5) << gcrf.transpose();
}

TEST(EarthOrientation, Eme2000DiffersFromGcrfByTheFrameBias) {
  // IERS Conventions 2010 Eq. 5.22 (first order): B = [[1, da0, -xi0], [-da0, 1, -eta0], [xi0, eta0, 1]],
  // r_EME2000 = B r_GCRF, a rotation of ~23 mas.
  const StateTransform b = frame_transform(Frame::kGcrf, Frame::kEme2000, example_3_14_epoch(),
                                           *EarthOrientation::without_eop());
  const Vec3 x = b.position(Vec3::UnitX());
  EXPECT_NEAR(x.y(), 14.6e-3 * kArcsec, 1e-12);     // -dalpha0
  EXPECT_NEAR(x.z(), -16.617e-3 * kArcsec, 1e-12);  // xi0
  EXPECT_NEAR(b.position(Vec3::UnitY()).z(), -6.8192e-3 * kArcsec, 1e-12);  // eta0
}

TEST(EarthOrientation, JacobianMapsCovariancesLikeTheTransform) {
  const auto earth = EarthOrientation::with_constant_values(example_3_14_eop());
  const StateTransform t = frame_transform(Frame::kItrf, Frame::kGcrf, example_3_14_epoch(), earth);
  const Mat6 j = t.jacobian();
  Vec6 x;
  x << kRItrf, kVItrf;
  const Vec6 y = j * x;
  EXPECT_LT((y.head<3>() - t.position(kRItrf)).norm(), 1e-6);
  EXPECT_LT((y.tail<3>() - t.velocity(kRItrf, kVItrf)).norm(), 1e-9);
}

TEST(Frame, NamesParseAsCcsdsWritesThem) {
  EXPECT_EQ(parse_frame_name("ITRF2014"), Frame::kItrf);
  EXPECT_EQ(parse_frame_name("ITRF_2020"), Frame::kItrf);
  EXPECT_EQ(parse_frame_name("ITRF-93"), Frame::kItrf);
  EXPECT_EQ(parse_frame_name("EME2000"), Frame::kEme2000);
  EXPECT_EQ(parse_frame_name("TEME"), Frame::kTeme);
  EXPECT_EQ(parse_frame_name("ICRF"), Frame::kGcrf);
  EXPECT_FALSE(parse_frame_name("ITRF20140").has_value());
  EXPECT_FALSE(parse_frame_name("itrf").has_value());
  EXPECT_FALSE(parse_frame_name("RTN").has_value());
  for (const Frame f : {Frame::kGcrf, Frame::kEme2000, Frame::kMod, Frame::kTod, Frame::kTeme, Frame::kTirs,
                        Frame::kItrf}) {
    EXPECT_EQ(parse_frame_name(frame_name(f)), f);
  }
}

}  // namespace
}  // namespace dragfleet::astro
