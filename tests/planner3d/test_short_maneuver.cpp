// A short (2-orbit) Traub-type maneuver end to end through plan_maneuver (Traub Sec. 3-4 set-up: Table 1 chief,
// 3U + panels satellites, ISO 14222 space weather, yaw bounds of Sec. 4.1): the deputy 300 m ahead with a 10 m
// cross-track oscillation is brought to the chief's position (d = 0, rho_z = 0) in 1.5-2.5 orbits. The checks are
// the acceptance criteria of the planner: optimal status, terminal formation met in the re-integration by an
// independent integrator (below 1 m in the Appendix C map), path constraints (Eq. 40-42) satisfied on a dense grid,
// the truth model runs; plus the failure paths (unreachable target, cancellation) returning a status.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "planner3d/maneuver_planner.hpp"
#include "planner3d/maneuver_request.hpp"

namespace dragfleet::planner3d {
namespace {

ManeuverRequest short_request() {
  ManeuverRequest r = parse_maneuver_request(builtin_case_json("traub-1"));
  r.name = "two-orbit";
  r.initial_formation = {};
  r.initial_formation.d_m = 300.0;
  r.initial_formation.rho_z_m = 10.0;
  r.initial_formation.beta0_rad = 0.5 * astro::constants::kPi;
  r.final_formation = {};
  const double period = 2.0 * astro::constants::kPi * std::sqrt(std::pow(r.a_m, 3) / astro::constants::kMuEarth);
  r.tf_min_s = 1.5 * period;
  r.tf_guess_s = 2.0 * period;
  r.tf_max_s = 2.5 * period;
  r.solver.max_mesh_iterations = 4;
  return r;
}

TEST(ShortManeuver, PlansVerifiesAndMeetsTheTerminalFormation) {
  const ManeuverRequest req = short_request();
  const ManeuverResult r = plan_maneuver(req);
  ASSERT_TRUE(r.status == ManeuverStatus::kOptimal || r.status == ManeuverStatus::kAcceptable) << r.message;
  EXPECT_GE(r.t_f_s, req.tf_min_s - 1e-6);
  EXPECT_LE(r.t_f_s, req.tf_max_s + 1e-6);
  EXPECT_GT(r.ipopt_iterations, 0);
  EXPECT_LT(r.max_defect, 1e-6);
  EXPECT_LT(r.terminal_formation_error_m, 0.01);
  // Independent re-integration (Odeint RKF78) of the plant with the planned yaw profiles and with the torques.
  ASSERT_TRUE(r.reintegration_yaw.ok) << r.reintegration_yaw.message;
  ASSERT_TRUE(r.reintegration_torque.ok) << r.reintegration_torque.message;
  EXPECT_LT(r.reintegration_yaw.max_relative_position_error_m, 1.0);
  EXPECT_LT(r.reintegration_yaw.final_formation_error_m, 1.0);
  EXPECT_LT(r.reintegration_torque.final_formation_error_m, 1.0);
  // Eq. 40-42 on the delivered polynomials between the nodes: a dense grid (every node gap cut so that each mesh
  // interval has at least 20 pieces) and the Bernstein enclosures, which bound the polynomials everywhere.
  EXPECT_TRUE(r.path.satisfied) << r.path.max_abs_psi_rad << " " << r.path.max_abs_psi_dot_rad_s << " "
                                << r.path.max_abs_torque_n_m;
  EXPECT_GE(r.path.grid_points, 20 * r.final_intervals);
  EXPECT_LE(r.path.max_abs_psi_dot_rad_s, req.psi_dot_max_rad_s);  // Eq. 41, no tolerance
  EXPECT_LE(r.path.enclosure_abs_psi_dot_rad_s, req.psi_dot_max_rad_s);
  EXPECT_GE(r.path.enclosure_abs_psi_dot_rad_s, r.path.max_abs_psi_dot_rad_s);  // a bound, not a sample
  EXPECT_GT(r.path.max_abs_psi_dot_rad_s, 0.9 * req.psi_dot_max_rad_s);         // the slews run close to the limit
  // The yaw profile the satellites fly changes no faster than Eq. 41 either (its derivative is enclosed through
  // the psi' values at the collocation points, equal to it up to the defect tolerance).
  EXPECT_LE(r.path.enclosure_abs_yaw_profile_rate_rad_s, req.psi_dot_max_rad_s);
  EXPECT_LE(r.path.enclosure_abs_psi_rad, req.psi_max_rad);  // Eq. 40
  EXPECT_LE(r.path.enclosure_abs_torque_n_m,
            std::min(req.chief.max_wheel_torque_n_m, req.deputy.max_wheel_torque_n_m));  // Eq. 42
  // Boundary yaw conditions psi = psi' = 0 at both ends (Traub Table 1).
  ASSERT_FALSE(r.samples.empty());
  EXPECT_NEAR(r.samples.front().psi_chief_rad, 0.0, 1e-9);
  EXPECT_NEAR(r.samples.back().psi_deputy_rad, 0.0, 1e-9);
  EXPECT_NEAR(r.samples.back().psi_dot_chief_rad_s, 0.0, 1e-9);
  // The chief decays (drag only takes energy) and the plan uses differential yaw.
  EXPECT_GT(r.delta_a_chief_m, 50.0);
  double max_diff = 0.0;
  for (const auto& s : r.samples) max_diff = std::max(max_diff, std::abs(s.aoa_chief_rad - s.aoa_deputy_rad));
  EXPECT_GT(max_diff, 0.05);
  // The truth model runs and sees a similar decay (its density is NRLMSISE-00 itself, not the Eq. 28 fit).
  ASSERT_TRUE(r.truth_model_run) << r.truth.message;
  EXPECT_NEAR(r.truth.chief_decay_m / r.delta_a_chief_m, 1.0, 0.35);
}

TEST(ShortManeuver, UnreachableTargetIsAStatusNotACrash) {
  ManeuverRequest req = short_request();
  req.initial_formation.d_m = 30000.0;  // 30 km in at most 2.5 orbits: far beyond the differential drag authority
  req.solver.max_mesh_iterations = 0;
  req.solver.max_iterations = 150;
  req.solver.verify_truth_model = false;
  const ManeuverResult r = plan_maneuver(req);
  EXPECT_TRUE(r.status == ManeuverStatus::kInfeasible || r.status == ManeuverStatus::kNotConverged)
      << to_string(r.status) << ": " << r.message;
  EXPECT_FALSE(r.message.empty());
}

class CancelAfter final : public ManeuverObserver {
 public:
  explicit CancelAfter(std::atomic<bool>& flag) : flag_(flag) {}
  void on_iteration(const ManeuverProgress& p) override {
    if (p.ipopt.iteration >= 3) flag_ = true;
  }

 private:
  std::atomic<bool>& flag_;
};

TEST(ShortManeuver, CancellationStopsThePlan) {
  std::atomic<bool> cancel{false};
  CancelAfter obs(cancel);
  const ManeuverResult r = plan_maneuver(short_request(), &obs, &cancel);
  EXPECT_EQ(r.status, ManeuverStatus::kCancelled);
  EXPECT_LE(r.ipopt_iterations, 5);
}

TEST(ShortManeuver, InvalidRequestIsAStatus) {
  ManeuverRequest req = short_request();
  req.tf_min_s = 2.0 * req.tf_max_s;
  const ManeuverResult r = plan_maneuver(req);
  EXPECT_EQ(r.status, ManeuverStatus::kInvalidRequest);
  EXPECT_NE(r.message.find("inverted"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace dragfleet::planner3d
