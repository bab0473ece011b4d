#pragma once
// Prometheus metrics of the daemon, rendered in the text exposition format 0.0.4
// (https://prometheus.io/docs/instrumenting/exposition_formats/): requests by route, method and status, request
// latency histogram by route, OD ingest counts, cycle durations and outcomes per fleet, the satellites left out of
// cycles (by fleet and flag), the time of the last successful cycle per fleet, the latest plan's phasing-time
// interval, earliest re-entry and re-entry-before-phasing flag per fleet, the job queue depth, and the heavy-request
// pool's queue depth, bound and 503 refusals.
// Thread-safe.
#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

namespace dragfleet::service {

class Metrics {
 public:
  void observe_request(const std::string& route, const std::string& method, int status, double seconds);
  void add_ingest(std::int64_t accepted, std::int64_t duplicate, std::int64_t rejected);
  void observe_cycle(const std::string& fleet, const std::string& status, double seconds);
  /// A satellite left out of a cycle of `fleet`, by its flag (disabled, no_od, unusable_od).
  void observe_cycle_exclusion(const std::string& fleet, const std::string& flag);
  /// Unix time [s] of the fleet's last successful cycle.
  void set_last_successful_cycle(const std::string& fleet, double unix_time_s);
  /// The fleet's latest plan: its close approaches below the screening threshold and its closest pair distance [m].
  void set_close_approaches(const std::string& fleet, std::int64_t below_threshold, double min_separation_m);
  /// The fleet's latest plan: its predicted phasing time P10/P50/P90 [s] (controller/phasing_time_prediction.hpp),
  /// the earliest remaining lifetime over its satellites [s] (+inf: none modelled) and whether that comes before
  /// the P90 (the fleet would re-enter before it is phased).
  struct PhasingPrediction {
    double p10_s = 0.0, p50_s = 0.0, p90_s = 0.0;
    double earliest_reentry_s = 0.0;
    bool reentry_before_phasing = false;
  };
  void set_phasing_prediction(const std::string& fleet, const PhasingPrediction& prediction);
  void set_jobs(std::int64_t queued, std::int64_t running);
  /// The heavy-request pool (read_pool.hpp): requests waiting now and the queue's bound.
  void set_read_queue(std::int64_t depth, std::int64_t limit);
  /// A heavy request answered 503 overloaded: reason "queue_full" (refused at once) or "waited_too_long".
  void add_overloaded(const std::string& reason);
  struct ReadQueueFigures {
    std::int64_t depth = 0;                         //!< as of the last submission or start of a heavy request
    std::int64_t limit = 0;
    std::map<std::string, std::uint64_t> overloaded;  //!< reason -> 503 answers so far
  };
  /// What /healthz shows of the heavy-request pool.
  ReadQueueFigures read_queue() const;
  void observe_job(const std::string& kind, const std::string& status);
  std::string render() const;

  static constexpr std::array<double, 14> kLatencyBuckets = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                                             0.1,    0.25,  0.5,    1.0,   2.5,   5.0,  10.0};
  static constexpr std::array<double, 10> kCycleBuckets = {0.1, 0.5, 1, 5, 10, 30, 60, 300, 900, 3600};

 private:
  template <std::size_t N>
  struct Histogram {
    std::array<std::uint64_t, N> counts{};  //!< cumulative by bucket when rendered
    std::uint64_t count = 0;
    double sum = 0.0;
    void observe(double v, const std::array<double, N>& bounds);
  };

  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, std::uint64_t> requests_;
  std::map<std::string, Histogram<kLatencyBuckets.size()>> latency_;
  std::array<std::uint64_t, 3> ingest_{};  //!< accepted, duplicate, rejected
  std::map<std::pair<std::string, std::string>, std::uint64_t> cycles_;
  std::map<std::pair<std::string, std::string>, std::uint64_t> exclusions_;  //!< (fleet, flag)
  std::map<std::string, Histogram<kCycleBuckets.size()>> cycle_duration_;
  std::map<std::string, double> last_success_;
  std::map<std::string, std::pair<std::int64_t, double>> close_approaches_;  //!< fleet -> (count, min distance)
  std::map<std::string, PhasingPrediction> predictions_;
  std::map<std::pair<std::string, std::string>, std::uint64_t> jobs_finished_;
  std::int64_t queued_ = 0;
  std::int64_t read_depth_ = 0;
  std::int64_t read_limit_ = 0;
  std::map<std::string, std::uint64_t> overloaded_;  //!< reason -> count
  std::int64_t running_ = 0;
};

}  // namespace dragfleet::service
