// ExponentialAtmosphere. References: Vallado, "Fundamentals of Astrodynamics and Applications", Table 8-4, as
// shipped in data/atmosphere/exponential_vallado_table8-4.csv (every row checked below); the closed form
// rho0 exp(-(h - h0)/H) evaluated independently (Python, double precision) for the mid-band values; WGS-84
// (NIMA TR8350.2) for the geodetic-altitude check.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "astro/atmosphere/exponential_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/frames.hpp"

using dragfleet::InvalidArgument;
using dragfleet::astro::Epoch;
using dragfleet::astro::ExponentialAtmosphere;
using dragfleet::astro::kValladoTable8_4;
using dragfleet::astro::Vec3;
namespace constants = dragfleet::astro::constants;

namespace {

struct CsvRow {
  std::string base, density, scale_height;
};

std::vector<CsvRow> read_csv() {
  const std::string path = std::string(DRAGFLEET_DATA_DIR) + "/atmosphere/exponential_vallado_table8-4.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<CsvRow> rows;
  std::string line;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      EXPECT_EQ(line, "base_alt_km,nominal_density_kg_m3,scale_height_km");
      header_seen = true;
      continue;
    }
    std::stringstream ss(line);
    CsvRow r;
    std::getline(ss, r.base, ',');
    std::getline(ss, r.density, ',');
    std::getline(ss, r.scale_height, ',');
    rows.push_back(r);
  }
  return rows;
}

constexpr double kKm = 1000.0;

}  // namespace

TEST(ExponentialAtmosphere, EmbeddedTableEqualsTheCsvRowByRow) {
  const std::vector<CsvRow> rows = read_csv();
  ASSERT_EQ(rows.size(), kValladoTable8_4.size());
  for (std::size_t j = 0; j < rows.size(); ++j) {
    // Same decimal text -> same double: exact comparison.
    EXPECT_EQ(kValladoTable8_4[j].base_altitude_km, std::stod(rows[j].base)) << "row " << j;
    EXPECT_EQ(kValladoTable8_4[j].nominal_density_kg_m3, std::stod(rows[j].density)) << "row " << j;
    EXPECT_EQ(kValladoTable8_4[j].scale_height_km, std::stod(rows[j].scale_height)) << "row " << j;
  }
}

TEST(ExponentialAtmosphere, BandBasesGiveTheNominalDensity) {
  for (const auto& band : kValladoTable8_4) {
    EXPECT_DOUBLE_EQ(ExponentialAtmosphere::table_density(band.base_altitude_km * kKm), band.nominal_density_kg_m3)
        << band.base_altitude_km << " km";
  }
}

TEST(ExponentialAtmosphere, MidBandClosedForm) {
  // 747.2 km (700 km band): 3.614e-14 exp(-47.2 / 88.667) = 2.1222702032850376e-14 kg/m^3.
  EXPECT_NEAR(ExponentialAtmosphere::table_density(747.2 * kKm), 2.1222702032850376e-14, 1e-14 * 2.12e-14);
  // 475 km (450 km band): 1.585e-12 exp(-25 / 60.828) = 1.0508396074554978e-12 kg/m^3.
  EXPECT_NEAR(ExponentialAtmosphere::table_density(475.0 * kKm), 1.0508396074554978e-12, 1e-14 * 1.05e-12);
  // Just below a base the lower band applies: 299.999 km in the 250 km band.
  EXPECT_NEAR(ExponentialAtmosphere::table_density(299.999 * kKm), 7.248e-11 * std::exp(-49.999 / 45.546),
              1e-14 * 2.4e-11);
}

TEST(ExponentialAtmosphere, ContinuityAtBandBoundaries) {
  // The table is continuous to the rounding of its 4-digit entries: measured relative jumps are at most
  // 9.6e-5 except 1.36e-3 at 25 km. (The misprinted 350 km density 9.158e-12 would jump by 3.9 %.)
  for (std::size_t j = 1; j < kValladoTable8_4.size(); ++j) {
    const double h = kValladoTable8_4[j].base_altitude_km * kKm;
    const double below = ExponentialAtmosphere::table_density(std::nextafter(h, 0.0));
    const double at = ExponentialAtmosphere::table_density(h);
    const double jump = std::abs(at - below) / at;
    EXPECT_LT(jump, j == 1 ? 1.4e-3 : 1.0e-4) << kValladoTable8_4[j].base_altitude_km << " km";
  }
}

TEST(ExponentialAtmosphere, UsesGeodeticAltitude) {
  // 420 km above the WGS-84 equator and above the pole: the same geodetic altitude, so the same density
  // 3.725e-12 exp(-20 / 58.515) (400 km band), although the geocentric radii differ by a - b = 21.385 km.
  // Tolerance 1e-8: 0.6 mm of altitude.
  const Epoch t = Epoch::from_utc(2016, 10, 22, 6, 0, 0.0);
  const double b = constants::kWgs84A * (1.0 - constants::kWgs84F);
  const double expected = 3.725e-12 * std::exp(-20.0 / 58.515);
  const ExponentialAtmosphere atm;
  // The points are placed in the Earth-fixed frame (the pole is the ITRF z axis) and handed over in ECI.
  const auto eci = [&](const Vec3& r_ecef) { return ecef_to_eci_position(r_ecef, t, atm.earth_orientation()); };
  EXPECT_NEAR(atm.density(t, eci(Vec3(constants::kWgs84A + 420e3, 0.0, 0.0))) / expected, 1.0, 1e-8);
  EXPECT_NEAR(atm.density(t, eci(Vec3(0.0, 0.0, b + 420e3))) / expected, 1.0, 1e-8);
  EXPECT_NEAR(atm.density(t, eci(Vec3(0.0, 0.0, -(b + 420e3)))) / expected, 1.0, 1e-8);
  // A spherical altitude would put the polar point 21.385 km lower: 44 % denser.
  const auto s = atm.sample(t, eci(Vec3(0.0, constants::kWgs84A + 420e3, 0.0)));
  EXPECT_NEAR(s.density_kg_m3 / expected, 1.0, 1e-8);
  EXPECT_FALSE(s.temperature_K.has_value());
}

TEST(ExponentialAtmosphere, MatchedToAGivenDensity) {
  // sin-105 scenario: 6.0e-13 kg/m^3 at 475 km, k = 6.0e-13 / 1.0508396074554978e-12 = 0.5709720072817197.
  const ExponentialAtmosphere atm = ExponentialAtmosphere::matched_to(6.0e-13, 475e3);
  EXPECT_NEAR(atm.scale_factor(), 0.5709720072817197, 1e-14);
  EXPECT_NEAR(atm.density_at_altitude(475e3) / 6.0e-13, 1.0, 1e-15);
  EXPECT_NEAR(atm.density_at_altitude(300e3) / 2.418e-11, atm.scale_factor(), 1e-15);
}

TEST(ExponentialAtmosphere, RejectsOutOfDomainInput) {
  EXPECT_THROW(ExponentialAtmosphere::table_density(-1.0), InvalidArgument);
  EXPECT_THROW(ExponentialAtmosphere::table_density(1000e3 + 1.0), InvalidArgument);
  EXPECT_THROW(ExponentialAtmosphere::table_density(std::numeric_limits<double>::quiet_NaN()), InvalidArgument);
  EXPECT_NO_THROW(ExponentialAtmosphere::table_density(1000e3));
  EXPECT_THROW(ExponentialAtmosphere(0.0), InvalidArgument);
  EXPECT_THROW(ExponentialAtmosphere(-2.0), InvalidArgument);
  EXPECT_THROW(ExponentialAtmosphere::matched_to(-1e-12, 400e3), InvalidArgument);
  EXPECT_THROW(ExponentialAtmosphere::matched_to(1e-12, 1200e3), InvalidArgument);
  const ExponentialAtmosphere atm;
  EXPECT_THROW(atm.density(Epoch(), Vec3(constants::kWgs84A + 1200e3, 0.0, 0.0)), InvalidArgument);
  try {
    ExponentialAtmosphere::table_density(-5.0);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("-5"), std::string::npos) << e.what();
  }
}
