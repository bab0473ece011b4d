#pragma once
// Readers of the three forms of a CCSDS OMM with SGP4 mean elements (services/ingest/omm_message.hpp for what is
// accepted and refused). Pure: text in, messages out, or an OmmParseError naming the keyword (and line).
#include <string_view>
#include <vector>

#include "services/ingest/omm_message.hpp"

namespace dragfleet::ingest {

/// KVN (CCSDS 502.0 Sec. 6): "KEYWORD = value [unit]" lines, COMMENT lines, blank lines; one message, starting
/// with CCSDS_OMM_VERS (2.0 or 3.0).
OmmMessage parse_omm_kvn(std::string_view text);

/// XML (CCSDS 505.0 NDM/XML): one <omm> or several inside an <ndm>; the keyword elements are read wherever they
/// sit in <header>, <metadata>, <meanElements>, <tleParameters>, ... (a tolerant reader of that layout: namespace
/// prefixes, attributes other than the version, comments, processing instructions and CDATA are allowed).
std::vector<OmmMessage> parse_omm_xml(std::string_view text);

/// The JSON of CelesTrak (gp.php?FORMAT=json) and Space-Track (class gp, format json): an array of objects (or
/// one object) with the OMM keywords as keys, values as numbers or strings. Keys the providers add for their
/// catalogue (OBJECT_TYPE, RCS_SIZE, TLE_LINE1, ...) are ignored.
std::vector<OmmMessage> parse_omm_json(std::string_view text);

}  // namespace dragfleet::ingest
