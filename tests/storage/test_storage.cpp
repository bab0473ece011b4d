// storage: connection settings (WAL, synchronous=FULL, foreign keys), RAII transactions that roll back, schema
// migrations, and the repositories, on real files in a temporary directory and on ":memory:" (no mock database).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "storage/connection_pool.hpp"
#include "storage/database.hpp"
#include "storage/epoch_codec.hpp"
#include "storage/fleet_repository.hpp"
#include "storage/job_repository.hpp"
#include "storage/migrations.hpp"
#include "storage/plan_repository.hpp"
#include "storage/state_vector_repository.hpp"
#include "storage/token_repository.hpp"
#include "storage/transaction.hpp"
#include "tests/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace dragfleet;
using namespace dragfleet::storage;

namespace {

using dragfleet::testing::TempDir;

std::int64_t make_fleet(Database& db, const std::string& name) {
  FleetRepository repo(db);
  FleetRecord f;
  f.name = name;
  f.method = "phasing";
  f.created_at = f.updated_at = "2024-03-01T00:00:00.000Z";
  return repo.insert_fleet(f);
}

SatelliteRecord make_satellite(Database& db, std::int64_t fleet_id, const std::string& name) {
  FleetRepository repo(db);
  SatelliteRecord s;
  s.fleet_id = fleet_id;
  s.name = name;
  s.mass_kg = 5.0;
  s.bc_low_kg_m2 = 50.0;
  s.bc_high_kg_m2 = 15.0;
  s.created_at = s.updated_at = "2024-03-01T00:00:00.000Z";
  repo.upsert_satellite(s);
  return s;
}

StateVectorRecord vector_at(std::int64_t sat, std::int64_t upload, std::int64_t ns, double x) {
  StateVectorRecord v;
  v.satellite_id = sat;
  v.epoch_tai_ns = ns;
  v.epoch_utc = "t";
  v.r_eci_m = astro::Vec3(x, 0, 0);
  v.v_eci_m_s = astro::Vec3(0, 7600, 0);
  v.source_frame = "GCRF";
  v.upload_id = upload;
  return v;
}

std::int64_t make_upload(Database& db) {
  UploadRecord u;
  u.received_at = "2024-03-01T00:00:00.000Z";
  u.format = "json";
  u.body_sha256 = "00";
  return StateVectorRepository(db).insert_upload(u);
}

TEST(Database, FileDatabaseRunsInWalWithFullSync) {
  TempDir dir;
  Database db(dir.file("a.db"));
  EXPECT_EQ(db.journal_mode(), "wal");
  // PRAGMA synchronous: 2 = FULL (https://www.sqlite.org/pragma.html#pragma_synchronous).
  EXPECT_EQ(db.scalar_int64("PRAGMA synchronous"), 2);
  EXPECT_EQ(db.scalar_int64("PRAGMA foreign_keys"), 1);
}

TEST(Database, MemoryDatabaseWorks) {
  Database db(":memory:");
  EXPECT_EQ(migrate(db, "now"), latest_schema_version());
  EXPECT_EQ(db.journal_mode(), "memory");
}

TEST(Migrations, AreRecordedAndIdempotent) {
  TempDir dir;
  Database db(dir.file("m.db"));
  EXPECT_EQ(current_schema_version(db), 0);
  EXPECT_EQ(migrate(db, "2024-03-01T00:00:00Z"), latest_schema_version());
  EXPECT_EQ(migrate(db, "2024-03-02T00:00:00Z"), latest_schema_version());
  EXPECT_EQ(db.scalar_int64("SELECT COUNT(*) FROM schema_version"), static_cast<std::int64_t>(migrations().size()));
}

TEST(Migrations, RefuseADatabaseFromANewerProgram) {
  Database db(":memory:");
  migrate(db, "now");
  db.execute("INSERT INTO schema_version (version, description, applied_at) VALUES (999, 'future', 'now')");
  EXPECT_THROW(migrate(db, "now"), StorageError);
}

TEST(Transaction, RollsBackInTheDestructor) {
  Database db(":memory:");
  migrate(db, "now");
  {
    Transaction tx(db);
    make_fleet(db, "f1");
  }
  EXPECT_EQ(db.scalar_int64("SELECT COUNT(*) FROM fleets"), 0);
  try {
    Transaction tx(db);
    make_fleet(db, "f1");
    throw std::runtime_error("handler failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(db.scalar_int64("SELECT COUNT(*) FROM fleets"), 0);
  {
    Transaction tx(db);
    make_fleet(db, "f1");
    tx.commit();
  }
  EXPECT_EQ(db.scalar_int64("SELECT COUNT(*) FROM fleets"), 1);
}

TEST(Transaction, CommittedDataIsSeenByAnotherConnection) {
  TempDir dir;
  const std::string path = dir.file("c.db");
  Database a(path);
  migrate(a, "now");
  Database b(path);
  {
    Transaction tx(a);
    make_fleet(a, "f1");
    EXPECT_EQ(b.scalar_int64("SELECT COUNT(*) FROM fleets"), 0);  // WAL: readers see the last commit
    tx.commit();
  }
  EXPECT_EQ(b.scalar_int64("SELECT COUNT(*) FROM fleets"), 1);
}

TEST(Database, ConstraintViolationsAreTyped) {
  Database db(":memory:");
  migrate(db, "now");
  make_fleet(db, "f1");
  EXPECT_THROW(make_fleet(db, "f1"), ConstraintViolation);
  FleetRecord bad;
  bad.name = "f2";
  bad.method = "thrusters";
  bad.created_at = bad.updated_at = "now";
  EXPECT_THROW(FleetRepository(db).insert_fleet(bad), ConstraintViolation);
}

TEST(ConnectionPool, MemoryPoolHasOneConnection) {
  ConnectionPool pool(":memory:", 8);
  EXPECT_EQ(pool.size(), 1u);
  auto lease = pool.acquire();
  EXPECT_EQ(migrate(lease.db(), "now"), latest_schema_version());
}

// Epoch keys: exact round trip to the nanosecond, also before 2000 (negative keys) and for microsecond steps.
TEST(EpochCodec, RoundTripsToTheNanosecond) {
  const astro::Epoch e = astro::Epoch::parse_iso8601("2024-03-01T12:34:56.123456789Z");
  EXPECT_EQ(to_tai_ns(from_tai_ns(to_tai_ns(e))), to_tai_ns(e));
  EXPECT_NEAR(from_tai_ns(to_tai_ns(e)) - e, 0.0, 1e-9);
  const astro::Epoch old = astro::Epoch::parse_iso8601("1996-12-18T12:00:00.331Z");
  EXPECT_LT(to_tai_ns(old), 0);
  EXPECT_NEAR(from_tai_ns(to_tai_ns(old)) - old, 0.0, 1e-9);
  const astro::Epoch a = astro::Epoch::parse_iso8601("1996-12-18T12:01:00.331001Z");
  EXPECT_EQ(to_tai_ns(a) - to_tai_ns(old), 60'000'001'000);
  // J2000 TAI is key 0 by definition.
  EXPECT_EQ(to_tai_ns(astro::Epoch()), 0);
}

TEST(StateVectors, DuplicatesAreIdempotentAndConflictsAreReported) {
  Database db(":memory:");
  migrate(db, "now");
  const auto fleet = make_fleet(db, "f");
  const auto sat = make_satellite(db, fleet, "s1");
  const auto upload = make_upload(db);
  StateVectorRepository repo(db);
  std::vector<StateVectorRecord> first = {vector_at(sat.id, upload, 100, 7e6), vector_at(sat.id, upload, 200, 7e6)};
  const auto r1 = repo.insert(first);
  EXPECT_EQ(r1, (std::vector<InsertOutcome>{InsertOutcome::kInserted, InsertOutcome::kInserted}));
  std::vector<StateVectorRecord> again = {vector_at(sat.id, upload, 100, 7e6), vector_at(sat.id, upload, 200, 7e6 + 1),
                                          vector_at(sat.id, upload, 300, 7e6)};
  const auto r2 = repo.insert(again);
  EXPECT_EQ(r2, (std::vector<InsertOutcome>{InsertOutcome::kDuplicate, InsertOutcome::kConflict,
                                            InsertOutcome::kInserted}));
  EXPECT_EQ(repo.count_for(sat.id), 3);
  // The conflicting one did not overwrite.
  EXPECT_DOUBLE_EQ(repo.find(sat.id, 200)->r_eci_m.x(), 7e6);
  EXPECT_EQ(repo.latest_at_or_before(sat.id, 250)->epoch_tai_ns, 200);
  EXPECT_FALSE(repo.latest_at_or_before(sat.id, 50).has_value());
  EXPECT_EQ(repo.list(sat.id, 100, 300, 10).size(), 2u);
}

TEST(StateVectors, ForeignKeysAreEnforced) {
  Database db(":memory:");
  migrate(db, "now");
  const auto upload = make_upload(db);
  std::vector<StateVectorRecord> orphan = {vector_at(424242, upload, 1, 7e6)};
  EXPECT_THROW(StateVectorRepository(db).insert(orphan), ConstraintViolation);
}

TEST(Plans, CommandsInForceFollowThePlanVersions) {
  Database db(":memory:");
  migrate(db, "now");
  const auto fleet = make_fleet(db, "f");
  const auto s1 = make_satellite(db, fleet, "s1");
  PlanRepository plans(db);
  auto plan_at = [&](std::int64_t from, std::vector<std::pair<std::int64_t, std::int64_t>> windows) {
    PlanRecord p;
    p.fleet_id = fleet;
    p.kind = "cycle";
    p.method = "phasing";
    p.runner = "test";
    p.cycle_epoch_tai_ns = p.effective_from_tai_ns = from;
    p.inputs_json = p.outputs_json = "{}";
    p.created_at = "now";
    std::vector<CommandRecord> cmds;
    for (auto [a, b] : windows) {
      CommandRecord c;
      c.satellite_id = s1.id;
      c.kind = "high_drag";
      c.start_tai_ns = a;
      c.end_tai_ns = b;
      c.start_utc = std::string(1, 't');
      c.end_utc = c.start_utc;
      cmds.push_back(c);
    }
    return plans.insert_plan(p, cmds);
  };
  // Plan 1 from t=0 with windows [10,20) [90,120) [200,210); plan 2 from t=100 with [150,160).
  const auto p1 = plan_at(0, {{10, 20}, {90, 120}, {200, 210}});
  const auto p2 = plan_at(100, {{150, 160}});
  EXPECT_EQ(p1.version, 1);
  EXPECT_EQ(p2.version, 2);
  const auto in_force = plans.commands_in_force(fleet, 0, 1000, std::nullopt);
  // [200,210) of plan 1 is superseded by plan 2; [90,120) is clipped at 100.
  ASSERT_EQ(in_force.size(), 3u);
  EXPECT_EQ(in_force[0].command.start_tai_ns, 10);
  EXPECT_EQ(in_force[1].command.start_tai_ns, 90);
  EXPECT_EQ(in_force[1].end_in_force_tai_ns, 100);
  EXPECT_TRUE(in_force[1].clipped);
  EXPECT_EQ(in_force[2].plan_version, 2);
  EXPECT_EQ(plans.commands_in_force(fleet, 95, 155, s1.id).size(), 2u);
  // Acknowledgement marks once.
  AckRecord ack;
  ack.plan_id = p2.id;
  ack.satellite_id = s1.id;
  ack.acked_at = "now";
  ack.uploader = "u";
  const auto ack_id = plans.insert_ack(ack);
  EXPECT_EQ(plans.mark_acknowledged(ack_id, {in_force[2].command.id}), 1);
  EXPECT_EQ(plans.mark_acknowledged(ack_id, {in_force[2].command.id}), 0);
  EXPECT_TRUE(plans.commands_in_force(fleet, 0, 1000, std::nullopt)[2].acked_at.has_value());
}

TEST(Jobs, LifecycleCancelAndRecovery) {
  Database db(":memory:");
  migrate(db, "now");
  JobRepository jobs(db);
  JobRecord j;
  j.kind = "cycle";
  j.status = "queued";
  j.created_at = "now";
  const auto a = jobs.insert(j);
  const auto b = jobs.insert(j);
  const auto c = jobs.insert(j);
  EXPECT_TRUE(jobs.mark_running(a, "t1"));
  EXPECT_FALSE(jobs.mark_running(a, "t1"));
  EXPECT_EQ(jobs.request_cancel(b, "t2"), "cancelled");
  EXPECT_FALSE(jobs.mark_running(b, "t3"));
  EXPECT_EQ(jobs.request_cancel(a, "t2"), "running");
  EXPECT_TRUE(jobs.find(a)->cancel_requested);
  const auto requeue = jobs.recover_after_restart("t4");
  EXPECT_EQ(requeue, std::vector<std::int64_t>{c});
  EXPECT_EQ(jobs.find(a)->status, "failed");
}

TEST(Tokens, StoredByHashAndRevocable) {
  Database db(":memory:");
  migrate(db, "now");
  TokenRepository tokens(db);
  TokenRecord t;
  t.token_sha256 = "ab";
  t.role = "viewer";
  t.name = "dashboard";
  t.created_at = "now";
  const auto id = tokens.insert(t);
  EXPECT_TRUE(tokens.find_active_by_hash("ab").has_value());
  EXPECT_TRUE(tokens.revoke(id, "later"));
  EXPECT_FALSE(tokens.find_active_by_hash("ab").has_value());
  t.role = "admin";
  t.token_sha256 = "cd";
  EXPECT_THROW(tokens.insert(t), ConstraintViolation);
}

}  // namespace
