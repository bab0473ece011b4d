// Propagator (Boost.Odeint Dormand-Prince 5(4) and Runge-Kutta-Fehlberg 7(8)).
// References: two-body integrals (specific energy -mu/2a and angular momentum r x v are constants of the Kepler
// problem) and the analytic Kepler solution (Kepler's equation, Vallado Alg. 10); dense output against
// direct propagation to each epoch (independent step sequences); forward-backward round trip; status cases
// built so that the expected outcome is known (perigee below 80 km, max_steps = 10, a NaN force).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/frames.hpp"
#include "astro/gravity/egm96.hpp"
#include "astro/gravity/point_mass_gravity.hpp"
#include "astro/gravity/spherical_harmonic_gravity.hpp"
#include "astro/propagation/propagator.hpp"
#include "orbit_test_helpers.hpp"

using namespace dragfleet;
using namespace dragfleet::astro;

namespace {

const Epoch kEpoch = Epoch::from_utc(2024, 3, 20, 0, 0, 0);
constexpr double kMu = constants::kMuEarth;

// ~500 km, e = 0.01, i = 51.6 deg.
CartesianState leo_state() {
  const test::Elements el{constants::kEarthRadiusEgm96 + 500e3, 0.01, 51.6 * constants::kDegToRad,
                          30 * constants::kDegToRad, 60 * constants::kDegToRad, 10 * constants::kDegToRad};
  return test::to_cartesian(el, kEpoch, kMu);
}

double energy(const CartesianState& s) { return 0.5 * s.v_eci_m_s.squaredNorm() - kMu / s.r_eci_m.norm(); }

PropagatorOptions options_for(IntegrationMethod method, double rel_tol, double abs_tol) {
  PropagatorOptions o;
  o.method = method;
  o.rel_tolerance = rel_tol;
  o.abs_tolerance = abs_tol;
  return o;
}

class NanAfter final : public SurfaceForce {
 public:
  explicit NanAfter(Epoch after) : after_(after) {}
  Vec3 acceleration_eci(const Epoch& epoch, const Vec3&, const Vec3&, const Attitude&) const override {
    return epoch > after_ ? Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0) : Vec3::Zero();
  }

 private:
  Epoch after_;
};

// A push of a_mps2 along the velocity from `from` on (right-continuous: on at exactly `from`), like a drag-mode
// change; from = -infinity-like (a far past epoch) for "always on".
class PushFrom final : public SurfaceForce {
 public:
  PushFrom(Epoch from, double a_mps2) : from_(from), a_(a_mps2) {}
  Vec3 acceleration_eci(const Epoch& epoch, const Vec3&, const Vec3& v, const Attitude&) const override {
    return epoch >= from_ ? Vec3(a_ * v.normalized()) : Vec3::Zero();
  }

 private:
  Epoch from_;
  double a_;
};

}  // namespace

// A force that jumps at an output epoch the Fehlberg integrator lands on is integrated from each side: the step
// ending there sees the left limit (its c = 1 stages, one of weight 41/840 in the solution, used to take the
// force after the jump: (41/840) h da of velocity error per switch, unseen by the error estimate). Independent
// reference: the same problem split into two propagations at the switch, each with a smooth force. With
// da = 1e-5 m/s^2 (about a Dove's full drag at 350 km) and rel 1e-10 (steps of ~150 s) the defect gave 16.5 m
// after a day, the fix 0.6 mm; required < 1 cm.
TEST(Propagator, AForceThatJumpsOnAnOutputEpochIsIntegratedFromEachSide) {
  const auto gravity = std::make_shared<PointMassGravity>(kMu);
  const CartesianState x0 = leo_state();
  const Epoch t_switch = kEpoch + 1234.5;
  const Epoch t_end = kEpoch + 86400.0;
  constexpr double kPush = 1e-5;
  PropagatorOptions o = options_for(IntegrationMethod::kRungeKuttaFehlberg78, 1e-10, 1e-4);  // steps of ~150 s
  o.max_step_s = 300.0;

  ForceModel switched(gravity);
  switched.add(std::make_shared<PushFrom>(t_switch, kPush));
  const TrajectoryResult one = Propagator(o).propagate_to(switched, x0, {t_switch, t_end});
  ASSERT_TRUE(one.summary.ok()) << one.summary.message;

  const ForceModel before(gravity);
  ForceModel after(gravity);
  after.add(std::make_shared<PushFrom>(kEpoch - 86400.0, kPush));
  const PropagationResult first = Propagator(o).propagate(before, x0, t_switch);
  const PropagationResult second = Propagator(o).propagate(after, first.final_state, t_end);
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_LT((one.states[0].r_eci_m - first.final_state.r_eci_m).norm(), 1e-6);
  const double dr = (one.states[1].r_eci_m - second.final_state.r_eci_m).norm();
  RecordProperty("position_difference_m", std::to_string(dr));
  EXPECT_LT(dr, 0.01);
}

class TwoBody : public ::testing::TestWithParam<IntegrationMethod> {};

TEST_P(TwoBody, OneDayConservesEnergyAndAngularMomentum) {
  const ForceModel force(std::make_shared<PointMassGravity>(kMu));
  const CartesianState x0 = leo_state();
  const PropagatorOptions o = options_for(GetParam(), 1e-12, 1e-6);
  const PropagationResult res = propagate(force, x0, kEpoch + 86400.0, o);
  ASSERT_TRUE(res.ok()) << res.message;
  EXPECT_EQ(res.final_state.epoch, kEpoch + 86400.0);
  const double e0 = energy(x0);
  const Vec3 h0 = x0.r_eci_m.cross(x0.v_eci_m_s);
  const Vec3 h1 = res.final_state.r_eci_m.cross(res.final_state.v_eci_m_s);
  EXPECT_LT(std::abs(energy(res.final_state) / e0 - 1.0), 1e-10);
  EXPECT_LT((h1 - h0).norm() / h0.norm(), 1e-10);

  // Against the analytic Kepler solution: M advances by n t, the other elements stay.
  const test::Elements el0 = test::to_elements(x0.r_eci_m, x0.v_eci_m_s, kMu);
  test::Elements el1 = el0;
  el1.M_rad = std::fmod(el0.M_rad + std::sqrt(kMu / std::pow(el0.a_m, 3)) * 86400.0, constants::kTwoPi);
  const CartesianState kepler = test::to_cartesian(el1, kEpoch + 86400.0, kMu);
  EXPECT_LT((res.final_state.r_eci_m - kepler.r_eci_m).norm(), 0.05);  // [m] after 15 revolutions
  std::cout << "two-body " << (GetParam() == IntegrationMethod::kDormandPrince54 ? "DP54" : "RKF78")
            << ": energy " << std::abs(energy(res.final_state) / e0 - 1.0) << ", |h| "
            << (h1 - h0).norm() / h0.norm() << ", position vs Kepler "
            << (res.final_state.r_eci_m - kepler.r_eci_m).norm() << " m, steps " << res.steps_accepted << "+"
            << res.steps_rejected << ", rhs " << res.rhs_evaluations << "\n";
}

TEST_P(TwoBody, ForwardThenBackwardReturnsToTheStart) {
  const ForceModel force(std::make_shared<PointMassGravity>(kMu));
  const CartesianState x0 = leo_state();
  const PropagatorOptions o = options_for(GetParam(), 1e-12, 1e-7);
  const PropagationResult fwd = propagate(force, x0, kEpoch + 6 * 3600.0, o);
  ASSERT_TRUE(fwd.ok());
  const PropagationResult back = propagate(force, fwd.final_state, kEpoch, o);
  ASSERT_TRUE(back.ok()) << back.message;
  EXPECT_EQ(back.final_state.epoch, kEpoch);
  EXPECT_LT((back.final_state.r_eci_m - x0.r_eci_m).norm(), 1e-3);
  EXPECT_LT((back.final_state.v_eci_m_s - x0.v_eci_m_s).norm(), 1e-6);
}

TEST_P(TwoBody, DenseOutputMatchesDirectPropagation) {
  // 10x10 gravity over 3 h; outputs at irregular epochs. Each output is compared with its own propagate() call,
  // whose last step lands on the epoch (a different step sequence).
  const ForceModel force(std::make_shared<SphericalHarmonicGravity>(egm96(), 10, 10));
  const CartesianState x0 = leo_state();
  const PropagatorOptions o = options_for(GetParam(), 1e-13, 1e-8);
  std::vector<Epoch> epochs;
  for (double t : {0.0, 1.5, 60.0, 600.25, 1234.5, 3600.0, 5000.0, 7200.0, 9999.9, 10800.0}) {
    epochs.push_back(kEpoch + t);
  }
  const TrajectoryResult traj = propagate_to(force, x0, epochs, o);
  ASSERT_TRUE(traj.summary.ok()) << traj.summary.message;
  ASSERT_EQ(traj.states.size(), epochs.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < epochs.size(); ++k) {
    EXPECT_EQ(traj.states[k].epoch, epochs[k]);
    const PropagationResult direct = propagate(force, x0, epochs[k], o);
    ASSERT_TRUE(direct.ok());
    const double d = (traj.states[k].r_eci_m - direct.final_state.r_eci_m).norm();
    worst = std::max(worst, d);
    EXPECT_LT(d, 1e-3) << "t = " << (epochs[k] - kEpoch) << " s";
  }
  EXPECT_EQ(traj.summary.final_state.epoch, epochs.back());
  std::cout << "dense output vs direct, worst " << worst << " m\n";
}

TEST_P(TwoBody, BackwardOutputsComeInAscendingOrder) {
  const ForceModel force(std::make_shared<PointMassGravity>(kMu));
  const CartesianState x0 = leo_state();
  const PropagatorOptions o = options_for(GetParam(), 1e-12, 1e-7);
  const std::vector<Epoch> epochs = {kEpoch - 5400.0, kEpoch - 100.0, kEpoch};
  const TrajectoryResult traj = propagate_to(force, x0, epochs, o);
  ASSERT_TRUE(traj.summary.ok());
  ASSERT_EQ(traj.states.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(traj.states[k].epoch, epochs[k]);
    const PropagationResult direct = propagate(force, x0, epochs[k], o);
    EXPECT_LT((traj.states[k].r_eci_m - direct.final_state.r_eci_m).norm(), 1e-3);
  }
  EXPECT_EQ(traj.states[2].r_eci_m, x0.r_eci_m);
}

TEST_P(TwoBody, FixedStepSampling) {
  const ForceModel force(std::make_shared<PointMassGravity>(kMu));
  const CartesianState x0 = leo_state();
  const PropagatorOptions o = options_for(GetParam(), 1e-11, 1e-6);
  const TrajectoryResult fwd = sample(force, x0, kEpoch + 1000.0, 60.0, o);
  ASSERT_TRUE(fwd.summary.ok());
  ASSERT_EQ(fwd.states.size(), 18u);  // 0, 60, ..., 960, 1000
  EXPECT_EQ(fwd.states.front().epoch, kEpoch);
  EXPECT_EQ(fwd.states[5].epoch, kEpoch + 300.0);
  EXPECT_EQ(fwd.states.back().epoch, kEpoch + 1000.0);
  const TrajectoryResult back = sample(force, x0, kEpoch - 120.0, 60.0, o);
  ASSERT_TRUE(back.summary.ok());
  ASSERT_EQ(back.states.size(), 3u);  // propagation order: 0, -60, -120
  EXPECT_EQ(back.states[0].epoch, kEpoch);
  EXPECT_EQ(back.states[2].epoch, kEpoch - 120.0);
  EXPECT_THROW(sample(force, x0, kEpoch + 1000.0, 0.0, o), InvalidArgument);
}

TEST_P(TwoBody, SurfaceHitStopsAtTheThreshold) {
  // Perigee radius 6378 km + 20 km: the orbit crosses 80 km on its way down.
  const ForceModel force(std::make_shared<PointMassGravity>(kMu));
  const double rp = constants::kWgs84A + 20e3, ra = constants::kWgs84A + 600e3;
  const test::Elements el{0.5 * (rp + ra), (ra - rp) / (ra + rp), 0.3, 0.0, 0.0, constants::kPi};  // at apogee
  const CartesianState x0 = test::to_cartesian(el, kEpoch, kMu);
  PropagatorOptions o = options_for(GetParam(), 1e-10, 1e-6);
  const PropagationResult res = propagate(force, x0, kEpoch + 86400.0, o);
  EXPECT_EQ(res.status, PropagationStatus::kSurfaceHit) << res.message;
  const double alt = ecef_to_geodetic(res.final_state.r_eci_m).altitude_m;
  EXPECT_LT(alt, 80e3);
  EXPECT_GT(alt, 80e3 - 10.0);  // located to 1e-6 s (~ a few mm at 8 km/s), below by at most one bisection width
  EXPECT_LT(res.final_state.epoch - kEpoch, 3000.0);  // within the first half revolution
  EXPECT_NE(res.message.find("min_altitude_m"), std::string::npos);
  // Disabled check: the propagation runs through (two-body does not care about the Earth).
  o.min_altitude_m = -std::numeric_limits<double>::infinity();
  EXPECT_TRUE(propagate(force, x0, kEpoch + 3000.0, o).ok());
}

TEST_P(TwoBody, MaxStepsAndNonFiniteForcesAreReportedAsStatus) {
  const CartesianState x0 = leo_state();
  PropagatorOptions o = options_for(GetParam(), 1e-10, 1e-6);
  o.max_steps = 10;
  const ForceModel two_body(std::make_shared<PointMassGravity>(kMu));
  const PropagationResult capped = propagate(two_body, x0, kEpoch + 86400.0, o);
  EXPECT_EQ(capped.status, PropagationStatus::kMaxStepsExceeded);
  EXPECT_EQ(capped.steps_accepted + capped.steps_rejected, 10);
  EXPECT_LT(capped.final_state.epoch, kEpoch + 86400.0);

  o.max_steps = 1'000'000;
  ForceModel bad(std::make_shared<PointMassGravity>(kMu));
  bad.add(std::make_shared<NanAfter>(kEpoch + 1000.0));
  const TrajectoryResult traj = propagate_to(bad, x0, {kEpoch + 500.0, kEpoch + 900.0, kEpoch + 2000.0}, o);
  EXPECT_EQ(traj.summary.status, PropagationStatus::kStateNonFinite);
  EXPECT_NE(traj.summary.message.find("non-finite acceleration"), std::string::npos) << traj.summary.message;
  EXPECT_TRUE(traj.summary.final_state.r_eci_m.allFinite());
  EXPECT_LE(traj.summary.final_state.epoch, kEpoch + 1000.0);
  EXPECT_EQ(traj.states.size(), 2u);  // the epochs before the NaN were reached
}

INSTANTIATE_TEST_SUITE_P(Methods, TwoBody,
                         ::testing::Values(IntegrationMethod::kDormandPrince54,
                                           IntegrationMethod::kRungeKuttaFehlberg78),
                         [](const ::testing::TestParamInfo<IntegrationMethod>& param_info) {
                           return param_info.param == IntegrationMethod::kDormandPrince54 ? std::string("DP54")
                                                                                          : std::string("RKF78");
                         });

TEST(PropagatorOptions, ValidationNamesTheBadOption) {
  const auto expect_rejected = [](PropagatorOptions o, const std::string& name) {
    try {
      o.validate();
      ADD_FAILURE() << name << " accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
    EXPECT_THROW(Propagator{o}, InvalidArgument);
  };
  PropagatorOptions o;
  EXPECT_NO_THROW(o.validate());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {0.0, -1e-9, nan, inf}) {
    o = {};
    o.abs_tolerance = bad;
    expect_rejected(o, "abs_tolerance");
    o = {};
    o.rel_tolerance = bad;
    expect_rejected(o, "rel_tolerance");
    o = {};
    o.initial_step_s = bad;
    expect_rejected(o, "initial_step_s");
    o = {};
    o.max_step_s = bad;
    expect_rejected(o, "max_step_s");
  }
  o = {};
  o.rel_tolerance = 1.0;
  expect_rejected(o, "rel_tolerance");
  o = {};
  o.max_steps = 0;
  expect_rejected(o, "max_steps");
  o = {};
  o.min_altitude_m = nan;
  expect_rejected(o, "min_altitude_m");
  o = {};
  o.method = static_cast<IntegrationMethod>(7);
  expect_rejected(o, "method");
}

TEST(Propagator, BadRequestsThrow) {
  const ForceModel force(std::make_shared<PointMassGravity>(kMu));
  CartesianState x0 = leo_state();
  const Propagator p;
  EXPECT_THROW(p.propagate_to(force, x0, {kEpoch + 10.0, kEpoch + 5.0}), InvalidArgument);   // unsorted
  EXPECT_THROW(p.propagate_to(force, x0, {kEpoch - 10.0, kEpoch + 5.0}), InvalidArgument);   // both sides
  x0.v_eci_m_s.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(p.propagate(force, x0, kEpoch + 10.0), InvalidArgument);
}

TEST(Propagator, ZeroSpanAndEmptyRequests) {
  const ForceModel force(std::make_shared<PointMassGravity>(kMu));
  const CartesianState x0 = leo_state();
  const PropagationResult same = propagate(force, x0, kEpoch);
  EXPECT_TRUE(same.ok());
  EXPECT_EQ(same.final_state.r_eci_m, x0.r_eci_m);
  EXPECT_EQ(same.rhs_evaluations, 0);
  const TrajectoryResult none = propagate_to(force, x0, {});
  EXPECT_TRUE(none.summary.ok());
  EXPECT_TRUE(none.states.empty());
}
