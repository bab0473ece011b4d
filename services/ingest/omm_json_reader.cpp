// OMM as the JSON CelesTrak and Space-Track serve: an array of flat objects keyed by the OMM keywords.
#include <charconv>

#include "services/ingest/omm_reader.hpp"
#include "services/ingest/strict_json.hpp"

namespace dragfleet::ingest {

namespace {

/// A JSON value as the text build_omm reads: strings as they are, numbers in their shortest round-trip form (so
/// 2.8098e-05 is the same double as the TLE's " 28098-4").
std::string value_text(const nlohmann::json& v, const std::string& key, const std::string& context) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return v.is_number_unsigned() ? std::to_string(v.get<std::uint64_t>())
                                                           : std::to_string(v.get<std::int64_t>());
  if (v.is_number_float()) {
    char buf[64];
    const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v.get<double>());
    return std::string(buf, ptr);
  }
  throw OmmParseError(0, key, context + "expected a number or a string");
}

OmmMessage message_of(const nlohmann::json& object, std::size_t index) {
  const std::string context = "element set " + std::to_string(index + 1) + ": ";
  if (!object.is_object()) throw OmmParseError(0, "", context + "expected an object");
  std::vector<OmmField> fields;
  for (const auto& [key, value] : object.items()) {
    if (value.is_null()) continue;  // Space-Track's DECAY_DATE and other empty catalogue fields
    if (value.is_object() || value.is_array() || value.is_boolean()) {
      // Only the providers' catalogue extras could be structured; the OMM keywords are scalars.
      continue;
    }
    fields.push_back({key, value_text(value, key, context), 0});
  }
  return build_omm(fields, true, context);
}

}  // namespace

std::vector<OmmMessage> parse_omm_json(std::string_view text) {
  const nlohmann::json doc = parse_json_strict(text);
  std::vector<OmmMessage> out;
  if (doc.is_object()) {
    out.push_back(message_of(doc, 0));
  } else if (doc.is_array()) {
    for (std::size_t k = 0; k < doc.size(); ++k) out.push_back(message_of(doc[k], k));
  } else {
    throw OmmParseError(0, "", "expected an array of element sets or one element set");
  }
  return out;
}

}  // namespace dragfleet::ingest
