#pragma once
// Loads bundled scenarios and the CSSI space-weather history for closed-loop tests (tests may read files).
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "astro/spaceweather/cssi_space_weather.hpp"
#include "controller/model_factory.hpp"
#include "sim/scenario.hpp"

namespace dragfleet::sim::test_support {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline Scenario bundled_scenario(const std::string& name) {
  return parse_scenario(read_text(std::string(DRAGFLEET_SOURCE_DIR) + "/sim/scenarios/" + name + ".json"), name);
}

/// The bundled EOP file installed as the standard Earth orientation, as `dragfleet` and `dragfleetd` do at start-up
/// (the closed-loop tests then run the frames of the CLI and of a daemon, which the parity tests compare with).
inline void install_bundled_earth_orientation() {
  static const bool installed = [] {
    astro::EarthOrientation::install_standard(controller::make_earth_orientation(
        read_text(controller::default_eop_file(DRAGFLEET_DATA_DIR)), "finals.all.iau2000.txt"));
    return true;
  }();
  (void)installed;
}

/// The CSSI history; loading it also installs the bundled EOP (every closed-loop test starts here, before any model
/// is built).
inline std::shared_ptr<const astro::SpaceWeather> cssi() {
  install_bundled_earth_orientation();
  static const auto sw = std::make_shared<astro::CssiSpaceWeather>(astro::parse_cssi_space_weather(
      read_text(std::string(DRAGFLEET_DATA_DIR) + "/spaceweather/SpaceWeather-All-v1.2.txt"), "SpaceWeather-All-v1.2.txt"));
  return sw;
}

}  // namespace dragfleet::sim::test_support
