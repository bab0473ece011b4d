#include "planner3d/traub_dynamics.hpp"

#include <unsupported/Eigen/AutoDiff>

namespace dragfleet::planner3d {

namespace {

using namespace traub_index;

template <class T>
Eigen::Matrix<T, 12, 1> orbital_rates_of(const TraubModel& model, const Eigen::Matrix<T, kAeroInputs, 1>& in) {
  const astro::NsVector<T> delta_e = in.template segment<6>(0);
  const astro::NsVector<T> chief = in.template segment<6>(6);
  return traub_orbital_rates(model, delta_e, chief, in(12), in(13));
}

/// The 14 AD inputs (delta E, E_C, psi_C, psi_D) from the state.
Eigen::Matrix<double, kAeroInputs, 1> aero_inputs(const Eigen::Matrix<double, 16, 1>& x) {
  Eigen::Matrix<double, kAeroInputs, 1> in;
  in.segment<12>(0) = x.segment<12>(0);
  in(12) = x(kPsiC);
  in(13) = x(kPsiD);
  return in;
}

/// Column of the state vector for AD input k.
constexpr int state_of_input(int k) { return k < 12 ? k : (k == 12 ? kPsiC : kPsiD); }

void fill_attitude_rows(const TraubModel& model, const Eigen::Matrix<double, 16, 1>& x, const Eigen::Vector2d& u,
                        Eigen::Matrix<double, 16, 1>& f) {
  f(kPsiC) = x(kPsiDotC);
  f(kPsiDotC) = u(kUC) / model.chief_inertia_z_kg_m2;  // Eq. 38 as I_z psi'' = u (header)
  f(kPsiD) = x(kPsiDotD);
  f(kPsiDotD) = u(kUD) / model.deputy_inertia_z_kg_m2;
}

}  // namespace

Eigen::Matrix<double, 16, 1> traub_rates(const TraubModel& model, const Eigen::Matrix<double, 16, 1>& x,
                                         const Eigen::Vector2d& u) {
  Eigen::Matrix<double, 16, 1> f;
  f.head<12>() = orbital_rates_of<double>(model, aero_inputs(x));
  fill_attitude_rows(model, x, u, f);
  return f;
}

void traub_rates_jacobian(const TraubModel& model, const Eigen::Matrix<double, 16, 1>& x, const Eigen::Vector2d& u,
                          Eigen::Matrix<double, 16, 1>& f, Eigen::Matrix<double, 16, 18>& jac) {
  using Deriv = Eigen::Matrix<double, kAeroInputs, 1>;
  using Ad = Eigen::AutoDiffScalar<Deriv>;
  const Eigen::Matrix<double, kAeroInputs, 1> in = aero_inputs(x);
  Eigen::Matrix<Ad, kAeroInputs, 1> ad_in;
  for (int k = 0; k < kAeroInputs; ++k) ad_in(k) = Ad(in(k), kAeroInputs, k);
  const Eigen::Matrix<Ad, 12, 1> out = orbital_rates_of<Ad>(model, ad_in);
  jac.setZero();
  for (int r = 0; r < 12; ++r) {
    f(r) = out(r).value();
    for (int k = 0; k < kAeroInputs; ++k) jac(r, state_of_input(k)) = out(r).derivatives()(k);
  }
  fill_attitude_rows(model, x, u, f);
  jac(kPsiC, kPsiDotC) = 1.0;
  jac(kPsiD, kPsiDotD) = 1.0;
  jac(kPsiDotC, 16 + kUC) = 1.0 / model.chief_inertia_z_kg_m2;
  jac(kPsiDotD, 16 + kUD) = 1.0 / model.deputy_inertia_z_kg_m2;
}

namespace {

/// Second-order forward scalar over N inputs (value, gradient, Hessian).
template <int N>
using Outer = SecondOrderScalar<N>;

/// Seeds x(k) as input number k.
template <int N>
Outer<N> seed2(double value, int k) {
  return Outer<N>::variable(value, k);
}

template <int N>
Eigen::Matrix<double, N, N> hessian_of(const Outer<N>& y) {
  Eigen::Matrix<double, N, N> h;
  for (int a = 0; a < N; ++a) {
    for (int b = 0; b < N; ++b) h(a, b) = y.hessian(a, b);
  }
  return h;
}

template <int N>
Eigen::Matrix<double, N, 1> gradient_of(const Outer<N>& y) {
  Eigen::Matrix<double, N, 1> g;
  for (int a = 0; a < N; ++a) g(a) = y.gradient(a);
  return g;
}

}  // namespace

void traub_rates_hessian(const TraubModel& model, const Eigen::Matrix<double, 16, 1>& x, const Eigen::Vector2d& /*u*/,
                         const Eigen::Matrix<double, 16, 1>& weights, Eigen::Matrix<double, 18, 18>& hess) {
  const Eigen::Matrix<double, 6, 1> w1 = weights.segment<6>(kDeltaE);
  const Eigen::Matrix<double, 6, 1> w2 = weights.segment<6>(kChief);
  const astro::NsVector<double> delta_e = x.segment<6>(kDeltaE);
  const astro::NsVector<double> chief = x.segment<6>(kChief);
  const astro::NsVector<double> deputy = chief + delta_e;
  // Values first: F_D and g = P^T w1 enter the other half as constants.
  const ChiefTerms<double> c0 = chief_terms(model, chief, x(kPsiC));
  const Vec3T<double> fd0 = satellite_aero_state(model, model.deputy_aero, deputy, x(kPsiD)).force_eci_m_s2;
  const Vec3T<double> g0 = c0.p.transpose() * w1;

  // Chief half: s_c(c) = (w2 - w1)^T P F_C + w2^T f_J2 + F_D0^T P^T w1, and g(c) with its gradient.
  using O7 = Outer<7>;
  astro::NsVector<O7> chief_ad;
  for (int k = 0; k < 6; ++k) chief_ad(k) = seed2<7>(chief(k), k);
  const O7 psi_c = seed2<7>(x(kPsiC), 6);
  const ChiefTerms<O7> c = chief_terms(model, chief_ad, psi_c);
  Eigen::Matrix<O7, 6, 1> w1o, w21o;
  for (int k = 0; k < 6; ++k) {
    w1o(k) = O7(w1(k));
    w21o(k) = O7(w2(k) - w1(k));
  }
  const Vec3T<O7> g = c.p.transpose() * w1o;
  O7 s_c = (c.p * c.force_eci).dot(w21o);
  for (int k = 0; k < 6; ++k) s_c += O7(w2(k)) * c.j2_rates(k);
  for (int k = 0; k < 3; ++k) s_c += O7(fd0(k)) * g(k);
  const Eigen::Matrix<double, 7, 7> h_cc = hessian_of<7>(s_c);
  Eigen::Matrix<double, 3, 7> grad_g;
  for (int k = 0; k < 3; ++k) grad_g.row(k) = gradient_of<7>(g(k)).transpose();

  // Deputy half: s_d(d) = g0^T F_D(d), and F_D with its Jacobian.
  astro::NsVector<O7> dep_ad;
  for (int k = 0; k < 6; ++k) dep_ad(k) = seed2<7>(deputy(k), k);
  const O7 psi_d = seed2<7>(x(kPsiD), 6);
  const Vec3T<O7> fd = satellite_aero_state(model, model.deputy_aero, dep_ad, psi_d).force_eci_m_s2;
  O7 s_d = O7(0.0);
  for (int k = 0; k < 3; ++k) s_d += O7(g0(k)) * fd(k);
  const Eigen::Matrix<double, 7, 7> h_dd = hessian_of<7>(s_d);
  Eigen::Matrix<double, 3, 7> jac_fd;
  for (int k = 0; k < 3; ++k) jac_fd.row(k) = gradient_of<7>(fd(k)).transpose();
  const Eigen::Matrix<double, 7, 7> h_cd = grad_g.transpose() * jac_fd;  // d^2 (g^T F_D) / dc dd

  // A term: s_A = w1^T A(E_C) delta E; second derivatives in E_C (delta E fixed) and the mixed block dA^T w1.
  using O6 = Outer<6>;
  astro::NsVector<O6> chief6;
  for (int k = 0; k < 6; ++k) chief6(k) = seed2<6>(chief(k), k);
  const astro::NsJacobian<O6> a = astro::differential_dynamics_matrix(chief6, model.mu_m3_s2, model.j2_field);
  O6 s_a = O6(0.0);
  Eigen::Matrix<double, 6, 6> mixed;  // d^2 s_A / d(delta E_j) d(E_C,k) = sum_i w1_i dA_ij/dE_C,k
  for (int j = 0; j < 6; ++j) {
    O6 v = O6(0.0);
    for (int i = 0; i < 6; ++i) v += O6(w1(i)) * a(i, j);
    s_a += v * O6(delta_e(j));
    mixed.row(j) = gradient_of<6>(v).transpose();
  }
  const Eigen::Matrix<double, 6, 6> h_aa = hessian_of<6>(s_a);

  // Assemble on the state: c = (E_C, psi_C) at state columns (6..11, 12); d = (E_C + delta E, psi_D) at
  // (0..5 and 6..11, 14).
  Eigen::Matrix<double, 7, 16> sc = Eigen::Matrix<double, 7, 16>::Zero();
  Eigen::Matrix<double, 7, 16> sd = Eigen::Matrix<double, 7, 16>::Zero();
  for (int k = 0; k < 6; ++k) {
    sc(k, kChief + k) = 1.0;
    sd(k, kChief + k) = 1.0;
    sd(k, kDeltaE + k) = 1.0;
  }
  sc(6, kPsiC) = 1.0;
  sd(6, kPsiD) = 1.0;
  Eigen::Matrix<double, 16, 16> h = sc.transpose() * h_cc * sc + sd.transpose() * h_dd * sd +
                                    sc.transpose() * h_cd * sd + sd.transpose() * h_cd.transpose() * sc;
  h.block<6, 6>(kChief, kChief) += h_aa;
  h.block<6, 6>(kDeltaE, kChief) += mixed;
  h.block<6, 6>(kChief, kDeltaE) += mixed.transpose();
  hess.setZero();
  hess.topLeftCorner<16, 16>() = 0.5 * (h + h.transpose());
}

Eigen::Vector2d traub_angles_of_attack(const TraubModel& model, const Eigen::Matrix<double, 16, 1>& x) {
  const astro::NsVector<double> delta_e = x.segment<6>(kDeltaE);
  const astro::NsVector<double> chief = x.segment<6>(kChief);
  const astro::NsVector<double> deputy = chief + delta_e;
  const auto c = satellite_aero_state(model, model.chief_aero, chief, x(kPsiC));
  const auto d = satellite_aero_state(model, model.deputy_aero, deputy, x(kPsiD));
  return Eigen::Vector2d(c.aoa_rad, d.aoa_rad);
}

}  // namespace dragfleet::planner3d
