#pragma once
// dragfleet montecarlo (services/cli/cmd_montecarlo.cpp): N closed-loop `simulate` runs of one scenario, and --merge.
#include <CLI/CLI.hpp>

namespace dragfleet::cli {

void register_montecarlo(CLI::App& app);

}  // namespace dragfleet::cli
