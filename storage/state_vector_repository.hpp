#pragma once
// OD state vectors (ECI, SI) as they were accepted, one row per (satellite, epoch), with the upload they came in.
// Inserting a vector that is already stored with the same values is a duplicate (idempotent re-post); the same
// epoch with different values is a conflict, which the caller reports instead of overwriting.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "astro/core/vector_types.hpp"
#include "storage/database.hpp"

namespace dragfleet::storage {

struct UploadRecord {
  std::int64_t id = 0;
  std::string received_at;
  std::string format;  //!< oem | json | tle | omm_kvn | omm_xml | omm_json
  std::optional<std::string> originator;
  std::string body_sha256;
  std::int64_t accepted = 0;
  std::int64_t duplicate = 0;
  std::int64_t rejected = 0;
};

struct StateVectorRecord {
  std::int64_t id = 0;
  std::int64_t satellite_id = 0;
  std::int64_t epoch_tai_ns = 0;
  std::string epoch_utc;
  astro::Vec3 r_eci_m = astro::Vec3::Zero();
  astro::Vec3 v_eci_m_s = astro::Vec3::Zero();
  std::string source_frame;  //!< frame the vector arrived in (EME2000, GCRF, ITRF, ...); stored values are ECI
  std::int64_t upload_id = 0;
  /// gps | oem | oem_covariance | tle: where the state came from, hence the noise model the controller weighs it
  /// with (estimator/od_noise_model.hpp). Not part of the duplicate test: the values are.
  std::string od_source = "gps";
};

struct CovarianceRecord {
  std::int64_t id = 0;
  std::int64_t satellite_id = 0;
  std::int64_t epoch_tai_ns = 0;
  std::string epoch_utc;
  std::string frame;
  std::string lower_si_json;  //!< 21 lower-triangular entries, row-major, SI (m^2, m^2/s, m^2/s^2)
  std::int64_t upload_id = 0;
};

enum class InsertOutcome { kInserted, kDuplicate, kConflict };

struct DuplicateTolerance {
  double position_m = 1e-3;     //!< [m] same vector if every component agrees to this ...
  double velocity_m_s = 1e-6;   //!< [m/s] ... and this
};

class StateVectorRepository {
 public:
  explicit StateVectorRepository(Database& db) : db_(db) {}

  std::int64_t insert_upload(const UploadRecord& upload);
  void update_upload_counts(std::int64_t upload_id, std::int64_t accepted, std::int64_t duplicate,
                            std::int64_t rejected);

  /// One outcome per record, in order. Records that are inserted get their id set.
  std::vector<InsertOutcome> insert(std::vector<StateVectorRecord>& records, DuplicateTolerance tolerance = {});
  InsertOutcome insert_covariance(CovarianceRecord& record);

  std::optional<StateVectorRecord> find(std::int64_t satellite_id, std::int64_t epoch_tai_ns);
  /// The latest vector with epoch <= the given one (the OD a cycle at that epoch uses).
  std::optional<StateVectorRecord> latest_at_or_before(std::int64_t satellite_id, std::int64_t epoch_tai_ns);
  /// Vectors with from <= epoch < to, ascending, at most `limit`.
  std::vector<StateVectorRecord> list(std::int64_t satellite_id, std::int64_t from_tai_ns, std::int64_t to_tai_ns,
                                      std::int64_t limit);
  std::int64_t count();
  std::int64_t count_for(std::int64_t satellite_id);
  std::int64_t covariance_count_for(std::int64_t satellite_id);

 private:
  Database& db_;
};

}  // namespace dragfleet::storage
