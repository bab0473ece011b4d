#include "services/daemon/ground_station_file.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "services/daemon/config.hpp"

namespace dragfleet::service {

std::vector<controller::GroundStation> parse_ground_stations(const std::string& geojson, const std::string& source,
                                                             double min_elevation_rad) {
  const nlohmann::json doc = nlohmann::json::parse(geojson, nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("features") || !doc.at("features").is_array()) {
    throw ConfigError("[ground_stations] " + source + ": not a GeoJSON FeatureCollection");
  }
  std::vector<controller::GroundStation> out;
  std::set<std::string> names;
  std::size_t k = 0;
  for (const auto& f : doc.at("features")) {
    const std::string where = "[ground_stations] " + source + ": features[" + std::to_string(k++) + "]";
    const nlohmann::json* c = f.is_object() && f.contains("geometry") && f.at("geometry").is_object() &&
                                      f.at("geometry").value("type", "") == "Point" &&
                                      f.at("geometry").contains("coordinates")
                                  ? &f.at("geometry").at("coordinates")
                                  : nullptr;
    if (!c || !c->is_array() || c->size() < 2 || c->size() > 3 ||
        !std::all_of(c->begin(), c->end(), [](const auto& x) { return x.is_number(); })) {
      throw ConfigError(where + ": needs a Point geometry with [longitude, latitude(, height)] numbers");
    }
    const nlohmann::json props = f.value("properties", nlohmann::json::object());
    if (!props.is_object() || !props.contains("name") || !props.at("name").is_string()) {
      throw ConfigError(where + ": needs properties.name");
    }
    controller::GroundStation g;
    g.name = props.at("name").get<std::string>();
    g.longitude_rad = c->at(0).get<double>() * astro::constants::kDegToRad;
    g.latitude_rad = c->at(1).get<double>() * astro::constants::kDegToRad;
    g.altitude_m = c->size() == 3 ? c->at(2).get<double>() : 0.0;
    g.min_elevation_rad = min_elevation_rad;
    try {
      g.validate();
    } catch (const InvalidArgument& e) {
      throw ConfigError(where + ": " + e.what());
    }
    if (!names.insert(g.name).second) throw ConfigError(where + ": station '" + g.name + "' appears twice");
    out.push_back(g);
  }
  if (out.empty()) throw ConfigError("[ground_stations] " + source + ": no station");
  return out;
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
