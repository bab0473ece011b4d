#pragma once
// Piecewise exponential atmosphere of Vallado, "Fundamentals of Astrodynamics and Applications", Table 8-4:
//   rho(h) = k * rho0_j * exp(-(h - h0_j) / H_j)   for h0_j <= h < h0_{j+1},
// with base altitude h0_j, nominal density rho0_j and scale height H_j of band j, and an optional scale factor k
// (1 for the table itself). Altitude h is the GEODETIC height above the WGS-84 ellipsoid (astro/frames
// ecef_to_geodetic), as in Vallado; the domain is 0 <= h <= 1000 km (the last row, 1000 km, is only reached at its
// base). The table below is a copy of data/atmosphere/exponential_vallado_table8-4.csv; the test
// tests/astro/atmosphere/test_exponential_atmosphere.cpp checks every row against that file.
#include <array>

#include "astro/atmosphere/atmosphere.hpp"
#include "astro/frames/earth_orientation.hpp"

namespace dragfleet::astro {

/// One row of Vallado Table 8-4, in the table's units.
struct ExponentialAtmosphereBand {
  double base_altitude_km;       //!< [km] h0
  double nominal_density_kg_m3;  //!< [kg/m^3] rho0 at h0
  double scale_height_km;        //!< [km] H
};

/// Vallado Table 8-4 (data/atmosphere/exponential_vallado_table8-4.csv; 350 km row: 9.518e-12, the corrected value).
inline constexpr std::array<ExponentialAtmosphereBand, 28> kValladoTable8_4{{
    {0.0, 1.225, 7.249},        {25.0, 3.899e-2, 6.349},    {30.0, 1.774e-2, 6.682},    {40.0, 3.972e-3, 7.554},
    {50.0, 1.057e-3, 8.382},    {60.0, 3.206e-4, 7.714},    {70.0, 8.770e-5, 6.549},    {80.0, 1.905e-5, 5.799},
    {90.0, 3.396e-6, 5.382},    {100.0, 5.297e-7, 5.877},   {110.0, 9.661e-8, 7.263},   {120.0, 2.438e-8, 9.473},
    {130.0, 8.484e-9, 12.636},  {140.0, 3.845e-9, 16.149},  {150.0, 2.070e-9, 22.523},  {180.0, 5.464e-10, 29.740},
    {200.0, 2.789e-10, 37.105}, {250.0, 7.248e-11, 45.546}, {300.0, 2.418e-11, 53.628}, {350.0, 9.518e-12, 53.298},
    {400.0, 3.725e-12, 58.515}, {450.0, 1.585e-12, 60.828}, {500.0, 6.967e-13, 63.822}, {600.0, 1.454e-13, 71.835},
    {700.0, 3.614e-14, 88.667}, {800.0, 1.170e-14, 124.64}, {900.0, 5.245e-15, 181.05}, {1000.0, 3.019e-15, 268.00},
}};

class ExponentialAtmosphere : public Atmosphere {
 public:
  static constexpr double kMinAltitudeM = 0.0;     //!< [m]
  static constexpr double kMaxAltitudeM = 1000e3;  //!< [m]

  /// The table times `scale_factor` (> 0, finite; InvalidArgument otherwise).
  explicit ExponentialAtmosphere(double scale_factor = 1.0);

  /// The table scaled so that the density at geodetic altitude `alt_m` equals `density_kg_m3`
  /// (e.g. 6.0e-13 kg/m^3 at 475 km: k = 6.0e-13 / rho_table(475 km)). InvalidArgument for a non-positive density
  /// or an altitude outside the domain.
  static ExponentialAtmosphere matched_to(double density_kg_m3, double alt_m);

  /// Density of the unscaled table at geodetic altitude alt_m [kg/m^3]; InvalidArgument outside [0, 1000 km] or NaN.
  static double table_density(double alt_m);

  /// Scaled density at geodetic altitude alt_m [kg/m^3].
  double density_at_altitude(double alt_m) const { return scale_factor_ * table_density(alt_m); }

  /// Sample with the density only (no temperature or composition in this model).
  AtmosphereSample sample(const Epoch& epoch, const Vec3& r_eci_m) const override;
  double density(const Epoch& epoch, const Vec3& r_eci_m) const override;

  double scale_factor() const { return scale_factor_; }
  /// The Earth orientation the geodetic altitude is computed with (the standard model at construction).
  const EarthOrientation& earth_orientation() const { return *earth_; }

 private:
  double scale_factor_;
  std::shared_ptr<const EarthOrientation> earth_ = EarthOrientation::standard();
};

}  // namespace dragfleet::astro
