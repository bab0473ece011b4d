#include "services/daemon/metrics.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace dragfleet::service {

namespace {

// Label values escape backslash, double quote and newline (exposition format 0.0.4).
std::string label(const std::string& v) {
  std::string out;
  for (const char c : v) {
    if (c == '\\' || c == '"') out.push_back('\\');
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out.push_back(c);
  }
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

template <class H, std::size_t N>
void render_histogram(std::ostringstream& out, const std::string& name, const std::string& labels, const H& h,
                      const std::array<double, N>& bounds) {
  std::uint64_t cumulative = 0;
  for (std::size_t k = 0; k < N; ++k) {
    cumulative += h.counts[k];
    out << name << "_bucket{" << labels << ",le=\"" << number(bounds[k]) << "\"} " << cumulative << '\n';
  }
  out << name << "_bucket{" << labels << ",le=\"+Inf\"} " << h.count << '\n';
  out << name << "_sum{" << labels << "} " << number(h.sum) << '\n';
  out << name << "_count{" << labels << "} " << h.count << '\n';
}

}  // namespace

template <std::size_t N>
void Metrics::Histogram<N>::observe(double v, const std::array<double, N>& bounds) {
  for (std::size_t k = 0; k < N; ++k) {
    if (v <= bounds[k]) {
      ++counts[k];
      break;
    }
  }
  ++count;
  sum += v;
}

void Metrics::observe_request(const std::string& route, const std::string& method, int status, double seconds) {
  std::lock_guard lock(mutex_);
  ++requests_[{route, method, status}];
  latency_[route].observe(seconds, kLatencyBuckets);
}

void Metrics::add_ingest(std::int64_t accepted, std::int64_t duplicate, std::int64_t rejected) {
  std::lock_guard lock(mutex_);
  ingest_[0] += static_cast<std::uint64_t>(accepted);
  ingest_[1] += static_cast<std::uint64_t>(duplicate);
  ingest_[2] += static_cast<std::uint64_t>(rejected);
}

void Metrics::observe_cycle(const std::string& fleet, const std::string& status, double seconds) {
  std::lock_guard lock(mutex_);
  ++cycles_[{fleet, status}];
  cycle_duration_[fleet].observe(seconds, kCycleBuckets);
}

void Metrics::observe_cycle_exclusion(const std::string& fleet, const std::string& flag) {
  std::lock_guard lock(mutex_);
  ++exclusions_[{fleet, flag}];
}

void Metrics::set_last_successful_cycle(const std::string& fleet, double unix_time_s) {
  std::lock_guard lock(mutex_);
  last_success_[fleet] = unix_time_s;
}

void Metrics::set_close_approaches(const std::string& fleet, std::int64_t below_threshold, double min_separation_m) {
  std::lock_guard lock(mutex_);
  close_approaches_[fleet] = {below_threshold, min_separation_m};
}

void Metrics::set_phasing_prediction(const std::string& fleet, const PhasingPrediction& prediction) {
  std::lock_guard lock(mutex_);
  predictions_[fleet] = prediction;
}

void Metrics::set_jobs(std::int64_t queued, std::int64_t running) {
  std::lock_guard lock(mutex_);
  queued_ = queued;
  running_ = running;
}

void Metrics::set_read_queue(std::int64_t depth, std::int64_t limit) {
  std::lock_guard lock(mutex_);
  read_depth_ = depth;
  read_limit_ = limit;
}

Metrics::ReadQueueFigures Metrics::read_queue() const {
  std::lock_guard lock(mutex_);
  return {read_depth_, read_limit_, overloaded_};
}

void Metrics::add_overloaded(const std::string& reason) {
  std::lock_guard lock(mutex_);
  ++overloaded_[reason];
}

void Metrics::observe_job(const std::string& kind, const std::string& status) {
  std::lock_guard lock(mutex_);
  ++jobs_finished_[{kind, status}];
}

std::string Metrics::render() const {
  std::lock_guard lock(mutex_);
  std::ostringstream out;
  out << "# HELP dragfleet_http_requests_total HTTP requests by route pattern, method and status.\n"
         "# TYPE dragfleet_http_requests_total counter\n";
  for (const auto& [key, n] : requests_) {
    out << "dragfleet_http_requests_total{route=\"" << label(std::get<0>(key)) << "\",method=\""
        << label(std::get<1>(key)) << "\",status=\"" << std::get<2>(key) << "\"} " << n << '\n';
  }
  out << "# HELP dragfleet_http_request_duration_seconds Time from request parsed to response ready.\n"
         "# TYPE dragfleet_http_request_duration_seconds histogram\n";
  for (const auto& [route, h] : latency_) {
    render_histogram(out, "dragfleet_http_request_duration_seconds", "route=\"" + label(route) + "\"", h,
                     kLatencyBuckets);
  }
  out << "# HELP dragfleet_ingest_state_vectors_total OD state vectors received, by outcome.\n"
         "# TYPE dragfleet_ingest_state_vectors_total counter\n"
      << "dragfleet_ingest_state_vectors_total{outcome=\"accepted\"} " << ingest_[0] << '\n'
      << "dragfleet_ingest_state_vectors_total{outcome=\"duplicate\"} " << ingest_[1] << '\n'
      << "dragfleet_ingest_state_vectors_total{outcome=\"rejected\"} " << ingest_[2] << '\n';
  out << "# HELP dragfleet_cycles_total Controller cycles by fleet and outcome.\n"
         "# TYPE dragfleet_cycles_total counter\n";
  for (const auto& [key, n] : cycles_) {
    out << "dragfleet_cycles_total{fleet=\"" << label(key.first) << "\",status=\"" << label(key.second) << "\"} "
        << n << '\n';
  }
  out << "# HELP dragfleet_cycle_excluded_satellites_total Satellites left out of a cycle, by fleet and flag "
         "(disabled, no_od, unusable_od: latest OD not a plausible orbit).\n"
         "# TYPE dragfleet_cycle_excluded_satellites_total counter\n";
  for (const auto& [key, n] : exclusions_) {
    out << "dragfleet_cycle_excluded_satellites_total{fleet=\"" << label(key.first) << "\",flag=\""
        << label(key.second) << "\"} " << n << '\n';
  }
  out << "# HELP dragfleet_cycle_duration_seconds Wall time of controller cycles.\n"
         "# TYPE dragfleet_cycle_duration_seconds histogram\n";
  for (const auto& [fleet, h] : cycle_duration_) {
    render_histogram(out, "dragfleet_cycle_duration_seconds", "fleet=\"" + label(fleet) + "\"", h, kCycleBuckets);
  }
  out << "# HELP dragfleet_last_successful_cycle_timestamp_seconds Unix time of the last successful cycle.\n"
         "# TYPE dragfleet_last_successful_cycle_timestamp_seconds gauge\n";
  for (const auto& [fleet, t] : last_success_) {
    out << "dragfleet_last_successful_cycle_timestamp_seconds{fleet=\"" << label(fleet) << "\"} " << number(t)
        << '\n';
  }
  out << "# HELP dragfleet_plan_close_approaches Close approaches below the screening threshold in the latest plan.\n"
         "# TYPE dragfleet_plan_close_approaches gauge\n";
  for (const auto& [fleet, c] : close_approaches_) {
    out << "dragfleet_plan_close_approaches{fleet=\"" << label(fleet) << "\"} " << c.first << '\n';
  }
  out << "# HELP dragfleet_plan_min_separation_meters Closest distance of two satellites over the latest plan's screening.\n"
         "# TYPE dragfleet_plan_min_separation_meters gauge\n";
  for (const auto& [fleet, c] : close_approaches_) {
    out << "dragfleet_plan_min_separation_meters{fleet=\"" << label(fleet) << "\"} " << (std::isfinite(c.second) ? number(c.second) : "+Inf")
        << '\n';
  }
  out << "# HELP dragfleet_plan_phasing_time_seconds The latest plan's predicted phasing time from its epoch, by quantile.\n"
         "# TYPE dragfleet_plan_phasing_time_seconds gauge\n";
  for (const auto& [fleet, p] : predictions_) {
    const std::pair<const char*, double> q[] = {{"0.1", p.p10_s}, {"0.5", p.p50_s}, {"0.9", p.p90_s}};
    for (const auto& [name, v] : q) {
      out << "dragfleet_plan_phasing_time_seconds{fleet=\"" << label(fleet) << "\",quantile=\"" << name << "\"} "
          << number(v) << '\n';
    }
  }
  out << "# HELP dragfleet_plan_earliest_reentry_seconds The latest plan's shortest remaining satellite lifetime at its planned duty.\n"
         "# TYPE dragfleet_plan_earliest_reentry_seconds gauge\n";
  for (const auto& [fleet, p] : predictions_) {
    out << "dragfleet_plan_earliest_reentry_seconds{fleet=\"" << label(fleet) << "\"} "
        << (std::isfinite(p.earliest_reentry_s) ? number(p.earliest_reentry_s) : "+Inf") << '\n';
  }
  out << "# HELP dragfleet_plan_reentry_before_phasing 1 if the latest plan's earliest re-entry comes before its P90 phasing time.\n"
         "# TYPE dragfleet_plan_reentry_before_phasing gauge\n";
  for (const auto& [fleet, p] : predictions_) {
    out << "dragfleet_plan_reentry_before_phasing{fleet=\"" << label(fleet) << "\"} " << (p.reentry_before_phasing ? 1 : 0)
        << '\n';
  }
  out << "# HELP dragfleet_jobs_finished_total Jobs finished, by kind and status.\n"
         "# TYPE dragfleet_jobs_finished_total counter\n";
  for (const auto& [key, n] : jobs_finished_) {
    out << "dragfleet_jobs_finished_total{kind=\"" << label(key.first) << "\",status=\"" << label(key.second)
        << "\"} " << n << '\n';
  }
  out << "# HELP dragfleet_job_queue_depth Jobs waiting for a worker.\n"
         "# TYPE dragfleet_job_queue_depth gauge\n"
      << "dragfleet_job_queue_depth " << queued_ << '\n'
      << "# HELP dragfleet_jobs_running Jobs on a worker now.\n"
         "# TYPE dragfleet_jobs_running gauge\n"
      << "dragfleet_jobs_running " << running_ << '\n'
      << "# HELP dragfleet_read_queue_depth Heavy requests waiting for a worker of the read pool.\n"
         "# TYPE dragfleet_read_queue_depth gauge\n"
      << "dragfleet_read_queue_depth " << read_depth_ << '\n'
      << "# HELP dragfleet_read_queue_limit The read pool's queue bound ([server] read_queue_limit).\n"
         "# TYPE dragfleet_read_queue_limit gauge\n"
      << "dragfleet_read_queue_limit " << read_limit_ << '\n'
      << "# HELP dragfleet_read_overloaded_total Heavy requests answered 503 overloaded, by reason.\n"
         "# TYPE dragfleet_read_overloaded_total counter\n";
  for (const auto& [reason, n] : overloaded_) {
    out << "dragfleet_read_overloaded_total{reason=\"" << label(reason) << "\"} " << n << '\n';
  }
  return out.str();
}

}  // namespace dragfleet::service
