#pragma once
// The EOP file of the dragfleet tool: the bundled IERS finals2000A file (data/iers), or the one named by the
// environment variable DRAGFLEET_EOP_FILE. Installed as the process's standard Earth orientation before any
// command runs, so that the simulator's truth model, its controller and a dragfleetd started with the same file
// rotate frames identically.
#include <memory>
#include <string>

#include "astro/frames/earth_orientation.hpp"

namespace dragfleet::cli {

/// DRAGFLEET_EOP_FILE if set and not empty, else the bundled file.
std::string eop_file_path();
/// Reads and parses an EOP file; UsageError naming `option` and the path on failure.
std::shared_ptr<const astro::EarthOrientation> load_earth_orientation(const std::string& option,
                                                                       const std::string& path);
/// load_earth_orientation(eop_file_path()) installed with astro::EarthOrientation::install_standard.
void install_standard_earth_orientation();

}  // namespace dragfleet::cli
