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
