#include "storage/fleet_repository.hpp"

namespace dragfleet::storage {

namespace {

constexpr std::string_view kFleetColumns =
    "id, name, method, reference_satellite, cycle_utc, od_max_age_s, settings, last_scheduled_date, created_at, "
    "updated_at";
constexpr std::string_view kSatelliteColumns =
    "id, fleet_id, name, mass_kg, bc_low_kg_m2, bc_high_kg_m2, shape, attitude_modes, oem_object_id, "
    "oem_object_name, enabled, created_at, updated_at, norad_id";
constexpr std::string_view kSlotColumns = "id, fleet_id, version, kind, spacing_deg, angles_deg, created_at";

FleetRecord read_fleet(const Statement& s) {
  FleetRecord f;
  f.id = s.column_int64(0);
  f.name = s.column_text(1);
  f.method = s.column_text(2);
  f.reference_satellite = s.column_optional_text(3);
  f.cycle_utc = s.column_text(4);
  f.od_max_age_s = s.column_double(5);
  f.settings_json = s.column_text(6);
  f.last_scheduled_date = s.column_optional_text(7);
  f.created_at = s.column_text(8);
  f.updated_at = s.column_text(9);
  return f;
}

SatelliteRecord read_satellite(const Statement& s) {
  SatelliteRecord r;
  r.id = s.column_int64(0);
  r.fleet_id = s.column_int64(1);
  r.name = s.column_text(2);
  r.mass_kg = s.column_double(3);
  r.bc_low_kg_m2 = s.column_optional_double(4);
  r.bc_high_kg_m2 = s.column_optional_double(5);
  r.shape_json = s.column_optional_text(6);
  r.attitude_modes_json = s.column_text(7);
  r.oem_object_id = s.column_optional_text(8);
  r.oem_object_name = s.column_optional_text(9);
  r.enabled = s.column_int64(10) != 0;
  r.created_at = s.column_text(11);
  r.updated_at = s.column_text(12);
  r.norad_id = s.column_optional_int64(13);
  return r;
}

SlotPlanRecord read_slot_plan(const Statement& s) {
  SlotPlanRecord p;
  p.id = s.column_int64(0);
  p.fleet_id = s.column_int64(1);
  p.version = s.column_int64(2);
  p.kind = s.column_text(3);
  p.spacing_deg = s.column_optional_double(4);
  p.angles_deg_json = s.column_text(5);
  p.created_at = s.column_text(6);
  return p;
}

template <class Record, class Reader>
std::vector<Record> read_all(Statement& s, Reader reader) {
  std::vector<Record> out;
  while (s.step()) out.push_back(reader(s));
  return out;
}

template <class Record, class Reader>
std::optional<Record> read_one(Statement& s, Reader reader) {
  if (!s.step()) return std::nullopt;
  return reader(s);
}

}  // namespace

std::int64_t FleetRepository::insert_fleet(const FleetRecord& f) {
  Statement s = db_.prepare(
      "INSERT INTO fleets (name, method, reference_satellite, cycle_utc, od_max_age_s, settings, "
      "last_scheduled_date, created_at, updated_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
  s.bind(1, f.name).bind(2, f.method).bind(3, f.reference_satellite).bind(4, f.cycle_utc).bind(5, f.od_max_age_s);
  s.bind(6, f.settings_json).bind(7, f.last_scheduled_date).bind(8, f.created_at).bind(9, f.updated_at);
  s.run();
  return db_.last_insert_rowid();
}

void FleetRepository::update_fleet(const FleetRecord& f) {
  Statement s = db_.prepare(
      "UPDATE fleets SET method = ?2, reference_satellite = ?3, cycle_utc = ?4, od_max_age_s = ?5, settings = ?6, "
      "last_scheduled_date = ?7, updated_at = ?8 WHERE id = ?1");
  s.bind(1, f.id).bind(2, f.method).bind(3, f.reference_satellite).bind(4, f.cycle_utc).bind(5, f.od_max_age_s);
  s.bind(6, f.settings_json).bind(7, f.last_scheduled_date).bind(8, f.updated_at);
  s.run();
}

std::optional<FleetRecord> FleetRepository::find_fleet(std::string_view name) {
  Statement s = db_.prepare("SELECT " + std::string(kFleetColumns) + " FROM fleets WHERE name = ?1");
  s.bind(1, name);
  return read_one<FleetRecord>(s, read_fleet);
}

std::optional<FleetRecord> FleetRepository::find_fleet_by_id(std::int64_t id) {
  Statement s = db_.prepare("SELECT " + std::string(kFleetColumns) + " FROM fleets WHERE id = ?1");
  s.bind(1, id);
  return read_one<FleetRecord>(s, read_fleet);
}

std::vector<FleetRecord> FleetRepository::list_fleets() {
  Statement s = db_.prepare("SELECT " + std::string(kFleetColumns) + " FROM fleets ORDER BY name");
  return read_all<FleetRecord>(s, read_fleet);
}

void FleetRepository::set_last_scheduled_date(std::int64_t fleet_id, std::string_view date) {
  Statement s = db_.prepare("UPDATE fleets SET last_scheduled_date = ?2 WHERE id = ?1");
  s.bind(1, fleet_id).bind(2, date);
  s.run();
}

bool FleetRepository::upsert_satellite(SatelliteRecord& r) {
  const std::optional<SatelliteRecord> existing = find_satellite(r.fleet_id, r.name);
  if (existing) {
    r.id = existing->id;
    r.created_at = existing->created_at;
    Statement s = db_.prepare(
        "UPDATE satellites SET mass_kg = ?2, bc_low_kg_m2 = ?3, bc_high_kg_m2 = ?4, shape = ?5, attitude_modes = ?6, "
        "oem_object_id = ?7, oem_object_name = ?8, enabled = ?9, updated_at = ?10, norad_id = ?11 WHERE id = ?1");
    s.bind(1, r.id).bind(2, r.mass_kg).bind(3, r.bc_low_kg_m2).bind(4, r.bc_high_kg_m2).bind(5, r.shape_json);
    s.bind(6, r.attitude_modes_json).bind(7, r.oem_object_id).bind(8, r.oem_object_name);
    s.bind(9, r.enabled ? 1 : 0).bind(10, r.updated_at).bind(11, r.norad_id);
    s.run();
    return false;
  }
  Statement s = db_.prepare(
      "INSERT INTO satellites (fleet_id, name, mass_kg, bc_low_kg_m2, bc_high_kg_m2, shape, attitude_modes, "
      "oem_object_id, oem_object_name, enabled, created_at, updated_at, norad_id) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)");
  s.bind(1, r.fleet_id).bind(2, r.name).bind(3, r.mass_kg).bind(4, r.bc_low_kg_m2).bind(5, r.bc_high_kg_m2);
  s.bind(6, r.shape_json).bind(7, r.attitude_modes_json).bind(8, r.oem_object_id).bind(9, r.oem_object_name);
  s.bind(10, r.enabled ? 1 : 0).bind(11, r.created_at).bind(12, r.updated_at).bind(13, r.norad_id);
  s.run();
  r.id = db_.last_insert_rowid();
  return true;
}

std::optional<SatelliteRecord> FleetRepository::find_satellite(std::int64_t fleet_id, std::string_view name) {
  Statement s =
      db_.prepare("SELECT " + std::string(kSatelliteColumns) + " FROM satellites WHERE fleet_id = ?1 AND name = ?2");
  s.bind(1, fleet_id).bind(2, name);
  return read_one<SatelliteRecord>(s, read_satellite);
}

std::optional<SatelliteRecord> FleetRepository::find_satellite_by_id(std::int64_t id) {
  Statement s = db_.prepare("SELECT " + std::string(kSatelliteColumns) + " FROM satellites WHERE id = ?1");
  s.bind(1, id);
  return read_one<SatelliteRecord>(s, read_satellite);
}

std::vector<SatelliteRecord> FleetRepository::list_satellites(std::int64_t fleet_id) {
  Statement s = db_.prepare("SELECT " + std::string(kSatelliteColumns) +
                            " FROM satellites WHERE fleet_id = ?1 ORDER BY name");
  s.bind(1, fleet_id);
  return read_all<SatelliteRecord>(s, read_satellite);
}

std::optional<SatelliteRecord> FleetRepository::find_satellite_by_oem_object_id(std::string_view object_id) {
  Statement s =
      db_.prepare("SELECT " + std::string(kSatelliteColumns) + " FROM satellites WHERE oem_object_id = ?1");
  s.bind(1, object_id);
  return read_one<SatelliteRecord>(s, read_satellite);
}

std::optional<SatelliteRecord> FleetRepository::find_satellite_by_oem_object_name(std::string_view object_name) {
  Statement s =
      db_.prepare("SELECT " + std::string(kSatelliteColumns) + " FROM satellites WHERE oem_object_name = ?1");
  s.bind(1, object_name);
  return read_one<SatelliteRecord>(s, read_satellite);
}

std::optional<SatelliteRecord> FleetRepository::find_satellite_by_norad_id(std::int64_t fleet_id,
                                                                          std::int64_t norad_id) {
  Statement s = db_.prepare("SELECT " + std::string(kSatelliteColumns) +
                            " FROM satellites WHERE fleet_id = ?1 AND norad_id = ?2");
  s.bind(1, fleet_id).bind(2, norad_id);
  return read_one<SatelliteRecord>(s, read_satellite);
}

std::vector<SatelliteRecord> FleetRepository::find_satellites_named(std::string_view name) {
  Statement s = db_.prepare("SELECT " + std::string(kSatelliteColumns) + " FROM satellites WHERE name = ?1");
  s.bind(1, name);
  return read_all<SatelliteRecord>(s, read_satellite);
}

SlotPlanRecord FleetRepository::insert_slot_plan(SlotPlanRecord p) {
  Statement v = db_.prepare("SELECT COALESCE(MAX(version), 0) + 1 FROM slot_plans WHERE fleet_id = ?1");
  v.bind(1, p.fleet_id);
  v.step();
  p.version = v.column_int64(0);
  Statement s = db_.prepare(
      "INSERT INTO slot_plans (fleet_id, version, kind, spacing_deg, angles_deg, created_at) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  s.bind(1, p.fleet_id).bind(2, p.version).bind(3, p.kind).bind(4, p.spacing_deg).bind(5, p.angles_deg_json);
  s.bind(6, p.created_at);
  s.run();
  p.id = db_.last_insert_rowid();
  return p;
}

std::optional<SlotPlanRecord> FleetRepository::current_slot_plan(std::int64_t fleet_id) {
  Statement s = db_.prepare("SELECT " + std::string(kSlotColumns) +
                            " FROM slot_plans WHERE fleet_id = ?1 ORDER BY version DESC LIMIT 1");
  s.bind(1, fleet_id);
  return read_one<SlotPlanRecord>(s, read_slot_plan);
}

std::vector<SlotPlanRecord> FleetRepository::list_slot_plans(std::int64_t fleet_id) {
  Statement s = db_.prepare("SELECT " + std::string(kSlotColumns) +
                            " FROM slot_plans WHERE fleet_id = ?1 ORDER BY version");
  s.bind(1, fleet_id);
  return read_all<SlotPlanRecord>(s, read_slot_plan);
}

}  // namespace dragfleet::storage
