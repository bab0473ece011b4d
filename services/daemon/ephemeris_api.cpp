// OD ingest: POST /api/v1/ephemerides (CCSDS OEM KVN or JSON state vectors) and the stored states.
//
// One transaction per request. With on_error=reject (the default) any refused state refuses the whole request
// (422, or 409 when a state conflicts with a stored one at the same epoch) and nothing is stored; with
// on_error=skip the valid states are stored and the refused ones listed. Re-posting the same states is idempotent
// (counted as duplicates, 200). The commit (WAL, synchronous=FULL) is on disk before the 2xx is sent.
#include <algorithm>
#include <limits>
#include <map>

#include "services/daemon/api_error.hpp"
#include "services/daemon/api_json.hpp"
#include "services/daemon/api_routes.hpp"
#include "services/daemon/auth.hpp"
#include "services/daemon/json_io.hpp"
#include "services/daemon/page_cursor.hpp"
#include "services/ingest/ingest_batch.hpp"
#include "storage/epoch_codec.hpp"
#include "storage/state_vector_repository.hpp"

namespace dragfleet::service {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxListedRejections = 1000;

struct Resolution {
  std::optional<storage::SatelliteRecord> satellite;
  std::string fleet_name;
  std::string reason;
};

// How an OEM object or a JSON "satellite" finds its satellite: its mapped OBJECT_ID, else its mapped OBJECT_NAME,
// else the satellite of that name in the named fleet, else the one satellite of that name in any fleet.
Resolution resolve(storage::Database& db, const std::string& object_name, const std::string& object_id,
                   const std::optional<storage::FleetRecord>& fleet) {
  storage::FleetRepository repo(db);
  auto fits = [&](const storage::SatelliteRecord& s) { return !fleet || s.fleet_id == fleet->id; };
  auto found = [&](const storage::SatelliteRecord& s) {
    Resolution r;
    r.satellite = s;
    r.fleet_name = fleet ? fleet->name : repo.find_fleet_by_id(s.fleet_id)->name;
    return r;
  };
  if (!object_id.empty()) {
    if (auto s = repo.find_satellite_by_oem_object_id(object_id); s && fits(*s)) return found(*s);
  }
  if (auto s = repo.find_satellite_by_oem_object_name(object_name); s && fits(*s)) return found(*s);
  if (fleet) {
    if (auto s = repo.find_satellite(fleet->id, object_name)) return found(*s);
    return {std::nullopt, fleet->name,
            "object '" + object_name + "'" + (object_id.empty() ? "" : " (OBJECT_ID " + object_id + ")") +
                " is not a satellite of fleet '" + fleet->name + "' and is not mapped to one"};
  }
  const auto named = repo.find_satellites_named(object_name);
  if (named.size() == 1) return found(named.front());
  if (named.size() > 1) {
    return {std::nullopt, "",
            "satellite name '" + object_name + "' exists in several fleets: name the fleet (?fleet=...)"};
  }
  return {std::nullopt, "",
          "object '" + object_name + "'" + (object_id.empty() ? "" : " (OBJECT_ID " + object_id + ")") +
              " is not mapped to a satellite (set oem_object_id/oem_object_name on the satellite, or name the fleet)"};
}

json rejections_json(const std::vector<ingest::Rejection>& rejections) {
  json out = json::array();
  for (std::size_t k = 0; k < rejections.size() && k < kMaxListedRejections; ++k) {
    out.push_back({{"where", rejections[k].where}, {"object", rejections[k].object}, {"reason", rejections[k].reason}});
  }
  return out;
}

ingest::IngestBatch parse_body(const HttpRequest& req, const ingest::StateLimits& limits, const astro::Epoch& now) {
  const std::string type = media_type(req.header("content-type"));
  if (type == "application/json") {
    try {
      return ingest::batch_from_json(ingest::parse_state_vectors_json(req.body), limits, now);
    } catch (const ingest::JsonSyntaxError& e) {
      throw ApiError(400, "malformed_json", e.what());
    } catch (const ingest::StateVectorFormatError& e) {
      throw ApiError(422, "invalid_state_vectors", e.what(), {{"pointer", e.pointer()}});
    }
  }
  if (type == "text/plain" || type == "application/ccsds-oem" || type == "application/x-ccsds-oem") {
    try {
      return ingest::batch_from_oem(ingest::parse_oem(req.body), limits, now);
    } catch (const ingest::OemParseError& e) {
      throw ApiError(422, "invalid_oem", e.what(), {{"line", e.line()}, {"keyword", e.keyword()}});
    }
  }
  throw ApiError(415, "unsupported_media_type",
                 "POST /api/v1/ephemerides takes CCSDS OEM (Content-Type text/plain or application/ccsds-oem) or "
                 "JSON state vectors (application/json), not '" + req.header("content-type") + "'");
}

HttpResponse post_ephemerides(ServiceContext& ctx, RequestContext& rc) {
  const std::string on_error = rc.query_value("on_error").value_or("reject");
  if (on_error != "reject" && on_error != "skip") {
    throw_unprocessable("on_error", "on_error must be reject or skip");
  }
  const astro::Epoch now = ctx.clock.now();
  ingest::IngestBatch batch = parse_body(rc.request, ctx.config.ingest, now);
  const std::optional<std::string> fleet_param = rc.query_value("fleet");

  struct Counts {
    std::int64_t accepted = 0, duplicate = 0, covariances = 0, covariance_duplicates = 0;
  };
  Counts counts;
  json segments = json::array();
  std::int64_t upload_id = 0;
  auto lease = ctx.pool.acquire();
  storage::Database& db = lease.db();
  storage::Transaction tx(db, storage::Transaction::Mode::kImmediate);
  HttpResponse response;
  {
    storage::FleetRepository fleets(db);
    std::map<std::string, std::optional<storage::FleetRecord>> fleet_cache;
    auto fleet_named = [&](const std::optional<std::string>& name) -> std::optional<storage::FleetRecord> {
      if (!name) return std::nullopt;
      auto it = fleet_cache.find(*name);
      if (it == fleet_cache.end()) {
        auto f = fleets.find_fleet(*name);
        if (!f) throw_not_found("fleet '" + *name + "'");
        it = fleet_cache.emplace(*name, f).first;
      }
      return it->second;
    };
    // Resolve each (fleet, object) once.
    std::map<std::string, Resolution> resolved;
    auto resolution_of = [&](const std::string& name, const std::string& id,
                             const std::optional<std::string>& fleet) -> const Resolution& {
      const std::optional<std::string> f = fleet_param ? fleet_param : fleet;
      const std::string key = f.value_or("") + "\x1f" + name + "\x1f" + id;
      auto it = resolved.find(key);
      if (it == resolved.end()) it = resolved.emplace(key, resolve(db, name, id, fleet_named(f))).first;
      return it->second;
    };
    std::vector<storage::StateVectorRecord> records;
    std::vector<const ingest::IncomingVector*> sources;
    records.reserve(batch.vectors.size());
    for (const auto& v : batch.vectors) {
      const Resolution& r = resolution_of(v.object_name, v.object_id, v.fleet);
      if (!r.satellite) {
        batch.rejections.push_back({v.where, v.object_name, r.reason});
        continue;
      }
      storage::StateVectorRecord rec;
      rec.satellite_id = r.satellite->id;
      rec.epoch_tai_ns = storage::to_tai_ns(v.epoch);
      rec.epoch_utc = v.epoch.to_iso8601_utc(6);
      rec.r_eci_m = v.r_eci_m;
      rec.v_eci_m_s = v.v_eci_m_s;
      rec.source_frame = v.source_frame;
      rec.od_source = v.od_source;
      records.push_back(rec);
      sources.push_back(&v);
    }
    for (const auto& seg : batch.segments) {
      const Resolution& r = resolution_of(seg.object_name, seg.object_id, batch.fleet);
      segments.push_back({{"where", seg.where},
                          {"object_name", seg.object_name},
                          {"object_id", seg.object_id},
                          {"center_name", seg.center_name},
                          {"ref_frame", seg.ref_frame},
                          {"time_system", seg.time_system},
                          {"states", seg.states},
                          {"covariances", seg.covariances},
                          {"satellite", r.satellite ? json(r.satellite->name) : json(nullptr)},
                          {"fleet", r.satellite ? json(r.fleet_name) : json(nullptr)}});
    }
    auto refuse = [&](int status, const std::string& code, const std::string& message) {
      throw ApiError(status, code, message,
                     {{"accepted", 0},
                      {"duplicate", 0},
                      {"rejected", batch.rejections.size()},
                      {"rejections", rejections_json(batch.rejections)},
                      {"segments", segments}});
    };
    if (!batch.rejections.empty() && on_error == "reject") {
      refuse(422, "rejected_states",
             std::to_string(batch.rejections.size()) + " state(s) refused (first: " + batch.rejections[0].where +
                 ": " + batch.rejections[0].reason + "); nothing was stored. Fix them or post with on_error=skip");
    }
    storage::StateVectorRepository vectors(db);
    storage::UploadRecord upload;
    upload.received_at = now.to_iso8601_utc(3);
    upload.format = batch.format;
    upload.originator = batch.originator;
    upload.body_sha256 = sha256_hex(rc.request.body);
    upload_id = vectors.insert_upload(upload);
    for (auto& rec : records) rec.upload_id = upload_id;
    const auto outcomes = vectors.insert(records);
    bool conflict = false;
    for (std::size_t k = 0; k < outcomes.size(); ++k) {
      switch (outcomes[k]) {
        case storage::InsertOutcome::kInserted:
          ++counts.accepted;
          break;
        case storage::InsertOutcome::kDuplicate:
          ++counts.duplicate;
          break;
        case storage::InsertOutcome::kConflict:
          conflict = true;
          batch.rejections.push_back({sources[k]->where, sources[k]->object_name,
                                      "conflicts with the stored state of this satellite at epoch " +
                                          records[k].epoch_utc + " (same epoch, different values)"});
          break;
      }
    }
    for (const auto& cov : batch.covariances) {
      const Resolution& r = resolution_of(cov.object_name, cov.object_id, batch.fleet);
      if (!r.satellite) continue;  // its states were refused for the same reason
      storage::CovarianceRecord c;
      c.satellite_id = r.satellite->id;
      c.epoch_tai_ns = storage::to_tai_ns(cov.epoch);
      c.epoch_utc = cov.epoch.to_iso8601_utc(6);
      c.frame = cov.frame;
      c.lower_si_json = json(cov.lower_si).dump();
      c.upload_id = upload_id;
      switch (vectors.insert_covariance(c)) {
        case storage::InsertOutcome::kInserted:
          ++counts.covariances;
          break;
        case storage::InsertOutcome::kDuplicate:
          ++counts.covariance_duplicates;
          break;
        case storage::InsertOutcome::kConflict:
          conflict = true;
          batch.rejections.push_back({cov.where, cov.object_name,
                                      "covariance conflicts with the stored one at epoch " + c.epoch_utc});
          break;
      }
    }
    if (conflict && on_error == "reject") {
      refuse(409, "conflict", "state(s) conflict with stored OD at the same epoch; nothing was stored");
    }
    const bool stored_something = counts.accepted > 0 || counts.covariances > 0;
    vectors.update_upload_counts(upload_id, counts.accepted, counts.duplicate,
                                 static_cast<std::int64_t>(batch.rejections.size()));
    json body = {{"upload_id", stored_something ? json(upload_id) : json(nullptr)},
                 {"format", batch.format},
                 {"earth_orientation", batch.earth_orientation},
                 {"accepted", counts.accepted},
                 {"duplicate", counts.duplicate},
                 {"rejected", batch.rejections.size()},
                 {"covariances", {{"accepted", counts.covariances}, {"duplicate", counts.covariance_duplicates}}},
                 {"segments", segments},
                 {"rejections", rejections_json(batch.rejections)},
                 {"rejections_listed", std::min(batch.rejections.size(), kMaxListedRejections)}};
    if (stored_something) {
      tx.commit();
      ctx.generation.fetch_add(1);
      response = json_response(201, body);
    } else {
      // Nothing new: the transaction rolls back (no upload row for a pure re-post), the answer is still 200.
      response = json_response(200, body);
    }
  }
  ctx.metrics.add_ingest(counts.accepted, counts.duplicate, static_cast<std::int64_t>(batch.rejections.size()));
  return response;
}

}  // namespace

void register_ephemeris_routes(Router& router, ServiceContext& ctx) {
  router.add("POST", "/api/v1/ephemerides", Access::kOperate,
             [&ctx](RequestContext& rc) { return post_ephemerides(ctx, rc); }, Cost::kHeavy);
  router.add("GET", "/api/v1/fleets/{fleet}/satellites/{sat}/states", Access::kRead, [&ctx](RequestContext& rc) {
    return read_snapshot(ctx, [&](storage::Database& db) {
      const auto f = fleet_or_404(db, rc.param("fleet"));
      const auto s = satellite_or_404(db, f, rc.param("sat"));
      std::int64_t from = std::numeric_limits<std::int64_t>::min();
      std::int64_t to = std::numeric_limits<std::int64_t>::max();
      if (auto v = rc.query_value("from")) from = storage::to_tai_ns(parse_epoch_field(*v, "from"));
      if (auto v = rc.query_value("to")) to = storage::to_tai_ns(parse_epoch_field(*v, "to"));
      // Oldest first: a cursor continues after the epoch of the last state served.
      const PageRequest page = page_request(rc, "states", 1000, 100000);
      if (page.after) {
        const std::int64_t after = *page.after;
        from = std::max(from, after == std::numeric_limits<std::int64_t>::max() ? after : after + 1);
      }
      auto states = storage::StateVectorRepository(db).list(s.id, from, to, page.limit + 1);
      json out = {{"satellite", s.name}, {"fleet", f.name}, {"states", json::array()}};
      out["next_cursor"] = finish_page(states, "states", page, [](const auto& v) { return v.epoch_tai_ns; });
      for (const auto& v : states) out["states"].push_back(state_vector_json(v));
      return json_response(200, out);
    });
  }, Cost::kHeavy);
}

}  // namespace dragfleet::service
