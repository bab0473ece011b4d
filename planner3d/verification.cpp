#include "planner3d/verification.hpp"

#include <algorithm>
#include <array>
#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <cmath>
#include <string>

#include "astro/aero/sentman.hpp"
#include "astro/core/errors.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/forces/aerodynamic_force.hpp"
#include "astro/frames/frames.hpp"
#include "astro/gravity/j2_gravity.hpp"
#include "astro/propagation/propagator.hpp"
#include "astro/relative/nonsingular_vector.hpp"
#include "astro/relative/relative_position_map.hpp"

namespace dragfleet::planner3d {

namespace odeint = boost::numeric::odeint;
using namespace traub_index;

namespace {

constexpr double kRe = astro::constants::kEarthRadius;

bool is_cancelled(const std::atomic<bool>* cancel) {
  return cancel != nullptr && cancel->load(std::memory_order_relaxed);
}

double wrap_pi(double x) { return std::remainder(x, 2.0 * astro::constants::kPi); }

/// Integration variables in metre-equivalents so that one absolute tolerance fits every state.
Eigen::Matrix<double, 16, 1> integration_scale() {
  Eigen::Matrix<double, 16, 1> s;
  s << 1.0, kRe, kRe, kRe, kRe, kRe, 1.0, kRe, kRe, kRe, kRe, kRe, 1e3, 1e6, 1e3, 1e6;
  return s;
}

using State = std::array<double, 16>;

}  // namespace

double formation_error_m(const astro::NsVector<double>& chief, const astro::NsVector<double>& delta_a,
                         const astro::NsVector<double>& delta_b) {
  double worst = 0.0;
  constexpr int kSamples = 72;
  for (int k = 0; k < kSamples; ++k) {
    astro::NsVector<double> c = chief;
    c(astro::ns_index::kLambda) += 2.0 * astro::constants::kPi * k / kSamples;
    const astro::LvlhVector<double> ra = astro::relative_position_lvlh<double>(c, delta_a);
    const astro::LvlhVector<double> rb = astro::relative_position_lvlh<double>(c, delta_b);
    worst = std::max(worst, (ra - rb).norm());
  }
  return worst;
}

ReintegrationResult reintegrate(const TraubModel& model, const CollocatedTrajectory& trajectory,
                                const std::function<astro::NsVector<double>(const astro::NsVector<double>&)>& target,
                                const ReintegrationSettings& settings, const std::atomic<bool>* cancel) {
  ReintegrationResult out;
  const Mesh& mesh = trajectory.mesh();
  const Eigen::Matrix<double, 16, 1> scale = integration_scale();
  const bool torques = settings.mode == ReintegrationMode::kWheelTorques;
  Eigen::Matrix<double, 16, 1> x = trajectory.state(0.0);
  State y;
  for (int i = 0; i < 16; ++i) y[i] = x(i) * scale(i);
  const std::vector<double> node_times = trajectory.node_times();
  const Eigen::MatrixXd node_states = trajectory.node_states();
  out.times_s.push_back(0.0);
  out.states.push_back(x);
  std::size_t node = 1;
// Boost.Odeint's steppers hold std::array scratch stages that are copied before first use; GCC 12 reports the
// copy of those (never read) members as -Wmaybe-uninitialized (as in astro/propagation/propagator.cpp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
  auto stepper =
      odeint::make_controlled(settings.abs_tolerance, settings.rel_tolerance, odeint::runge_kutta_fehlberg78<State>());
#pragma GCC diagnostic pop
  try {
    for (int k = 0; k < mesh.intervals(); ++k) {
      if (is_cancelled(cancel)) {
        out.message = "cancelled";
        return out;
      }
      const double a = trajectory.interval_start_time(k), b = trajectory.interval_end_time(k);
      auto rhs = [&](const State& yy, State& dy, double t) {
        Eigen::Matrix<double, 16, 1> xx;
        for (int i = 0; i < 16; ++i) xx(i) = yy[i] / scale(i);
        const double tau = std::clamp(2.0 * (t - a) / (b - a) - 1.0, -1.0, 1.0);
        Eigen::Vector2d u = Eigen::Vector2d::Zero();
        if (torques) {
          u = trajectory.control_in_interval(k, tau);
        } else {
          const Eigen::VectorXd planned = trajectory.state_in_interval(k, tau);
          xx(kPsiC) = planned(kPsiC);
          xx(kPsiDotC) = planned(kPsiDotC);
          xx(kPsiD) = planned(kPsiD);
          xx(kPsiDotD) = planned(kPsiDotD);
        }
        const Eigen::Matrix<double, 16, 1> f = traub_rates(model, xx, u);
        for (int i = 0; i < 16; ++i) dy[i] = f(i) * scale(i);
        if (!torques) {
          for (int i = 12; i < 16; ++i) dy[i] = 0.0;  // yaw prescribed: carried from the plan, not integrated
        }
      };
      double t = a;
      while (node < node_times.size() && node_times[node] <= b + 1e-9 * std::max(1.0, b)) {
        const double t_next = std::min(node_times[node], b);
        if (t_next > t) {
          odeint::integrate_adaptive(stepper, rhs, y, t, t_next, std::min(30.0, t_next - t));
          t = t_next;
        }
        Eigen::Matrix<double, 16, 1> xs;
        for (int i = 0; i < 16; ++i) xs(i) = y[i] / scale(i);
        if (!torques) xs.segment<4>(kPsiC) = node_states.col(static_cast<Eigen::Index>(node)).segment<4>(kPsiC);
        out.times_s.push_back(node_times[node]);
        out.states.push_back(xs);
        ++node;
      }
    }
  } catch (const Error& e) {
    out.message = std::string("re-integration failed: ") + e.what();
    return out;
  }
  // Compare with the collocated nodes in the Appendix C map.
  for (std::size_t n = 0; n < out.states.size() && n < node_times.size(); ++n) {
    const Eigen::Matrix<double, 16, 1> xc = node_states.col(static_cast<Eigen::Index>(n));
    const Eigen::Matrix<double, 16, 1>& xr = out.states[n];
    const astro::LvlhVector<double> rc =
        astro::relative_position_lvlh<double>(xc.segment<6>(kChief), xc.segment<6>(kDeltaE));
    const astro::LvlhVector<double> rr =
        astro::relative_position_lvlh<double>(xr.segment<6>(kChief), xr.segment<6>(kDeltaE));
    const double e = (rc - rr).norm();
    out.max_relative_position_error_m = std::max(out.max_relative_position_error_m, e);
    out.final_relative_position_error_m = e;
  }
  out.final_state = out.states.back();
  const Eigen::Matrix<double, 16, 1> xcf = node_states.col(node_states.cols() - 1);
  out.final_chief_a_error_m = out.final_state(kChief) - xcf(kChief);
  const astro::NsVector<double> chief_f = out.final_state.segment<6>(kChief);
  out.final_formation_error_m = formation_error_m(chief_f, out.final_state.segment<6>(kDeltaE), target(chief_f));
  out.ok = true;
  return out;
}

YawProfileAttitude::YawProfileAttitude(CollocatedTrajectory trajectory, int state_index, astro::Epoch start)
    : trajectory_(std::move(trajectory)), index_(state_index), start_(start) {
  if (index_ != kPsiC && index_ != kPsiD) {
    throw InvalidArgument("YawProfileAttitude: state index must be that of psi_C or psi_D, got " +
                          std::to_string(index_));
  }
}

double YawProfileAttitude::yaw_rad(double t_s) const {
  if (t_s < 0.0 || t_s > trajectory_.final_time()) return 0.0;
  return trajectory_.state(t_s)(index_);
}

astro::Attitude YawProfileAttitude::attitude(const astro::Epoch& epoch, const astro::Vec3& r_eci_m,
                                             const astro::Vec3& v_eci_m_s) const {
  astro::Attitude a;
  a.dcm_body_eci = astro::dcm_body_eci(r_eci_m, v_eci_m_s, yaw_rad(epoch - start_));
  return a;
}

TruthModelResult propagate_truth_model(
    const CollocatedTrajectory& trajectory, const astro::Epoch& epoch, const astro::NsVector<double>& chief_initial,
    const astro::NsVector<double>& delta_e_initial, const astro::SpacecraftShape& chief_shape,
    const astro::SpacecraftShape& deputy_shape,
    const std::function<astro::NsVector<double>(const astro::NsVector<double>&)>& target,
    const TruthModelSettings& settings, const std::atomic<bool>* cancel) {
  if (!settings.atmosphere) throw InvalidArgument("propagate_truth_model: an atmosphere model is required");
  if (!(settings.output_step_s > 0.0)) throw InvalidArgument("propagate_truth_model: output_step_s must be > 0");
  TruthModelResult out;
  std::shared_ptr<const astro::GravityModel> gravity = settings.gravity;
  if (!gravity) gravity = std::make_shared<astro::J2Gravity>();
  std::shared_ptr<const astro::GasSurfaceModel> gsi = settings.surface_model;
  if (!gsi) gsi = std::make_shared<astro::SentmanModel>(astro::SentmanModel::with_sesam());

  auto as_mean = [&](const astro::NsVector<double>& v) { return astro::mean_nonsingular_of(v, epoch, gravity->mu()); };
  astro::CartesianState sc = astro::mean_to_cartesian(as_mean(chief_initial));
  astro::CartesianState sd = astro::mean_to_cartesian(as_mean(chief_initial + delta_e_initial));

  auto make_force = [&](const astro::SpacecraftShape& shape, int index) {
    astro::ForceModel f(gravity);
    f.add(std::make_shared<astro::AerodynamicForce>(settings.atmosphere, shape, gsi));
    f.set_attitude_law(std::make_shared<YawProfileAttitude>(trajectory, index, epoch));
    return f;
  };
  const astro::ForceModel fc = make_force(chief_shape, kPsiC);
  const astro::ForceModel fdep = make_force(deputy_shape, kPsiD);
  astro::PropagatorOptions opt;
  opt.method = astro::IntegrationMethod::kRungeKuttaFehlberg78;
  opt.abs_tolerance = settings.abs_tolerance_m;
  opt.rel_tolerance = settings.rel_tolerance;
  opt.max_step_s = 60.0;
  const astro::Propagator prop(opt);

  // Output grid: every output step plus the mesh breaks (the yaw profile has kinks there), in chunks of one mesh
  // interval so that the cancel flag is seen often.
  const Mesh& mesh = trajectory.mesh();
  out.times_s.push_back(0.0);
  auto record = [&](const astro::CartesianState& c, const astro::CartesianState& d) {
    const astro::Mat3 dcm = astro::dcm_lvlh_eci(c.r_eci_m, c.v_eci_m_s);
    out.relative_position_lvlh_m.push_back(dcm * (d.r_eci_m - c.r_eci_m));
  };
  record(sc, sd);
  double next_out = settings.output_step_s;
  for (int k = 0; k < mesh.intervals(); ++k) {
    if (is_cancelled(cancel)) {
      out.message = "cancelled";
      return out;
    }
    const double b = trajectory.interval_end_time(k);
    std::vector<astro::Epoch> epochs;
    std::vector<double> ts;
    while (next_out < b - 1e-6) {
      epochs.push_back(epoch + next_out);
      ts.push_back(next_out);
      next_out += settings.output_step_s;
    }
    epochs.push_back(epoch + b);
    ts.push_back(b);
    const astro::TrajectoryResult rc = prop.propagate_to(fc, sc, epochs);
    const astro::TrajectoryResult rd = prop.propagate_to(fdep, sd, epochs);
    if (!rc.summary.ok() || !rd.summary.ok()) {
      out.message = "truth-model propagation stopped: " + (rc.summary.ok() ? rd.summary.message : rc.summary.message);
      return out;
    }
    for (std::size_t j = 0; j < ts.size(); ++j) {
      out.times_s.push_back(ts[j]);
      record(rc.states[j], rd.states[j]);
    }
    sc = rc.states.back();
    sd = rd.states.back();
  }
  const astro::MeanNonsingular mc = astro::cartesian_to_mean_nonsingular(sc);
  const astro::MeanNonsingular md = astro::cartesian_to_mean_nonsingular(sd);
  astro::NsVector<double> chief_f = mc.as_vector();
  astro::NsVector<double> delta = md.as_vector() - chief_f;
  delta(astro::ns_index::kLambda) = wrap_pi(delta(astro::ns_index::kLambda));
  delta(astro::ns_index::kRaan) = wrap_pi(delta(astro::ns_index::kRaan));
  out.achieved_element_differences = delta;
  out.target_element_differences = target(chief_f);
  out.achieved_formation = astro::element_differences_to_formation(delta, mc);
  out.formation_error_m = formation_error_m(chief_f, delta, out.target_element_differences);
  out.final_chief_mean_a_m = mc.a_m;
  out.chief_decay_m = chief_initial(astro::ns_index::kA) - mc.a_m;
  out.ok = true;
  return out;
}

}  // namespace dragfleet::planner3d
