// POST /api/v1/fleets/{fleet}/element-sets (services/daemon/element_set_api.cpp) in process on a real SQLite file:
// the ISS element set of CelesTrak's format description (the one tests/services/test_omm_reader.cpp reads in the
// four forms) matched by norad_id, stored with its OD states; the state at the element set's epoch equals
// `dragfleet tle propagate --frame gcrf` at minute 0 to the bit (the reference: the real CLI binary, with the
// bundled EOP file installed here as the CLI installs it); the four forms are one element set (re-posts are
// duplicates); the refusals of issue 23 (wrong checksum, truncated line, eccentricity >= 1, mean motion 0, an epoch
// in another century, an unknown norad_id, an SGP4 error) answer 4xx naming the field and the element set, and
// store nothing; and a cycle reads the states' source (tle).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "astro/sgp4/tle.hpp"
#include "controller/model_factory.hpp"
#include "daemon_process.hpp"
#include "in_process_service.hpp"
#include "tests/services/iss_element_set.hpp"

namespace dragfleet::service::testing {
namespace {

using nlohmann::json;

// The ISS element set in its four forms (tests/services/iss_element_set.hpp).
const std::string& kTleLine1 = dragfleet::testing::iss::kLine1;
const std::string& kTleLine2 = dragfleet::testing::iss::kLine2;
const std::string& kTle = dragfleet::testing::iss::kTle;
using dragfleet::testing::iss::kJson;
using dragfleet::testing::iss::kKvn;
using dragfleet::testing::iss::kXml;

/// A TLE line with columns [first, first + text.size()) replaced (1-based) and its checksum recomputed.
std::string edited(std::string line, int first, const std::string& text) {
  line.replace(static_cast<std::size_t>(first - 1), text.size(), text);
  line[68] = static_cast<char>('0' + astro::sgp4::tle_checksum(line));
  return line;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

class ElementSetApi : public InProcessServiceTest {
 protected:
  void SetUp() override {
    // The CLI's standard Earth orientation: the bundled EOP file (no DRAGFLEET_EOP_FILE in its environment).
    static const bool installed = [] {
      std::ifstream in(controller::default_eop_file(DRAGFLEET_DATA_DIR));
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      astro::EarthOrientation::install_standard(controller::make_earth_orientation(text, "finals.all.iau2000.txt"));
      return true;
    }();
    (void)installed;
    ::unsetenv("DRAGFLEET_EOP_FILE");
    create_database("dragfleet_element_sets_");
    operator_ = add_token("operator");
    clock_->set(astro::Epoch::from_utc(2008, 9, 21, 0, 0, 0.0));  // half a day after the element set's epoch
    make_service();
    call_json("POST", "/api/v1/fleets", {{"name", "iss-fleet"}, {"method", "phasing"}}, 201);
    call_json("PUT", "/api/v1/fleets/iss-fleet/satellites/iss",
              {{"mass_kg", 420000.0}, {"bc_low_kg_m2", 150.0}, {"bc_high_kg_m2", 100.0}, {"norad_id", 25544}}, 201);
  }

  HttpResponse post(const std::string& body, const std::string& type = "text/plain",
                    const std::string& query = "") {
    return call("POST", "/api/v1/fleets/iss-fleet/element-sets" + query, body, "", type);
  }

  json states() {
    return json::parse(call("GET", "/api/v1/fleets/iss-fleet/satellites/iss/states").body).at("states");
  }

  std::int64_t rows(const char* table) {
    auto lease = pool_->acquire();
    return lease.db().scalar_int64(std::string("SELECT COUNT(*) FROM ") + table);
  }

  /// 422 (or `status`) naming `field` and element set `index`, and nothing stored.
  json expect_refused(const HttpResponse& r, const std::string& field, int index, int status = 422) {
    EXPECT_EQ(r.status, status) << r.body;
    const json e = json::parse(r.body).at("error");
    EXPECT_EQ(e["details"]["field"], field) << r.body;
    if (index >= 0) {
      EXPECT_EQ(e["details"]["element_set"], index) << r.body;
    }
    EXPECT_EQ(rows("element_sets"), 0);
    EXPECT_EQ(rows("state_vectors"), 0);
    EXPECT_EQ(rows("ephemeris_uploads"), 0);
    return e;
  }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
};

TEST_F(ElementSetApi, TheStateAtTheEpochIsTheCliGcrfStateToTheBit) {
  const HttpResponse r = post(kTle);
  ASSERT_EQ(r.status, 201) << r.body;
  const json body = json::parse(r.body);
  EXPECT_EQ(body["format"], "tle");
  EXPECT_EQ(body["element_sets"]["accepted"], 1);
  ASSERT_EQ(body["matched"].size(), 1u);
  EXPECT_EQ(body["matched"][0]["satellite"], "iss");
  EXPECT_EQ(body["matched"][0]["norad_id"], 25544);
  EXPECT_EQ(body["matched"][0]["epoch"], "2008-09-20T12:25:40.104192Z");
  // One orbit (1440 / 15.72125391 = 91.6 min) every 600 s: minutes 0, 10, ..., 90.
  EXPECT_EQ(body["states"]["accepted"], 10);
  EXPECT_EQ(body["matched"][0]["state_epochs"].size(), 10u);
  EXPECT_EQ(body["od_source"], "tle");
  // The phasing controller's default TLE noise (estimator/od_noise_model.hpp): 200 m / 1 km / 200 m, 1 m/s, 30 m.
  EXPECT_EQ(body["noise_model"]["iss"]["along_track_m"], 1000.0);
  EXPECT_EQ(body["noise_model"]["iss"]["semi_major_axis_m"], 30.0);

  const json stored = states();
  ASSERT_EQ(stored.size(), 10u);
  EXPECT_EQ(stored[0]["epoch"], "2008-09-20T12:25:40.104192Z");
  EXPECT_EQ(stored[0]["od_source"], "tle");
  EXPECT_EQ(stored[0]["source_frame"], "TEME");
  EXPECT_EQ(stored[9]["epoch"], "2008-09-20T13:55:40.104192Z");

  const auto [rc, out] = dragfleet::testing::run_with_status(std::string(DRAGFLEET_CLI_PATH) +
                                                             " tle propagate --frame gcrf --minutes 0,10 --tle-file " +
                                                             write("iss.tle", kTle) + " 2>&1");
  ASSERT_EQ(rc, 0) << out;
  const json cli = json::parse(out).at("element_sets").at(0).at("states");
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(cli[k]["epoch"], stored[k]["epoch"]);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(cli[k]["r_m"][i].get<double>(), stored[k]["r_eci_m"][i].get<double>()) << k << " " << i;
      EXPECT_EQ(cli[k]["v_m_s"][i].get<double>(), stored[k]["v_eci_m_s"][i].get<double>()) << k << " " << i;
    }
  }
  // The element set itself, with its text and mean elements.
  auto lease = pool_->acquire();
  storage::Statement s = lease.db().prepare("SELECT format, raw_text, mean_elements, norad_id FROM element_sets");
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.column_text(0), "tle");
  EXPECT_EQ(s.column_text(1), kTle);
  const json mean = json::parse(s.column_text(2));
  EXPECT_NEAR(mean["mean_motion_rev_day"].get<double>(), 15.72125391, 1e-12);  // rev/day -> rad/s -> rev/day
  EXPECT_EQ(mean["eccentricity"], 0.0006703);
  EXPECT_EQ(s.column_int64(3), 25544);
}

TEST_F(ElementSetApi, TheFourFormsAreOneElementSetAndRepostsAreDuplicates) {
  ASSERT_EQ(post(kTle).status, 201);
  const json first = states();
  for (const auto& [body, type] : std::vector<std::pair<std::string, std::string>>{{kTle, "text/plain"},
                                                                                  {kKvn, "application/ccsds-omm"},
                                                                                  {kKvn, "text/plain"},
                                                                                  {kXml, "application/xml"},
                                                                                  {kJson, "application/json"}}) {
    const HttpResponse r = post(body, type);
    ASSERT_EQ(r.status, 200) << type << ": " << r.body;
    const json b = json::parse(r.body);
    EXPECT_EQ(b["element_sets"]["duplicate"], 1) << type;
    EXPECT_EQ(b["states"]["duplicate"], 10) << type;
    EXPECT_TRUE(b["upload_id"].is_null());
  }
  EXPECT_EQ(states(), first);
  EXPECT_EQ(rows("element_sets"), 1);
  EXPECT_EQ(rows("ephemeris_uploads"), 1);
}

TEST_F(ElementSetApi, EachFormIsStoredWithItsFormatAndText) {
  call_json("PUT", "/api/v1/fleets/iss-fleet/satellites/iss",
            {{"mass_kg", 420000.0}, {"bc_low_kg_m2", 150.0},
                                                               {"bc_high_kg_m2", 100.0}, {"norad_id", "25544"}}, 200);
  ASSERT_EQ(post(kJson, "application/json").status, 201);
  auto lease = pool_->acquire();
  storage::Statement s = lease.db().prepare("SELECT e.format, e.raw_text, u.format FROM element_sets e "
                                            "JOIN ephemeris_uploads u ON u.id = e.upload_id");
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.column_text(0), "omm_json");
  EXPECT_EQ(json::parse(s.column_text(1))["NORAD_CAT_ID"], 25544);
  EXPECT_EQ(s.column_text(2), "omm_json");
}

TEST_F(ElementSetApi, SeveralSetsAreMatchedEachByItsNoradId) {
  call_json("PUT", "/api/v1/fleets/iss-fleet/satellites/other",
            {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 20.0}, {"norad_id", "A0001"}}, 201);
  const std::string other = "OTHER\n" + edited(edited(kTleLine1, 3, "A0001"), 19, "08265.00000000") + "\n" +
                            edited(kTleLine2, 3, "A0001") + "\n";
  const HttpResponse r = post(kTle + "\n" + other);
  ASSERT_EQ(r.status, 201) << r.body;
  const json b = json::parse(r.body);
  ASSERT_EQ(b["matched"].size(), 2u);
  EXPECT_EQ(b["matched"][1]["satellite"], "other");
  EXPECT_EQ(b["matched"][1]["norad_id"], 100001);
  EXPECT_EQ(b["matched"][1]["epoch"], "2008-09-21T00:00:00.000000Z");
  EXPECT_EQ(b["element_sets"]["accepted"], 2);
  EXPECT_EQ(b["states"]["accepted"], 20);
}

TEST_F(ElementSetApi, ASingleSetMayNameItsSatellite) {
  call_json("PUT", "/api/v1/fleets/iss-fleet/satellites/unnumbered",
            {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 20.0}}, 201);
  const std::string set = edited(kTleLine1, 3, "99999") + "\n" + edited(kTleLine2, 3, "99999") + "\n";
  // A numbered satellite must be the set's object; two sets cannot name one satellite.
  expect_refused(post(set, "text/plain", "?satellite=iss"), "norad_id", 0);
  expect_refused(post(kTle + set, "text/plain", "?satellite=unnumbered"), "satellite", -1);
  const HttpResponse r = post(set, "text/plain", "?satellite=unnumbered");
  ASSERT_EQ(r.status, 201) << r.body;
  EXPECT_EQ(json::parse(r.body)["matched"][0]["satellite"], "unnumbered");
}

TEST_F(ElementSetApi, BadInputIsRefusedNamingTheFieldAndNothingIsStored) {
  // Wrong checksum: line 1 column 69.
  json e = expect_refused(post("ISS\n" + kTleLine1.substr(0, 68) + "8\n" + kTleLine2 + "\n"), "checksum", 0);
  EXPECT_EQ(e["details"]["line"], 2);
  EXPECT_EQ(e["details"]["columns"], json({69, 69}));
  // Truncated line 2 (its checksum column is missing: the parser names that field).
  e = expect_refused(post(kTleLine1 + "\n" + kTleLine2.substr(0, 60) + "\n"), "checksum", 0);
  EXPECT_EQ(e["details"]["line"], 2);
  EXPECT_NE(e["message"].get<std::string>().find("truncated line: 60 characters"), std::string::npos) << e;
  // A line 1 without its line 2.
  e = expect_refused(post(kTle + kTleLine1 + "\n"), "line", 1);
  EXPECT_EQ(e["details"]["line"], 4);
  // Eccentricity >= 1 (an OMM: a TLE's field cannot hold it).
  expect_refused(post(replaced(kKvn, "ECCENTRICITY = .0006703", "ECCENTRICITY = 1.0"), "application/ccsds-omm"),
                 "ECCENTRICITY", 0);
  // Mean motion 0, columns 53-63 of line 2.
  e = expect_refused(post(kTleLine1 + "\n" + edited(kTleLine2, 53, " 0.00000000") + "\n"), "mean_motion", 0);
  EXPECT_EQ(e["details"]["columns"], json({53, 63}));
  // An epoch in another century: year 58 is 1958, before what an Epoch holds (the parser names the field) ...
  e = expect_refused(post(edited(kTleLine1, 19, "58") + "\n" + kTleLine2 + "\n"), "epoch year", 0);
  EXPECT_EQ(e["details"]["columns"], json({19, 20}));
  EXPECT_NE(e["message"].get<std::string>().find("1958"), std::string::npos) << e;
  // ... year 99 is 1999, nine years before the clock: beyond the element-set age limit (366 days).
  e = expect_refused(post(edited(kTleLine1, 19, "99") + "\n" + kTleLine2 + "\n"), "epoch", 0);
  EXPECT_NE(e["message"].get<std::string>().find("1999-09-21"), std::string::npos) << e;
  // ... and one in the future beyond the ingest limit (10 days).
  expect_refused(post(edited(kTleLine1, 19, "08300.00000000") + "\n" + kTleLine2 + "\n"), "epoch", 0);
  // An unknown NORAD id, in the second set of the body: the first (valid) set is not stored either.
  const std::string unknown = edited(kTleLine1, 3, "25545") + "\n" + edited(kTleLine2, 3, "25545") + "\n";
  e = expect_refused(post(kTle + unknown), "norad_id", 1);
  EXPECT_NE(e["message"].get<std::string>().find("25545"), std::string::npos);
  // An SGP4 error: perigee below the surface (e = 0.1 at 16 rev/day), the satellite decays at once (code 6).
  e = expect_refused(post(replaced(replaced(kKvn, "ECCENTRICITY = .0006703", "ECCENTRICITY = .1"),
                                   "MEAN_MOTION = 15.72125391", "MEAN_MOTION = 16.0"),
                          "application/ccsds-omm"),
                     "sgp4", 0);
  EXPECT_NE(e["message"].get<std::string>().find("code 6"), std::string::npos) << e;
  // Not JSON, no set at all, a media type that is no element-set form.
  EXPECT_EQ(post("[{", "application/json").status, 400);
  expect_refused(post("\n\n"), "body", -1);
  expect_refused(post("[]", "application/json"), "body", -1);
  EXPECT_EQ(post(kTle, "image/png").status, 415);
  EXPECT_EQ(call("POST", "/api/v1/fleets/nope/element-sets", kTle, "", "text/plain").status, 404);
  EXPECT_EQ(post(kTle, "text/plain", "?step_s=5").status, 422);
  EXPECT_EQ(call("POST", "/api/v1/fleets/iss-fleet/element-sets", kTle, add_token("viewer"), "text/plain").status, 403);
  EXPECT_EQ(rows("state_vectors"), 0);
}

TEST_F(ElementSetApi, SatellitesCarryAUniqueNoradIdInTheAlpha5Range) {
  const json a5 = call_json("PUT", "/api/v1/fleets/iss-fleet/satellites/z",
                            {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 20.0}, {"norad_id", "Z9999"}},
                            201);
  EXPECT_EQ(a5["norad_id"], 339999);
  EXPECT_EQ(call_json("GET", "/api/v1/fleets/iss-fleet/satellites/iss", nullptr, 200)["norad_id"], 25544);
  for (const json& bad : {json(0), json(340000), json(-1), json("I0001"), json(1.5), json(true)}) {
    call_json("PUT", "/api/v1/fleets/iss-fleet/satellites/bad",
              {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 20.0}, {"norad_id", bad}}, 422);
  }
  call_json("PUT", "/api/v1/fleets/iss-fleet/satellites/twin",
            {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 20.0}, {"norad_id", 25544}}, 409);
  // Cleared with null.
  const json cleared =
      call_json("PUT", "/api/v1/fleets/iss-fleet/satellites/z",
                {{"mass_kg", 5.0}, {"bc_low_kg_m2", 50.0}, {"bc_high_kg_m2", 20.0}, {"norad_id", nullptr}}, 200);
  EXPECT_TRUE(cleared["norad_id"].is_null());
}

TEST_F(ElementSetApi, ACycleReadsTheStatesAsTle) {
  ASSERT_EQ(post(kTle).status, 201);
  const json submitted = call_json("POST", "/api/v1/fleets/iss-fleet/cycles", {{"cycle_epoch", "2008-09-21T00:00:00Z"}},
                                   202);
  const json job = wait_job(submitted["job_id"].get<std::int64_t>());
  ASSERT_EQ(job["status"], "succeeded") << job.dump();
  const json plan = call_json("GET", "/api/v1/fleets/iss-fleet/plans/" +
                                         std::to_string(job["result"]["plan_version"].get<std::int64_t>()),
                              nullptr, 200);
  const json& od = plan["inputs"]["od"];
  ASSERT_EQ(od.size(), 1u) << plan.dump();
  EXPECT_EQ(od[0]["od_source"], "tle");
  EXPECT_EQ(od[0]["epoch"], "2008-09-20T13:55:40.104192Z");  // the latest state of the grid before the cycle
}

}  // namespace
}  // namespace dragfleet::service::testing
