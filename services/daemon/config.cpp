#include "services/daemon/config.hpp"

#include <toml++/toml.h>

#include <map>
#include <set>

namespace dragfleet::service {

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw ConfigError(where + ": " + what); }

template <class T>
T get(const toml::table& table, const std::string& section, const std::string& key, const std::string& file, T fallback) {
  const toml::node* node = table.get(key);
  if (node == nullptr) return fallback;
  const std::string where = file + ": [" + section + "] " + key;
  if constexpr (std::is_same_v<T, bool>) {
    if (auto v = node->value_exact<bool>()) return *v;
    fail(where, "must be true or false");
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (auto v = node->value_exact<std::string>()) return *v;
    fail(where, "must be a string");
  } else if constexpr (std::is_integral_v<T>) {
    if (auto v = node->value_exact<std::int64_t>()) {
      if (*v < 0) fail(where, "must not be negative");
      return static_cast<T>(*v);
    }
    fail(where, "must be an integer");
  } else {
    if (auto v = node->value<double>()) return *v;
    fail(where, "must be a number");
  }
}

void check_keys(const toml::table& table, const std::string& section, const std::set<std::string>& allowed,
                const std::string& file) {
  for (const auto& [key, node] : table) {
    const std::string k(key.str());
    if (allowed.count(k) == 0) fail(file + ": [" + section + "] " + k, "unknown key");
  }
}

}  // namespace

DaemonConfig load_config_file(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw ConfigError(path + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": " +
                      std::string(e.description()));
  }
  DaemonConfig c;
  static const std::map<std::string, std::set<std::string>> kSections = {
      {"server", {"listen", "io_threads", "body_limit_bytes", "request_timeout_s", "idle_timeout_s", "read_workers",
                  "read_queue_limit"}},
      {"database", {"path"}},
      {"jobs", {"workers"}},
      {"ingest", {"min_altitude_km", "max_radius_km", "max_future_s", "max_element_set_age_days"}},
      {"earth_orientation", {"eop_file"}},
      {"ground_stations", {"file", "min_elevation_deg"}},
      {"scheduler", {"enabled", "poll_s"}},
      {"logging", {"level", "format"}},
      {"runners", {"test_doubles"}},
  };
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    const auto it = kSections.find(k);
    if (it == kSections.end()) fail(path + ": [" + k + "]", "unknown section");
    if (!node.is_table()) fail(path + ": " + k, "must be a table [" + k + "]");
    check_keys(*node.as_table(), k, it->second, path);
  }
  const toml::table empty;
  auto section = [&](const char* name) -> const toml::table& {
    const toml::table* t = root[name].as_table();
    return t != nullptr ? *t : empty;
  };
  const toml::table& server = section("server");
  if (server.contains("listen")) apply_listen(c, get<std::string>(server, "server", "listen", path, ""));
  c.io_threads = get<std::size_t>(server, "server", "io_threads", path, c.io_threads);
  c.body_limit_bytes = get<std::size_t>(server, "server", "body_limit_bytes", path, c.body_limit_bytes);
  c.request_timeout_s = get<double>(server, "server", "request_timeout_s", path, c.request_timeout_s);
  c.idle_timeout_s = get<double>(server, "server", "idle_timeout_s", path, c.idle_timeout_s);
  c.read_workers = get<std::size_t>(server, "server", "read_workers", path, c.read_workers);
  c.read_queue_limit = get<std::size_t>(server, "server", "read_queue_limit", path, c.read_queue_limit);
  c.db_path = get<std::string>(section("database"), "database", "path", path, c.db_path);
  c.workers = get<std::size_t>(section("jobs"), "jobs", "workers", path, c.workers);
  const toml::table& ingest = section("ingest");
  c.ingest.min_altitude_m = 1000.0 * get<double>(ingest, "ingest", "min_altitude_km", path, c.ingest.min_altitude_m / 1000.0);
  c.ingest.max_radius_m = 1000.0 * get<double>(ingest, "ingest", "max_radius_km", path, c.ingest.max_radius_m / 1000.0);
  c.ingest.max_future_s = get<double>(ingest, "ingest", "max_future_s", path, c.ingest.max_future_s);
  c.ingest.max_element_set_age_s = 86400.0 * get<double>(ingest, "ingest", "max_element_set_age_days", path,
                                                         c.ingest.max_element_set_age_s / 86400.0);
  c.eop_file = get<std::string>(section("earth_orientation"), "earth_orientation", "eop_file", path, c.eop_file);
  c.ground_stations_file = get<std::string>(section("ground_stations"), "ground_stations", "file", path, c.ground_stations_file);
  c.ground_station_min_elevation_deg = get<double>(section("ground_stations"), "ground_stations", "min_elevation_deg",
                                                   path, c.ground_station_min_elevation_deg);
  c.scheduler_enabled = get<bool>(section("scheduler"), "scheduler", "enabled", path, c.scheduler_enabled);
  c.scheduler_poll_s = get<double>(section("scheduler"), "scheduler", "poll_s", path, c.scheduler_poll_s);
  c.log_level = get<std::string>(section("logging"), "logging", "level", path, c.log_level);
  c.log_format = get<std::string>(section("logging"), "logging", "format", path, c.log_format);
  c.test_double_runners = get<bool>(section("runners"), "runners", "test_doubles", path, c.test_double_runners);
  validate(c);
  return c;
}

void apply_listen(DaemonConfig& config, const std::string& host_port) {
  const auto colon = host_port.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == host_port.size()) {
    throw ConfigError("listen address '" + host_port + "' must be HOST:PORT (e.g. 127.0.0.1:8080)");
  }
  const std::string port = host_port.substr(colon + 1);
  unsigned long value = 0;
  for (const char ch : port) {
    if (ch < '0' || ch > '9') throw ConfigError("listen port '" + port + "' is not a number");
    value = value * 10 + static_cast<unsigned long>(ch - '0');
    if (value > 65535) throw ConfigError("listen port '" + port + "' is above 65535");
  }
  std::string host = host_port.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  config.listen_host = host;
  config.listen_port = static_cast<unsigned short>(value);
}

void validate(const DaemonConfig& c) {
  if (c.io_threads < 1 || c.io_threads > 64) throw ConfigError("server.io_threads must be 1..64");
  if (c.workers < 1 || c.workers > 64) throw ConfigError("jobs.workers must be 1..64");
  if (c.read_workers < 1 || c.read_workers > 64) throw ConfigError("server.read_workers must be 1..64");
  if (c.read_queue_limit < 1 || c.read_queue_limit > 100000) {
    throw ConfigError("server.read_queue_limit must be 1..100000");
  }
  if (c.body_limit_bytes < 1024) throw ConfigError("server.body_limit_bytes must be at least 1024");
  if (!(c.request_timeout_s > 0.0)) throw ConfigError("server.request_timeout_s must be positive");
  if (!(c.idle_timeout_s > 0.0)) throw ConfigError("server.idle_timeout_s must be positive");
  if (!(c.scheduler_poll_s > 0.0)) throw ConfigError("scheduler.poll_s must be positive");
  if (!(c.ingest.min_altitude_m >= 0.0)) throw ConfigError("ingest.min_altitude_km must not be negative");
  if (!(c.ingest.max_radius_m > c.ingest.min_altitude_m)) throw ConfigError("ingest.max_radius_km is too small");
  if (!(c.ingest.max_future_s >= 0.0)) throw ConfigError("ingest.max_future_s must not be negative");
  if (!(c.ingest.max_element_set_age_s > 0.0)) {
    throw ConfigError("ingest.max_element_set_age_days must be positive");
  }
  static const std::set<std::string> kLevels = {"trace", "debug", "info", "warn", "error"};
  if (kLevels.count(c.log_level) == 0) throw ConfigError("logging.level '" + c.log_level + "' is not one of trace, debug, info, warn, error");
  if (c.log_format != "text" && c.log_format != "json") throw ConfigError("logging.format must be text or json");
  if (c.db_path.empty()) throw ConfigError("database.path must not be empty");
  if (!(c.ground_station_min_elevation_deg >= 0.0 && c.ground_station_min_elevation_deg < 90.0)) {
    throw ConfigError("ground_stations.min_elevation_deg must be in [0, 90)");
  }
}

}  // namespace dragfleet::service
