#pragma once
// NRLMSISE-00 behind the Atmosphere interface: converts an epoch and an ECI position to the model's inputs
// (WGS-84 geodetic latitude, longitude and altitude via astro/frames, UTC day of year and seconds of day, local
// solar time LST = UT_h + lon_deg / 15 as the model's documentation defines it), takes F10.7 of the previous day,
// the 81-day centred F10.7A and Ap (or the ap history) from a SpaceWeather provider, and returns SI.
#include <memory>

#include "astro/atmosphere/atmosphere.hpp"
#include "astro/atmosphere/nrlmsise00.hpp"
#include "astro/frames/earth_orientation.hpp"
#include "astro/spaceweather/space_weather.hpp"

namespace dragfleet::astro {

struct Nrlmsise00AtmosphereOptions {
  /// true: total density of GTD7D (anomalous oxygen included, the density for drag); false: GTD7's.
  bool include_anomalous_oxygen = true;
  /// true: switch 9 = -1 with SpaceWeatherIndices::ap_history; false: the daily Ap (switch 9 = 1, the model's
  /// standard setting, as in its reference cases).
  bool use_ap_history = false;
  /// The other switches (switch 9 is set from use_ap_history).
  Nrlmsise00Flags flags;
};

class Nrlmsise00Atmosphere : public Atmosphere {
 public:
  /// Throws InvalidArgument for a null provider.
  explicit Nrlmsise00Atmosphere(std::shared_ptr<const SpaceWeather> space_weather,
                                Nrlmsise00AtmosphereOptions options = {});

  /// Density, temperatures, the eight number densities and the mean particle mass, SI. Throws InvalidArgument
  /// outside the model's domain (geodetic altitude below 0 or above 1000 km, bad space-weather values), naming the
  /// value; DataUnavailable if the provider has no indices for the epoch.
  AtmosphereSample sample(const Epoch& epoch, const Vec3& r_eci_m) const override;
  double density(const Epoch& epoch, const Vec3& r_eci_m) const override;

  /// The model inputs derived for an epoch and ECI position.
  Nrlmsise00Input model_input(const Epoch& epoch, const Vec3& r_eci_m) const;
  /// The model's outputs there (CGS fields, SI accessors), with the total density chosen by the options.
  Nrlmsise00Output evaluate(const Epoch& epoch, const Vec3& r_eci_m) const;

  const Nrlmsise00AtmosphereOptions& options() const { return options_; }
  const Nrlmsise00Flags& flags() const { return flags_; }
  /// The Earth orientation the geodetic coordinates are computed with (the standard model at construction).
  const EarthOrientation& earth_orientation() const { return *earth_; }

 private:
  std::shared_ptr<const SpaceWeather> space_weather_;
  Nrlmsise00AtmosphereOptions options_;
  Nrlmsise00Flags flags_;  //!< options_.flags with switch 9 set
  std::shared_ptr<const EarthOrientation> earth_ = EarthOrientation::standard();
};

}  // namespace dragfleet::astro
