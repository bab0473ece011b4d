// NRLMSISE-00 cost per call. Reference point: the widely used C implementation of the model takes about 3 us per
// gtd7d call on the project's machine (docs/performance/atmosphere.md).
#include <benchmark/benchmark.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "astro/atmosphere/nrlmsise00.hpp"
#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/frames/frames.hpp"
#include "astro/spaceweather/cssi_space_weather.hpp"

using namespace dragfleet::astro;

namespace {

Nrlmsise00Input reference_case_zero(double altitude_km) {
  Nrlmsise00Input in;
  in.day_of_year = 172;
  in.ut_seconds = 29000.0;
  in.altitude_km = altitude_km;
  in.latitude_deg = 60.0;
  in.longitude_deg = -70.0;
  in.local_solar_time_h = 16.0;
  in.f107a = 150.0;
  in.f107 = 150.0;
  in.ap = 4.0;
  return in;
}

// One gtd7d call at the altitude given by the argument [km] (reference case 0 otherwise), daily Ap.
void BM_Gtd7d(benchmark::State& state) {
  Nrlmsise00Input in = reference_case_zero(static_cast<double>(state.range(0)));
  const Nrlmsise00Flags flags;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    benchmark::DoNotOptimize(nrlmsise00_gtd7d(in, flags));
  }
}
BENCHMARK(BM_Gtd7d)->Arg(400)->Arg(100)->Arg(50)->Arg(10);

// One gtd7d call with switch 9 = -1 (ap history), 400 km.
void BM_Gtd7dApHistory(benchmark::State& state) {
  Nrlmsise00Input in = reference_case_zero(400.0);
  in.ap_history = std::array<double, 7>{100, 100, 100, 100, 100, 100, 100};
  const Nrlmsise00Flags flags = Nrlmsise00Flags::with_ap_history();
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    benchmark::DoNotOptimize(nrlmsise00_gtd7d(in, flags));
  }
}
BENCHMARK(BM_Gtd7dApHistory);

class FixedSpaceWeather : public SpaceWeather {
 public:
  SpaceWeatherIndices at(const Epoch&) const override { return SpaceWeatherIndices{}; }
};

// The Atmosphere adapter: ECI -> ECEF -> geodetic, space weather, gtd7d, SI sample; 400 km.
void BM_AdapterSample(benchmark::State& state) {
  const Nrlmsise00Atmosphere atmosphere(std::make_shared<FixedSpaceWeather>());
  const Epoch epoch = Epoch::from_utc(2020, 6, 21, 8, 3, 20.0);
  Geodetic g;
  g.latitude_rad = 0.6;
  g.longitude_rad = -1.2;
  g.altitude_m = 400e3;
  Vec3 r = ecef_to_eci_position(geodetic_to_ecef(g), epoch, atmosphere.earth_orientation());
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(atmosphere.sample(epoch, r));
  }
}
BENCHMARK(BM_AdapterSample);

// The CSSI lookup as a propagator uses it: epochs 30 s apart (the per-thread 3-hour interval cache answers), and
// as a baseline in the same run epochs one interval + 1 s apart (every call a miss: the calendar conversion and
// the record walk, i.e. the lookup without the cache).
const CssiSpaceWeather& shipped_cssi() {
  static const CssiSpaceWeather sw = [] {
    std::ifstream in(std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt", std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return CssiSpaceWeather(parse_cssi_space_weather(ss.str(), "cssi"));
  }();
  return sw;
}

void cssi_lookups(benchmark::State& state, double step_s) {
  const CssiSpaceWeather& sw = shipped_cssi();
  const Epoch start = Epoch::from_utc(2017, 2, 15);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sw.at(start + t));
    t += step_s;
    if (t > 86400.0 * 700) t = 0.0;
  }
}
void BM_CssiAtEvery30s(benchmark::State& state) { cssi_lookups(state, 30.0); }
void BM_CssiAtEveryInterval(benchmark::State& state) { cssi_lookups(state, 10801.0); }
BENCHMARK(BM_CssiAtEvery30s);
BENCHMARK(BM_CssiAtEveryInterval);

}  // namespace
