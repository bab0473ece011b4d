#pragma once
// Fleets, their satellites and their slot plans (every slot plan is a new version; the latest is in force).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "storage/database.hpp"

namespace dragfleet::storage {

struct FleetRecord {
  std::int64_t id = 0;
  std::string name;
  std::string method;  //!< phasing | lqr | formation3d
  std::optional<std::string> reference_satellite;
  std::string cycle_utc = "00:00:00";  //!< time of day (UTC) of the daily cycle, HH:MM:SS
  double od_max_age_s = 172800.0;      //!< [s] OD older than this at the cycle epoch is stale
  std::string settings_json = "{}";
  std::optional<std::string> last_scheduled_date;  //!< YYYY-MM-DD of the last scheduled cycle submitted
  std::string created_at;
  std::string updated_at;
};

struct SatelliteRecord {
  std::int64_t id = 0;
  std::int64_t fleet_id = 0;
  std::string name;
  double mass_kg = 0.0;
  std::optional<double> bc_low_kg_m2;
  std::optional<double> bc_high_kg_m2;
  std::optional<std::string> shape_json;
  std::string attitude_modes_json = "[]";
  std::optional<std::string> oem_object_id;    //!< OEM OBJECT_ID mapped to this satellite
  std::optional<std::string> oem_object_name;  //!< OEM OBJECT_NAME mapped to this satellite
  std::optional<std::int64_t> norad_id;        //!< NORAD catalogue number (1 .. 339999), unique in the fleet
  bool enabled = true;
  std::string created_at;
  std::string updated_at;
};

struct SlotPlanRecord {
  std::int64_t id = 0;
  std::int64_t fleet_id = 0;
  std::int64_t version = 0;
  std::string kind;  //!< equal | fixed | custom
  std::optional<double> spacing_deg;
  std::string angles_deg_json = "[]";
  std::string created_at;
};

class FleetRepository {
 public:
  explicit FleetRepository(Database& db) : db_(db) {}

  /// Throws ConstraintViolation if the name is taken.
  std::int64_t insert_fleet(const FleetRecord& fleet);
  void update_fleet(const FleetRecord& fleet);
  std::optional<FleetRecord> find_fleet(std::string_view name);
  std::optional<FleetRecord> find_fleet_by_id(std::int64_t id);
  std::vector<FleetRecord> list_fleets();
  void set_last_scheduled_date(std::int64_t fleet_id, std::string_view date);

  /// Inserts (id == 0) or updates the satellite (fleet_id, name); returns true if it was created.
  bool upsert_satellite(SatelliteRecord& satellite);
  std::optional<SatelliteRecord> find_satellite(std::int64_t fleet_id, std::string_view name);
  std::optional<SatelliteRecord> find_satellite_by_id(std::int64_t id);
  std::vector<SatelliteRecord> list_satellites(std::int64_t fleet_id);
  std::optional<SatelliteRecord> find_satellite_by_oem_object_id(std::string_view object_id);
  std::optional<SatelliteRecord> find_satellite_by_oem_object_name(std::string_view object_name);
  std::optional<SatelliteRecord> find_satellite_by_norad_id(std::int64_t fleet_id, std::int64_t norad_id);
  /// Satellites of any fleet with this name.
  std::vector<SatelliteRecord> find_satellites_named(std::string_view name);

  SlotPlanRecord insert_slot_plan(SlotPlanRecord plan);
  std::optional<SlotPlanRecord> current_slot_plan(std::int64_t fleet_id);
  std::vector<SlotPlanRecord> list_slot_plans(std::int64_t fleet_id);

 private:
  Database& db_;
};

}  // namespace dragfleet::storage
