#include "astro/core/parallel_for.hpp"

#include <pthread.h>

#include <chrono>
#include <string>
#include <thread>

#include "astro/core/errors.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define DRAGFLEET_CPU_RELAX() _mm_pause()
#else
#define DRAGFLEET_CPU_RELAX() std::atomic_signal_fence(std::memory_order_seq_cst)
#endif

namespace dragfleet::astro {

namespace detail {

namespace {

// How long a waiting thread spins before it sleeps on a futex: longer than the gap between the hand-offs of a
// fine-grained loop (~1 us between the control-authority profile's steps), short enough that two processes with
// two threads each on two cores (dragfleet montecarlo --jobs 2) do not spend their time slices spinning: a 1 ms
// spin doubled the wall time of such a pair.
constexpr std::chrono::nanoseconds kSpinFor{10000};

/// Spins until ready() or kSpinFor has passed; returns ready().
template <class Ready>
bool spin_until(Ready ready) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    for (int k = 0; k < 16; ++k) {
      if (ready()) return true;
      DRAGFLEET_CPU_RELAX();
    }
    if (std::chrono::steady_clock::now() - start > kSpinFor) return ready();
  }
}

std::atomic<HelperThread*> g_helper{nullptr};
std::atomic<unsigned> g_max_threads{2};
std::once_flag g_atfork_once;

}  // namespace

HelperThread* HelperThread::instance() {
  if (max_threads() < 2) return nullptr;
  HelperThread* h = g_helper.load(std::memory_order_acquire);
  if (h) return h;
  static std::mutex create_mutex;
  std::lock_guard<std::mutex> lock(create_mutex);
  h = g_helper.load(std::memory_order_acquire);
  if (h) return h;
  if (std::thread::hardware_concurrency() < 2) return nullptr;
  // A child of fork() has no helper thread: it starts its own on first use (the parent's object is abandoned).
  std::call_once(g_atfork_once, [] {
    pthread_atfork(nullptr, nullptr, [] { g_helper.store(nullptr, std::memory_order_release); });
  });
  // Never destroyed: the thread waits for work until the process exits, so no static destructor can find it gone.
  h = new HelperThread();
  g_helper.store(h, std::memory_order_release);
  return h;
}

HelperThread::HelperThread() {
  std::thread([this] { loop(); }).detach();
}

std::uint64_t HelperThread::try_run(void (*task)(void*), void* context) {
  int expected = kIdle;
  if (!state_.compare_exchange_strong(expected, kClaimed, std::memory_order_acq_rel)) return 0;
  task_ = task;
  context_ = context;
  const std::uint64_t ticket = issued_.fetch_add(1, std::memory_order_relaxed) + 1;
  state_.store(kReady, std::memory_order_seq_cst);
  if (helper_sleeping_.load(std::memory_order_seq_cst)) state_.notify_one();
  return ticket;
}

void HelperThread::wait(std::uint64_t ticket) {
  if (spin_until([&] { return completed_.load(std::memory_order_acquire) >= ticket; })) return;
  callers_sleeping_.fetch_add(1, std::memory_order_seq_cst);
  for (;;) {
    const std::uint64_t seen = completed_.load(std::memory_order_seq_cst);
    if (seen >= ticket) break;
    completed_.wait(seen, std::memory_order_acquire);
  }
  callers_sleeping_.fetch_sub(1, std::memory_order_relaxed);
}

void HelperThread::loop() {
  for (;;) {
    const auto ready = [&] { return state_.load(std::memory_order_acquire) == kReady; };
    while (!spin_until(ready)) {
      helper_sleeping_.store(true, std::memory_order_seq_cst);
      const int seen = state_.load(std::memory_order_seq_cst);
      if (seen != kReady) state_.wait(seen, std::memory_order_acquire);
      helper_sleeping_.store(false, std::memory_order_relaxed);
    }
    void (*task)(void*) = task_;
    void* context = context_;
    try {
      task(context);
    } catch (...) {
      // parallel_for's worker catches every exception of f; nothing else is handed over.
    }
    state_.store(kIdle, std::memory_order_release);
    completed_.fetch_add(1, std::memory_order_seq_cst);
    if (callers_sleeping_.load(std::memory_order_seq_cst) > 0) completed_.notify_all();
  }
}

}  // namespace detail

void set_max_threads(unsigned threads) {
  if (threads < 1 || threads > 2) {
    throw InvalidArgument("parallel_for: max threads " + std::to_string(threads) + " must be 1 or 2");
  }
  detail::g_max_threads.store(threads, std::memory_order_relaxed);
}

unsigned max_threads() { return detail::g_max_threads.load(std::memory_order_relaxed); }

}  // namespace dragfleet::astro
