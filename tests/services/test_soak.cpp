// Soak and fault test (issue 25; ctest label "soak", not in the default run): the real dragfleetd with three fleets
// (test-double runners: the service is under test, not the controllers), while clients post OD, run cycles,
// download and acknowledge commands and read the dashboard routes at once, and the daemon is killed with SIGKILL
// every minute and restarted on the same database. At the end, with the daemon stopped, every record whose posting
// was answered 201/200 (OD states, acknowledgements) must be in the database, and no answer may have been a 5xx
// other than 503 (the back-pressure of the worker pool). Requests served, p50/p99 per route class and the daemon's
// RSS over each run are printed (latencies are reported, never asserted).
//   DRAGFLEET_SOAK_SECONDS (default 600), DRAGFLEET_SOAK_KILL_EVERY_S (default 60)
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>
#include <vector>

#include "daemon_process.hpp"
#include "integration_support.hpp"
#include "storage/epoch_codec.hpp"

namespace {

using namespace dragfleet;
using namespace dragfleet::testing;
using client::HttpClient;
using client::HttpResult;
using client::TransportError;
using Clock = std::chrono::steady_clock;

double env_seconds(const char* name, double fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  return std::atof(v) > 0.0 ? std::atof(v) : fallback;
}

long rss_kib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      long kib = 0;
      in >> kib;
      return kib;
    }
    in.ignore(4096, '\n');
  }
  return -1;
}

/// What the clients saw: latencies and statuses per route class, transport failures (the daemon was down).
class Observations {
 public:
  void record(const std::string& klass, int status, double ms) {
    std::lock_guard lock(mutex_);
    latencies_ms_[klass].push_back(ms);
    ++statuses_[{klass, status}];
  }
  void transport_failure(const std::string& klass) {
    std::lock_guard lock(mutex_);
    ++transport_failures_[klass];
  }
  /// 5xx answers other than 503.
  long server_errors() const {
    std::lock_guard lock(mutex_);
    long n = 0;
    for (const auto& [key, count] : statuses_) {
      if (std::get<1>(key) >= 500 && std::get<1>(key) != 503) n += count;
    }
    return n;
  }
  long served() const {
    std::lock_guard lock(mutex_);
    long n = 0;
    for (const auto& [klass, v] : latencies_ms_) n += static_cast<long>(v.size());
    return n;
  }
  void print(std::ostream& out) {
    std::lock_guard lock(mutex_);
    out << "route class      answers      p50 ms    p99 ms    max ms   statuses                  transport failures\n";
    for (auto& [klass, v] : latencies_ms_) {
      std::sort(v.begin(), v.end());
      auto at = [&v](double q) { return v.empty() ? 0.0 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))]; };
      std::string statuses;
      for (const auto& [key, count] : statuses_) {
        if (std::get<0>(key) == klass) statuses += std::to_string(std::get<1>(key)) + ":" + std::to_string(count) + " ";
      }
      char line[256];
      std::snprintf(line, sizeof line, "%-16s %8zu %10.2f %9.2f %9.1f   %-25s %ld\n", klass.c_str(), v.size(), at(0.5),
                    at(0.99), v.empty() ? 0.0 : v.back(), statuses.c_str(), transport_failures_[klass]);
      out << line;
    }
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<double>> latencies_ms_;
  std::map<std::tuple<std::string, int>, long> statuses_;
  std::map<std::string, long> transport_failures_;
};

/// The records the daemon acknowledged (a 2xx received by the client): each must be in the database at the end.
struct Ledger {
  std::mutex mutex;
  std::set<std::tuple<std::string, std::string, std::int64_t>> states;  //!< fleet, satellite, epoch (TAI ns)
  std::set<std::int64_t> acked_commands;
};

/// One client's connection to whichever daemon is running now (the port changes at every restart).
class Caller {
 public:
  Caller(const std::atomic<unsigned short>& port, std::string token, Observations& seen)
      : port_(port), token_(std::move(token)), seen_(seen) {}

  std::optional<HttpResult> call(const std::string& klass, const std::string& method, const std::string& target,
                                 const std::string& body = "") {
    const unsigned short port = port_.load();
    if (!client_ || port != connected_to_) {
      client_ = std::make_unique<HttpClient>("127.0.0.1", port, token_, 30.0);
      connected_to_ = port;
    }
    const auto t0 = Clock::now();
    try {
      HttpResult r = client_->request(method, target, body);
      seen_.record(klass, r.status, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      return r;
    } catch (const TransportError&) {
      seen_.transport_failure(klass);
      client_.reset();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));  // (the daemon is restarting)
      return std::nullopt;
    }
  }

 private:
  const std::atomic<unsigned short>& port_;
  std::string token_;
  Observations& seen_;
  std::unique_ptr<HttpClient> client_;
  unsigned short connected_to_ = 0;
};

void wait_retry_after(const HttpResult& r) {
  const auto it = r.headers.find("retry-after");
  const int s = it == r.headers.end() ? 1 : std::max(1, std::atoi(it->second.c_str()));
  std::this_thread::sleep_for(std::chrono::seconds(s));
}

const std::vector<std::string> kFleets = {"soak-a", "soak-b", "soak-c"};
const std::vector<std::string> kSatellites = {"s0", "s1", "s2", "s3"};

/// Posts 5 epochs of all satellites per request (1 s apart, from 30 min before the start on), each batch until it
/// is answered 2xx; an answered batch goes to the ledger.
void post_od(Caller& c, const std::string& fleet, std::size_t fleet_index, const astro::Epoch& t0,
             const std::atomic<bool>& stop, Ledger& ledger) {
  for (int batch = 0; !stop.load(); ++batch) {
    json body = {{"fleet", fleet}, {"frame", "GCRF"}, {"states", json::array()}};
    std::vector<std::tuple<std::string, std::string, std::int64_t>> sent;
    for (int k = 0; k < 5; ++k) {
      const astro::Epoch t = t0 + static_cast<double>(batch * 5 + k);
      const std::string iso = t.to_iso8601_utc(3);
      for (std::size_t s = 0; s < kSatellites.size(); ++s) {
        astro::Vec3 r_km, v_km_s;
        CircularOrbit{0.02 * static_cast<double>(s) + 0.1 * static_cast<double>(fleet_index), t0}.state_at(t, r_km, v_km_s);
        body["states"].push_back({{"satellite", kSatellites[s]}, {"epoch", iso},
                                  {"r_km", {r_km.x(), r_km.y(), r_km.z()}}, {"v_km_s", {v_km_s.x(), v_km_s.y(), v_km_s.z()}}});
        sent.emplace_back(fleet, kSatellites[s], storage::to_tai_ns(astro::Epoch::parse_iso8601(iso)));
      }
    }
    const std::string text = body.dump();
    while (!stop.load()) {
      const auto r = c.call("od_post", "POST", "/api/v1/ephemerides", text);
      if (r && (r->status == 201 || r->status == 200)) {
        std::lock_guard lock(ledger.mutex);
        ledger.states.insert(sent.begin(), sent.end());
        break;
      }
      if (r && r->status == 503) wait_retry_after(*r);
      else if (r) ADD_FAILURE() << "OD post answered " << r->status << ": " << r->body.substr(0, 300);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

/// GET commands of each fleet, then acknowledges every command not yet acknowledged, per plan and satellite.
void download_and_ack(Caller& c, const std::atomic<bool>& stop, Ledger& ledger) {
  while (!stop.load()) {
    for (const auto& fleet : kFleets) {
      const auto r = c.call("commands_get", "GET", "/api/v1/fleets/" + fleet + "/commands");
      if (!r || r->status != 200) continue;
      std::map<std::pair<std::int64_t, std::string>, std::vector<std::int64_t>> open;
      const json page = body_json(*r);
      for (const auto& cmd : page.at("commands")) {
        if (cmd.at("acknowledged_at").is_null()) {
          open[{cmd.at("plan_version").get<std::int64_t>(), cmd.at("satellite").get<std::string>()}].push_back(
              cmd.at("id").get<std::int64_t>());
        }
      }
      for (const auto& [key, ids] : open) {
        const json ack = {{"satellite", key.second}, {"command_ids", ids}, {"note", "soak"}};
        const auto a = c.call("ack_post", "POST",
                              "/api/v1/fleets/" + fleet + "/commands/" + std::to_string(key.first) + "/ack", ack.dump());
        if (a && a->status == 201) {
          std::lock_guard lock(ledger.mutex);
          ledger.acked_commands.insert(ids.begin(), ids.end());
        }
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
}

void run_cycles(Caller& c, const std::atomic<bool>& stop) {
  for (std::size_t k = 0; !stop.load(); ++k) {
    c.call("cycle_post", "POST", "/api/v1/fleets/" + kFleets[k % kFleets.size()] + "/cycles", "{}");
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
  }
}

/// The dashboard's reads, back to back (what an open fleet view and a few operators' refreshes add up to).
void read_dashboard(Caller& c, std::size_t offset, const std::atomic<bool>& stop) {
  const std::vector<std::string> routes = {"theta-history", "estimate-history", "od-freshness", "plans?limit=20",
                                           "cycles?limit=20", "phasing-time", "relative-state", ""};
  for (std::size_t k = offset; !stop.load(); ++k) {
    const std::string& fleet = kFleets[k % kFleets.size()];
    const std::string& route = routes[(k / kFleets.size()) % routes.size()];
    c.call("dashboard", "GET", "/api/v1/fleets/" + fleet + (route.empty() ? "" : "/" + route));
    if (k % 5 == 0) c.call("dashboard", "GET", "/api/v1/jobs?status=running");
  }
}

void probe_health(Caller& c, const std::atomic<bool>& stop) {
  while (!stop.load()) {
    c.call("healthz", "GET", "/healthz");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

/// (fleet, satellite, epoch) of every stored state and the ids of the acknowledged commands.
void read_back(const std::string& db_path, std::set<std::tuple<std::string, std::string, std::int64_t>>& states,
               std::set<std::int64_t>& acked) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(db,
                     "SELECT f.name, s.name, v.epoch_tai_ns FROM state_vectors v JOIN satellites s ON s.id = "
                     "v.satellite_id JOIN fleets f ON f.id = s.fleet_id",
                     -1, &q, nullptr);
  while (sqlite3_step(q) == SQLITE_ROW) {
    states.emplace(reinterpret_cast<const char*>(sqlite3_column_text(q, 0)),
                   reinterpret_cast<const char*>(sqlite3_column_text(q, 1)), sqlite3_column_int64(q, 2));
  }
  sqlite3_finalize(q);
  sqlite3_prepare_v2(db, "SELECT id FROM commands WHERE ack_id IS NOT NULL", -1, &q, nullptr);
  while (sqlite3_step(q) == SQLITE_ROW) acked.insert(sqlite3_column_int64(q, 0));
  sqlite3_finalize(q);
  sqlite3_close(db);
}

TEST(Soak, ThreeFleetsUnderLoadWithAKill9EveryMinuteLoseNothingAcknowledged) {
  const double duration_s = env_seconds("DRAGFLEET_SOAK_SECONDS", 600.0);
  const double kill_every_s = env_seconds("DRAGFLEET_SOAK_KILL_EVERY_S", 60.0);
  TempDir dir;
  const std::string db = dir.file("soak.db");
  const std::string op_token = create_token(db, "operator");
  const std::string uploader_token = create_token(db, "uploader");
  const std::string viewer_token = create_token(db, "viewer");
  DaemonProcess daemon(db, dir.path().string(), {"--test-double-runners"});
  daemon.start();
  std::atomic<unsigned short> port{daemon.port()};
  {
    HttpClient setup("127.0.0.1", port.load(), op_token, 30.0);
    for (const auto& f : kFleets) {
      ASSERT_EQ(setup.post_json("/api/v1/fleets", json{{"name", f}, {"method", "phasing"}}.dump()).status, 201);
      for (const auto& s : kSatellites) {
        ASSERT_EQ(setup.request("PUT", "/api/v1/fleets/" + f + "/satellites/" + s,
                                json{{"mass_kg", 5}, {"bc_low_kg_m2", 50}, {"bc_high_kg_m2", 15}}.dump())
                      .status,
                  201);
      }
    }
  }
  Observations seen;
  Ledger ledger;
  std::atomic<bool> stop{false};
  // OD from 30 min before now on, 1 s apart (10 minutes of posting stays well inside the future limit).
  const astro::Epoch od_start = [] {
    const double unix_s =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    return astro::Epoch::from_mjd_utc(40587.0 + std::floor(unix_s - 1800.0) / 86400.0);
  }();
  std::vector<std::unique_ptr<Caller>> callers;
  auto caller = [&](const std::string& token) -> Caller& {
    callers.push_back(std::make_unique<Caller>(port, token, seen));
    return *callers.back();
  };
  std::vector<std::thread> threads;
  for (std::size_t f = 0; f < kFleets.size(); ++f) {
    threads.emplace_back(post_od, std::ref(caller(op_token)), kFleets[f], f, od_start, std::cref(stop), std::ref(ledger));
  }
  threads.emplace_back(run_cycles, std::ref(caller(op_token)), std::cref(stop));
  threads.emplace_back(download_and_ack, std::ref(caller(uploader_token)), std::cref(stop), std::ref(ledger));
  threads.emplace_back(read_dashboard, std::ref(caller(viewer_token)), 0, std::cref(stop));
  threads.emplace_back(read_dashboard, std::ref(caller(viewer_token)), 3, std::cref(stop));
  threads.emplace_back(probe_health, std::ref(caller(viewer_token)), std::cref(stop));

  // The fault: SIGKILL every kill_every_s, restart on the same database at once. RSS at 10 s into each run and
  // just before its kill.
  const auto start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  std::vector<std::pair<long, long>> rss;  // (10 s in, at the end) per run, KiB
  int kills = 0;
  while (elapsed() < duration_s) {
    const double run_start = elapsed();
    long early = -1;
    while (elapsed() < std::min(duration_s, run_start + kill_every_s)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      if (early < 0 && elapsed() > run_start + 10.0) early = rss_kib(daemon.pid());
    }
    rss.emplace_back(early, rss_kib(daemon.pid()));
    if (elapsed() >= duration_s) break;
    daemon.kill9();
    ++kills;
    daemon.start();
    port.store(daemon.port());
  }
  stop.store(true);
  for (auto& t : threads) t.join();
  EXPECT_EQ(daemon.stop(), 0);

  std::set<std::tuple<std::string, std::string, std::int64_t>> stored;
  std::set<std::int64_t> acked;
  read_back(db, stored, acked);
  long missing_states = 0, missing_acks = 0;
  for (const auto& s : ledger.states) missing_states += stored.count(s) == 0 ? 1 : 0;
  for (const auto id : ledger.acked_commands) missing_acks += acked.count(id) == 0 ? 1 : 0;

  std::ostringstream report;
  report << "soak: " << duration_s << " s, " << kills << " kill -9 + restart, 3 fleets x 4 satellites\n";
  seen.print(report);
  report << "requests answered: " << seen.served() << "; 5xx other than 503: " << seen.server_errors() << "\n";
  report << "acknowledged OD states: " << ledger.states.size() << " (missing from the database: " << missing_states
         << "); acknowledged commands: " << ledger.acked_commands.size() << " (missing: " << missing_acks << ")\n";
  report << "daemon RSS per run (KiB, 10 s in -> before the kill):";
  for (const auto& [a, b] : rss) report << " " << a << "->" << b;
  report << "\n";
  std::cout << report.str() << std::flush;
  if (const char* out = std::getenv("DRAGFLEET_SOAK_REPORT")) std::ofstream(out) << report.str();

  EXPECT_GT(seen.served(), 0);
  EXPECT_GT(ledger.states.size(), 0u);
  EXPECT_EQ(missing_states, 0);
  EXPECT_EQ(missing_acks, 0);
  EXPECT_EQ(seen.server_errors(), 0);
}

}  // namespace
