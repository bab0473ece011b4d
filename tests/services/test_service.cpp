// The service's pure request -> response handler, in process (no sockets): authentication and roles, routing,
// strict JSON bodies, OD ingest resolution, the scheduler, job recovery after a restart; plus the pieces it is made
// of (SHA-256, router, configuration, metrics). Real SQLite files in a temporary directory, a fixed clock.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <thread>

#include "services/daemon/auth.hpp"
#include "services/daemon/config.hpp"
#include "services/daemon/metrics.hpp"
#include "services/daemon/phasing_cycle_runner.hpp"
#include "services/daemon/router.hpp"
#include "services/daemon/service.hpp"
#include "services/daemon/test_double_runners.hpp"
#include "storage/epoch_codec.hpp"
#include "tests/services/in_process_service.hpp"
#include "storage/job_repository.hpp"
#include "storage/migrations.hpp"
#include "storage/token_repository.hpp"
#include "storage/transaction.hpp"

namespace {

using namespace dragfleet;
using namespace dragfleet::service;
using nlohmann::json;
namespace fs = std::filesystem;

class ServiceTest : public dragfleet::service::testing::InProcessServiceTest {
 protected:
  void SetUp() override {
    create_database("dragfleet_service_");
    operator_ = add_token("operator");
    uploader_ = add_token("uploader");
    viewer_ = add_token("viewer");
    make_service();
  }
  void make_fleet(const std::string& name, const std::string& cycle_utc = "12:00:00") {
    call_json("POST", "/api/v1/fleets", {{"name", name}, {"method", "phasing"}, {"cycle_utc", cycle_utc}}, 201);
    for (const char* s : {"a", "b"}) {
      call_json("PUT", "/api/v1/fleets/" + name + "/satellites/" + s,
                {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 15.0}}, 201);
    }
  }
  json states(const std::string& fleet, const std::string& epoch) {
    return {{"fleet", fleet},
            {"frame", "GCRF"},
            {"states",
             {{{"satellite", "a"}, {"epoch", epoch}, {"r_km", {6878.137, 0, 0}}, {"v_km_s", {0, 1.0, 7.54}}},
              {{"satellite", "b"}, {"epoch", epoch}, {"r_km", {6878.0, 40.0, 0}}, {"v_km_s", {-0.04, 1.0, 7.54}}}}}};
  }

  // The service restarted on the same database with the real phasing runner (the bundled CSSI file), no scheduler.
  void restart_with_the_real_phasing_runner() {
    service_.reset();
    RunnerRegistry registry;
    registry.set_cycle_runner("phasing", std::make_shared<PhasingCycleRunner>(std::string(DRAGFLEET_DATA_DIR) +
                                                                              "/spaceweather/SpaceWeather-All-v1.2.txt"));
    DaemonConfig config;
    config.scheduler_enabled = false;
    config.db_path = db_path_;
    service_ = std::make_unique<Service>(config, pool_, clock_, registry);
    service_->start();
  }

  std::string uploader_, viewer_;
};

// FIPS 180-2 Appendix B.1: SHA-256("abc").
TEST(Auth, Sha256KnownAnswer) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  const std::string t1 = generate_token();
  EXPECT_EQ(t1.size(), 68u);
  EXPECT_NE(t1, generate_token());
}

TEST(Auth, BearerHeaderAndRoles) {
  HttpRequest r;
  r.headers["authorization"] = "bearer   abc ";
  EXPECT_EQ(bearer_token(r).value_or(""), "abc");
  r.headers["authorization"] = "Basic abc";
  EXPECT_FALSE(bearer_token(r).has_value());
  EXPECT_TRUE(role_allows(Role::kViewer, Access::kRead));
  EXPECT_FALSE(role_allows(Role::kViewer, Access::kAck));
  EXPECT_TRUE(role_allows(Role::kUploader, Access::kAck));
  EXPECT_FALSE(role_allows(Role::kUploader, Access::kOperate));
  EXPECT_TRUE(role_allows(Role::kOperator, Access::kOperate));
}

TEST(Router, PatternsMethodsAndDecoding) {
  Router router;
  router.add("GET", "/a/{x}/b", Access::kRead, [](RequestContext&) { return HttpResponse{}; });
  router.add("PUT", "/a/{x}/b", Access::kRead, [](RequestContext&) { return HttpResponse{}; });
  auto m = router.match("GET", "/a/42/b");
  ASSERT_NE(m.route, nullptr);
  EXPECT_EQ(m.params.at("x"), "42");
  m = router.match("DELETE", "/a/42/b");
  EXPECT_EQ(m.route, nullptr);
  EXPECT_EQ(m.allowed, (std::vector<std::string>{"GET", "PUT"}));
  EXPECT_TRUE(router.match("GET", "/a/42").allowed.empty());
  std::string path;
  std::map<std::string, std::string> query;
  ASSERT_TRUE(split_target("/a/sat%2D1/b?from=2024-03-01T00%3A00%3A00Z&x=a+b", path, query));
  EXPECT_EQ(path, "/a/sat-1/b");
  EXPECT_EQ(query.at("from"), "2024-03-01T00:00:00Z");
  EXPECT_EQ(query.at("x"), "a b");
  EXPECT_FALSE(split_target("/a/%zz", path, query));
  EXPECT_FALSE(split_target("/a/%2", path, query));
}

TEST(Config, ExampleFileParsesAndTyposAreRefused) {
  const DaemonConfig c = load_config_file(std::string(DRAGFLEET_SOURCE_DIR) + "/deploy/dragfleetd.example.toml");
  EXPECT_EQ(c.listen_host, "127.0.0.1");
  EXPECT_EQ(c.listen_port, 8080);
  EXPECT_EQ(c.db_path, "./var/dragfleet.db");
  const auto tmp = fs::temp_directory_path() / "dragfleetd_bad.toml";
  {
    std::ofstream out(tmp);
    out << "[server]\nlisten = \"127.0.0.1:8080\"\nbody_limit = 5\n";
  }
  try {
    load_config_file(tmp.string());
    FAIL() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("body_limit"), std::string::npos) << e.what();
  }
  {
    std::ofstream out(tmp);
    out << "[server]\nlisten = \"127.0.0.1:99999\"\n";
  }
  EXPECT_THROW(load_config_file(tmp.string()), ConfigError);
  fs::remove(tmp);
  DaemonConfig d;
  apply_listen(d, "[::1]:0");
  EXPECT_EQ(d.listen_host, "::1");
  EXPECT_EQ(d.listen_port, 0);
}

TEST(Metrics, PrometheusTextFormat) {
  Metrics m;
  m.observe_request("/x", "GET", 200, 0.003);
  m.observe_request("/x", "GET", 200, 0.2);
  m.observe_cycle("f\"1", "succeeded", 2.0);
  const std::string text = m.render();
  EXPECT_NE(text.find("dragfleet_http_requests_total{route=\"/x\",method=\"GET\",status=\"200\"} 2"), std::string::npos);
  // Cumulative buckets: 0.003 s is in le=0.005 and above; 0.2 s from le=0.25 on.
  EXPECT_NE(text.find("dragfleet_http_request_duration_seconds_bucket{route=\"/x\",le=\"0.005\"} 1"), std::string::npos);
  EXPECT_NE(text.find("dragfleet_http_request_duration_seconds_bucket{route=\"/x\",le=\"0.25\"} 2"), std::string::npos);
  EXPECT_NE(text.find("dragfleet_http_request_duration_seconds_bucket{route=\"/x\",le=\"+Inf\"} 2"), std::string::npos);
  EXPECT_NE(text.find("fleet=\"f\\\"1\""), std::string::npos);  // label escaping
}

TEST_F(ServiceTest, TokensAndRoles) {
  EXPECT_EQ(call("GET", "/healthz", "", "-").status, 200);
  EXPECT_EQ(call("GET", "/metrics", "", "-").status, 200);
  EXPECT_EQ(call("GET", "/api/v1/openapi.json", "", "-").status, 200);
  EXPECT_EQ(call("GET", "/api/v1/fleets", "", "-").status, 401);
  EXPECT_EQ(call("GET", "/api/v1/fleets", "", "dft_unknown").status, 401);
  EXPECT_EQ(call("GET", "/api/v1/fleets", "", viewer_).status, 200);
  const std::string fleet = R"({"name":"f","method":"phasing"})";
  EXPECT_EQ(call("POST", "/api/v1/fleets", fleet, viewer_).status, 403);
  EXPECT_EQ(call("POST", "/api/v1/fleets", fleet, uploader_).status, 403);
  EXPECT_EQ(call("POST", "/api/v1/fleets", fleet, operator_).status, 201);
  // A revoked token stops working at once.
  {
    auto lease = pool_->acquire();
    storage::TokenRepository tokens(lease.db());
    const auto rec = tokens.find_active_by_hash(sha256_hex(viewer_));
    ASSERT_TRUE(rec.has_value());
    tokens.revoke(rec->id, "now");
  }
  EXPECT_EQ(call("GET", "/api/v1/fleets", "", viewer_).status, 401);
}

// docs/openapi.json documents exactly the routes the service serves (the document is also what
// /api/v1/openapi.json returns).
TEST_F(ServiceTest, OpenApiDocumentListsEveryRoute) {
  const json doc = json::parse(call("GET", "/api/v1/openapi.json", "", "-").body);
  EXPECT_EQ(doc["openapi"], "3.0.3");
  std::set<std::string> served;
  for (const auto& r : service_->router().routes()) {
    std::string method = r.method;
    for (char& c : method) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    served.insert(method + " " + r.pattern);
    EXPECT_TRUE(doc["paths"].contains(r.pattern) && doc["paths"][r.pattern].contains(method))
        << r.method << " " << r.pattern << " is served but not documented";
  }
  for (auto p = doc["paths"].begin(); p != doc["paths"].end(); ++p) {
    for (auto m = p.value().begin(); m != p.value().end(); ++m) {
      EXPECT_EQ(served.count(m.key() + " " + p.key()), 1u) << m.key() << " " << p.key() << " is documented but not served";
    }
  }
}

TEST_F(ServiceTest, RoutingAndErrorShape) {
  HttpResponse r = call("DELETE", "/api/v1/fleets");
  EXPECT_EQ(r.status, 405);
  ASSERT_FALSE(r.headers.empty());
  EXPECT_EQ(r.headers[0].first, "Allow");
  EXPECT_EQ(r.headers[0].second, "GET, POST");
  r = call("GET", "/api/v1/fleets/none");
  EXPECT_EQ(r.status, 404);
  const json e = json::parse(r.body);
  EXPECT_EQ(e["error"]["code"], "not_found");
  EXPECT_TRUE(e["error"]["details"].is_object());
  r = call("POST", "/api/v1/fleets", R"({"name":"bad name!","method":"phasing"})");
  EXPECT_EQ(r.status, 422);
  EXPECT_EQ(json::parse(r.body)["error"]["details"]["field"], "/name");
  r = call("POST", "/api/v1/fleets", R"({"name":"f","method":"phasing","cycle_utc":"25:00"})");
  EXPECT_EQ(json::parse(r.body)["error"]["details"]["field"], "/cycle_utc");
  r = call("POST", "/api/v1/fleets", R"(["not","an","object"])");
  EXPECT_EQ(r.status, 422);
}

TEST_F(ServiceTest, OemObjectsResolveBySatelliteMappingOrFleet) {
  make_fleet("f1");
  make_fleet("f2");
  // "a" exists in both fleets: without a fleet the name is ambiguous.
  const std::string epoch = "2024-03-01T10:00:00.000Z";
  json doc = states("f1", epoch);
  doc.erase("fleet");
  HttpResponse r = call("POST", "/api/v1/ephemerides", doc.dump());
  EXPECT_EQ(r.status, 422);
  EXPECT_NE(r.body.find("several fleets"), std::string::npos) << r.body;
  r = call("POST", "/api/v1/ephemerides?fleet=f2", doc.dump());
  EXPECT_EQ(r.status, 201) << r.body;
  EXPECT_EQ(json::parse(r.body)["segments"][0]["fleet"], "f2");
  // A mapping by OEM OBJECT_ID wins over names.
  call_json("PUT", "/api/v1/fleets/f1/satellites/a",
            {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 15.0}, {"oem_object_id", "2024-009Z"}}, 200);
  const std::string oem =
      "CCSDS_OEM_VERS = 2.0\nCREATION_DATE = 2024-03-01T00:00:00\nORIGINATOR = T\nMETA_START\n"
      "OBJECT_NAME = SOMETHING ELSE\nOBJECT_ID = 2024-009Z\nCENTER_NAME = EARTH\nREF_FRAME = GCRF\n"
      "TIME_SYSTEM = UTC\nSTART_TIME = 2024-03-01T09:00:00\nSTOP_TIME = 2024-03-01T09:00:00\nMETA_STOP\n"
      "2024-03-01T09:00:00 6878.137 0 0 0 1.0 7.54\n";
  r = call("POST", "/api/v1/ephemerides", oem, "", "text/plain");
  ASSERT_EQ(r.status, 201) << r.body;
  EXPECT_EQ(json::parse(r.body)["segments"][0]["satellite"], "a");
  EXPECT_EQ(json::parse(r.body)["segments"][0]["fleet"], "f1");
}

TEST_F(ServiceTest, SchedulerRunsEachFleetsDailyCycleOnce) {
  make_fleet("f", "12:00:00");
  call_json("POST", "/api/v1/ephemerides", states("f", "2024-03-01T10:30:00.000Z"), 201);
  EXPECT_EQ(service_->scheduler().tick(), 0);  // 11:00: not yet
  clock_->set(astro::Epoch::from_utc(2024, 3, 1, 12, 0, 30.0));
  EXPECT_EQ(service_->scheduler().tick(), 1);
  EXPECT_EQ(service_->scheduler().tick(), 0);  // once a day
  const json jobs = json::parse(call("GET", "/api/v1/jobs").body);
  ASSERT_EQ(jobs["jobs"].size(), 1u);
  const json job = wait_job(jobs["jobs"][0]["id"].get<std::int64_t>());
  EXPECT_EQ(job["status"], "succeeded") << job.dump();
  EXPECT_EQ(job["request"]["trigger"], "schedule");
  EXPECT_EQ(job["request"]["cycle_epoch"], "2024-03-01T12:00:00.000Z");  // the configured time, not the tick's
  // A restart does not repeat today's cycle; the next day runs again.
  make_service();
  EXPECT_EQ(service_->scheduler().tick(), 0);
  clock_->set(astro::Epoch::from_utc(2024, 3, 2, 12, 5, 0.0));
  call_json("POST", "/api/v1/ephemerides", states("f", "2024-03-02T11:00:00.000Z"), 201);
  EXPECT_EQ(service_->scheduler().tick(), 1);
}

TEST_F(ServiceTest, FleetCreatedAfterItsCycleTimeWaitsForTheNextDay) {
  clock_->set(astro::Epoch::from_utc(2024, 3, 1, 15, 0, 0.0));
  make_fleet("late", "12:00:00");
  EXPECT_EQ(service_->scheduler().tick(), 0);
}

TEST_F(ServiceTest, CycleWithoutOdForAnySatelliteIsRefusedAndRecorded) {
  make_fleet("f");
  const json submitted = call_json("POST", "/api/v1/fleets/f/cycles", json::object(), 202);
  const json job = wait_job(submitted["job_id"].get<std::int64_t>());
  EXPECT_EQ(job["status"], "failed");
  EXPECT_NE(job["error"].get<std::string>().find("no satellite of the fleet has OD"), std::string::npos);
  const json runs = json::parse(call("GET", "/api/v1/fleets/f/cycles").body);
  ASSERT_EQ(runs["cycles"].size(), 1u);
  EXPECT_EQ(runs["cycles"][0]["status"], "refused");
  EXPECT_EQ(json::parse(call("GET", "/api/v1/fleets/f/phasing-time").body)["error"]["code"], "no_plan");
}

TEST_F(ServiceTest, CyclesAreRefusedWithoutARunnerAndNotDuplicated) {
  make_service(false);
  make_fleet("f");
  const HttpResponse r = call("POST", "/api/v1/fleets/f/cycles", "{}");
  EXPECT_EQ(r.status, 501);
  EXPECT_EQ(json::parse(r.body)["error"]["code"], "not_implemented");
  EXPECT_EQ(call("POST", "/api/v1/maneuvers",
                 json{{"fleet", "f"}, {"chief", "a"}, {"deputy", "b"}, {"start", "2024-03-01T12:00:00Z"},
                      {"initial", {{"rho_m", 1}, {"alpha0_deg", 0}, {"rho_z_m", 0}, {"beta0_deg", 0}, {"d_m", 0}, {"v_d_m_s", 0}}},
                      {"final", {{"rho_m", 1}, {"alpha0_deg", 0}, {"rho_z_m", 0}, {"beta0_deg", 0}, {"d_m", 0}, {"v_d_m_s", 0}}}}
                     .dump())
                .status,
            501);
  // No job row was written.
  auto lease = pool_->acquire();
  EXPECT_EQ(lease->scalar_int64("SELECT COUNT(*) FROM jobs"), 0);
}

TEST_F(ServiceTest, JobsOfAStoppedDaemonAreRecovered) {
  make_fleet("f");
  call_json("POST", "/api/v1/ephemerides", states("f", "2024-03-01T10:30:00.000Z"), 201);
  service_.reset();  // "the daemon stops"
  // Rows as a killed daemon leaves them: one job was running, one still queued.
  std::int64_t running = 0, queued = 0;
  {
    auto lease = pool_->acquire();
    storage::JobRepository jobs(lease.db());
    storage::JobRecord j;
    j.kind = "cycle";
    j.fleet_id = lease->scalar_int64("SELECT id FROM fleets WHERE name = 'f'");
    j.status = "running";
    j.created_at = "2024-03-01T10:59:00.000Z";
    j.request_json = json{{"fleet", "f"}, {"cycle_epoch_tai_ns", storage::to_tai_ns(clock_->now())}, {"trigger", "manual"}}.dump();
    running = jobs.insert(j);
    j.status = "queued";
    queued = jobs.insert(j);
  }
  make_service();
  const json a = wait_job(running);
  const json b = wait_job(queued);
  EXPECT_EQ(a["status"], "failed");
  EXPECT_NE(a["error"].get<std::string>().find("interrupted"), std::string::npos);
  EXPECT_EQ(b["status"], "succeeded") << b.dump();
}

TEST_F(ServiceTest, AckValidatesCommandsAgainstThePlanAndSatellite) {
  make_fleet("f");
  call_json("POST", "/api/v1/ephemerides", states("f", "2024-03-01T10:30:00.000Z"), 201);
  const json job = wait_job(call_json("POST", "/api/v1/fleets/f/cycles", json::object(), 202)["job_id"].get<std::int64_t>());
  ASSERT_EQ(job["status"], "succeeded");
  const json commands = json::parse(call("GET", "/api/v1/fleets/f/commands?satellite=b", "", viewer_).body);
  ASSERT_EQ(commands["commands"].size(), 4u);
  const std::int64_t id = commands["commands"][0]["id"].get<std::int64_t>();
  HttpResponse r = call("POST", "/api/v1/fleets/f/commands/1/ack",
                        json{{"satellite", "a"}, {"command_ids", {id}}}.dump(), uploader_);
  EXPECT_EQ(r.status, 422);  // the command is b's, not a's
  EXPECT_EQ(json::parse(r.body)["error"]["details"]["command_ids"][0], id);
  r = call("POST", "/api/v1/fleets/f/commands/1/ack", json{{"satellite", "b"}, {"command_ids", {id}}}.dump(), uploader_);
  EXPECT_EQ(r.status, 201) << r.body;
  const json after = json::parse(call("GET", "/api/v1/fleets/f/commands?satellite=b").body);
  EXPECT_FALSE(after["commands"][0]["acknowledged_at"].is_null());
  EXPECT_TRUE(after["commands"][1]["acknowledged_at"].is_null());
}

}  // namespace

// A fleet's settings are its controller's options, read by the one codec: an unknown, mistyped or misplaced key
// is a 422 naming it (JSON pointer), on POST and on PATCH, and nothing is stored; a valid change is stored.
TEST_F(ServiceTest, FleetSettingsAreTheControllersOptionsAndUnknownKeysAreRefused) {
  const json refused = call_json("POST", "/api/v1/fleets",
                                 {{"name", "f"}, {"method", "phasing"}, {"settings", {{"horizon_dayz", 100}}}}, 422);
  EXPECT_EQ(refused["error"]["details"]["field"], "/settings/horizon_dayz") << refused.dump();
  EXPECT_NE(refused["error"]["message"].get<std::string>().find("horizon_dayz"), std::string::npos) << refused.dump();
  call_json("GET", "/api/v1/fleets/f", json(), 404);
  call_json("POST", "/api/v1/fleets",
            {{"name", "f"}, {"method", "phasing"}, {"settings", {{"horizon_days", 100}, {"planner", "switching_feedback"}}}},
            201);
  const json mistyped = call_json("PATCH", "/api/v1/fleets/f", {{"settings", {{"horizon_days", "100"}}}}, 422);
  EXPECT_EQ(mistyped["error"]["details"]["field"], "/settings/horizon_days") << mistyped.dump();
  const json misplaced =
      call_json("PATCH", "/api/v1/fleets/f", {{"settings", {{"planner", "annealed_windows"}, {"reference_duty", 0.2}}}}, 422);
  EXPECT_EQ(misplaced["error"]["details"]["field"], "/settings/reference_duty") << misplaced.dump();
  EXPECT_EQ(call_json("GET", "/api/v1/fleets/f", json(), 200)["settings"]["planner"], "switching_feedback");
  call_json("PATCH", "/api/v1/fleets/f", {{"settings", {{"horizon_days", 150}}}}, 200);
  EXPECT_EQ(call_json("GET", "/api/v1/fleets/f", json(), 200)["settings"]["horizon_days"], 150);
}

#include "storage/maneuver_repository.hpp"
#include "storage/state_vector_repository.hpp"

namespace {

// `levels` times `open`, then `inner`, then `levels` times `close`.
std::string nested_text(std::size_t levels, const std::string& open, const std::string& inner,
                        const std::string& close) {
  std::string t;
  t.reserve(levels * (open.size() + close.size()) + inner.size());
  for (std::size_t k = 0; k < levels; ++k) t += open;
  t += inner;
  for (std::size_t k = 0; k < levels; ++k) t += close;
  return t;
}

const char* kFormation = R"({"rho_m":1,"alpha0_deg":0,"rho_z_m":0,"beta0_deg":0,"d_m":0,"v_d_m_s":0})";

}  // namespace

// The crash: a request nesting ~52 000 levels (~105 kB) in a fleet's settings, a shape's panels or a maneuver's
// options was parsed, then its recursive dump overflowed the stack (SIGSEGV). Every JSON entry point now refuses
// nesting deeper than 64 levels while it reads, with a 400 json_too_deep naming where; nothing is stored and the
// service goes on serving.
TEST_F(ServiceTest, DeeplyNestedBodiesAreRefusedAtEveryJsonEntryPoint) {
  make_fleet("f");
  call_json("POST", "/api/v1/ephemerides", states("f", "2024-03-01T10:30:00.000Z"), 201);
  const std::string deep = nested_text(52000, "{\"a\":", "1", "}");
  ASSERT_GT(deep.size(), 100000u);
  struct Probe {
    std::string method, target, body;
  };
  const std::vector<Probe> probes = {
      {"POST", "/api/v1/fleets", R"({"name":"g","method":"phasing","settings":)" + deep + "}"},
      {"POST", "/api/v1/fleets", R"({"name":"g","method":"lqr","settings":)" + deep + "}"},  // stored as given
      {"PATCH", "/api/v1/fleets/f", R"({"settings":)" + deep + "}"},
      {"PUT", "/api/v1/fleets/f/satellites/c",
       R"({"mass_kg":5,"bc_low_kg_m2":50,"bc_high_kg_m2":15,"shape":{"panels":)" +
           nested_text(52000, "[", "{}", "]") + "}}"},
      {"POST", "/api/v1/maneuvers",
       std::string(R"({"fleet":"f","chief":"a","deputy":"b","start":"2024-03-01T12:00:00Z","initial":)") + kFormation +
           ",\"final\":" + kFormation + ",\"options\":" + deep + "}"},
      {"POST", "/api/v1/fleets/f/cycles", R"({"x":)" + deep + "}"},
      {"PUT", "/api/v1/fleets/f/slots", R"({"kind":"custom","angles_deg":)" + nested_text(52000, "[", "1", "]") + "}"},
  };
  for (const auto& p : probes) {
    const HttpResponse r = call(p.method, p.target, p.body);
    EXPECT_EQ(r.status, 400) << p.method << " " << p.target << ": " << r.body.substr(0, 300);
    const json e = json::parse(r.body);
    EXPECT_EQ(e["error"]["code"], "json_too_deep") << p.method << " " << p.target;
    EXPECT_NE(e["error"]["message"].get<std::string>().find("deeper than 64 levels"), std::string::npos);
    EXPECT_EQ(e["error"]["details"]["max_depth"], 64);
  }
  // The OD ingest reads through the same reader (its document has a fixed shape: refused at the first level
  // that does not fit it).
  for (const std::string& body : {R"({"frame":"GCRF","states":)" + nested_text(52000, "[", "1", "]") + "}",
                                  R"({"fleet":)" + deep + "}"}) {
    const HttpResponse r = call("POST", "/api/v1/ephemerides", body);
    EXPECT_GE(r.status, 400) << r.body.substr(0, 300);
    EXPECT_LT(r.status, 500) << r.body.substr(0, 300);
  }
  // Nothing was stored, the service serves on, and a document within the limit is read (and judged on its keys).
  EXPECT_EQ(call("GET", "/healthz", "", "-").status, 200);
  const json fleet = call_json("GET", "/api/v1/fleets/f", json(), 200);
  EXPECT_TRUE(fleet["settings"].empty()) << fleet["settings"].dump();
  call_json("GET", "/api/v1/fleets/g", json(), 404);
  EXPECT_EQ(call_json("GET", "/api/v1/fleets/f/satellites", json(), 200)["satellites"].size(), 2u);
  auto lease = pool_->acquire();
  EXPECT_EQ(lease->scalar_int64("SELECT COUNT(*) FROM jobs"), 0);
  const json within = call_json("PATCH", "/api/v1/fleets/f", json::parse(R"({"settings":)" +
                                                                          nested_text(60, "{\"a\":", "1", "}") + "}"),
                                422);
  EXPECT_EQ(within["error"]["details"]["field"], "/settings/a") << within.dump();
}

// A key given twice in one object is refused (it used to take the last value silently), with its JSON pointer,
// in request bodies and in OD documents alike.
TEST_F(ServiceTest, DuplicateJsonKeysAreRefused) {
  HttpResponse r = call("POST", "/api/v1/fleets", R"({"name":"f","method":"phasing","name":"g"})");
  EXPECT_EQ(r.status, 422) << r.body;
  json e = json::parse(r.body);
  EXPECT_EQ(e["error"]["code"], "duplicate_key");
  EXPECT_EQ(e["error"]["details"]["field"], "/name");
  call_json("GET", "/api/v1/fleets/g", json(), 404);
  call_json("GET", "/api/v1/fleets/f", json(), 404);
  make_fleet("f");
  r = call("PATCH", "/api/v1/fleets/f", R"({"settings":{"horizon_days":100,"horizon_days":150}})");
  EXPECT_EQ(r.status, 422) << r.body;
  EXPECT_EQ(json::parse(r.body)["error"]["details"]["field"], "/settings/horizon_days");
  EXPECT_TRUE(call_json("GET", "/api/v1/fleets/f", json(), 200)["settings"].empty());
  r = call("POST", "/api/v1/ephemerides",
           R"({"fleet":"f","frame":"GCRF","states":[{"satellite":"a","epoch":"2024-03-01T10:00:00Z",)"
           R"("r_km":[6878.137,0,0],"v_km_s":[0,1.0,7.54],"v_km_s":[0,0,0]}]})");
  EXPECT_EQ(r.status, 422) << r.body;
  e = json::parse(r.body);
  EXPECT_EQ(e["error"]["code"], "invalid_state_vectors");
  EXPECT_EQ(e["error"]["details"]["pointer"], "/states/0/v_km_s");
  EXPECT_EQ(call_json("GET", "/api/v1/fleets/f/satellites/a", json(), 200)["od"]["state_vectors"], 0);
}

// Errors about the JSON text are in the service's words, with where; the library's exception text
// ("[json.exception.parse_error.101] ...") never reaches a client.
TEST_F(ServiceTest, JsonErrorsCarryNoLibraryText) {
  make_fleet("f");
  struct Probe {
    std::string method, target, body;
    int status;
    std::string code;
  };
  const std::vector<Probe> probes = {
      {"POST", "/api/v1/fleets", "{\"name\": \"x\",", 400, "malformed_json"},
      {"POST", "/api/v1/fleets", "{\"name\": \"x\"}}", 400, "malformed_json"},
      {"PATCH", "/api/v1/fleets/f", "{\"settings\": {\"horizon_days\": 1e999}}", 422, "invalid_field"},
      {"PUT", "/api/v1/fleets/f/satellites/a", "{\"mass_kg\": tru}", 400, "malformed_json"},
      {"POST", "/api/v1/ephemerides", "{\"states\": [ {", 400, "malformed_json"},
      {"POST", "/api/v1/ephemerides", "{\"states\": [NaN]}", 400, "malformed_json"},
      {"POST", "/api/v1/ephemerides",
       R"({"frame":"GCRF","states":[{"satellite":"a","epoch":"2024-03-01T10:00:00Z","r_km":[1e999,0,0],"v_km_s":[0,7.6,0]}]})",
       422, "invalid_state_vectors"},
  };
  for (const auto& p : probes) {
    const HttpResponse r = call(p.method, p.target, p.body);
    EXPECT_EQ(r.status, p.status) << p.target << " " << p.body << ": " << r.body;
    const json e = json::parse(r.body);
    EXPECT_EQ(e["error"]["code"], p.code) << r.body;
    EXPECT_EQ(r.body.find("json.exception"), std::string::npos) << r.body;
    EXPECT_EQ(r.body.find("parse_error"), std::string::npos) << r.body;
    EXPECT_EQ(r.body.find("out_of_range"), std::string::npos) << r.body;
  }
  const json e = json::parse(call("POST", "/api/v1/fleets", "{\"name\": \"x\",\n \"method\": phasing}").body);
  EXPECT_EQ(e["error"]["details"]["line"], 2);
  EXPECT_EQ(e["error"]["details"]["column"], 12);  // the p of phasing
  EXPECT_NE(e["error"]["message"].get<std::string>().find("line 2, column 12"), std::string::npos) << e.dump();
  const json range = json::parse(call("PATCH", "/api/v1/fleets/f", "{\"settings\": {\"horizon_days\": 1e999}}").body);
  EXPECT_EQ(range["error"]["details"]["field"], "/settings/horizon_days") << range.dump();
}

// A state vector must be an orbiting satellite's: zero velocity, or 7.6 m/s (a km/s value under an m/s key) used to
// be accepted with 201 and then failed the next cycle of the whole fleet in the atmosphere model (perigee -15.7 km).
TEST_F(ServiceTest, StatesThatDoNotOrbitAreRefusedOnIngest) {
  make_fleet("f");
  auto doc = [](const json& v, const char* v_key) {
    return json{{"fleet", "f"},
                {"frame", "GCRF"},
                {"states", {{{"satellite", "a"}, {"epoch", "2024-03-01T10:00:00Z"}, {"r_km", {6878.137, 0, 0}}, {v_key, v}}}}};
  };
  for (const json& body : {doc({0, 0, 0}, "v_km_s"), doc({0, 7.6, 0}, "v_m_s"), doc({0, 0.0076, 0}, "v_km_s")}) {
    const json e = call_json("POST", "/api/v1/ephemerides", body, 422);
    EXPECT_EQ(e["error"]["code"], "rejected_states") << e.dump();
    EXPECT_NE(e["error"]["details"]["rejections"][0]["reason"].get<std::string>().find("perigee"), std::string::npos)
        << e.dump();
  }
  const json skipped = call_json("POST", "/api/v1/ephemerides?on_error=skip", doc({0, 0, 0}, "v_km_s"), 200);
  EXPECT_EQ(skipped["accepted"], 0);
  EXPECT_EQ(skipped["rejected"], 1);
  EXPECT_EQ(call_json("GET", "/api/v1/fleets/f/satellites/a", json(), 200)["od"]["state_vectors"], 0);
  call_json("POST", "/api/v1/ephemerides", doc({0, 1.0, 7.54}, "v_km_s"), 201);
}

// A satellite whose latest OD the cycle cannot use (not a plausible orbit: stored before ingest checked it) is left
// out with the flag unusable_od and the reason, counted in the metrics; the cycle of the others goes on.
TEST_F(ServiceTest, ACycleLeavesOutASatelliteWhoseOdIsUnusable) {
  make_fleet("f");
  call_json("PUT", "/api/v1/fleets/f/satellites/c", {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 15.0}},
            201);
  json good = states("f", "2024-03-01T10:30:00.000Z");
  good["states"].push_back({{"satellite", "c"},
                            {"epoch", "2024-03-01T10:30:00.000Z"},
                            {"r_km", {6877.0, -80.0, 0}},
                            {"v_km_s", {0.08, 1.0, 7.54}}});
  call_json("POST", "/api/v1/ephemerides", good, 201);
  {
    // b's newest state as an earlier version stored it: 7.6 m/s.
    auto lease = pool_->acquire();
    storage::Transaction tx(lease.db());
    storage::StateVectorRepository vectors(lease.db());
    storage::UploadRecord upload;
    upload.received_at = "2024-03-01T10:50:00.000Z";
    upload.format = "json";
    upload.body_sha256 = "legacy";
    const std::int64_t upload_id = vectors.insert_upload(upload);
    std::vector<storage::StateVectorRecord> bad(1);
    bad[0].satellite_id = lease->scalar_int64("SELECT id FROM satellites WHERE name = 'b'");
    const astro::Epoch t = astro::Epoch::from_utc(2024, 3, 1, 10, 45, 0.0);
    bad[0].epoch_tai_ns = storage::to_tai_ns(t);
    bad[0].epoch_utc = t.to_iso8601_utc(6);
    bad[0].r_eci_m = astro::Vec3(6878137.0, 0.0, 0.0);
    bad[0].v_eci_m_s = astro::Vec3(0.0, 7.6, 0.0);
    bad[0].source_frame = "GCRF";
    bad[0].upload_id = upload_id;
    ASSERT_EQ(vectors.insert(bad)[0], storage::InsertOutcome::kInserted);
    tx.commit();
  }
  const json job = wait_job(call_json("POST", "/api/v1/fleets/f/cycles", json::object(), 202)["job_id"].get<std::int64_t>());
  ASSERT_EQ(job["status"], "succeeded") << job.dump();
  const json& flags = job["result"]["flags"];
  ASSERT_EQ(flags.size(), 1u) << flags.dump();
  EXPECT_EQ(flags[0]["satellite"], "b");
  EXPECT_EQ(flags[0]["flag"], "unusable_od");
  EXPECT_NE(flags[0]["message"].get<std::string>().find("perigee"), std::string::npos) << flags.dump();
  // The cycle ran on a and c: b gets no commands (it stays in its safe low-drag mode).
  const json plan = call_json("GET", "/api/v1/fleets/f/plans/1", json(), 200);
  std::set<std::string> commanded;
  for (const auto& c : plan["commands"]) commanded.insert(c["satellite"].get<std::string>());
  EXPECT_EQ(commanded.count("b"), 0u) << plan.dump();
  EXPECT_EQ(commanded.count("c"), 1u) << plan.dump();
  const json runs = call_json("GET", "/api/v1/fleets/f/cycles", json(), 200);
  EXPECT_EQ(runs["cycles"][0]["details"]["flags"][0]["flag"], "unusable_od");
  const std::string metrics = call("GET", "/metrics", "", "-").body;
  EXPECT_NE(metrics.find("dragfleet_cycle_excluded_satellites_total{fleet=\"f\",flag=\"unusable_od\"} 1"),
            std::string::npos)
      << metrics;
}

// After a crash during maneuver planning the job is failed "interrupted" at start-up - and now so is its maneuver
// (it stayed "planning" for ever); a maneuver whose job was cancelled while queued is cancelled; an interrupted
// cycle gets the run record it never wrote.
TEST_F(ServiceTest, StartUpReconcilesInterruptedJobsWithTheirObjects) {
  make_fleet("f");
  call_json("POST", "/api/v1/ephemerides", states("f", "2024-03-01T10:30:00.000Z"), 201);
  service_.reset();  // "the daemon stops"
  std::int64_t planning = 0, cancelled = 0, cycle_job = 0;
  {
    auto lease = pool_->acquire();
    storage::Transaction tx(lease.db());
    storage::JobRepository jobs(lease.db());
    storage::ManeuverRepository maneuvers(lease.db());
    const std::int64_t fleet_id = lease->scalar_int64("SELECT id FROM fleets WHERE name = 'f'");
    const std::int64_t a = lease->scalar_int64("SELECT id FROM satellites WHERE name = 'a'");
    const std::int64_t b = lease->scalar_int64("SELECT id FROM satellites WHERE name = 'b'");
    auto maneuver_of = [&](const std::string& job_status) {
      storage::JobRecord j;
      j.kind = "maneuver";
      j.fleet_id = fleet_id;
      j.status = job_status;
      j.created_at = "2024-03-01T10:50:00.000Z";
      const std::int64_t job_id = jobs.insert(j);
      if (job_status == "cancelled") {
        lease->execute("UPDATE jobs SET error = 'cancelled before it started' WHERE id = " + std::to_string(job_id));
      }
      storage::ManeuverRecord m;
      m.fleet_id = fleet_id;
      m.job_id = job_id;
      m.chief_satellite_id = a;
      m.deputy_satellite_id = b;
      m.request_json = "{}";
      m.status = "planning";
      m.created_at = m.updated_at = "2024-03-01T10:50:00.000Z";
      return maneuvers.insert(m);
    };
    planning = maneuver_of("running");
    cancelled = maneuver_of("cancelled");
    storage::JobRecord c;
    c.kind = "cycle";
    c.fleet_id = fleet_id;
    c.status = "running";
    c.created_at = "2024-03-01T10:55:00.000Z";
    c.request_json = json{{"fleet", "f"},
                          {"cycle_epoch", "2024-03-01T11:00:00.000Z"},
                          {"cycle_epoch_tai_ns", storage::to_tai_ns(clock_->now())},
                          {"trigger", "schedule"}}
                         .dump();
    cycle_job = jobs.insert(c);
    tx.commit();
  }
  make_service();
  json m = call_json("GET", "/api/v1/maneuvers/" + std::to_string(planning), json(), 200);
  EXPECT_EQ(m["status"], "failed") << m.dump();
  EXPECT_EQ(m["job"]["status"], "failed");
  EXPECT_NE(m["result"]["message"].get<std::string>().find("interrupted"), std::string::npos) << m.dump();
  m = call_json("GET", "/api/v1/maneuvers/" + std::to_string(cancelled), json(), 200);
  EXPECT_EQ(m["status"], "cancelled") << m.dump();
  EXPECT_NE(m["result"]["message"].get<std::string>().find("cancelled"), std::string::npos) << m.dump();
  const json runs = call_json("GET", "/api/v1/fleets/f/cycles", json(), 200);
  ASSERT_EQ(runs["cycles"].size(), 1u) << runs.dump();
  EXPECT_EQ(runs["cycles"][0]["job_id"], cycle_job);
  EXPECT_EQ(runs["cycles"][0]["status"], "failed");
  EXPECT_EQ(runs["cycles"][0]["trigger"], "schedule");
  EXPECT_NE(runs["cycles"][0]["message"].get<std::string>().find("interrupted"), std::string::npos) << runs.dump();
  // A restart settles nothing twice.
  make_service();
  EXPECT_EQ(call_json("GET", "/api/v1/fleets/f/cycles", json(), 200)["cycles"].size(), 1u);
  EXPECT_EQ(call_json("GET", "/api/v1/maneuvers/" + std::to_string(planning), json(), 200)["status"], "failed");
  // A maneuver job cancelled while queued is settled by the worker that drops it, without a restart.
  std::int64_t queued_job = 0, queued_maneuver = 0;
  {
    // A maneuver whose job is queued but not yet handed to the workers; cancelled before a worker takes it.
    auto lease = pool_->acquire();
    storage::Transaction tx(lease.db());
    storage::JobRecord j;
    j.kind = "maneuver";
    j.fleet_id = lease->scalar_int64("SELECT id FROM fleets WHERE name = 'f'");
    j.status = "queued";
    j.created_at = "2024-03-01T11:00:00.000Z";
    queued_job = storage::JobRepository(lease.db()).insert(j);
    storage::ManeuverRecord mr;
    mr.fleet_id = *j.fleet_id;
    mr.job_id = queued_job;
    mr.chief_satellite_id = lease->scalar_int64("SELECT id FROM satellites WHERE name = 'a'");
    mr.deputy_satellite_id = lease->scalar_int64("SELECT id FROM satellites WHERE name = 'b'");
    mr.request_json = "{}";
    mr.status = "planning";
    mr.created_at = mr.updated_at = "2024-03-01T11:00:00.000Z";
    queued_maneuver = storage::ManeuverRepository(lease.db()).insert(mr);
    tx.commit();
  }
  EXPECT_EQ(call_json("POST", "/api/v1/jobs/" + std::to_string(queued_job) + "/cancel", json::object(), 202)["status"],
            "cancelled");
  service_->jobs().enqueue(queued_job);
  std::string status;
  for (int k = 0; k < 3000 && status != "cancelled"; ++k) {
    status = call_json("GET", "/api/v1/maneuvers/" + std::to_string(queued_maneuver), json(), 200)["status"];
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_EQ(status, "cancelled");
}

// PATCH refuses a reference_satellite that names no satellite of the fleet (422 naming the field and the fleet's
// satellites); a real one is stored; a new fleet may still name its reference before adding its satellites.
TEST_F(ServiceTest, PatchRefusesAReferenceSatelliteThatIsNotInTheFleet) {
  make_fleet("f");
  const json e = call_json("PATCH", "/api/v1/fleets/f", {{"reference_satellite", "nope"}}, 422);
  EXPECT_EQ(e["error"]["details"]["field"], "/reference_satellite") << e.dump();
  EXPECT_NE(e["error"]["message"].get<std::string>().find("its satellites: a, b"), std::string::npos) << e.dump();
  EXPECT_TRUE(call_json("GET", "/api/v1/fleets/f", json(), 200)["reference_satellite"].is_null());
  EXPECT_EQ(call_json("PATCH", "/api/v1/fleets/f", {{"reference_satellite", "b"}}, 200)["reference_satellite"], "b");
  call_json("POST", "/api/v1/fleets", {{"name", "g"}, {"method", "phasing"}, {"reference_satellite", "later"}}, 201);
  const json none = call_json("PATCH", "/api/v1/fleets/g", {{"reference_satellite", "other"}}, 422);
  EXPECT_NE(none["error"]["message"].get<std::string>().find("has none yet"), std::string::npos) << none.dump();
}

// LQR fleets too: their settings are the LQR cycle's options (controller/lqr_options_codec.hpp).
TEST_F(ServiceTest, LqrFleetSettingsAreReadByTheLqrCodec) {
  const json refused = call_json("POST", "/api/v1/fleets",
                                 {{"name", "duo"}, {"method", "lqr"}, {"settings", {{"lqr", {{"q3", 1.0}}}}}}, 422);
  EXPECT_EQ(refused["error"]["details"]["field"], "/settings/lqr/q3") << refused.dump();
  call_json("POST", "/api/v1/fleets", {{"name", "duo"}, {"method", "lqr"}, {"settings", {{"lqr", {{"q1", 1e-16}}}}}},
            201);
  const json formation = call_json("POST", "/api/v1/fleets",
                                   {{"name", "pair"}, {"method", "formation3d"}, {"settings", {{"horizon_days", 3}}}}, 422);
  EXPECT_EQ(formation["error"]["details"]["field"], "/settings/horizon_days") << formation.dump();
}

// A job whose work trips over a JSON value (here a cycle request without its epoch) fails with the reason in the
// service's words, not the library's "[json.exception.out_of_range.403] ...".
TEST_F(ServiceTest, JobErrorsCarryNoLibraryText) {
  make_fleet("f");
  service_.reset();
  std::int64_t id = 0;
  {
    auto lease = pool_->acquire();
    storage::JobRecord j;
    j.kind = "cycle";
    j.fleet_id = lease->scalar_int64("SELECT id FROM fleets WHERE name = 'f'");
    j.status = "queued";
    j.created_at = "2024-03-01T10:59:00.000Z";
    j.request_json = R"({"fleet":"f"})";
    id = storage::JobRepository(lease.db()).insert(j);
  }
  make_service();
  const json job = wait_job(id);
  EXPECT_EQ(job["status"], "failed") << job.dump();
  const std::string error = job["error"].get<std::string>();
  EXPECT_EQ(error.find("json.exception"), std::string::npos) << error;
  EXPECT_NE(error.find("a JSON value is missing or has the wrong type"), std::string::npos) << error;
}


// The fleet that one bad state poisoned, with the real phasing controller: a satellite whose newest stored state has
// 7.6 m/s made every cycle of the fleet fail ("NRLMSISE-00: altitude_km = -15.7 outside [0, 1000] km"). Now that
// satellite is left out (unusable_od) and the controller plans the others.
TEST_F(ServiceTest, TheRealPhasingCycleGoesOnWithoutASatelliteWhoseOdIsUnusable) {
  restart_with_the_real_phasing_runner();
  call_json("POST", "/api/v1/fleets",
            {{"name", "f"}, {"method", "phasing"}, {"settings", {{"horizon_days", 40}, {"annealing_iterations", 2000}}}},
            201);
  const double mu = 3.986004415e14, r = 6378137.0 + 400e3, v = std::sqrt(mu / r), inc = 97.0 * M_PI / 180.0;
  json od = {{"fleet", "f"}, {"frame", "GCRF"}, {"states", json::array()}};
  const char* names[] = {"a", "b", "c"};
  for (int k = 0; k < 3; ++k) {
    call_json("PUT", std::string("/api/v1/fleets/f/satellites/") + names[k],
              {{"mass_kg", 5.0}, {"bc_low_kg_m2", 90.0}, {"bc_high_kg_m2", 30.0}}, 201);
    const double u = 0.002 * k;  // a few km apart along track
    od["states"].push_back({{"satellite", names[k]},
                            {"epoch", "2024-03-01T10:00:00.000Z"},
                            {"r_km", {r * std::cos(u) / 1000.0, r * std::sin(u) * std::cos(inc) / 1000.0,
                                      r * std::sin(u) * std::sin(inc) / 1000.0}},
                            {"v_km_s", {-v * std::sin(u) / 1000.0, v * std::cos(u) * std::cos(inc) / 1000.0,
                                        v * std::cos(u) * std::sin(inc) / 1000.0}}});
  }
  call_json("POST", "/api/v1/ephemerides", od, 201);
  {
    // c's newest state as an earlier version accepted it: 7.6 m/s.
    auto lease = pool_->acquire();
    storage::StateVectorRepository vectors(lease.db());
    storage::UploadRecord upload;
    upload.received_at = "2024-03-01T10:40:00.000Z";
    upload.format = "json";
    upload.body_sha256 = "legacy";
    std::vector<storage::StateVectorRecord> bad(1);
    bad[0].upload_id = vectors.insert_upload(upload);
    bad[0].satellite_id = lease->scalar_int64("SELECT id FROM satellites WHERE name = 'c'");
    const astro::Epoch t = astro::Epoch::from_utc(2024, 3, 1, 10, 30, 0.0);
    bad[0].epoch_tai_ns = storage::to_tai_ns(t);
    bad[0].epoch_utc = t.to_iso8601_utc(6);
    bad[0].r_eci_m = astro::Vec3(r, 0.0, 0.0);
    bad[0].v_eci_m_s = astro::Vec3(0.0, 7.6, 0.0);
    bad[0].source_frame = "GCRF";
    ASSERT_EQ(vectors.insert(bad)[0], storage::InsertOutcome::kInserted);
  }
  const std::int64_t id = call_json("POST", "/api/v1/fleets/f/cycles", json::object(), 202)["job_id"].get<std::int64_t>();
  json job;
  for (int k = 0; k < 600; ++k) {  // the real controller: up to a minute on a loaded machine
    job = wait_job(id);
    if (!job.is_null()) break;
  }
  ASSERT_EQ(job["status"], "succeeded") << job.dump();
  ASSERT_EQ(job["result"]["flags"].size(), 1u) << job.dump();
  EXPECT_EQ(job["result"]["flags"][0]["satellite"], "c");
  EXPECT_EQ(job["result"]["flags"][0]["flag"], "unusable_od");
  const json plan = call_json("GET", "/api/v1/fleets/f/plans/1", json(), 200);
  for (const auto& c : plan["commands"]) EXPECT_NE(c["satellite"], "c") << c.dump();
}

// Issue 21: GET /phasing-time serves the plan's P10/P50/P90 interval and status, finite also when the command
// generator did not converge (a 20-day horizon for satellites 1 m/s apart: phasing_time_s is null then), the
// satellites' lifetimes and the re-entry flag; the metrics carry the interval.
TEST_F(ServiceTest, ThePhasingTimeRouteServesAFiniteIntervalAndTheLifetimes) {
  restart_with_the_real_phasing_runner();
  call_json("POST", "/api/v1/fleets",
            {{"name", "f"}, {"method", "phasing"}, {"settings", {{"horizon_days", 20}, {"planner", "switching_feedback"}}}},
            201);
  const double mu = 3.986004415e14, r = 6378137.0 + 450e3, v = std::sqrt(mu / r), inc = 97.0 * M_PI / 180.0;
  json od = {{"fleet", "f"}, {"frame", "GCRF"}, {"states", json::array()}};
  const char* names[] = {"a", "b", "c"};
  for (int k = 0; k < 3; ++k) {
    call_json("PUT", std::string("/api/v1/fleets/f/satellites/") + names[k],
              {{"mass_kg", 5.0}, {"bc_low_kg_m2", 90.0}, {"bc_high_kg_m2", 30.0}}, 201);
    const double u = 0.002 * k, dv = 1.0 * (k - 1);  // a few km apart, 1 m/s along track between neighbours
    od["states"].push_back({{"satellite", names[k]},
                            {"epoch", "2024-03-01T10:00:00.000Z"},
                            {"r_km", {r * std::cos(u) / 1000.0, r * std::sin(u) * std::cos(inc) / 1000.0,
                                      r * std::sin(u) * std::sin(inc) / 1000.0}},
                            {"v_km_s", {-(v + dv) * std::sin(u) / 1000.0, (v + dv) * std::cos(u) * std::cos(inc) / 1000.0,
                                        (v + dv) * std::cos(u) * std::sin(inc) / 1000.0}}});
  }
  call_json("POST", "/api/v1/ephemerides", od, 201);
  const std::int64_t id = call_json("POST", "/api/v1/fleets/f/cycles", json::object(), 202)["job_id"].get<std::int64_t>();
  json job;
  for (int k = 0; k < 600; ++k) {
    job = wait_job(id);
    if (!job.is_null()) break;
  }
  ASSERT_EQ(job["status"], "succeeded") << job.dump();
  const json t = call_json("GET", "/api/v1/fleets/f/phasing-time", json(), 200);
  EXPECT_TRUE(t["phasing_time_s"].is_null()) << t.dump();  // the generator did not bring them in within 20 days
  ASSERT_TRUE(t["phasing_time_p10_s"].is_number()) << t.dump();
  const double p10 = t["phasing_time_p10_s"], p50 = t["phasing_time_p50_s"], p90 = t["phasing_time_p90_s"];
  EXPECT_LE(p10, p50);
  EXPECT_LE(p50, p90);
  EXPECT_GT(p50, 20.0 * 86400.0);
  EXPECT_EQ(t["phasing_time_status"], "beyond_horizon") << t.dump();
  EXPECT_TRUE(t["phasing_time_message"].is_string());
  // The authority the closed loop sees (estimator/authority_scale_filter.hpp): on the first cycle nothing is
  // measured yet, every pair at its prior (scale 1, sigma the state filter's authority uncertainty 0.3), the
  // fleet's sigma the priors combined, 0.3 / sqrt(2).
  ASSERT_TRUE(t["authority_scale"].is_object()) << t.dump();
  EXPECT_EQ(t["authority_scale"]["pairs"], 2) << t.dump();
  EXPECT_DOUBLE_EQ(t["authority_scale"]["scale"].get<double>(), 1.0);
  EXPECT_NEAR(t["authority_scale"]["sigma"].get<double>(), 0.3 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(t["authority_scale"]["satellites"].size(), 2u) << t.dump();
  ASSERT_TRUE(t["lifetime"].is_object()) << t.dump();
  EXPECT_EQ(t["lifetime"]["remaining_lifetime_s"].size(), 3u);
  for (const auto& [sat, life] : t["lifetime"]["remaining_lifetime_s"].items()) {
    // 450 km near the 2024 maximum at the default anchor's mean duty 0.5 (effective BC ~45 kg/m^2): months (about
    // 210-290 days), not days nor years
    EXPECT_GT(life.get<double>(), 120.0 * 86400.0) << sat;
    EXPECT_LT(life.get<double>(), 5.0 * 365.0 * 86400.0) << sat;
  }
  EXPECT_EQ(t["lifetime"]["reentry_altitude_m"], 200e3);
  EXPECT_FALSE(t["reentry_before_phasing"].get<bool>());
  // The phasing-time / altitude trade of the switching-feedback law (one entry per base duty, highest first): the
  // law's own duty (the default 0.35) is the interval above; every entry finite, its loss positive, its lifetime
  // longer as the duty falls.
  ASSERT_TRUE(t["duty_trade"].is_array()) << t.dump();
  ASSERT_EQ(t["duty_trade"].size(), 4u) << t.dump();
  EXPECT_EQ(t["duty_trade"][0]["reference_duty"], 0.5);
  EXPECT_FALSE(t["duty_trade"][0]["in_force"].get<bool>());
  EXPECT_EQ(t["duty_trade"][1]["reference_duty"], 0.35);
  EXPECT_TRUE(t["duty_trade"][1]["in_force"].get<bool>());
  EXPECT_EQ(t["duty_trade"][1]["p50_s"].get<double>(), p50);
  double previous_life = 0.0;
  for (const auto& o : t["duty_trade"]) {
    EXPECT_LE(o["p10_s"].get<double>(), o["p50_s"].get<double>()) << o.dump();
    EXPECT_LE(o["p50_s"].get<double>(), o["p90_s"].get<double>()) << o.dump();
    EXPECT_GT(o["altitude_loss_m"].get<double>(), 0.0) << o.dump();
    ASSERT_TRUE(o["earliest_reentry_s"].is_number()) << o.dump();
    EXPECT_GT(o["earliest_reentry_s"].get<double>(), previous_life) << o.dump();
    previous_life = o["earliest_reentry_s"].get<double>();
  }
  const std::string metrics = call("GET", "/metrics", "", "-").body;
  EXPECT_NE(metrics.find("dragfleet_plan_phasing_time_seconds{fleet=\"f\",quantile=\"0.5\"}"), std::string::npos);
  EXPECT_NE(metrics.find("dragfleet_plan_reentry_before_phasing{fleet=\"f\"} 0"), std::string::npos);
  EXPECT_NE(metrics.find("dragfleet_plan_earliest_reentry_seconds{fleet=\"f\"}"), std::string::npos);
}
