// dragfleet simulate: closed-loop runs of the truth-model simulator (sim/), writing summary.json, daily.csv,
// cycles.csv, commands.csv and report.html (their charts, self-contained) into --out (all or nothing); the LQR
// cases (sim/lqr/) write summary.json, steps.csv and report.html. Progress on stderr. With --against URL the cycles
// are dragfleetd's for both kinds (phasing: DaemonPhasingController, lqr: DaemonLqrController); a scenario the
// daemon cannot run is refused (exit 2) before anything is created there, never run in process instead.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "astro/core/parallel_for.hpp"
#include "astro/spaceweather/cssi_space_weather.hpp"
#include "controller/formation_maneuver_state.hpp"
#include "planner3d/maneuver_request.hpp"
#include "services/cli/cli_common.hpp"
#include "services/cli/cmd_daemon_common.hpp"
#include "services/cli/daemon_formation_controller.hpp"
#include "services/cli/daemon_lqr_controller.hpp"
#include "services/cli/daemon_phasing_controller.hpp"
#include "services/cli/output_directory.hpp"
#include "services/report/report_page.hpp"
#include "sim/fleet_simulator.hpp"
#include "sim/formation/formation_scenario.hpp"
#include "sim/formation/formation_simulation_output.hpp"
#include "sim/formation/formation_simulator.hpp"
#include "sim/lqr/lqr_scenario.hpp"
#include "sim/lqr/lqr_simulation_output.hpp"
#include "sim/lqr/lqr_simulator.hpp"
#include "sim/simulation_output.hpp"

namespace dragfleet::cli {

namespace {

struct SimulateArgs {
  std::string scenario, out, days, seed;
  std::string against, fleet;  //!< --against URL: the cycles are dragfleetd's, over its API
  DaemonOptions daemon;
  std::string space_weather = std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt";
  unsigned threads = 2;  //!< astro::set_max_threads: the same results with 1 or 2
};

std::string scenario_path(const std::string& name_or_file) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(name_or_file)) return name_or_file;
  const fs::path bundled = fs::path(DRAGFLEET_SCENARIO_DIR) / (name_or_file + ".json");
  if (fs::exists(bundled)) return bundled.string();
  std::string known;
  for (const auto& e : fs::directory_iterator(DRAGFLEET_SCENARIO_DIR)) {
    if (e.path().extension() == ".json") known += (known.empty() ? "" : ", ") + e.path().stem().string();
  }
  throw UsageError("option --scenario: no file or bundled scenario '" + name_or_file + "' (bundled: " + known + ")");
}

/// The CSSI history, refusing a scenario whose span the file does not cover (no silent extrapolation).
std::shared_ptr<const astro::SpaceWeather> load_space_weather(const std::string& file, const std::string& scenario_name,
                                                              const astro::Epoch& epoch, double span_days) {
  const auto table = astro::parse_cssi_space_weather(read_file("--space-weather", file), file);
  auto cssi = std::make_shared<astro::CssiSpaceWeather>(table);
  const auto last = cssi->last_covered_day();
  const astro::Epoch last_day = astro::Epoch::from_utc(last.year, last.month, last.day);
  try {
    (void)cssi->at(epoch);
  } catch (const dragfleet::Error& e) {
    throw UsageError(scenario_name + ": 'epoch' is outside the space-weather file: " + e.what());
  }
  if (epoch + span_days * 86400.0 > last_day + 86400.0) {
    throw UsageError(scenario_name + ": 'days' runs past the last day of the space-weather file (" +
                     last_day.to_iso8601_utc(0) + ")");
  }
  return cssi;
}

/// Progress on stderr: day k of N, elapsed, ETA.
auto progress_printer(const std::string& name) {
  const auto t0 = std::chrono::steady_clock::now();
  return [name, t0](double done, double total) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = done > 0 ? el / done * (total - done) : 0.0;
    std::fprintf(stderr, "\rsimulate %s: day %.0f of %.0f, %.0f s elapsed, ETA %.0f s   ", name.c_str(), done, total,
                 el, eta);
    if (done >= total) std::fprintf(stderr, "\n");
  };
}

/// With --against: the daemon-side controller of type T on the fleet (default sim-NAME), announced on stderr.
template <class T>
std::unique_ptr<T> against_controller(const SimulateArgs& args, const std::string& name, const char* what) {
  if (args.against.empty()) return nullptr;
  DaemonOptions d = args.daemon;
  d.url = args.against;
  auto remote = std::make_unique<T>(connect_daemon(d), args.fleet.empty() ? "sim-" + name : args.fleet);
  std::fprintf(stderr, "simulate %s: %s by %s at %s\n", name.c_str(), what, remote->name().c_str(),
               args.against.c_str());
  return remote;
}

/// The two-satellite LQR cases (Mazal et al.): sim/lqr/, the cycles in process or, with --against, dragfleetd's.
void run_lqr(const SimulateArgs& args, const std::string& path, const std::string& text, int days,
             std::optional<unsigned long long> seed) {
  sim::LqrScenario sc;
  try {
    sc = sim::parse_lqr_scenario(text, std::filesystem::path(path).filename().string());
  } catch (const sim::ScenarioError& e) {
    throw UsageError(e.what());
  }
  if (days > 0) sc.days = days;
  if (seed) sc.seed = *seed;
  if (!args.against.empty()) {
    DaemonLqrController::check_supported(sc.controller.cycle_interval_s);  // before anything is created there
  }
  const std::shared_ptr<const astro::SpaceWeather> sw =
      sc.truth.space_weather == "cssi" ? load_space_weather(args.space_weather, sc.name, sc.epoch, sc.days)
                                       : sim::lqr_constant_space_weather(sc);
  const auto remote = against_controller<DaemonLqrController>(args, sc.name, "cycles");
  const sim::LqrSimulationResult result = sim::run_lqr_simulation(sc, *sw, progress_printer(sc.name), remote.get());
  const std::string summary = sim::lqr_summary_text(result);
  std::map<std::string, std::string> files = {
      {"summary.json", summary}, {"steps.csv", sim::lqr_steps_csv(result)}, {"scenario.json", text}};
  files["report.html"] = report::report_html(report::ReportKind::kLqrSimulation, sc.name, files);  // the charts
  write_output_directory(args.out, files);
  std::cout << summary;
}

/// A closed-loop 3D formation maneuver (issue 26): sim/formation/, the re-planning cycle in process.
void run_formation(const SimulateArgs& args, const std::string& path, const std::string& text,
                   std::optional<unsigned long long> seed) {
  sim::FormationScenario sc;
  try {
    sc = sim::parse_formation_scenario(text, std::filesystem::path(path).filename().string());
  } catch (const sim::ScenarioError& e) {
    throw UsageError(e.what());
  }
  if (seed) sc.seed = *seed;
  std::shared_ptr<const astro::SpaceWeather> sw;
  if (sc.space_weather == "cssi") {
    const planner3d::ManeuverRequest req = planner3d::parse_maneuver_request(sc.request_json);
    sw = load_space_weather(args.space_weather, sc.name, req.epoch, std::ceil(req.tf_max_s / 86400.0) + 1.0);
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto progress = [&](double done, double total) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "simulate %s: %.2f of %.2f h flown, %.0f s elapsed\n", sc.name.c_str(), done / 3600.0,
                 total / 3600.0, el);
  };
  const auto remote = against_controller<DaemonFormationController>(args, sc.name, "maneuver and re-plans");
  const sim::FormationSimulationResult result = sim::run_formation_simulation(sc, sw, progress, remote.get());
  nlohmann::json summary = sim::formation_summary_json(result);
  require_finite(summary);
  std::map<std::string, std::string> files = {
      {"summary.json", summary.dump(2) + "\n"},
      {"replans.csv", sim::formation_replans_csv(result)},
      {"trajectory.csv", sim::formation_trajectory_csv(result)},
      {"scenario.json", text}};
  if (result.final_state) files["final_state.json"] = controller::formation_state_to_json(*result.final_state).dump() + "\n";
  files["report.html"] = report::report_html(report::ReportKind::kFormationSimulation, sc.name, files);
  write_output_directory(args.out, files);
  std::cout << summary.dump(2) << '\n';
}

void run(const SimulateArgs& args) {
  astro::set_max_threads(args.threads);
  const std::string path = scenario_path(args.scenario);
  const std::string text = read_file("--scenario", path);
  int days = 0;
  if (!args.days.empty()) {
    const double d = parse_finite("--days", args.days);
    if (d < 1 || d > 2000 || d != static_cast<int>(d)) throw UsageError("option --days: expected an integer 1..2000");
    days = static_cast<int>(d);
  }
  std::optional<unsigned long long> seed;
  if (!args.seed.empty()) {
    const double s = parse_finite("--seed", args.seed);
    if (s < 0 || s != static_cast<double>(static_cast<long long>(s))) throw UsageError("option --seed: expected an integer >= 0");
    seed = static_cast<unsigned long long>(s);
  }
  if (sim::is_lqr_scenario(text)) {
    run_lqr(args, path, text, days, seed);
    return;
  }
  if (sim::is_formation_scenario(text)) {
    run_formation(args, path, text, seed);
    return;
  }
  sim::Scenario scenario;
  try {
    scenario = sim::parse_scenario(text, std::filesystem::path(path).filename().string());
  } catch (const sim::ScenarioError& e) {
    throw UsageError(e.what());
  }
  std::shared_ptr<const astro::SpaceWeather> sw;
  if (scenario.space_weather == "cssi") {
    sw = load_space_weather(args.space_weather, scenario.name, scenario.epoch, days > 0 ? days : scenario.days);
  }
  const auto print = progress_printer(scenario.name);
  auto progress = [&](int done, int total) { print(done, total); };
  const auto remote = against_controller<DaemonPhasingController>(args, scenario.name, "cycles");
  const sim::SimulationResult result = sim::run_phasing_simulation(scenario, sw, days, seed, progress, remote.get());
  nlohmann::json summary = sim::summary_json(result.summary);
  require_finite(summary);
  std::map<std::string, std::string> files = {{"summary.json", summary.dump(2) + "\n"},
                                               {"daily.csv", sim::daily_csv(result)},
                                               {"cycles.csv", sim::cycles_csv(result)},
                                               {"commands.csv", sim::commands_csv(result)},
                                               {"scenario.json", text}};
  files["report.html"] = report::report_html(report::ReportKind::kPhasingSimulation, scenario.name, files);  // the charts
  write_output_directory(args.out, files);
  std::cout << summary.dump(2) << '\n';
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand("simulate", "Closed-loop simulation of a scenario (sim/scenarios/)");
  sub->add_option("--scenario", args->scenario, "Bundled scenario name (smoke, flock2p, ...) or a JSON file")->required();
  sub->add_option("--out", args->out, "Output directory (replaced as a whole)")->required();
  sub->add_option("--days", args->days, "Simulated days (default: the scenario's)");
  sub->add_option("--seed", args->seed, "Random seed (default: the scenario's)");
  sub->add_option("--space-weather", args->space_weather, "CSSI space-weather file");
  sub->add_option("--threads", args->threads,
                  "Threads of the propagations and fits, 1 or 2 (default 2; the results do not depend on it)")
      ->check(CLI::Range(1, 2));
  sub->add_option("--against", args->against,
                  "Close the loop through a running dragfleetd (http://HOST:PORT): post OD, run its cycles, fly the "
                  "commands downloaded from it");
  sub->add_option("--fleet", args->fleet, "With --against: the fleet to create there (default sim-SCENARIO)");
  sub->add_option("--token", args->daemon.token, "With --against: operator token (default $DRAGFLEET_TOKEN)");
  sub->add_option("--token-file", args->daemon.token_file, "With --against: file holding the token");
  sub->callback([args] { run(*args); });
}

}  // namespace dragfleet::cli
