#include "services/daemon/ground_station_file.hpp"

#include <fstream>
#include <sstream>

#include "astro/core/errors.hpp"
#include "controller/ground_station_network.hpp"
#include "services/daemon/config.hpp"

namespace dragfleet::service {

std::vector<controller::GroundStation> parse_ground_stations(const std::string& geojson, const std::string& source,
                                                             double min_elevation_rad) {
  try {
    return controller::parse_ground_station_network(geojson, "[ground_stations] " + source, min_elevation_rad);
  } catch (const InvalidArgument& e) {
    throw ConfigError(e.what());
  }
}

std::vector<controller::GroundStation> load_ground_stations(const std::string& path, double min_elevation_rad) {
  const std::string file = path.empty() ? std::string(DRAGFLEET_DATA_DIR) + "/groundstations/ksat.json" : path;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError("[ground_stations] file: cannot read '" + file + "'");
  std::stringstream text;
  text << in.rdbuf();
  return parse_ground_stations(text.str(), file, min_elevation_rad);
}

}  // namespace dragfleet::service
