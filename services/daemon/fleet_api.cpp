// Fleets, satellites, slot plans.
#include <cmath>

#include "controller/lqr_options_codec.hpp"
#include "controller/phasing_options_codec.hpp"
#include "services/daemon/api_error.hpp"
#include "astro/sgp4/tle.hpp"
#include "services/daemon/api_json.hpp"
#include "services/daemon/api_routes.hpp"
#include "services/daemon/json_io.hpp"
#include "services/daemon/page_cursor.hpp"
#include "storage/state_vector_repository.hpp"

namespace dragfleet::service {

using nlohmann::json;

std::int64_t integer_query(const RequestContext& rc, const char* name, std::int64_t fallback, std::int64_t max) {
  const auto v = rc.query_value(name);
  if (!v) return fallback;
  std::int64_t n = 0;
  try {
    std::size_t used = 0;
    n = std::stoll(*v, &used);
    if (used != v->size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw_unprocessable(name, std::string(name) + " must be an integer");
  }
  if (n < 1 || n > max) throw_unprocessable(name, std::string(name) + " must be 1.." + std::to_string(max));
  return n;
}

storage::FleetRecord fleet_or_404(storage::Database& db, const std::string& name) {
  auto f = storage::FleetRepository(db).find_fleet(name);
  if (!f) throw_not_found("fleet '" + name + "'");
  return *f;
}

storage::SatelliteRecord satellite_or_404(storage::Database& db, const storage::FleetRecord& fleet,
                                          const std::string& name) {
  auto s = storage::FleetRepository(db).find_satellite(fleet.id, name);
  if (!s) throw_not_found("satellite '" + name + "' of fleet '" + fleet.name + "'");
  return *s;
}

namespace {

const std::set<std::string> kMethods = {"phasing", "lqr", "formation3d"};

std::string utc_date(const astro::Epoch& t) {
  const auto c = t.to_calendar();
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", c.year, c.month, c.day);
  return buf;
}

// HH:MM -> HH:MM:00, so that the column always reads HH:MM:SS.
std::string normalised_time_of_day(const std::string& text, const std::string& field) {
  const double s = parse_time_of_day(text, field);
  char buf[16];
  const int total = static_cast<int>(s);
  std::snprintf(buf, sizeof buf, "%02d:%02d:%02d", total / 3600, (total / 60) % 60, total % 60);
  return buf;
}

/// A fleet's settings are its controller's options: read by the method's one codec, which refuses an unknown or
/// mistyped key with its path (422), so that nothing an operator sets is silently ignored.
void validate_settings(const std::string& method, const json& settings) {
  try {
    if (method == "phasing") (void)controller::decode_phasing_options(settings);
    if (method == "lqr") (void)controller::decode_lqr_options(settings);
    if (method == "formation3d" && !settings.empty()) {
      throw controller::OptionsError("'" + settings.begin().key() +
                                         "' is not a known key: formation3d fleets take no settings (a maneuver's "
                                         "options are given with the maneuver)",
                                     settings.begin().key());
    }
  } catch (const controller::OptionsError& e) {
    std::string pointer = "/settings/";
    for (char ch : e.path()) pointer += ch == '.' ? '/' : ch;
    throw_unprocessable(pointer, std::string("settings: ") + e.what());
  } catch (const InvalidArgument& e) {
    throw_unprocessable("/settings", std::string("settings: ") + e.what());
  }
}

/// `db` is the transaction of a PATCH: the fleet exists, and its reference must be one of its satellites (a new
/// fleet may name its reference before its satellites are added).
void apply_fleet_fields(const json& body, storage::FleetRecord& f, storage::Database* db = nullptr) {
  if (auto v = optional_string(body, "reference_satellite", "")) {
    require_name(*v, "/reference_satellite");
    if (db != nullptr && !storage::FleetRepository(*db).find_satellite(f.id, *v)) {
      std::string names;
      for (const auto& s : storage::FleetRepository(*db).list_satellites(f.id)) {
        names += (names.empty() ? "" : ", ") + s.name;
      }
      throw_unprocessable("/reference_satellite",
                          "reference_satellite '" + *v + "' is not a satellite of fleet '" + f.name + "' (" +
                              (names.empty() ? std::string("it has none yet") : "its satellites: " + names) + ")");
    }
    f.reference_satellite = *v;
  }
  if (auto v = optional_string(body, "cycle_utc", "")) f.cycle_utc = normalised_time_of_day(*v, "/cycle_utc");
  if (auto v = optional_number(body, "od_max_age_s", "")) f.od_max_age_s = require_positive(*v, "/od_max_age_s");
  if (body.contains("settings")) {
    if (!body.at("settings").is_object()) throw_unprocessable("/settings", "settings must be an object");
    require_finite_json(body.at("settings"));
    validate_settings(f.method, body.at("settings"));
    f.settings_json = body.at("settings").dump();
  }
}

json fleet_detail(storage::Database& db, const storage::FleetRecord& f) {
  storage::FleetRepository fleets(db);
  storage::PlanRepository plans(db);
  json out = fleet_json(f);
  out["satellites"] = json::array();
  for (const auto& s : fleets.list_satellites(f.id)) out["satellites"].push_back(satellite_json(s));
  const auto slots = fleets.current_slot_plan(f.id);
  out["slots"] = slots ? slot_plan_json(*slots) : json(nullptr);
  const auto plan = plans.latest_plan(f.id, "cycle");
  out["plan_in_force"] = plan ? plan_summary_json(*plan, plans.command_count(plan->id)) : json(nullptr);
  const auto run = plans.last_cycle_run(f.id, std::nullopt);
  out["last_cycle"] = run ? cycle_run_json(*run) : json(nullptr);
  return out;
}

HttpResponse create_fleet(ServiceContext& ctx, RequestContext& rc) {
  const json body = parse_json_object_body(rc.request);
  reject_unknown_keys(body, {"name", "method", "reference_satellite", "cycle_utc", "od_max_age_s", "settings"}, "");
  storage::FleetRecord f;
  f.name = required_string(body, "name", "");
  require_name(f.name, "/name");
  f.method = required_string(body, "method", "");
  if (kMethods.count(f.method) == 0) {
    throw_unprocessable("/method", "method '" + f.method + "' is not one of phasing, lqr, formation3d");
  }
  apply_fleet_fields(body, f);
  const astro::Epoch now = ctx.clock.now();
  f.created_at = f.updated_at = now.to_iso8601_utc(3);
  // The scheduler's first cycle is the next one at cycle_utc, not one of the past (a fleet created at 15:00 with a
  // 12:00 cycle does not run at once).
  if (now.seconds_of_day_utc() >= parse_time_of_day(f.cycle_utc, "/cycle_utc")) f.last_scheduled_date = utc_date(now);
  return write_transaction(ctx, [&](storage::Database& db) {
    storage::FleetRepository repo(db);
    if (repo.find_fleet(f.name)) throw_conflict("fleet '" + f.name + "' already exists");
    f.id = repo.insert_fleet(f);
    HttpResponse r = json_response(201, fleet_detail(db, *repo.find_fleet(f.name)));
    r.headers.emplace_back("Location", "/api/v1/fleets/" + f.name);
    return r;
  });
}

HttpResponse patch_fleet(ServiceContext& ctx, RequestContext& rc) {
  const json body = parse_json_object_body(rc.request);
  reject_unknown_keys(body, {"method", "reference_satellite", "cycle_utc", "od_max_age_s", "settings"}, "");
  return write_transaction(ctx, [&](storage::Database& db) {
    storage::FleetRecord f = fleet_or_404(db, rc.param("fleet"));
    if (auto m = optional_string(body, "method", ""); m && *m != f.method) {
      throw_conflict("the method of fleet '" + f.name + "' is " + f.method + " and cannot be changed; create a new fleet");
    }
    apply_fleet_fields(body, f, &db);
    f.updated_at = ctx.clock.now_iso();
    storage::FleetRepository(db).update_fleet(f);
    return json_response(200, fleet_detail(db, f));
  });
}

/// The NORAD catalogue number: an integer in 1 .. 339999 (the Alpha-5 range: "A0001" = 100001, ..., "Z9999" =
/// 339999) or that text (five digits, or Alpha-5); null or absent = none.
std::optional<std::int64_t> norad_id_field(const json& body) {
  if (!body.contains("norad_id") || body.at("norad_id").is_null()) return std::nullopt;
  const json& v = body.at("norad_id");
  std::int64_t id = 0;
  if (v.is_number_integer()) {
    id = v.is_number_unsigned() && v.get<std::uint64_t>() > 339999 ? 340000 : v.get<std::int64_t>();
  } else if (v.is_string()) {
    try {
      id = astro::sgp4::parse_alpha5(v.get<std::string>());
    } catch (const ParseError&) {
      throw_unprocessable("/norad_id", "norad_id '" + v.get<std::string>() +
                                            "' is not a catalogue number (digits or Alpha-5, e.g. 25544, A0001)");
    }
  } else {
    throw_unprocessable("/norad_id", "norad_id must be an integer (or its Alpha-5 text)");
  }
  if (id < 1 || id > 339999) throw_unprocessable("/norad_id", "norad_id must be within 1 .. 339999 (Alpha-5 range)");
  return id;
}

HttpResponse put_satellite(ServiceContext& ctx, RequestContext& rc) {
  const json body = parse_json_object_body(rc.request);
  reject_unknown_keys(body, {"mass_kg", "bc_low_kg_m2", "bc_high_kg_m2", "shape", "attitude_modes", "oem_object_id",
                             "oem_object_name", "enabled", "norad_id"},
                      "");
  const std::string name = rc.param("sat");
  require_name(name, "satellite");
  storage::SatelliteRecord s;
  s.name = name;
  s.mass_kg = require_positive(required_number(body, "mass_kg", ""), "/mass_kg");
  if (auto v = optional_number(body, "bc_low_kg_m2", "")) s.bc_low_kg_m2 = require_positive(*v, "/bc_low_kg_m2");
  if (auto v = optional_number(body, "bc_high_kg_m2", "")) s.bc_high_kg_m2 = require_positive(*v, "/bc_high_kg_m2");
  if (s.bc_low_kg_m2 && s.bc_high_kg_m2 && !(*s.bc_low_kg_m2 > *s.bc_high_kg_m2)) {
    // BC = m / (C_D A): the high-drag attitude shows more area, so its BC is the smaller one (Planet Eq. 5).
    throw_unprocessable("/bc_high_kg_m2", "bc_high_kg_m2 must be smaller than bc_low_kg_m2 (more area in high drag)");
  }
  if (body.contains("shape") && !body.at("shape").is_null()) {
    if (!body.at("shape").is_object() && !body.at("shape").is_string()) {
      throw_unprocessable("/shape", "shape must be a named shape (string) or a panel description (object)");
    }
    require_finite_json(body.at("shape"));
    s.shape_json = body.at("shape").dump();
  }
  if (body.contains("attitude_modes")) {
    const json& modes = body.at("attitude_modes");
    if (!modes.is_array()) throw_unprocessable("/attitude_modes", "attitude_modes must be an array of strings");
    for (std::size_t k = 0; k < modes.size(); ++k) {
      if (!modes[k].is_string()) throw_unprocessable("/attitude_modes/" + std::to_string(k), "must be a string");
    }
    s.attitude_modes_json = modes.dump();
  }
  s.oem_object_id = optional_string(body, "oem_object_id", "");
  s.oem_object_name = optional_string(body, "oem_object_name", "");
  s.enabled = optional_bool(body, "enabled", "").value_or(true);
  s.norad_id = norad_id_field(body);
  s.created_at = s.updated_at = ctx.clock.now_iso();
  return write_transaction(ctx, [&](storage::Database& db) {
    const storage::FleetRecord f = fleet_or_404(db, rc.param("fleet"));
    if (f.method == "phasing" && (!s.bc_low_kg_m2 || !s.bc_high_kg_m2)) {
      throw_unprocessable(!s.bc_low_kg_m2 ? "/bc_low_kg_m2" : "/bc_high_kg_m2",
                          "a satellite of a phasing fleet needs bc_low_kg_m2 and bc_high_kg_m2");
    }
    storage::FleetRepository repo(db);
    if (s.oem_object_id) {
      const auto other = repo.find_satellite_by_oem_object_id(*s.oem_object_id);
      if (other && !(other->fleet_id == f.id && other->name == s.name)) {
        throw_conflict("OEM OBJECT_ID '" + *s.oem_object_id + "' is already mapped to another satellite");
      }
    }
    if (s.oem_object_name) {
      const auto other = repo.find_satellite_by_oem_object_name(*s.oem_object_name);
      if (other && !(other->fleet_id == f.id && other->name == s.name)) {
        throw_conflict("OEM OBJECT_NAME '" + *s.oem_object_name + "' is already mapped to another satellite");
      }
    }
    if (s.norad_id) {
      const auto other = repo.find_satellite_by_norad_id(f.id, *s.norad_id);
      if (other && other->name != s.name) {
        throw_conflict("norad_id " + std::to_string(*s.norad_id) + " is already satellite '" + other->name +
                       "' of fleet '" + f.name + "'");
      }
    }
    s.fleet_id = f.id;
    const bool created = repo.upsert_satellite(s);
    HttpResponse r = json_response(created ? 201 : 200, satellite_json(*repo.find_satellite_by_id(s.id)));
    if (created) r.headers.emplace_back("Location", "/api/v1/fleets/" + f.name + "/satellites/" + s.name);
    return r;
  });
}

HttpResponse get_satellite(ServiceContext& ctx, RequestContext& rc) {
  return read_snapshot(ctx, [&](storage::Database& db) {
    const auto f = fleet_or_404(db, rc.param("fleet"));
    const auto s = satellite_or_404(db, f, rc.param("sat"));
    storage::StateVectorRepository vectors(db);
    json out = satellite_json(s);
    const auto latest = vectors.latest_at_or_before(s.id, std::numeric_limits<std::int64_t>::max());
    out["od"] = {{"state_vectors", vectors.count_for(s.id)},
                 {"covariances", vectors.covariance_count_for(s.id)},
                 {"latest", latest ? state_vector_json(*latest) : json(nullptr)}};
    return json_response(200, out);
  });
}

HttpResponse put_slots(ServiceContext& ctx, RequestContext& rc) {
  const json body = parse_json_object_body(rc.request);
  reject_unknown_keys(body, {"kind", "spacing_deg", "angles_deg"}, "");
  storage::SlotPlanRecord p;
  p.kind = required_string(body, "kind", "");
  if (p.kind == "fixed") {
    const double spacing = required_number(body, "spacing_deg", "");
    if (!(spacing > 0.0 && spacing < 360.0)) throw_unprocessable("/spacing_deg", "spacing_deg must be in (0, 360)");
    p.spacing_deg = spacing;
  } else if (p.kind == "custom") {
    if (!body.contains("angles_deg") || !body.at("angles_deg").is_array() || body.at("angles_deg").empty()) {
      throw_unprocessable("/angles_deg", "a custom slot plan needs a non-empty array angles_deg");
    }
    const json& a = body.at("angles_deg");
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::string where = "/angles_deg/" + std::to_string(k);
      if (!a[k].is_number() || !std::isfinite(a[k].get<double>())) throw_unprocessable(where, "must be a number");
      const double v = a[k].get<double>();
      if (v < 0.0 || v >= 360.0) throw_unprocessable(where, "slot angles are in [0, 360)");
    }
    p.angles_deg_json = a.dump();
  } else if (p.kind != "equal") {
    throw_unprocessable("/kind", "kind '" + p.kind + "' is not one of equal, fixed, custom");
  }
  if (p.kind != "fixed" && body.contains("spacing_deg")) {
    throw_unprocessable("/spacing_deg", "spacing_deg belongs to kind fixed");
  }
  if (p.kind != "custom" && body.contains("angles_deg")) {
    throw_unprocessable("/angles_deg", "angles_deg belongs to kind custom");
  }
  p.created_at = ctx.clock.now_iso();
  return write_transaction(ctx, [&](storage::Database& db) {
    const auto f = fleet_or_404(db, rc.param("fleet"));
    p.fleet_id = f.id;
    const auto stored = storage::FleetRepository(db).insert_slot_plan(p);
    return json_response(201, slot_plan_json(stored));
  });
}

}  // namespace

void register_fleet_routes(Router& router, ServiceContext& ctx) {
  // Both lists are in name order, paginated like the others (limit, cursor / next_cursor); the default page
  // holds every fleet and every satellite of any fleet this service is sized for.
  router.add("GET", "/api/v1/fleets", Access::kRead, [&ctx](RequestContext& rc) {
    const PageRequest page = page_request(rc, "fleets", 500, 1000);
    return read_snapshot(ctx, [&](storage::Database& db) {
      auto fleets = storage::FleetRepository(db).list_fleets();
      json out = {{"fleets", json::array()}};
      out["next_cursor"] = page_of_list(fleets, "fleets", page, [](const auto& f) { return f.id; });
      for (const auto& f : fleets) out["fleets"].push_back(fleet_json(f));
      return json_response(200, out);
    });
  });
  router.add("POST", "/api/v1/fleets", Access::kOperate, [&ctx](RequestContext& rc) { return create_fleet(ctx, rc); });
  router.add("GET", "/api/v1/fleets/{fleet}", Access::kRead, [&ctx](RequestContext& rc) {
    return read_snapshot(ctx, [&](storage::Database& db) {
      return json_response(200, fleet_detail(db, fleet_or_404(db, rc.param("fleet"))));
    });
  });
  router.add("PATCH", "/api/v1/fleets/{fleet}", Access::kOperate,
             [&ctx](RequestContext& rc) { return patch_fleet(ctx, rc); });
  router.add("GET", "/api/v1/fleets/{fleet}/satellites", Access::kRead, [&ctx](RequestContext& rc) {
    const PageRequest page = page_request(rc, "satellites", 1000, 1000);
    return read_snapshot(ctx, [&](storage::Database& db) {
      const auto f = fleet_or_404(db, rc.param("fleet"));
      auto sats = storage::FleetRepository(db).list_satellites(f.id);
      json out = {{"satellites", json::array()}};
      out["next_cursor"] = page_of_list(sats, "satellites", page, [](const auto& s) { return s.id; });
      for (const auto& s : sats) out["satellites"].push_back(satellite_json(s));
      return json_response(200, out);
    });
  });
  router.add("GET", "/api/v1/fleets/{fleet}/satellites/{sat}", Access::kRead,
             [&ctx](RequestContext& rc) { return get_satellite(ctx, rc); });
  router.add("PUT", "/api/v1/fleets/{fleet}/satellites/{sat}", Access::kOperate,
             [&ctx](RequestContext& rc) { return put_satellite(ctx, rc); });
  router.add("GET", "/api/v1/fleets/{fleet}/slots", Access::kRead, [&ctx](RequestContext& rc) {
    return read_snapshot(ctx, [&](storage::Database& db) {
      const auto f = fleet_or_404(db, rc.param("fleet"));
      storage::FleetRepository repo(db);
      const auto current = repo.current_slot_plan(f.id);
      json out = {{"current", current ? slot_plan_json(*current) : json(nullptr)}, {"versions", json::array()}};
      for (const auto& p : repo.list_slot_plans(f.id)) out["versions"].push_back(slot_plan_json(p));
      return json_response(200, out);
    });
  });
  router.add("PUT", "/api/v1/fleets/{fleet}/slots", Access::kOperate,
             [&ctx](RequestContext& rc) { return put_slots(ctx, rc); });
}

}  // namespace dragfleet::service
