#include "storage/job_repository.hpp"

namespace dragfleet::storage {

namespace {

constexpr std::string_view kColumns =
    "id, kind, fleet_id, status, request, progress, result, error, cancel_requested, created_at, started_at, "
    "finished_at";

JobRecord read_job(const Statement& s) {
  JobRecord j;
  j.id = s.column_int64(0);
  j.kind = s.column_text(1);
  j.fleet_id = s.column_optional_int64(2);
  j.status = s.column_text(3);
  j.request_json = s.column_text(4);
  j.progress_json = s.column_text(5);
  j.result_json = s.column_optional_text(6);
  j.error = s.column_optional_text(7);
  j.cancel_requested = s.column_int64(8) != 0;
  j.created_at = s.column_text(9);
  j.started_at = s.column_optional_text(10);
  j.finished_at = s.column_optional_text(11);
  return j;
}

}  // namespace

std::int64_t JobRepository::insert(const JobRecord& j) {
  Statement s = db_.prepare(
      "INSERT INTO jobs (kind, fleet_id, status, request, progress, created_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  s.bind(1, j.kind).bind(2, j.fleet_id).bind(3, j.status).bind(4, j.request_json).bind(5, j.progress_json);
  s.bind(6, j.created_at);
  s.run();
  return db_.last_insert_rowid();
}

std::optional<JobRecord> JobRepository::find(std::int64_t id) {
  Statement s = db_.prepare("SELECT " + std::string(kColumns) + " FROM jobs WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_job(s);
}

std::vector<JobRecord> JobRepository::list(std::optional<std::string> status, std::int64_t limit,
                                           std::optional<std::int64_t> before_id) {
  Statement s = db_.prepare("SELECT " + std::string(kColumns) +
                            " FROM jobs WHERE (?1 IS NULL OR status = ?1) AND (?3 IS NULL OR id < ?3) "
                            "ORDER BY id DESC LIMIT ?2");
  s.bind(1, status).bind(2, limit).bind(3, before_id);
  std::vector<JobRecord> out;
  while (s.step()) out.push_back(read_job(s));
  return out;
}

bool JobRepository::mark_running(std::int64_t id, const std::string& started_at) {
  Statement s = db_.prepare(
      "UPDATE jobs SET status = 'running', started_at = ?2 WHERE id = ?1 AND status = 'queued' "
      "AND cancel_requested = 0");
  s.bind(1, id).bind(2, started_at);
  s.run();
  return db_.changes() == 1;
}

void JobRepository::set_progress(std::int64_t id, const std::string& progress_json) {
  Statement s = db_.prepare("UPDATE jobs SET progress = ?2 WHERE id = ?1");
  s.bind(1, id).bind(2, progress_json);
  s.run();
}

void JobRepository::finish(std::int64_t id, const std::string& status, const std::optional<std::string>& result_json,
                           const std::optional<std::string>& error, const std::string& finished_at) {
  Statement s =
      db_.prepare("UPDATE jobs SET status = ?2, result = ?3, error = ?4, finished_at = ?5 WHERE id = ?1");
  s.bind(1, id).bind(2, status).bind(3, result_json).bind(4, error).bind(5, finished_at);
  s.run();
}

std::string JobRepository::request_cancel(std::int64_t id, const std::string& now) {
  Statement flag = db_.prepare(
      "UPDATE jobs SET cancel_requested = 1 WHERE id = ?1 AND status IN ('queued', 'running')");
  flag.bind(1, id);
  flag.run();
  Statement queued = db_.prepare(
      "UPDATE jobs SET status = 'cancelled', finished_at = ?2, error = 'cancelled before it started' "
      "WHERE id = ?1 AND status = 'queued'");
  queued.bind(1, id).bind(2, now);
  queued.run();
  const std::optional<JobRecord> job = find(id);
  return job ? job->status : std::string();
}

std::vector<std::int64_t> JobRepository::recover_after_restart(const std::string& now) {
  Statement fail = db_.prepare(
      "UPDATE jobs SET status = 'failed', finished_at = ?1, error = 'interrupted: the daemon stopped while the job "
      "was running' WHERE status = 'running'");
  fail.bind(1, now);
  fail.run();
  Statement q = db_.prepare("SELECT id FROM jobs WHERE status = 'queued' ORDER BY id");
  std::vector<std::int64_t> out;
  while (q.step()) out.push_back(q.column_int64(0));
  return out;
}

std::int64_t JobRepository::count_with_status(const std::string& status) {
  Statement s = db_.prepare("SELECT COUNT(*) FROM jobs WHERE status = ?1");
  s.bind(1, status);
  s.step();
  return s.column_int64(0);
}

std::optional<std::int64_t> JobRepository::active_job(const std::string& kind, std::int64_t fleet_id) {
  Statement s = db_.prepare(
      "SELECT id FROM jobs WHERE kind = ?1 AND fleet_id = ?2 AND status IN ('queued', 'running') ORDER BY id LIMIT 1");
  s.bind(1, kind).bind(2, fleet_id);
  if (!s.step()) return std::nullopt;
  return s.column_int64(0);
}

}  // namespace dragfleet::storage
