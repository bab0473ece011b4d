#include "controller/model_factory.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include "astro/atmosphere/exponential_atmosphere.hpp"
#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/errors.hpp"
#include "astro/gravity/egm96.hpp"
#include "astro/gravity/j2_gravity.hpp"
#include "astro/gravity/point_mass_gravity.hpp"
#include "astro/gravity/spherical_harmonic_gravity.hpp"
#include "astro/gravity/zonal_gravity.hpp"

namespace dragfleet::controller {

namespace {

int parse_int(std::string_view text, std::string_view spec) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
    throw InvalidArgument("gravity model '" + std::string(spec) + "': '" + std::string(text) + "' is not an integer");
  }
  return v;
}

[[noreturn]] void unknown(std::string_view spec) {
  throw InvalidArgument("unknown gravity model '" + std::string(spec) +
                        "' (expected point, j2, zonal:N with N in 2..8, or egm96:NxM with N >= M, N <= 70)");
}

}  // namespace

std::shared_ptr<const astro::GravityModel> make_gravity(std::string_view spec) {
  if (spec == "point") return std::make_shared<astro::PointMassGravity>();
  if (spec == "j2") return std::make_shared<astro::J2Gravity>();
  if (spec.rfind("zonal:", 0) == 0) {
    const int n = parse_int(spec.substr(6), spec);
    if (n < 2 || n > 8) unknown(spec);
    return std::make_shared<astro::ZonalGravity>(n);
  }
  if (spec == "egm96") return std::make_shared<astro::SphericalHarmonicGravity>(astro::egm96(), 10, 10);
  if (spec.rfind("egm96:", 0) == 0) {
    const std::string_view dims = spec.substr(6);
    const auto x = dims.find('x');
    if (x == std::string_view::npos) unknown(spec);
    const int n = parse_int(dims.substr(0, x), spec);
    const int m = parse_int(dims.substr(x + 1), spec);
    if (n < 2 || m < 0 || m > n || n > astro::egm96().max_degree()) unknown(spec);
    return std::make_shared<astro::SphericalHarmonicGravity>(astro::egm96(), n, m);
  }
  unknown(spec);
}

namespace {

[[noreturn]] void unknown_atmosphere(std::string_view spec, const std::string& why = "") {
  throw InvalidArgument("unknown atmosphere model '" + std::string(spec) + "'" + (why.empty() ? "" : ": " + why) +
                        " (expected nrlmsise00, exponential or exponential:S with a scale S > 0)");
}

/// The scale of "exponential[:S]" (1 without S); throws for anything else.
double exponential_scale(std::string_view spec) {
  if (spec == "exponential") return 1.0;
  if (spec.rfind("exponential:", 0) != 0) unknown_atmosphere(spec);
  const std::string text(spec.substr(12));
  char* end = nullptr;
  const double scale = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(scale) || !(scale > 0.0)) {
    unknown_atmosphere(spec, "'" + text + "' is not a positive number");
  }
  return scale;
}

}  // namespace

void check_atmosphere_spec(std::string_view spec) {
  if (spec != "nrlmsise00") (void)exponential_scale(spec);
}

std::shared_ptr<const astro::Atmosphere> make_atmosphere(std::string_view spec,
                                                         std::shared_ptr<const astro::SpaceWeather> space_weather) {
  if (spec == "nrlmsise00") {
    if (!space_weather) throw InvalidArgument("atmosphere model 'nrlmsise00' needs a space-weather source");
    return std::make_shared<astro::Nrlmsise00Atmosphere>(std::move(space_weather));
  }
  return std::make_shared<astro::ExponentialAtmosphere>(exponential_scale(spec));
}

void check_space_weather_forecast(std::string_view forecast) {
  if (forecast != "file" && forecast != "persistence") {
    throw InvalidArgument("space-weather forecast '" + std::string(forecast) + "' is not one of file, persistence");
  }
}

PlanningSpaceWeather make_planning_space_weather(std::string_view forecast,
                                                 std::shared_ptr<const astro::SpaceWeather> history,
                                                 const astro::Epoch* issue_epoch) {
  check_space_weather_forecast(forecast);
  PlanningSpaceWeather out;
  if (forecast == "persistence" && history) {
    out.issued = issue_epoch ? std::make_shared<astro::IssuedSpaceWeather>(std::move(history), *issue_epoch)
                             : std::make_shared<astro::IssuedSpaceWeather>(std::move(history));
    out.weather = out.issued;
  } else {
    out.weather = std::move(history);
  }
  return out;
}

std::string exponential_atmosphere_spec(double scale) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "exponential:%.17g", scale);
  return buf;
}

std::shared_ptr<const astro::EarthOrientation> make_earth_orientation(std::string_view eop_text,
                                                                      std::string source_name) {
  auto table =
      std::make_shared<const astro::EopTable>(astro::EopTable::parse_iers_finals(eop_text, std::move(source_name)));
  return std::make_shared<const astro::EarthOrientation>(std::move(table), astro::EopFallback::kZero);
}

std::string default_eop_file(const std::string& data_dir) { return data_dir + "/iers/finals.all.iau2000.txt"; }

}  // namespace dragfleet::controller
