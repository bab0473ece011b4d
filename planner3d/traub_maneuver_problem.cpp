#include "planner3d/traub_maneuver_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unsupported/Eigen/AutoDiff>

#include "astro/core/errors.hpp"

namespace dragfleet::planner3d {

namespace {

using namespace traub_index;
constexpr double kRe = astro::constants::kEarthRadius;
constexpr double kInf = std::numeric_limits<double>::infinity();

void require(bool ok, const std::string& what) {
  if (!ok) throw InvalidArgument("TraubManeuverSpec: " + what);
}

std::string num(double v) { return std::to_string(v); }

/// Scale of each state in its own units ("metre-equivalents": angles x R_E).
Eigen::VectorXd state_scale() {
  Eigen::VectorXd s(kStateDim);
  s << 100.0, 1e3 / kRe, 100.0 / kRe, 100.0 / kRe, 100.0 / kRe, 100.0 / kRe,  // delta E
      1e3, 1.0, 1e3 / kRe, 1e3 / kRe, 1e3 / kRe, 1e-2,                        // E_C
      1.0, 1e-3, 1.0, 1e-3;                                                   // yaw, yaw rate
  return s;
}

}  // namespace

void TraubManeuverSpec::validate() const {
  require(chief_initial.allFinite(), "chief initial elements must be finite");
  require(chief_initial(astro::ns_index::kA) > astro::constants::kWgs84A + 100e3,
          "chief semi-major axis " + num(chief_initial(0)) + " m is below 100 km altitude");
  const double e2 = chief_initial(3) * chief_initial(3) + chief_initial(4) * chief_initial(4);
  require(e2 < 0.01, "chief eccentricity " + num(std::sqrt(e2)) + " outside the near-circular range (< 0.1)");
  require(e2 > 0.0, "chief eccentricity must be > 0 (the Brouwer map uses omega = atan2(q2, q1))");
  require(std::abs(std::sin(chief_initial(2))) > 1e-3, "equatorial chief orbit: nonsingular elements are singular");
  require(std::isfinite(tf_min_s) && std::isfinite(tf_max_s) && std::isfinite(tf_guess_s) && tf_min_s > 0.0,
          "final-time bounds must be finite and > 0");
  require(tf_min_s <= tf_max_s,
          "final-time bounds inverted: t_f,min = " + num(tf_min_s) + " s > t_f,max = " + num(tf_max_s) + " s");
  require(tf_guess_s >= tf_min_s && tf_guess_s <= tf_max_s,
          "t_f guess " + num(tf_guess_s) + " s outside [" + num(tf_min_s) + ", " + num(tf_max_s) + "] s");
  require(psi_max_rad > 0.0 && psi_max_rad <= 0.5 * astro::constants::kPi + 1e-12,
          "psi_max must be in (0, 90 deg], got " + num(psi_max_rad) + " rad");
  require(psi_dot_max_rad_s > 0.0 && std::isfinite(psi_dot_max_rad_s), "psi_dot_max must be finite and > 0");
  require(chief_torque_max_n_m > 0.0 && deputy_torque_max_n_m > 0.0 && std::isfinite(chief_torque_max_n_m) &&
              std::isfinite(deputy_torque_max_n_m),
          "wheel torque limits must be finite and > 0");
  require(model.chief_inertia_z_kg_m2 > 0.0 && model.deputy_inertia_z_kg_m2 > 0.0, "inertias must be > 0");
  require(!model.chief_aero.inverse_beta_cos.empty() && !model.deputy_aero.inverse_beta_cos.empty(),
          "aerodynamic fits are missing");
  require(model.density.A_kg_m3 > 0.0 && model.density.D_m < 0.0, "density coefficients must have A > 0, D < 0");
  require(std::isfinite(terminal_tolerance_m) && terminal_tolerance_m >= 0.0,
          "terminal tolerance must be finite and >= 0, got " + num(terminal_tolerance_m) + " m");
  if (initial_state) {
    require(initial_state->allFinite(), "initial state must be finite");
    require((initial_state->segment<6>(kChief) - chief_initial).cwiseAbs().maxCoeff() == 0.0,
            "the initial state's chief elements must equal chief_initial");
    require(std::abs((*initial_state)(kPsiC)) <= psi_max_rad && std::abs((*initial_state)(kPsiD)) <= psi_max_rad,
            "initial yaw outside +-psi_max");
    require(std::abs((*initial_state)(kPsiDotC)) <= psi_dot_max_rad_s &&
                std::abs((*initial_state)(kPsiDotD)) <= psi_dot_max_rad_s,
            "initial yaw rate outside +-psi_dot_max");
  }
  if (guess_trajectory) {
    require(guess_trajectory->state_dim() == kStateDim && guess_trajectory->control_dim() == kControlDim,
            "guess trajectory dimensions do not match the plant");
    require(guess_offset_s >= 0.0 && guess_offset_s < guess_trajectory->final_time(),
            "guess offset " + num(guess_offset_s) + " s outside the guess trajectory [0, " +
                num(guess_trajectory->final_time()) + ") s");
  }
}

TraubManeuverProblem::TraubManeuverProblem(TraubManeuverSpec spec) : spec_(std::move(spec)) {
  spec_.validate();
  x0_.setZero();
  x0_.segment<6>(kChief) = spec_.chief_initial;
  x0_.segment<6>(kDeltaE) =
      astro::formation_to_element_differences(spec_.initial_formation, spec_.chief_initial, spec_.model.mu_m3_s2);
  if (spec_.initial_state) x0_ = *spec_.initial_state;
  if (spec_.guess_trajectory) {
    // Warm start: the trajectory in force mapped onto [0, t_f,guess] (20 s spacing), shifted to start at x(0).
    const CollocatedTrajectory& g = *spec_.guess_trajectory;
    const int n = std::max(10, static_cast<int>(std::ceil(spec_.tf_guess_s / 20.0)));
    Eigen::Matrix<double, 16, 1> shift = x0_ - Eigen::Matrix<double, 16, 1>(g.state(spec_.guess_offset_s));
    shift.segment<4>(kPsiC).setZero();  // the yaw states are the plan's own (x(0) carries them)
    guess_states_.reserve(n + 1);
    guess_controls_.reserve(n + 1);
    for (int k = 0; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      const double t = spec_.guess_offset_s + s * spec_.tf_guess_s;
      Eigen::Matrix<double, 16, 1> x = g.state(t);
      x += (1.0 - s) * shift;
      if (k == 0) x = x0_;
      guess_states_.push_back(x);
      guess_controls_.push_back(Eigen::Vector2d(g.control(t)));
    }
    return;
  }
  // Guess: the plant with zero yaw over the guessed maneuver time (classical RK4, <= 20 s steps).
  const int steps = std::max(10, static_cast<int>(std::ceil(spec_.tf_guess_s / 20.0)));
  const double h = spec_.tf_guess_s / steps;
  const Eigen::Vector2d u0 = Eigen::Vector2d::Zero();
  Eigen::Matrix<double, 16, 1> x = x0_;
  guess_states_.reserve(steps + 1);
  guess_states_.push_back(x);
  for (int k = 0; k < steps; ++k) {
    const auto k1 = traub_rates(spec_.model, x, u0);
    const auto k2 = traub_rates(spec_.model, Eigen::Matrix<double, 16, 1>(x + 0.5 * h * k1), u0);
    const auto k3 = traub_rates(spec_.model, Eigen::Matrix<double, 16, 1>(x + 0.5 * h * k2), u0);
    const auto k4 = traub_rates(spec_.model, Eigen::Matrix<double, 16, 1>(x + h * k3), u0);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    guess_states_.push_back(x);
  }
}

astro::NsVector<double> TraubManeuverProblem::target_element_differences(
    const astro::NsVector<double>& chief_final) const {
  return astro::formation_to_element_differences(spec_.final_formation, chief_final, spec_.model.mu_m3_s2);
}

void TraubManeuverProblem::dynamics(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) const {
  f = traub_rates(spec_.model, x, u);
}

void TraubManeuverProblem::dynamics_jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                                             Eigen::MatrixXd& jac) const {
  Eigen::Matrix<double, 16, 1> ff;
  Eigen::Matrix<double, 16, 18> jj;
  traub_rates_jacobian(spec_.model, x, u, ff, jj);
  f = ff;
  jac = jj;
}

MatrixXb TraubManeuverProblem::dynamics_sparsity() const {
  MatrixXb s = MatrixXb::Constant(kStateDim, kStateDim + kControlDim, false);
  // Orbital rows depend on delta E (delta E rows only), E_C and both yaw angles; the chief rows not on delta E or
  // the deputy's yaw.
  for (int r = 0; r < 12; ++r) {
    for (int c = 6; c < 12; ++c) s(r, c) = true;
    s(r, kPsiC) = true;
  }
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) s(r, c) = true;
    s(r, kPsiD) = true;
  }
  s(kPsiC, kPsiDotC) = s(kPsiD, kPsiDotD) = true;
  s(kPsiDotC, kStateDim + kUC) = s(kPsiDotD, kStateDim + kUD) = true;
  return s;
}

void TraubManeuverProblem::dynamics_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                            const Eigen::VectorXd& weights, Eigen::MatrixXd& hess) const {
  Eigen::Matrix<double, 18, 18> h;
  traub_rates_hessian(spec_.model, x, u, weights, h);
  hess = h;
}

MatrixXb TraubManeuverProblem::dynamics_hessian_sparsity() const {
  MatrixXb s = MatrixXb::Constant(18, 18, false);
  std::vector<int> nonlinear;
  for (int k = 0; k < 12; ++k) nonlinear.push_back(k);
  nonlinear.push_back(kPsiC);
  nonlinear.push_back(kPsiD);
  for (int a : nonlinear) {
    for (int b : nonlinear) s(a, b) = true;
  }
  return s;
}

OcpBounds TraubManeuverProblem::bounds() const {
  OcpBounds b;
  b.x_lower = Eigen::VectorXd::Constant(kStateDim, -kInf);
  b.x_upper = Eigen::VectorXd::Constant(kStateDim, kInf);
  // Safety bounds far outside any maneuver (they keep Ipopt's iterates where the elements are defined).
  const double a0 = spec_.chief_initial(astro::ns_index::kA);
  b.x_lower(0) = -50e3;
  b.x_upper(0) = 50e3;
  for (int k : {3, 4}) {
    b.x_lower(k) = -0.05;
    b.x_upper(k) = 0.05;
    b.x_lower(kChief + k) = -0.1;
    b.x_upper(kChief + k) = 0.1;
  }
  b.x_lower(kChief) = a0 - 200e3;
  b.x_upper(kChief) = a0 + 50e3;
  b.x_lower(kPsiC) = b.x_lower(kPsiD) = -spec_.psi_max_rad;
  b.x_upper(kPsiC) = b.x_upper(kPsiD) = spec_.psi_max_rad;
  b.x_lower(kPsiDotC) = b.x_lower(kPsiDotD) = -spec_.psi_dot_max_rad_s;
  b.x_upper(kPsiDotC) = b.x_upper(kPsiDotD) = spec_.psi_dot_max_rad_s;
  b.u_lower = Eigen::Vector2d(-spec_.chief_torque_max_n_m, -spec_.deputy_torque_max_n_m);
  b.u_upper = Eigen::Vector2d(spec_.chief_torque_max_n_m, spec_.deputy_torque_max_n_m);
  b.x0_lower = b.x0_upper = x0_;
  b.xf_lower = Eigen::VectorXd::Constant(kStateDim, -kInf);
  b.xf_upper = Eigen::VectorXd::Constant(kStateDim, kInf);
  for (int k : {kPsiC, kPsiDotC, kPsiD, kPsiDotD}) b.xf_lower(k) = b.xf_upper(k) = 0.0;
  b.tf_lower = spec_.tf_min_s;
  b.tf_upper = spec_.tf_max_s;
  return b;
}

OcpScaling TraubManeuverProblem::scaling() const {
  OcpScaling s;
  s.x_scale = state_scale();
  s.x_offset = Eigen::VectorXd::Zero(kStateDim);
  s.x_offset.segment<6>(kChief) = spec_.chief_initial;
  s.u_scale = Eigen::Vector2d(1e-5, 1e-5);
  s.tf_scale = 1e4;
  s.objective_scale = 1e3;
  s.event_scale = s.x_scale.head<6>();
  return s;
}

Eigen::VectorXd TraubManeuverProblem::error_scale() const {
  // Acceptable local error per interval: 1 mm in the relative states (angles x R_E), 1 cm in the chief's. The yaw
  // states only need kinematic consistency (the yaw polynomial is the product that the satellites fly, and the
  // orbital errors are estimated with it): 5 mrad (0.3 deg) in yaw and 1e-5 rad/s in yaw rate.
  Eigen::VectorXd e(kStateDim);
  e << 1e-3, 1e-3 / kRe, 1e-3 / kRe, 1e-3 / kRe, 1e-3 / kRe, 1e-3 / kRe, 1e-2, 1e-2 / kRe, 1e-2 / kRe, 1e-2 / kRe,
      1e-2 / kRe, 1e-2 / kRe, 5e-3, 1e-5, 5e-3, 1e-5;
  return e;
}

void TraubManeuverProblem::events(const Eigen::VectorXd& /*x0*/, const Eigen::VectorXd& xf, double /*tf*/,
                                  Eigen::VectorXd& e) const {
  const astro::NsVector<double> chief = xf.segment<6>(kChief);
  e = xf.segment<6>(kDeltaE) - target_element_differences(chief);
}

void TraubManeuverProblem::events_jacobian(const Eigen::VectorXd& /*x0*/, const Eigen::VectorXd& xf, double /*tf*/,
                                           Eigen::MatrixXd& jac) const {
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
  astro::NsVector<Ad> chief;
  for (int k = 0; k < 6; ++k) chief(k) = Ad(xf(kChief + k), 6, k);
  const astro::NsVector<Ad> g =
      astro::formation_to_element_differences(spec_.final_formation, chief, spec_.model.mu_m3_s2);
  jac.setZero(6, 2 * kStateDim + 1);
  for (int r = 0; r < 6; ++r) {
    jac(r, kStateDim + kDeltaE + r) = 1.0;
    for (int k = 0; k < 6; ++k) jac(r, kStateDim + kChief + k) = -g(r).derivatives()(k);
  }
}

MatrixXb TraubManeuverProblem::events_sparsity() const {
  MatrixXb s = MatrixXb::Constant(6, 2 * kStateDim + 1, false);
  for (int r = 0; r < 6; ++r) {
    s(r, kStateDim + kDeltaE + r) = true;
    for (int k = 0; k < 6; ++k) s(r, kStateDim + kChief + k) = true;
  }
  return s;
}

void TraubManeuverProblem::event_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower = upper = Eigen::VectorXd::Zero(6);
  if (spec_.terminal_tolerance_m > 0.0) {
    const double a = spec_.chief_initial(astro::ns_index::kA);
    upper << spec_.terminal_tolerance_m, Eigen::VectorXd::Constant(5, spec_.terminal_tolerance_m / a);
    lower = -upper;
  }
}

double TraubManeuverProblem::objective(const Eigen::VectorXd& /*x0*/, const Eigen::VectorXd& xf, double /*tf*/) const {
  return -(xf(kChief + astro::ns_index::kA) - spec_.chief_initial(astro::ns_index::kA));  // Eq. 39 (offset)
}

void TraubManeuverProblem::objective_gradient(const Eigen::VectorXd& /*x0*/, const Eigen::VectorXd& /*xf*/,
                                              double /*tf*/, Eigen::VectorXd& grad) const {
  grad.setZero(2 * kStateDim + 1);
  grad(kStateDim + kChief + astro::ns_index::kA) = -1.0;
}

void TraubManeuverProblem::boundary_hessian(const Eigen::VectorXd& /*x0*/, const Eigen::VectorXd& xf, double /*tf*/,
                                            double /*sigma*/, const Eigen::VectorXd& mu, Eigen::MatrixXd& hess) const {
  // Only the events are nonlinear: -sum_r mu_r g_r(E_C,f), second derivatives by nested forward AD.
  using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
  using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, 6, 1>>;
  astro::NsVector<Outer> chief;
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<Inner, 6, 1> d;
    for (int j = 0; j < 6; ++j) d(j) = Inner(j == k ? 1.0 : 0.0, Eigen::Matrix<double, 6, 1>::Zero());
    chief(k) = Outer(Inner(xf(kChief + k), 6, k), d);
  }
  const astro::NsVector<Outer> g =
      astro::formation_to_element_differences(spec_.final_formation, chief, spec_.model.mu_m3_s2);
  hess.setZero(2 * kStateDim + 1, 2 * kStateDim + 1);
  for (int r = 0; r < 6; ++r) {
    for (int a = 0; a < 6; ++a) {
      for (int b = 0; b < 6; ++b) {
        hess(kStateDim + kChief + a, kStateDim + kChief + b) -= mu(r) * g(r).derivatives()(a).derivatives()(b);
      }
    }
  }
}

MatrixXb TraubManeuverProblem::boundary_hessian_sparsity() const {
  MatrixXb s = MatrixXb::Constant(2 * kStateDim + 1, 2 * kStateDim + 1, false);
  for (int a = 0; a < 6; ++a) {
    for (int b = 0; b < 6; ++b) s(kStateDim + kChief + a, kStateDim + kChief + b) = true;
  }
  return s;
}

void TraubManeuverProblem::guess(double s, Eigen::VectorXd& x, Eigen::VectorXd& u) const {
  const double pos = std::clamp(s, 0.0, 1.0) * static_cast<double>(guess_states_.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(pos), guess_states_.size() - 2);
  const double w = pos - static_cast<double>(k);
  x = (1.0 - w) * guess_states_[k] + w * guess_states_[k + 1];
  u = guess_controls_.empty() ? Eigen::Vector2d::Zero()
                              : Eigen::Vector2d((1.0 - w) * guess_controls_[k] + w * guess_controls_[k + 1]);
}

}  // namespace dragfleet::planner3d
