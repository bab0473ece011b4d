#pragma once
// The worker pool of the expensive request handlers (theta history, plan lists, ingest, ...): a few threads behind a
// bounded queue, so that those handlers never run on the HTTP I/O threads and the cheap routes (/healthz, GET
// commands) keep their latency while the heavy ones queue. A full queue refuses at once (try_submit returns false:
// the service answers 503 with Retry-After) instead of letting the backlog, and every client's wait, grow without
// bound. The threads run at a lower scheduling priority than the I/O threads, for the same reason.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dragfleet::service {

class ReadPool {
 public:
  /// `threads` >= 1 workers; at most `queue_limit` tasks wait (the running ones not counted).
  ReadPool(std::size_t threads, std::size_t queue_limit);
  ~ReadPool();
  ReadPool(const ReadPool&) = delete;
  ReadPool& operator=(const ReadPool&) = delete;

  /// Queues the task unless the queue is full or the pool is stopping. The task must not throw.
  bool try_submit(std::function<void()> task);
  /// Runs what is queued, then joins the threads; later submissions are refused. Idempotent.
  void stop();

  std::size_t depth() const;
  std::size_t queue_limit() const { return queue_limit_; }

 private:
  void work();

  const std::size_t queue_limit_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> queue_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace dragfleet::service
