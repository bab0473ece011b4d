#pragma once
// Jobs: long work (cycles, 3D maneuvers, phasing previews) that runs on the worker pool. The row is the truth the
// API serves (status, progress, result); the worker pool keeps only the queue order and the cancel flags.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "storage/database.hpp"

namespace dragfleet::storage {

struct JobRecord {
  std::int64_t id = 0;
  std::string kind;    //!< cycle | maneuver | phasing_preview
  std::optional<std::int64_t> fleet_id;
  std::string status;  //!< queued | running | succeeded | failed | cancelled
  std::string request_json = "{}";
  std::string progress_json = "{}";
  std::optional<std::string> result_json;
  std::optional<std::string> error;
  bool cancel_requested = false;
  std::string created_at;
  std::optional<std::string> started_at;
  std::optional<std::string> finished_at;
};

class JobRepository {
 public:
  explicit JobRepository(Database& db) : db_(db) {}

  std::int64_t insert(const JobRecord& job);
  std::optional<JobRecord> find(std::int64_t id);
  /// Newest first; status filter optional.
  /// Newest first; with `before_id`, only the older ones.
  std::vector<JobRecord> list(std::optional<std::string> status, std::int64_t limit,
                              std::optional<std::int64_t> before_id = std::nullopt);
  /// queued -> running; false if the job is no longer queued (cancelled meanwhile).
  bool mark_running(std::int64_t id, const std::string& started_at);
  void set_progress(std::int64_t id, const std::string& progress_json);
  void finish(std::int64_t id, const std::string& status, const std::optional<std::string>& result_json,
              const std::optional<std::string>& error, const std::string& finished_at);
  /// Sets the cancel flag; a queued job is cancelled at once. Returns the status afterwards.
  std::string request_cancel(std::int64_t id, const std::string& now);
  /// After a restart: jobs left running are failed (their work was lost); queued ones are returned for requeueing.
  std::vector<std::int64_t> recover_after_restart(const std::string& now);
  std::int64_t count_with_status(const std::string& status);
  /// A queued or running job of this kind for the fleet, if any.
  std::optional<std::int64_t> active_job(const std::string& kind, std::int64_t fleet_id);

 private:
  Database& db_;
};

}  // namespace dragfleet::storage
