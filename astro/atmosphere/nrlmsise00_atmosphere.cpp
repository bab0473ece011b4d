#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"

#include <utility>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/frames.hpp"

namespace dragfleet::astro {

namespace {
constexpr double kSecondsPerHour = 3600.0;
constexpr double kDegreesPerHourOfLocalTime = 15.0;
}  // namespace

Nrlmsise00Atmosphere::Nrlmsise00Atmosphere(std::shared_ptr<const SpaceWeather> space_weather,
                                           Nrlmsise00AtmosphereOptions options)
    : space_weather_(std::move(space_weather)), options_(std::move(options)), flags_(options_.flags) {
  if (!space_weather_) throw InvalidArgument("Nrlmsise00Atmosphere: null space-weather provider");
  flags_.set(Nrlmsise00Switch::kDailyAp, options_.use_ap_history ? -1 : 1);
}

Nrlmsise00Input Nrlmsise00Atmosphere::model_input(const Epoch& epoch, const Vec3& r_eci_m) const {
  const Geodetic geodetic = ecef_to_geodetic(eci_to_ecef_position(r_eci_m, epoch, *earth_));
  Nrlmsise00Input in;
  epoch.utc_day_of_year_and_seconds(in.day_of_year, in.ut_seconds);
  in.altitude_km = geodetic.altitude_m / 1000.0;
  in.latitude_deg = geodetic.latitude_rad * constants::kRadToDeg;
  in.longitude_deg = geodetic.longitude_rad * constants::kRadToDeg;
  // Apparent local solar time as the model's documentation defines it (not wrapped: the model takes it as given).
  in.local_solar_time_h = in.ut_seconds / kSecondsPerHour + in.longitude_deg / kDegreesPerHourOfLocalTime;
  const SpaceWeatherIndices indices = space_weather_->at(epoch);
  in.f107 = indices.f107_prev_day_sfu;
  in.f107a = indices.f107a_81d_sfu;
  in.ap = indices.ap_daily;
  if (options_.use_ap_history) in.ap_history = indices.ap_history;
  return in;
}

Nrlmsise00Output Nrlmsise00Atmosphere::evaluate(const Epoch& epoch, const Vec3& r_eci_m) const {
  const Nrlmsise00Input in = model_input(epoch, r_eci_m);
  return options_.include_anomalous_oxygen ? nrlmsise00_gtd7d(in, flags_) : nrlmsise00_gtd7(in, flags_);
}

AtmosphereSample Nrlmsise00Atmosphere::sample(const Epoch& epoch, const Vec3& r_eci_m) const {
  const Nrlmsise00Output out = evaluate(epoch, r_eci_m);
  AtmosphereSample s;
  s.density_kg_m3 = out.rho_kg_m3();
  s.temperature_K = out.temperature_K;
  s.exospheric_temperature_K = out.exospheric_temperature_K;
  s.n_He_m3 = out.n_He_m3();
  s.n_O_m3 = out.n_O_m3();
  s.n_N2_m3 = out.n_N2_m3();
  s.n_O2_m3 = out.n_O2_m3();
  s.n_Ar_m3 = out.n_Ar_m3();
  s.n_H_m3 = out.n_H_m3();
  s.n_N_m3 = out.n_N_m3();
  s.n_anomalous_O_m3 = out.n_anomalous_O_m3();
  // Mean particle mass of the gas whose mass the total density counts: rho / sum(n).
  double n_total_m3 =
      out.n_He_m3() + out.n_O_m3() + out.n_N2_m3() + out.n_O2_m3() + out.n_Ar_m3() + out.n_H_m3() + out.n_N_m3();
  if (options_.include_anomalous_oxygen) n_total_m3 += out.n_anomalous_O_m3();
  if (n_total_m3 > 0.0) s.mean_molecular_mass_kg = s.density_kg_m3 / n_total_m3;
  return s;
}

double Nrlmsise00Atmosphere::density(const Epoch& epoch, const Vec3& r_eci_m) const {
  return evaluate(epoch, r_eci_m).rho_kg_m3();
}

}  // namespace dragfleet::astro
