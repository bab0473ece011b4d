// The propagator settings of the controller's fits (controller/numerical_trajectory_source.hpp) against a tight run
// of the same problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/forces/ballistic_drag_force.hpp"
#include "astro/propagation/propagator.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "estimator/relative_state_estimator.hpp"
#include "controller/high_drag_schedule.hpp"
#include "controller/numerical_trajectory_source.hpp"
#include "controller/model_factory.hpp"

namespace dragfleet::controller {
namespace {
// The controller's fit settings (fit_propagator_options: rel 1e-8, one RKF7(8) step per 300 s sample) against the
// same estimator on a tight RKF7(8) reference (rel 1e-12, steps <= 60 s): eight Doves at 505-516 km, spread over
// 160 deg, with EGM96 10x10 and NRLMSISE-00 drag. Requirement: the fitted relative theta, theta_dot and mean a move
// far less than what the 10 m / 1 cm/s OD noise moves them (1 cm/s along-track -> 18 m in a -> 3.7e-4 rad/day in
// theta_dot, 1 sigma) and than the fit's own slope sigma from the short-period residual (~4e-4 rad/day), so the
// looser tolerance changes nothing the controller can see. Measured (session 9): 4.1e-8 rad, 2.7e-7 rad/day,
// 3.8 mm; rel 1e-10 (the truth settings) takes 2x the force evaluations for 4e-11 rad.
TEST(FitPropagatorOptions, RelativeStateMatchesATightReferenceFarBelowTheOdNoise) {
  auto atm = std::make_shared<astro::Nrlmsise00Atmosphere>(std::make_shared<astro::ConstantSpaceWeather>());
  auto gravity = make_gravity("egm96:10x10");
  const astro::Epoch t0 = astro::Epoch::from_utc(2017, 2, 15);
  std::vector<estimator::SatelliteOd> od;
  for (int k = 0; k < 8; ++k) {
    astro::MeanKeplerian m;
    m.epoch = t0;
    m.a_m = astro::constants::kEarthRadius + 505e3 + 1500.0 * k;
    m.e = 0.001 + 0.0002 * k;
    m.i_rad = 97.4 * astro::constants::kDegToRad;
    m.M_rad = 0.4 * k;
    m.argp_rad = 0.3 * k;
    od.push_back({"s" + std::to_string(k), astro::mean_to_cartesian(m)});
  }
  auto estimate = [&](const astro::PropagatorOptions& o, std::int64_t* rhs) {
    NumericalTrajectorySource source(o);
    for (const auto& s : od) {
      auto f = std::make_shared<astro::ForceModel>(gravity);
      f->add(std::make_shared<astro::BallisticDragForce>(atm, astro::ModeBallisticCoefficients{60.0, 20.0, 30.0}));
      source.set_force_model(s.id, f);
    }
    if (rhs) {
      std::vector<astro::Epoch> epochs;
      for (double t = 300.0; t <= 86400.0 + 1e-6; t += 300.0) epochs.push_back(t0 + t);
      *rhs = astro::Propagator(o).propagate_to(source.force_model("s0"), od[0].state, epochs).summary.rhs_evaluations;
    }
    estimator::RelativeStateOptions ro;
    ro.sample_step_s = 300.0;
    ro.reference_id = "s0";
    return estimator::estimate_relative_state(od, t0, source, ro);
  };
  astro::PropagatorOptions tight = fit_propagator_options();
  tight.rel_tolerance = 1e-12;
  tight.abs_tolerance = 1e-6;
  tight.max_step_s = 60.0;
  std::int64_t rhs_fit = 0, rhs_fleet = 0;
  const auto ref = estimate(tight, nullptr);
  const auto fit = estimate(fit_propagator_options(), &rhs_fit);
  ASSERT_FALSE(fit.satellites.empty());
  astro::PropagatorOptions before = fit_propagator_options();  // the fits' settings before session 9
  before.rel_tolerance = 1e-10;
  before.abs_tolerance = 1e-4;
  estimate(before, &rhs_fleet);
  ASSERT_EQ(ref.satellites.size(), fit.satellites.size());
  double worst_sigma = 0.0;
  for (std::size_t i = 0; i < ref.satellites.size(); ++i) {
    const auto& a = fit.satellites[i];
    const auto& b = ref.satellites[i];
    ASSERT_EQ(a.id, b.id);
    EXPECT_LT(std::abs(a.theta_rad - b.theta_rad), 1e-7) << a.id;
    EXPECT_LT(std::abs(a.theta_dot_rad_s - b.theta_dot_rad_s) * 86400.0, 1e-6) << a.id;
    EXPECT_LT(std::abs(a.mean_a_m - b.mean_a_m), 0.01) << a.id;
    worst_sigma = std::max(worst_sigma, b.theta_dot_sigma_rad_s * 86400.0);
  }
  EXPECT_GT(worst_sigma, 1e-4);  // the fit's own slope sigma: the scale the bounds are compared with
  EXPECT_LT(static_cast<double>(rhs_fit), 0.55 * static_cast<double>(rhs_fleet));  // one step per sample, not two
}

}  // namespace
}  // namespace dragfleet::controller
