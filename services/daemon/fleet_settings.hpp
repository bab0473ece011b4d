#pragma once
// Reading a fleet's "settings" object (free-form JSON handed to its runner): optional typed values with a default,
// and an InvalidArgument naming the setting when it has the wrong type (the cycle then fails with that message and
// the plan in force stays).
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "astro/core/errors.hpp"

namespace dragfleet::service {

/// settings[key] as a number, `fallback` when absent. `path` prefixes the key in the message ("lqr.").
inline double number_setting(const nlohmann::json& settings, const char* key, double fallback,
                             const std::string& path = "") {
  if (!settings.is_object() || !settings.contains(key)) return fallback;
  if (!settings.at(key).is_number()) {
    throw InvalidArgument("fleet setting '" + path + key + "' must be a number");
  }
  return settings.at(key).get<double>();
}

/// settings[key] as true/false, `fallback` when absent.
inline bool bool_setting(const nlohmann::json& settings, const char* key, bool fallback, const std::string& path = "") {
  if (!settings.is_object() || !settings.contains(key)) return fallback;
  if (!settings.at(key).is_boolean()) {
    throw InvalidArgument("fleet setting '" + path + key + "' must be true or false");
  }
  return settings.at(key).get<bool>();
}

}  // namespace dragfleet::service
