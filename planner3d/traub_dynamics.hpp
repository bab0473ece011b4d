#pragma once
// The control plant of Traub, Fasoulas & Herdrich, Sec. 3.2.1 (Eq. 32-38), templated on the scalar for automatic
// differentiation.
//
// State (Eq. 32), 16 entries: delta E = E_D - E_C (mean nearly-nonsingular differences, 6), E_C (chief mean
// elements, 6), psi_C, psi_C', psi_D, psi_D'. Controls: reaction-wheel torques u_C, u_D [N m].
//
// Aerodynamic force of each satellite (Traub Sec. 2.1 and 3.2.1):
//   mean elements -> osculating r, v (mean_to_osculating_state.hpp, Brouwer-Lyddane first order);
//   v_rel = v - omega_E x r (Eq. 2, no wind);
//   body axes from the satellite's own Frenet frame (Eq. 10) and its yaw psi (Sec. 2.2.4-2.2.5, convention of
//   astro/frames/frames.hpp): x_B = cos psi T - sin psi W, y_B = -sin psi T - cos psi W, z_B = -N;
//   signed AoA = atan2(-v_rel . y_B, v_rel . x_B) (astro/aero/ballistic_coefficients.hpp; AoA = psi without
//   co-rotation);
//   density rho from Traub Eq. 28 at the osculating (u, r, i) with the fitted coefficients;
//   f = -rho/2 beta^-1(AoA) |v_rel| v_rel + rho/2 |v_rel|^2 beta_L^-1(AoA) e_L, e_L = z_B x v_rel / |z_B x v_rel|
//   (Eq. 1, 5-8 in the signed form of astro/aero/aero_specific_force.hpp), beta^-1, beta_L^-1 from the fits of
//   Sec. 3.1.2 (astro/aero/ballistic_fit.hpp, evaluated here by the angle-addition recurrence).
// Both forces are expressed in the chief's (osculating) LVLH frame (Eq. 9, 35).
//
// Dynamics:
//   delta E' = A(E_C) delta E + B(E_C) (f_D - f_C)        (Eq. 34, 35; A: Appendix B, B: Appendix A)
//   E_C'     = f_J2(E_C) + B(E_C) f_C                      (Eq. 36, 37 with the misprint fix of j2_secular_rates.hpp)
//   psi''    = u / I_z                                     (Eq. 38, see below)
// SIGN CONVENTION of Eq. 38: Traub prints psi'' = -I u; the physics is I_z psi'' = u with u the torque the wheel
// exerts on the satellite body about +z_BF (the wheel itself spins up the other way). The planner uses
// psi'' = u / I_z; a positive u accelerates psi towards positive yaw. tests/planner3d/test_traub_dynamics.cpp
// checks the sign.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "astro/atmosphere/analytic_density.hpp"
#include "astro/core/constants.hpp"
#include "astro/relative/differential_dynamics.hpp"
#include "astro/relative/gauss_variational_nonsingular.hpp"
#include "astro/relative/j2_secular_rates.hpp"
#include "planner3d/mean_to_osculating_state.hpp"
#include "planner3d/second_order_scalar.hpp"

namespace dragfleet::planner3d {

/// Named positions in the state (Traub Eq. 32) and control vectors.
namespace traub_index {
inline constexpr int kDeltaE = 0;  //!< first of the 6 differential elements (a, lambda, i, q1, q2, Omega)
inline constexpr int kChief = 6;   //!< first of the 6 chief mean elements
inline constexpr int kPsiC = 12;
inline constexpr int kPsiDotC = 13;
inline constexpr int kPsiD = 14;
inline constexpr int kPsiDotD = 15;
inline constexpr int kStateDim = 16;
inline constexpr int kUC = 0;
inline constexpr int kUD = 1;
inline constexpr int kControlDim = 2;
/// Inputs on which the aerodynamic part depends: delta E, E_C, psi_C, psi_D (the AD variables).
inline constexpr int kAeroInputs = 14;
}  // namespace traub_index

namespace detail {
template <class T>
struct is_autodiff : std::false_type {};
template <class D>
struct is_autodiff<Eigen::AutoDiffScalar<D>> : std::true_type {};

/// y = phi(x) on a scalar type from the values phi(x0), phi'(x0), phi''(x0), ... (d[0..]) at x0 = value of x:
/// plain doubles take d[0]; a forward-mode scalar gets d[1] times its derivatives; a nested one recurses (its
/// derivative part is phi'(x) as the inner type times the derivatives of x); a SecondOrderScalar takes d[0..2].
/// Exact to the order supplied.
template <class T>
struct is_second_order : std::false_type {};
template <int N>
struct is_second_order<SecondOrderScalar<N>> : std::true_type {};

template <class T>
T compose(const T& x, const double* d, int order) {
  if constexpr (is_second_order<T>::value) {
    return x.apply(d[0], order >= 1 ? d[1] : 0.0, order >= 2 ? d[2] : 0.0);
  } else if constexpr (!is_autodiff<T>::value) {
    (void)x;
    (void)order;
    return T(d[0]);
  } else {
    using Inner = typename T::Real;
    const Inner value = compose<Inner>(x.value(), d, order);
    if (order < 1) return T(value, x.derivatives() * Inner(0.0));
    const Inner slope = compose<Inner>(x.value(), d + 1, order - 1);
    return T(value, x.derivatives() * slope);
  }
}
}  // namespace detail

/// beta^-1(AoA) = sum_k a_k cos(2k AoA), beta_L^-1(AoA) = sum_k b_k sin(2k AoA) (ballistic_fit.hpp). The series
/// and its first two derivatives are summed on doubles (cos/sin(2(k+1)AoA) by angle addition) and composed onto
/// the scalar type (detail::compose), so automatic differentiation pays for one function, not for 2 x 16 terms.
struct SatelliteAeroFit {
  std::vector<double> inverse_beta_cos;       //!< a_0..a_ND [m^2/kg]
  std::vector<double> inverse_beta_lift_sin;  //!< b_1..b_NL [m^2/kg]

  /// Values and derivatives d^j/dAoA^j (j = 0..2) of beta^-1 and beta_L^-1 at a plain AoA [rad].
  void evaluate_plain(double aoa_rad, double drag[3], double lift[3]) const {
    const double c1 = std::cos(2.0 * aoa_rad), s1 = std::sin(2.0 * aoa_rad);
    drag[0] = inverse_beta_cos.empty() ? 0.0 : inverse_beta_cos[0];
    drag[1] = drag[2] = 0.0;
    lift[0] = lift[1] = lift[2] = 0.0;
    double ck = c1, sk = s1;
    const std::size_t n =
        std::max(inverse_beta_cos.empty() ? std::size_t{0} : inverse_beta_cos.size() - 1, inverse_beta_lift_sin.size());
    for (std::size_t k = 1; k <= n; ++k) {
      const double w = 2.0 * static_cast<double>(k);
      if (k < inverse_beta_cos.size()) {
        const double a = inverse_beta_cos[k];
        drag[0] += a * ck;
        drag[1] -= a * w * sk;
        drag[2] -= a * w * w * ck;
      }
      if (k <= inverse_beta_lift_sin.size()) {
        const double b = inverse_beta_lift_sin[k - 1];
        lift[0] += b * sk;
        lift[1] += b * w * ck;
        lift[2] -= b * w * w * sk;
      }
      const double c_next = ck * c1 - sk * s1;
      const double s_next = sk * c1 + ck * s1;
      ck = c_next;
      sk = s_next;
    }
  }

  template <class T>
  void evaluate(const T& aoa_rad, T& inverse_beta, T& inverse_beta_lift) const {
    double drag[3], lift[3];
    evaluate_plain(astro::scalar_value(aoa_rad), drag, lift);
    inverse_beta = detail::compose(aoa_rad, drag, 2);
    inverse_beta_lift = detail::compose(aoa_rad, lift, 2);
  }
};

/// Everything the plant needs besides the state: constants, fitted density and aerodynamics, inertias.
struct TraubModel {
  double mu_m3_s2 = astro::constants::kMuEarth;
  astro::J2Field j2_field;  //!< J2 and R_e of the secular rates (Eq. 37) and of the mean/osculating map
  double earth_rotation_rad_s = astro::constants::kEarthRotationRate;
  astro::AnalyticDensityModel density_model;
  astro::AnalyticDensityCoefficients density;  //!< fitted Eq. 28 coefficients
  SatelliteAeroFit chief_aero, deputy_aero;
  double chief_inertia_z_kg_m2 = 0.0412;  //!< I_z (Traub Eq. 43)
  double deputy_inertia_z_kg_m2 = 0.0412;
};

/// Aerodynamics of one satellite at its mean elements and yaw.
template <class T>
struct SatelliteAeroState {
  OsculatingStateT<T> osc;
  Vec3T<T> v_rel_eci_m_s;
  Vec3T<T> force_eci_m_s2;  //!< specific aerodynamic force (drag + lift) [m/s^2]
  T aoa_rad;                //!< signed angle of attack
  T density_kg_m3;
  T inverse_beta_m2_kg;
  T inverse_beta_lift_m2_kg;
};

template <class T>
SatelliteAeroState<T> satellite_aero_state(const TraubModel& model, const SatelliteAeroFit& fit,
                                           const astro::NsVector<T>& mean, const T& psi_rad) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  SatelliteAeroState<T> s;
  s.osc = mean_to_osculating_state(mean, model.mu_m3_s2, model.j2_field);
  const Vec3T<T>& r = s.osc.r_eci_m;
  const Vec3T<T>& v = s.osc.v_eci_m_s;
  Vec3T<T> omega_cross_r;
  omega_cross_r << T(-model.earth_rotation_rad_s) * r(1), T(model.earth_rotation_rad_s) * r(0), T(0);
  s.v_rel_eci_m_s = v - omega_cross_r;  // Traub Eq. 2 without wind
  // Frenet triad (Traub Eq. 10) of the inertial velocity, then the yawed body axes.
  const Vec3T<T> t_hat = v / v.norm();
  const Vec3T<T> h = r.cross(v);
  const Vec3T<T> w_hat = h / h.norm();
  const Vec3T<T> n_hat = t_hat.cross(w_hat);
  const T cp = cos(psi_rad), sp = sin(psi_rad);
  const Vec3T<T> x_b = cp * t_hat - sp * w_hat;
  const Vec3T<T> y_b = -sp * t_hat - cp * w_hat;
  const Vec3T<T> z_b = -n_hat;
  const Vec3T<T>& vr = s.v_rel_eci_m_s;
  s.aoa_rad = atan2(-vr.dot(y_b), vr.dot(x_b));
  fit.evaluate(s.aoa_rad, s.inverse_beta_m2_kg, s.inverse_beta_lift_m2_kg);
  s.density_kg_m3 = model.density_model.density(model.density, s.osc.u_rad, s.osc.r_m, s.osc.i_rad);
  const T speed = vr.norm();
  const T q = T(0.5) * s.density_kg_m3 * speed * speed;
  const Vec3T<T> zxv = z_b.cross(vr);
  const Vec3T<T> e_l = zxv / zxv.norm();
  s.force_eci_m_s2 = (-T(0.5) * s.density_kg_m3 * s.inverse_beta_m2_kg * speed) * vr +
                     (q * s.inverse_beta_lift_m2_kg) * e_l;  // Traub Eq. 1, 5, 8
  return s;
}

/// Rows x_hat, y_hat, z_hat of the LVLH frame (Traub Eq. 9) in ECI.
template <class T>
Eigen::Matrix<T, 3, 3> lvlh_rows(const Vec3T<T>& r, const Vec3T<T>& v) {
  const Vec3T<T> x = r / r.norm();
  const Vec3T<T> h = r.cross(v);
  const Vec3T<T> z = h / h.norm();
  const Vec3T<T> y = z.cross(x);
  Eigen::Matrix<T, 3, 3> m;
  m.row(0) = x.transpose();
  m.row(1) = y.transpose();
  m.row(2) = z.transpose();
  return m;
}

/// What the chief contributes to the rates: P = B(E_C) M(E_C) (the GVE input matrix times the rotation ECI ->
/// chief LVLH, 6 x 3), the chief's ECI force F_C, the secular J2 rates (Eq. 37) and A(E_C) (Appendix B).
template <class T>
struct ChiefTerms {
  Eigen::Matrix<T, 6, 3> p;
  Vec3T<T> force_eci;
  astro::NsVector<T> j2_rates;
};

template <class T>
ChiefTerms<T> chief_terms(const TraubModel& model, const astro::NsVector<T>& chief, const T& psi_c) {
  const SatelliteAeroState<T> c = satellite_aero_state(model, model.chief_aero, chief, psi_c);
  const Eigen::Matrix<T, 3, 3> to_lvlh = lvlh_rows(c.osc.r_eci_m, c.osc.v_eci_m_s);
  // B at the chief's mean true argument of latitude, solved with second-order-exact derivatives.
  const T u_chief = true_argument_of_latitude_2nd(chief(astro::ns_index::kLambda), chief(astro::ns_index::kQ1),
                                                  chief(astro::ns_index::kQ2));
  const astro::GveMatrix<T> b = astro::gve_input_matrix_at_true_latitude(chief, u_chief, model.mu_m3_s2);
  ChiefTerms<T> out;
  out.p = b * to_lvlh;
  out.force_eci = c.force_eci_m_s2;
  out.j2_rates = astro::j2_secular_rates(chief, model.mu_m3_s2, model.j2_field);
  return out;
}

/// The rates of the 12 orbital states, (delta E', E_C'), given (delta E, E_C, psi_C, psi_D):
///   delta E' = A(E_C) delta E + P (F_D - F_C),   E_C' = f_J2(E_C) + P F_C   (Eq. 34-37).
template <class T>
Eigen::Matrix<T, 12, 1> traub_orbital_rates(const TraubModel& model, const astro::NsVector<T>& delta_e,
                                            const astro::NsVector<T>& chief, const T& psi_c, const T& psi_d) {
  const astro::NsVector<T> deputy = chief + delta_e;  // Traub Eq. 33
  const ChiefTerms<T> c = chief_terms(model, chief, psi_c);
  const SatelliteAeroState<T> d = satellite_aero_state(model, model.deputy_aero, deputy, psi_d);
  const astro::NsJacobian<T> a = astro::differential_dynamics_matrix(chief, model.mu_m3_s2, model.j2_field);
  Eigen::Matrix<T, 12, 1> out;
  out.template head<6>() = a * delta_e + c.p * (d.force_eci_m_s2 - c.force_eci);  // Eq. 34, 35
  out.template tail<6>() = c.j2_rates + c.p * c.force_eci;                        // Eq. 36
  return out;
}

/// Full right-hand side of Eq. 32-38 (16 rates) on plain doubles.
Eigen::Matrix<double, 16, 1> traub_rates(const TraubModel& model, const Eigen::Matrix<double, 16, 1>& x,
                                         const Eigen::Vector2d& u);

/// Same, with the Jacobian [df/dx, df/du] (16 x 18) by forward-mode automatic differentiation
/// (Eigen::AutoDiffScalar over the 14 aerodynamic inputs; the yaw-rate rows are linear and filled directly).
void traub_rates_jacobian(const TraubModel& model, const Eigen::Matrix<double, 16, 1>& x, const Eigen::Vector2d& u,
                          Eigen::Matrix<double, 16, 1>& f, Eigen::Matrix<double, 16, 18>& jac);

/// Hessian of sum_r w_r f_r with respect to (x, u) (18 x 18), by second-order forward-mode automatic differentiation
/// (second_order_scalar.hpp) on the structure of Eq. 34-36: with c = (E_C, psi_C), d = (E_D, psi_D) = (E_C + delta E,
/// psi_D) and
///   L = w1^T A(E_C) delta E + g(c)^T F_D(d) + (w2 - w1)^T P(c) F_C(c) + w2^T f_J2(E_C),   g = P^T w1,
/// the chief part (7 inputs) and the deputy part (7 inputs) are differentiated twice separately, the coupling
/// is grad g (x) grad F_D, and the linear map (delta E, E_C, psi) -> (c, d) carries the blocks to the state.
void traub_rates_hessian(const TraubModel& model, const Eigen::Matrix<double, 16, 1>& x, const Eigen::Vector2d& u,
                         const Eigen::Matrix<double, 16, 1>& weights, Eigen::Matrix<double, 18, 18>& hess);

/// Angle of attack [rad] of chief and deputy at a state (for reports).
Eigen::Vector2d traub_angles_of_attack(const TraubModel& model, const Eigen::Matrix<double, 16, 1>& x);

}  // namespace dragfleet::planner3d
