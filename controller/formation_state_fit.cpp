#include "controller/formation_state_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "astro/core/errors.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/frames/earth_orientation.hpp"
#include "planner3d/traub_dynamics.hpp"

namespace dragfleet::controller {

namespace {

using namespace planner3d::traub_index;
using State16 = Eigen::Matrix<double, 16, 1>;

double wrap_pi(double x) { return std::remainder(x, 2.0 * astro::constants::kPi); }

}  // namespace

astro::MeanNonsingular mean_elements_in_cirs(const astro::CartesianState& gcrf) {
  const astro::Mat3 dcm = astro::EarthOrientation::standard()->dcm_cirs_gcrf(gcrf.epoch);
  astro::CartesianState c = gcrf;
  c.r_eci_m = dcm * gcrf.r_eci_m;
  c.v_eci_m_s = dcm * gcrf.v_eci_m_s;
  return astro::cartesian_to_mean_nonsingular(c);
}

astro::CartesianState gcrf_state_of_cirs_mean(const astro::MeanNonsingular& mean) {
  const astro::Mat3 dcm = astro::EarthOrientation::standard()->dcm_cirs_gcrf(mean.epoch);
  astro::CartesianState c = astro::mean_to_cartesian(mean);
  c.r_eci_m = dcm.transpose() * c.r_eci_m;
  c.v_eci_m_s = dcm.transpose() * c.v_eci_m_s;
  return c;
}

State16 measured_traub_state(const FormationOd& od, const FormationPlanInForce& plan,
                             const planner3d::ManeuverRequest& request) {
  const double t = od.epoch - plan.start;
  const State16 xp = plan.trajectory.state(std::clamp(t, 0.0, plan.trajectory.final_time()));
  const astro::NsVector<double> c = mean_elements_in_cirs(od.chief).as_vector();
  const astro::NsVector<double> d = mean_elements_in_cirs(od.deputy).as_vector();
  State16 x = xp;
  astro::NsVector<double> delta = d - c;
  delta(astro::ns_index::kLambda) = wrap_pi(delta(astro::ns_index::kLambda));
  delta(astro::ns_index::kRaan) = wrap_pi(delta(astro::ns_index::kRaan));
  astro::NsVector<double> chief = c;
  for (int k : {astro::ns_index::kLambda, astro::ns_index::kRaan}) {
    chief(k) = xp(kChief + k) + wrap_pi(c(k) - xp(kChief + k));
  }
  x.segment<6>(kDeltaE) = delta;
  x.segment<6>(kChief) = chief;
  for (int k : {kPsiC, kPsiD}) x(k) = std::clamp(x(k), -request.psi_max_rad, request.psi_max_rad);
  for (int k : {kPsiDotC, kPsiDotD}) x(k) = std::clamp(x(k), -request.psi_dot_max_rad_s, request.psi_dot_max_rad_s);
  return x;
}

FormationStateFit fit_formation_state(const std::vector<FormationOd>& arc, const FormationPlanInForce& plan,
                                      const planner3d::ManeuverRequest& request) {
  if (arc.empty()) throw InvalidArgument("fit_formation_state: the OD arc is empty");
  for (std::size_t j = 1; j < arc.size(); ++j) {
    if (!(arc[j - 1].epoch < arc[j].epoch)) {
      throw InvalidArgument("fit_formation_state: OD epochs must ascend (" + arc[j - 1].epoch.to_iso8601_utc() +
                            " then " + arc[j].epoch.to_iso8601_utc() + ")");
    }
  }
  const astro::Epoch t_end = arc.back().epoch;
  const double tf = plan.trajectory.final_time();
  auto planned = [&](const astro::Epoch& e) { return State16(plan.trajectory.state(std::clamp(e - plan.start, 0.0, tf))); };
  FormationStateFit out;
  out.samples = static_cast<int>(arc.size());
  const State16 p_end = planned(t_end);
  out.state = measured_traub_state(arc.back(), plan, request);
  if (arc.size() < 3) return out;

  const int n = static_cast<int>(arc.size());
  std::vector<double> tau(n);
  std::vector<State16> res(n);
  for (int j = 0; j < n; ++j) {
    tau[j] = arc[j].epoch - t_end;
    res[j] = measured_traub_state(arc[j], plan, request) - planned(arc[j].epoch);
  }
  const double a = p_end(kChief);
  const double mean_motion = std::sqrt(astro::constants::kMuEarth / (a * a * a));
  const double k = -1.5 * mean_motion / a;
  State16 est = State16::Zero();
  double rms_a = 0.0, rms_l = 0.0;
  for (int base : {kDeltaE, kChief}) {
    // Unknowns (c0, c1, e0); rows: a residuals [m] and lambda residuals times a [m].
    Eigen::MatrixXd A(2 * n, 3);
    Eigen::VectorXd b(2 * n);
    // The chief's lambda residual also carries the planner's gravity-model error (J2 secular only against the
    // truth's field: tens of metres of drift per orbit that the coupled fit would read as an a error); it cancels
    // in delta E. For the chief, a and lambda are fitted apart (lambda: offset and free rate).
    const bool coupled = base == kDeltaE;
    for (int j = 0; j < n; ++j) {
      A.row(j) << 1.0, tau[j], 0.0;
      b(j) = res[j](base + astro::ns_index::kA);
      if (coupled) {
        A.row(n + j) << a * k * tau[j], a * k * 0.5 * tau[j] * tau[j], a;
      } else {
        A.row(n + j) << 0.0, 0.0, a;
      }
      b(n + j) = a * res[j](base + astro::ns_index::kLambda);
    }
    Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
    if (!coupled) {
      // lambda: offset + rate on its own rows.
      Eigen::MatrixXd L(n, 2);
      for (int j = 0; j < n; ++j) L.row(j) << a, a * tau[j];
      const Eigen::Vector2d l = L.colPivHouseholderQr().solve(b.tail(n));
      c(2) = l(0);
    }
    est(base + astro::ns_index::kA) = c(0);
    est(base + astro::ns_index::kLambda) = c(2);
    if (base == kDeltaE) {
      const Eigen::VectorXd r = A * c - b;
      rms_a = std::sqrt(r.head(n).squaredNorm() / n);
      rms_l = std::sqrt(r.tail(n).squaredNorm() / n);
    }
    for (int e : {astro::ns_index::kI, astro::ns_index::kQ1, astro::ns_index::kQ2, astro::ns_index::kRaan}) {
      double s = 0.0;
      for (int j = 0; j < n; ++j) s += res[j](base + e);
      est(base + e) = s / n;
    }
  }
  out.state.head<12>() = p_end.head<12>() + est.head<12>();
  out.rms_delta_a_m = rms_a;
  out.rms_delta_lambda_m = rms_l;
  return out;
}

}  // namespace dragfleet::controller
