// Costs of the planner's building blocks on one core: the Traub plant and its AD derivatives per collocation
// node, the NLP evaluations of a 16-orbit transcription, and the short (2-orbit) maneuver end to end.
#include <benchmark/benchmark.h>

#include <cmath>

#include "planner3d/lgr_transcription.hpp"
#include "planner3d/maneuver_planner.hpp"
#include "planner3d/maneuver_request.hpp"
#include "planner3d/traub_maneuver_problem.hpp"
#include "tests/planner3d/traub_test_support.hpp"

namespace dragfleet::planner3d {
namespace {

TraubModel bench_model() {
  TraubModel m = test::simple_model();
  m.chief_aero.inverse_beta_cos.resize(17, 1e-4);  // the 16-harmonic fits of the pre-processing
  m.chief_aero.inverse_beta_lift_sin.resize(16, 1e-5);
  m.deputy_aero = m.chief_aero;
  return m;
}

void BM_TraubRates(benchmark::State& state) {
  const TraubModel m = bench_model();
  Eigen::Matrix<double, 16, 1> x = test::sample_state();
  for (auto _ : state) {
    x(1) += 1e-12;
    benchmark::DoNotOptimize(traub_rates(m, x, Eigen::Vector2d::Zero()));
  }
}
BENCHMARK(BM_TraubRates);

void BM_TraubJacobian(benchmark::State& state) {
  const TraubModel m = bench_model();
  Eigen::Matrix<double, 16, 1> x = test::sample_state(), f;
  Eigen::Matrix<double, 16, 18> jac;
  for (auto _ : state) {
    x(1) += 1e-12;
    traub_rates_jacobian(m, x, Eigen::Vector2d::Zero(), f, jac);
    benchmark::DoNotOptimize(jac.data());
  }
}
BENCHMARK(BM_TraubJacobian);

void BM_TraubHessian(benchmark::State& state) {
  const TraubModel m = bench_model();
  Eigen::Matrix<double, 16, 1> x = test::sample_state();
  const Eigen::Matrix<double, 16, 1> w = Eigen::Matrix<double, 16, 1>::Ones();
  Eigen::Matrix<double, 18, 18> h;
  for (auto _ : state) {
    x(1) += 1e-12;
    traub_rates_hessian(m, x, Eigen::Vector2d::Zero(), w, h);
    benchmark::DoNotOptimize(h.data());
  }
}
BENCHMARK(BM_TraubHessian);

TraubManeuverSpec case_spec() {
  TraubManeuverSpec s;
  s.model = bench_model();
  s.chief_initial = test::traub_chief();
  s.initial_formation.d_m = 30000.0;
  const double period = 2.0 * M_PI * std::sqrt(std::pow(s.chief_initial(0), 3) / astro::constants::kMuEarth);
  s.tf_min_s = 15.5 * period;
  s.tf_guess_s = 16.0 * period;
  s.tf_max_s = 16.5 * period;
  return s;
}

/// NLP evaluations on a 16-orbit Traub mesh of 64 intervals x 6 points (384 collocation points; the cases now start
/// on 8 intervals per orbit x 4 points, 512 points, see planner3d/maneuver_request.hpp).
void BM_TranscriptionEvaluation(benchmark::State& state) {
  const TraubManeuverProblem p(case_spec());
  LgrTranscription nlp(p, Mesh::uniform(64, 6));
  Eigen::VectorXd z = nlp.initial_point();
  Eigen::VectorXd g(nlp.num_constraints()), jv(nlp.jacobian_structure().size()), hv(nlp.hessian_structure().size());
  Eigen::VectorXd lambda = Eigen::VectorXd::Constant(nlp.num_constraints(), 1e-3);
  const int what = static_cast<int>(state.range(0));
  for (auto _ : state) {
    z(0) += 1e-12;  // a new point each time (defeats the cache)
    if (what == 0) nlp.constraints(z.data(), g.data());
    if (what == 1) nlp.jacobian_values(z.data(), jv.data());
    if (what == 2) nlp.hessian_values(z.data(), 1.0, lambda.data(), hv.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(what == 0 ? "constraints" : what == 1 ? "jacobian" : "hessian");
}
BENCHMARK(BM_TranscriptionEvaluation)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_ShortManeuverPlan(benchmark::State& state) {
  ManeuverRequest r = parse_maneuver_request(builtin_case_json("traub-1"));
  r.initial_formation = {};
  r.initial_formation.d_m = 300.0;
  r.initial_formation.rho_z_m = 10.0;
  r.initial_formation.beta0_rad = 0.5 * M_PI;
  r.final_formation = {};
  const double period = 2.0 * M_PI * std::sqrt(std::pow(r.a_m, 3) / astro::constants::kMuEarth);
  r.tf_min_s = 1.5 * period;
  r.tf_guess_s = 2.0 * period;
  r.tf_max_s = 2.5 * period;
  r.solver.verify_truth_model = false;
  for (auto _ : state) {
    const ManeuverResult res = plan_maneuver(r);
    state.counters["ipopt_iterations"] = res.ipopt_iterations;
    benchmark::DoNotOptimize(res.delta_a_chief_m);
  }
}
BENCHMARK(BM_ShortManeuverPlan)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace dragfleet::planner3d
