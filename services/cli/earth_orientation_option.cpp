#include "services/cli/earth_orientation_option.hpp"

#include <cstdlib>

#include "astro/core/errors.hpp"
#include "controller/model_factory.hpp"
#include "services/cli/cli_common.hpp"

namespace dragfleet::cli {

std::string eop_file_path() {
  const char* env = std::getenv("DRAGFLEET_EOP_FILE");
  if (env != nullptr && *env != '\0') return env;
  return controller::default_eop_file(DRAGFLEET_DATA_DIR);
}

std::shared_ptr<const astro::EarthOrientation> load_earth_orientation(const std::string& option,
                                                                       const std::string& path) {
  const std::string text = read_file(option, path);
  try {
    const std::size_t slash = path.find_last_of('/');
    return controller::make_earth_orientation(text, slash == std::string::npos ? path : path.substr(slash + 1));
  } catch (const dragfleet::Error& e) {
    throw UsageError(option + ": " + e.what());
  }
}

void install_standard_earth_orientation() {
  astro::EarthOrientation::install_standard(load_earth_orientation("DRAGFLEET_EOP_FILE", eop_file_path()));
}

}  // namespace dragfleet::cli
