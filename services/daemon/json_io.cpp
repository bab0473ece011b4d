#include "services/daemon/json_io.hpp"

#include <cmath>
#include <cstdio>

#include "astro/core/errors.hpp"
#include "services/daemon/api_error.hpp"
#include "services/ingest/strict_json.hpp"

namespace dragfleet::service {

using nlohmann::json;

namespace {
std::string at(const std::string& pointer, const std::string& key) { return pointer + "/" + key; }
}  // namespace

json parse_json_object_body(const HttpRequest& request, bool allow_empty) {
  if (request.body.empty() && allow_empty) return json::object();
  const std::string type = media_type(request.header("content-type"));
  if (type != "application/json") {
    throw ApiError(415, "unsupported_media_type",
                   "expected Content-Type application/json, got '" + request.header("content-type") + "'");
  }
  json doc = parse_json_text(request.body);
  if (!doc.is_object()) throw ApiError(422, "invalid_body", "the body must be a JSON object");
  return doc;
}

json parse_json_text(std::string_view text) {
  using Kind = ingest::JsonInputError::Kind;
  try {
    return ingest::parse_json_strict(text, ingest::JsonLimits{kMaxJsonDepth});
  } catch (const ingest::JsonInputError& e) {
    switch (e.kind()) {
      case Kind::kSyntax:
        throw ApiError(400, "malformed_json", std::string("the body is not valid JSON: ") + e.what(),
                       {{"byte", e.byte()}, {"line", e.line()}, {"column", e.column()}});
      case Kind::kTooDeep:
        throw ApiError(400, "json_too_deep",
                       std::string(e.what()) + ": refused (the API's documents need far fewer levels)",
                       {{"max_depth", kMaxJsonDepth}, {"field", e.pointer()}});
      case Kind::kDuplicateKey:
        throw ApiError(422, "duplicate_key", e.what(), {{"field", e.pointer()}});
      case Kind::kNumberRange:
        throw ApiError(422, "invalid_field", e.what(), {{"field", e.pointer()}});
    }
    throw;
  }
}

void reject_unknown_keys(const json& obj, const std::set<std::string>& allowed, const std::string& pointer) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (allowed.count(it.key()) == 0) throw_unprocessable(at(pointer, it.key()), "unknown field '" + it.key() + "'");
  }
}

std::optional<std::string> optional_string(const json& obj, const std::string& key, const std::string& pointer) {
  if (!obj.contains(key) || obj.at(key).is_null()) return std::nullopt;
  const json& v = obj.at(key);
  if (!v.is_string()) throw_unprocessable(at(pointer, key), key + " must be a string");
  return v.get<std::string>();
}

std::string required_string(const json& obj, const std::string& key, const std::string& pointer) {
  auto v = optional_string(obj, key, pointer);
  if (!v) throw_unprocessable(at(pointer, key), "missing field '" + key + "'");
  return *v;
}

std::optional<double> optional_number(const json& obj, const std::string& key, const std::string& pointer) {
  if (!obj.contains(key) || obj.at(key).is_null()) return std::nullopt;
  const json& v = obj.at(key);
  if (!v.is_number()) throw_unprocessable(at(pointer, key), key + " must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw_unprocessable(at(pointer, key), key + " must be finite");
  return d;
}

double required_number(const json& obj, const std::string& key, const std::string& pointer) {
  auto v = optional_number(obj, key, pointer);
  if (!v) throw_unprocessable(at(pointer, key), "missing field '" + key + "'");
  return *v;
}

std::optional<bool> optional_bool(const json& obj, const std::string& key, const std::string& pointer) {
  if (!obj.contains(key) || obj.at(key).is_null()) return std::nullopt;
  const json& v = obj.at(key);
  if (!v.is_boolean()) throw_unprocessable(at(pointer, key), key + " must be true or false");
  return v.get<bool>();
}

std::optional<std::int64_t> optional_integer(const json& obj, const std::string& key, const std::string& pointer) {
  if (!obj.contains(key) || obj.at(key).is_null()) return std::nullopt;
  const json& v = obj.at(key);
  if (!v.is_number_integer()) throw_unprocessable(at(pointer, key), key + " must be an integer");
  return v.get<std::int64_t>();
}

std::optional<astro::Epoch> optional_epoch(const json& obj, const std::string& key, const std::string& pointer) {
  const auto s = optional_string(obj, key, pointer);
  if (!s) return std::nullopt;
  return parse_epoch_field(*s, at(pointer, key));
}

double require_positive(double value, const std::string& pointer) {
  if (!(value > 0.0)) throw_unprocessable(pointer, pointer + " must be positive");
  return value;
}

astro::Epoch parse_epoch_field(const std::string& text, const std::string& field) {
  try {
    return astro::Epoch::parse_iso8601(text);
  } catch (const dragfleet::Error& e) {
    throw_unprocessable(field, field + ": " + e.what());
  }
}

void require_name(const std::string& name, const std::string& field) {
  bool ok = !name.empty() && name.size() <= 64;
  for (const char c : name) {
    ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                c == '_' || c == '.');
  }
  if (!ok || name == "." || name == "..") {
    throw_unprocessable(field, field + " '" + name + "' must be 1..64 characters of A-Z a-z 0-9 . _ -");
  }
}

double parse_time_of_day(const std::string& text, const std::string& field) {
  int h = -1, m = -1, s = 0;
  char extra = 0;
  const int n = std::sscanf(text.c_str(), "%2d:%2d:%2d%c", &h, &m, &s, &extra);
  const bool shape_ok = (n == 2 && text.size() == 5) || (n == 3 && text.size() == 8);
  if (!shape_ok || h < 0 || h > 23 || m < 0 || m > 59 || s < 0 || s > 59) {
    throw_unprocessable(field, field + " '" + text + "' must be a UTC time of day HH:MM:SS");
  }
  return h * 3600.0 + m * 60.0 + s;
}

std::string describe_error(const std::exception& e) {
  const auto* library = dynamic_cast<const json::exception*>(&e);
  if (library == nullptr) return e.what();
  std::string text = e.what();
  if (!text.empty() && text.front() == '[') {
    const auto close = text.find("] ");
    if (close != std::string::npos) text.erase(0, close + 2);
  }
  return "a JSON value is missing or has the wrong type (" + text + ")";
}

void require_finite_json(const json& doc) {
  if (doc.is_number_float() && !std::isfinite(doc.get<double>())) {
    throw dragfleet::NumericalError("a computed value is not finite");
  }
  if (doc.is_structured()) {
    for (const auto& v : doc) require_finite_json(v);
  }
}

}  // namespace dragfleet::service
