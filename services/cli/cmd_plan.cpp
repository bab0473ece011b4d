// dragfleet plan: the coupled high-drag schedule of a fleet (command_gen/phasing_command_generator.hpp) from its
// mean relative state: the exact slot allocation first, then Algorithm 3 with station keeping. Prints the plan
// as JSON; with --out DIR also writes plan.json, windows.csv and trajectories.csv (all or nothing).
// Input: the allocate document (services/cli/allocation_input.hpp) plus optional "horizon_days" (default 300),
// "step_days" (1), "annealing_iterations" (3e6), "seed" (1).
#include <chrono>
#include <cstdio>
#include <sstream>

#include "allocator/allocate.hpp"
#include "command_gen/phasing_command_generator.hpp"
#include "services/cli/allocation_input.hpp"
#include "services/cli/cli_common.hpp"
#include "services/cli/output_directory.hpp"

namespace dragfleet::cli {

namespace {

using nlohmann::json;

struct PlanArgs {
  std::string input, out;
};

const char* status_name(command_gen::PlanStatus s) {
  switch (s) {
    case command_gen::PlanStatus::kConverged: return "converged";
    case command_gen::PlanStatus::kNotConverged: return "not_converged";
    case command_gen::PlanStatus::kHorizonTooShort: return "horizon_too_short";
    case command_gen::PlanStatus::kUnreachable: return "unreachable";
  }
  return "unknown";
}

void run(const PlanArgs& args) {
  json doc;
  try {
    doc = json::parse(read_file("--input", args.input));
  } catch (const json::parse_error& e) {
    throw UsageError("option --input: not valid JSON: " + std::string(e.what()));
  }
  const allocator::AllocationProblem problem = parse_allocation_problem(doc);
  const double horizon_days = doc.contains("horizon_days") ? number_field(doc, "", "horizon_days") : 300.0;
  const double step_days = doc.contains("step_days") ? number_field(doc, "", "step_days") : 1.0;
  if (!(step_days > 0.0) || !(horizon_days >= 2.0 * step_days) || horizon_days / step_days > 20000) {
    throw UsageError("input: 'horizon_days' must hold at least two and at most 20000 steps of 'step_days' > 0");
  }
  const auto seed = static_cast<std::uint64_t>(doc.contains("seed") ? number_field(doc, "", "seed") : 1.0);
  std::mt19937_64 rng(seed);
  const auto t0 = std::chrono::steady_clock::now();
  allocator::AllocationResult alloc;
  try {
    alloc = allocator::allocate(problem, allocator::AllocationOptions{}, rng);
  } catch (const dragfleet::InvalidArgument& e) {
    throw UsageError(std::string("input: ") + e.what());
  }
  if (alloc.status == allocator::AllocationStatus::kInfeasible) {
    throw UsageError("input: no complete slot assignment (some satellite can reach no free slot)");
  }
  command_gen::PhasingProblem pp;
  pp.reference = {problem.reference.id, {problem.reference.theta_ddot_rad_s2}, {}};
  for (std::size_t i = 0; i < problem.satellites.size(); ++i) {
    const auto& s = problem.satellites[i];
    pp.satellites.push_back({s.id, s.theta_rad, s.theta_dot_rad_s, alloc.assignments[i].target_theta_rad,
                             {s.theta_ddot_rad_s2}, {}, {}});
  }
  command_gen::CommandGenOptions opt;
  opt.step_s = step_days * kDay;
  opt.horizon_steps = static_cast<std::size_t>(horizon_days / step_days);
  if (doc.contains("annealing_iterations")) {
    opt.annealing.k_max = static_cast<std::uint64_t>(number_field(doc, "", "annealing_iterations"));
  }
  command_gen::PhasingPlan plan;
  try {
    plan = command_gen::generate_phasing_plan(pp, opt, rng);
  } catch (const dragfleet::InvalidArgument& e) {
    throw UsageError(std::string("input: ") + e.what());
  }
  const double runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  json out;
  out["status"] = status_name(plan.status);
  out["runtime_s"] = runtime;
  out["seed"] = plan.seed;
  out["step_days"] = step_days;
  out["fleet_phasing_time_days"] = std::isfinite(plan.fleet_phasing_time_s) ? json(plan.fleet_phasing_time_s / kDay) : json(nullptr);
  out["lower_bound_days"] = plan.lower_bound_s / kDay;
  out["satellites"] = json::array();
  std::ostringstream windows, traj;
  windows << "satellite,start_day,end_day,duty\n";
  traj << "satellite,day,theta_deg,theta_dot_deg_per_day\n";
  auto add = [&](const command_gen::SatellitePlan& sp, bool is_ref) {
    json s;
    s["id"] = sp.id;
    s["reference"] = is_ref;
    if (!is_ref) {
      s["target_deg"] = sp.target_theta_rad / kDeg;
      s["phasing_time_days"] = std::isfinite(sp.phasing_time_s) ? json(sp.phasing_time_s / kDay) : json(nullptr);
      s["flip_flop_time_days"] = sp.flip_flop_time_s / kDay;
    }
    s["high_drag_days"] = sp.decay.high_drag_time_s / kDay;
    s["windows"] = json::array();
    for (const auto& w : sp.windows) {
      s["windows"].push_back({{"start_day", w.start_s / kDay}, {"end_day", w.end_s / kDay}, {"duty", w.duty}});
      windows << sp.id << ',' << w.start_s / kDay << ',' << w.end_s / kDay << ',' << w.duty << '\n';
    }
    for (std::size_t k = 0; k < sp.theta_rad.size(); ++k) {
      traj << sp.id << ',' << k * step_days << ',' << sp.theta_rad[k] / kDeg << ','
           << (k < sp.theta_dot_rad_s.size() ? sp.theta_dot_rad_s[k] / kDeg * kDay : 0.0) << '\n';
    }
    out["satellites"].push_back(s);
  };
  add(plan.reference, true);
  for (const auto& sp : plan.satellites) add(sp, false);
  require_finite(out);
  if (!args.out.empty()) {
    write_output_directory(args.out, {{"plan.json", out.dump(2) + "\n"},
                                      {"windows.csv", windows.str()},
                                      {"trajectories.csv", traj.str()}});
  }
  print_json(out);
}

}  // namespace

void register_plan(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = app.add_subcommand("plan", "Coupled high-drag schedule of a fleet (allocation + Algorithm 3)");
  sub->add_option("--input", args->input, "JSON fleet state (see examples/allocate_flock2p.json)")->required();
  sub->add_option("--out", args->out, "Also write plan.json, windows.csv, trajectories.csv here");
  sub->callback([args] { run(*args); });
}

}  // namespace dragfleet::cli
