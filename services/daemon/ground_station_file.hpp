#pragma once
// The deployment's ground stations (issue 24): a GeoJSON FeatureCollection of Point features
// (coordinates [longitude_deg, latitude_deg(, height_m)], properties.name), as the bundled example networks in
// data/groundstations/ (KSAT, SSC, AWS; data/PROVENANCE.md), named by [ground_stations] file and read at start-up,
// every station with the configured elevation mask. A height missing from the file is 0 m above the ellipsoid.
#include <string>
#include <vector>

#include "controller/contact_predictor.hpp"

namespace dragfleet::service {

/// Parses the GeoJSON text (controller/ground_station_network.hpp); throws ConfigError naming `source` and the feature.
std::vector<controller::GroundStation> parse_ground_stations(const std::string& geojson, const std::string& source,
                                                             double min_elevation_rad);
/// Reads `path` (empty: the bundled data/groundstations/ksat.json); throws ConfigError.
std::vector<controller::GroundStation> load_ground_stations(const std::string& path, double min_elevation_rad);

}  // namespace dragfleet::service
