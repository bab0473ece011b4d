#include "services/daemon/job_queue.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <limits>

#include "services/daemon/json_io.hpp"
#include "storage/transaction.hpp"

namespace dragfleet::service {

class JobQueue::Control final : public JobControl {
 public:
  Control(JobQueue& queue, std::int64_t id) : queue_(queue), id_(id) {}
  bool cancel_requested() const override { return queue_.cancelled(id_); }
  void report_progress(const nlohmann::json& progress) override {
    // At most ~5 writes per second: progress is for people watching, not a log.
    const auto now = std::chrono::steady_clock::now();
    if (written_ && now - last_ < std::chrono::milliseconds(200)) return;
    written_ = true;
    last_ = now;
    try {
      auto lease = queue_.pool_.acquire();
      storage::JobRepository(lease.db()).set_progress(id_, progress.dump());
    } catch (const std::exception& e) {
      spdlog::warn("job {}: progress not stored: {}", id_, e.what());
    }
  }

 private:
  JobQueue& queue_;
  std::int64_t id_;
  bool written_ = false;
  std::chrono::steady_clock::time_point last_;
};

JobQueue::JobQueue(storage::ConnectionPool& pool, const Clock& clock, Metrics& metrics, std::size_t workers)
    : pool_(pool), clock_(clock), metrics_(metrics), worker_count_(workers == 0 ? 1 : workers) {}

JobQueue::~JobQueue() { stop(); }

void JobQueue::register_kind(const std::string& kind, Work work) { work_[kind] = std::move(work); }

void JobQueue::register_reconciler(const std::string& kind, Reconcile reconcile) {
  reconcilers_[kind] = std::move(reconcile);
}

void JobQueue::reconcile(storage::Database& db, const std::vector<storage::JobRecord>& ended) {
  for (const auto& [kind, settle] : reconcilers_) {
    std::vector<storage::JobRecord> of_kind;
    for (const auto& j : ended) {
      if (j.kind == kind) of_kind.push_back(j);
    }
    settle(db, of_kind);
  }
}

void JobQueue::enqueue(std::int64_t job_id) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(job_id);
  }
  wake_.notify_one();
  publish_metrics();
}

void JobQueue::request_cancel(std::int64_t job_id) {
  std::lock_guard lock(mutex_);
  cancel_.insert(job_id);
}

bool JobQueue::cancelled(std::int64_t id) const {
  std::lock_guard lock(mutex_);
  return stopping_ || cancel_.count(id) != 0;
}

std::size_t JobQueue::depth() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

std::size_t JobQueue::running() const {
  std::lock_guard lock(mutex_);
  return running_.size();
}

void JobQueue::publish_metrics() {
  std::lock_guard lock(mutex_);
  metrics_.set_jobs(static_cast<std::int64_t>(queue_.size()), static_cast<std::int64_t>(running_.size()));
}

void JobQueue::start() {
  {
    std::lock_guard lock(mutex_);
    if (started_) return;  // (recovery would fail the jobs this run is running)
  }
  std::vector<std::int64_t> requeue;
  std::size_t interrupted = 0;
  {
    auto lease = pool_.acquire();
    storage::Transaction tx(lease.db());
    storage::JobRepository repo(lease.db());
    std::vector<std::int64_t> running;
    for (const auto& j : repo.list(std::string("running"), std::numeric_limits<std::int64_t>::max())) {
      running.push_back(j.id);
    }
    requeue = repo.recover_after_restart(clock_.now_iso());
    std::vector<storage::JobRecord> ended;
    for (const auto id : running) {
      if (auto j = repo.find(id)) ended.push_back(*j);
    }
    interrupted = ended.size();
    reconcile(lease.db(), ended);
    tx.commit();
  }
  if (interrupted > 0) spdlog::warn("jobs: {} job(s) of the previous run were interrupted and are failed", interrupted);
  {
    std::lock_guard lock(mutex_);
    if (started_) return;
    started_ = true;
    stopping_ = false;
    for (const auto id : requeue) queue_.push_back(id);
  }
  if (!requeue.empty()) spdlog::info("jobs: {} queued job(s) of the previous run requeued", requeue.size());
  for (std::size_t k = 0; k < worker_count_; ++k) workers_.emplace_back([this] { worker_loop(); });
  publish_metrics();
}

void JobQueue::stop() {
  {
    std::lock_guard lock(mutex_);
    if (!started_) return;
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) {
    if (t.joinable()) t.join();
  }
  workers_.clear();
  std::lock_guard lock(mutex_);
  started_ = false;
}

void JobQueue::worker_loop() {
  for (;;) {
    std::int64_t id = 0;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      id = queue_.front();
      queue_.pop_front();
      running_.insert(id);
    }
    publish_metrics();
    try {
      run_one(id);
    } catch (const std::exception& e) {
      spdlog::error("job {}: could not be run or recorded: {}", id, e.what());
    }
    {
      std::lock_guard lock(mutex_);
      running_.erase(id);
      cancel_.erase(id);
    }
    publish_metrics();
  }
}

void JobQueue::run_one(std::int64_t id) {
  std::optional<storage::JobRecord> job;
  {
    auto lease = pool_.acquire();
    storage::Transaction tx(lease.db());
    storage::JobRepository repo(lease.db());
    if (!repo.mark_running(id, clock_.now_iso())) {  // cancelled while queued: settle what it leaves behind
      if (auto cancelled = repo.find(id); cancelled && cancelled->status == "cancelled") {
        reconcile(lease.db(), {*cancelled});
      }
      tx.commit();
      if (commit_hook_) commit_hook_();
      return;
    }
    job = repo.find(id);
    tx.commit();
  }
  spdlog::info("job {} ({}) started", id, job->kind);
  JobOutcome outcome;
  const auto work = work_.find(job->kind);
  if (work == work_.end()) {
    outcome.error = "no worker for job kind '" + job->kind + "'";
  } else {
    Control control(*this, id);
    try {
      outcome = work->second(*job, control);
    } catch (const std::exception& e) {
      outcome = JobOutcome{};
      outcome.error = describe_error(e);
    }
  }
  auto finish = [&](const JobOutcome& o, bool with_writes) {
    auto lease = pool_.acquire();
    storage::Transaction tx(lease.db());
    nlohmann::json result_doc = o.result.value_or(nlohmann::json());
    if (with_writes && o.commit_with) o.commit_with(lease.db(), result_doc);
    const std::optional<std::string> result =
        result_doc.is_null()
            ? std::nullopt
            : std::optional<std::string>(result_doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    storage::JobRepository(lease.db()).finish(id, o.status, result, o.error, clock_.now_iso());
    tx.commit();
    if (commit_hook_) commit_hook_();
  };
  try {
    finish(outcome, true);
  } catch (const std::exception& e) {
    // The outcome's writes were rolled back: record the job as failed so that nobody waits for it.
    JobOutcome failed;
    failed.error = std::string("storing the outcome failed: ") + describe_error(e);
    finish(failed, false);
    outcome = std::move(failed);
  }
  metrics_.observe_job(job->kind, outcome.status);
  spdlog::info("job {} ({}) {}{}", id, job->kind, outcome.status, outcome.error ? ": " + *outcome.error : "");
}

}  // namespace dragfleet::service
