#pragma once
// Strict reading of request bodies: the content type must be JSON (415), the text must parse (400) with at most
// kMaxJsonDepth levels and no key given twice (422), and every field is checked for presence, type and range with
// a 422 naming it (JSON pointer) — a client's mistake never reaches the code below as a surprise.
#include <nlohmann/json.hpp>
#include <exception>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "astro/time/epoch.hpp"
#include "services/daemon/http_message.hpp"

namespace dragfleet::service {

/// Deepest nesting of objects and arrays a request body may have (a deeper one is a 400 json_too_deep).
inline constexpr std::size_t kMaxJsonDepth = 64;

/// The body as a JSON object. An empty body is {} when `allow_empty`.
nlohmann::json parse_json_object_body(const HttpRequest& request, bool allow_empty = false);

/// Every JSON text a client sends is read here (ingest::parse_json_strict): nesting deeper than kMaxJsonDepth is a
/// 400 json_too_deep, text that is not JSON a 400 malformed_json (byte, line, column), a key given twice in one
/// object a 422 duplicate_key and a number beyond double range a 422 invalid_field (each with the JSON pointer in
/// details.field); the messages are the service's, never the JSON library's.
nlohmann::json parse_json_text(std::string_view text);

/// 422 for any key of `obj` not in `allowed`.
void reject_unknown_keys(const nlohmann::json& obj, const std::set<std::string>& allowed, const std::string& pointer);

std::optional<std::string> optional_string(const nlohmann::json& obj, const std::string& key,
                                           const std::string& pointer);
std::string required_string(const nlohmann::json& obj, const std::string& key, const std::string& pointer);
std::optional<double> optional_number(const nlohmann::json& obj, const std::string& key, const std::string& pointer);
double required_number(const nlohmann::json& obj, const std::string& key, const std::string& pointer);
std::optional<bool> optional_bool(const nlohmann::json& obj, const std::string& key, const std::string& pointer);
std::optional<std::int64_t> optional_integer(const nlohmann::json& obj, const std::string& key,
                                             const std::string& pointer);
std::optional<astro::Epoch> optional_epoch(const nlohmann::json& obj, const std::string& key,
                                           const std::string& pointer);

/// A positive finite number.
double require_positive(double value, const std::string& pointer);

/// An ISO-8601 UTC query parameter or field value (422 naming `field` if malformed).
astro::Epoch parse_epoch_field(const std::string& text, const std::string& field);

/// Names of fleets and satellites: 1..64 of [A-Za-z0-9._-] (they appear in paths and file names).
void require_name(const std::string& name, const std::string& field);

/// "HH:MM:SS" (or "HH:MM") time of day; returns seconds of day.
double parse_time_of_day(const std::string& text, const std::string& field);

/// What an exception says, in the service's words: a JSON library exception (a runner reading a value of the wrong
/// type) loses its "[json.exception.type_error.302] " prefix and says it is about a JSON value; others are what().
std::string describe_error(const std::exception& e);

/// Throws if a number in the document is not finite (before it would be written as null).
void require_finite_json(const nlohmann::json& doc);

}  // namespace dragfleet::service
