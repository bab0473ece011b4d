#pragma once
// Runs f(i) for i in [0, n) on up to two threads (the machines dragfleet targets have two cores): the calling
// thread and one helper thread that lives as long as the process (detail::HelperThread). Indices are taken one by
// one from a shared counter and f writes its result per index, so the outcome does not depend on the interleaving;
// the first exception is rethrown after both threads have stopped.
//
// The helper is persistent so that its thread_local caches (the CIP series nodes of the Earth orientation, the
// space-weather interval, the EOP lookup) stay warm from one call to the next, and it spins briefly between calls so
// that a hand-off costs a cache-line transfer, not a futex wake-up: loops of ~20 us bodies (the control-authority
// profile's density samples) gain from it. When the helper is busy - a nested call, or another thread's call in
// dragfleetd's job workers - the caller runs every index itself.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>

namespace dragfleet::astro {

namespace detail {

class HelperThread {
 public:
  /// The process's helper, started on first use; nullptr on a one-core machine or after set_max_threads(1).
  static HelperThread* instance();
  /// Hands task(context) to the helper if it is idle. Returns the ticket to wait for, or 0 when it was busy.
  std::uint64_t try_run(void (*task)(void*), void* context);
  /// Returns once the task of `ticket` has finished.
  void wait(std::uint64_t ticket);

  HelperThread();
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

 private:
  void loop();
  enum : int { kIdle = 0, kClaimed = 1, kReady = 2 };
  std::atomic<int> state_{kIdle};
  std::atomic<bool> helper_sleeping_{false};
  std::atomic<int> callers_sleeping_{0};  // a count: two callers' waits may overlap
  std::atomic<std::uint64_t> issued_{0};
  std::atomic<std::uint64_t> completed_{0};
  void (*task_)(void*) = nullptr;
  void* context_ = nullptr;
};

}  // namespace detail

/// The process's thread budget for parallel_for: 1 runs every index on the caller (dragfleet montecarlo's runs when
/// they fill the cores between them: no helper then spins or waits for a core), 2 (the default) uses the helper.
/// The results are the same either way. Throws InvalidArgument for any other value.
void set_max_threads(unsigned threads);
[[nodiscard]] unsigned max_threads();

template <class F>
void parallel_for(std::size_t n, F&& f) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&]() {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  using Worker = decltype(worker);
  detail::HelperThread* helper = n > 1 ? detail::HelperThread::instance() : nullptr;
  const std::uint64_t ticket =
      helper ? helper->try_run([](void* w) { (*static_cast<Worker*>(w))(); }, &worker) : 0;
  worker();
  if (ticket != 0) helper->wait(ticket);
  if (error) std::rethrow_exception(error);
}

}  // namespace dragfleet::astro
