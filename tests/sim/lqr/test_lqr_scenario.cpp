// Strict parsing of the LQR case files (sim/scenarios/mazal-*.json). The bundled values are checked against
// Mazal et al. (JGCD 2016) Table 1 and Sec. IV (masses, faces, initial mean elements, epoch, rho*, C_D*, gains).
#include <gtest/gtest.h>

#include <string>

#include "astro/core/constants.hpp"
#include "controller/lqr_options_codec.hpp"
#include "sim/lqr/lqr_scenario.hpp"
#include "sim/lqr/lqr_simulator.hpp"
#include "tests/sim/lqr/lqr_test_support.hpp"

namespace dragfleet::sim {
namespace {

constexpr const char* kMinimal = R"({"method": "lqr", "epoch": "2010-01-11T12:23:00.000Z"})";

void expect_error_naming(const std::string& doc, const std::string& key) {
  try {
    (void)parse_lqr_scenario(doc, "test.json");
    FAIL() << "accepted: " << doc;
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << "message '" << e.what() << "' lacks " << key;
  }
}

/// kMinimal with one more member.
std::string with(const std::string& member) {
  return std::string(R"({"method": "lqr", "epoch": "2010-01-11T12:23:00.000Z", )") + member + "}";
}

TEST(LqrScenario, BundledCasesFollowTable1) {
  const char* names[] = {"mazal-case-1", "mazal-case-2", "mazal-case-3", "mazal-case-4", "mazal-case-5"};
  const double inclination[] = {10, 97, 10, 97, 97};
  const bool cook[] = {false, false, true, true, true};
  const bool corotation[] = {false, false, false, true, true};
  const char* gravity[] = {"zonal:2", "zonal:2", "zonal:2", "zonal:8", "zonal:8"};
  const double q[] = {5e-17, 5e-17, 5e-17, 5e-17, 5e-19};
  for (int k = 0; k < 5; ++k) {
    SCOPED_TRACE(names[k]);
    const std::string text = test::read_text(test::scenario_path(names[k]));
    EXPECT_TRUE(is_lqr_scenario(text));
    const LqrScenario s = parse_lqr_scenario(text, names[k]);
    EXPECT_EQ(s.name, names[k]);
    EXPECT_EQ(s.epoch, astro::Epoch::from_utc(2010, 1, 11, 12, 23, 0.0));
    EXPECT_EQ(s.satellites.mass_kg, 5.0);
    EXPECT_EQ(s.satellites.s1_m2, 0.06);
    EXPECT_EQ(s.satellites.s2_m2, 0.01);
    EXPECT_EQ(s.satellites.s3_m2, 0.06);
    EXPECT_EQ(s.chaser.a_km, 6800.0);
    EXPECT_EQ(s.chaser.e, 0.0005);
    EXPECT_EQ(s.chaser.mean_anomaly_deg, 0.0);
    EXPECT_EQ(s.target.a_km, 6800.01);
    EXPECT_EQ(s.target.e, 0.001);
    EXPECT_EQ(s.target.mean_anomaly_deg, 20.0);
    EXPECT_EQ(s.chaser.inclination_deg, inclination[k]);
    EXPECT_EQ(s.target.inclination_deg, inclination[k]);
    EXPECT_EQ(s.truth.drag.model == DragCoefficientModel::kCook, cook[k]);
    if (!cook[k]) {
      EXPECT_EQ(s.truth.drag.cd, 2.39);
    } else {
      EXPECT_EQ(s.truth.drag.wall_temperature_K, 273.0);
      EXPECT_EQ(s.truth.drag.mass_ratio, 0.215);
    }
    EXPECT_EQ(s.truth.drag.co_rotating_atmosphere, corotation[k]);
    EXPECT_EQ(s.truth.gravity, gravity[k]);
    EXPECT_EQ(s.truth.space_weather, "cssi");
    const controller::LqrCycleOptions& o = s.controller.options;
    EXPECT_EQ(o.cd_nominal, 2.2);
    ASSERT_TRUE(o.densities.has_value());
    EXPECT_EQ(o.densities->rho_chaser_kg_m3, 1.1e-12);
    EXPECT_EQ(o.densities->rho_target_kg_m3, 1.1e-12);
    EXPECT_EQ(o.weights.q1_tilde, q[k]);
    EXPECT_EQ(o.weights.q2_tilde, q[k]);
    EXPECT_EQ(o.s1_m2, 0.06);  // the controller knows the faces
    EXPECT_EQ(o.s2_m2, 0.01);
    EXPECT_EQ(o.step_s, 600.0);
    EXPECT_FALSE(o.a0_m.has_value());  // the target's mean a at the first cycle
    EXPECT_EQ(o.relative_angle, controller::LqrRelativeAngle::kArgumentOfLatitude);
    // a0 = a_T(t0) (Mazal Sec. IV).
    EXPECT_NEAR(lqr_controller_config(s).plant.a0_m, 6800.01e3, 1e-6);
  }
  const LqrScenario h = test::bundled_case("mazal-holdout-60deg");
  EXPECT_EQ(h.target.mean_anomaly_deg, 60.0);
}

TEST(LqrScenario, TheControllerBlockGoesThroughTheOptionsCodec) {
  // The members of an lqr fleet's "lqr" settings, the controller's faces from "satellites" unless given.
  const LqrScenario s = parse_lqr_scenario(with(R"("satellites": {"s1_m2": 0.05, "s2_m2": 0.02},
      "controller": {"cycle_interval_s": 86400, "step_s": 300, "horizon_days": 2, "cd": 2.3, "q1": 1e-17,
                     "q2": 2e-17, "rho_chaser_kg_m3": 1e-12, "rho_target_kg_m3": 1.2e-12, "a0_km": 6790,
                     "inclination_deg": 12, "relative_angle": "relative_mean_longitude", "settle_radius": 0.05})"),
                                           "full");
  const controller::LqrCycleOptions& o = s.controller.options;
  EXPECT_EQ(s.controller.cycle_interval_s, 86400.0);
  EXPECT_EQ(o.s1_m2, 0.05);
  EXPECT_EQ(o.s2_m2, 0.02);
  EXPECT_EQ(o.step_s, 300.0);
  EXPECT_EQ(o.horizon_s, 2.0 * 86400.0);
  EXPECT_EQ(o.cd_nominal, 2.3);
  EXPECT_EQ(o.weights.q1_tilde, 1e-17);
  EXPECT_EQ(o.weights.q2_tilde, 2e-17);
  EXPECT_EQ(o.densities->rho_chaser_kg_m3, 1e-12);
  EXPECT_EQ(o.densities->rho_target_kg_m3, 1.2e-12);
  EXPECT_EQ(*o.a0_m, 6790e3);
  EXPECT_EQ(*o.inclination_rad, 12.0 * astro::constants::kDegToRad);
  EXPECT_EQ(o.relative_angle, controller::LqrRelativeAngle::kRelativeMeanLongitude);
  EXPECT_EQ(o.settle_radius_normalised, 0.05);
  EXPECT_EQ(lqr_controller_config(s).plant.a0_m, 6790e3);
  // The controller's own faces may differ from the truth's.
  const LqrScenario t = parse_lqr_scenario(with(R"("controller": {"s1_m2": 0.055})"), "faces");
  EXPECT_EQ(t.controller.options.s1_m2, 0.055);
  EXPECT_EQ(t.satellites.s1_m2, 0.06);
}

TEST(LqrScenario, EveryShippedControllerBlockReachesTheDaemonsCodecUnchanged) {
  // What `simulate --against` sends as the fleet's settings is decoded by dragfleetd into the options the
  // in-process run uses (lqr_run_options), for every bundled case.
  for (const char* name : {"mazal-case-1", "mazal-case-2", "mazal-case-3", "mazal-case-4", "mazal-case-5",
                           "mazal-holdout-60deg", "mazal-case-1-eclipse"}) {
    SCOPED_TRACE(name);
    const LqrScenario s = test::bundled_case(name);
    const nlohmann::json sent = controller::encode_lqr_options(s.controller.options);
    const controller::LqrCycleOptions decoded = controller::decode_lqr_options(nlohmann::json::parse(sent.dump()));
    EXPECT_EQ(controller::encode_lqr_options(decoded), sent);
    EXPECT_EQ(controller::encode_lqr_options(decoded), controller::encode_lqr_options(lqr_run_options(s)));
    EXPECT_EQ(decoded.weights.q1_tilde, s.controller.options.weights.q1_tilde);
    EXPECT_EQ(decoded.step_s, s.controller.options.step_s);
  }
}

TEST(LqrScenario, TellsLqrFilesFromPhasingFiles) {
  EXPECT_TRUE(is_lqr_scenario(kMinimal));
  EXPECT_FALSE(is_lqr_scenario(test::read_text(test::scenario_path("smoke"))));
  EXPECT_FALSE(is_lqr_scenario("{not json"));
  EXPECT_FALSE(is_lqr_scenario(R"({"method": "phasing"})"));
  EXPECT_FALSE(is_lqr_scenario("[1, 2]"));
}

TEST(LqrScenario, DefaultsAreMazalCaseOne) {
  const LqrScenario s = parse_lqr_scenario(kMinimal, "minimal");
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.target.mean_anomaly_deg, 20.0);
  EXPECT_EQ(s.truth.drag.cd, 2.39);
  EXPECT_EQ(s.controller.options.step_s, 600.0);
  EXPECT_EQ(s.controller.cycle_interval_s, 600.0);  // absent: a cycle every hold
  EXPECT_EQ(s.controller.options.horizon_s, 86400.0);
  ASSERT_TRUE(s.controller.options.densities.has_value());
  EXPECT_EQ(s.controller.options.densities->rho_target_kg_m3, 1.1e-12);  // Mazal Sec. IV
  EXPECT_EQ(s.propagation.method, astro::IntegrationMethod::kRungeKuttaFehlberg78);
}

TEST(LqrScenario, UnknownKeysAreNamed) {
  expect_error_naming(with(R"("colour": 1)"), "'colour' is not a known key");
  expect_error_naming(with(R"("truth": {"drag_coefficient": {"model": "cook", "cd": 2.2}})"),
                      "truth.drag_coefficient.cd");
  expect_error_naming(with(R"("controller": {"q3": 1e-17})"), "controller.q3");
  // The keys of the phasing controller or of the old file format are not LQR keys.
  expect_error_naming(with(R"("controller": {"q1_tilde": 5e-17})"), "'controller.q1_tilde' is not a known key");
  expect_error_naming(with(R"("controller": {"update_interval_s": 600})"), "controller.update_interval_s");
  expect_error_naming(with(R"("chaser": {"a_km": 6800, "ecc": 0.001})"), "chaser.ecc");
}

TEST(LqrScenario, WrongTypesAndRangesAreNamed) {
  expect_error_naming(with(R"("days": "ten")"), "'days' must be a number");
  expect_error_naming(with(R"("days": 0)"), "'days' must be in");
  expect_error_naming(with(R"("chaser": {"e": 0.5})"), "chaser.e");
  expect_error_naming(with(R"("truth": {"co_rotation": 1})"), "truth.co_rotation");
  expect_error_naming(with(R"("truth": {"space_weather": "omniweb"})"), "truth.space_weather");
  expect_error_naming(with(R"("truth": {"gravity": "zonal:12"})"), "truth.gravity");
  expect_error_naming(with(R"("target": {"inclination_deg": 63.435})"), "target.inclination_deg");
  expect_error_naming(with(R"("output": {"checkpoint_days": [100, "x"]})"), "output.checkpoint_days");
  expect_error_naming(with(R"("output": {"checkpoint_days": [-5]})"), "output.checkpoint_days");
  expect_error_naming(with(R"("output": {"record_interval_s": 900})"), "output.record_interval_s");
  expect_error_naming(R"({"epoch": "2010-01-11T12:23:00.000Z"})", "'method' is required");
  expect_error_naming(R"({"method": "phasing", "epoch": "2010-01-11T12:23:00.000Z"})", "'method' must be one of");
  expect_error_naming(R"({"method": "lqr"})", "'epoch' is required");
  expect_error_naming(R"({"method": "lqr", "epoch": "2010-02-30T00:00:00Z"})", "epoch");
  expect_error_naming("{", "not valid JSON");
}

TEST(LqrScenario, BadControllerInputIsAClearError) {
  // Gains <= 0 (Mazal Sec. III B needs q1, q2 > 0).
  expect_error_naming(with(R"("controller": {"q1": 0})"), "'controller.q1' must be in");
  expect_error_naming(with(R"("controller": {"q2": -5e-17})"), "controller.q2");
  expect_error_naming(with(R"("controller": {"q1": "5e-17"})"), "'controller.q1' must be a number");
  // S2 > S1: the allocation of Eq. 63 holds the minimum cross-section at beta = 90 deg.
  expect_error_naming(with(R"("satellites": {"s1_m2": 0.01, "s2_m2": 0.06})"), "satellites.s2_m2");
  // No differential authority in one direction (Sec. III D: -rho_C* + rho_T* zeta < 0 fails).
  expect_error_naming(with(R"("controller": {"rho_chaser_kg_m3": 1e-13, "rho_target_kg_m3": 1.1e-12})"),
                      "no differential drag authority");
  // Identical satellites whose cross-section cannot change (a cube face on: S2 = S1 gives zeta = 0.71, but S1 =
  // S2 with rho_C* = 0.7 rho_T* removes the authority the other way).
  expect_error_naming(with(R"("satellites": {"s1_m2": 0.06, "s2_m2": 0.06},
                                "controller": {"rho_chaser_kg_m3": 7e-13, "rho_target_kg_m3": 1e-12})"),
                      "no differential drag authority");
  // The densities come as a pair.
  expect_error_naming(with(R"("controller": {"rho_chaser_kg_m3": 7e-13})"), "'controller.rho_target_kg_m3' is required");
  // A hold too long for the sampled closed loop (fast pole ~23 min at q~ = 5e-17).
  expect_error_naming(with(R"("controller": {"step_s": 86400, "cycle_interval_s": 86400})"), "controller.step_s");
  // Cycles on the hold grid and within one cycle's schedule.
  expect_error_naming(with(R"("controller": {"cycle_interval_s": 900})"), "controller.cycle_interval_s");
  expect_error_naming(with(R"("controller": {"cycle_interval_s": 172800})"), "controller.cycle_interval_s");
  // The controller's faces default to the satellites' and obey the same rule.
  expect_error_naming(with(R"("controller": {"s2_m2": 0.07})"), "controller.s2_m2");
  // Blackouts (issue 24): the codec's keys with their path; a case has no stations; windows name the pair.
  expect_error_naming(with(R"("controller": {"blackout_rules": ["no_high_drag_at_night"]})"), "controller.blackout_rules");
  expect_error_naming(with(R"("controller": {"no_high_drag_near_contact_min": 10})"),
                      "'controller.no_high_drag_near_contact_min' needs ground stations");
  expect_error_naming(with(R"("controller": {"blackout_windows": [{"satellite": "sat-1", "start": "2010-01-12T00:00:00Z",
                                                                    "end": "2010-01-12T01:00:00Z"}]})"),
                      "'controller.blackout_windows[0].satellite' = 'sat-1' is not one of the pair");
}

}  // namespace
}  // namespace dragfleet::sim
