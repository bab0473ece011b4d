// dragfleet montecarlo: N independent closed-loop runs of one phasing scenario, each exactly one `dragfleet simulate`
// invocation of this same binary (/proc/self/exe simulate --scenario DIR/runs/<k>/scenario.json --seed S --out
// DIR/runs/<k> [--days D] --threads T), J of them in parallel (posix_spawn + waitpid). Run k (k = first_run ..
// first_run + runs - 1) gets seed B + k; each --vary KEY=LO:HI value is drawn uniform in [LO, HI] from a
// std::mt19937_64 seeded with B + k (the keys in the order given; integers with
// std::uniform_int_distribution<long long>, reals with std::uniform_real_distribution<double>; od_noise
// log-uniform), and written into the run's scenario.json. Writes DIR/runs.csv (one row per run, a failed run
// included with the last line of its stderr), DIR/summary.json and DIR/report.html, which are always computed from
// the rows of runs.csv, so `--merge DIR1 DIR2 ... --out DIR` (split outputs, e.g. Slurm array tasks) recomputes them
// identically. T is 1 when J runs of two threads would be more threads than the cores (the results do not depend on
// it). The exit code is 0 once every row is written, failed runs included (their status is in the rows and
// summary.json).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include "services/cli/cmd_montecarlo.hpp"
#include "services/cli/cli_common.hpp"
#include "sim/lqr/lqr_scenario.hpp"
#include "sim/scenario.hpp"

extern char** environ;

namespace dragfleet::cli {

namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

struct MonteCarloArgs {
  std::string scenario, out, days, seed_base, space_weather, span_over_oracle;
  int runs = 0;
  int jobs = 0;
  int first_run = 0;
  std::vector<std::string> vary;
  std::vector<std::string> merge;
};

/// --vary od_noise: the velocity sigma that goes with a position sigma [1/s].
constexpr double kOdNoiseVelocityPerPosition = 1e-3;

/// A --vary KEY=LO:HI.
struct Vary {
  std::string key;
  double lo = 0.0, hi = 0.0;
  bool integer = false;
};

const std::map<std::string, std::pair<std::vector<std::string>, bool>>& vary_keys() {
  // key -> (scenario JSON path, integer)
  static const std::map<std::string, std::pair<std::vector<std::string>, bool>> keys = {
      {"seed", {{}, true}},
      {"authority_factor", {{"truth", "authority_factor"}, false}},
      {"density_fluctuation", {{"truth", "density_fluctuation_amplitude"}, false}},
      {"bc_scatter", {{"truth", "bc_scatter"}, false}},
      {"altitude_km", {{"orbit", "altitude_km"}, false}},
      {"satellites", {{"fleet", "satellites"}, true}},
      {"od_position_sigma_m", {{"od", "position_sigma_m"}, false}},
      {"od_velocity_sigma_m_s", {{"od", "velocity_sigma_m_s"}, false}},
      {"start_year", {{"epoch"}, true}},
      // One OD product's quality: position sigma LO..HI m drawn log-uniform, velocity sigma = position x 1e-3 /s
      // (the family's ends, 10 m with 1 cm/s and 1 km with 1 m/s; the ratio is about the orbit rate n = 1.1e-3 /s
      // of a low orbit, as in one orbit-consistent error). Each decade is drawn equally often.
      {"od_noise", {{"od", "position_sigma_m"}, false}},
  };
  return keys;
}

Vary parse_vary(const std::string& spec) {
  const auto eq = spec.find('=');
  const auto colon = spec.find(':', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || colon == std::string::npos) {
    throw UsageError("option --vary: expected KEY=LO:HI, got '" + spec + "'");
  }
  Vary v;
  v.key = spec.substr(0, eq);
  const auto it = vary_keys().find(v.key);
  if (it == vary_keys().end()) {
    std::string known;
    for (const auto& [k, _] : vary_keys()) known += (known.empty() ? "" : ", ") + k;
    throw UsageError("option --vary: unknown key '" + v.key + "' (known: " + known + ")");
  }
  v.integer = it->second.second;
  v.lo = parse_finite("--vary " + v.key + " LO", spec.substr(eq + 1, colon - eq - 1));
  v.hi = parse_finite("--vary " + v.key + " HI", spec.substr(colon + 1));
  if (v.lo > v.hi) throw UsageError("option --vary " + v.key + ": LO > HI in '" + spec + "'");
  if (v.key == "od_noise" && !(v.lo > 0.0)) throw UsageError("option --vary od_noise: LO must be > 0 m (log-uniform)");
  if (v.integer && (v.lo != std::floor(v.lo) || v.hi != std::floor(v.hi))) {
    throw UsageError("option --vary " + v.key + ": expected integer bounds, got '" + spec + "'");
  }
  return v;
}

/// Shortest round-trip text of a number.
std::string num(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return q + "\"";
}

std::vector<std::string> parse_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

/// runs.csv in memory: the header and the rows (fields as text).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
  std::string text() const {
    std::ostringstream out;
    for (std::size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << header[i];
    out << '\n';
    for (const auto& r : rows) {
      for (std::size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << csv_field(r[i]);
      out << '\n';
    }
    return out.str();
  }
};

Table read_table(const std::string& dir) {
  const std::string path = (fs::path(dir) / "runs.csv").string();
  std::istringstream in(read_file("--merge", path));
  Table t;
  std::string line;
  if (!std::getline(in, line)) throw UsageError("option --merge: '" + path + "' is empty");
  t.header = parse_csv_line(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto r = parse_csv_line(line);
    if (r.size() != t.header.size()) throw UsageError("option --merge: '" + path + "': a row of the wrong width");
    t.rows.push_back(std::move(r));
  }
  return t;
}

std::optional<double> number_or_empty(const std::string& s) {
  if (s.empty()) return std::nullopt;
  double x = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return x;
}

double quantile(std::vector<double> v, double q) {  // linear interpolation between order statistics
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

nlohmann::json quantiles(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  return {{"n", v.size()},         {"min", quantile(v, 0.0)},  {"p10", quantile(v, 0.1)},
          {"median", quantile(v, 0.5)}, {"p90", quantile(v, 0.9)}, {"max", quantile(v, 1.0)}};
}

std::vector<double> phased_values(const Table& t, const std::string& column) {
  const int phased = t.column("phased"), c = t.column(column);
  std::vector<double> v;
  if (phased < 0 || c < 0) return v;
  for (const auto& r : t.rows) {
    if (r[phased] != "1") continue;
    if (const auto x = number_or_empty(r[c])) v.push_back(*x);
  }
  return v;
}

/// The prediction scores over the phased runs that served them: the day-0 P10-P90 interval contains the
/// actual phasing day; the day-30 P50 is within 10 % of it. Null when no phased run has the columns.
nlohmann::json prediction_scores(const Table& t) {
  const int phased = t.column("phased"), day = t.column("phasing_time_days"), p10 = t.column("prediction_day0_p10_days"),
            p90 = t.column("prediction_day0_p90_days"), p50_30 = t.column("prediction_day30_p50_days");
  if (phased < 0 || day < 0 || p10 < 0 || p90 < 0 || p50_30 < 0) return nullptr;
  int n0 = 0, in0 = 0, n30 = 0, in30 = 0;
  for (const auto& r : t.rows) {
    if (r[phased] != "1") continue;
    const auto d = number_or_empty(r[day]);
    if (!d) continue;
    if (const auto lo = number_or_empty(r[p10]), hi = number_or_empty(r[p90]); lo && hi) {
      ++n0;
      in0 += *lo <= *d && *d <= *hi;
    }
    if (const auto m = number_or_empty(r[p50_30])) {
      ++n30;
      in30 += std::abs(*m - *d) <= 0.1 * *d;
    }
  }
  return {{"day0_p10_p90_contains_actual", n0 > 0 ? nlohmann::json(static_cast<double>(in0) / n0) : nlohmann::json(nullptr)},
          {"day0_runs", n0},
          {"day30_p50_within_10_percent", n30 > 0 ? nlohmann::json(static_cast<double>(in30) / n30) : nlohmann::json(nullptr)},
          {"day30_runs", n30}};
}

nlohmann::json summary_of(const Table& t) {
  const int status = t.column("status"), phased = t.column("phased");
  int ok = 0, failed = 0, reentry = 0, n_phased = 0;
  for (const auto& r : t.rows) {
    ok += r[status] == "ok";
    failed += r[status] == "failed";
    reentry += r[status] == "reentry";
    n_phased += r[phased] == "1";
  }
  const int runs = static_cast<int>(t.rows.size());
  return {{"runs", runs},
          {"ok", ok},
          {"failed", failed},
          {"reentry", reentry},
          {"phased", n_phased},
          {"success_rate", runs > 0 ? static_cast<double>(n_phased) / runs : 0.0},
          {"phasing_time_over_oracle_bound", quantiles(phased_values(t, "phasing_time_over_oracle_bound"))},
          {"altitude_loss_km_max", quantiles(phased_values(t, "altitude_loss_km_max"))},
          {"predictions", prediction_scores(t)}};
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string histogram_svg(const std::string& title, const std::vector<double>& v) {
  std::ostringstream s;
  s << "<h2>" << html_escape(title) << " (phased runs: " << v.size() << ")</h2>\n";
  if (v.empty()) return s.str() + "<p>no phased run</p>\n";
  const double lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
  const int bins = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(v.size())))), 1, 30);
  const double width = hi > lo ? (hi - lo) / bins : 1.0;
  std::vector<int> count(bins, 0);
  for (double x : v) count[std::min(bins - 1, static_cast<int>((x - lo) / width))]++;
  const int top = *std::max_element(count.begin(), count.end());
  const double W = 480, H = 160, bw = W / bins;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"520\" height=\"200\" viewBox=\"0 0 520 200\">\n";
  for (int i = 0; i < bins; ++i) {
    const double h = H * count[i] / top;
    s << "<rect x=\"" << 20 + i * bw << "\" y=\"" << 10 + H - h << "\" width=\"" << std::max(1.0, bw - 2)
      << "\" height=\"" << h << "\" fill=\"#4a7ab5\"><title>[" << num(lo + i * width) << ", "
      << num(lo + (i + 1) * width) << "): " << count[i] << "</title></rect>\n";
  }
  s << "<line x1=\"20\" y1=\"170\" x2=\"500\" y2=\"170\" stroke=\"#333\"/>\n"
    << "<text x=\"20\" y=\"190\" font-size=\"12\">" << num(lo) << "</text>\n"
    << "<text x=\"500\" y=\"190\" font-size=\"12\" text-anchor=\"end\">" << num(hi) << "</text>\n"
    << "<text x=\"260\" y=\"190\" font-size=\"12\" text-anchor=\"middle\">max count " << top << "</text>\n</svg>\n";
  return s.str();
}

std::string report_of(const Table& t, const nlohmann::json& summary) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>dragfleet montecarlo</title>\n<style>"
       "body{font-family:sans-serif;margin:1em}table{border-collapse:collapse;font-size:12px}"
       "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}tr.failed{background:#fdd}"
       "tr.reentry{background:#ffd}</style></head><body>\n<h1>dragfleet montecarlo</h1>\n<pre>"
    << html_escape(summary.dump(2)) << "</pre>\n"
    << histogram_svg("phasing time / oracle bound", phased_values(t, "phasing_time_over_oracle_bound"))
    << histogram_svg("max altitude loss (km)", phased_values(t, "altitude_loss_km_max")) << "<h2>Runs</h2>\n<table><tr>";
  for (const auto& c : t.header) h << "<th>" << html_escape(c) << "</th>";
  h << "</tr>\n";
  const int status = t.column("status");
  for (const auto& r : t.rows) {
    h << "<tr class=\"" << html_escape(r[status]) << "\">";
    for (const auto& f : r) h << "<td>" << html_escape(f) << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n</body></html>\n";
  return h.str();
}

void write_text(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw UsageError("option --out: cannot write '" + tmp.string() + "'");
  }
  fs::rename(tmp, path);
}

void write_outputs(const std::string& dir, Table t) {
  const int run = t.column("run");
  std::sort(t.rows.begin(), t.rows.end(), [run](const auto& a, const auto& b) {
    return std::stoll(a[run]) < std::stoll(b[run]);
  });
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError("option --out: cannot create '" + dir + "': " + ec.message());
  const nlohmann::json summary = summary_of(t);
  write_text(fs::path(dir) / "runs.csv", t.text());
  write_text(fs::path(dir) / "summary.json", summary.dump(2) + "\n");
  write_text(fs::path(dir) / "report.html", report_of(t, summary));
  std::cout << summary.dump(2) << '\n';
}

std::string scenario_path(const std::string& name_or_file) {
  if (fs::is_regular_file(name_or_file)) return name_or_file;
  const fs::path bundled = fs::path(DRAGFLEET_SCENARIO_DIR) / (name_or_file + ".json");
  if (fs::exists(bundled)) return bundled.string();
  throw UsageError("option --scenario: no file or bundled scenario '" + name_or_file + "'");
}

unsigned long long parse_seed(const std::string& option, const std::string& text) {
  const double s = parse_finite(option, text);
  if (s < 0 || s > 9e15 || s != std::floor(s)) throw UsageError("option " + option + ": expected an integer >= 0");
  return static_cast<unsigned long long>(s);
}

std::string last_line(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  std::replace(text.begin(), text.end(), '\r', '\n');
  std::string last, line;
  std::istringstream lines(text);
  while (std::getline(lines, line)) {
    const auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos) continue;
    last = line.substr(b, line.find_last_not_of(" \t") - b + 1);
  }
  return last;
}

const std::vector<std::string> kResultColumns = {
    "status", "days", "phased", "phasing_time_days", "lower_bound_days", "oracle_lower_bound_days",
    "phasing_time_over_oracle_bound", "final_max_slot_error_deg", "max_overshoot_deg", "altitude_loss_km_max",
    "prediction_day0_p10_days", "prediction_day0_p50_days", "prediction_day0_p90_days", "prediction_day30_p50_days",
    "wall_s", "message"};

std::string json_num(const nlohmann::json& j) {
  return j.is_number() ? num(j.get<double>()) : std::string();
}

struct Job {
  int run = 0;
  unsigned long long seed = 0;
  std::vector<std::string> varied;  //!< the row's values of the varied keys
  fs::path dir, log;
  std::chrono::steady_clock::time_point start;
};

std::vector<std::string> finish_row(const Job& job, int wait_status) {
  std::vector<std::string> row = {std::to_string(job.run), std::to_string(job.seed)};
  row.insert(row.end(), job.varied.begin(), job.varied.end());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - job.start).count();
  std::map<std::string, std::string> f;
  for (const auto& c : kResultColumns) f[c] = "";
  f["wall_s"] = num(std::round(wall * 1000.0) / 1000.0);
  if (!WIFEXITED(wait_status) || WEXITSTATUS(wait_status) != 0) {
    f["status"] = "failed";
    const std::string msg = last_line(job.log.string());
    f["message"] = WIFSIGNALED(wait_status) ? "killed by signal " + std::to_string(WTERMSIG(wait_status))
                   : msg.empty()            ? "exit code " + std::to_string(WEXITSTATUS(wait_status))
                                            : msg;
  } else {
    try {
      std::ifstream in(job.dir / "summary.json");
      const nlohmann::json s = nlohmann::json::parse(in);
      f["status"] = s.value("status", "") == "reentry" ? "reentry" : "ok";
      f["phased"] = s.at("phased").get<bool>() ? "1" : "0";
      f["days"] = json_num(s.value("days", nlohmann::json()));  // the run's span (span_over_oracle_bound)
      for (const char* k : {"phasing_time_days", "lower_bound_days", "oracle_lower_bound_days",
                            "phasing_time_over_oracle_bound", "final_max_slot_error_deg", "max_overshoot_deg",
                            "prediction_day0_p10_days", "prediction_day0_p50_days", "prediction_day0_p90_days",
                            "prediction_day30_p50_days"}) {
        f[k] = json_num(s.value(k, nlohmann::json()));
      }
      f["altitude_loss_km_max"] = json_num(s.at("altitude_loss_km").value("max", nlohmann::json()));
      if (f["status"] == "reentry" && !s.at("reentries").empty()) {
        const auto& r = s.at("reentries")[0];
        f["message"] = r.value("satellite", "") + " re-entered on day " + json_num(r.value("day", nlohmann::json()));
      }
    } catch (const std::exception& e) {
      f["status"] = "failed";
      f["phased"] = "";
      f["message"] = std::string("unreadable summary.json: ") + e.what();
    }
  }
  for (const auto& c : kResultColumns) row.push_back(f[c]);
  return row;
}

void set_path(ojson& doc, const std::vector<std::string>& path, const ojson& value) {
  ojson* node = &doc;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (!node->contains(path[i]) || !(*node)[path[i]].is_object()) (*node)[path[i]] = ojson::object();
    node = &(*node)[path[i]];
  }
  (*node)[path.back()] = value;
}

void run_campaign(const MonteCarloArgs& args) {
  if (args.scenario.empty()) throw UsageError("option --scenario is required (or --merge DIR...)");
  if (args.runs < 1) throw UsageError("option --runs: expected an integer >= 1");
  if (args.first_run < 0) throw UsageError("option --first-run: expected an integer >= 0");
  std::vector<Vary> vary;
  for (const auto& v : args.vary) vary.push_back(parse_vary(v));
  std::optional<double> span_over_oracle;
  if (!args.span_over_oracle.empty()) {
    span_over_oracle = parse_finite("--span-over-oracle", args.span_over_oracle);
    if (*span_over_oracle <= 0.0 || *span_over_oracle > 20.0) throw UsageError("option --span-over-oracle: expected 0 < F <= 20");
  }
  if (!args.days.empty()) {
    const double d = parse_finite("--days", args.days);
    if (d < 1 || d > 2000 || d != static_cast<int>(d)) throw UsageError("option --days: expected an integer 1..2000");
  }
  const std::string path = scenario_path(args.scenario);
  const std::string text = read_file("--scenario", path);
  if (sim::is_lqr_scenario(text)) throw UsageError("option --scenario: montecarlo runs phasing scenarios only");
  sim::Scenario base;
  try {
    base = sim::parse_scenario(text, fs::path(path).filename().string());
  } catch (const sim::ScenarioError& e) {
    throw UsageError(e.what());
  }
  const ojson doc = ojson::parse(text);
  const unsigned long long seed_base = args.seed_base.empty() ? base.seed : parse_seed("--seed-base", args.seed_base);
  const int jobs = args.jobs > 0 ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
  const std::string run_threads =
      static_cast<unsigned>(2 * jobs) > std::max(1u, std::thread::hardware_concurrency()) ? "1" : "2";

  Table table;
  table.header = {"run", "seed"};
  for (const auto& v : vary) {
    if (v.key != "seed") table.header.push_back(v.key);
  }
  table.header.insert(table.header.end(), kResultColumns.begin(), kResultColumns.end());

  const fs::path out = fs::absolute(args.out).lexically_normal();
  fs::create_directories(out / "runs");
  fs::create_directories(out / "logs");
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  const std::string exe(self, static_cast<std::size_t>(n));

  const auto t0 = std::chrono::steady_clock::now();
  std::map<pid_t, Job> active;
  int next = 0, done = 0, failed = 0;
  const int total = args.runs;
  auto progress = [&] {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = done > 0 ? el / done * (total - done) : 0.0;
    std::fprintf(stderr, "\rmontecarlo %s: %d of %d runs done (%d failed), %.0f s elapsed, ETA %.0f s   ",
                 base.name.c_str(), done, total, failed, el, eta);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
  progress();
  while (done < total) {
    while (next < total && static_cast<int>(active.size()) < jobs) {
      Job job;
      job.run = args.first_run + next++;
      job.seed = seed_base + static_cast<unsigned long long>(job.run);
      std::mt19937_64 rng(job.seed);
      ojson run_doc = doc;
      if (span_over_oracle) run_doc["span_over_oracle_bound"] = *span_over_oracle;
      for (const auto& v : vary) {
        if (v.key == "seed") continue;  // the seeds vary anyway
        std::string value;
        if (v.integer) {
          const long long x = std::uniform_int_distribution<long long>(static_cast<long long>(v.lo),
                                                                       static_cast<long long>(v.hi))(rng);
          value = std::to_string(x);
          if (v.key == "start_year") {
            std::string epoch = run_doc.value("epoch", "");
            if (epoch.size() < 5 || epoch[4] != '-') throw UsageError("--vary start_year: the scenario's epoch is not YYYY-...");
            char year[16];
            std::snprintf(year, sizeof year, "%04lld", x);
            run_doc["epoch"] = std::string(year) + epoch.substr(4);
          } else {
            set_path(run_doc, vary_keys().at(v.key).first, x);
          }
        } else if (v.key == "od_noise") {
          const double x = std::exp(std::uniform_real_distribution<double>(std::log(v.lo), std::log(v.hi))(rng));
          value = num(x);
          set_path(run_doc, vary_keys().at(v.key).first, x);
          set_path(run_doc, {"od", "velocity_sigma_m_s"}, x * kOdNoiseVelocityPerPosition);
        } else {
          const double x = std::uniform_real_distribution<double>(v.lo, v.hi)(rng);
          value = num(x);
          set_path(run_doc, vary_keys().at(v.key).first, x);
        }
        job.varied.push_back(value);
      }
      job.dir = out / "runs" / std::to_string(job.run);
      job.log = out / "logs" / (std::to_string(job.run) + ".stderr");
      std::error_code ec;
      fs::remove_all(job.dir, ec);
      fs::create_directories(job.dir);
      const fs::path scenario_file = job.dir / "scenario.json";
      write_text(scenario_file, run_doc.dump(2) + "\n");
      std::vector<std::string> argv_s = {exe, "simulate", "--scenario", scenario_file.string(), "--seed",
                                         std::to_string(job.seed), "--out", job.dir.string()};
      if (!args.days.empty()) argv_s.insert(argv_s.end(), {"--days", args.days});
      if (!args.space_weather.empty()) argv_s.insert(argv_s.end(), {"--space-weather", args.space_weather});
      // Runs that fill the cores between them run on one thread each: a second thread would only wait for a core.
      argv_s.insert(argv_s.end(), {"--threads", run_threads});
      std::vector<char*> argv;
      for (auto& a : argv_s) argv.push_back(a.data());
      argv.push_back(nullptr);
      posix_spawn_file_actions_t fa;
      posix_spawn_file_actions_init(&fa);
      posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
      posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
      posix_spawn_file_actions_addopen(&fa, 2, job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      pid_t pid = 0;
      job.start = std::chrono::steady_clock::now();
      const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
      posix_spawn_file_actions_destroy(&fa);
      if (rc != 0) {
        std::vector<std::string> row = finish_row(job, 127 << 8);
        row.back() = std::string("cannot spawn: ") + std::strerror(rc);
        table.rows.push_back(std::move(row));
        ++done;
        ++failed;
        progress();
        continue;
      }
      active.emplace(pid, std::move(job));
    }
    if (active.empty()) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = active.find(pid);
    if (it == active.end()) continue;
    auto row = finish_row(it->second, status);
    failed += row[table.column("status")] == "failed";
    table.rows.push_back(std::move(row));
    active.erase(it);
    ++done;
    progress();
  }
  write_outputs(out.string(), std::move(table));
}

void run_merge(const MonteCarloArgs& args) {
  Table merged;
  std::map<std::string, std::string> seen;  // run -> source dir
  for (const auto& dir : args.merge) {
    Table t = read_table(dir);
    if (merged.header.empty()) {
      merged.header = t.header;
      if (merged.column("run") < 0 || merged.column("status") < 0 || merged.column("phased") < 0) {
        throw UsageError("option --merge: '" + dir + "/runs.csv' is not a montecarlo runs.csv");
      }
    } else if (t.header != merged.header) {
      throw UsageError("option --merge: '" + dir + "/runs.csv' has other columns than '" + args.merge.front() + "/runs.csv'");
    }
    const int run = merged.column("run");
    for (auto& r : t.rows) {
      if (!number_or_empty(r[run])) throw UsageError("option --merge: '" + dir + "/runs.csv': bad run number '" + r[run] + "'");
      if (seen.count(r[run])) {
        throw UsageError("option --merge: run " + r[run] + " is in both '" + seen[r[run]] + "' and '" + dir + "'");
      }
      seen[r[run]] = dir;
      merged.rows.push_back(std::move(r));
    }
  }
  write_outputs(args.out, std::move(merged));
}

}  // namespace

void register_montecarlo(CLI::App& app) {
  auto args = std::make_shared<MonteCarloArgs>();
  CLI::App* sub = app.add_subcommand(
      "montecarlo", "Monte Carlo campaign: N closed-loop runs of a scenario (seeds B+k, --vary KEY=LO:HI), or --merge");
  sub->add_option("--scenario", args->scenario, "Bundled scenario name or a JSON file (phasing scenarios)");
  sub->add_option("--runs", args->runs, "Number of runs");
  sub->add_option("--jobs", args->jobs, "Runs in parallel (default: the number of cores)");
  sub->add_option("--seed-base", args->seed_base, "Seed of run 0 (default: the scenario's); run k gets B + k");
  sub->add_option("--first-run", args->first_run, "Number of the first run (default 0): runs K .. K+N-1");
  sub->add_option("--vary", args->vary,
                  "KEY=LO:HI, uniform per run (keys: seed, authority_factor, density_fluctuation, bc_scatter, "
                  "altitude_km, satellites, od_position_sigma_m, od_velocity_sigma_m_s, start_year; od_noise LO:HI in m is "
                  "log-uniform and sets both OD sigmas, the velocity's at 1e-3 /s x the position's)")
      ->take_all();
  sub->add_option("--days", args->days, "Simulated days of each run (default: the scenario's; fixes the span, so --span-over-oracle then has no effect)");
  sub->add_option("--span-over-oracle", args->span_over_oracle,
                  "Each run lasts max(the scenario's days, F x its oracle bound), at most 2000 (written into its "
                  "scenario.json as span_over_oracle_bound)");
  sub->add_option("--space-weather", args->space_weather, "CSSI space-weather file (passed to each simulate)");
  sub->add_option("--merge", args->merge, "Merge the runs.csv of these directories into --out")->take_all();
  sub->add_option("--out", args->out, "Output directory")->required();
  sub->callback([args] {
    if (!args->merge.empty()) {
      run_merge(*args);
    } else {
      run_campaign(*args);
    }
  });
}

}  // namespace dragfleet::cli
