// controller/formation_state_fit: the re-plan's state fitted to an arc of OD against the plan in force. References:
// OD exactly on the plan gives the plan's state back; with Gaussian OD noise (1 m, 1 mm/s per axis, seeded) the
// fitted delta a is several times closer than a single pair's (the along-track drift of an a error is what the arc
// sees: ~2.4 m of delta a per 1 mm/s for one pair).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "formation_test_support.hpp"

namespace dragfleet::controller {
namespace {

using namespace planner3d::traub_index;

TEST(FormationStateFit, AnArcOnThePlanGivesThePlanBack) {
  const FormationStart& start = test::short_start();
  ASSERT_TRUE(start.ok) << start.message;
  const FormationPlanInForce& plan = start.state.plan;
  const planner3d::ManeuverRequest req = planner3d::parse_maneuver_request(start.state.request_json);
  std::vector<FormationOd> arc;
  for (double t = 60.0; t <= 2700.0; t += 60.0) arc.push_back(test::od_on_plan(plan, plan.start + t));
  const FormationStateFit fit = fit_formation_state(arc, plan, req);
  const Eigen::VectorXd p = plan.trajectory.state(2700.0);
  EXPECT_EQ(fit.samples, 45);
  EXPECT_LT(std::abs(fit.state(kDeltaE) - p(kDeltaE)), 1e-3);
  EXPECT_LT(std::abs(fit.state(kDeltaE + 1) - p(kDeltaE + 1)) * p(kChief), 1e-3);
  EXPECT_LT(std::abs(fit.state(kChief) - p(kChief)), 1e-2);
  EXPECT_EQ(fit.state(kPsiC), std::clamp(p(kPsiC), -req.psi_max_rad, req.psi_max_rad));
}

TEST(FormationStateFit, TheArcBeatsASinglePairUnderOdNoise) {
  const FormationStart& start = test::short_start();
  ASSERT_TRUE(start.ok) << start.message;
  const FormationPlanInForce& plan = start.state.plan;
  const planner3d::ManeuverRequest req = planner3d::parse_maneuver_request(start.state.request_json);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01;
  auto noisy = [&](astro::CartesianState s) {
    for (int k = 0; k < 3; ++k) s.r_eci_m(k) += 1.0 * n01(rng);
    for (int k = 0; k < 3; ++k) s.v_eci_m_s(k) += 1e-3 * n01(rng);
    return s;
  };
  const Eigen::VectorXd p = plan.trajectory.state(2700.0);
  double single2 = 0.0, fit2 = 0.0;
  const int trials = 10;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<FormationOd> arc;
    for (double t = 60.0; t <= 2700.0; t += 60.0) {
      FormationOd od = test::od_on_plan(plan, plan.start + t);
      arc.push_back({od.epoch, noisy(od.chief), noisy(od.deputy)});
    }
    const double e_single = measured_traub_state(arc.back(), plan, req)(kDeltaE) - p(kDeltaE);
    const double e_fit = fit_formation_state(arc, plan, req).state(kDeltaE) - p(kDeltaE);
    single2 += e_single * e_single;
    fit2 += e_fit * e_fit;
  }
  const double single_rms = std::sqrt(single2 / trials), fit_rms = std::sqrt(fit2 / trials);
  std::printf("delta a error RMS over %d arcs: single pair %.3f m, arc fit %.3f m\n", trials, single_rms, fit_rms);
  EXPECT_GT(single_rms, 1.0);
  EXPECT_LT(fit_rms, 0.5 * single_rms);
}

}  // namespace
}  // namespace dragfleet::controller
