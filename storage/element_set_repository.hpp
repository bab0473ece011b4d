#pragma once
// Element sets (TLE, CCSDS OMM) as they were accepted: one row per (satellite, epoch) with the text received, the
// mean elements as JSON and the upload whose OD states it produced. Storing the same element set again is a
// duplicate (same mean elements); another element set of the satellite at the same epoch is a conflict, which the
// caller reports instead of overwriting.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "storage/database.hpp"
#include "storage/state_vector_repository.hpp"

namespace dragfleet::storage {

struct ElementSetRecord {
  std::int64_t id = 0;
  std::int64_t fleet_id = 0;
  std::int64_t satellite_id = 0;
  std::int64_t norad_id = 0;     //!< the element set's catalogue number (0 .. 339999)
  std::int64_t epoch_tai_ns = 0;
  std::string epoch_utc;
  std::string format;            //!< tle | omm_kvn | omm_xml | omm_json
  std::string raw_text;          //!< as received (the set's TLE lines; its OMM message or the whole document)
  std::string mean_elements_json;
  std::string received_at;
  std::int64_t upload_id = 0;
};

class ElementSetRepository {
 public:
  explicit ElementSetRepository(Database& db) : db_(db) {}

  /// Inserted (id set), duplicate (same satellite, epoch and mean elements) or conflict.
  InsertOutcome insert(ElementSetRecord& record);
  /// The satellite's element sets with from <= epoch < to, ascending, at most `limit`.
  std::vector<ElementSetRecord> list(std::int64_t satellite_id, std::int64_t from_tai_ns, std::int64_t to_tai_ns,
                                     std::int64_t limit);
  std::int64_t count_for(std::int64_t satellite_id);

 private:
  Database& db_;
};

}  // namespace dragfleet::storage
