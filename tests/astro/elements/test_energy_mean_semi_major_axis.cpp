// Mean semi-major axis from the energy integral (astro/elements/energy_mean_semi_major_axis.hpp) against the
// first-order Brouwer fixed point (astro/elements/brouwer_lyddane.hpp), on one day of J2-only propagation with the
// project's propagator (astro/propagation, RKF7(8) at 1e-13) and J2 field (astro/gravity/j2_gravity).
//
// Reference: the closed-form expectation of Brouwer's theory (Brouwer 1959) that under J2 alone the mean
// semi-major axis has no secular, long-period or short-period term, i.e. is constant; the spread (peak to peak of
// the 1441 samples, one per minute) measures how far each method is from that. Issue acceptance: <= 5 m at
// 400 km, i = 97 deg; the first-order map is measured as well (issue: 35.5 m) and must still show its J2^2
// ripple, so that the test stays a comparison of the two methods on a setup that exercises the J2^2 terms.
// Independent checks of the energy form: J2 = 0 gives the vis-viva a exactly; its difference from the
// first-order map is O(J2^2) (shrinks by 4 when J2 is halved in the dynamics and in both maps).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/elements/energy_mean_semi_major_axis.hpp"
#include "astro/elements/keplerian_conversion.hpp"
#include "astro/gravity/j2_gravity.hpp"
#include "astro/gravity/zonal_gravity.hpp"
#include "astro/propagation/propagator.hpp"

namespace dragfleet::astro {
namespace {

using constants::kDegToRad;
using constants::kEarthRadius;
using constants::kJ2;
using constants::kMuEarth;

std::vector<CartesianState> one_day(const MeanKeplerian& m0, double j2, std::shared_ptr<const GravityModel> field) {
  const CartesianState s0 = mean_to_cartesian(m0, j2);
  const ForceModel force(std::move(field));
  PropagatorOptions o;
  o.method = IntegrationMethod::kRungeKuttaFehlberg78;
  o.rel_tolerance = 1e-13;
  o.abs_tolerance = 1e-9;
  o.max_step_s = 60.0;
  const TrajectoryResult traj = sample(force, s0, s0.epoch + constants::kSecondsPerDay, 60.0, o);
  EXPECT_TRUE(traj.summary.ok()) << traj.summary.message;
  return traj.states;
}

std::vector<CartesianState> one_day_j2(const MeanKeplerian& m0, double j2) {
  // Same mu, Re and J2 as the maps, so that the only model difference is the theory's truncation.
  return one_day(m0, j2, std::make_shared<J2Gravity>(kMuEarth, kEarthRadius, j2));
}

struct Spread {
  double peak_to_peak_m = 0.0;
  double max_from_start_m = 0.0;
  double average_m = 0.0;
};

Spread spread_of(const std::vector<double>& a) {
  Spread s;
  const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
  s.peak_to_peak_m = *hi - *lo;
  for (double x : a) {
    s.max_from_start_m = std::max(s.max_from_start_m, std::abs(x - a.front()));
    s.average_m += x / static_cast<double>(a.size());
  }
  return s;
}

struct Figures {
  Spread first_order;  //!< a of the first-order fixed point, osculating_to_mean
  Spread energy;       //!< energy_mean_semi_major_axis
  double max_difference_m = 0.0;  //!< max |energy - first order| over the samples
  int samples = 0;
};

Figures measure_states(const std::vector<CartesianState>& states, double j2) {
  std::vector<double> a_first, a_energy;
  Figures f;
  for (const CartesianState& s : states) {
    a_first.push_back(cartesian_to_mean_keplerian(s, j2).a_m);
    a_energy.push_back(energy_mean_semi_major_axis(s, j2));
    f.max_difference_m = std::max(f.max_difference_m, std::abs(a_energy.back() - a_first.back()));
  }
  f.first_order = spread_of(a_first);
  f.energy = spread_of(a_energy);
  f.samples = static_cast<int>(states.size());
  return f;
}

Figures measure(const MeanKeplerian& m0, double j2 = kJ2) { return measure_states(one_day_j2(m0, j2), j2); }

void report(const char* name, const Figures& f) {
  std::printf("[figure] %s: %d samples; first-order Brouwer mean a: peak-to-peak %.3f m, max from start %.3f m; "
              "energy mean a: peak-to-peak %.4f m, max from start %.4f m; daily averages differ by %.3f m\n",
              name, f.samples, f.first_order.peak_to_peak_m, f.first_order.max_from_start_m,
              f.energy.peak_to_peak_m, f.energy.max_from_start_m, f.energy.average_m - f.first_order.average_m);
}

MeanKeplerian leo(double alt_m, double i_deg, double e, double argp_rad, double M_rad) {
  MeanKeplerian m;
  m.a_m = kEarthRadius + alt_m;
  m.e = e;
  m.i_rad = i_deg * kDegToRad;
  m.raan_rad = 0.3;
  m.argp_rad = argp_rad;
  m.M_rad = M_rad;
  return m;
}

// Issue acceptance: 400 km, i = 97 deg, one day of J2, four start phases.
TEST(EnergyMeanSemiMajorAxis, FlatOverOneDayOfJ2At400kmSunSynchronous) {
  for (double u0_deg : {0.0, 45.0, 90.0, 135.0}) {
    const Figures f = measure(leo(400e3, 97.0, 1e-3, 0.0, u0_deg * kDegToRad));
    char name[80];
    std::snprintf(name, sizeof name, "400 km, i = 97 deg, e = 1e-3, u0 = %.0f deg", u0_deg);
    report(name, f);
    EXPECT_EQ(f.samples, 1441);
    EXPECT_GT(f.first_order.peak_to_peak_m, 20.0) << name;  // the J2^2 ripple the issue measured (35.5 m)
    EXPECT_LE(f.energy.peak_to_peak_m, 5.0) << name;        // acceptance
    EXPECT_LE(f.energy.peak_to_peak_m, 0.05) << name;       // what the theory promises (O(J2^2 e^2), integrator)
  }
}

TEST(EnergyMeanSemiMajorAxis, FlatForNearCircularAndIssOrbits) {
  const Figures circular = measure(leo(400e3, 97.0, 1e-5, 0.0, 1.0));
  report("400 km, i = 97 deg, e = 1e-5", circular);
  EXPECT_LE(circular.energy.peak_to_peak_m, 0.05);
  const Figures iss = measure(leo(420e3, 51.6, 5e-4, 2.0, 3.0));
  report("420 km, i = 51.6 deg, e = 5e-4", iss);
  EXPECT_LE(iss.energy.peak_to_peak_m, 0.05);
  const Figures eccentric = measure(leo(700e3, 30.0, 0.02, 1.0, 0.5));
  report("700 km, i = 30 deg, e = 0.02", eccentric);
  EXPECT_LE(eccentric.energy.peak_to_peak_m, 0.05);
}

// The two maps agree to first order in J2: their difference is the J2^2 part, and shrinks by 4 with J2 / 2
// (a first-order slip in either would shrink by 2).
TEST(EnergyMeanSemiMajorAxis, DiffersFromTheFirstOrderMapByJ2SquaredOnly) {
  const MeanKeplerian m0 = leo(400e3, 97.0, 1e-3, 0.0, 90.0 * kDegToRad);
  const Figures full = measure(m0, kJ2);
  const Figures half = measure(m0, 0.5 * kJ2);
  const double ratio = full.max_difference_m / half.max_difference_m;
  std::printf("[figure] max |energy a - first-order a|: %.3f m (J2), %.3f m (J2/2), ratio %.3f\n",
              full.max_difference_m, half.max_difference_m, ratio);
  EXPECT_LT(full.max_difference_m, 40.0);
  EXPECT_NEAR(ratio, 4.0, 0.2);
}

// Under the zonal field J2..J8 (EGM96) the J2-only forms keep J3..J8's own short-period terms in a; the zonal
// form removes them too (header comment: averaged P_n through the addition theorem), up to long-period terms of
// order e J_n (Re/a)^n a. Reference as above: mean a constant under an axisymmetric field.
TEST(EnergyMeanSemiMajorAxis, ZonalFormIsFlatUnderJ2ToJ8) {
  for (double u0_deg : {0.0, 90.0}) {
    const MeanKeplerian m0 = leo(400e3, 97.0, 1e-3, 0.0, u0_deg * kDegToRad);
    const std::vector<CartesianState> states = one_day(m0, kJ2, std::make_shared<ZonalGravity>(8));
    const Figures j2_only = measure_states(states, kJ2);
    std::vector<double> a_zonal;
    for (const CartesianState& s : states) {
      a_zonal.push_back(energy_mean_semi_major_axis(s, kEgm96ZonalJ2ToJ8, constants::kEarthRadiusEgm96));
    }
    const Spread zonal = spread_of(a_zonal);
    std::printf("[figure] 400 km, i = 97 deg, e = 1e-3, u0 = %.0f deg, zonal J2..J8 field: mean a peak-to-peak "
                "%.3f m (first-order map), %.3f m (energy, J2 only), %.4f m (energy, J2..J8)\n",
                u0_deg, j2_only.first_order.peak_to_peak_m, j2_only.energy.peak_to_peak_m, zonal.peak_to_peak_m);
    EXPECT_GT(j2_only.energy.peak_to_peak_m, 20.0);  // J3's once-per-orbit term is there to be removed
    EXPECT_LE(zonal.peak_to_peak_m, 0.1);
  }
}

// The zonal form with J2 alone is the J2 form (same equations, one coefficient).
TEST(EnergyMeanSemiMajorAxis, ZonalFormWithJ2AloneIsTheJ2Form) {
  for (const CartesianState& s : one_day_j2(leo(400e3, 97.0, 1e-3, 0.0, 0.0), kJ2)) {
    const double j2[] = {kJ2};
    EXPECT_NEAR(energy_mean_semi_major_axis(s, j2, kEarthRadius), energy_mean_semi_major_axis(s), 1e-8);
  }
}

// J2 = 0: the energy is Keplerian and a'' is the vis-viva a = -mu / (2E), i.e. the osculating a (Vallado Alg. 9).
TEST(EnergyMeanSemiMajorAxis, WithoutJ2IsTheOsculatingSemiMajorAxis) {
  const CartesianState s = keplerian_to_cartesian([] {
    Keplerian k;
    k.a_m = 7.0e6;
    k.e = 0.01;
    k.i_rad = 1.0;
    k.raan_rad = 0.2;
    k.argp_rad = 0.3;
    k.M_rad = 2.0;
    return k;
  }());
  EXPECT_NEAR(energy_mean_semi_major_axis(s, 0.0), cartesian_to_keplerian(s).a_m, 1e-6);
}

TEST(EnergyMeanSemiMajorAxis, RefusesUnboundAndNonFiniteStates) {
  CartesianState s;
  s.r_eci_m = Vec3(7.0e6, 0.0, 0.0);
  s.v_eci_m_s = Vec3(0.0, 12e3, 0.0);  // above escape speed (10.7 km/s at 7000 km)
  EXPECT_THROW(energy_mean_semi_major_axis(s), InvalidArgument);
  s.v_eci_m_s = Vec3(0.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_THROW(energy_mean_semi_major_axis(s), InvalidArgument);
  s.v_eci_m_s = Vec3(0.0, 7.5e3, 0.0);
  s.r_eci_m = Vec3::Zero();
  EXPECT_THROW(energy_mean_semi_major_axis(s), InvalidArgument);
}

}  // namespace
}  // namespace dragfleet::astro
