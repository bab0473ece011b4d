#pragma once
// CCSDS Orbit Ephemeris Message reader, KVN form, versions 1.0, 2.0 and 3.0 (CCSDS 502.0-B-2 Sec. 5, 502.0-B-3
// Sec. 5): header, one or more segments of metadata + ephemeris data lines + optional covariance blocks. A pure
// parser from text to a structured message in SI units (km -> m, km/s -> m/s, km/s^2 -> m/s^2, covariance
// km^2... -> m^2...); epochs are read in the segment's TIME_SYSTEM (UTC, TAI, GPS or TT). The frames are left as
// written: turning them into ECI is the ingest step's job (services/ingest/ingest_batch.hpp).
//
// Anything that does not follow the standard is refused with an OemParseError whose message starts with
// "line N:" and names the keyword: the message must start with CCSDS_OEM_VERS; header and metadata lines are
// KEYWORD = value, known keywords only, each at most once, mandatory ones present; START_TIME <= STOP_TIME;
// USEABLE_START/STOP_TIME both or neither, ordered and inside START/STOP; INTERPOLATION needs an integer
// INTERPOLATION_DEGREE; data lines hold an epoch and 6 numbers (or 9 with accelerations, from version 2.0),
// the same count in the whole segment, finite, at strictly increasing epochs inside START/STOP; covariance
// blocks (from version 2.0) hold EPOCH, optional COV_REF_FRAME and 6 lower-triangular rows of 1..6 numbers;
// segments of one OBJECT_ID do not overlap in time.
//
// Text: a UTF-8 byte-order mark before the first line is skipped; LF, CR LF and a lone CR each end a line. Header
// keywords are those of the OEM header of 502.0-B-3 (CREATION_DATE, ORIGINATOR, and from version 3.0 CLASSIFICATION and
// MESSAGE_ID, both kept in OemHeader). An error quotes at most 80 bytes of the file's text per excerpt, and every
// byte outside printable ASCII is written as \xNN (a backslash as \\), so a NUL or a control byte of the file
// cannot cut or garble the message.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "astro/core/errors.hpp"
#include "astro/core/vector_types.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::ingest {

class OemParseError : public ParseError {
 public:
  OemParseError(int line, std::string keyword, const std::string& message);
  int line() const { return line_; }
  /// The keyword at fault, empty for a data line.
  const std::string& keyword() const { return keyword_; }

 private:
  int line_;
  std::string keyword_;
};

struct OemHeader {
  std::string version;  //!< "1.0", "2.0" or "3.0"
  astro::Epoch creation_date;
  std::string originator;
  std::optional<std::string> message_id;      //!< version 3.0
  std::optional<std::string> classification;  //!< version 3.0: user-defined classification / caveats
  std::vector<std::string> comments;
};

struct OemMetadata {
  std::string object_name;
  std::string object_id;
  std::string center_name;
  std::string ref_frame;
  std::optional<astro::Epoch> ref_frame_epoch;
  std::string time_system;  //!< as written (upper case)
  astro::TimeScale time_scale = astro::TimeScale::kUtc;
  astro::Epoch start_time;
  astro::Epoch stop_time;
  std::optional<astro::Epoch> useable_start_time;
  std::optional<astro::Epoch> useable_stop_time;
  std::optional<std::string> interpolation;
  std::optional<int> interpolation_degree;
  std::optional<std::string> message_id;  //!< 3.0 files sometimes carry it here
  std::vector<std::string> comments;
  int line = 0;  //!< line of META_START

  astro::Epoch useable_start() const { return useable_start_time.value_or(start_time); }
  astro::Epoch useable_stop() const { return useable_stop_time.value_or(stop_time); }
};

struct OemState {
  astro::Epoch epoch;
  astro::Vec3 r_m = astro::Vec3::Zero();    //!< [m] in the segment's REF_FRAME
  astro::Vec3 v_m_s = astro::Vec3::Zero();  //!< [m/s]
  std::optional<astro::Vec3> a_m_s2;        //!< [m/s^2] when the data lines carry accelerations
  int line = 0;
};

struct OemCovariance {
  astro::Epoch epoch;
  std::optional<std::string> frame;  //!< COV_REF_FRAME; absent = the segment's REF_FRAME
  astro::Mat6 covariance_si = astro::Mat6::Zero();  //!< [m^2, m^2/s, m^2/s^2], symmetric
  int line = 0;  //!< line of EPOCH
};

struct OemSegment {
  OemMetadata metadata;
  std::vector<std::string> data_comments;
  std::vector<OemState> states;
  std::vector<OemCovariance> covariances;
  bool has_accelerations = false;
};

struct OemMessage {
  OemHeader header;
  std::vector<OemSegment> segments;
  std::size_t state_count() const;
  std::size_t covariance_count() const;
};

/// Throws OemParseError ("line N: KEYWORD: what is wrong") on the first violation.
OemMessage parse_oem(std::string_view text);

}  // namespace dragfleet::ingest
