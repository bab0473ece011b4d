// Element-set ingest (issue 23): POST /api/v1/fleets/{fleet}/element-sets takes TLE text or a CCSDS OMM (KVN,
// XML, CelesTrak / Space-Track JSON), matches each element set to a satellite of the fleet by its NORAD
// catalogue number (satellites.norad_id; or, for a body with one set, the satellite named by ?satellite=), stores
// it in element_sets and the OD states it produces (services/ingest/element_set_batch.hpp: SGP4 at the epoch and
// every step_s over one orbit, TEME -> GCRF) as ordinary state vectors with od_source = tle, so the next cycle
// weighs them with the TLE noise model.
//
// One transaction: any refused element set refuses the whole request (4xx naming the set, the field and, for
// TLE, the line and columns) and nothing is stored. Re-posting the same element sets is idempotent (200, counted
// as duplicates); another element set of a satellite at the same epoch, or a state that differs from a stored one
// at the same epoch, is a 409.
#include <map>
#include <optional>

#include "astro/frames/earth_orientation.hpp"
#include "controller/json_reader.hpp"
#include "controller/phasing_options_codec.hpp"
#include "estimator/od_noise_model.hpp"
#include "services/daemon/api_error.hpp"
#include "services/daemon/api_json.hpp"
#include "services/daemon/api_routes.hpp"
#include "services/daemon/auth.hpp"
#include "services/daemon/json_io.hpp"
#include "services/ingest/element_set_batch.hpp"
#include "services/ingest/strict_json.hpp"
#include "storage/element_set_repository.hpp"
#include "storage/epoch_codec.hpp"
#include "storage/state_vector_repository.hpp"

namespace dragfleet::service {

using nlohmann::json;

namespace {

namespace sgp4 = astro::sgp4;

[[noreturn]] void refuse(const ingest::ElementSetError& e) {
  json details = {{"field", e.field()},
                  {"element_set", e.index() >= 0 ? json(e.index()) : json(nullptr)},
                  {"line", e.line() > 0 ? json(e.line()) : json(nullptr)}};
  if (e.first_column() > 0) details["columns"] = {e.first_column(), e.last_column()};
  throw ApiError(422, "invalid_element_set", std::string(e.what()) + "; nothing was stored", details);
}

[[noreturn]] void refuse_set(int index, const std::string& field, const std::string& message) {
  throw ApiError(422, "invalid_element_set", "element set " + std::to_string(index + 1) + ": " + message +
                                                 "; nothing was stored",
                 {{"field", field}, {"element_set", index}, {"line", nullptr}});
}

/// The mean elements as stored: the printed values (rev/day, deg) and the identity of the set. Deterministic text,
/// so that the same element set gives the same document (the duplicate test compares it).
json mean_elements_json(const sgp4::GpElementSet& s) {
  const sgp4::GpElementsInTleUnits p = sgp4::tle_units_of(s);
  return {{"theory", "SGP4"},
          {"object_name", s.object_name},
          {"object_id", s.object_id},
          {"norad_cat_id", s.catalog_number},
          {"classification", std::string(1, s.classification)},
          {"epoch", s.epoch.to_iso8601_utc(6)},
          {"mean_motion_rev_day", p.mean_motion_rev_day},
          {"eccentricity", p.eccentricity},
          {"inclination_deg", p.inclination_deg},
          {"ra_of_asc_node_deg", p.raan_deg},
          {"arg_of_pericenter_deg", p.arg_perigee_deg},
          {"mean_anomaly_deg", p.mean_anomaly_deg},
          {"mean_motion_dot_rev_day2", p.mean_motion_dot_over_2_rev_day2},
          {"mean_motion_ddot_rev_day3", p.mean_motion_ddot_over_6_rev_day3},
          {"bstar_per_earth_radius", p.bstar_per_earth_radius},
          {"ephemeris_type", s.ephemeris_type},
          {"element_set_no", s.element_set_number},
          {"rev_at_epoch", s.rev_at_epoch}};
}

json noise_json(const estimator::OdNoiseModel& m) {
  return {{"radial_m", m.radial_m},
          {"along_track_m", m.along_track_m},
          {"cross_track_m", m.cross_track_m},
          {"velocity_m_s", m.velocity_m_s},
          {"semi_major_axis_m", m.semi_major_axis_m}};
}

/// The noise model a cycle of this fleet weighs the satellite's TLE states with: the phasing controller's
/// od_noise settings (per satellite, else per source, else the default of estimator/od_noise_model.hpp); other
/// methods do not weigh OD, they get the default.
estimator::OdNoiseModel tle_noise_of(const storage::FleetRecord& fleet, const std::string& satellite) {
  if (fleet.method == "phasing") {
    try {
      const controller::PhasingCampaignOptions o =
          controller::decode_phasing_options(stored_json(fleet.settings_json), "fleet settings");
      return o.controller.od_noise_of(satellite, estimator::OdSource::kTle);
    } catch (const controller::OptionsError&) {
      // Settings an older version stored and this one refuses: the cycle will say so; the answer gives the default.
    }
  }
  return estimator::default_od_noise(estimator::OdSource::kTle, estimator::OdNoiseModel{});
}

double step_query(const RequestContext& rc) {
  const std::optional<std::string> v = rc.query_value("step_s");
  if (!v) return 600.0;
  double step = 0.0;
  try {
    std::size_t used = 0;
    step = std::stod(*v, &used);
    if (used != v->size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw_unprocessable("step_s", "step_s must be a number of seconds, not '" + *v + "'");
  }
  if (!(step >= 60.0 && step <= 3600.0)) throw_unprocessable("step_s", "step_s must be within [60, 3600] s");
  return step;
}

HttpResponse post_element_sets(ServiceContext& ctx, RequestContext& rc) {
  const astro::Epoch now = ctx.clock.now();
  const std::string format = ingest::element_set_format(media_type(rc.request.header("content-type")), rc.request.body);
  if (format.empty()) {
    throw ApiError(415, "unsupported_media_type",
                   "POST /api/v1/fleets/{fleet}/element-sets takes TLE text (text/plain), a CCSDS OMM in KVN "
                   "(application/ccsds-omm, or text/plain starting with CCSDS_OMM_VERS), in XML (application/xml) "
                   "or as CelesTrak/Space-Track JSON (application/json), not '" +
                       rc.request.header("content-type") + "'");
  }
  const ingest::ElementSetStateGrid grid{step_query(rc)};
  const std::optional<std::string> satellite_param = rc.query_value("satellite");
  std::vector<ingest::IncomingElementSet> sets;
  try {
    sets = ingest::parse_element_sets(rc.request.body, format);
  } catch (const ingest::ElementSetError& e) {
    refuse(e);
  } catch (const ingest::JsonInputError& e) {
    throw ApiError(400, "malformed_json", e.what());
  }
  if (satellite_param && sets.size() != 1) {
    throw_unprocessable("satellite", "?satellite= names the satellite of a single element set; the body holds " +
                                         std::to_string(sets.size()) + " (match them by norad_id instead)");
  }
  std::vector<std::vector<ingest::ElementSetState>> states(sets.size());
  for (std::size_t k = 0; k < sets.size(); ++k) {
    try {
      states[k] = ingest::element_set_states(sets[k].elements, static_cast<int>(k), grid, ctx.config.ingest, now);
    } catch (const ingest::ElementSetError& e) {
      refuse(e);
    }
  }

  auto lease = ctx.pool.acquire();
  storage::Database& db = lease.db();
  storage::Transaction tx(db, storage::Transaction::Mode::kImmediate);
  const storage::FleetRecord fleet = fleet_or_404(db, rc.param("fleet"));
  storage::FleetRepository fleets(db);
  // Match every set first: an unknown one refuses the request before anything is written.
  std::vector<storage::SatelliteRecord> matched;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const int index = static_cast<int>(k);
    const sgp4::GpElementSet& e = sets[k].elements;
    if (satellite_param) {
      const storage::SatelliteRecord s = satellite_or_404(db, fleet, *satellite_param);
      if (s.norad_id && *s.norad_id != e.catalog_number) {
        refuse_set(index, "norad_id",
                   "catalogue number " + std::to_string(e.catalog_number) + " is not satellite '" + s.name +
                       "' (norad_id " + std::to_string(*s.norad_id) + ")");
      }
      matched.push_back(s);
      continue;
    }
    const auto s = fleets.find_satellite_by_norad_id(fleet.id, e.catalog_number);
    if (!s) {
      refuse_set(index, "norad_id",
                 "catalogue number " + std::to_string(e.catalog_number) +
                     (e.object_name.empty() ? "" : " ('" + e.object_name + "')") + " is not a satellite of fleet '" +
                     fleet.name + "' (set norad_id on the satellite, or name it with ?satellite= for a single set)");
    }
    matched.push_back(*s);
  }
  for (std::size_t a = 0; a < sets.size(); ++a) {
    for (std::size_t b = a + 1; b < sets.size(); ++b) {
      if (matched[a].id == matched[b].id && sets[a].elements.epoch == sets[b].elements.epoch &&
          !(sets[a].elements == sets[b].elements)) {
        refuse_set(static_cast<int>(b), "epoch",
                   "two different element sets of satellite '" + matched[b].name + "' at epoch " +
                       sets[b].elements.epoch.to_iso8601_utc(6) + " (element set " + std::to_string(a + 1) + ")");
      }
    }
  }

  storage::StateVectorRepository vectors(db);
  storage::ElementSetRepository element_sets(db);
  storage::UploadRecord upload;
  upload.received_at = now.to_iso8601_utc(3);
  upload.format = format;
  upload.body_sha256 = sha256_hex(rc.request.body);
  const std::int64_t upload_id = vectors.insert_upload(upload);
  std::int64_t sets_accepted = 0, sets_duplicate = 0, states_accepted = 0, states_duplicate = 0;
  json listed = json::array();
  std::map<std::string, json> noise_by_satellite;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const sgp4::GpElementSet& e = sets[k].elements;
    const storage::SatelliteRecord& sat = matched[k];
    storage::ElementSetRecord rec;
    rec.fleet_id = fleet.id;
    rec.satellite_id = sat.id;
    rec.norad_id = e.catalog_number;
    rec.epoch_tai_ns = storage::to_tai_ns(e.epoch);
    rec.epoch_utc = e.epoch.to_iso8601_utc(6);
    rec.format = format;
    rec.raw_text = sets[k].raw_text;
    rec.mean_elements_json = mean_elements_json(e).dump();
    rec.received_at = upload.received_at;
    rec.upload_id = upload_id;
    const storage::InsertOutcome set_outcome = element_sets.insert(rec);
    if (set_outcome == storage::InsertOutcome::kConflict) {
      throw_conflict("element set " + std::to_string(k + 1) + ": satellite '" + sat.name +
                         "' already has a different element set at epoch " + rec.epoch_utc + "; nothing was stored",
                     {{"element_set", k}, {"field", "epoch"}});
    }
    (set_outcome == storage::InsertOutcome::kInserted ? sets_accepted : sets_duplicate) += 1;
    std::vector<storage::StateVectorRecord> records;
    json epochs = json::array();
    for (const ingest::ElementSetState& st : states[k]) {
      storage::StateVectorRecord v;
      v.satellite_id = sat.id;
      v.epoch_tai_ns = storage::to_tai_ns(st.epoch);
      v.epoch_utc = st.epoch.to_iso8601_utc(6);
      v.r_eci_m = st.r_gcrf_m;
      v.v_eci_m_s = st.v_gcrf_m_s;
      v.source_frame = "TEME";
      v.upload_id = upload_id;
      v.od_source = "tle";
      records.push_back(v);
      epochs.push_back(v.epoch_utc);
    }
    const auto outcomes = vectors.insert(records);
    for (std::size_t j = 0; j < outcomes.size(); ++j) {
      if (outcomes[j] == storage::InsertOutcome::kConflict) {
        throw_conflict("element set " + std::to_string(k + 1) + ": its state at " + records[j].epoch_utc +
                           " differs from the stored OD of satellite '" + sat.name +
                           "' at the same epoch; nothing was stored",
                       {{"element_set", k}, {"field", "epoch"}, {"epoch", records[j].epoch_utc}});
      }
      (outcomes[j] == storage::InsertOutcome::kInserted ? states_accepted : states_duplicate) += 1;
    }
    if (!noise_by_satellite.count(sat.name)) noise_by_satellite[sat.name] = noise_json(tle_noise_of(fleet, sat.name));
    listed.push_back({{"element_set", k},
                      {"satellite", sat.name},
                      {"norad_id", e.catalog_number},
                      {"object_name", e.object_name},
                      {"epoch", rec.epoch_utc},
                      {"stored", set_outcome == storage::InsertOutcome::kInserted ? "inserted" : "duplicate"},
                      {"states", records.size()},
                      {"state_epochs", epochs}});
  }
  const bool stored_something = sets_accepted > 0 || states_accepted > 0;
  vectors.update_upload_counts(upload_id, states_accepted, states_duplicate, 0);
  json noise = json::object();
  for (const auto& [name, model] : noise_by_satellite) noise[name] = model;
  const json body = {
      {"upload_id", stored_something ? json(upload_id) : json(nullptr)},
      {"format", format},
      {"propagator", "SGP4/SDP4 (Vallado et al. 2006, AIAA 2006-6753), WGS-72, improved mode; TEME -> GCRF"},
      {"earth_orientation", astro::EarthOrientation::standard()->description()},
      {"state_grid", {{"step_s", grid.step_s}, {"span", "one orbital period from the element set's epoch"}}},
      {"od_source", "tle"},
      {"noise_model", noise},
      {"element_sets", {{"accepted", sets_accepted}, {"duplicate", sets_duplicate}}},
      {"states", {{"accepted", states_accepted}, {"duplicate", states_duplicate}}},
      {"matched", listed}};
  HttpResponse response;
  if (stored_something) {
    tx.commit();
    ctx.generation.fetch_add(1);
    response = json_response(201, body);
  } else {
    response = json_response(200, body);  // a pure re-post: rolled back, no upload row
  }
  ctx.metrics.add_ingest(states_accepted, states_duplicate, 0);
  return response;
}

}  // namespace

void register_element_set_routes(Router& router, ServiceContext& ctx) {
  router.add("POST", "/api/v1/fleets/{fleet}/element-sets", Access::kOperate,
             [&ctx](RequestContext& rc) { return post_element_sets(ctx, rc); }, Cost::kHeavy);
}

}  // namespace dragfleet::service
