// controller/formation_replan: the shrinking-horizon re-planning cycle of a 3D formation maneuver, on the 2-orbit
// maneuver of tests/planner3d/test_short_maneuver.cpp. References: the principle of optimality (a re-plan from a
// state ON the plan, with the plan's own model, to the same terminal formation at the same final time, is the rest
// of the plan: the warm start maps it correctly); a re-plan that fails leaves the commands in force untouched (JSON
// of the state identical but the counters); inside the final coast no re-plan is made.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "astro/relative/relative_position_map.hpp"
#include "formation_test_support.hpp"
#include "planner3d/verification.hpp"

namespace dragfleet::controller {
namespace {

using namespace planner3d::traub_index;

double period_s() {
  const planner3d::ManeuverRequest r = planner3d::parse_maneuver_request(test::short_request_json());
  return 2.0 * astro::constants::kPi * std::sqrt(std::pow(r.a_m, 3) / astro::constants::kMuEarth);
}

nlohmann::json plan_json(const FormationManeuverState& s) { return formation_state_to_json(s)["plan"]; }

TEST(FormationReplan, WithoutPerturbationTheReplanIsTheRestOfThePlan) {
  const FormationStart& start = test::short_start();
  ASSERT_TRUE(start.ok) << start.message;
  const FormationManeuverState& s = start.state;
  const astro::Epoch epoch = s.plan.start + 0.5 * period_s();
  FormationReplanOptions o;
  o.refresh_models = false;  // the plan's own model: any difference is the re-plan's
  o.final_coast_orbits = 0.5;
  const FormationReplanOutcome r =
      replan_formation_maneuver(s, test::od_on_plan(s.plan, epoch), o, test::moderate_environment());
  ASSERT_EQ(r.record.status, ReplanStatus::kReplanned) << r.record.message;
  EXPECT_LT(r.record.deviation_from_plan_m, 0.01);  // the OD is on the plan (mean -> GCRF -> mean)
  EXPECT_EQ(r.state.plan.revision, 1);
  EXPECT_EQ(r.state.plan.start, epoch);
  EXPECT_EQ(r.state.replans, 1);
  EXPECT_TRUE(r.record.path_satisfied);
  EXPECT_NEAR(r.state.plan.trajectory.final_time(), s.final_epoch - epoch, 1e-6);  // same final epoch
  // The new plan against the rest of the old one: relative orbit (Appendix C), chief a, yaw.
  double max_rho = 0.0, max_yaw = 0.0;
  for (double t = epoch - s.plan.start; t <= s.plan.trajectory.final_time(); t += 30.0) {
    const Eigen::VectorXd a = s.plan.trajectory.state(t);
    const Eigen::VectorXd b = r.state.plan.trajectory.state(t - (epoch - s.plan.start));
    const auto ra = astro::relative_position_lvlh<double>(a.segment<6>(kChief), a.segment<6>(kDeltaE));
    const auto rb = astro::relative_position_lvlh<double>(b.segment<6>(kChief), b.segment<6>(kDeltaE));
    max_rho = std::max(max_rho, (ra - rb).norm());
    max_yaw = std::max({max_yaw, std::abs(a(kPsiC) - b(kPsiC)), std::abs(a(kPsiD) - b(kPsiD))});
  }
  const double tf_old = s.plan.trajectory.final_time();
  const double da_end = r.state.plan.trajectory.state(r.state.plan.trajectory.final_time())(kChief) -
                        s.plan.trajectory.state(tf_old)(kChief);
  RecordProperty("max_rho_m", std::to_string(max_rho));
  std::printf("no-perturbation re-plan: max |rho| difference %.4f m, max yaw difference %.4f deg, final a_C %.4f m, "
              "%d Ipopt iterations, %.2f s\n",
              max_rho, max_yaw * astro::constants::kRadToDeg, da_end, r.record.ipopt_iterations,
              r.record.solve_wall_s);
  // Tolerances: the two plans are collocation solutions on different meshes of a problem whose optimum is flat in
  // the slew timing (measured, default options: 0.48 m, 1.5 deg, 0.045 m; without mesh refinement 4.4 m, 5.0 deg,
  // 0.27 m; two refinements 0.18 m, 1.8 deg, 0.024 m). The objective (a_C(t_f)) is reproduced ten times tighter.
  EXPECT_LT(max_rho, 1.0);
  EXPECT_LT(std::abs(da_end), 0.1);
  EXPECT_LT(max_yaw, 3.0 * astro::constants::kDegToRad);
  EXPECT_LT(r.record.terminal_error_m, 1e-3);
}

TEST(FormationReplan, AFailedReplanKeepsTheCommandsInForce) {
  const FormationStart& start = test::short_start();
  ASSERT_TRUE(start.ok) << start.message;
  const FormationManeuverState& s = start.state;
  const astro::Epoch epoch = s.plan.start + 0.5 * period_s();
  FormationReplanOptions o;
  o.final_coast_orbits = 0.5;
  // The deputy 20 km off its planned place: far beyond the differential-drag authority of 1.5 orbits.
  FormationOd od = test::od_on_plan(s.plan, epoch);
  od.deputy.r_eci_m += 20e3 * od.deputy.v_eci_m_s.normalized();
  const FormationReplanOutcome r = replan_formation_maneuver(s, od, o, test::moderate_environment());
  EXPECT_EQ(r.record.status, ReplanStatus::kFailedKept);
  EXPECT_FALSE(r.record.message.empty());
  EXPECT_EQ(plan_json(r.state), plan_json(s));  // the commands in force, bit for bit
  EXPECT_EQ(r.state.failed_replans, s.failed_replans + 1);
  EXPECT_EQ(r.state.replans, s.replans);
  EXPECT_EQ(r.state.last_status, "failed_kept");
  EXPECT_EQ(r.state.last_message, r.record.message);
  // A cancelled re-plan is a failed one too.
  std::atomic<bool> cancel{true};
  const FormationReplanOutcome c =
      replan_formation_maneuver(s, test::od_on_plan(s.plan, epoch), o, test::moderate_environment(), nullptr, &cancel);
  EXPECT_EQ(c.record.status, ReplanStatus::kFailedKept);
  EXPECT_EQ(plan_json(c.state), plan_json(s));
}

TEST(FormationReplan, InsideTheFinalCoastNothingIsReplanned) {
  const FormationStart& start = test::short_start();
  ASSERT_TRUE(start.ok) << start.message;
  const FormationManeuverState& s = start.state;
  FormationReplanOptions o;  // coast: the last orbit
  const astro::Epoch epoch = s.final_epoch - 0.5 * period_s();
  const FormationReplanOutcome r =
      replan_formation_maneuver(s, test::od_on_plan(s.plan, epoch), o, test::moderate_environment());
  EXPECT_EQ(r.record.status, ReplanStatus::kCoasting);
  EXPECT_EQ(plan_json(r.state), plan_json(s));
  EXPECT_EQ(r.state.replans, 0);
  // The re-plan epochs: counted back from one coast before t_f, an interval apart, the first at least half an
  // interval after the start.
  o.replan_interval_orbits = 0.25;
  const std::vector<astro::Epoch> epochs = replan_epochs(s, o);
  ASSERT_FALSE(epochs.empty());
  EXPECT_NEAR(s.final_epoch - epochs.back(), period_s(), 1e-6);
  for (std::size_t k = 1; k < epochs.size(); ++k) EXPECT_NEAR(epochs[k] - epochs[k - 1], 0.25 * period_s(), 1e-6);
  EXPECT_GE(epochs.front() - s.plan.start, 0.125 * period_s());
  EXPECT_LT(epochs.front() - s.plan.start, 0.375 * period_s());
}

}  // namespace
}  // namespace dragfleet::controller
