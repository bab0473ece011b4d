#include "services/daemon/read_pool.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace dragfleet::service {

namespace {
// Linux schedules each thread by its own nice value: at +10 (weight 110 against 1024) an I/O thread that wakes up
// takes the core from a worker at once, and the workers still get every cycle the I/O threads leave.
constexpr int kWorkerNice = 10;

void lower_own_priority() {
  const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
  (void)::setpriority(PRIO_PROCESS, tid, kWorkerNice);  // best effort: a refusal leaves the default priority
}
}  // namespace

ReadPool::ReadPool(std::size_t threads, std::size_t queue_limit) : queue_limit_(queue_limit) {
  if (threads == 0) threads = 1;
  threads_.reserve(threads);
  for (std::size_t k = 0; k < threads; ++k) threads_.emplace_back([this] { work(); });
}

ReadPool::~ReadPool() { stop(); }

bool ReadPool::try_submit(std::function<void()> task) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ || queue_.size() >= queue_limit_) return false;
    queue_.push_back(std::move(task));
  }
  wake_.notify_one();
  return true;
}

void ReadPool::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && threads_.empty()) return;
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

std::size_t ReadPool::depth() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

void ReadPool::work() {
  lower_own_priority();
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, and everything queued has run
      task = std::move(queue_.front());
      queue_.pop_front();
    }
    task();
  }
}

}  // namespace dragfleet::service
