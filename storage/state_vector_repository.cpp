#include "storage/state_vector_repository.hpp"

#include <cmath>

namespace dragfleet::storage {

namespace {

constexpr std::string_view kColumns =
    "id, satellite_id, epoch_tai_ns, epoch_utc, rx_m, ry_m, rz_m, vx_m_s, vy_m_s, vz_m_s, source_frame, upload_id, "
    "od_source";

StateVectorRecord read_vector(const Statement& s) {
  StateVectorRecord r;
  r.id = s.column_int64(0);
  r.satellite_id = s.column_int64(1);
  r.epoch_tai_ns = s.column_int64(2);
  r.epoch_utc = s.column_text(3);
  r.r_eci_m = astro::Vec3(s.column_double(4), s.column_double(5), s.column_double(6));
  r.v_eci_m_s = astro::Vec3(s.column_double(7), s.column_double(8), s.column_double(9));
  r.source_frame = s.column_text(10);
  r.upload_id = s.column_int64(11);
  r.od_source = s.column_text(12);
  return r;
}

bool same_vector(const StateVectorRecord& a, const StateVectorRecord& b, DuplicateTolerance tol) {
  return (a.r_eci_m - b.r_eci_m).cwiseAbs().maxCoeff() <= tol.position_m &&
         (a.v_eci_m_s - b.v_eci_m_s).cwiseAbs().maxCoeff() <= tol.velocity_m_s;
}

}  // namespace

std::int64_t StateVectorRepository::insert_upload(const UploadRecord& u) {
  Statement s = db_.prepare(
      "INSERT INTO ephemeris_uploads (received_at, format, originator, body_sha256, accepted, duplicate, rejected) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  s.bind(1, u.received_at).bind(2, u.format).bind(3, u.originator).bind(4, u.body_sha256);
  s.bind(5, u.accepted).bind(6, u.duplicate).bind(7, u.rejected);
  s.run();
  return db_.last_insert_rowid();
}

void StateVectorRepository::update_upload_counts(std::int64_t upload_id, std::int64_t accepted,
                                                 std::int64_t duplicate, std::int64_t rejected) {
  Statement s =
      db_.prepare("UPDATE ephemeris_uploads SET accepted = ?2, duplicate = ?3, rejected = ?4 WHERE id = ?1");
  s.bind(1, upload_id).bind(2, accepted).bind(3, duplicate).bind(4, rejected);
  s.run();
}

std::vector<InsertOutcome> StateVectorRepository::insert(std::vector<StateVectorRecord>& records,
                                                         DuplicateTolerance tolerance) {
  std::vector<InsertOutcome> out;
  out.reserve(records.size());
  // ON CONFLICT DO NOTHING keeps the stored row; a zero change count then tells duplicate/conflict apart by
  // comparing with the stored values. One prepared statement for the whole batch.
  Statement ins = db_.prepare(
      "INSERT INTO state_vectors (satellite_id, epoch_tai_ns, epoch_utc, rx_m, ry_m, rz_m, vx_m_s, vy_m_s, vz_m_s, "
      "source_frame, upload_id, od_source) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12) "
      "ON CONFLICT (satellite_id, epoch_tai_ns) DO NOTHING");
  for (StateVectorRecord& r : records) {
    ins.reset();
    ins.bind(1, r.satellite_id).bind(2, r.epoch_tai_ns).bind(3, r.epoch_utc);
    ins.bind(4, r.r_eci_m.x()).bind(5, r.r_eci_m.y()).bind(6, r.r_eci_m.z());
    ins.bind(7, r.v_eci_m_s.x()).bind(8, r.v_eci_m_s.y()).bind(9, r.v_eci_m_s.z());
    ins.bind(10, r.source_frame).bind(11, r.upload_id).bind(12, r.od_source);
    ins.run();
    if (db_.changes() == 1) {
      r.id = db_.last_insert_rowid();
      out.push_back(InsertOutcome::kInserted);
      continue;
    }
    const std::optional<StateVectorRecord> stored = find(r.satellite_id, r.epoch_tai_ns);
    out.push_back(stored && same_vector(*stored, r, tolerance) ? InsertOutcome::kDuplicate
                                                                : InsertOutcome::kConflict);
  }
  return out;
}

InsertOutcome StateVectorRepository::insert_covariance(CovarianceRecord& r) {
  Statement ins = db_.prepare(
      "INSERT INTO covariances (satellite_id, epoch_tai_ns, epoch_utc, frame, lower_si, upload_id) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6) ON CONFLICT (satellite_id, epoch_tai_ns, frame) DO NOTHING");
  ins.bind(1, r.satellite_id).bind(2, r.epoch_tai_ns).bind(3, r.epoch_utc).bind(4, r.frame);
  ins.bind(5, r.lower_si_json).bind(6, r.upload_id);
  ins.run();
  if (db_.changes() == 1) {
    r.id = db_.last_insert_rowid();
    return InsertOutcome::kInserted;
  }
  Statement q = db_.prepare(
      "SELECT lower_si FROM covariances WHERE satellite_id = ?1 AND epoch_tai_ns = ?2 AND frame = ?3");
  q.bind(1, r.satellite_id).bind(2, r.epoch_tai_ns).bind(3, r.frame);
  return q.step() && q.column_text(0) == r.lower_si_json ? InsertOutcome::kDuplicate : InsertOutcome::kConflict;
}

std::optional<StateVectorRecord> StateVectorRepository::find(std::int64_t satellite_id, std::int64_t epoch_tai_ns) {
  Statement s = db_.prepare("SELECT " + std::string(kColumns) +
                            " FROM state_vectors WHERE satellite_id = ?1 AND epoch_tai_ns = ?2");
  s.bind(1, satellite_id).bind(2, epoch_tai_ns);
  if (!s.step()) return std::nullopt;
  return read_vector(s);
}

std::optional<StateVectorRecord> StateVectorRepository::latest_at_or_before(std::int64_t satellite_id,
                                                                            std::int64_t epoch_tai_ns) {
  Statement s = db_.prepare("SELECT " + std::string(kColumns) +
                            " FROM state_vectors WHERE satellite_id = ?1 AND epoch_tai_ns <= ?2 "
                            "ORDER BY epoch_tai_ns DESC LIMIT 1");
  s.bind(1, satellite_id).bind(2, epoch_tai_ns);
  if (!s.step()) return std::nullopt;
  return read_vector(s);
}

std::vector<StateVectorRecord> StateVectorRepository::list(std::int64_t satellite_id, std::int64_t from_tai_ns,
                                                           std::int64_t to_tai_ns, std::int64_t limit) {
  Statement s = db_.prepare("SELECT " + std::string(kColumns) +
                            " FROM state_vectors WHERE satellite_id = ?1 AND epoch_tai_ns >= ?2 AND epoch_tai_ns < ?3 "
                            "ORDER BY epoch_tai_ns LIMIT ?4");
  s.bind(1, satellite_id).bind(2, from_tai_ns).bind(3, to_tai_ns).bind(4, limit);
  std::vector<StateVectorRecord> out;
  while (s.step()) out.push_back(read_vector(s));
  return out;
}

std::int64_t StateVectorRepository::count() { return db_.scalar_int64("SELECT COUNT(*) FROM state_vectors"); }

std::int64_t StateVectorRepository::count_for(std::int64_t satellite_id) {
  Statement s = db_.prepare("SELECT COUNT(*) FROM state_vectors WHERE satellite_id = ?1");
  s.bind(1, satellite_id);
  s.step();
  return s.column_int64(0);
}

std::int64_t StateVectorRepository::covariance_count_for(std::int64_t satellite_id) {
  Statement s = db_.prepare("SELECT COUNT(*) FROM covariances WHERE satellite_id = ?1");
  s.bind(1, satellite_id);
  s.step();
  return s.column_int64(0);
}

}  // namespace dragfleet::storage
