#include "controller/ground_station_network.hpp"

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::controller {

namespace {

const nlohmann::json* point_coordinates(const nlohmann::json& f) {
  if (!f.is_object() || !f.contains("geometry") || !f.at("geometry").is_object()) return nullptr;
  const nlohmann::json& g = f.at("geometry");
  if (!g.contains("type") || g.at("type") != "Point" || !g.contains("coordinates")) return nullptr;
  const nlohmann::json& c = g.at("coordinates");
  if (!c.is_array() || c.size() < 2 || c.size() > 3) return nullptr;
  if (!std::all_of(c.begin(), c.end(), [](const auto& x) { return x.is_number(); })) return nullptr;
  return &c;
}

}  // namespace

std::vector<GroundStation> parse_ground_station_network(const std::string& geojson, const std::string& source,
                                                        double min_elevation_rad) {
  const nlohmann::json doc = nlohmann::json::parse(geojson, nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("features") || !doc.at("features").is_array()) {
    throw InvalidArgument(source + ": not a GeoJSON FeatureCollection");
  }
  std::vector<GroundStation> out;
  std::set<std::string> names;
  std::size_t k = 0;
  for (const auto& f : doc.at("features")) {
    const std::string where = source + ": features[" + std::to_string(k++) + "]";
    const nlohmann::json* c = point_coordinates(f);
    if (c == nullptr) throw InvalidArgument(where + ": needs a Point geometry with [longitude, latitude(, height)] numbers");
    const nlohmann::json* props = f.contains("properties") ? &f.at("properties") : nullptr;
    if (props == nullptr || !props->is_object() || !props->contains("name") || !props->at("name").is_string()) {
      throw InvalidArgument(where + ": needs properties.name");
    }
    GroundStation g;
    g.name = props->at("name").get<std::string>();
    g.longitude_rad = c->at(0).get<double>() * astro::constants::kDegToRad;
    g.latitude_rad = c->at(1).get<double>() * astro::constants::kDegToRad;
    g.altitude_m = c->size() == 3 ? c->at(2).get<double>() : 0.0;
    g.min_elevation_rad = min_elevation_rad;
    try {
      g.validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(where + ": " + e.what());
    }
    if (!names.insert(g.name).second) throw InvalidArgument(where + ": station '" + g.name + "' appears twice");
    out.push_back(g);
  }
  if (out.empty()) throw InvalidArgument(source + ": no station");
  return out;
}

std::vector<GroundStation> select_ground_stations(const std::vector<GroundStation>& network,
                                                  const std::vector<std::string>& names, const std::string& source) {
  for (const auto& n : names) {
    if (std::none_of(network.begin(), network.end(), [&](const auto& g) { return g.name == n; })) {
      throw InvalidArgument(source + ": no station '" + n + "' in the network");
    }
  }
  std::vector<GroundStation> out;
  for (const auto& g : network) {
    if (std::find(names.begin(), names.end(), g.name) != names.end()) out.push_back(g);
  }
  return out;
}

}  // namespace dragfleet::controller
