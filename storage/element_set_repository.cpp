#include "storage/element_set_repository.hpp"

namespace dragfleet::storage {

namespace {

constexpr std::string_view kColumns =
    "id, fleet_id, satellite_id, norad_id, epoch_tai_ns, epoch_utc, format, raw_text, mean_elements, received_at, "
    "upload_id";

ElementSetRecord read_element_set(const Statement& s) {
  ElementSetRecord r;
  r.id = s.column_int64(0);
  r.fleet_id = s.column_int64(1);
  r.satellite_id = s.column_int64(2);
  r.norad_id = s.column_int64(3);
  r.epoch_tai_ns = s.column_int64(4);
  r.epoch_utc = s.column_text(5);
  r.format = s.column_text(6);
  r.raw_text = s.column_text(7);
  r.mean_elements_json = s.column_text(8);
  r.received_at = s.column_text(9);
  r.upload_id = s.column_int64(10);
  return r;
}

}  // namespace

InsertOutcome ElementSetRepository::insert(ElementSetRecord& r) {
  Statement ins = db_.prepare(
      "INSERT INTO element_sets (fleet_id, satellite_id, norad_id, epoch_tai_ns, epoch_utc, format, raw_text, "
      "mean_elements, received_at, upload_id) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10) "
      "ON CONFLICT (satellite_id, epoch_tai_ns) DO NOTHING");
  ins.bind(1, r.fleet_id).bind(2, r.satellite_id).bind(3, r.norad_id).bind(4, r.epoch_tai_ns).bind(5, r.epoch_utc);
  ins.bind(6, r.format).bind(7, r.raw_text).bind(8, r.mean_elements_json).bind(9, r.received_at);
  ins.bind(10, r.upload_id);
  ins.run();
  if (db_.changes() == 1) {
    r.id = db_.last_insert_rowid();
    return InsertOutcome::kInserted;
  }
  Statement q = db_.prepare("SELECT mean_elements FROM element_sets WHERE satellite_id = ?1 AND epoch_tai_ns = ?2");
  q.bind(1, r.satellite_id).bind(2, r.epoch_tai_ns);
  return q.step() && q.column_text(0) == r.mean_elements_json ? InsertOutcome::kDuplicate : InsertOutcome::kConflict;
}

std::vector<ElementSetRecord> ElementSetRepository::list(std::int64_t satellite_id, std::int64_t from_tai_ns,
                                                         std::int64_t to_tai_ns, std::int64_t limit) {
  Statement s = db_.prepare("SELECT " + std::string(kColumns) +
                            " FROM element_sets WHERE satellite_id = ?1 AND epoch_tai_ns >= ?2 AND epoch_tai_ns < ?3 "
                            "ORDER BY epoch_tai_ns LIMIT ?4");
  s.bind(1, satellite_id).bind(2, from_tai_ns).bind(3, to_tai_ns).bind(4, limit);
  std::vector<ElementSetRecord> out;
  while (s.step()) out.push_back(read_element_set(s));
  return out;
}

std::int64_t ElementSetRepository::count_for(std::int64_t satellite_id) {
  Statement s = db_.prepare("SELECT COUNT(*) FROM element_sets WHERE satellite_id = ?1");
  s.bind(1, satellite_id);
  s.step();
  return s.column_int64(0);
}

}  // namespace dragfleet::storage
