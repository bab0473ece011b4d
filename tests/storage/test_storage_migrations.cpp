// storage/migrations.cpp, version 3 (issue 23): a database written by the version-2 schema, with rows in every
// table, migrated to the latest schema keeps every row and every value (ephemeris_uploads is rebuilt to widen its
// format CHECK), keeps its foreign keys and indexes, and marks the existing OD states with the source their upload
// implies. Then the new columns and element_sets through the repositories. Real SQLite files (no mock).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "storage/database.hpp"
#include "storage/element_set_repository.hpp"
#include "storage/fleet_repository.hpp"
#include "storage/migrations.hpp"
#include "storage/state_vector_repository.hpp"
#include "storage/transaction.hpp"
#include "tests/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace dragfleet::storage;

namespace {

using dragfleet::testing::TempDir;

/// The schema as version 2 of dragfleet left it: migrations 1 and 2 applied, recorded as migrate() records them.
void migrate_to_v2(Database& db) {
  Transaction tx(db);
  db.execute(
      "CREATE TABLE schema_version (version INTEGER PRIMARY KEY, description TEXT NOT NULL, applied_at TEXT NOT NULL)");
  for (const Migration& m : migrations()) {
    if (m.version > 2) break;
    db.execute(m.sql);
    Statement s = db.prepare("INSERT INTO schema_version (version, description, applied_at) VALUES (?1, ?2, 'v2')");
    s.bind(1, m.version).bind(2, m.description);
    s.run();
  }
  tx.commit();
}

// One or more rows in every table of version 2, written with the SQL of that version (the repositories speak
// version 3).
constexpr std::string_view kV2Rows = R"SQL(
INSERT INTO fleets (id, name, method, settings, created_at, updated_at) VALUES
  (1, 'demo', 'phasing', '{"horizon_days": 60}', 't0', 't0'), (2, 'pair', 'lqr', '{}', 't0', 't0');
INSERT INTO satellites (id, fleet_id, name, mass_kg, bc_low_kg_m2, bc_high_kg_m2, oem_object_id, created_at,
                        updated_at) VALUES
  (10, 1, 'sat-a', 5.0, 50.0, 15.0, '2024-001A', 't0', 't0'), (11, 1, 'sat-b', 5.0, 51.0, 16.0, NULL, 't0', 't0'),
  (12, 2, 'chaser', 4.0, NULL, NULL, NULL, 't0', 't0');
INSERT INTO slot_plans (id, fleet_id, version, kind, angles_deg, created_at) VALUES (20, 1, 1, 'equal', '[]', 't0');
INSERT INTO ephemeris_uploads (id, received_at, format, originator, body_sha256, accepted, duplicate, rejected)
  VALUES (30, 't1', 'oem', 'OPS', 'aa', 2, 0, 0), (31, 't2', 'json', NULL, 'bb', 2, 1, 3);
INSERT INTO state_vectors (id, satellite_id, epoch_tai_ns, epoch_utc, rx_m, ry_m, rz_m, vx_m_s, vy_m_s, vz_m_s,
                           source_frame, upload_id) VALUES
  (40, 10, 1000, 'e1', 6778137.5, 0.25, -1.0, 0.0, 7668.5, 0.125, 'EME2000', 30),
  (41, 11, 1000, 'e1', 6778200.0, 1.0, 2.0, 3.0, 7668.0, 4.0, 'EME2000', 30),
  (42, 10, 2000, 'e2', 6778100.0, 5.0, 6.0, 7.0, 7669.0, 8.0, 'GCRF', 31),
  (43, 12, 2000, 'e2', 6878100.0, 9.0, 10.0, 11.0, 7600.0, 12.0, 'GCRF', 31);
INSERT INTO covariances (id, satellite_id, epoch_tai_ns, epoch_utc, frame, lower_si, upload_id)
  VALUES (50, 10, 1000, 'e1', 'GCRF', '[1,0,1,0,0,1,0,0,0,1,0,0,0,0,1,0,0,0,0,0,1]', 30);
INSERT INTO jobs (id, kind, fleet_id, status, created_at) VALUES (60, 'cycle', 1, 'succeeded', 't3');
INSERT INTO plans (id, fleet_id, version, kind, method, runner, cycle_epoch_tai_ns, effective_from_tai_ns, inputs,
                   outputs, job_id, created_at, campaign_state) VALUES
  (70, 1, 1, 'cycle', 'phasing', 'phasing', 2000, 2000, '{}', '{}', 60, 't3', '{"cycles": 1}');
INSERT INTO acks (id, plan_id, satellite_id, acked_at, uploader) VALUES (80, 70, 10, 't4', 'ops');
INSERT INTO commands (id, plan_id, satellite_id, kind, start_tai_ns, end_tai_ns, start_utc, end_utc, ack_id)
  VALUES (90, 70, 10, 'high_drag', 3000, 4000, 's', 'e', 80), (91, 70, 11, 'high_drag', 3000, 5000, 's', 'e', NULL);
INSERT INTO cycle_runs (id, fleet_id, job_id, trigger, cycle_epoch_tai_ns, cycle_epoch_utc, status, message, plan_id,
                        started_at, finished_at, duration_s)
  VALUES (100, 1, 60, 'manual', 2000, 'e2', 'succeeded', 'ok', 70, 't3', 't3', 1.5);
INSERT INTO maneuvers (id, fleet_id, job_id, chief_satellite_id, deputy_satellite_id, request, status, created_at,
                       updated_at) VALUES (110, 2, 60, 12, 12, '{}', 'planned', 't5', 't5');
INSERT INTO api_tokens (id, token_sha256, role, name, created_at) VALUES (120, 'cc', 'operator', 'ops', 't0');
)SQL";

const std::vector<std::string> kV2Tables = {"fleets",     "satellites", "slot_plans", "ephemeris_uploads",
                                            "state_vectors", "covariances", "jobs",   "plans",
                                            "acks",       "commands",   "cycle_runs", "maneuvers",
                                            "api_tokens"};

/// Every row of a table as text, in rowid order, over the columns version 2 had (so that new columns do not count).
std::vector<std::string> dump(Database& db, const std::string& table, const std::string& columns) {
  Statement s = db.prepare("SELECT quote(" + columns + ") FROM " + table + " ORDER BY id");
  std::vector<std::string> out;
  while (s.step()) out.push_back(s.column_text(0));
  return out;
}

/// The column list of a table, joined for dump() into one text per row.
std::string v2_columns(Database& db, const std::string& table) {
  Statement s = db.prepare("SELECT name FROM pragma_table_info('" + table + "') ORDER BY cid");
  std::string out;
  while (s.step()) out += (out.empty() ? "" : ") || ', ' || quote(") + s.column_text(0);
  return out;
}

TEST(StorageMigrationV3, AVersion2DatabaseWithDataKeepsEveryRow) {
  TempDir dir;
  const std::string path = dir.file("v2.db");
  std::map<std::string, std::string> columns;
  std::map<std::string, std::vector<std::string>> before;
  {
    Database db(path);
    migrate_to_v2(db);
    ASSERT_EQ(current_schema_version(db), 2);
    Transaction tx(db);
    db.execute(kV2Rows);
    tx.commit();
    for (const auto& t : kV2Tables) {
      columns[t] = v2_columns(db, t);
      before[t] = dump(db, t, columns[t]);
      ASSERT_FALSE(before[t].empty()) << t;
    }
  }
  Database db(path);
  EXPECT_EQ(migrate(db, "2024-06-01T00:00:00Z"), latest_schema_version());
  EXPECT_GE(latest_schema_version(), 3);
  for (const auto& t : kV2Tables) EXPECT_EQ(dump(db, t, columns[t]), before[t]) << t;

  // The rebuilt table accepts the new formats, still refuses others, and is still the parent of the OD rows.
  EXPECT_EQ(db.scalar_int64("SELECT COUNT(*) FROM pragma_foreign_key_check"), 0);
  EXPECT_EQ(db.scalar_int64("PRAGMA foreign_keys"), 1);
  db.execute("INSERT INTO ephemeris_uploads (received_at, format, body_sha256, accepted, duplicate, rejected) "
             "VALUES ('t6', 'omm_json', 'dd', 0, 0, 0)");
  EXPECT_THROW(db.execute("INSERT INTO ephemeris_uploads (received_at, format, body_sha256, accepted, duplicate, "
                          "rejected) VALUES ('t6', 'sp3', 'ee', 0, 0, 0)"),
               ConstraintViolation);
  EXPECT_THROW(db.execute("DELETE FROM ephemeris_uploads WHERE id = 30"), ConstraintViolation);
  EXPECT_THROW(db.execute("INSERT INTO state_vectors (satellite_id, epoch_tai_ns, epoch_utc, rx_m, ry_m, rz_m, "
                          "vx_m_s, vy_m_s, vz_m_s, source_frame, upload_id) VALUES (10, 9, 'e', 7e6, 0, 0, 0, 7e3, 0, "
                          "'GCRF', 999)"),
               ConstraintViolation);
  for (const char* child : {"state_vectors", "covariances", "element_sets"}) {
    Statement refs = db.prepare(std::string("SELECT COUNT(*) FROM pragma_foreign_key_list('") + child +
                                "') WHERE \"table\" = 'ephemeris_uploads' AND \"from\" = 'upload_id'");
    refs.step();
    EXPECT_EQ(refs.column_int64(0), 1) << child;
  }
  EXPECT_EQ(db.scalar_int64("SELECT COUNT(*) FROM sqlite_master WHERE name = 'ephemeris_uploads_v3'"), 0);
  // The indexes of version 2 are still there, with the new ones.
  for (const char* index : {"satellites_by_oem_object_id", "satellites_by_oem_object_name", "jobs_by_status",
                            "commands_by_plan", "cycle_runs_by_fleet", "satellites_by_norad_id",
                            "element_sets_by_fleet"}) {
    Statement s = db.prepare("SELECT COUNT(*) FROM sqlite_master WHERE type = 'index' AND name = ?1");
    s.bind(1, std::string_view(index));
    s.step();
    EXPECT_EQ(s.column_int64(0), 1) << index;
  }

  // Existing OD: the OEM upload's states are oem (oem_covariance where a covariance has the same epoch), the JSON
  // upload's gps.
  EXPECT_EQ(dump(db, "state_vectors", "id) || ', ' || quote(od_source"),
            (std::vector<std::string>{"40, 'oem_covariance'", "41, 'oem'", "42, 'gps'", "43, 'gps'"}));
  StateVectorRepository vectors(db);
  EXPECT_EQ(vectors.find(10, 1000)->od_source, "oem_covariance");
  EXPECT_EQ(vectors.find(11, 1000)->od_source, "oem");
  EXPECT_EQ(vectors.find(10, 2000)->od_source, "gps");
  EXPECT_EQ(vectors.find(12, 2000)->od_source, "gps");
  EXPECT_DOUBLE_EQ(vectors.find(10, 1000)->r_eci_m.x(), 6778137.5);
  // Satellites have no NORAD id until one is set.
  EXPECT_FALSE(FleetRepository(db).find_satellite_by_id(10)->norad_id.has_value());
  // Migrating again changes nothing.
  EXPECT_EQ(migrate(db, "2024-06-02T00:00:00Z"), latest_schema_version());
  for (const auto& t : kV2Tables) {
    if (t != "ephemeris_uploads") {
      EXPECT_EQ(dump(db, t, columns[t]), before[t]) << t;
    }
  }
}

TEST(StorageMigrationV3, NoradIdsAreUniqueWithinAFleetAndInTheAlpha5Range) {
  Database db(":memory:");
  migrate(db, "now");
  FleetRepository repo(db);
  FleetRecord f;
  f.method = "phasing";
  f.created_at = f.updated_at = "t";
  f.name = "a";
  const auto fa = repo.insert_fleet(f);
  f.name = "b";
  const auto fb = repo.insert_fleet(f);
  auto sat = [&](std::int64_t fleet, const std::string& name, std::optional<std::int64_t> norad) {
    SatelliteRecord s;
    s.fleet_id = fleet;
    s.name = name;
    s.mass_kg = 5.0;
    s.norad_id = norad;
    s.created_at = s.updated_at = "t";
    repo.upsert_satellite(s);
    return s;
  };
  const auto iss = sat(fa, "iss", 25544);
  sat(fa, "none-1", std::nullopt);
  sat(fa, "none-2", std::nullopt);
  sat(fb, "iss-too", 25544);  // another fleet may hold the same object
  EXPECT_THROW(sat(fa, "twin", 25544), ConstraintViolation);
  EXPECT_THROW(sat(fa, "zero", 0), ConstraintViolation);
  EXPECT_THROW(sat(fa, "beyond", 340000), ConstraintViolation);
  EXPECT_EQ(sat(fa, "alpha5", 339999).norad_id, 339999);
  EXPECT_EQ(repo.find_satellite_by_norad_id(fa, 25544)->id, iss.id);
  EXPECT_EQ(repo.find_satellite(fa, "iss")->norad_id, 25544);
  EXPECT_FALSE(repo.find_satellite_by_norad_id(fa, 1).has_value());
}

TEST(ElementSetStorage, DuplicatesAreIdempotentAndConflictsAreReported) {
  Database db(":memory:");
  migrate(db, "now");
  db.execute("INSERT INTO fleets (id, name, method, created_at, updated_at) VALUES (1, 'f', 'phasing', 't', 't')");
  db.execute("INSERT INTO satellites (id, fleet_id, name, mass_kg, created_at, updated_at, norad_id) "
             "VALUES (2, 1, 'iss', 5, 't', 't', 25544)");
  StateVectorRepository vectors(db);
  UploadRecord u;
  u.received_at = "t";
  u.format = "tle";
  u.body_sha256 = "ab";
  const auto upload = vectors.insert_upload(u);
  ElementSetRecord e;
  e.fleet_id = 1;
  e.satellite_id = 2;
  e.norad_id = 25544;
  e.epoch_tai_ns = 1000;
  e.epoch_utc = "e";
  e.format = "tle";
  e.raw_text = "1 25544U ...\n2 25544 ...";
  e.mean_elements_json = R"({"eccentricity":0.0006})";
  e.received_at = "t";
  e.upload_id = upload;
  EXPECT_EQ(ElementSetRepository(db).insert(e), InsertOutcome::kInserted);
  EXPECT_GT(e.id, 0);
  ElementSetRecord again = e;
  EXPECT_EQ(ElementSetRepository(db).insert(again), InsertOutcome::kDuplicate);
  again.mean_elements_json = R"({"eccentricity":0.0007})";
  EXPECT_EQ(ElementSetRepository(db).insert(again), InsertOutcome::kConflict);
  e.format = "omm_xml";
  e.epoch_tai_ns = 2000;
  EXPECT_EQ(ElementSetRepository(db).insert(e), InsertOutcome::kInserted);
  e.format = "sp3";
  e.epoch_tai_ns = 3000;
  EXPECT_THROW(ElementSetRepository(db).insert(e), ConstraintViolation);
  const auto listed = ElementSetRepository(db).list(2, 0, 5000, 10);
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_EQ(listed[0].raw_text, "1 25544U ...\n2 25544 ...");
  EXPECT_EQ(listed[1].format, "omm_xml");
  EXPECT_EQ(ElementSetRepository(db).count_for(2), 2);
  // A state with an unknown source is refused.
  StateVectorRecord v;
  v.satellite_id = 2;
  v.epoch_tai_ns = 1000;
  v.epoch_utc = "e";
  v.r_eci_m = {7e6, 0, 0};
  v.v_eci_m_s = {0, 7.5e3, 0};
  v.source_frame = "TEME";
  v.upload_id = upload;
  v.od_source = "sp3";
  std::vector<StateVectorRecord> refused = {v};
  EXPECT_THROW(vectors.insert(refused), ConstraintViolation);
  v.od_source = "tle";
  std::vector<StateVectorRecord> accepted = {v};
  EXPECT_EQ(vectors.insert(accepted).front(), InsertOutcome::kInserted);
  EXPECT_EQ(vectors.find(2, 1000)->od_source, "tle");
}

}  // namespace
