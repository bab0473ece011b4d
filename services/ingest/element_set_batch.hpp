#pragma once
// Element sets (TLE, CCSDS OMM) as POST /api/v1/fleets/{fleet}/element-sets receives them, and the OD states they
// produce. Pure: text in, element sets and GCRF states out, or an ElementSetError naming the element set (its
// index in the body), the field and, where the form has them, the line and columns.
//
// The forms, by media type: text/plain is TLE text (two- or three-line, several sets; astro/sgp4/tle.hpp) unless
// it starts with CCSDS_OMM_VERS, which makes it an OMM in KVN, as does application/ccsds-omm; application/xml (or
// text/xml) an OMM in XML (one <omm> or several in an <ndm>); application/json the JSON of CelesTrak and
// Space-Track (services/ingest/omm_reader.hpp).
//
// The states: SGP4 (astro/sgp4, WGS-72, improved mode - the operational standard the element sets are fitted
// with) at the element set's epoch and every `step_s` after it over one orbital period (2 pi / n, n the Kozai mean
// motion), TEME -> GCRF with the process's standard Earth orientation (the same call as
// `dragfleet tle propagate --frame gcrf`, so the two agree to the bit). Why that grid: the controller reads, per
// satellite, the latest state at or before the cycle epoch and propagates it over its fit span with its own force
// model (estimator/relative_state_estimator); the TLE noise model (estimator/od_noise_model) describes SGP4's
// error near the element set's epoch. States within one orbit of the epoch keep that error and let the latest OD
// be up to an orbit fresher than the epoch; states further out would carry SGP4's own drag prediction, which is
// not what the noise model describes.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "astro/core/errors.hpp"
#include "astro/core/vector_types.hpp"
#include "astro/sgp4/gp_element_set.hpp"
#include "astro/sgp4/sgp4_status.hpp"
#include "astro/time/epoch.hpp"
#include "services/ingest/state_checks.hpp"

namespace dragfleet::ingest {

class ElementSetError : public ParseError {
 public:
  /// `index` is the 0-based element set (-1 when the body as a whole is wrong); `line` 0 and columns 0 when the
  /// form has none.
  ElementSetError(int index, std::string field, int line, int first_column, int last_column, const std::string& what);
  int index() const { return index_; }
  const std::string& field() const { return field_; }
  int line() const { return line_; }
  int first_column() const { return first_column_; }
  int last_column() const { return last_column_; }

 private:
  int index_;
  std::string field_;
  int line_, first_column_, last_column_;
};

struct IncomingElementSet {
  astro::sgp4::GpElementSet elements;
  std::string format;    //!< tle | omm_kvn | omm_xml | omm_json
  std::string raw_text;  //!< its TLE lines, its JSON object, its <omm> element, or the KVN message
  int first_line = 0;    //!< text line where it starts (0 for JSON)
};

/// The form a media type and body stand for ("tle", "omm_kvn", "omm_xml", "omm_json"), or "" if unsupported.
std::string element_set_format(std::string_view media_type, std::string_view body);

/// Every element set of the body in the given form. Throws ElementSetError (also for a body with no set); a
/// JsonInputError for JSON that is not JSON at all.
std::vector<IncomingElementSet> parse_element_sets(std::string_view body, const std::string& format);

/// One OD state an element set produced, in GCRF (SI).
struct ElementSetState {
  double tsince_min = 0.0;  //!< [min] after the element set's epoch
  astro::Epoch epoch;
  astro::Vec3 r_gcrf_m = astro::Vec3::Zero();
  astro::Vec3 v_gcrf_m_s = astro::Vec3::Zero();
};

struct ElementSetStateGrid {
  double step_s = 600.0;  //!< [s] spacing of the states after the epoch
};

/// The states of one element set on the grid above. Throws ElementSetError (field "epoch", "sgp4" or "state", with
/// the set's index) for an element set whose epoch is later than now + limits.max_future_s or older than now -
/// limits.max_element_set_age_s (a two-digit year of the wrong century lands there), an SGP4 error status at any
/// time of the grid, or a state StateLimits refuses.
std::vector<ElementSetState> element_set_states(const astro::sgp4::GpElementSet& set, int index,
                                                const ElementSetStateGrid& grid, const StateLimits& limits,
                                                const astro::Epoch& now);

}  // namespace dragfleet::ingest
