#include "controller/json_reader.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace dragfleet::controller {

using nlohmann::json;

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

JsonObjectReader::JsonObjectReader(const json& obj, std::string path, std::string_view source)
    : obj_(obj), path_(std::move(path)), source_(source) {
  if (!obj_.is_object()) fail_at(path_.empty() ? "<document>" : path_, "must be an object");
}

void JsonObjectReader::fail_at(const std::string& path, const std::string& what) const {
  const std::string prefix = source_.empty() ? std::string() : std::string(source_) + ": ";
  throw OptionsError(prefix + "'" + path + "' " + what, path);
}

double JsonObjectReader::number(const char* k, double fallback, double lo, double hi, bool open_lo) {
  used_.insert(k);
  if (!obj_.contains(k)) return fallback;
  const json& v = obj_.at(k);
  if (!v.is_number()) fail(k, "must be a number, got " + v.dump());
  const double x = v.get<double>();
  const bool below = open_lo ? !(x > lo) : !(x >= lo);
  if (!std::isfinite(x) || below || x > hi) {
    fail(k, std::string("must be in ") + (open_lo ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
                "], got " + v.dump());
  }
  return x;
}

std::optional<double> JsonObjectReader::optional_number(const char* k, double lo, double hi, bool open_lo) {
  if (!obj_.contains(k)) {
    used_.insert(k);
    return std::nullopt;
  }
  return number(k, 0.0, lo, hi, open_lo);
}

long long JsonObjectReader::integer(const char* k, long long fallback, long long lo, long long hi) {
  used_.insert(k);
  if (!obj_.contains(k)) return fallback;
  const json& v = obj_.at(k);
  if (!v.is_number_integer()) fail(k, "must be an integer, got " + v.dump());
  if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi)) {
    fail(k, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v.dump());
  }
  const auto x = v.get<long long>();
  if (x < lo || x > hi) fail(k, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v.dump());
  return x;
}

bool JsonObjectReader::boolean(const char* k, bool fallback) {
  used_.insert(k);
  if (!obj_.contains(k)) return fallback;
  if (!obj_.at(k).is_boolean()) fail(k, "must be true or false, got " + obj_.at(k).dump());
  return obj_.at(k).get<bool>();
}

std::string JsonObjectReader::string(const char* k, const std::string& fallback, const std::set<std::string>& allowed) {
  used_.insert(k);
  if (!obj_.contains(k)) return fallback;
  if (!obj_.at(k).is_string()) fail(k, "must be a string, got " + obj_.at(k).dump());
  std::string s = obj_.at(k).get<std::string>();
  if (!allowed.empty() && !allowed.count(s)) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "'" : ", '") + a + "'";
    fail(k, "must be one of " + list + ", got '" + s + "'");
  }
  return s;
}

std::string JsonObjectReader::required_string(const char* k, const std::set<std::string>& allowed) {
  if (!obj_.contains(k)) fail(k, "is required");
  return string(k, "", allowed);
}

const json* JsonObjectReader::object(const char* k) {
  used_.insert(k);
  if (!obj_.contains(k)) return nullptr;
  return &obj_.at(k);
}

std::vector<double> JsonObjectReader::numbers(const char* k) {
  used_.insert(k);
  std::vector<double> out;
  if (!obj_.contains(k)) return out;
  const json& v = obj_.at(k);
  if (!v.is_array()) fail(k, "must be an array of numbers, got " + v.dump());
  for (const json& x : v) {
    if (!x.is_number() || !std::isfinite(x.get<double>())) fail(k, "must be an array of finite numbers");
    out.push_back(x.get<double>());
  }
  return out;
}

std::vector<double> JsonObjectReader::numbers(const char* k, double lo, double hi) {
  std::vector<double> out = numbers(k);
  for (double x : out) {
    if (!(x > lo) || x > hi) {
      fail(k, "must hold numbers in (" + format_number(lo) + ", " + format_number(hi) + "], got " + format_number(x));
    }
  }
  return out;
}

void JsonObjectReader::finish() const {
  for (auto it = obj_.begin(); it != obj_.end(); ++it) {
    if (!used_.count(it.key())) fail_at(key(it.key()), "is not a known key");
  }
}

double from_settings_unit(double value, SettingsUnit unit) { return value * unit.mul / unit.div; }

double to_settings_unit(double si, SettingsUnit unit) {
  const double guess = si / unit.mul * unit.div;
  if (!std::isfinite(guess)) return guess;
  for (int digits = 1; digits <= 17; ++digits) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, guess);
    const double d = std::strtod(buf, nullptr);
    if (from_settings_unit(d, unit) == si) return d;
  }
  // No decimal of the guess maps back: the nearest neighbour that does (the value first read is one).
  double up = guess, down = guess;
  for (int k = 0; k < 16; ++k) {
    up = std::nextafter(up, INFINITY);
    down = std::nextafter(down, -INFINITY);
    if (from_settings_unit(up, unit) == si) return up;
    if (from_settings_unit(down, unit) == si) return down;
  }
  return guess;
}

}  // namespace dragfleet::controller
