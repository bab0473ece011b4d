#pragma once
// dragfleetd configuration: a TOML file (deploy/dragfleetd.example.toml documents every key) whose values the
// command-line flags override. Unknown keys and values out of range are refused with the key named, so that a
// typo never silently falls back to a default.
#include <cstddef>
#include <optional>
#include <string>

#include "services/ingest/state_checks.hpp"

namespace dragfleet::service {

struct DaemonConfig {
  // [server]
  std::string listen_host = "127.0.0.1";
  unsigned short listen_port = 8080;
  std::size_t io_threads = 2;
  std::size_t body_limit_bytes = 32u * 1024u * 1024u;  //!< larger bodies get 413
  double request_timeout_s = 30.0;  //!< to read one request (headers and body)
  double idle_timeout_s = 60.0;     //!< keep-alive connection without a request
  std::size_t read_workers = 2;        //!< threads of the heavy handlers (read_pool.hpp), off the I/O threads
  std::size_t read_queue_limit = 32;   //!< heavy requests waiting beyond this get 503 + Retry-After (bounds the wait)
  // [database]
  std::string db_path = "./var/dragfleet.db";
  // [jobs]
  std::size_t workers = 1;
  // [ingest]
  ingest::StateLimits ingest;
  // [earth_orientation]
  std::string eop_file;  //!< IERS finals2000A file; empty = the bundled data/iers/finals.all.iau2000.txt
  // [ground_stations]
  std::string ground_stations_file;  //!< GeoJSON of the network; empty = the bundled data/groundstations/ksat.json
  double ground_station_min_elevation_deg = 5.0;  //!< the elevation mask of every station
  // [scheduler]
  bool scheduler_enabled = true;
  double scheduler_poll_s = 30.0;
  // [logging]
  std::string log_level = "info";  //!< trace, debug, info, warn, error
  std::string log_format = "text";  //!< text | json (one JSON object per line)
  // [runners]
  bool test_double_runners = false;  //!< register the test doubles (tests only; plans say runner "test-double")
  // command line only
  std::optional<std::string> port_file;  //!< write the bound port here once listening (ephemeral port 0)
};

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a TOML configuration over the defaults. Throws ConfigError naming the file, key and problem.
DaemonConfig load_config_file(const std::string& path);

/// "HOST:PORT" -> (host, port); port 0 = ephemeral. Throws ConfigError.
void apply_listen(DaemonConfig& config, const std::string& host_port);

/// Range checks shared by the file and the flags. Throws ConfigError.
void validate(const DaemonConfig& config);

}  // namespace dragfleet::service
