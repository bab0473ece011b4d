#pragma once
// From a parsed OEM message or JSON state-vector document to the batch the service stores: every state in GCRF and
// SI (rotated with astro::EarthOrientation::standard()), with where it came from ("line 24" or "/states/3"), and the states refused with the reason (non-Earth
// centre, unsupported frame, sub-surface or escape-speed values, epoch beyond the future limit, out of order).
// Which satellite an object is, is for the caller to resolve (it needs the database).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "astro/core/vector_types.hpp"
#include "astro/time/epoch.hpp"
#include "services/ingest/oem_reader.hpp"
#include "services/ingest/state_checks.hpp"
#include "services/ingest/state_vector_reader.hpp"

namespace dragfleet::ingest {

struct IncomingVector {
  std::string object_name;  //!< OEM OBJECT_NAME, or the JSON "satellite"
  std::string object_id;    //!< OEM OBJECT_ID; empty for JSON
  std::optional<std::string> fleet;
  astro::Epoch epoch;
  astro::Vec3 r_eci_m = astro::Vec3::Zero();
  astro::Vec3 v_eci_m_s = astro::Vec3::Zero();
  std::string source_frame;
  std::string where;
  std::size_t segment = 0;  //!< index into IngestBatch::segments
  /// gps | oem | oem_covariance | tle (estimator/od_noise_model.hpp): JSON states say it (default gps), OEM states
  /// are oem, or oem_covariance when their segment has a covariance at the same epoch.
  std::string od_source = "gps";
};

struct IncomingCovariance {
  std::string object_name;
  std::string object_id;
  astro::Epoch epoch;
  std::string frame;                 //!< COV_REF_FRAME, or the segment's REF_FRAME
  std::array<double, 21> lower_si{};  //!< lower triangle, row-major [m^2, m^2/s, m^2/s^2]
  std::string where;
  std::size_t segment = 0;
};

struct Rejection {
  std::string where;
  std::string object;
  std::string reason;
};

struct SegmentSummary {
  std::string object_name;
  std::string object_id;
  std::string center_name;
  std::string ref_frame;
  std::string time_system;
  std::size_t states = 0;
  std::size_t covariances = 0;
  std::string where;
};

struct IngestBatch {
  std::string format;  //!< oem | json
  std::optional<std::string> originator;
  std::optional<std::string> fleet;
  std::string earth_orientation;  //!< the theory and EOP file the states were rotated with (EarthOrientation::description)
  std::vector<SegmentSummary> segments;
  std::vector<IncomingVector> vectors;
  std::vector<IncomingCovariance> covariances;
  std::vector<Rejection> rejections;
};

IngestBatch batch_from_oem(const OemMessage& message, const StateLimits& limits, const astro::Epoch& now);
IngestBatch batch_from_json(const StateVectorDocument& document, const StateLimits& limits, const astro::Epoch& now);

}  // namespace dragfleet::ingest
