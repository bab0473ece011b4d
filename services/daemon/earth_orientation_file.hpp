#pragma once
// The daemon's Earth orientation: the IERS finals2000A file named by [earth_orientation] eop_file (the bundled
// data/iers file by default), read at start-up and installed as the process's standard model, which every state
// posted in ITRF, TEME, TOD, ... is rotated with and every gravity field and atmosphere evaluates in. An operator
// replaces the file with a newer one and restarts; /healthz reports the span in force.
#include <string>

namespace dragfleet::service {

/// Loads and installs the file; throws ConfigError naming the path when it cannot be read or parsed.
void install_earth_orientation(const std::string& configured_path);

}  // namespace dragfleet::service
