// GET /api/v1/fleets/{fleet}/contacts?from&to[&satellite][&station]: the ground-station contacts of the fleet's
// satellites (issue 24) over [from, to] (default: from now, one day; at most 7 days): each satellite's latest OD at
// or before `from` propagated (EGM96 10x10, no drag: over a day at 500 km the drag displaces a Dove along track by
// well under 10 km, i.e. < 1.5 s of pass timing) onto 60 s samples, and the rise, set and culmination over every
// station of the deployment ([ground_stations], services/daemon/ground_station_file.hpp) found by
// controller/contact_predictor.hpp to 1 ms of root tolerance.
#include <memory>

#include "astro/core/constants.hpp"
#include "controller/contact_predictor.hpp"
#include "controller/model_factory.hpp"
#include "controller/numerical_trajectory_source.hpp"
#include "services/daemon/api_error.hpp"
#include "services/daemon/api_json.hpp"
#include "services/daemon/api_routes.hpp"
#include "services/daemon/ground_station_file.hpp"
#include "services/daemon/response_cache.hpp"
#include "services/daemon/json_io.hpp"
#include "storage/epoch_codec.hpp"
#include "storage/state_vector_repository.hpp"

namespace dragfleet::service {

using nlohmann::json;
using astro::constants::kRadToDeg;

namespace {

constexpr double kMaxSpanS = 7.0 * 86400.0;
constexpr double kSampleStepS = 60.0;
constexpr double kMaxOdAgeS = 7.0 * 86400.0;  //!< an older OD is not propagated: the contacts would be fiction
constexpr const char* kGravity = "egm96:10x10";

struct ContactRoute {
  std::vector<controller::GroundStation> stations;
  std::shared_ptr<const astro::GravityModel> gravity;
  /// Answers by request (fleet, from, to, satellite, station), valid while the database is unchanged (the
  /// generation): a dashboard polling the same span every 30 s gets one propagation, not one per poll.
  std::shared_ptr<ResponseCache> cache = std::make_shared<ResponseCache>(128, 16u << 20);
};

json station_json(const controller::GroundStation& g) {
  return {{"name", g.name}, {"latitude_deg", g.latitude_rad * kRadToDeg}, {"longitude_deg", g.longitude_rad * kRadToDeg},
          {"altitude_m", g.altitude_m}, {"min_elevation_deg", g.min_elevation_rad * kRadToDeg}};
}

HttpResponse compute_contacts(ServiceContext& ctx, const ContactRoute& route, RequestContext& rc);

HttpResponse get_contacts(ServiceContext& ctx, const ContactRoute& route, RequestContext& rc) {
  const std::uint64_t generation = ctx.generation.load();
  std::string key = rc.param("fleet");
  for (const char* q : {"from", "to", "satellite", "station"}) key += '\x1f' + rc.query_value(q).value_or("");
  // Without "from" the span starts now: not a repeatable request.
  if (!rc.query_value("from")) return compute_contacts(ctx, route, rc);
  if (auto hit = route.cache->find(key, generation)) return *hit;
  HttpResponse r = compute_contacts(ctx, route, rc);
  if (r.status == 200) route.cache->store(key, generation, r);
  return r;
}

HttpResponse compute_contacts(ServiceContext& ctx, const ContactRoute& route, RequestContext& rc) {
  const astro::Epoch from =
      rc.query_value("from") ? parse_epoch_field(*rc.query_value("from"), "from") : ctx.clock.now();
  const astro::Epoch to = rc.query_value("to") ? parse_epoch_field(*rc.query_value("to"), "to") : from + 86400.0;
  if (!(to - from > 0.0)) throw_unprocessable("to", "to must be after from");
  if (to - from > kMaxSpanS) throw_unprocessable("to", "at most 7 days from 'from'");
  std::vector<controller::GroundStation> stations;
  for (const auto& g : route.stations) {
    if (!rc.query_value("station") || *rc.query_value("station") == g.name) stations.push_back(g);
  }
  if (stations.empty()) throw ApiError(404, "not_found", "no ground station '" + *rc.query_value("station") + "'");
  struct Od {
    std::string satellite;
    astro::CartesianState state;
  };
  std::vector<Od> ods;
  json skipped = json::array();
  std::string fleet_name;
  read_snapshot(ctx, [&](storage::Database& db) {
    const auto f = fleet_or_404(db, rc.param("fleet"));
    fleet_name = f.name;
    std::vector<storage::SatelliteRecord> sats;
    if (auto name = rc.query_value("satellite")) {
      sats.push_back(satellite_or_404(db, f, *name));
    } else {
      sats = storage::FleetRepository(db).list_satellites(f.id);
    }
    storage::StateVectorRepository vectors(db);
    for (const auto& s : sats) {
      const auto v = vectors.latest_at_or_before(s.id, storage::to_tai_ns(from));
      if (!v) {
        skipped.push_back({{"satellite", s.name}, {"reason", "no OD at or before 'from'"}});
        continue;
      }
      astro::CartesianState x;
      x.epoch = storage::from_tai_ns(v->epoch_tai_ns);
      x.r_eci_m = v->r_eci_m;
      x.v_eci_m_s = v->v_eci_m_s;
      if (from - x.epoch > kMaxOdAgeS) {
        skipped.push_back({{"satellite", s.name}, {"reason", "latest OD more than 7 days before 'from'"},
                           {"od_epoch", x.epoch.to_iso8601_utc(3)}});
        continue;
      }
      ods.push_back({s.name, x});
    }
    return 0;
  });
  std::vector<astro::Epoch> epochs;
  for (double s = 0.0; s < to - from; s += kSampleStepS) epochs.push_back(from + s);
  epochs.push_back(to);
  controller::NumericalTrajectorySource source(controller::fit_propagator_options());
  const auto force = std::make_shared<astro::ForceModel>(route.gravity);
  std::vector<estimator::TrajectorySource::Request> requests;
  for (const auto& od : ods) {
    source.set_force_model(od.satellite, force);
    requests.push_back({od.satellite, od.state});
  }
  json contacts = json::array();
  const auto tracks = source.propagate_many(requests, epochs);
  const auto earth = astro::EarthOrientation::standard();
  for (std::size_t i = 0; i < ods.size(); ++i) {
    for (const auto& c : controller::predict_contacts({ods[i].satellite, tracks[i]}, stations, *earth)) {
      contacts.push_back({{"satellite", c.satellite},
                          {"station", c.station},
                          {"rise", c.rise.to_iso8601_utc(3)},
                          {"set", c.set.to_iso8601_utc(3)},
                          {"culmination", c.culmination.to_iso8601_utc(3)},
                          {"duration_s", c.set - c.rise},
                          {"max_elevation_deg", c.max_elevation_rad * kRadToDeg},
                          {"rise_clipped", c.rise_clipped},
                          {"set_clipped", c.set_clipped},
                          {"od_epoch", ods[i].state.epoch.to_iso8601_utc(3)}});
    }
  }
  json stations_out = json::array();
  for (const auto& g : stations) stations_out.push_back(station_json(g));
  return json_response(200, {{"fleet", fleet_name},
                             {"from", from.to_iso8601_utc(3)},
                             {"to", to.to_iso8601_utc(3)},
                             {"model", std::string(kGravity) + " gravity, no drag, from the latest OD at or before 'from'"},
                             {"stations", stations_out},
                             {"contacts", contacts},
                             {"skipped", skipped}});
}

}  // namespace

void register_contact_routes(Router& router, ServiceContext& ctx) {
  auto route = std::make_shared<ContactRoute>();
  route->stations = load_ground_stations(ctx.config.ground_stations_file,
                                         ctx.config.ground_station_min_elevation_deg * astro::constants::kDegToRad);
  route->gravity = controller::make_gravity(kGravity);
  router.add("GET", "/api/v1/fleets/{fleet}/contacts", Access::kRead,
             [&ctx, route](RequestContext& rc) { return get_contacts(ctx, *route, rc); }, Cost::kHeavy);
}

}  // namespace dragfleet::service
