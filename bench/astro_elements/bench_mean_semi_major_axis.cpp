// Cost of one osculating state -> mean semi-major axis conversion, as the relative-state estimator does it for
// every sample of its fit span (1441 per satellite per cycle). Figures: docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include "astro/core/constants.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/elements/energy_mean_semi_major_axis.hpp"
#include "astro/elements/keplerian_conversion.hpp"

using namespace dragfleet::astro;

namespace {

// 400 km, i = 97 deg, e = 1e-3: the acceptance orbit of the mean-a flatness test.
CartesianState leo_state() {
  MeanKeplerian m;
  m.a_m = constants::kEarthRadius + 400e3;
  m.e = 1e-3;
  m.i_rad = 97.0 * constants::kDegToRad;
  m.raan_rad = 0.3;
  m.argp_rad = 0.0;
  m.M_rad = 1.0;
  return mean_to_cartesian(m);
}

// The previous estimator path: the first-order fixed point (S&J App. F iterated to 1e-10).
void BM_FirstOrderFixedPointMeanA(benchmark::State& state) {
  CartesianState s = leo_state();
  for (auto _ : state) {
    benchmark::DoNotOptimize(cartesian_to_mean_keplerian(s).a_m);
    s.r_eci_m.x() += 1e-3;
  }
}
BENCHMARK(BM_FirstOrderFixedPointMeanA);

// Energy integral under J2 + one pass of the first-order map for e'', i''.
void BM_EnergyMeanA(benchmark::State& state) {
  CartesianState s = leo_state();
  for (auto _ : state) {
    benchmark::DoNotOptimize(energy_mean_semi_major_axis(s));
    s.r_eci_m.x() += 1e-3;
  }
}
BENCHMARK(BM_EnergyMeanA);

// The same with EGM96's zonal field J2..J8 (the estimator's choice).
void BM_EnergyMeanAZonalJ2ToJ8(benchmark::State& state) {
  CartesianState s = leo_state();
  for (auto _ : state) {
    benchmark::DoNotOptimize(energy_mean_semi_major_axis(s, kEgm96ZonalJ2ToJ8, constants::kEarthRadiusEgm96));
    s.r_eci_m.x() += 1e-3;
  }
}
BENCHMARK(BM_EnergyMeanAZonalJ2ToJ8);

}  // namespace
