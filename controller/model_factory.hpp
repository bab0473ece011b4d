#pragma once
// The one place where model names given by users (CLI options, scenario files, fleet configuration) become model
// objects: gravity fields, atmospheres, space-weather providers, force models. Everything else receives models.
#include <memory>
#include <string>
#include <string_view>

#include "astro/atmosphere/atmosphere.hpp"
#include "astro/frames/earth_orientation.hpp"
#include "astro/gravity/gravity_model.hpp"
#include "astro/spaceweather/issued_space_weather.hpp"
#include "astro/spaceweather/space_weather.hpp"

namespace dragfleet::controller {

/// "point" | "j2" | "zonal:N" (2 <= N <= 8, Mazal Eq. 65) | "egm96:NxM" (N >= M, up to 70x70; "egm96" = 10x10).
/// Throws InvalidArgument naming the spec and the accepted forms.
std::shared_ptr<const astro::GravityModel> make_gravity(std::string_view spec);

/// "nrlmsise00" (NRLMSISE-00 driven by `space_weather`, which must then be non-null) | "exponential" (Vallado
/// Table 8-4) | "exponential:S" (that table scaled by S > 0, e.g. matched to a density: sim/ scenarios).
/// Throws InvalidArgument naming the spec and the accepted forms.
std::shared_ptr<const astro::Atmosphere> make_atmosphere(std::string_view spec,
                                                         std::shared_ptr<const astro::SpaceWeather> space_weather);
/// Throws as make_atmosphere would for a malformed spec, without building anything.
void check_atmosphere_spec(std::string_view spec);
/// "exponential:S" with S printed to round-trip exactly.
std::string exponential_atmosphere_spec(double scale);

/// The space weather the controller plans with, by the `space_weather_forecast` setting (the truth and the
/// estimator's history are always `history` itself):
///   "file"         `history` for every epoch (a replay: a perfect forecast; in real time the file's own
///                  predictions past its observations);
///   "persistence"  the space weather as known at an issue epoch (astro/spaceweather/issued_space_weather.hpp):
///                  observed up to it, then held.
/// `issued` (persistence only) is the handle that re-issues it at each cycle; null for "file".
struct PlanningSpaceWeather {
  std::shared_ptr<const astro::SpaceWeather> weather;
  std::shared_ptr<astro::IssuedSpaceWeather> issued;
};
/// Null `history` (a model without space weather) gives a null weather for either name. `issue_epoch` null:
/// persistence not issued yet (reissue before the first use). Throws InvalidArgument for an unknown name.
PlanningSpaceWeather make_planning_space_weather(std::string_view forecast,
                                                 std::shared_ptr<const astro::SpaceWeather> history,
                                                 const astro::Epoch* issue_epoch = nullptr);
/// Throws as make_planning_space_weather would for an unknown name, without building anything.
void check_space_weather_forecast(std::string_view forecast);

/// The Earth orientation model of an IERS finals2000A file's text (the IERS 2010 CIO theory; outside the file's span
/// the EOP are taken as zero, EopFallback::kZero, which the model's description and values_at().from_data say).
/// Throws ParseError naming `source_name` for a malformed file.
std::shared_ptr<const astro::EarthOrientation> make_earth_orientation(std::string_view eop_text,
                                                                      std::string source_name);

/// Where the bundled EOP file lives under a data directory: DATA_DIR/iers/finals.all.iau2000.txt.
std::string default_eop_file(const std::string& data_dir);

}  // namespace dragfleet::controller
