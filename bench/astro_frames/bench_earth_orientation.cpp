// The Earth orientation on the hot path: the ITRF <- GCRF rotation every gravity and atmosphere call makes, with
// and without the EOP table, against the direct IAU 2006/2000A series it interpolates (the cost per cache node) and
// the R3(GMST) rotation of earlier versions (the baseline, measured in the same run).
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "astro/frames/cip_series.hpp"
#include "astro/frames/earth_orientation.hpp"
#include "astro/frames/elementary_rotations.hpp"
#include "astro/time/earth_rotation.hpp"

using namespace dragfleet::astro;

namespace {

std::shared_ptr<const EarthOrientation> with_eop() {
  static const auto model = [] {
    std::ifstream in(std::string(DRAGFLEET_DATA_DIR) + "/iers/finals.all.iau2000.txt");
    std::stringstream ss;
    ss << in.rdbuf();
    return std::make_shared<const EarthOrientation>(
        std::make_shared<const EopTable>(EopTable::parse_iers_finals(ss.str(), "finals.all.iau2000.txt")));
  }();
  return model;
}

// Epochs 30 s apart (an integrator's steps over a day), cycled.
template <class F>
void over_a_day(benchmark::State& state, F&& f) {
  const Epoch t0 = Epoch::from_utc(2016, 6, 22);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(t0 + 30.0 * (k++ % 2880)));
  }
}

void BM_DcmItrfGcrfWithEop(benchmark::State& state) {
  const auto earth = with_eop();
  over_a_day(state, [&](const Epoch& t) { return earth->dcm_itrf_gcrf(t); });
}
BENCHMARK(BM_DcmItrfGcrfWithEop);

void BM_DcmItrfGcrfWithoutEop(benchmark::State& state) {
  const auto earth = EarthOrientation::without_eop();
  over_a_day(state, [&](const Epoch& t) { return earth->dcm_itrf_gcrf(t); });
}
BENCHMARK(BM_DcmItrfGcrfWithoutEop);

// The precession-nutation part alone (Q of IERS 2010 Eq. 5.10 with the EOP's dX, dY; the EOP lookup included):
// what interpolating the celestial-intermediate matrix over nodes could save of BM_DcmItrfGcrfWithEop.
void BM_DcmCirsGcrfWithEop(benchmark::State& state) {
  const auto earth = with_eop();
  over_a_day(state, [&](const Epoch& t) { return earth->dcm_cirs_gcrf(t); });
}
BENCHMARK(BM_DcmCirsGcrfWithEop);

void BM_GmstRotationBaseline(benchmark::State& state) {
  over_a_day(state, [](const Epoch& t) { return Mat3(rot3(gmst_iau82(t))); });
}
BENCHMARK(BM_GmstRotationBaseline);

void BM_CipSeriesDirect(benchmark::State& state) {
  over_a_day(state, [](const Epoch& t) { return cip_coordinates_series(t.julian_centuries_tt()).x_rad; });
}
BENCHMARK(BM_CipSeriesDirect);

void BM_EopTableLookup(benchmark::State& state) {
  const auto earth = with_eop();
  over_a_day(state, [&](const Epoch& t) { return earth->values_at(t).x_pole_rad; });
}
BENCHMARK(BM_EopTableLookup);

}  // namespace
