// Nrlmsise00Atmosphere, the Atmosphere adapter of NRLMSISE-00.
// References: independent code path. The ECI position is built from chosen geodetic coordinates
// (geodetic_to_ecef, then ECEF -> ECI at the epoch), the day of year and UT are worked out by hand from the
// calendar date, LST = UT_h + lon_deg / 15 (the model's documentation), and the core is called with those inputs:
// the adapter must return the same numbers in SI (1 g/cm^3 = 1000 kg/m^3, 1 /cm^3 = 1e6 /m^3). The mean particle
// mass at the ground is checked against the closed form of the model's ground mixing ratios.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/frames.hpp"

using dragfleet::InvalidArgument;
using namespace dragfleet::astro;

namespace {

class FixedSpaceWeather : public SpaceWeather {
 public:
  explicit FixedSpaceWeather(const SpaceWeatherIndices& indices) : indices_(indices) {}
  SpaceWeatherIndices at(const Epoch&) const override { return indices_; }

 private:
  SpaceWeatherIndices indices_;
};

SpaceWeatherIndices storm_indices() {
  SpaceWeatherIndices i;
  i.f107_prev_day_sfu = 182.5;
  i.f107a_81d_sfu = 161.3;
  i.ap_daily = 48.0;
  i.ap_history = {48.0, 80.0, 67.0, 56.0, 39.0, 27.0, 12.0};
  return i;
}

// 2020-06-21T08:03:20Z: day of year 31+29+31+30+31+21 = 173 (leap year), UT 8 h 3 min 20 s = 29000 s.
const Epoch kEpoch = Epoch::from_utc(2020, 6, 21, 8, 3, 20.0);
constexpr int kDayOfYear = 173;
constexpr double kUtSeconds = 29000.0;

Vec3 eci_position(double lat_deg, double lon_deg, double alt_km) {
  Geodetic g;
  g.latitude_rad = lat_deg * constants::kDegToRad;
  g.longitude_rad = lon_deg * constants::kDegToRad;
  g.altitude_m = alt_km * 1000.0;
  return ecef_to_eci_position(geodetic_to_ecef(g), kEpoch, *EarthOrientation::standard());
}

Nrlmsise00Input expected_input(double lat_deg, double lon_deg, double alt_km, const SpaceWeatherIndices& sw,
                               bool history) {
  Nrlmsise00Input in;
  in.day_of_year = kDayOfYear;
  in.ut_seconds = kUtSeconds;
  in.altitude_km = alt_km;
  in.latitude_deg = lat_deg;
  in.longitude_deg = lon_deg;
  in.local_solar_time_h = kUtSeconds / 3600.0 + lon_deg / 15.0;
  in.f107 = sw.f107_prev_day_sfu;
  in.f107a = sw.f107a_81d_sfu;
  in.ap = sw.ap_daily;
  if (history) in.ap_history = sw.ap_history;
  return in;
}

void expect_rel(double actual, double expected, double tol, const std::string& what) {
  EXPECT_NEAR(actual, expected, tol * std::abs(expected)) << what;
}

}  // namespace

TEST(Nrlmsise00Atmosphere, MatchesTheCoreAtIndependentlyComputedGeodeticInputs) {
  const SpaceWeatherIndices sw = storm_indices();
  const auto provider = std::make_shared<FixedSpaceWeather>(sw);
  struct Point {
    double lat, lon, alt;
  };
  for (const Point p :
       {Point{35.0, -100.0, 420.0}, Point{-62.5, 140.0, 95.0}, Point{5.0, 10.0, 20.0}, Point{80.0, -170.0, 990.0}}) {
    for (const bool history : {false, true}) {
      for (const bool anomalous : {true, false}) {
        Nrlmsise00AtmosphereOptions options;
        options.use_ap_history = history;
        options.include_anomalous_oxygen = anomalous;
        const Nrlmsise00Atmosphere atmosphere(provider, options);
        const AtmosphereSample s = atmosphere.sample(kEpoch, eci_position(p.lat, p.lon, p.alt));

        const Nrlmsise00Input in = expected_input(p.lat, p.lon, p.alt, sw, history);
        const Nrlmsise00Flags flags = history ? Nrlmsise00Flags::with_ap_history() : Nrlmsise00Flags();
        const Nrlmsise00Output ref = anomalous ? nrlmsise00_gtd7d(in, flags) : nrlmsise00_gtd7(in, flags);
        const std::string where = "lat " + std::to_string(p.lat) + " alt " + std::to_string(p.alt) +
                                  (history ? " history" : " daily") + (anomalous ? " gtd7d" : " gtd7");
        // Tolerance: the geodetic round trip (Vermeille) reproduces the altitude to well below a millimetre.
        constexpr double tol = 1e-9;
        expect_rel(s.density_kg_m3, ref.rho_g_cm3 * 1e3, tol, where + " rho");
        expect_rel(*s.temperature_K, ref.temperature_K, tol, where + " T");
        expect_rel(*s.exospheric_temperature_K, ref.exospheric_temperature_K, tol, where + " T_exo");
        expect_rel(*s.n_He_m3, ref.n_He_cm3 * 1e6, tol, where + " He");
        expect_rel(*s.n_N2_m3, ref.n_N2_cm3 * 1e6, tol, where + " N2");
        expect_rel(*s.n_O2_m3, ref.n_O2_cm3 * 1e6, tol, where + " O2");
        expect_rel(*s.n_Ar_m3, ref.n_Ar_cm3 * 1e6, tol, where + " Ar");
        expect_rel(*s.n_O_m3, ref.n_O_cm3 * 1e6, tol, where + " O");
        expect_rel(*s.n_H_m3, ref.n_H_cm3 * 1e6, tol, where + " H");
        expect_rel(*s.n_N_m3, ref.n_N_cm3 * 1e6, tol, where + " N");
        expect_rel(*s.n_anomalous_O_m3, ref.n_anomalous_O_cm3 * 1e6, tol, where + " anomalous O");
        EXPECT_NEAR(atmosphere.density(kEpoch, eci_position(p.lat, p.lon, p.alt)), s.density_kg_m3,
                    1e-15 * s.density_kg_m3);

        const Nrlmsise00Input derived = atmosphere.model_input(kEpoch, eci_position(p.lat, p.lon, p.alt));
        EXPECT_EQ(derived.day_of_year, kDayOfYear);
        EXPECT_NEAR(derived.ut_seconds, kUtSeconds, 1e-6);
        EXPECT_NEAR(derived.latitude_deg, p.lat, 1e-9);
        EXPECT_NEAR(derived.longitude_deg, p.lon, 1e-9);
        EXPECT_NEAR(derived.altitude_km, p.alt, 1e-9);
        EXPECT_EQ(derived.ap_history.has_value(), history);
      }
    }
  }
}

TEST(Nrlmsise00Atmosphere, MeanParticleMassAtTheGroundFollowsTheMixingRatios) {
  // Below 62.5 km the model is fully mixed: n(He) : n(N2) : n(O2) : n(Ar) = 6.71072e-6 : 1 : 0.26827 : 0.0119615
  // (PDM(2,1), PDM(2,4), PDM(2,5) of the model), so the mean mass is (4 x_He + 28 + 32 x_O2 + 40 x_Ar) /
  // (x_He + 1 + x_O2 + x_Ar) amu with the model's amu of 1.66e-27 kg.
  const Nrlmsise00Atmosphere atmosphere(std::make_shared<FixedSpaceWeather>(storm_indices()));
  const AtmosphereSample s = atmosphere.sample(kEpoch, eci_position(45.0, 7.0, 1.0));
  const double x_he = 6.71072e-6, x_o2 = 0.26827, x_ar = 0.0119615;
  const double mean_amu = (4.0 * x_he + 28.0 + 32.0 * x_o2 + 40.0 * x_ar) / (x_he + 1.0 + x_o2 + x_ar);
  ASSERT_TRUE(s.mean_molecular_mass_kg.has_value());
  EXPECT_NEAR(*s.mean_molecular_mass_kg, mean_amu * 1.66e-27, 1e-12 * mean_amu * 1.66e-27);
  // Near 28.95 amu, the model's mean molecular mass of the mixed atmosphere.
  EXPECT_NEAR(mean_amu, 28.95, 0.01);
}

TEST(Nrlmsise00Atmosphere, MeanParticleMassIsDensityOverNumberDensity) {
  const Nrlmsise00Atmosphere atmosphere(std::make_shared<FixedSpaceWeather>(storm_indices()));
  const AtmosphereSample s = atmosphere.sample(kEpoch, eci_position(-20.0, 60.0, 700.0));
  const double n =
      *s.n_He_m3 + *s.n_O_m3 + *s.n_N2_m3 + *s.n_O2_m3 + *s.n_Ar_m3 + *s.n_H_m3 + *s.n_N_m3 + *s.n_anomalous_O_m3;
  EXPECT_NEAR(*s.mean_molecular_mass_kg, s.density_kg_m3 / n, 1e-12 * s.density_kg_m3 / n);
  EXPECT_GT(*s.mean_molecular_mass_kg, 1.0 * 1.66e-27);
  EXPECT_LT(*s.mean_molecular_mass_kg, 28.95 * 1.66e-27);
}

TEST(Nrlmsise00Atmosphere, RejectsPositionsOutsideTheDomain) {
  const Nrlmsise00Atmosphere atmosphere(std::make_shared<FixedSpaceWeather>(storm_indices()));
  const auto expect_rejects = [&](const Vec3& r, const std::string& fragment) {
    try {
      (void)atmosphere.sample(kEpoch, r);
      ADD_FAILURE() << "accepted " << fragment;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_rejects(eci_position(10.0, 20.0, 1200.0), "altitude_km = 1200");
  expect_rejects(eci_position(10.0, 20.0, -5.0), "altitude_km = -5");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)atmosphere.density(kEpoch, Vec3(nan, 7.0e6, 0.0)), InvalidArgument);
}

TEST(Nrlmsise00Atmosphere, RejectsBadSpaceWeatherNamingTheValue) {
  const Vec3 r = eci_position(10.0, 20.0, 400.0);
  const auto expect_rejects = [&](const SpaceWeatherIndices& sw, bool history, const std::string& fragment) {
    Nrlmsise00AtmosphereOptions options;
    options.use_ap_history = history;
    const Nrlmsise00Atmosphere atmosphere(std::make_shared<FixedSpaceWeather>(sw), options);
    try {
      (void)atmosphere.sample(kEpoch, r);
      ADD_FAILURE() << "accepted " << fragment;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  SpaceWeatherIndices sw = storm_indices();
  sw.f107_prev_day_sfu = -10.0;
  expect_rejects(sw, false, "f107 = -10");
  sw = storm_indices();
  sw.f107a_81d_sfu = std::numeric_limits<double>::quiet_NaN();
  expect_rejects(sw, false, "f107a = nan");
  sw = storm_indices();
  sw.ap_daily = -1.0;
  expect_rejects(sw, false, "ap = -1");
  sw = storm_indices();
  sw.ap_history[4] = std::numeric_limits<double>::quiet_NaN();
  expect_rejects(sw, true, "ap_history[4] = nan");
  EXPECT_THROW(Nrlmsise00Atmosphere(nullptr), InvalidArgument);
}
