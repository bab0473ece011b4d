#pragma once
// The one strict reader of JSON option documents (scenario files, a fleet's settings, the options codec): every
// member of an object is read through it, each read checks the type and range, and finish() refuses a member that
// nobody read. Errors are OptionsError naming the member by its path ("controller.slots.spacing_deg").
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::controller {

/// A refused option document: the message names the source, the member's path and what is wrong with it.
class OptionsError : public InvalidArgument {
 public:
  explicit OptionsError(std::string message, std::string path = "")
      : InvalidArgument(std::move(message)), path_(std::move(path)) {}
  const std::string& path() const { return path_; }  //!< the offending member ("" for the document)

 private:
  std::string path_;
};

class JsonObjectReader {
 public:
  /// `path`: the object's own path ("" for the document); `source`: prefixed to messages (a file name; may be empty).
  JsonObjectReader(const nlohmann::json& obj, std::string path, std::string_view source);

  [[noreturn]] void fail_at(const std::string& path, const std::string& what) const;
  [[noreturn]] void fail(const char* k, const std::string& what) const { fail_at(key(k), what); }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  bool has(const char* k) const { return obj_.contains(k); }
  const std::string& path() const { return path_; }
  std::string_view source() const { return source_; }

  /// A finite number in [lo, hi] ((lo, hi] with open_lo); `fallback` when absent.
  double number(const char* k, double fallback, double lo, double hi, bool open_lo = false);
  std::optional<double> optional_number(const char* k, double lo, double hi, bool open_lo = false);
  long long integer(const char* k, long long fallback, long long lo, long long hi);
  bool boolean(const char* k, bool fallback);
  std::string string(const char* k, const std::string& fallback, const std::set<std::string>& allowed = {});
  std::string required_string(const char* k, const std::set<std::string>& allowed = {});
  /// The member (any type) or nullptr; it counts as read.
  const nlohmann::json* object(const char* k);
  /// An array of finite numbers; with bounds, each in (lo, hi].
  std::vector<double> numbers(const char* k);
  std::vector<double> numbers(const char* k, double lo, double hi);
  /// Every member must have been read: an unknown key is an error naming it (with its path).
  void finish() const;

 private:
  const nlohmann::json& obj_;
  std::string path_;
  std::string_view source_;
  std::set<std::string> used_;
};

/// A quantity kept in SI inside and given in another unit in the settings: si = value * mul / div (days: mul
/// 86400; deg/day: mul pi/180, div 86400).
struct SettingsUnit {
  double mul = 1.0;
  double div = 1.0;
};
inline constexpr SettingsUnit kDays{astro::constants::kSecondsPerDay, 1.0};
inline constexpr SettingsUnit kMinutes{60.0, 1.0};
inline constexpr SettingsUnit kHours{3600.0, 1.0};
inline constexpr SettingsUnit kDegrees{astro::constants::kDegToRad, 1.0};
inline constexpr SettingsUnit kDegreesPerDay{astro::constants::kDegToRad, astro::constants::kSecondsPerDay};

/// value * mul / div, in that order (what every reader of the settings computes).
double from_settings_unit(double value, SettingsUnit unit);
/// The settings' value of an SI quantity: the shortest decimal whose from_settings_unit is exactly `si` (a
/// neighbour of si * div / mul), so that settings -> options -> settings is a fixed point whatever the rounding of
/// the factors (5.15 deg/day is written back as 5.15, not 5.1499999999999995).
double to_settings_unit(double si, SettingsUnit unit);

/// A number as messages print it (10 significant digits).
std::string format_number(double x);

}  // namespace dragfleet::controller
