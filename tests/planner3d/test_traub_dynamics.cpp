// The Traub plant (planner3d/traub_dynamics.hpp) and its derivatives.
// References: astro::mean_to_cartesian (the double-only Brouwer-Lyddane map of astro/elements, Schaub & Junkins
// Appendix F) for the templated mean -> osculating map; central finite differences for the AD Jacobian and the
// second-order-AD Hessian (an independent code path); astro::dcm_body_eci and astro::velocity_relative_to_atmosphere_eci
// (astro/frames) for the body axes and the angle of attack; Traub Eq. 38 read as I_z psi'' = u for the sign.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "astro/aero/ballistic_coefficients.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/elements/nonsingular_conversion.hpp"
#include "astro/frames/frames.hpp"
#include "astro/relative/gauss_variational_nonsingular.hpp"
#include "astro/relative/j2_secular_rates.hpp"
#include "planner3d/true_argument_of_latitude.hpp"
#include "tests/planner3d/traub_test_support.hpp"

namespace dragfleet::planner3d {
namespace {

using namespace traub_index;

astro::MeanNonsingular as_mean(const astro::NsVector<double>& x) {
  astro::MeanNonsingular m;
  m.a_m = x(0);
  m.lambda_rad = x(1);
  m.i_rad = x(2);
  m.q1 = x(3);
  m.q2 = x(4);
  m.raan_rad = x(5);
  return m;
}

TEST(MeanToOsculatingState, MatchesTheAstroBrouwerLyddaneMap) {
  for (double lambda_shift : {0.0, 1.3, 2.9, 4.4, 6.0}) {
    astro::NsVector<double> mean = test::traub_chief();
    mean(1) += lambda_shift;
    const OsculatingStateT<double> s = mean_to_osculating_state(mean, astro::constants::kMuEarth, astro::J2Field{});
    const astro::CartesianState ref = astro::mean_to_cartesian(as_mean(mean));
    EXPECT_LT((s.r_eci_m - ref.r_eci_m).norm(), 1e-6) << lambda_shift;      // [m]
    EXPECT_LT((s.v_eci_m_s - ref.v_eci_m_s).norm(), 1e-9) << lambda_shift;  // [m/s]
    EXPECT_NEAR(s.r_m, ref.r_eci_m.norm(), 1e-6);
  }
}

TEST(TraubDynamics, AngleOfAttackAndBodyAxesFollowTheFramesConvention) {
  const TraubModel model = test::simple_model();
  const astro::NsVector<double> chief = test::traub_chief();
  for (double psi : {-1.2, -0.3, 0.0, 0.5, 1.5}) {
    const SatelliteAeroState<double> s = satellite_aero_state(model, model.chief_aero, chief, psi);
    const astro::Mat3 dcm = astro::dcm_body_eci(s.osc.r_eci_m, s.osc.v_eci_m_s, psi);
    const astro::Vec3 vrel = astro::velocity_relative_to_atmosphere_eci(s.osc.r_eci_m, s.osc.v_eci_m_s);
    EXPECT_LT((vrel - s.v_rel_eci_m_s).norm(), 1e-9);
    EXPECT_NEAR(s.aoa_rad, astro::angle_of_attack_rad(dcm * vrel), 1e-12) << psi;
    // Co-rotation only tilts the flow by a few degrees (omega_E r / v ~ 0.06 rad at most).
    EXPECT_NEAR(s.aoa_rad, psi, 0.07) << psi;
  }
  // Without co-rotation the AoA is the yaw angle itself (Traub Sec. 2.2.5).
  TraubModel still = model;
  still.earth_rotation_rad_s = 0.0;
  EXPECT_NEAR(satellite_aero_state(still, still.chief_aero, chief, 0.7).aoa_rad, 0.7, 1e-12);
}

TEST(TraubDynamics, DragLowersTheChiefAndYawTorqueSignIsIzPsiDdotEqualsU) {
  const TraubModel model = test::simple_model();
  Eigen::Matrix<double, 16, 1> x = test::sample_state();
  const Eigen::Vector2d u(2e-5, -1e-5);
  const Eigen::Matrix<double, 16, 1> f = traub_rates(model, x, u);
  EXPECT_LT(f(kChief + astro::ns_index::kA), 0.0);  // drag decays the chief
  EXPECT_DOUBLE_EQ(f(kPsiC), x(kPsiDotC));
  EXPECT_DOUBLE_EQ(f(kPsiDotC), 2e-5 / 0.0412);  // I_z psi'' = u: positive torque, positive yaw acceleration
  EXPECT_DOUBLE_EQ(f(kPsiDotD), -1e-5 / 0.0412);
  // Secular J2 part: with the forces switched off the chief follows Traub Eq. 37.
  TraubModel vacuum = model;
  vacuum.density.A_kg_m3 = 0.0;
  const Eigen::Matrix<double, 16, 1> f0 = traub_rates(vacuum, x, u);
  const astro::NsVector<double> ref = astro::j2_secular_rates<double>(x.segment<6>(kChief), astro::constants::kMuEarth);
  EXPECT_LT((f0.segment<6>(kChief) - ref).cwiseAbs().maxCoeff(), 1e-18);
  // Equal satellites at equal yaw and zero separation feel no differential force: delta E' = A delta E = 0.
  Eigen::Matrix<double, 16, 1> same = x;
  same.segment<6>(kDeltaE).setZero();
  same(kPsiD) = same(kPsiC);
  EXPECT_LT(traub_rates(model, same, u).segment<6>(kDeltaE).cwiseAbs().maxCoeff(), 1e-20);
}

TEST(TraubDynamics, ChiefDecayRateMatchesTheGaussEquationWithTheOsculatingDrag) {
  // Independent path: da/dt of Traub Eq. A.1 (astro GVE) with the chief's force rotated by astro::dcm_lvlh_eci.
  const TraubModel model = test::simple_model();
  const Eigen::Matrix<double, 16, 1> x = test::sample_state();
  const astro::NsVector<double> chief = x.segment<6>(kChief);
  const SatelliteAeroState<double> c = satellite_aero_state(model, model.chief_aero, chief, x(kPsiC));
  const astro::Vec3 f_lvlh = astro::dcm_lvlh_eci(c.osc.r_eci_m, c.osc.v_eci_m_s) * c.force_eci_m_s2;
  const astro::NsVector<double> rates = astro::j2_secular_rates<double>(chief, astro::constants::kMuEarth) +
                                        astro::gve_input_matrix<double>(chief, astro::constants::kMuEarth) * f_lvlh;
  const Eigen::Matrix<double, 16, 1> f = traub_rates(model, x, Eigen::Vector2d::Zero());
  EXPECT_LT((f.segment<6>(kChief) - rates).cwiseAbs().maxCoeff(), 1e-18);
}

TEST(TraubDynamics, AutomaticJacobianMatchesCentralDifferences) {
  const TraubModel model = test::simple_model();
  const Eigen::Matrix<double, 16, 1> x = test::sample_state();
  const Eigen::Vector2d u(1e-5, -2e-5);
  Eigen::Matrix<double, 16, 1> f;
  Eigen::Matrix<double, 16, 18> jac;
  traub_rates_jacobian(model, x, u, f, jac);
  EXPECT_LT((f - traub_rates(model, x, u)).cwiseAbs().maxCoeff(), 1e-12 * f.cwiseAbs().maxCoeff());
  // Steps per input (large enough to stay clear of the rounding noise of the Kepler and Brouwer evaluations, small
  // enough for the O(h^2) truncation): 1 m for delta a, 10 m for a_C, 1e-5 rad for the angles, 1e-7 for the q's
  // (the functions curve on the scale of e = 1e-3 there), 1e-6 N m.
  Eigen::Matrix<double, 18, 1> step;
  step << 1.0, 1e-5, 1e-5, 1e-7, 1e-7, 1e-5, 10.0, 1e-5, 1e-5, 1e-7, 1e-7, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-6, 1e-6;
  Eigen::Matrix<double, 16, 18> fd_jac;
  for (int k = 0; k < 18; ++k) {
    Eigen::Matrix<double, 16, 1> xp = x, xm = x;
    Eigen::Vector2d up = u, um = u;
    if (k < 16) {
      xp(k) += step(k);
      xm(k) -= step(k);
    } else {
      up(k - 16) += step(k);
      um(k - 16) -= step(k);
    }
    const Eigen::Matrix<double, 16, 1> fd = (traub_rates(model, xp, up) - traub_rates(model, xm, um)) / (2.0 * step(k));
    fd_jac.col(k) = fd;
  }
  // Compare the changes J_rk h_k against the largest change of row r (entries that are zero in exact arithmetic,
  // e.g. d/dOmega, show up in the differences as rounding noise far below that).
  for (int r = 0; r < 16; ++r) {
    const double row_scale = (jac.row(r).transpose().cwiseProduct(step)).cwiseAbs().maxCoeff();
    for (int k = 0; k < 18; ++k) {
      EXPECT_NEAR(jac(r, k) * step(k), fd_jac(r, k) * step(k), 2e-7 * row_scale) << "row " << r << " col " << k;
    }
  }
}

TEST(TraubDynamics, StructuredAutomaticHessianMatchesDifferencesOfTheJacobian) {
  const TraubModel model = test::simple_model();
  const Eigen::Matrix<double, 16, 1> x = test::sample_state();
  const Eigen::Vector2d u(1e-5, -2e-5);
  Eigen::Matrix<double, 16, 1> w;
  for (int r = 0; r < 16; ++r) w(r) = std::cos(0.7 * r + 0.1) * (r < 12 ? 1e3 : 1.0);
  Eigen::Matrix<double, 18, 18> hess;
  traub_rates_hessian(model, x, u, w, hess);
  EXPECT_LT((hess - hess.transpose()).cwiseAbs().maxCoeff(), 1e-30 + 1e-12 * hess.cwiseAbs().maxCoeff());
  Eigen::Matrix<double, 18, 1> step;
  step << 1.0, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 10.0, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-6, 1e-6;
  Eigen::Matrix<double, 16, 1> f;
  Eigen::Matrix<double, 16, 18> jp, jm;
  Eigen::Matrix<double, 18, 18> fd_hess = Eigen::Matrix<double, 18, 18>::Zero();
  for (int k = 0; k < 16; ++k) {
    Eigen::Matrix<double, 16, 1> xp = x, xm = x;
    xp(k) += step(k);
    xm(k) -= step(k);
    traub_rates_jacobian(model, xp, u, f, jp);
    traub_rates_jacobian(model, xm, u, f, jm);
    fd_hess.col(k) = ((jp - jm).transpose() * w) / (2.0 * step(k));
  }
  // Entries scaled by the steps (H_ak h_a h_k), compared with the largest such entry.
  const Eigen::Matrix<double, 18, 18> scaled = step.asDiagonal() * hess * step.asDiagonal();
  const Eigen::Matrix<double, 18, 18> scaled_fd = step.asDiagonal() * fd_hess * step.asDiagonal();
  const double scale = scaled.cwiseAbs().maxCoeff();
  for (int a = 0; a < 18; ++a) {
    for (int k = 0; k < 16; ++k) {
      EXPECT_NEAR(scaled(a, k), scaled_fd(a, k), 1e-6 * scale) << "entry (" << a << ", " << k << ")";
    }
  }
}

}  // namespace
}  // namespace dragfleet::planner3d

namespace dragfleet::planner3d {
namespace {

// true_argument_of_latitude.hpp: one final Newton step on the AD type (astro's solver) carries exact first but not
// second derivatives; two steps carry both. Reference: the closed form obtained by differentiating
// du/dlambda = w^2 / eta^3 (astro/relative/argument_of_latitude.hpp) once more,
//   d2u/dlambda2 = 2 w (q2 cos u - q1 sin u) (du/dlambda) / eta^3,   w = 1 + q1 cos u + q2 sin u.
TEST(TrueArgumentOfLatitude, TwoNewtonStepsGiveExactSecondDerivatives) {
  using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, 1, 1>>;
  const double lambda = 1.1, q1 = 0.08, q2 = 0.05;
  Eigen::Matrix<Inner, 1, 1> d;
  d(0) = Inner(1.0, Eigen::Matrix<double, 1, 1>::Zero());
  const Outer x(Inner(lambda, 1, 0), d);
  const Outer two_steps = true_argument_of_latitude_2nd(x, Outer(q1), Outer(q2));
  const Outer one_step = astro::true_argument_of_latitude_from_mean(x, Outer(q1), Outer(q2));
  const double u = astro::true_argument_of_latitude_from_mean(lambda, q1, q2);
  const double w = 1.0 + q1 * std::cos(u) + q2 * std::sin(u);
  const double eta3 = std::pow(1.0 - q1 * q1 - q2 * q2, 1.5);
  const double du = w * w / eta3;
  const double d2u = 2.0 * w * (q2 * std::cos(u) - q1 * std::sin(u)) * du / eta3;
  const double second_two = two_steps.derivatives()(0).derivatives()(0);
  const double second_one = one_step.derivatives()(0).derivatives()(0);
  EXPECT_NEAR(second_two, d2u, 1e-12 * std::abs(d2u));
  EXPECT_GT(std::abs(second_one - d2u), 1e-3 * std::abs(d2u));  // the one-step value is visibly off
  EXPECT_NEAR(two_steps.value().derivatives()(0), du, 1e-13);
  EXPECT_NEAR(two_steps.value().value(), one_step.value().value(), 1e-15);
  EXPECT_NEAR(two_steps.value().derivatives()(0), one_step.value().derivatives()(0), 1e-12);
  RecordProperty("second_derivative_error_one_step", std::to_string(std::abs(second_one - d2u) / std::abs(d2u)));
}

}  // namespace
}  // namespace dragfleet::planner3d
