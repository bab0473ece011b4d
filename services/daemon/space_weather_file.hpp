#pragma once
// The CSSI space-weather file the daemon's runners drive NRLMSISE-00 with: read once, on first use (a missing or
// malformed file fails that cycle with the reason, not the daemon), then shared by every cycle. Thread-safe.
#include <memory>
#include <mutex>
#include <string>

#include "astro/spaceweather/space_weather.hpp"

namespace dragfleet::service {

class SpaceWeatherFile {
 public:
  explicit SpaceWeatherFile(std::string path) : path_(std::move(path)) {}
  /// Throws DataUnavailable / ParseError naming the file.
  std::shared_ptr<const astro::SpaceWeather> get();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::mutex mutex_;
  std::shared_ptr<const astro::SpaceWeather> loaded_;
};

}  // namespace dragfleet::service
