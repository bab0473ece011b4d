// Integration tests of the real dragfleetd binary: started as a child process on an ephemeral loopback port with a
// temporary database (and --test-double-runners: the cycle and maneuver runners are the deterministic test doubles
// of services/daemon/test_double_runners.hpp, so these tests check the service, not the controllers), driven over
// HTTP with the project's client. Label "integration".
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <ctime>
#include <fstream>
#include <random>
#include <set>
#include <thread>

#include "daemon_process.hpp"
#include "astro/frames/frame.hpp"
#include "integration_support.hpp"
#include "storage/database.hpp"

namespace {

using namespace dragfleet;
using namespace dragfleet::testing;
using client::HttpClient;
using client::HttpResult;
using nlohmann::json;

// Now, to the millisecond (the OEM and JSON texts carry milliseconds, so that the states the tests compute at these
// epochs are exactly those the daemon reads back).
astro::Epoch utc_now() {
  const auto t = std::chrono::system_clock::now();
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count();
  const std::time_t whole = static_cast<std::time_t>(ms / 1000);
  std::tm tm{};
  gmtime_r(&whole, &tm);
  return astro::Epoch::from_utc(tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min,
                                tm.tm_sec + static_cast<double>(ms % 1000) / 1000.0);
}

std::string write_config(const TempDir& dir) {
  const std::string path = dir.file("dragfleetd.toml");
  std::ofstream out(path);
  out << "[server]\nbody_limit_bytes = 1048576\nrequest_timeout_s = 5\nidle_timeout_s = 2\nio_threads = 2\n"
         "[ingest]\nmax_future_s = 86400\n[scheduler]\nenabled = false\n[logging]\nlevel = \"warn\"\n";
  return path;
}

struct Tokens {
  std::string op, uploader, viewer;
};

class Daemon {
 public:
  Daemon()
      : db_(dir_.file("dragfleet.db")),
        tokens_{create_token(db_, "operator"), create_token(db_, "uploader"), create_token(db_, "viewer")},
        process_(db_, dir_.path().string(), {"--config", write_config(dir_), "--test-double-runners"}) {
    process_.start();
  }
  HttpClient as(const std::string& token) const { return HttpClient("127.0.0.1", process_.port(), token, 30.0); }
  HttpClient op() const { return as(tokens_.op); }
  DaemonProcess& process() { return process_; }
  const Tokens& tokens() const { return tokens_; }
  const std::string& db() const { return db_; }
  const TempDir& dir() const { return dir_; }

 private:
  TempDir dir_;
  std::string db_;
  Tokens tokens_;
  DaemonProcess process_;
};

json put_json(HttpClient& c, const std::string& target, const json& body, int expect) {
  const HttpResult r = c.request("PUT", target, body.dump());
  EXPECT_EQ(r.status, expect) << target << ": " << r.body;
  return body_json(r);
}

json post_json(HttpClient& c, const std::string& target, const json& body, int expect) {
  const HttpResult r = c.request("POST", target, body.dump());
  EXPECT_EQ(r.status, expect) << target << ": " << r.body;
  return body_json(r);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const json kSatellite = {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 15.0}};

json satellite_with(const std::string& key, const std::string& value) {
  json s = kSatellite;
  s[key] = value;
  return s;
}

// The whole operator loop, then a restart that finds everything again.
TEST(DaemonIntegration, FleetOdCycleCommandsAckManeuverAndRestart) {
  Daemon d;
  HttpClient op = d.op();
  HttpClient uploader = d.as(d.tokens().uploader);
  HttpClient viewer = d.as(d.tokens().viewer);
  const astro::Epoch now = utc_now();

  ASSERT_EQ(op.get("/healthz").status, 200);
  post_json(op, "/api/v1/fleets", {{"name", "demo"}, {"method", "phasing"}, {"cycle_utc", "12:00:00"}}, 201);
  put_json(op, "/api/v1/fleets/demo/satellites/s1", satellite_with("oem_object_id", "2024-001A"), 201);
  put_json(op, "/api/v1/fleets/demo/satellites/s2", satellite_with("oem_object_name", "SAT-B"), 201);
  put_json(op, "/api/v1/fleets/demo/satellites/s3", kSatellite, 201);
  put_json(op, "/api/v1/fleets/demo/satellites/s4", kSatellite, 201);  // never gets OD
  put_json(op, "/api/v1/fleets/demo/satellites/s3", kSatellite, 200);  // idempotent update
  EXPECT_EQ(op.request("PUT", "/api/v1/fleets/demo/slots", json{{"kind", "equal"}}.dump()).status, 201);

  // OEM with comments, two segments, ITRF and a covariance block, mapped by OBJECT_ID and OBJECT_NAME.
  const astro::Epoch t0 = now - 7200.0;
  const std::string oem = leo_oem(t0, 7);
  HttpResult r = op.request("POST", "/api/v1/ephemerides", oem, "text/plain");
  ASSERT_EQ(r.status, 201) << r.body;
  json ingest = body_json(r);
  EXPECT_EQ(ingest["accepted"], 14);
  EXPECT_EQ(ingest["covariances"]["accepted"], 1);
  EXPECT_EQ(ingest["segments"][0]["satellite"], "s1");
  EXPECT_EQ(ingest["segments"][1]["satellite"], "s2");
  // Re-posting is idempotent: 200, all duplicates, nothing new stored.
  r = op.request("POST", "/api/v1/ephemerides", oem, "application/ccsds-oem");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(body_json(r)["duplicate"], 14);
  EXPECT_EQ(body_json(r)["accepted"], 0);

  // The ITRF segment is stored in ECI: it equals the circular orbit the OEM was generated from (the ECEF values
  // were produced by astro::eci_to_ecef_*, the daemon inverts them).
  const json s2 = body_json(op.get("/api/v1/fleets/demo/satellites/s2/states"));
  ASSERT_EQ(s2["states"].size(), 7u);
  {
    astro::Vec3 r_km, v_km_s;
    CircularOrbit{0.01, t0}.state_at(t0, r_km, v_km_s);
    const json& first = s2["states"][0];
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(first["r_eci_m"][k].get<double>(), r_km[k] * 1000.0, 1e-3);
      EXPECT_NEAR(first["v_eci_m_s"][k].get<double>(), v_km_s[k] * 1000.0, 1e-6);
    }
    EXPECT_EQ(first["source_frame"], "ITRF");
  }

  // JSON state vectors for s3.
  {
    astro::Vec3 r_km, v_km_s;
    CircularOrbit{0.02, t0}.state_at(now - 3600.0, r_km, v_km_s);
    const json doc = {{"fleet", "demo"},
                      {"frame", "GCRF"},
                      {"states",
                       {{{"satellite", "s3"},
                         {"epoch", (now - 3600.0).to_iso8601_utc(3)},
                         {"r_km", {r_km.x(), r_km.y(), r_km.z()}},
                         {"v_km_s", {v_km_s.x(), v_km_s.y(), v_km_s.z()}}}}}};
    EXPECT_EQ(op.request("POST", "/api/v1/ephemerides", doc.dump()).status, 201);
  }

  // A real ephemeris (vendored bradsease LEO sample, 361 states, ICRF) mapped by OBJECT_NAME in another fleet.
  post_json(op, "/api/v1/fleets", {{"name", "archive"}, {"method", "phasing"}}, 201);
  put_json(op, "/api/v1/fleets/archive/satellites/legacy", satellite_with("oem_object_name", "TEST_OBJ"), 201);
  r = op.request("POST", "/api/v1/ephemerides",
                 read_text(std::string(DRAGFLEET_TEST_DATA_DIR) + "/oem/bradsease_real_LEO_10s.oem"), "text/plain");
  ASSERT_EQ(r.status, 201) << r.body;
  EXPECT_EQ(body_json(r)["accepted"], 361);

  // Cycle on demand: 202 + job, on the worker pool.
  json submitted = post_json(op, "/api/v1/fleets/demo/cycles", json::object(), 202);
  json job = wait_for_job(op, submitted["job_id"].get<std::int64_t>());
  ASSERT_EQ(job["status"], "succeeded") << job.dump();
  EXPECT_EQ(job["result"]["plan_version"], 1);
  ASSERT_EQ(job["result"]["flags"].size(), 1u);
  EXPECT_EQ(job["result"]["flags"][0]["satellite"], "s4");
  EXPECT_EQ(job["result"]["flags"][0]["flag"], "no_od");

  // Commands (JSON and CSV). The test double commands s2 and s3 (s1 is its reference): 4 windows each.
  const std::string range = "?from=" + (now - 3600.0).to_iso8601_utc(3) + "&to=" + (now + 2 * 86400.0).to_iso8601_utc(3);
  json commands = body_json(viewer.get("/api/v1/fleets/demo/commands" + range));
  ASSERT_EQ(commands["commands"].size(), 8u) << commands.dump();
  EXPECT_EQ(commands["commands"][0]["satellite"], "s2");
  EXPECT_EQ(commands["commands"][0]["kind"], "high_drag");
  r = uploader.request("GET", "/api/v1/fleets/demo/commands" + range, "", "", {{"Accept", "text/csv"}});
  ASSERT_EQ(r.status, 200);
  EXPECT_NE(r.content_type.find("text/csv"), std::string::npos);
  EXPECT_EQ(std::count(r.body.begin(), r.body.end(), '\n'), 9);

  // Acknowledgement by the upload job (uploader role); a viewer may not.
  std::vector<std::int64_t> s2_ids;
  for (const auto& c : commands["commands"]) {
    if (c["satellite"] == "s2") s2_ids.push_back(c["id"].get<std::int64_t>());
  }
  const json ack = {{"satellite", "s2"}, {"command_ids", s2_ids}};
  EXPECT_EQ(viewer.request("POST", "/api/v1/fleets/demo/commands/1/ack", ack.dump()).status, 403);
  json acked = post_json(uploader, "/api/v1/fleets/demo/commands/1/ack", ack, 201);
  EXPECT_EQ(acked["acknowledged"], 4);
  acked = post_json(uploader, "/api/v1/fleets/demo/commands/1/ack", ack, 201);
  EXPECT_EQ(acked["already_acknowledged"], 4);
  EXPECT_EQ(acked["acknowledged"], 0);

  // What the plan in force says.
  EXPECT_EQ(viewer.get("/api/v1/fleets/demo/relative-state").status, 200);
  EXPECT_EQ(body_json(viewer.get("/api/v1/fleets/demo/control-authority"))["error"]["code"], "not_available");
  EXPECT_EQ(viewer.get("/api/v1/fleets/demo/phasing-time").status, 200);
  // A proposed slot plan, evaluated without committing it.
  submitted = post_json(op, "/api/v1/fleets/demo/phasing-time", {{"slots", {{"kind", "fixed"}, {"spacing_deg", 10.0}}}}, 202);
  job = wait_for_job(op, submitted["job_id"].get<std::int64_t>());
  EXPECT_EQ(job["status"], "succeeded");
  EXPECT_EQ(job["result"]["dry_run"], true);

  // A short 3D maneuver: planned, accepted, and its yaw profiles served as commands.
  const json formation = {{"rho_m", 200.0}, {"alpha0_deg", 0.0}, {"rho_z_m", 100.0},
                          {"beta0_deg", 90.0}, {"d_m", 0.0},     {"v_d_m_s", 0.0}};
  json final_formation = formation;
  final_formation["rho_m"] = 300.0;
  const json maneuver = {{"fleet", "demo"},   {"chief", "s1"},
                         {"deputy", "s2"},    {"start", (now + 3600.0).to_iso8601_utc(3)},
                         {"initial", formation}, {"final", final_formation},
                         {"max_duration_s", 3600.0}, {"options", {{"max_iterations", 5}}}};
  submitted = post_json(op, "/api/v1/maneuvers", maneuver, 202);
  job = wait_for_job(op, submitted["job_id"].get<std::int64_t>());
  ASSERT_EQ(job["status"], "succeeded") << job.dump();
  EXPECT_EQ(job["progress"]["iteration"].get<int>() >= 1, true);
  const std::string maneuver_url = "/api/v1/maneuvers/" + std::to_string(submitted["maneuver_id"].get<int>());
  EXPECT_EQ(body_json(op.get(maneuver_url))["status"], "planned");
  json accepted = post_json(op, maneuver_url + "/accept", json::object(), 201);
  EXPECT_EQ(accepted["plan_version"], 2);
  EXPECT_EQ(op.request("POST", maneuver_url + "/accept", "{}").status, 409);
  json yaw = body_json(viewer.get("/api/v1/fleets/demo/commands" + range + "&satellite=s1"));
  ASSERT_EQ(yaw["commands"].size(), 1u) << yaw.dump();
  EXPECT_EQ(yaw["commands"][0]["kind"], "yaw");
  EXPECT_EQ(yaw["commands"][0]["profile"].size(), 61u);  // every 60 s over 3600 s

  // A long maneuver job cancelled while running.
  json long_maneuver = maneuver;
  long_maneuver["options"]["max_iterations"] = 100000;
  submitted = post_json(op, "/api/v1/maneuvers", long_maneuver, 202);
  const std::int64_t long_job = submitted["job_id"].get<std::int64_t>();
  for (int k = 0; k < 500 && body_json(op.get("/api/v1/jobs/" + std::to_string(long_job)))["status"] != "running"; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(post_json(op, "/api/v1/jobs/" + std::to_string(long_job) + "/cancel", json::object(), 202)["cancel_requested"], true);
  job = wait_for_job(op, long_job);
  EXPECT_EQ(job["status"], "cancelled") << job.dump();
  EXPECT_EQ(op.request("POST", "/api/v1/jobs/" + std::to_string(long_job) + "/cancel", "{}").status, 409);

  // Second cycle: a new plan version; every version is kept with the OD it used.
  submitted = post_json(op, "/api/v1/fleets/demo/cycles", json::object(), 202);
  EXPECT_EQ(wait_for_job(op, submitted["job_id"].get<std::int64_t>())["result"]["plan_version"], 3);
  json plans = body_json(viewer.get("/api/v1/fleets/demo/plans"));
  ASSERT_EQ(plans["plans"].size(), 3u);
  EXPECT_EQ(plans["plans"][0]["od"].size(), 3u);  // s1, s2, s3 (s4 had none)
  json plan1 = body_json(viewer.get("/api/v1/fleets/demo/plans/1"));
  EXPECT_EQ(plan1["inputs"]["od"][1]["satellite"], "s2");
  EXPECT_EQ(plan1["runner"], "test-double");

  // Stale OD: the cycle is refused, the plan in force stays, the refusal is on record.
  EXPECT_EQ(op.request("PATCH", "/api/v1/fleets/demo", json{{"od_max_age_s", 600.0}}.dump()).status, 200);
  submitted = post_json(op, "/api/v1/fleets/demo/cycles", json::object(), 202);
  job = wait_for_job(op, submitted["job_id"].get<std::int64_t>());
  EXPECT_EQ(job["status"], "failed");
  EXPECT_NE(job["error"].get<std::string>().find("stale OD"), std::string::npos) << job.dump();
  EXPECT_NE(job["error"].get<std::string>().find("plan version 3 stays in force"), std::string::npos);
  json fleet = body_json(viewer.get("/api/v1/fleets/demo"));
  EXPECT_EQ(fleet["plan_in_force"]["version"], 3);
  EXPECT_EQ(fleet["last_cycle"]["status"], "refused");

  // A method without a cycle runner (formation3d fleets are steered by maneuver jobs): 501, nothing started.
  post_json(op, "/api/v1/fleets", {{"name", "pair"}, {"method", "formation3d"}}, 201);
  EXPECT_EQ(post_json(op, "/api/v1/fleets/pair/cycles", json::object(), 501)["error"]["code"], "not_implemented");

  // Metrics.
  const std::string metrics = op.get("/metrics").body;
  EXPECT_NE(metrics.find("dragfleet_cycles_total{fleet=\"demo\",status=\"succeeded\"} 2"), std::string::npos);
  EXPECT_NE(metrics.find("dragfleet_cycles_total{fleet=\"demo\",status=\"refused\"} 1"), std::string::npos);
  EXPECT_NE(metrics.find("dragfleet_ingest_state_vectors_total{outcome=\"accepted\"} 376"), std::string::npos);
  EXPECT_NE(metrics.find("dragfleet_job_queue_depth 0"), std::string::npos);
  EXPECT_NE(metrics.find("dragfleet_http_request_duration_seconds_bucket{route=\"/api/v1/ephemerides\""),
            std::string::npos);
  EXPECT_NE(metrics.find("dragfleet_last_successful_cycle_timestamp_seconds{fleet=\"demo\"}"), std::string::npos);

  // Restart: everything is still there.
  EXPECT_EQ(d.process().stop(), 0);
  d.process().start();
  HttpClient op2 = d.op();
  fleet = body_json(op2.get("/api/v1/fleets/demo"));
  EXPECT_EQ(fleet["satellites"].size(), 4u);
  EXPECT_EQ(fleet["plan_in_force"]["version"], 3);
  EXPECT_EQ(fleet["slots"]["kind"], "equal");
  EXPECT_EQ(body_json(op2.get("/api/v1/fleets/demo/plans"))["plans"].size(), 3u);
  EXPECT_EQ(body_json(op2.get("/api/v1/fleets/demo/satellites/s1"))["od"]["state_vectors"], 7);
  EXPECT_EQ(body_json(op2.get("/api/v1/fleets/demo/satellites/s1"))["od"]["covariances"], 1);
  EXPECT_EQ(body_json(op2.get("/api/v1/fleets/archive/satellites/legacy"))["od"]["state_vectors"], 361);
  EXPECT_EQ(body_json(op2.get(maneuver_url))["status"], "accepted");
  commands = body_json(op2.get("/api/v1/fleets/demo/commands" + range + "&satellite=s2"));
  int acked_count = 0;
  for (const auto& c : commands["commands"]) acked_count += c["acknowledged_at"].is_null() ? 0 : 1;
  EXPECT_EQ(acked_count, 0);  // plan 3 superseded plan 1 from its epoch on; plan 1's windows were acked
  plan1 = body_json(op2.get("/api/v1/fleets/demo/plans/1"));
  int plan1_acked = 0;
  for (const auto& c : plan1["commands"]) plan1_acked += c["acknowledged"].get<bool>() ? 1 : 0;
  EXPECT_EQ(plan1_acked, 4);
  EXPECT_EQ(body_json(op2.get("/api/v1/fleets/demo/cycles"))["cycles"].size(), 3u);
  EXPECT_EQ(d.as(d.tokens().viewer).get("/api/v1/fleets").status, 200);  // tokens survive too
}

// Each bad input gets its 4xx and leaves the database exactly as it was (checksum of every row of every table).
// Issue 22: the same states posted in GCRF and in ITRF (generated with the EOP file the daemon runs with, as a
// ground system would) are stored within 1 cm of each other, and the answer names the EOP file.
TEST(DaemonIntegration, StatesPostedInGcrfAndInItrfAreStoredAlike) {
  Daemon d;
  HttpClient op = d.op();
  const astro::Epoch now = utc_now();
  post_json(op, "/api/v1/fleets", {{"name", "frames"}, {"method", "phasing"}}, 201);
  put_json(op, "/api/v1/fleets/frames/satellites/g", kSatellite, 201);
  put_json(op, "/api/v1/fleets/frames/satellites/i", kSatellite, 201);
  const astro::EarthOrientation& earth = daemon_earth_orientation();
  json gcrf = {{"fleet", "frames"}, {"frame", "GCRF"}, {"states", json::array()}};
  json itrf = {{"fleet", "frames"}, {"frame", "ITRF2014"}, {"states", json::array()}};
  for (int k = 0; k < 5; ++k) {
    const astro::Epoch t = now - 7200.0 + 600.0 * k;
    astro::Vec3 r_km, v_km_s;
    CircularOrbit{0.3, now}.state_at(t, r_km, v_km_s);
    const astro::Vec3 r = r_km * 1000.0, v = v_km_s * 1000.0;
    const astro::StateTransform to_itrf = astro::frame_transform(astro::Frame::kGcrf, astro::Frame::kItrf, t, earth);
    const astro::Vec3 ri = to_itrf.position(r), vi = to_itrf.velocity(r, v);
    gcrf["states"].push_back({{"satellite", "g"}, {"epoch", t.to_iso8601_utc(3)}, {"r_m", {r.x(), r.y(), r.z()}},
                              {"v_m_s", {v.x(), v.y(), v.z()}}});
    itrf["states"].push_back({{"satellite", "i"}, {"epoch", t.to_iso8601_utc(3)}, {"r_m", {ri.x(), ri.y(), ri.z()}},
                              {"v_m_s", {vi.x(), vi.y(), vi.z()}}});
  }
  const HttpResult rg = op.request("POST", "/api/v1/ephemerides", gcrf.dump());
  const HttpResult ri = op.request("POST", "/api/v1/ephemerides", itrf.dump());
  ASSERT_EQ(rg.status, 201) << rg.body;
  ASSERT_EQ(ri.status, 201) << ri.body;
  EXPECT_NE(body_json(ri)["earth_orientation"].get<std::string>().find("finals.all.iau2000.txt"), std::string::npos)
      << ri.body;
  const json health = body_json(op.get("/healthz"));
  EXPECT_EQ(health["earth_orientation"]["eop_file"], "finals.all.iau2000.txt") << health.dump();
  const json sg = body_json(op.get("/api/v1/fleets/frames/satellites/g/states"));
  const json si = body_json(op.get("/api/v1/fleets/frames/satellites/i/states"));
  ASSERT_EQ(sg["states"].size(), 5u);
  ASSERT_EQ(si["states"].size(), 5u);
  double worst_r = 0.0, worst_v = 0.0;
  for (std::size_t k = 0; k < 5; ++k) {
    for (int c = 0; c < 3; ++c) {
      worst_r = std::max(worst_r, std::abs(sg["states"][k]["r_eci_m"][c].get<double>() -
                                           si["states"][k]["r_eci_m"][c].get<double>()));
      worst_v = std::max(worst_v, std::abs(sg["states"][k]["v_eci_m_s"][c].get<double>() -
                                           si["states"][k]["v_eci_m_s"][c].get<double>()));
    }
  }
  EXPECT_LT(worst_r, 0.01);
  EXPECT_LT(worst_v, 1e-5);
  EXPECT_EQ(si["states"][0]["source_frame"], "ITRF2014");
}

TEST(DaemonIntegration, BadInputTableLeavesTheDatabaseUnchanged) {
  Daemon d;
  HttpClient op = d.op();
  HttpClient viewer = d.as(d.tokens().viewer);
  HttpClient anonymous("127.0.0.1", d.process().port(), std::nullopt, 30.0);
  const astro::Epoch now = utc_now();
  post_json(op, "/api/v1/fleets", {{"name", "demo"}, {"method", "phasing"}}, 201);
  put_json(op, "/api/v1/fleets/demo/satellites/s1", satellite_with("oem_object_id", "2024-001A"), 201);
  put_json(op, "/api/v1/fleets/demo/satellites/s2", satellite_with("oem_object_name", "SAT-B"), 201);
  ASSERT_EQ(op.request("POST", "/api/v1/ephemerides", leo_oem(now - 7200.0, 3), "text/plain").status, 201);

  auto state_doc = [&](const json& r, const json& v, const std::string& epoch, const char* r_key = "r_km",
                       const char* v_key = "v_km_s") {
    return json{{"fleet", "demo"},
                {"frame", "GCRF"},
                {"states", {{{"satellite", "s1"}, {"epoch", epoch}, {r_key, r}, {v_key, v}}}}}
        .dump();
  };
  const std::string e1 = (now - 600.0).to_iso8601_utc(3);
  const json r_ok = {6878.137, 0.0, 0.0};
  const json v_ok = {0.0, 1.0, 7.54};
  std::string good_oem = leo_oem(now - 3000.0, 3);
  auto oem_with = [&](const std::string& from, const std::string& to) {
    std::string s = good_oem;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  const std::string first_data = good_oem.substr(good_oem.find("COMMENT data follow\n") + 20);
  const std::string first_line = first_data.substr(0, first_data.find('\n'));
  const std::string first_epoch = first_line.substr(0, first_line.find(' '));
  std::string second_line = first_data.substr(first_data.find('\n') + 1);
  second_line = second_line.substr(0, second_line.find('\n'));
  const std::string big(2 * 1024 * 1024, ' ');

  struct Case {
    std::string name;
    HttpClient* client;
    std::string method, target, body, content_type;
    int status;
    std::string code;
  };
  std::vector<Case> cases = {
      {"malformed JSON", &op, "POST", "/api/v1/fleets", "{\"name\": \"x\",", "application/json", 400, "malformed_json"},
      {"wrong content type", &op, "POST", "/api/v1/fleets", "{\"name\":\"x\",\"method\":\"phasing\"}", "text/plain", 415,
       "unsupported_media_type"},
      {"OD in an unknown format", &op, "POST", "/api/v1/ephemerides", "<oem/>", "application/xml", 415,
       "unsupported_media_type"},
      {"oversized body", &op, "POST", "/api/v1/ephemerides", big, "text/plain", 413, "payload_too_large"},
      {"unknown fleet", &op, "POST", "/api/v1/ephemerides?fleet=nope", state_doc(r_ok, v_ok, e1), "application/json",
       404, "not_found"},
      {"satellite of an unknown fleet", &op, "PUT", "/api/v1/fleets/nope/satellites/s9", kSatellite.dump(),
       "application/json", 404, "not_found"},
      {"NaN in an OEM data line", &op, "POST", "/api/v1/ephemerides",
       oem_with(first_line, first_epoch + " nan 0 0 0 7.6 0"), "text/plain", 422, "invalid_oem"},
      {"NaN literal in JSON", &op, "POST", "/api/v1/ephemerides",
       "{\"frame\":\"GCRF\",\"states\":[{\"satellite\":\"s1\",\"epoch\":\"" + e1 +
           "\",\"r_km\":[NaN,0,0],\"v_km_s\":[0,7.6,0]}]}",
       "application/json", 400, "malformed_json"},
      {"infinite number in JSON", &op, "POST", "/api/v1/ephemerides",
       "{\"frame\":\"GCRF\",\"states\":[{\"satellite\":\"s1\",\"epoch\":\"" + e1 +
           "\",\"r_km\":[1e999,0,0],\"v_km_s\":[0,7.6,0]}]}",
       "application/json", 422, "invalid_state_vectors"},
      {"sub-surface position", &op, "POST", "/api/v1/ephemerides", state_doc({6000.0, 0.0, 0.0}, v_ok, e1),
       "application/json", 422, "rejected_states"},
      {"epochs out of order (OEM)", &op, "POST", "/api/v1/ephemerides",
       oem_with(first_line + "\n" + second_line, second_line + "\n" + first_line), "text/plain", 422, "invalid_oem"},
      {"epochs out of order (JSON)", &op, "POST", "/api/v1/ephemerides",
       json{{"frame", "GCRF"},
            {"fleet", "demo"},
            {"states",
             {{{"satellite", "s1"}, {"epoch", e1}, {"r_km", r_ok}, {"v_km_s", v_ok}},
              {{"satellite", "s1"}, {"epoch", (now - 900.0).to_iso8601_utc(3)}, {"r_km", r_ok}, {"v_km_s", v_ok}}}}}
           .dump(),
       "application/json", 422, "rejected_states"},
      {"epoch in the future beyond the limit", &op, "POST", "/api/v1/ephemerides",
       state_doc(r_ok, v_ok, (now + 3 * 86400.0).to_iso8601_utc(3)), "application/json", 422, "rejected_states"},
      {"OEM without OBJECT_ID", &op, "POST", "/api/v1/ephemerides", oem_with("OBJECT_ID = 2024-001A\n", ""),
       "text/plain", 422, "invalid_oem"},
      {"OEM without CCSDS_OEM_VERS", &op, "POST", "/api/v1/ephemerides", oem_with("CCSDS_OEM_VERS = 2.0\n", ""),
       "text/plain", 422, "invalid_oem"},
      {"positions in metres under r_km", &op, "POST", "/api/v1/ephemerides",
       state_doc({6878137.0, 0.0, 0.0}, v_ok, e1), "application/json", 422, "rejected_states"},
      {"velocity in m/s under v_km_s", &op, "POST", "/api/v1/ephemerides", state_doc(r_ok, {0.0, 1000.0, 7540.0}, e1),
       "application/json", 422, "rejected_states"},
      {"unknown unit key", &op, "POST", "/api/v1/ephemerides", state_doc(r_ok, v_ok, e1, "r_mm"), "application/json",
       422, "invalid_state_vectors"},
      {"OEM positions in metres", &op, "POST", "/api/v1/ephemerides",
       oem_with(first_line, first_epoch + " 6878137.0 0 0 0 7.6 0"), "text/plain", 422, "rejected_states"},
      {"object name that is not UTF-8", &op, "POST", "/api/v1/ephemerides",
       oem_with("OBJECT_NAME = SAT-B", "OBJECT_NAME = SAT-\xff\xfe"), "text/plain", 422, "rejected_states"},
      {"one bad segment refuses the whole OEM", &op, "POST", "/api/v1/ephemerides",
       oem_with("REF_FRAME = ITRF", "REF_FRAME = RTN"), "text/plain", 422, "rejected_states"},
      {"same epoch, different values", &op, "POST", "/api/v1/ephemerides",
       [&] {
         // The stored first state of SAT-A, moved by 1 km.
         const std::string stored = leo_oem(now - 7200.0, 3);
         std::string s = stored;
         const auto at = s.find("COMMENT data follow\n") + 20;
         const auto space = s.find(' ', at);
         const auto next = s.find(' ', space + 1);
         const double x = std::stod(s.substr(space + 1, next - space - 1)) + 1.0;
         return s.replace(space + 1, next - space - 1, fmt(x));
       }(),
       "text/plain", 409, "conflict"},
      {"no token", &anonymous, "POST", "/api/v1/fleets", "{\"name\":\"x\",\"method\":\"phasing\"}", "application/json",
       401, "unauthorized"},
      {"wrong role", &viewer, "POST", "/api/v1/fleets", "{\"name\":\"x\",\"method\":\"phasing\"}", "application/json",
       403, "forbidden"},
      {"unknown field", &op, "POST", "/api/v1/fleets", "{\"name\":\"x\",\"method\":\"phasing\",\"colour\":1}",
       "application/json", 422, "invalid_field"},
      {"unknown method", &op, "POST", "/api/v1/fleets", "{\"name\":\"x\",\"method\":\"thrusters\"}", "application/json",
       422, "invalid_field"},
      {"duplicate fleet", &op, "POST", "/api/v1/fleets", "{\"name\":\"demo\",\"method\":\"phasing\"}",
       "application/json", 409, "conflict"},
      {"BC high above BC low", &op, "PUT", "/api/v1/fleets/demo/satellites/s9",
       "{\"mass_kg\":5,\"bc_low_kg_m2\":10,\"bc_high_kg_m2\":20}", "application/json", 422, "invalid_field"},
      {"negative mass", &op, "PUT", "/api/v1/fleets/demo/satellites/s9", "{\"mass_kg\":-5}", "application/json", 422,
       "invalid_field"},
      {"OBJECT_ID mapped twice", &op, "PUT", "/api/v1/fleets/demo/satellites/s9",
       satellite_with("oem_object_id", "2024-001A").dump(), "application/json", 409, "conflict"},
      {"method not allowed", &op, "DELETE", "/api/v1/fleets/demo", "", "application/json", 405, "method_not_allowed"},
      {"no such resource", &op, "GET", "/api/v1/nothing", "", "application/json", 404, "not_found"},
      {"slot angles out of range", &op, "PUT", "/api/v1/fleets/demo/slots", "{\"kind\":\"custom\",\"angles_deg\":[400]}",
       "application/json", 422, "invalid_field"},
      {"ack of commands that do not exist", &op, "POST", "/api/v1/fleets/demo/commands/7/ack",
       "{\"satellite\":\"s1\",\"command_ids\":[1]}", "application/json", 404, "not_found"},
      {"malformed epoch in a query", &op, "GET", "/api/v1/fleets/demo/commands?from=yesterday", "", "application/json",
       422, "invalid_field"},
      {"unknown job", &op, "GET", "/api/v1/jobs/999", "", "application/json", 404, "not_found"},
  };
  for (const Case& c : cases) {
    const std::string before = database_checksum(d.db());
    const HttpResult r = c.client->request(c.method, c.target, c.body, c.content_type);
    EXPECT_EQ(r.status, c.status) << c.name << ": " << r.body.substr(0, 400);
    const json body = body_json(r);
    EXPECT_EQ(body["error"]["code"], c.code) << c.name << ": " << r.body.substr(0, 400);
    EXPECT_TRUE(body["error"].contains("message") && body["error"].contains("details")) << c.name;
    EXPECT_EQ(database_checksum(d.db()), before) << c.name << " changed the database";
  }
  // A valid request does change it (the checksum is sensitive).
  const std::string before = database_checksum(d.db());
  EXPECT_EQ(op.request("POST", "/api/v1/ephemerides", state_doc(r_ok, v_ok, e1)).status, 201);
  EXPECT_NE(database_checksum(d.db()), before);
  // on_error=skip stores the good states and lists the refused ones.
  const json mixed = {{"frame", "GCRF"},
                      {"fleet", "demo"},
                      {"states",
                       {{{"satellite", "s2"}, {"epoch", e1}, {"r_km", r_ok}, {"v_km_s", v_ok}},
                        {{"satellite", "s2"}, {"epoch", (now - 500.0).to_iso8601_utc(3)}, {"r_km", {6000.0, 0.0, 0.0}},
                         {"v_km_s", v_ok}}}}};
  const json skipped = post_json(op, "/api/v1/ephemerides?on_error=skip", mixed, 201);
  EXPECT_EQ(skipped["accepted"], 1);
  EXPECT_EQ(skipped["rejected"], 1);
  EXPECT_EQ(skipped["rejections"][0]["where"], "/states/1");
}

// Connections that send nothing, or stop half-way through their headers, are closed after the idle timeout (2 s
// in the test configuration); the daemon keeps serving.
TEST(DaemonIntegration, SilentConnectionsAreClosedByTheTimeout) {
  Daemon d;
  for (const std::string& partial : {std::string(), std::string("GET /healthz HTTP/1.1\r\nHost: x\r\n")}) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(d.process().port());
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    if (!partial.empty()) {
      ASSERT_EQ(send(fd, partial.data(), partial.size(), 0), static_cast<ssize_t>(partial.size()));
    }
    timeval tv{20, 0};  // far above the 2 s timeout: a recv that returns at all shows the server closed
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    char buf[64];
    EXPECT_EQ(recv(fd, buf, sizeof buf, 0), 0) << "the server did not close the idle connection";
    close(fd);
  }
  EXPECT_EQ(d.op().get("/healthz").status, 200);
}

// Durability: ingest in a loop and kill -9 the daemon at random moments (seeded), 20 times; every state vector
// that was answered 2xx must be in the database afterwards (WAL + synchronous=FULL, commit before answering).
TEST(DaemonIntegration, KillNineLosesNoAcknowledgedStateVector) {
  Daemon d;
  {
    HttpClient op = d.op();
    post_json(op, "/api/v1/fleets", {{"name", "crash"}, {"method", "phasing"}}, 201);
    for (const char* s : {"c0", "c1", "c2", "c3"}) put_json(op, std::string("/api/v1/fleets/crash/satellites/") + s, kSatellite, 201);
  }
  std::mt19937_64 rng(20240301);  // seed logged by the assertion messages below
  std::uniform_int_distribution<int> pause_ms(20, 250);
  const astro::Epoch base = utc_now() - 20.0 * 86400.0;
  std::int64_t next = 0;                                  // epoch counter: state k is at base + k s
  std::vector<std::pair<std::string, std::int64_t>> acknowledged;  // (satellite, k) answered 2xx
  constexpr int kKills = 20;
  constexpr int kBatch = 25;
  int batches_acked = 0;
  std::atomic<int> unanswered{0};
  for (int round = 0; round < kKills; ++round) {
    if (round > 0) d.process().start();
    std::atomic<bool> stop{false};
    std::mutex mutex;
    std::thread poster([&] {
      HttpClient c = d.op();
      while (!stop) {
        json states = json::array();
        std::vector<std::pair<std::string, std::int64_t>> batch;
        std::int64_t first = 0;
        {
          std::lock_guard lock(mutex);
          first = next;
          next += kBatch;
        }
        for (std::int64_t k = first; k < first + kBatch; ++k) {
          std::string sat = "c";
          sat += std::to_string(k % 4);  // (appended: GCC 12 -Wrestrict false positive on "c" + string)
          states.push_back({{"satellite", sat},
                            {"epoch", (base + static_cast<double>(k)).to_iso8601_utc(3)},
                            {"r_km", {6878.137, 0.0, 0.0}},
                            {"v_km_s", {0.0, 1.0, 7.54}}});
          batch.emplace_back(sat, k);
        }
        try {
          const HttpResult r = c.request("POST", "/api/v1/ephemerides",
                                         json{{"fleet", "crash"}, {"frame", "GCRF"}, {"states", states}}.dump());
          if (r.status / 100 == 2) {
            std::lock_guard lock(mutex);
            acknowledged.insert(acknowledged.end(), batch.begin(), batch.end());
            ++batches_acked;
          }
        } catch (const client::TransportError&) {
          ++unanswered;  // sent, then the daemon was gone: not acknowledged (it may or may not have committed)
          return;
        }
      }
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms(rng)));
    d.process().kill9();
    stop = true;
    poster.join();
  }
  ASSERT_GT(batches_acked, kKills) << "too few acknowledged batches to show anything";
  RecordProperty("acknowledged_state_vectors", static_cast<int>(acknowledged.size()));
  RecordProperty("requests_cut_by_kill", unanswered.load());
  // Independent path: read the database file directly, not through the daemon.
  {
    storage::Database db(d.db(), storage::OpenOptions{true, 10000});
    std::set<std::pair<std::string, std::string>> stored;
    auto s = db.prepare(
        "SELECT s.name, v.epoch_utc FROM state_vectors v JOIN satellites s ON s.id = v.satellite_id");
    while (s.step()) stored.emplace(s.column_text(0), s.column_text(1));
    std::size_t missing = 0;
    for (const auto& [sat, k] : acknowledged) {
      // The epoch as posted (ms text), read back as the daemon stores it (us text).
      const std::string posted = (base + static_cast<double>(k)).to_iso8601_utc(3);
      if (stored.count({sat, astro::Epoch::parse_iso8601(posted).to_iso8601_utc(6)}) == 0) ++missing;
    }
    EXPECT_EQ(missing, 0u) << "of " << acknowledged.size() << " acknowledged state vectors (seed 20240301)";
  }
  // And through the API after a last restart.
  d.process().start();
  HttpClient op = d.op();
  std::int64_t served = 0;
  for (const char* s : {"c0", "c1", "c2", "c3"}) {
    served += body_json(op.get(std::string("/api/v1/fleets/crash/satellites/") + s))["od"]["state_vectors"].get<std::int64_t>();
  }
  EXPECT_GE(served, static_cast<std::int64_t>(acknowledged.size()));
}

// The crash of the real daemon: a request nesting ~52 000 levels (~105 kB) in a fleet's settings, a shape's panels
// or a maneuver's options killed dragfleetd with SIGSEGV (the recursive dump of what it had parsed overflowed the
// stack). Each is now a 400 json_too_deep, read and refused by the one strict reader; the daemon keeps serving and
// stops cleanly (exit 0, not a signal).
TEST(DaemonIntegration, DeeplyNestedJsonIsRefusedAndTheDaemonLives) {
  Daemon d;
  HttpClient op = d.op();
  post_json(op, "/api/v1/fleets", {{"name", "demo"}, {"method", "lqr"}}, 201);
  put_json(op, "/api/v1/fleets/demo/satellites/s1", kSatellite, 201);
  put_json(op, "/api/v1/fleets/demo/satellites/s2", kSatellite, 201);
  auto nested = [](std::size_t levels, const std::string& open, const std::string& inner, const std::string& close) {
    std::string t;
    for (std::size_t k = 0; k < levels; ++k) t += open;
    t += inner;
    for (std::size_t k = 0; k < levels; ++k) t += close;
    return t;
  };
  const std::string deep = nested(52000, "{\"a\":", "1", "}");
  const std::string formation = R"({"rho_m":1,"alpha0_deg":0,"rho_z_m":0,"beta0_deg":0,"d_m":0,"v_d_m_s":0})";
  struct Probe {
    std::string name, method, target, body;
  };
  const std::vector<Probe> probes = {
      {"settings of a new fleet", "POST", "/api/v1/fleets", R"({"name":"deep","method":"lqr","settings":)" + deep + "}"},
      {"settings by PATCH", "PATCH", "/api/v1/fleets/demo", R"({"settings":)" + deep + "}"},
      {"a shape's panels", "PUT", "/api/v1/fleets/demo/satellites/s3",
       R"({"mass_kg":5,"shape":{"panels":)" + nested(52000, "[", "{}", "]") + "}}"},
      {"a maneuver's options", "POST", "/api/v1/maneuvers",
       R"({"fleet":"demo","chief":"s1","deputy":"s2","start":"2030-01-01T00:00:00Z","initial":)" + formation +
           ",\"final\":" + formation + ",\"options\":" + deep + "}"},
      // Deeper still, within the 1 MiB body limit of the test configuration: 400 000 levels overflow even the
      // 8 MiB stack of a release build in the recursive checks.
      {"a shape's panels, 400 000 levels", "PUT", "/api/v1/fleets/demo/satellites/s4",
       R"({"mass_kg":5,"shape":{"panels":)" + nested(400000, "[", "1", "]") + "}}"},
  };
  for (const Probe& p : probes) {
    ASSERT_GT(p.body.size(), 100000u) << p.name;
    const std::string before = database_checksum(d.db());
    const HttpResult r = op.request(p.method, p.target, p.body);
    EXPECT_EQ(r.status, 400) << p.name << ": " << r.body.substr(0, 300);
    EXPECT_EQ(body_json(r)["error"]["code"], "json_too_deep") << p.name << ": " << r.body.substr(0, 300);
    EXPECT_EQ(database_checksum(d.db()), before) << p.name << " changed the database";
    ASSERT_EQ(op.get("/healthz").status, 200) << "dragfleetd died on " << p.name << "; see " << d.dir().path()
                                              << "/daemon.log";
  }
  const HttpResult od = op.request("POST", "/api/v1/ephemerides",
                                   R"({"frame":"GCRF","states":)" + nested(52000, "[", "1", "]") + "}");
  EXPECT_GE(od.status, 400) << od.body.substr(0, 300);
  EXPECT_LT(od.status, 500) << od.body.substr(0, 300);
  EXPECT_EQ(op.get("/healthz").status, 200);
  EXPECT_TRUE(body_json(op.get("/api/v1/fleets/demo"))["settings"].empty());
  EXPECT_EQ(d.process().stop(), 0) << "dragfleetd did not exit cleanly";
}

}  // namespace
