#pragma once
// A ground-station network as the bundled example files give it (issue 24): a GeoJSON FeatureCollection of Point
// features (coordinates [longitude_deg, latitude_deg(, height_m)], properties.name), as data/groundstations/
// (KSAT, SSC, AWS; data/PROVENANCE.md). Every station gets the one elevation mask of the deployment; a height
// missing from the file is 0 m above the ellipsoid. Pure: text in, stations out (the daemon's [ground_stations]
// and the simulator's scenario read the file).
#include <string>
#include <vector>

#include "controller/contact_predictor.hpp"

namespace dragfleet::controller {

/// Parses the GeoJSON text; throws InvalidArgument naming `source` and the feature (not a FeatureCollection, a
/// feature without a Point geometry or a name, a station out of range, a name given twice, no station).
std::vector<GroundStation> parse_ground_station_network(const std::string& geojson, const std::string& source,
                                                        double min_elevation_rad);

/// The stations named in `names`, in the network's order; InvalidArgument for a name the network lacks.
std::vector<GroundStation> select_ground_stations(const std::vector<GroundStation>& network,
                                                  const std::vector<std::string>& names, const std::string& source);

}  // namespace dragfleet::controller
