#pragma once
// The worker pool of long jobs (cycles, maneuvers, previews): never the I/O threads. A job is a row in the jobs
// table (created by the handler in its request transaction, then enqueued here after commit); a worker marks it
// running, runs the work registered for its kind, and stores the outcome and the job's final status in one
// transaction. Cancel: the handler sets the row's flag (a queued job is cancelled at once) and request_cancel()
// raises the in-memory flag the running work polls through JobControl. After a restart, start() fails the jobs
// that were running (their work was lost), settles what they leave behind (each kind's reconciler: a maneuver
// still `planning`, a cycle without a run record) and requeues the queued ones.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "services/daemon/clock.hpp"
#include "services/daemon/job_control.hpp"
#include "services/daemon/metrics.hpp"
#include "storage/connection_pool.hpp"
#include "storage/job_repository.hpp"

namespace dragfleet::service {

struct JobOutcome {
  std::string status = "failed";  //!< succeeded | failed | cancelled
  std::optional<nlohmann::json> result;
  std::optional<std::string> error;
  /// Writes that belong to the outcome (a new plan, a cycle-run record), run in the transaction that finishes
  /// the job, so both land or neither does; they may add to the result (the new plan's version).
  std::function<void(storage::Database&, nlohmann::json& result)> commit_with;
};

class JobQueue {
 public:
  using Work = std::function<JobOutcome(const storage::JobRecord& job, JobControl& control)>;

  JobQueue(storage::ConnectionPool& pool, const Clock& clock, Metrics& metrics, std::size_t workers);
  ~JobQueue();
  JobQueue(const JobQueue&) = delete;
  JobQueue& operator=(const JobQueue&) = delete;

  void register_kind(const std::string& kind, Work work);
  /// Settles the objects of jobs of `kind` that ended without their work's outcome, in the transaction that finds
  /// them: at start(), after the jobs the restart found running are failed ("interrupted"), with those jobs of the
  /// kind (re-read: failed, error, finished_at); and when a worker drops a job cancelled while queued, with that
  /// job. A reconciler may also sweep for objects left by earlier runs (it is called at every start, also with
  /// no jobs).
  using Reconcile = std::function<void(storage::Database& db, const std::vector<storage::JobRecord>& ended)>;
  void register_reconciler(const std::string& kind, Reconcile reconcile);
  /// Called after each transaction that finishes a job has committed (cache invalidation).
  void set_commit_hook(std::function<void()> hook) { commit_hook_ = std::move(hook); }
  /// Call after the job row is committed.
  void enqueue(std::int64_t job_id);
  void request_cancel(std::int64_t job_id);
  /// Recovers the jobs of a previous run, then starts the workers.
  void start();
  /// Raises every cancel flag, lets the workers finish their current job, joins them.
  void stop();
  std::size_t depth() const;
  std::size_t running() const;

 private:
  class Control;
  void worker_loop();
  void run_one(std::int64_t id);
  bool cancelled(std::int64_t id) const;
  void publish_metrics();

  storage::ConnectionPool& pool_;
  const Clock& clock_;
  Metrics& metrics_;
  std::size_t worker_count_;
  void reconcile(storage::Database& db, const std::vector<storage::JobRecord>& ended);

  std::map<std::string, Work> work_;
  std::map<std::string, Reconcile> reconcilers_;
  std::function<void()> commit_hook_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::int64_t> queue_;
  std::set<std::int64_t> cancel_;
  std::set<std::int64_t> running_;
  bool stopping_ = false;
  bool started_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace dragfleet::service
