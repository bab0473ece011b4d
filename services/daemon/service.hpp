#pragma once
// The service: the pure request -> response handler (routing, authentication, roles, JSON errors, metrics) over
// the database, plus the background parts (job workers, daily scheduler). No sockets here: http_server.cpp feeds
// it, and tests call handle() directly.
#include <chrono>
#include <functional>
#include <memory>

#include "services/daemon/clock.hpp"
#include "services/daemon/config.hpp"
#include "services/daemon/http_message.hpp"
#include "services/daemon/job_queue.hpp"
#include "services/daemon/metrics.hpp"
#include "services/daemon/read_pool.hpp"
#include "services/daemon/router.hpp"
#include "services/daemon/runner_registry.hpp"
#include "services/daemon/scheduler.hpp"
#include "services/daemon/service_context.hpp"
#include "storage/connection_pool.hpp"

namespace dragfleet::service {

class Service {
 public:
  /// The database must be migrated (storage::migrate) before.
  Service(DaemonConfig config, std::shared_ptr<storage::ConnectionPool> pool, std::shared_ptr<const Clock> clock,
          RunnerRegistry runners);
  ~Service();
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  /// Never throws: every failure becomes a JSON error response (a client's mistake a 4xx, ours a 500).
  HttpResponse handle(const HttpRequest& request);
  /// What the HTTP server calls: a light route is handled at once on the calling (I/O) thread, a heavy one
  /// (Cost::kHeavy) on the worker pool, or answered 503 + Retry-After at once when the pool's queue is full.
  /// `done` is called exactly once, on whichever thread produced the response.
  void handle_async(HttpRequest request, std::function<void(HttpResponse)> done);

  /// Starts the job workers (recovering the jobs of a previous run) and, if configured, the scheduler.
  void start();
  /// Stops the scheduler and the job workers, and the heavy-request pool for good (after it has answered what it
  /// held: call it while the HTTP server's completions can still be posted, i.e. before the server is destroyed).
  void stop();

  Metrics& metrics() { return metrics_; }
  JobQueue& jobs() { return jobs_; }
  Scheduler& scheduler() { return scheduler_; }
  const Router& router() const { return router_; }

 private:
  HttpResponse dispatch(const HttpRequest& request, std::string& route);
  /// 503 overloaded with Retry-After: the worker pool's queue is full, or a request waited in it too long.
  HttpResponse overloaded() const;

  /// A heavy request that waited this long in the queue is answered 503 instead of being run.
  static constexpr std::chrono::seconds kMaxQueueWait{2};

  std::shared_ptr<storage::ConnectionPool> pool_;
  std::shared_ptr<const Clock> clock_;
  RunnerRegistry runners_;
  Metrics metrics_;
  JobQueue jobs_;
  ServiceContext ctx_;
  Router router_;
  Scheduler scheduler_;
  ReadPool reads_;
  bool started_ = false;
};

}  // namespace dragfleet::service
