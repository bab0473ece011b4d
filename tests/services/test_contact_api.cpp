// The operations routes of issue 24 in process: GET contacts (the deployment's bundled KSAT network, the latest OD
// propagated) and GET close-approaches (the plans' screenings, paged), their answers and their 4xx for a client's
// mistakes. The physics of both is checked in tests/controller (test_contact_predictor, test_close_approach_screen).
#include <gtest/gtest.h>

#include <cmath>

#include "astro/core/constants.hpp"
#include "services/daemon/config.hpp"
#include "services/daemon/ground_station_file.hpp"
#include "tests/services/in_process_service.hpp"

namespace {

using nlohmann::json;

class OperationsRoutesTest : public dragfleet::service::testing::InProcessServiceTest {
 protected:
  void SetUp() override {
    create_database("dragfleet_operations_");
    operator_ = add_token("operator", "op");
    viewer_ = add_token("viewer", "night-shift");
    make_service();
    call_json("POST", "/api/v1/fleets", {{"name", "f"}, {"method", "phasing"}}, 201);
    for (const char* s : {"a", "b"}) {
      call_json("PUT", std::string("/api/v1/fleets/f/satellites/") + s,
                {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 15.0}}, 201);
    }
    // a: a circular polar orbit at 500 km (a polar satellite passes over KSAT Svalbard on most orbits); b: no OD.
    const double r = 6878137.0, v = std::sqrt(dragfleet::astro::constants::kMuEarth / r);
    call_json("POST", "/api/v1/ephemerides",
              {{"fleet", "f"},
               {"frame", "GCRF"},
               {"states", {{{"satellite", "a"}, {"epoch", "2024-03-01T10:30:00.000Z"}, {"r_m", {r, 0.0, 0.0}},
                            {"v_m_s", {0.0, 0.0, v}}}}}},
              201);
  }
  std::string viewer_;
};

TEST_F(OperationsRoutesTest, ContactsOfTheLatestOdOverTheBundledNetwork) {
  const json all = call_json("GET", "/api/v1/fleets/f/contacts?from=2024-03-01T11:00:00Z&to=2024-03-02T11:00:00Z",
                             nullptr, 200, viewer_);
  EXPECT_EQ(all["stations"].size(), 36u);  // data/groundstations/ksat.json
  ASSERT_GT(all["contacts"].size(), 20u);
  for (const auto& c : all["contacts"]) {
    EXPECT_EQ(c["satellite"], "a");
    EXPECT_GT(c["duration_s"].get<double>(), 0.0);
    EXPECT_LT(c["duration_s"].get<double>(), 1200.0);  // a 500 km pass lasts minutes
    EXPECT_GE(c["max_elevation_deg"].get<double>(), 5.0);
    EXPECT_LT(c["rise"].get<std::string>(), c["set"].get<std::string>());
  }
  ASSERT_EQ(all["skipped"].size(), 1u);
  EXPECT_EQ(all["skipped"][0]["satellite"], "b");
  const json one = call_json("GET", "/api/v1/fleets/f/contacts?from=2024-03-01T11:00:00Z&station=Svalbard&satellite=a",
                             nullptr, 200, viewer_);
  ASSERT_GE(one["contacts"].size(), 10u);  // a polar orbit passes over 78 N on most of its ~15 daily orbits
  for (const auto& c : one["contacts"]) EXPECT_EQ(c["station"], "Svalbard");
}

// The answer of a repeated request is kept while the database is unchanged (the dashboard polls the same span);
// new OD makes it computed again.
TEST_F(OperationsRoutesTest, ContactsAreComputedAgainWhenOdArrives) {
  const std::string target = "/api/v1/fleets/f/contacts?from=2024-03-01T11:00:00Z&to=2024-03-01T23:00:00Z";
  const json first = call_json("GET", target, nullptr, 200, viewer_);
  EXPECT_EQ(call_json("GET", target, nullptr, 200, viewer_), first);
  ASSERT_EQ(first["skipped"].size(), 1u);  // b has no OD yet
  const double r = 6878137.0, v = std::sqrt(dragfleet::astro::constants::kMuEarth / r);
  call_json("POST", "/api/v1/ephemerides",
            {{"fleet", "f"},
             {"frame", "GCRF"},
             {"states", {{{"satellite", "b"}, {"epoch", "2024-03-01T10:40:00.000Z"}, {"r_m", {0.0, r, 0.0}},
                          {"v_m_s", {0.0, 0.0, v}}}}}},
            201);
  const json after = call_json("GET", target, nullptr, 200, viewer_);
  EXPECT_TRUE(after["skipped"].empty()) << after["skipped"].dump();
  EXPECT_GT(after["contacts"].size(), first["contacts"].size());
}

TEST_F(OperationsRoutesTest, ContactsRefuseAClientsMistakeWith4xx) {
  const std::string base = "/api/v1/fleets/f/contacts";
  EXPECT_EQ(call("GET", base + "?from=2024-03-02T00:00:00Z&to=2024-03-01T00:00:00Z", "", viewer_).status, 422);
  EXPECT_EQ(call("GET", base + "?from=2024-03-01T00:00:00Z&to=2024-03-09T00:00:00Z", "", viewer_).status, 422);
  EXPECT_EQ(call("GET", base + "?from=yesterday", "", viewer_).status, 422);
  EXPECT_EQ(call("GET", base + "?station=Atlantis", "", viewer_).status, 404);
  EXPECT_EQ(call("GET", base + "?satellite=zz", "", viewer_).status, 404);
  EXPECT_EQ(call("GET", "/api/v1/fleets/nope/contacts", "", viewer_).status, 404);
  EXPECT_EQ(call("GET", base, "", "-").status, 401);
}

TEST_F(OperationsRoutesTest, CloseApproachesListsOnlyScreenedPlansAndPages) {
  const json job = call_json("POST", "/api/v1/fleets/f/cycles", json::object(), 202);
  wait_job(job["job_id"].get<std::int64_t>());
  // The test-double runner screens nothing: its plan is left out.
  const json page = call_json("GET", "/api/v1/fleets/f/close-approaches", nullptr, 200, viewer_);
  EXPECT_EQ(page["fleet"], "f");
  EXPECT_TRUE(page["plans"].empty());
  EXPECT_TRUE(page["next_cursor"].is_null());
  EXPECT_EQ(call("GET", "/api/v1/fleets/f/close-approaches?limit=0", "", viewer_).status, 422);
  EXPECT_EQ(call("GET", "/api/v1/fleets/f/close-approaches?cursor=nonsense", "", viewer_).status, 400);
  EXPECT_EQ(call("GET", "/api/v1/fleets/nope/close-approaches", "", viewer_).status, 404);
}

TEST(GroundStationFile, ReadsPointFeaturesAndRefusesWhatIsNotOne) {
  using dragfleet::service::parse_ground_stations;
  const auto ok = parse_ground_stations(
      R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Point",
          "coordinates": [15.41, 78.23, 450]}, "properties": {"name": "Svalbard"}}]})", "t", 0.1);
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_NEAR(ok[0].latitude_rad * dragfleet::astro::constants::kRadToDeg, 78.23, 1e-12);
  EXPECT_NEAR(ok[0].longitude_rad * dragfleet::astro::constants::kRadToDeg, 15.41, 1e-12);
  EXPECT_EQ(ok[0].altitude_m, 450.0);
  EXPECT_EQ(ok[0].min_elevation_rad, 0.1);
  for (const char* bad : {"[]", R"({"features": []})", R"({"features": [{"geometry": {"type": "Polygon"}}]})",
                          R"({"features": [{"geometry": {"type": "Point", "coordinates": [0, 95]},
                               "properties": {"name": "x"}}]})",
                          R"({"features": [{"geometry": {"type": "Point", "coordinates": [0, 1]}}]})"}) {
    EXPECT_THROW((void)parse_ground_stations(bad, "t", 0.1), dragfleet::service::ConfigError) << bad;
  }
}

}  // namespace
