// One satellite-day of the fleet simulator's propagations (issue 5: the 88-satellite run under 15 minutes), each
// setting against the settings before session 9 in the same run: a Dove at 505 km with EGM96 10x10 and NRLMSISE-00
// flying four high-drag pulses per orbit and a 10 % duty cycle (the truth), or in low drag (the controller's fit).
//   BM_TruthDay/0  before: RKF7(8) rel 1e-10, 300 s samples, stepping across the mode changes
//   BM_TruthDay/1  now:    rel 1e-9, 900 s samples + every mode change (sim::truth_propagator_options)
//   BM_FitDay/0    before: rel 1e-10, 300 s samples
//   BM_FitDay/1    now:    rel 1e-8 (controller::fit_propagator_options)
// Counters: force-model evaluations per satellite-day.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/forces/ballistic_drag_force.hpp"
#include "astro/propagation/propagator.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "controller/high_drag_schedule.hpp"
#include "controller/numerical_trajectory_source.hpp"
#include "sim/truth_propagation.hpp"
#include "controller/model_factory.hpp"

namespace {

using namespace dragfleet;

const astro::Epoch kT0 = astro::Epoch::from_utc(2017, 2, 15);
constexpr double kPeriod = 5677.0;

astro::CartesianState dove() {
  astro::MeanKeplerian m;
  m.epoch = kT0;
  m.a_m = astro::constants::kEarthRadius + 505e3;
  m.e = 0.001;
  m.i_rad = 97.4 * astro::constants::kDegToRad;
  return astro::mean_to_cartesian(m);
}

std::shared_ptr<controller::ScheduleAttitudeLaw> pulsed_law() {
  std::vector<controller::DragWindow> windows;
  for (double t = 0.0; t < 86400.0; t += kPeriod / 4.0) windows.push_back({kT0 + t, kT0 + (t + 0.3 * kPeriod / 4.0), 1.0});
  controller::DutyCycle busy;
  busy.period_s = kPeriod;
  busy.fraction = 0.1;
  busy.phase_s = 1000.0;
  return std::make_shared<controller::ScheduleAttitudeLaw>(std::make_shared<controller::HighDragSchedule>(windows, kPeriod), busy,
                                                    kT0);
}

std::shared_ptr<astro::ForceModel> force(const std::shared_ptr<controller::ScheduleAttitudeLaw>& law) {
  static const auto atmosphere =
      std::make_shared<astro::Nrlmsise00Atmosphere>(std::make_shared<astro::ConstantSpaceWeather>());
  auto f = std::make_shared<astro::ForceModel>(controller::make_gravity("egm96:10x10"));
  f->add(std::make_shared<astro::BallisticDragForce>(atmosphere, astro::ModeBallisticCoefficients{60.0, 20.0, 30.0}));
  if (law) f->set_attitude_law(law);
  return f;
}

std::vector<astro::Epoch> grid(double step_s) {
  std::vector<astro::Epoch> out;
  for (double t = step_s; t <= 86400.0 + 1e-6; t += step_s) out.push_back(kT0 + t);
  return out;
}

astro::PropagatorOptions before() {
  astro::PropagatorOptions o = sim::truth_propagator_options();
  o.rel_tolerance = 1e-10;
  o.abs_tolerance = 1e-4;
  return o;
}

// One satellite-day per iteration: `propagate` takes the initial state and returns the trajectory.
template <class Propagate>
void day(benchmark::State& state, Propagate propagate) {
  const astro::CartesianState x0 = dove();
  std::int64_t rhs = 0;
  for (auto _ : state) {
    const astro::TrajectoryResult r = propagate(x0);
    rhs = r.summary.rhs_evaluations;
    benchmark::DoNotOptimize(r.states.back());
  }
  state.counters["rhs_evals"] = static_cast<double>(rhs);
}

void BM_TruthDay(benchmark::State& state) {
  const auto law = pulsed_law();
  const auto f = force(law);
  if (state.range(0) == 0) {
    const auto samples = grid(300.0);
    day(state, [&](const astro::CartesianState& x0) { return astro::Propagator(before()).propagate_to(*f, x0, samples); });
    return;
  }
  const auto samples = grid(900.0);
  day(state, [&](const astro::CartesianState& x0) {
    return sim::propagate_truth(sim::truth_propagator_options(), *f, *law, x0, samples);
  });
}
BENCHMARK(BM_TruthDay)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_FitDay(benchmark::State& state) {
  const auto f = force(nullptr);
  const astro::PropagatorOptions o = state.range(0) == 0 ? before() : controller::fit_propagator_options();
  const auto samples = grid(300.0);
  day(state, [&](const astro::CartesianState& x0) { return astro::Propagator(o).propagate_to(*f, x0, samples); });
}
BENCHMARK(BM_FitDay)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
