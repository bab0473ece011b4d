#include "astro/propagation/propagator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/frames.hpp"

namespace dragfleet::astro {

namespace odeint = boost::numeric::odeint;

namespace {

using State = std::array<double, 6>;  // (r [m], v [m/s]) in ECI

// Step below which a rejected step is taken as a failure of the step size controller [s].
constexpr double kMinStep_s = 1e-9;
// Width at which the bisection for the surface crossing stops [s].
constexpr double kCrossingTolerance_s = 1e-6;

std::string describe(const Epoch& epoch) {
  try {
    return epoch.to_iso8601_utc(3);
  } catch (const Error&) {
    std::ostringstream s;
    s << epoch.tai_seconds_since_j2000() << " s TAI since J2000";
    return s.str();
  }
}

// Thrown by the right-hand side when it meets a non-finite state or acceleration; turned into kStateNonFinite.
struct NonFiniteState {
  double s;
  std::string what;
};

bool finite(const State& x) {
  for (double v : x) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

State to_state(const CartesianState& c) {
  return {c.r_eci_m.x(), c.r_eci_m.y(), c.r_eci_m.z(), c.v_eci_m_s.x(), c.v_eci_m_s.y(), c.v_eci_m_s.z()};
}

CartesianState to_cartesian(const State& x, const Epoch& epoch, double mu) {
  CartesianState c;
  c.epoch = epoch;
  c.r_eci_m = Vec3(x[0], x[1], x[2]);
  c.v_eci_m_s = Vec3(x[3], x[4], x[5]);
  c.mu_m3_s2 = mu;
  return c;
}

// The step being taken, [lo, hi] in s. The right-hand side evaluates the force strictly inside it, so that a force
// that switches at a step's end - a drag-mode change at an output epoch the integrator lands on - is seen from the
// side of the step being integrated: its left limit at the step's end, its right limit at the step's start.
// Without it the Fehlberg 7(8) stages at c = 1 (one of weight 41/840 in the solution) took the next mode's force
// at a step ending on the switch: an error of (41/840) h da per switch that the error estimate does not see
// (Propagator.AForceThatJumpsOnAnOutputEpochIsIntegratedFromEachSide: 16.5 m after a day before, 0.6 mm after;
// with flock3p-like schedules 8-30 m/day of relative along-track error in the truth).
struct StepWindow {
  double lo = 0.0;
  double hi = 0.0;  //!< hi <= lo: no window (no clamping)
};

// dx/ds in the integration variable s = sign (t - t0) >= 0: sign * (v, a(t0 + sign s, r, v)).
class Rhs {
 public:
  Rhs(const ForceModel& force, const Epoch& t0, double sign, std::int64_t* evaluations, const StepWindow* window)
      : force_(&force), t0_(t0), sign_(sign), evaluations_(evaluations), window_(window) {}

  void operator()(const State& x, State& dxds, double s) const {
    ++*evaluations_;
    if (!finite(x)) throw NonFiniteState{s, "state"};
    const Vec3 r(x[0], x[1], x[2]);
    const Vec3 v(x[3], x[4], x[5]);
    double s_eval = s;
    if (window_->hi > window_->lo) {
      // 1 ns inside the step (more for steps of several days, where 16 ulp of s exceed it): the force's own time
      // dependence moves by nothing measurable (Earth rotation: 7e-14 rad).
      const double eps = std::min(0.25 * (window_->hi - window_->lo),
                                  std::max(1e-9, 16.0 * std::numeric_limits<double>::epsilon() * window_->hi));
      s_eval = std::clamp(s, window_->lo + eps, window_->hi - eps);
    }
    const Vec3 a = force_->acceleration_eci(t0_ + sign_ * s_eval, r, v);
    if (!a.allFinite()) throw NonFiniteState{s, "acceleration"};
    dxds = {sign_ * x[3], sign_ * x[4], sign_ * x[5], sign_ * a.x(), sign_ * a.y(), sign_ * a.z()};
  }

 private:
  const ForceModel* force_;
  Epoch t0_;
  double sign_;
  std::int64_t* evaluations_;
  const StepWindow* window_;
};

// Geodetic altitude [m] of an ECI position: the ellipsoid is symmetric about the pole, so the ECI position can be
// handed to ecef_to_geodetic directly (only the longitude would differ). |r| - a is a lower bound of the altitude,
// which skips the geodetic conversion far from the threshold.
bool below_altitude(const State& x, double min_altitude_m) {
  if (!(min_altitude_m > -std::numeric_limits<double>::infinity())) return false;
  const Vec3 r(x[0], x[1], x[2]);
  if (r.norm() - constants::kWgs84A > min_altitude_m + 1.0) return false;
  return ecef_to_geodetic(r).altitude_m < min_altitude_m;
}

enum class StepOutcome { kAccepted, kStopped };

// One error-controlled integration in s >= 0, for either method. After each accepted step the previous and the
// new node are kept, with their derivatives, for interpolation (Dormand-Prince) or re-stepping (Fehlberg).
template <class Controlled, bool kFsal>
class Driver {
 public:
  // The right-hand side evaluates inside the driver's current step window (StepWindow): not copyable or movable.
  Driver(Controlled controlled, const PropagatorOptions& options, const ForceModel& force, const Epoch& t0,
         double sign, const State& x0, PropagationResult* out)
      : controlled_(std::move(controlled)),
        options_(options),
        rhs_(force, t0, sign, &out->rhs_evaluations, &window_),
        out_(out),
        x_(x0),
        x_prev_(x0) {
    dt_ = std::min(options.initial_step_s, options.max_step_s);
  }
  Driver(const Driver&) = delete;
  Driver& operator=(const Driver&) = delete;

  double s() const { return s_; }
  double s_prev() const { return s_prev_; }
  const State& x() const { return x_; }

  // Takes one accepted step not beyond s_target (> s). kStopped sets the status and message of the result.
  StepOutcome advance(double s_target) {
    const double remaining = s_target - s_;
    double dt = std::min(dt_, remaining);
    if (!deriv_valid_) {
      window_ = {s_, dt == remaining ? s_target : s_ + dt};  // the start derivative: the right limit at s_
      rhs_(x_, dxds_, s_);
      deriv_valid_ = true;
    }
    double dt_attempt = dt;
    double s_new = s_;
    while (true) {
      if (out_->steps_accepted + out_->steps_rejected >= options_.max_steps) {
        out_->status = PropagationStatus::kMaxStepsExceeded;
        out_->message = "max_steps (" + std::to_string(options_.max_steps) + ") attempted steps exceeded";
        return StepOutcome::kStopped;
      }
      dt_attempt = dt;
      s_new = s_;
      window_ = {s_, dt == remaining ? s_target : s_ + dt};
      odeint::controlled_step_result res;
      if constexpr (kFsal) {
        res = controlled_.try_step(rhs_, x_, dxds_, s_new, x_new_, dxds_new_, dt);
      } else {
        res = controlled_.try_step(rhs_, x_, dxds_, s_new, x_new_, dt);
      }
      if (res == odeint::success) break;
      ++out_->steps_rejected;
      if (!(dt >= kMinStep_s)) {
        out_->status = PropagationStatus::kStepSizeUnderflow;
        std::ostringstream msg;
        msg << "step size fell to " << dt << " s: the tolerances cannot be met";
        out_->message = msg.str();
        return StepOutcome::kStopped;
      }
    }
    ++out_->steps_accepted;
    // dt now holds the controller's proposal for the next step. A step shortened to land on s_target keeps the
    // longer proposal it had before, and lands exactly (no rounding of s_ + dt).
    const bool landed = (dt_attempt == remaining);
    dt_ = landed ? std::max(dt_, dt) : dt;
    if (!finite(x_new_)) throw NonFiniteState{s_new, "state"};
    s_prev_ = s_;
    s_ = landed ? s_target : s_new;
    std::swap(x_prev_, x_);
    std::swap(x_, x_new_);
    dxds_prev_ = dxds_;
    if constexpr (kFsal) {
      // The last stage is the left limit at the step's end; a step that landed on an output (where a force may
      // switch) starts the next one from the right limit instead.
      dxds_ = dxds_new_;
      if (landed) deriv_valid_ = false;
    } else {
      deriv_valid_ = false;
    }
    return StepOutcome::kAccepted;
  }

  // State at s in [s_prev, s]: Dormand-Prince continuous extension, or one fixed Fehlberg step from the
  // previous node (7th order, same as the integration).
  void state_at(double s, State& out) {
    if (s == s_) {
      out = x_;
      return;
    }
    if (s == s_prev_) {
      out = x_prev_;
      return;
    }
    if constexpr (kFsal) {
      controlled_.stepper().calc_state(s, out, x_prev_, dxds_prev_, s_prev_, x_, dxds_, s_);
    } else {
      window_ = {s_prev_, s};
      controlled_.stepper().do_step(rhs_, x_prev_, dxds_prev_, s_prev_, out, s - s_prev_);
    }
  }

 private:
  Controlled controlled_;
  const PropagatorOptions& options_;
  StepWindow window_;
  Rhs rhs_;
  PropagationResult* out_;
  double s_ = 0.0;
  double s_prev_ = 0.0;
  double dt_ = 0.0;
  State x_, x_prev_, x_new_{}, dxds_{}, dxds_prev_{}, dxds_new_{};
  bool deriv_valid_ = false;
};


// Output epochs as integration times s_k (ascending) and the index of the request each belongs to.
struct OutputPlan {
  std::vector<double> s;
  std::vector<std::size_t> request_index;
};

// Runs one propagation from s = 0 to s_final through the outputs of the plan (all in (0, s_final] or at 0).
// `dense`: step freely and interpolate (Dormand-Prince); otherwise step exactly onto each output.
// Returns the number of outputs emitted (a prefix of the plan).
template <class Controlled, bool kFsal>
std::size_t run(Controlled controlled, const PropagatorOptions& options, const ForceModel& force,
         const CartesianState& initial, double sign, double s_final, const OutputPlan& plan, bool dense,
         PropagationResult& result, std::vector<CartesianState>& outputs, const std::vector<Epoch>& out_epochs,
         const Epoch& final_epoch) {
  const double mu = initial.mu_m3_s2;
  const Epoch t0 = initial.epoch;
  const auto epoch_at = [&](double s) { return t0 + sign * s; };
  const State x0 = to_state(initial);
  Driver<Controlled, kFsal> driver(std::move(controlled), options, force, t0, sign, x0, &result);
  std::size_t next = 0;
  const std::size_t n_out = plan.s.size();
  const auto emit = [&](std::size_t k, const State& x) {
    outputs[plan.request_index[k]] = to_cartesian(x, out_epochs[plan.request_index[k]], mu);
  };
  while (next < n_out && plan.s[next] <= 0.0) emit(next++, x0);
  if (below_altitude(x0, options.min_altitude_m)) {
    result.status = PropagationStatus::kSurfaceHit;
    result.message = "the initial state is below min_altitude_m (" + std::to_string(options.min_altitude_m) + " m)";
    result.final_state = initial;
    return next;
  }
  try {
    while (driver.s() < s_final) {
      const double target = (dense || next >= n_out) ? s_final : plan.s[next];
      if (driver.advance(target) == StepOutcome::kStopped) {
        result.final_state = to_cartesian(driver.x(), epoch_at(driver.s()), mu);
        result.message += " at " + describe(result.final_state.epoch);
        return next;
      }
      if (below_altitude(driver.x(), options.min_altitude_m)) {
        // Bisection for the crossing inside the last step, on the interpolant (or re-stepping).
        double lo = driver.s_prev();
        double hi = driver.s();
        State x_hi = driver.x();
        State x_mid;
        while (hi - lo > kCrossingTolerance_s) {
          const double mid = 0.5 * (lo + hi);
          driver.state_at(mid, x_mid);
          if (below_altitude(x_mid, options.min_altitude_m)) {
            hi = mid;
            x_hi = x_mid;
          } else {
            lo = mid;
          }
        }
        while (next < n_out && plan.s[next] <= lo) {
          State xo;
          driver.state_at(plan.s[next], xo);
          emit(next++, xo);
        }
        result.status = PropagationStatus::kSurfaceHit;
        result.final_state = to_cartesian(x_hi, epoch_at(hi), mu);
        result.message = "altitude fell below min_altitude_m (" + std::to_string(options.min_altitude_m) +
                         " m) at " + describe(result.final_state.epoch);
        return next;
      }
      while (next < n_out && plan.s[next] <= driver.s()) {
        State xo;
        driver.state_at(plan.s[next], xo);
        emit(next++, xo);
      }
    }
  } catch (const NonFiniteState& e) {
    result.status = PropagationStatus::kStateNonFinite;
    result.final_state = to_cartesian(driver.x(), epoch_at(driver.s()), mu);
    result.message = "non-finite " + e.what + " at " + describe(epoch_at(e.s));
    return next;
  }
  result.final_state = to_cartesian(driver.x(), final_epoch, mu);
  return next;
}

using Dopri5 = odeint::runge_kutta_dopri5<State>;
using Fehlberg78 = odeint::runge_kutta_fehlberg78<State>;

// Boost.Odeint's steppers hold std::array scratch stages that are copied before first use; GCC 12 reports the
// copy of those (never read) members as -Wmaybe-uninitialized when make_controlled is inlined here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
std::size_t dispatch(const PropagatorOptions& options, const ForceModel& force, const CartesianState& initial, double sign,
              double s_final, const OutputPlan& plan, PropagationResult& result,
              std::vector<CartesianState>& outputs, const std::vector<Epoch>& out_epochs, const Epoch& final_epoch) {
  switch (options.method) {
    case IntegrationMethod::kDormandPrince54: {
      auto c = odeint::make_controlled(options.abs_tolerance, options.rel_tolerance, options.max_step_s, Dopri5());
      return run<decltype(c), true>(std::move(c), options, force, initial, sign, s_final, plan, /*dense=*/true, result,
                                    outputs, out_epochs, final_epoch);
    }
    case IntegrationMethod::kRungeKuttaFehlberg78: {
      auto c =
          odeint::make_controlled(options.abs_tolerance, options.rel_tolerance, options.max_step_s, Fehlberg78());
      return run<decltype(c), false>(std::move(c), options, force, initial, sign, s_final, plan, /*dense=*/false, result,
                                     outputs, out_epochs, final_epoch);
    }
  }
  throw InvalidArgument("Propagator: unknown integration method " +
                        std::to_string(static_cast<int>(options.method)));
}
#pragma GCC diagnostic pop

void check_initial(const CartesianState& initial) {
  if (!initial.r_eci_m.allFinite() || !initial.v_eci_m_s.allFinite()) {
    std::ostringstream msg;
    msg << "Propagator: the initial state is not finite: r = (" << initial.r_eci_m.transpose() << ") m, v = ("
        << initial.v_eci_m_s.transpose() << ") m/s";
    throw InvalidArgument(msg.str());
  }
}

std::string option_error(const char* name, double value, const char* rule) {
  std::ostringstream msg;
  msg << "PropagatorOptions: " << name << " = " << value << " " << rule;
  return msg.str();
}

}  // namespace

const char* to_string(PropagationStatus status) {
  switch (status) {
    case PropagationStatus::kOk: return "ok";
    case PropagationStatus::kMaxStepsExceeded: return "max steps exceeded";
    case PropagationStatus::kStateNonFinite: return "state non-finite";
    case PropagationStatus::kSurfaceHit: return "surface hit";
    case PropagationStatus::kStepSizeUnderflow: return "step size underflow";
  }
  return "unknown";
}

void PropagatorOptions::validate() const {
  if (method != IntegrationMethod::kDormandPrince54 && method != IntegrationMethod::kRungeKuttaFehlberg78) {
    throw InvalidArgument(option_error("method", static_cast<int>(method), "is not an IntegrationMethod"));
  }
  if (!std::isfinite(abs_tolerance) || !(abs_tolerance > 0.0)) {
    throw InvalidArgument(option_error("abs_tolerance", abs_tolerance, "must be finite and > 0"));
  }
  if (!std::isfinite(rel_tolerance) || !(rel_tolerance > 0.0) || !(rel_tolerance < 1.0)) {
    throw InvalidArgument(option_error("rel_tolerance", rel_tolerance, "must be finite, > 0 and < 1"));
  }
  if (!std::isfinite(initial_step_s) || !(initial_step_s > 0.0)) {
    throw InvalidArgument(option_error("initial_step_s", initial_step_s, "must be finite and > 0 [s]"));
  }
  if (!std::isfinite(max_step_s) || !(max_step_s > 0.0)) {
    throw InvalidArgument(option_error("max_step_s", max_step_s, "must be finite and > 0 [s]"));
  }
  if (max_steps <= 0) {
    throw InvalidArgument(option_error("max_steps", static_cast<double>(max_steps), "must be > 0"));
  }
  if (std::isnan(min_altitude_m) || min_altitude_m == std::numeric_limits<double>::infinity()) {
    throw InvalidArgument(option_error("min_altitude_m", min_altitude_m, "must be a number below +infinity [m]"));
  }
}

Propagator::Propagator(PropagatorOptions options) : options_(std::move(options)) { options_.validate(); }

PropagationResult Propagator::propagate(const ForceModel& force, const CartesianState& initial,
                                        const Epoch& final_epoch) const {
  check_initial(initial);
  PropagationResult result;
  result.final_state = initial;
  const double span = final_epoch - initial.epoch;
  if (span == 0.0) return result;
  const double sign = span > 0.0 ? 1.0 : -1.0;
  std::vector<CartesianState> none;
  dispatch(options_, force, initial, sign, std::abs(span), OutputPlan{}, result, none, {}, final_epoch);
  return result;
}

TrajectoryResult Propagator::propagate_to(const ForceModel& force, const CartesianState& initial,
                                          const std::vector<Epoch>& output_epochs) const {
  check_initial(initial);
  TrajectoryResult out;
  out.summary.final_state = initial;
  if (output_epochs.empty()) return out;
  for (std::size_t k = 1; k < output_epochs.size(); ++k) {
    if (output_epochs[k] < output_epochs[k - 1]) {
      throw InvalidArgument("Propagator::propagate_to: output epochs must be sorted ascending; epoch " +
                            std::to_string(k) + " (" + describe(output_epochs[k]) + ") precedes epoch " +
                            std::to_string(k - 1) + " (" + describe(output_epochs[k - 1]) + ")");
    }
  }
  const bool forward = output_epochs.back() > initial.epoch;
  const bool backward = output_epochs.front() < initial.epoch;
  if (forward && backward) {
    throw InvalidArgument("Propagator::propagate_to: output epochs lie on both sides of the initial epoch " +
                          describe(initial.epoch) + " (" + describe(output_epochs.front()) + " .. " +
                          describe(output_epochs.back()) + "); propagate each side separately");
  }
  const double sign = backward ? -1.0 : 1.0;
  const std::size_t n = output_epochs.size();
  OutputPlan plan;
  plan.s.reserve(n);
  plan.request_index.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t k = backward ? n - 1 - j : j;
    plan.s.push_back(sign * (output_epochs[k] - initial.epoch));
    plan.request_index.push_back(k);
  }
  std::vector<CartesianState> states(n);
  const double s_final = plan.s.back();
  const Epoch final_epoch = backward ? output_epochs.front() : output_epochs.back();
  std::size_t reached = n;
  if (s_final > 0.0) {
    reached = dispatch(options_, force, initial, sign, s_final, plan, out.summary, states, output_epochs,
                       final_epoch);
  } else {
    for (std::size_t k = 0; k < n; ++k) {
      states[k] = initial;
      states[k].epoch = output_epochs[k];
    }
  }
  // Keep the epochs reached: those nearest the initial epoch, in ascending order.
  if (backward) {
    out.states.assign(states.end() - static_cast<std::ptrdiff_t>(reached), states.end());
  } else {
    out.states.assign(states.begin(), states.begin() + static_cast<std::ptrdiff_t>(reached));
  }
  return out;
}

TrajectoryResult Propagator::sample(const ForceModel& force, const CartesianState& initial,
                                    const Epoch& final_epoch, double step_s) const {
  if (!std::isfinite(step_s) || !(step_s > 0.0)) {
    throw InvalidArgument("Propagator::sample: step_s must be finite and > 0, got " + std::to_string(step_s));
  }
  const double span = final_epoch - initial.epoch;
  const double sign = span >= 0.0 ? 1.0 : -1.0;
  const double length = std::abs(span);
  const auto whole_steps = static_cast<std::int64_t>(std::floor(length / step_s * (1.0 + 1e-12)));
  std::vector<Epoch> epochs;
  epochs.reserve(static_cast<std::size_t>(whole_steps) + 2);
  for (std::int64_t k = 0; k <= whole_steps; ++k) {
    const double offset = std::min(static_cast<double>(k) * step_s, length);
    epochs.push_back(initial.epoch + sign * offset);
  }
  if (length - static_cast<double>(whole_steps) * step_s > 1e-9 * step_s) epochs.push_back(final_epoch);
  if (epochs.back() != final_epoch) epochs.back() = final_epoch;
  if (sign < 0.0) std::reverse(epochs.begin(), epochs.end());
  TrajectoryResult out = propagate_to(force, initial, epochs);
  if (sign < 0.0) std::reverse(out.states.begin(), out.states.end());
  return out;
}

PropagationResult propagate(const ForceModel& force, const CartesianState& initial, const Epoch& final_epoch,
                            const PropagatorOptions& options) {
  return Propagator(options).propagate(force, initial, final_epoch);
}

TrajectoryResult propagate_to(const ForceModel& force, const CartesianState& initial,
                              const std::vector<Epoch>& output_epochs, const PropagatorOptions& options) {
  return Propagator(options).propagate_to(force, initial, output_epochs);
}

TrajectoryResult sample(const ForceModel& force, const CartesianState& initial, const Epoch& final_epoch,
                        double step_s, const PropagatorOptions& options) {
  return Propagator(options).sample(force, initial, final_epoch, step_s);
}

}  // namespace dragfleet::astro
