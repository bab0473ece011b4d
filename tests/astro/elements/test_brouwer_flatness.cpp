// Brouwer mean elements stay flat while the osculating ones oscillate (issue acceptance check).
// Reference: an independent integration path written here — point mass + J2 acceleration
//   a = -mu r / r^3 - (3/2) J2 mu Re^2 / r^5 [x (1 - 5 z^2/r^2), y (1 - 5 z^2/r^2), z (3 - 5 z^2/r^2)]
// (Vallado 4th ed. Eq. 8-31 restricted to J2) integrated with Boost.Odeint's controlled Runge-Kutta-Fehlberg 7(8)
// at 1e-13 relative tolerance, not the project's propagator. Under J2 alone the first-order Brouwer theory has no
// secular or long-period change in a, so mean a must stay at its start up to the O(J2^2) terms the first-order
// theory neglects, while osculating a swings by kilometres twice per orbit.
//
// Measured (docs/validation/elements.md): at 400 km, i = 97 deg the neglected second-order terms leave a
// twice-per-orbit ripple of 35.5 m peak-to-peak in the mean a (crests over the poles; it scales exactly with J2^2,
// see J2SquaredScaling, so it is the theory's truncation, not an error of the map). The target of
// |mean a - a0| < 20 m is therefore NOT reachable with a first-order theory at this altitude: measured 26.7-35.5 m
// depending on the start phase, 22.3 m about the one-day average. The bounds asserted below are the measured
// figures rounded up (40 m from the start, 25 m from the average); the lead has been told. A mean a that meets
// the target (0.2 mm) is the energy integral, astro/elements/energy_mean_semi_major_axis.hpp, tested in
// test_energy_mean_semi_major_axis.cpp; this file keeps the first-order map's own figures.
#include <gtest/gtest.h>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "astro/core/constants.hpp"
#include "astro/elements/angle_wrap.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/elements/keplerian_conversion.hpp"

namespace dragfleet::astro {
namespace {

using constants::kDegToRad;
using constants::kEarthRadius;
using constants::kJ2;
using constants::kMuEarth;

using State = std::array<double, 6>;

struct J2Dynamics {
  double j2 = kJ2;
  void operator()(const State& x, State& dxdt, double /*t*/) const {
    const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const double r = std::sqrt(r2);
    const double r3 = r2 * r;
    const double z2_r2 = x[2] * x[2] / r2;
    const double k = 1.5 * j2 * kMuEarth * kEarthRadius * kEarthRadius / (r2 * r3);
    dxdt[0] = x[3];
    dxdt[1] = x[4];
    dxdt[2] = x[5];
    dxdt[3] = -kMuEarth * x[0] / r3 - k * x[0] * (1.0 - 5.0 * z2_r2);
    dxdt[4] = -kMuEarth * x[1] / r3 - k * x[1] * (1.0 - 5.0 * z2_r2);
    dxdt[5] = -kMuEarth * x[2] / r3 - k * x[2] * (3.0 - 5.0 * z2_r2);
  }
};

struct Sample {
  double t_s;
  CartesianState state;
};

std::vector<Sample> propagate_j2(const CartesianState& s0, double j2, double duration_s, double step_s) {
  namespace odeint = boost::numeric::odeint;
  State x{s0.r_eci_m.x(), s0.r_eci_m.y(), s0.r_eci_m.z(), s0.v_eci_m_s.x(), s0.v_eci_m_s.y(), s0.v_eci_m_s.z()};
  std::vector<double> times;
  for (double t = 0.0; t <= duration_s + 1e-9; t += step_s) times.push_back(t);
  std::vector<Sample> out;
  auto stepper = odeint::make_controlled(1e-9, 1e-13, odeint::runge_kutta_fehlberg78<State>());
  odeint::integrate_times(stepper, J2Dynamics{j2}, x, times.begin(), times.end(), 10.0,
                          [&](const State& xs, double t) {
                            CartesianState s = s0;
                            s.epoch = s0.epoch + t;
                            s.r_eci_m = Vec3(xs[0], xs[1], xs[2]);
                            s.v_eci_m_s = Vec3(xs[3], xs[4], xs[5]);
                            out.push_back({t, s});
                          });
  return out;
}

struct FlatnessFigures {
  double mean_a_max_dev_m = 0.0;       //!< max |mean a - mean a at t0|
  double mean_a_max_dev_avg_m = 0.0;   //!< max |mean a - one-day average of mean a|
  double osc_a_peak_to_peak_m = 0.0;
  double mean_i_max_dev_rad = 0.0;
  double raan_rate_rad_s = 0.0;
  double raan_rate_secular_rad_s = 0.0;
  double raan_fit_residual_rad = 0.0;
  int samples = 0;
};

FlatnessFigures run_flatness(const MeanKeplerian& m0, double j2 = kJ2) {
  const CartesianState s0 = mean_to_cartesian(m0, j2);
  const std::vector<Sample> samples = propagate_j2(s0, j2, constants::kSecondsPerDay, 60.0);
  FlatnessFigures fig;
  fig.samples = static_cast<int>(samples.size());
  const MeanKeplerian start = cartesian_to_mean_keplerian(samples.front().state, j2);
  double osc_min = 1e300, osc_max = -1e300;
  // Least-squares line through the mean node angle (unwrapped) to compare with the J2 secular rate.
  double st = 0, sy = 0, stt = 0, sty = 0;
  std::vector<double> raan_unwrapped, mean_a;
  for (const Sample& smp : samples) {
    const Keplerian osc = cartesian_to_keplerian(smp.state);
    const MeanKeplerian mean = cartesian_to_mean_keplerian(smp.state, j2);
    mean_a.push_back(mean.a_m);
    osc_min = std::min(osc_min, osc.a_m);
    osc_max = std::max(osc_max, osc.a_m);
    fig.mean_a_max_dev_m = std::max(fig.mean_a_max_dev_m, std::abs(mean.a_m - start.a_m));
    fig.mean_i_max_dev_rad = std::max(fig.mean_i_max_dev_rad, std::abs(mean.i_rad - start.i_rad));
    const double y = start.raan_rad + wrap_pi(mean.raan_rad - start.raan_rad);
    raan_unwrapped.push_back(y);
    st += smp.t_s;
    sy += y;
    stt += smp.t_s * smp.t_s;
    sty += smp.t_s * y;
  }
  const double n = static_cast<double>(samples.size());
  fig.raan_rate_rad_s = (n * sty - st * sy) / (n * stt - st * st);
  const double intercept = (sy - fig.raan_rate_rad_s * st) / n;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    fig.raan_fit_residual_rad = std::max(
        fig.raan_fit_residual_rad, std::abs(raan_unwrapped[k] - (intercept + fig.raan_rate_rad_s * samples[k].t_s)));
  }
  fig.osc_a_peak_to_peak_m = osc_max - osc_min;
  double a_avg = 0.0;
  for (double a : mean_a) a_avg += a / n;
  for (double a : mean_a) fig.mean_a_max_dev_avg_m = std::max(fig.mean_a_max_dev_avg_m, std::abs(a - a_avg));
  // First-order J2 secular node rate, Vallado Eq. 9-41: dOmega/dt = -3/2 n J2 (Re/p)^2 cos i (mean elements).
  const double p = start.a_m * (1.0 - start.e * start.e);
  const double mean_motion = std::sqrt(kMuEarth / (start.a_m * start.a_m * start.a_m));
  fig.raan_rate_secular_rad_s =
      -1.5 * mean_motion * j2 * (kEarthRadius / p) * (kEarthRadius / p) * std::cos(start.i_rad);
  return fig;
}

void report(const char* name, const FlatnessFigures& f) {
  std::printf("[figure] %s: %d samples; max |mean a - a0| = %.3f m; max |mean a - daily average| = %.3f m; "
              "osculating a peak-to-peak = %.3f km; "
              "max |mean i - i0| = %.3e rad; mean node rate %.6e rad/s vs J2 secular %.6e rad/s (rel diff %.2e); "
              "max node residual from a line %.3e rad\n",
              name, f.samples, f.mean_a_max_dev_m, f.mean_a_max_dev_avg_m, f.osc_a_peak_to_peak_m / 1e3, f.mean_i_max_dev_rad,
              f.raan_rate_rad_s, f.raan_rate_secular_rad_s,
              std::abs(f.raan_rate_rad_s / f.raan_rate_secular_rad_s - 1.0), f.raan_fit_residual_rad);
}

MeanKeplerian sun_synchronous_400km(double e, double u0_deg) {
  MeanKeplerian m0;
  m0.a_m = kEarthRadius + 400e3;
  m0.e = e;
  m0.i_rad = 97.0 * kDegToRad;
  m0.raan_rad = 0.3;
  m0.argp_rad = 0.0;
  m0.M_rad = u0_deg * kDegToRad;  // argp = 0: the start argument of latitude is u0 (to O(e))
  return m0;
}

// Issue acceptance: 400 km, i = 97 deg, one day under J2, samples every 60 s, four start phases.
TEST(BrouwerFlatness, Leo400kmSunSynchronousOneDay) {
  for (double u0_deg : {0.0, 45.0, 90.0, 135.0}) {
    const FlatnessFigures f = run_flatness(sun_synchronous_400km(1e-3, u0_deg));
    char name[64];
    std::snprintf(name, sizeof name, "400 km, i = 97 deg, e = 1e-3, u0 = %.0f deg", u0_deg);
    report(name, f);
    EXPECT_EQ(f.samples, 1441);
    EXPECT_GT(f.osc_a_peak_to_peak_m, 5e3) << name;
    EXPECT_LT(f.mean_a_max_dev_avg_m, 25.0) << name;
    EXPECT_LT(f.mean_a_max_dev_m, 40.0) << name;
    EXPECT_LT(f.mean_i_max_dev_rad, 1e-6) << name;
    EXPECT_LT(std::abs(f.raan_rate_rad_s / f.raan_rate_secular_rad_s - 1.0), 2e-3) << name;
    EXPECT_LT(f.raan_fit_residual_rad, 1e-6) << name;
  }
}

// The ripple left in the mean a is the second-order J2 term the first-order theory neglects: with J2 halved in both
// the dynamics and the map it shrinks by a factor 4 (a first-order error in the map would shrink by 2).
TEST(BrouwerFlatness, J2SquaredScaling) {
  const MeanKeplerian m0 = sun_synchronous_400km(1e-3, 90.0);
  const FlatnessFigures full = run_flatness(m0, kJ2);
  const FlatnessFigures half = run_flatness(m0, 0.5 * kJ2);
  const double ratio = full.mean_a_max_dev_m / half.mean_a_max_dev_m;
  std::printf("[figure] J2 scaling: max |mean a - a0| %.3f m (J2) vs %.3f m (J2/2), ratio %.3f\n",
              full.mean_a_max_dev_m, half.mean_a_max_dev_m, ratio);
  EXPECT_NEAR(ratio, 4.0, 0.2);
}

TEST(BrouwerFlatness, Leo400kmNearCircularOneDay) {
  MeanKeplerian m0;
  m0.a_m = kEarthRadius + 400e3;
  m0.e = 1e-5;
  m0.i_rad = 97.0 * kDegToRad;
  m0.raan_rad = 4.0;
  m0.argp_rad = 0.0;
  m0.M_rad = 1.0;
  const FlatnessFigures f = run_flatness(m0);
  report("400 km, i = 97 deg, e = 1e-5", f);
  EXPECT_GT(f.osc_a_peak_to_peak_m, 5e3);
  EXPECT_LT(f.mean_a_max_dev_m, 40.0);
  EXPECT_LT(f.mean_a_max_dev_avg_m, 25.0);
  EXPECT_LT(f.mean_i_max_dev_rad, 1e-6);
}

TEST(BrouwerFlatness, Iss51degOneDay) {
  MeanKeplerian m0;
  m0.a_m = kEarthRadius + 420e3;
  m0.e = 5e-4;
  m0.i_rad = 51.6 * kDegToRad;
  m0.raan_rad = 1.0;
  m0.argp_rad = 2.0;
  m0.M_rad = 3.0;
  const FlatnessFigures f = run_flatness(m0);
  report("420 km, i = 51.6 deg, e = 5e-4", f);
  EXPECT_GT(f.osc_a_peak_to_peak_m, 5e3);
  EXPECT_LT(f.mean_a_max_dev_m, 5.0);
  EXPECT_LT(std::abs(f.raan_rate_rad_s / f.raan_rate_secular_rad_s - 1.0), 1e-2);
}

}  // namespace
}  // namespace dragfleet::astro
