// The fleet propagator settings (sim/numerical_trajectory_source.hpp: RKF7(8), rel 1e-10, abs 1e-4 m, steps of at
// most 300 s), used by the truth model and by the controller's fits, against an independent reference: the
// Dormand-Prince 5(4) integrator (another Odeint stepper, dense output) at rel 1e-13 over one day at 510 km with
// EGM96 10x10 and NRLMSISE-00 drag in low drag. Requirement (the controller fits mean theta over a one-day span and
// the truth decides the phasing): along-track error well below the OD noise of 10 m.
#include <gtest/gtest.h>

#include <memory>

#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/forces/ballistic_drag_force.hpp"
#include "astro/propagation/propagator.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "sim/numerical_trajectory_source.hpp"
#include "sim/setup/model_setup.hpp"

namespace dragfleet::sim {
namespace {

TEST(FleetPropagatorOptions, OneDayWithDragAgreesWithATightDormandPrinceRun) {
  astro::ForceModel force(make_gravity("egm96:10x10"));
  auto atm = std::make_shared<astro::Nrlmsise00Atmosphere>(std::make_shared<astro::ConstantSpaceWeather>());
  force.add(std::make_shared<astro::BallisticDragForce>(atm, astro::ModeBallisticCoefficients{60.0, 20.0, 30.0}));
  astro::MeanKeplerian m;
  m.epoch = astro::Epoch::from_utc(2016, 6, 22);
  m.a_m = astro::constants::kEarthRadius + 510e3;
  m.e = 0.001;
  m.i_rad = 97.4 * astro::constants::kDegToRad;
  const astro::CartesianState x0 = astro::mean_to_cartesian(m);
  const astro::Epoch t1 = m.epoch + 86400.0;
  const astro::PropagationResult fleet = astro::Propagator(fleet_propagator_options()).propagate(force, x0, t1);
  astro::PropagatorOptions tight;
  tight.method = astro::IntegrationMethod::kDormandPrince54;
  tight.rel_tolerance = 1e-13;
  tight.abs_tolerance = 1e-7;
  tight.max_step_s = 60.0;
  const astro::PropagationResult ref = astro::Propagator(tight).propagate(force, x0, t1);
  ASSERT_TRUE(fleet.ok()) << fleet.message;
  ASSERT_TRUE(ref.ok()) << ref.message;
  const double dr = (fleet.final_state.r_eci_m - ref.final_state.r_eci_m).norm();
  const double dv = (fleet.final_state.v_eci_m_s - ref.final_state.v_eci_m_s).norm();
  RecordProperty("position_difference_m", std::to_string(dr));
  EXPECT_LT(dr, 1.0);
  EXPECT_LT(dv, 1e-3);
  EXPECT_LT(fleet.rhs_evaluations, ref.rhs_evaluations);  // the point of the choice
}

}  // namespace
}  // namespace dragfleet::sim
