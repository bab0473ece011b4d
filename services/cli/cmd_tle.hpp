#pragma once
// dragfleet tle (services/cli/cmd_tle.cpp): SGP4 states of element sets (TLE, or CCSDS OMM KVN/XML/JSON).
#include <CLI/CLI.hpp>

namespace dragfleet::cli {

void register_tle(CLI::App& app);

}  // namespace dragfleet::cli
