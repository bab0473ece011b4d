// The read path under load (issue 25): heavy handlers on the worker pool with a bounded queue (503 + Retry-After
// when full), rendered answers cached until what they depend on changes, and the list routes paginated with
// limit + opaque cursor. In process: the service's handle_async as the HTTP server calls it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <set>
#include <thread>

#include "services/daemon/page_cursor.hpp"
#include "services/daemon/read_pool.hpp"
#include "services/daemon/response_cache.hpp"
#include "tests/services/in_process_service.hpp"

namespace {

using namespace dragfleet;
using namespace dragfleet::service;
using nlohmann::json;

// ---- the pieces ----

TEST(ReadPool, RunsTasksAndRefusesBeyondItsQueue) {
  ReadPool pool(1, 2);
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  std::atomic<int> ran{0};
  std::promise<void> started;
  ASSERT_TRUE(pool.try_submit([&] {
    started.set_value();
    gate.wait();
    ++ran;
  }));
  started.get_future().wait();  // the worker holds the first task: the next two wait in the queue
  EXPECT_TRUE(pool.try_submit([&] { ++ran; }));
  EXPECT_TRUE(pool.try_submit([&] { ++ran; }));
  EXPECT_EQ(pool.depth(), 2u);
  EXPECT_FALSE(pool.try_submit([&] { ++ran; }));  // full: refused at once, never run
  release.set_value();
  pool.stop();  // runs what was queued
  EXPECT_EQ(ran.load(), 3);
  EXPECT_FALSE(pool.try_submit([&] { ++ran; }));
}

TEST(ResponseCache, HitsOnlyWithTheSameStampAndStaysBounded) {
  ResponseCache cache(3, 1000);
  HttpResponse r;
  r.body = "x";
  cache.store("a", 7, r);
  EXPECT_TRUE(cache.find("a", 7).has_value());
  EXPECT_FALSE(cache.find("a", 8).has_value());  // computed from other inputs
  cache.store("b", 1, r);
  cache.store("c", 1, r);
  ASSERT_TRUE(cache.find("a", 7).has_value());  // a is now the most recently used
  cache.store("d", 1, r);                       // evicts b, the least recently used
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_FALSE(cache.find("b", 1).has_value());
  EXPECT_TRUE(cache.find("a", 7).has_value());
  HttpResponse big;
  big.body = std::string(400, 'y');  // above a quarter of the byte bound: not kept
  cache.store("e", 1, big);
  EXPECT_FALSE(cache.find("e", 1).has_value());
  big.body = std::string(200, 'y');
  for (const char* k : {"f", "g", "h", "i", "j"}) cache.store(k, 1, big);
  EXPECT_LE(cache.bytes(), 1000u);
}

// ---- through the service ----

class ReadRoutesTest : public dragfleet::service::testing::InProcessServiceTest {
 protected:
  void SetUp() override {
    create_database("dragfleet_read_routes_");
    operator_ = add_token("operator");
  }
  void make_fleet_with_od(int epochs) {
    call_json("POST", "/api/v1/fleets", {{"name", "f"}, {"method", "phasing"}}, 201);
    for (const char* s : {"a", "b"}) {
      call_json("PUT", std::string("/api/v1/fleets/f/satellites/") + s,
                {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 15.0}}, 201);
    }
    for (int k = 0; k < epochs; ++k) post_od(k);
  }
  void post_od(int k) {
    const std::string epoch = astro::Epoch::from_utc(2024, 3, 1, 10, k, 0.0).to_iso8601_utc(3);
    const json body = {
        {"fleet", "f"},
        {"frame", "GCRF"},
        {"states",
         {{{"satellite", "a"}, {"epoch", epoch}, {"r_km", {6878.137, 0, 0}}, {"v_km_s", {0, 1.0, 7.54}}},
          {{"satellite", "b"}, {"epoch", epoch}, {"r_km", {6878.0, 40.0, 0}}, {"v_km_s", {-0.04, 1.0, 7.54}}}}}};
    call_json("POST", "/api/v1/ephemerides", body, 201);
  }
  std::int64_t run_cycle() {
    const json job = call_json("POST", "/api/v1/fleets/f/cycles", json::object(), 202);
    EXPECT_EQ(wait_job(job["job_id"].get<std::int64_t>())["status"], "succeeded");
    return job["job_id"].get<std::int64_t>();
  }
  /// handle_async as the server calls it; waits for the completion.
  HttpResponse call_async(const std::string& target) {
    HttpRequest r;
    r.method = "GET";
    r.target = target;
    r.headers["authorization"] = "Bearer " + operator_;
    std::promise<HttpResponse> done;
    auto answer = done.get_future();
    service_->handle_async(r, [&done](HttpResponse out) { done.set_value(std::move(out)); });
    return answer.get();
  }
  /// Follows next_cursor from the first page; returns the values of `field` of every item of `list`, in order.
  std::vector<json> all_pages(const std::string& route, const std::string& list, const std::string& field,
                              int limit, int* pages) {
    std::vector<json> out;
    std::string target = route + (route.find('?') == std::string::npos ? "?" : "&") + "limit=" + std::to_string(limit);
    *pages = 0;
    for (int guard = 0; guard < 100; ++guard) {
      const json page = call_json("GET", target, json(), 200);
      ++*pages;
      EXPECT_LE(page[list].size(), static_cast<std::size_t>(limit));
      for (const auto& item : page[list]) out.push_back(item[field]);
      if (page["next_cursor"].is_null()) return out;
      target = route + (route.find('?') == std::string::npos ? "?" : "&") + "limit=" + std::to_string(limit) +
               "&cursor=" + page["next_cursor"].get<std::string>();
    }
    ADD_FAILURE() << "pages never ended";
    return out;
  }
};

TEST_F(ReadRoutesTest, HeavyRoutesRunOnTheWorkersAndAFullQueueAnswers503WithRetryAfter) {
  make_service();
  make_fleet_with_od(3);
  // Every connection of the pool held: a heavy request (auth included) waits on a worker, the queue fills.
  std::vector<storage::ConnectionPool::Lease> held;
  for (std::size_t k = 0; k < pool_->size(); ++k) held.push_back(pool_->acquire());
  DaemonConfig defaults;
  const std::size_t capacity = defaults.read_workers + defaults.read_queue_limit;
  std::atomic<int> answered{0};
  std::vector<int> statuses;
  std::mutex mutex;
  HttpRequest r;
  r.method = "GET";
  r.target = "/api/v1/fleets/f/theta-history";
  r.headers["authorization"] = "Bearer " + operator_;
  std::optional<HttpResponse> refused;
  for (std::size_t k = 0; k < capacity + 3; ++k) {
    service_->handle_async(r, [&](HttpResponse out) {
      std::lock_guard lock(mutex);
      if (out.status == 503 && !refused) refused = out;
      statuses.push_back(out.status);
      ++answered;
    });
  }
  std::size_t refused_at_once = 0;
  {
    std::lock_guard lock(mutex);
    // Those beyond the workers and the queue were answered at once, from the calling thread: at least the 3
    // beyond both, more if a worker had not yet taken its task off the queue.
    refused_at_once = statuses.size();
    EXPECT_GE(refused_at_once, 3u);
    EXPECT_LE(refused_at_once, 3u + defaults.read_workers);
    for (const int s : statuses) EXPECT_EQ(s, 503);
    ASSERT_TRUE(refused.has_value());
    EXPECT_EQ(json::parse(refused->body)["error"]["code"], "overloaded");
    bool retry_after = false;
    for (const auto& [name, value] : refused->headers) retry_after = retry_after || (name == "Retry-After" && value == "1");
    EXPECT_TRUE(retry_after);
  }
  held.clear();  // the workers go on: every queued request is served
  for (int k = 0; k < 2000 && answered.load() < static_cast<int>(capacity + 3); ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::lock_guard lock(mutex);
  EXPECT_EQ(statuses.size(), capacity + 3);
  EXPECT_EQ(std::count(statuses.begin(), statuses.end(), 200), static_cast<long>(capacity + 3 - refused_at_once));
  // /metrics counts the refusals and shows the queue's bound.
  const std::string metrics = service_->metrics().render();
  EXPECT_NE(metrics.find("dragfleet_read_overloaded_total{reason=\"queue_full\"} " + std::to_string(refused_at_once)),
            std::string::npos)
      << metrics;
  EXPECT_NE(metrics.find("dragfleet_read_queue_limit " + std::to_string(defaults.read_queue_limit)), std::string::npos);
  EXPECT_NE(metrics.find("dragfleet_read_queue_depth "), std::string::npos);
  // /healthz shows the pool too (answered on the calling thread: it is a light route).
  const json health = json::parse(service_->handle([] {
                                             HttpRequest h;
                                             h.method = "GET";
                                             h.target = "/healthz";
                                             return h;
                                           }())
                                      .body);
  EXPECT_EQ(health["read_pool"]["workers"], defaults.read_workers);
  EXPECT_EQ(health["read_pool"]["queue_limit"], defaults.read_queue_limit);
  EXPECT_EQ(health["read_pool"]["queue_depth"], 0);
  EXPECT_EQ(health["read_pool"]["overloaded_total"]["queue_full"], refused_at_once);
}

TEST_F(ReadRoutesTest, TheOpenApiDocumentSaysWhichRoutesRunOnTheWorkers) {
  make_service();
  const json doc = json::parse(call("GET", "/api/v1/openapi.json", "", "-").body);
  for (const auto& r : service_->router().routes()) {
    std::string method = r.method;
    for (char& c : method) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const json& op = doc["paths"][r.pattern][method];
    const bool documented = op.value("x-dragfleet-worker-pool", false);
    EXPECT_EQ(documented, r.cost == Cost::kHeavy) << r.method << " " << r.pattern;
    const bool overloaded = op["responses"].contains("503") &&
                            op["responses"]["503"].value("$ref", "") == "#/components/responses/Overloaded";
    EXPECT_EQ(overloaded, r.cost == Cost::kHeavy) << r.method << " " << r.pattern;
  }
  // Nothing an operator polls to see whether the daemon is alive, or that the upload tools poll, waits behind them.
  EXPECT_FALSE(doc["paths"]["/healthz"]["get"].contains("x-dragfleet-worker-pool"));
  EXPECT_FALSE(doc["paths"]["/api/v1/fleets/{fleet}/commands"]["get"].contains("x-dragfleet-worker-pool"));
}

TEST_F(ReadRoutesTest, LightRoutesAnswerOnTheCallingThread) {
  make_service();
  HttpRequest r;
  r.method = "GET";
  r.target = "/healthz";
  bool answered = false;
  service_->handle_async(r, [&](HttpResponse out) {
    EXPECT_EQ(out.status, 200);
    answered = true;
  });
  EXPECT_TRUE(answered);  // before handle_async returned
}

TEST_F(ReadRoutesTest, CachedAnswersChangeWhenAPlanOrOdLands) {
  make_service();
  make_fleet_with_od(2);
  run_cycle();
  const json theta1 = json::parse(call_async("/api/v1/fleets/f/theta-history").body);
  EXPECT_EQ(json::parse(call_async("/api/v1/fleets/f/theta-history").body), theta1);  // (a cache hit)
  EXPECT_EQ(theta1["satellites"][1]["od"].size(), 2u);
  post_od(2);
  const json theta2 = json::parse(call_async("/api/v1/fleets/f/theta-history").body);
  EXPECT_EQ(theta2["satellites"][1]["od"].size(), 3u);

  const json est1 = json::parse(call_async("/api/v1/fleets/f/estimate-history").body);
  const json phasing1 = json::parse(call_async("/api/v1/fleets/f/relative-state").body);
  const json plans1 = json::parse(call_async("/api/v1/fleets/f/plans").body);
  EXPECT_EQ(est1["plans"].size(), 1u);
  EXPECT_EQ(phasing1["plan_version"], 1);
  run_cycle();
  EXPECT_EQ(json::parse(call_async("/api/v1/fleets/f/estimate-history").body)["plans"].size(), 2u);
  EXPECT_EQ(json::parse(call_async("/api/v1/fleets/f/relative-state").body)["plan_version"], 2);
  EXPECT_EQ(json::parse(call_async("/api/v1/fleets/f/plans").body)["plans"].size(), plans1["plans"].size() + 1);
}

TEST_F(ReadRoutesTest, ListRoutesPageWithLimitAndCursor) {
  make_service();
  make_fleet_with_od(7);
  for (int k = 0; k < 5; ++k) run_cycle();
  int pages = 0;
  const auto versions = all_pages("/api/v1/fleets/f/plans", "plans", "version", 2, &pages);
  EXPECT_EQ(pages, 3);
  EXPECT_EQ(versions, (std::vector<json>{5, 4, 3, 2, 1}));  // newest first, none twice, none skipped
  EXPECT_EQ(all_pages("/api/v1/fleets/f/cycles", "cycles", "id", 2, &pages).size(), 5u);
  const auto jobs = all_pages("/api/v1/jobs", "jobs", "id", 2, &pages);
  EXPECT_EQ(jobs.size(), 5u);
  EXPECT_EQ(std::set<json>(jobs.begin(), jobs.end()).size(), 5u);
  const auto epochs = all_pages("/api/v1/fleets/f/satellites/b/states", "states", "epoch", 3, &pages);
  EXPECT_EQ(pages, 3);
  ASSERT_EQ(epochs.size(), 7u);
  for (std::size_t k = 1; k < epochs.size(); ++k) EXPECT_LT(epochs[k - 1], epochs[k]);  // oldest first
  // A page exactly as long as what is left ends the list.
  const json exact = call_json("GET", "/api/v1/fleets/f/plans?limit=5", json(), 200);
  EXPECT_TRUE(exact["next_cursor"].is_null());
  // A cursor survives new rows: the next page still starts after the last item served.
  const json first = call_json("GET", "/api/v1/fleets/f/plans?limit=2", json(), 200);
  run_cycle();
  const json second = call_json(
      "GET", "/api/v1/fleets/f/plans?limit=2&cursor=" + first["next_cursor"].get<std::string>(), json(), 200);
  EXPECT_EQ(second["plans"][0]["version"], 3);
}

TEST_F(ReadRoutesTest, FleetAndSatelliteListsPageInNameOrder) {
  make_service();
  for (const char* name : {"delta", "alpha", "echo", "charlie", "bravo"}) {
    call_json("POST", "/api/v1/fleets", {{"name", name}, {"method", "phasing"}}, 201);
  }
  for (const char* s : {"s4", "s1", "s5", "s3", "s2"}) {
    call_json("PUT", std::string("/api/v1/fleets/alpha/satellites/") + s,
              {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 15.0}}, 201);
  }
  int pages = 0;
  EXPECT_EQ(all_pages("/api/v1/fleets", "fleets", "name", 2, &pages),
            (std::vector<json>{"alpha", "bravo", "charlie", "delta", "echo"}));
  EXPECT_EQ(pages, 3);
  EXPECT_EQ(all_pages("/api/v1/fleets/alpha/satellites", "satellites", "name", 2, &pages),
            (std::vector<json>{"s1", "s2", "s3", "s4", "s5"}));
  EXPECT_EQ(pages, 3);
  // Without limit, one page holds them all and ends the list (what the dashboard and older clients read).
  const json whole = call_json("GET", "/api/v1/fleets/alpha/satellites", json(), 200);
  EXPECT_EQ(whole["satellites"].size(), 5u);
  EXPECT_TRUE(whole["next_cursor"].is_null());
  // A cursor of another list, or naming no row of this one, is the client's mistake.
  for (const std::string& c : {encode_cursor("plans", 1), encode_cursor("fleets", 999), encode_cursor("satellites", 1)}) {
    const json e = call_json("GET", "/api/v1/fleets?cursor=" + c, json(), 400);
    EXPECT_EQ(e["error"]["code"], "invalid_cursor") << c;
  }
  const json e = call_json("GET", "/api/v1/fleets/alpha/satellites?cursor=" + encode_cursor("satellites", 999), json(), 400);
  EXPECT_EQ(e["error"]["code"], "invalid_cursor");
  EXPECT_EQ(call_json("GET", "/api/v1/fleets?limit=1001", json(), 422)["error"]["details"]["field"], "limit");
}

TEST_F(ReadRoutesTest, BadLimitsAndCursorsAreTheClientsMistake) {
  make_service();
  make_fleet_with_od(1);
  for (const char* q : {"limit=0", "limit=-1", "limit=abc", "limit=1001", "limit=", "limit=2x"}) {
    const json e = call_json("GET", std::string("/api/v1/fleets/f/plans?") + q, json(), 422);
    EXPECT_EQ(e["error"]["details"]["field"], "limit") << q;
  }
  const std::string other_list = encode_cursor("fleets", 4);  // a cursor of a list none of these routes is
  for (const std::string& c : {std::string("x"), std::string("!!"), std::string("cGxhbnM6"), other_list,
                               encode_cursor("plans", 0).substr(0, 3), std::string(200, 'A')}) {
    for (const char* route : {"/api/v1/fleets/f/plans", "/api/v1/fleets/f/cycles", "/api/v1/jobs",
                              "/api/v1/fleets/f/satellites/a/states", "/api/v1/maneuvers"}) {
      const json e = call_json("GET", std::string(route) + "?cursor=" + c, json(), 400);
      EXPECT_EQ(e["error"]["code"], "invalid_cursor") << route << " " << c;
    }
  }
  // The largest key a cursor can name is an empty page, not an overflow.
  const json last = call_json("GET", "/api/v1/fleets/f/satellites/a/states?cursor=" +
                                         encode_cursor("states", std::numeric_limits<std::int64_t>::max()),
                              json(), 200);
  EXPECT_TRUE(last["states"].empty());
  EXPECT_TRUE(last["next_cursor"].is_null());
}

}  // namespace
