#include "services/daemon/space_weather_file.hpp"

#include <fstream>
#include <sstream>

#include "astro/core/errors.hpp"
#include "astro/spaceweather/cssi_space_weather.hpp"

namespace dragfleet::service {

std::shared_ptr<const astro::SpaceWeather> SpaceWeatherFile::get() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!loaded_) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw DataUnavailable("cannot read the space-weather file '" + path_ + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    loaded_ = std::make_shared<astro::CssiSpaceWeather>(astro::parse_cssi_space_weather(ss.str(), path_));
  }
  return loaded_;
}

}  // namespace dragfleet::service
