// Benchmarks of the coupled phasing command generator (Foster et al., Planet, "Command Generator"):
// 88 satellites over a 200-day horizon at 1-day steps (goal: under 10 s), with the default pipeline (coupled
// bound + coupled windows + annealing polish + station keeping) and with Planet's published pipeline
// (superposed flip-flops + Algorithm 3 annealing, same N* search). Fleet: tests/allocator/planet_like_fleet.hpp,
// 88 satellites, 0.5 m/s spread, line-scanner slots 1 deg behind the reference, authority x 1.5.
#include <benchmark/benchmark.h>

#include <random>

#include "allocator/allocate.hpp"
#include "allocator/slot_vector.hpp"
#include "command_gen/phasing_command_generator.hpp"
#include "tests/allocator/planet_like_fleet.hpp"

namespace {

using namespace dragfleet;

command_gen::PhasingProblem problem88() {
  const auto fleet = testing::deployed_fleet(88, 0.5, 5.0, 1, 0.0, 1.5);
  allocator::AllocationProblem ap;
  ap.reference = {"ref", fleet.reference_authority_rad_s2, {}};
  for (const auto& s : fleet.satellites) {
    ap.satellites.push_back({s.id, s.theta_rad, s.theta_dot_rad_s, s.authority_rad_s2, {}});
  }
  ap.slots_rad = allocator::fixed_spacing_slots(88, -1.0 * testing::kDeg);
  std::mt19937_64 rng(1);
  const auto ar = allocator::allocate(ap, allocator::AllocationOptions{}, rng);
  command_gen::PhasingProblem pp;
  pp.reference = {"ref", {fleet.reference_authority_rad_s2}, {}};
  for (std::size_t i = 0; i < fleet.satellites.size(); ++i) {
    const auto& s = fleet.satellites[i];
    pp.satellites.push_back({s.id, s.theta_rad, s.theta_dot_rad_s, ar.assignments[i].target_theta_rad,
                             {s.authority_rad_s2}, {}, {}});
  }
  return pp;
}

void run(benchmark::State& state, command_gen::InitialSchedule initial, bool feedback = false) {
  const auto pp = problem88();
  command_gen::CommandGenOptions o;
  o.horizon_steps = 200;
  o.initial = initial;
  o.switching_feedback = feedback;
  std::mt19937_64 rng(1);
  command_gen::PhasingPlan plan;
  for (auto _ : state) {
    plan = command_gen::generate_phasing_plan(pp, o, rng);
    benchmark::DoNotOptimize(plan);
  }
  state.counters["converged"] = plan.status == command_gen::PlanStatus::kConverged ? 1 : 0;
  state.counters["phasing_days"] = plan.fleet_phasing_time_s / 86400.0;
  state.counters["flip_flop_bound_days"] = plan.lower_bound_s / 86400.0;
  state.counters["coupled_bound_days"] = plan.coupled_lower_bound_s / 86400.0;
  state.counters["sa_iterations"] = static_cast<double>(plan.iterations);
  state.counters["attempts"] = static_cast<double>(plan.attempts);
}

void BM_CommandGeneration88Sat200Days(benchmark::State& state) {
  run(state, command_gen::InitialSchedule::kCoupledWindows);
}
BENCHMARK(BM_CommandGeneration88Sat200Days)->Unit(benchmark::kMillisecond);

void BM_CommandGeneration88Sat200DaysPublishedPipeline(benchmark::State& state) {
  run(state, command_gen::InitialSchedule::kFlipFlop);
}
BENCHMARK(BM_CommandGeneration88Sat200DaysPublishedPipeline)->Unit(benchmark::kMillisecond)->Iterations(1);

// The decoupled switching-curve feedback (command_gen/switching_feedback.hpp) on the same fleet: the law run over
// the horizon for every pair plus the flip-flop bound; same-run baseline: the coupled pipeline above.
void BM_SwitchingFeedback88Sat200Days(benchmark::State& state) {
  run(state, command_gen::InitialSchedule::kCoupledWindows, true);
}
BENCHMARK(BM_SwitchingFeedback88Sat200Days)->Unit(benchmark::kMillisecond);

}  // namespace
