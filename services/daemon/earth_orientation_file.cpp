#include "services/daemon/earth_orientation_file.hpp"

#include <fstream>
#include <sstream>

#include "astro/core/errors.hpp"
#include "controller/model_factory.hpp"
#include "services/daemon/config.hpp"

namespace dragfleet::service {

void install_earth_orientation(const std::string& configured_path) {
  const std::string path =
      configured_path.empty() ? controller::default_eop_file(DRAGFLEET_DATA_DIR) : configured_path;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("[earth_orientation] eop_file: cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  try {
    const std::size_t slash = path.find_last_of('/');
    astro::EarthOrientation::install_standard(
        controller::make_earth_orientation(text.str(), slash == std::string::npos ? path : path.substr(slash + 1)));
  } catch (const dragfleet::Error& e) {
    throw ConfigError("[earth_orientation] eop_file '" + path + "': " + e.what());
  }
}

}  // namespace dragfleet::service
