#pragma once
// The one place where model names given by users (CLI options, scenario files, fleet configuration) become model
// objects: gravity fields, atmospheres, space-weather providers, force models. Everything else receives models.
#include <memory>
#include <string>
#include <string_view>

#include "astro/atmosphere/atmosphere.hpp"
#include "astro/gravity/gravity_model.hpp"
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

}  // namespace dragfleet::controller
