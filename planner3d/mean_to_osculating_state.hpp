#pragma once
// Brouwer-Lyddane mean nearly-nonsingular elements -> osculating ECI position and velocity, templated on the scalar
// so that the planner's automatic differentiation runs through it (Traub Sec. 3.2.1: "From the mean non-singular
// elements, mean Keplerian elements as well as in a second conversion step their osculating counterparts can be
// obtained. In a last conversion, these can be mapped into the osculating inertial position and velocity").
//
// The first-order J2 map is Schaub & Junkins, Analytical Mechanics of Space Systems, Appendix F (Eqs. F.1,
// F.3-F.22) with gamma2 = +J2/2 (Re/a)^2, written exactly as astro/elements/brouwer_lyddane.cpp writes it (Lyddane
// recombination of e, M and of i, Omega; the -e de1/(eta^2 tan i) term without the 1/tan i). That double-only
// implementation is the reference: tests/planner3d/test_traub_dynamics.cpp checks this template against
// astro::mean_to_cartesian to rounding. Angles are never wrapped here (only their sines and cosines are used).
// The true anomaly comes from Kepler's equation in (q1, q2) (true_argument_of_latitude.hpp: exact first and second
// derivatives under second-order automatic differentiation). Singular for e = 0 exactly (omega = atan2(q2, q1)); the
// planner's orbits have e ~ 1e-3.
//
// Osculating position and velocity from the osculating (a, lambda, i, q1, q2, Omega), u the true argument of
// latitude, p = a (1 - q1^2 - q2^2), h = sqrt(mu p):
//   r = p / (1 + q1 cos u + q2 sin u)                                          (Traub Eq. A.7)
//   r_vec = r (cos O cos u - sin O sin u cos i, sin O cos u + cos O sin u cos i, sin u sin i)
//   v_vec = (h/p)(q1 sin u - q2 cos u) r_hat + (h/p)(1 + q1 cos u + q2 sin u) theta_hat,
//   theta_hat = (-cos O sin u - sin O cos u cos i, -sin O sin u + cos O cos u cos i, cos u sin i).
#include <Eigen/Core>
#include <cmath>

#include "astro/relative/j2_secular_rates.hpp"
#include "astro/relative/nonsingular_vector.hpp"
#include "planner3d/true_argument_of_latitude.hpp"

namespace dragfleet::planner3d {

template <class T>
using Vec3T = Eigen::Matrix<T, 3, 1>;

/// Osculating ECI state of a Brouwer mean element set (see the header comment).
template <class T>
struct OsculatingStateT {
  Vec3T<T> r_eci_m;
  Vec3T<T> v_eci_m_s;
  T u_rad;  //!< osculating true argument of latitude
  T i_rad;  //!< osculating inclination
  T r_m;    //!< |r|
};

/// Osculating nearly-nonsingular elements (a, lambda, i, q1, q2, Omega) of mean ones, S&J Appendix F.
template <class T>
astro::NsVector<T> mean_to_osculating_elements(const astro::NsVector<T>& mean, const astro::J2Field& field) {
  using std::asin;
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  using namespace astro::ns_index;
  const T& a = mean(kA);
  const T& q1 = mean(kQ1);
  const T& q2 = mean(kQ2);
  const T& inc = mean(kI);
  const T& raan = mean(kRaan);
  const T e2 = q1 * q1 + q2 * q2;
  const T e = sqrt(e2);
  const T w = atan2(q2, q1);
  const T u_mean = true_argument_of_latitude_2nd(mean(kLambda), q1, q2);
  const T mm = mean(kLambda) - w;  // mean anomaly
  const T f = u_mean - w;          // true anomaly, same revolution as M
  const T ratio = T(field.radius_m) / a;
  const T gamma2 = T(0.5 * field.j2) * ratio * ratio;  // (F.1)

  const T c = cos(inc), s = sin(inc);
  const T c2 = c * c, c4 = c2 * c2, c6 = c4 * c2;
  const T s2 = T(1) - c2;
  const T dd = T(1) - T(5) * c2;               // critical-inclination divisor
  const T aa = s2 * (T(1) - T(15) * c2) / dd;  // = 1 - 11 c^2 - 40 c^4 / D
  const T eta2 = T(1) - e2;
  const T eta = sqrt(eta2);
  const T eta3 = eta2 * eta;
  const T eta6 = eta3 * eta3;
  const T gp = gamma2 / (eta2 * eta2);  // (F.3)
  const T cf = cos(f), sf = sin(f);
  const T a_r = (T(1) + e * cf) / eta2;  // (F.6)
  const T a_r3 = a_r * a_r * a_r;
  const T c2w = cos(T(2) * w), s2w = sin(T(2) * w);
  const T c2wf = cos(T(2) * w + f), s2wf = sin(T(2) * w + f);
  const T c2w2f = cos(T(2) * w + T(2) * f), s2w2f = sin(T(2) * w + T(2) * f);
  const T c2w3f = cos(T(2) * w + T(3) * f), s2w3f = sin(T(2) * w + T(3) * f);
  const T centre = f - mm + e * sf;

  const T a_new = a + a * gamma2 * ((T(3) * c2 - T(1)) * (a_r3 - T(1) / eta3) + T(3) * s2 * a_r3 * c2w2f);  // F.7
  const T de1 = gp / T(8) * e * eta2 * aa * c2w;                                                            // F.8
  const T cf2 = cf * cf, cf3 = cf2 * cf;
  const T de =
      de1 +
      eta2 / T(2) *
          (gamma2 * ((T(3) * c2 - T(1)) / eta6 * (e * eta + e / (T(1) + eta) + T(3) * cf + T(3) * e * cf2 + e2 * cf3) +
                     T(3) * s2 / eta6 * (e + T(3) * cf + T(3) * e * cf2 + e2 * cf3) * c2w2f) -
           gp * s2 * (T(3) * c2wf + c2w3f));  // F.9
  const T di = -gp / T(8) * e2 * (T(1) - T(15) * c2) / dd * c2w * s * c +
               gp / T(2) * c * s * (T(3) * c2w2f + T(3) * e * c2wf + e * c2w3f);  // F.10
  const T eta3_minus_1 = -e2 * (eta2 + eta + T(1)) / (T(1) + eta);
  const T long_period_l = gp / T(8) * eta3_minus_1 * aa -
                          gp / T(16) * e2 * (T(1) - T(33) * c2 - T(200) * c4 / dd - T(400) * c6 / (dd * dd));
  const T node_long_period = -gp / T(8) * e2 * c * (T(11) + T(80) * c2 / dd + T(200) * c4 / (dd * dd)) * s2w;
  const T short_combo = T(3) * s2w2f + T(3) * e * s2wf + e * s2w3f;
  const T node_short_period = -gp / T(2) * c * (T(6) * centre - short_combo);
  const T l_new = mm + w + raan + long_period_l * s2w +
                  gp / T(4) * (-T(6) * dd * centre + (T(3) - T(5) * c2) * short_combo) + node_long_period +
                  node_short_period;  // F.11
  const T ar2eta2 = a_r * a_r * eta2;
  const T edm = gp / T(8) * e * eta3 * aa * s2w -
                gp / T(4) * eta3 *
                    (T(2) * (T(3) * c2 - T(1)) * (ar2eta2 + a_r + T(1)) * sf +
                     T(3) * s2 * ((-ar2eta2 - a_r + T(1)) * s2wf + (ar2eta2 + a_r + T(1) / T(3)) * s2w3f));  // F.12
  const T d_omega = node_long_period + node_short_period;                                                    // F.13
  const T sm = sin(mm), cm = cos(mm);
  const T d1 = (e + de) * sm + edm * cm;  // F.14-F.17
  const T d2 = (e + de) * cm - edm * sm;
  const T sh = sin(inc / T(2)), ch = cos(inc / T(2));
  const T so = sin(raan), co = cos(raan);
  const T d3 = (sh + ch * di / T(2)) * so + sh * d_omega * co;  // F.18-F.21
  const T d4 = (sh + ch * di / T(2)) * co - sh * d_omega * so;

  const T e_osc = sqrt(d1 * d1 + d2 * d2);
  const T m_osc = atan2(d1, d2);
  T raan_osc = atan2(d3, d4);
  // Keep the node in the revolution of the mean node (atan2 returns (-pi, pi]): only matters for continuity of
  // lambda below, whose value enters through sines and cosines only.
  const double two_pi = 2.0 * std::acos(-1.0);
  raan_osc += T(two_pi * std::round((astro::scalar_value(raan) - astro::scalar_value(raan_osc)) / two_pi));
  const T i_osc = T(2) * asin(sqrt(d3 * d3 + d4 * d4));
  const T w_osc = l_new - m_osc - raan_osc;  // F.22

  astro::NsVector<T> out;
  out(kA) = a_new;
  out(kLambda) = m_osc + w_osc;
  out(kI) = i_osc;
  out(kQ1) = e_osc * cos(w_osc);
  out(kQ2) = e_osc * sin(w_osc);
  out(kRaan) = raan_osc;
  return out;
}

/// Position and velocity of osculating nearly-nonsingular elements (header comment).
template <class T>
OsculatingStateT<T> nonsingular_to_state(const astro::NsVector<T>& osc, double mu_m3_s2) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  using namespace astro::ns_index;
  const T& q1 = osc(kQ1);
  const T& q2 = osc(kQ2);
  const T u = true_argument_of_latitude_2nd(osc(kLambda), q1, q2);
  const T p = osc(kA) * (T(1) - q1 * q1 - q2 * q2);
  const T h = sqrt(T(mu_m3_s2) * p);
  const T su = sin(u), cu = cos(u);
  const T w = T(1) + q1 * cu + q2 * su;
  const T r = p / w;
  const T ci = cos(osc(kI)), si = sin(osc(kI));
  const T co = cos(osc(kRaan)), so = sin(osc(kRaan));
  Vec3T<T> r_hat, t_hat;
  r_hat << co * cu - so * su * ci, so * cu + co * su * ci, su * si;
  t_hat << -co * su - so * cu * ci, -so * su + co * cu * ci, cu * si;
  const T vr = h / p * (q1 * su - q2 * cu);
  const T vt = h / p * w;
  OsculatingStateT<T> out;
  out.r_eci_m = r * r_hat;
  out.v_eci_m_s = vr * r_hat + vt * t_hat;
  out.u_rad = u;
  out.i_rad = osc(kI);
  out.r_m = r;
  return out;
}

/// Mean elements -> osculating ECI state (S&J Appendix F, then the Keplerian map).
template <class T>
OsculatingStateT<T> mean_to_osculating_state(const astro::NsVector<T>& mean, double mu_m3_s2,
                                             const astro::J2Field& field) {
  return nonsingular_to_state(mean_to_osculating_elements(mean, field), mu_m3_s2);
}

}  // namespace dragfleet::planner3d
