// dragfleet montecarlo (the real CLI binary as a child process) on the smoke scenario, 3 simulated days per run:
// a campaign in parallel, per-seed reproducibility of one run alone, the merge of split outputs, a failing run that
// loses none of the others, and a bad --vary key. Label "integration".
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Dir {
  fs::path path;
  Dir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("dragfleet-mc-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~Dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

/// Runs the CLI (stdout and stderr discarded); returns the exit code.
int cli(const std::string& args) {
  const std::string command = std::string(DRAGFLEET_CLI_PATH) + " " + args + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split(const std::string& line) {  // the rows compared here hold no quoted commas
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& n) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == n) return static_cast<int>(i);
    }
    return -1;
  }
  /// The rows without the wall_s column.
  std::vector<std::vector<std::string>> without_wall() const {
    auto r = rows;
    const int w = col("wall_s");
    for (auto& row : r) row.erase(row.begin() + w);
    return r;
  }
};

Csv read_csv(const std::string& path) {
  std::istringstream in(slurp(path));
  Csv c;
  std::string line;
  std::getline(in, line);
  c.header = split(line);
  while (std::getline(in, line)) {
    if (!line.empty()) c.rows.push_back(split(line));
  }
  return c;
}

const std::string kSmoke = "--scenario smoke --days 3";
constexpr unsigned long long kSmokeSeed = 7;  // sim/scenarios/smoke.json

TEST(MonteCarlo, CampaignReproducibleRunAndMerge) {
  Dir dir;
  // (1) 3 runs, 2 in parallel.
  ASSERT_EQ(cli("montecarlo " + kSmoke + " --runs 3 --jobs 2 --out " + (dir / "all")), 0);
  const Csv all = read_csv(dir / "all/runs.csv");
  ASSERT_EQ(all.rows.size(), 3u);
  ASSERT_GE(all.col("wall_s"), 0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(all.rows[k][all.col("run")], std::to_string(k));
    EXPECT_EQ(all.rows[k][all.col("seed")], std::to_string(kSmokeSeed + k));
    EXPECT_EQ(all.rows[k][all.col("status")], "ok");
    EXPECT_FALSE(all.rows[k][all.col("lower_bound_days")].empty());
  }
  const auto summary = nlohmann::json::parse(slurp(dir / "all/summary.json"));
  EXPECT_EQ(summary["runs"], 3);
  EXPECT_EQ(summary["ok"], 3);
  EXPECT_EQ(summary["failed"], 0);
  EXPECT_TRUE(fs::exists(dir / "all/report.html"));

  // (2) Run 1 alone: the same row (but its wall time) and the same daily truth, byte for byte.
  ASSERT_EQ(cli("montecarlo " + kSmoke + " --first-run 1 --runs 1 --out " + (dir / "one")), 0);
  const Csv one = read_csv(dir / "one/runs.csv");
  ASSERT_EQ(one.rows.size(), 1u);
  EXPECT_EQ(one.without_wall()[0], all.without_wall()[1]);
  const std::string daily = slurp(dir / "all/runs/1/daily.csv");
  EXPECT_FALSE(daily.empty());
  EXPECT_EQ(slurp(dir / "one/runs/1/daily.csv"), daily);

  // (3) Split outputs (runs 0-1, run 2) merged: the single campaign's rows.
  ASSERT_EQ(cli("montecarlo " + kSmoke + " --runs 2 --out " + (dir / "a")), 0);
  ASSERT_EQ(cli("montecarlo " + kSmoke + " --first-run 2 --runs 1 --out " + (dir / "b")), 0);
  ASSERT_EQ(cli("montecarlo --merge " + (dir / "b") + " " + (dir / "a") + " --out " + (dir / "merged")), 0);
  const Csv merged = read_csv(dir / "merged/runs.csv");
  EXPECT_EQ(merged.header, all.header);
  EXPECT_EQ(merged.without_wall(), all.without_wall());
  const auto merged_summary = nlohmann::json::parse(slurp(dir / "merged/summary.json"));
  EXPECT_EQ(merged_summary, summary);
  EXPECT_TRUE(fs::exists(dir / "merged/report.html"));
  // A run in two of the merged directories is refused.
  EXPECT_EQ(cli("montecarlo --merge " + (dir / "a") + " " + (dir / "a") + " --out " + (dir / "dup")), 2);
}

TEST(MonteCarlo, FailingRunIsARowAndLosesNoOther) {
  // --vary satellites=1:2 draws per run from mt19937_64(seed) with uniform_int_distribution<long long>(1, 2) (the
  // tool's documented draw); a fleet of 1 is refused by the scenario parser. Pick the first seed base whose 3 runs
  // hold exactly one such run.
  auto draw = [](unsigned long long seed) {
    std::mt19937_64 rng(seed);
    return std::uniform_int_distribution<long long>(1, 2)(rng);
  };
  unsigned long long base = 100;
  while ((draw(base) == 1) + (draw(base + 1) == 1) + (draw(base + 2) == 1) != 1) ++base;
  Dir dir;
  ASSERT_EQ(cli("montecarlo " + kSmoke + " --runs 3 --jobs 2 --seed-base " + std::to_string(base) +
                " --vary satellites=1:2 --out " + (dir / "mc")),
            0);
  const Csv c = read_csv(dir / "mc/runs.csv");
  ASSERT_EQ(c.rows.size(), 3u);
  ASSERT_GE(c.col("satellites"), 0);
  int failed = 0;
  for (int k = 0; k < 3; ++k) {
    const auto& r = c.rows[k];
    EXPECT_EQ(r[c.col("seed")], std::to_string(base + k));
    EXPECT_EQ(r[c.col("satellites")], std::to_string(draw(base + k)));
    if (draw(base + k) == 1) {
      ++failed;
      EXPECT_EQ(r[c.col("status")], "failed");
      EXPECT_NE(r[c.col("message")].find("satellites"), std::string::npos) << r[c.col("message")];
    } else {
      EXPECT_EQ(r[c.col("status")], "ok");
      EXPECT_FALSE(r[c.col("final_max_slot_error_deg")].empty());
      const auto scenario = nlohmann::json::parse(slurp(dir / ("mc/runs/" + std::to_string(k) + "/scenario.json")));
      EXPECT_EQ(scenario["fleet"]["satellites"], 2);
    }
  }
  EXPECT_EQ(failed, 1);
  const auto summary = nlohmann::json::parse(slurp(dir / "mc/summary.json"));
  EXPECT_EQ(summary["runs"], 3);
  EXPECT_EQ(summary["failed"], 1);
  EXPECT_EQ(summary["ok"], 2);
}

// --span-over-oracle F: each run lasts max(the scenario's days, F x its oracle bound), written into its scenario.json
// (smoke: 40 days, an oracle bound of about 23 days, so F = 2.5 gives about 58).
TEST(MonteCarlo, SpanOverTheOracleBoundSetsEachRunsDays) {
  Dir dir;
  ASSERT_EQ(cli("montecarlo --scenario smoke --runs 1 --span-over-oracle 2.5 --out " + (dir / "mc")), 0);
  const Csv c = read_csv(dir / "mc/runs.csv");
  ASSERT_EQ(c.rows.size(), 1u);
  ASSERT_GE(c.col("days"), 0);
  const double oracle = std::stod(c.rows[0][c.col("oracle_lower_bound_days")]);
  EXPECT_GT(oracle, 16.0);
  EXPECT_EQ(std::stod(c.rows[0][c.col("days")]), std::max(40.0, std::ceil(2.5 * oracle)));
  const auto scenario = nlohmann::json::parse(slurp(dir / "mc/runs/0/scenario.json"));
  EXPECT_EQ(scenario["span_over_oracle_bound"], 2.5);
  EXPECT_EQ(cli("montecarlo --scenario smoke --runs 1 --span-over-oracle 0 --out " + (dir / "bad")), 2);
}

TEST(MonteCarlo, OdNoiseIsOneLogUniformDrawSettingBothSigmas) {
  // --vary od_noise=LO:HI (services/cli/cmd_montecarlo.cpp): run k's position sigma is exp(U[ln LO, ln HI]) drawn
  // from std::mt19937_64(B + k) - recomputed here from that definition - and its velocity sigma 1e-3 /s of it.
  Dir dir;
  ASSERT_EQ(cli("montecarlo --scenario smoke --days 1 --runs 3 --jobs 2 --vary od_noise=10:1000 --out " + (dir / "mc")), 0);
  const Csv c = read_csv(dir / "mc/runs.csv");
  ASSERT_EQ(c.rows.size(), 3u);
  ASSERT_GE(c.col("od_noise"), 0);
  for (int k = 0; k < 3; ++k) {
    std::mt19937_64 rng(kSmokeSeed + static_cast<unsigned long long>(k));
    const double expected = std::exp(std::uniform_real_distribution<double>(std::log(10.0), std::log(1000.0))(rng));
    const auto scenario = nlohmann::json::parse(slurp(dir / ("mc/runs/" + std::to_string(k) + "/scenario.json")));
    const double position = scenario["od"]["position_sigma_m"].get<double>();
    EXPECT_DOUBLE_EQ(position, expected) << "run " << k;
    EXPECT_DOUBLE_EQ(scenario["od"]["velocity_sigma_m_s"].get<double>(), 1e-3 * position) << "run " << k;
    EXPECT_DOUBLE_EQ(std::stod(c.rows[k][c.col("od_noise")]), position) << "run " << k;
  }
  EXPECT_EQ(cli("montecarlo --scenario smoke --days 1 --runs 1 --vary od_noise=0:1000 --out " + (dir / "bad")), 2);
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

TEST(MonteCarlo, BadVaryExitsTwo) {
  Dir dir;
  EXPECT_EQ(cli("montecarlo " + kSmoke + " --runs 1 --vary no_such_key=1:2 --out " + (dir / "x")), 2);
  EXPECT_EQ(cli("montecarlo " + kSmoke + " --runs 1 --vary altitude_km=400 --out " + (dir / "x")), 2);
  EXPECT_EQ(cli("montecarlo " + kSmoke + " --runs 1 --vary altitude_km=400:abc --out " + (dir / "x")), 2);
  EXPECT_FALSE(fs::exists(dir / "x"));
}

TEST(MonteCarlo, MergeRecomputesTheQuantilesOverThePhasedRuns) {
  Dir dir;
  const std::string header =
      "run,seed,status,phased,phasing_time_days,lower_bound_days,oracle_lower_bound_days,"
      "phasing_time_over_oracle_bound,final_max_slot_error_deg,max_overshoot_deg,altitude_loss_km_max,"
      "prediction_day0_p10_days,prediction_day0_p50_days,prediction_day0_p90_days,prediction_day30_p50_days,wall_s,"
      "message\n";
  fs::create_directories(dir / "p");
  fs::create_directories(dir / "q");
  std::ofstream(dir / "p/runs.csv") << header << "0,7,ok,1,20,10,10,2,0.1,0.2,3,15,19,25,21,1,\n"
                                    << "2,9,ok,1,10,10,10,1,0.1,0.2,1,11,12,14,12,1,\n";
  std::ofstream(dir / "q/runs.csv") << header << "1,8,ok,0,,10,10,,5,0.2,9,,,,,1,\n"
                                    << "3,10,failed,,,,,,,,,,,,,0.1,\"dragfleet: x, y\"\n"
                                    << "4,11,ok,1,30,10,10,3,0.1,0.2,2,,,,,1,\n";
  ASSERT_EQ(cli("montecarlo --merge " + (dir / "p") + " " + (dir / "q") + " --out " + (dir / "m")), 0);
  const Csv m = read_csv(dir / "m/runs.csv");
  ASSERT_EQ(m.rows.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(m.rows[k][0], std::to_string(k));
  EXPECT_NE(slurp(dir / "m/runs.csv").find("\"dragfleet: x, y\""), std::string::npos);
  const auto s = nlohmann::json::parse(slurp(dir / "m/summary.json"));
  EXPECT_EQ(s["runs"], 5);
  EXPECT_EQ(s["ok"], 4);
  EXPECT_EQ(s["failed"], 1);
  EXPECT_DOUBLE_EQ(s["success_rate"].get<double>(), 0.6);
  const auto& r = s["phasing_time_over_oracle_bound"];
  EXPECT_DOUBLE_EQ(r["min"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["p10"].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(r["median"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(r["p90"].get<double>(), 2.8);
  EXPECT_DOUBLE_EQ(r["max"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(s["altitude_loss_km_max"]["max"].get<double>(), 3.0);  // the unphased run's 9 km is not counted
  // The prediction scores over the phased runs that carry them: day 20 in [15, 25] and 21 within 10 %; day 10 in
  // neither.
  EXPECT_EQ(s["predictions"]["day0_runs"], 2);
  EXPECT_DOUBLE_EQ(s["predictions"]["day0_p10_p90_contains_actual"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(s["predictions"]["day30_p50_within_10_percent"].get<double>(), 0.5);
  const std::string html = slurp(dir / "m/report.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

}  // namespace
