// OD noise by source (estimator/od_noise_model.hpp) and the pair measurement built from two satellites' models
// (estimator/relative_state_filter.hpp). References: the per-axis form sigma_theta = sqrt(2) sigma_r / a,
// sigma_theta_dot = sqrt(2) 3 sigma_v / a the filter has always used (kept exactly for equal models), and Kepler's
// third law for the TLE's semi-major-axis term (dn = -1.5 n da / a).
#include <gtest/gtest.h>

#include <cmath>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "estimator/od_noise_model.hpp"
#include "estimator/relative_state_filter.hpp"

using namespace dragfleet;
using namespace dragfleet::estimator;

TEST(OdNoiseModel, DefaultsBySource) {
  const OdNoiseModel gps{10.0, 10.0, 10.0, 0.01, 0.0};
  EXPECT_EQ(default_od_noise(OdSource::kGps, gps), gps);
  EXPECT_EQ(default_od_noise(OdSource::kOem, gps), gps);
  const OdNoiseModel tle = default_od_noise(OdSource::kTle, gps);
  EXPECT_EQ(tle.along_track_m, 1000.0);
  EXPECT_EQ(tle.radial_m, 200.0);
  EXPECT_EQ(tle.cross_track_m, 200.0);
  EXPECT_EQ(tle.semi_major_axis_m, 30.0);
  for (auto s : {OdSource::kGps, OdSource::kOemCovariance, OdSource::kOem, OdSource::kTle}) {
    EXPECT_EQ(od_source_from_string(to_string(s)), s);
  }
  EXPECT_FALSE(od_source_from_string("sp3").has_value());
  EXPECT_THROW((OdNoiseModel{0.0, 10.0, 10.0, 0.01, 0.0}.validate()), InvalidArgument);
}

TEST(OdNoiseModel, SemiMajorAxisSigma) {
  const double a = 6878137.0;
  const double v = std::sqrt(astro::constants::kMuEarth / a);
  const OdNoiseModel gps{10.0, 10.0, 10.0, 0.01, 0.0};
  EXPECT_NEAR(semi_major_axis_sigma_m(gps, a), std::hypot(20.0, 2.0 * a * 0.01 / v), 1e-9);
  EXPECT_EQ(semi_major_axis_sigma_m({200.0, 1000.0, 200.0, 1.0, 30.0}, a), 30.0);
  // The mean angle: along-track position and the radial velocity's 2 sigma_v / n (a / v = 1 / n); an element set's
  // along-track sigma alone.
  EXPECT_NEAR(mean_angle_sigma_m(gps, a), std::hypot(10.0, 2.0 * a * 0.01 / v), 1e-9);
  EXPECT_EQ(mean_angle_sigma_m({200.0, 1000.0, 200.0, 1.0, 30.0}, a), 1000.0);
}

TEST(PairMeasurement, EqualModelsGiveThePerAxisFormExactly) {
  const double a = 6878137.0;
  const OdNoiseModel gps{10.0, 10.0, 10.0, 0.01, 0.0};
  const PairMeasurement old_form = measurement_from_od_noise(0.1, 1e-7, 10.0, 0.01, a);
  const PairMeasurement z = measurement_from_od_noise(0.1, 1e-7, gps, gps, a);
  EXPECT_EQ(z.sigma_theta_rad, old_form.sigma_theta_rad);
  EXPECT_EQ(z.sigma_theta_dot_rad_s, old_form.sigma_theta_dot_rad_s);
}

TEST(PairMeasurement, TleSatelliteAgainstGpsReference) {
  const double a = 6878137.0;
  const double n = std::sqrt(astro::constants::kMuEarth / (a * a * a));
  const OdNoiseModel gps{10.0, 10.0, 10.0, 0.01, 0.0};
  const OdNoiseModel tle{200.0, 1000.0, 200.0, 1.0, 30.0};
  const PairMeasurement z = measurement_from_od_noise(0.0, 0.0, tle, gps, a);
  // The TLE's along-track sigma (one orbit: its velocity follows its position); the GPS fix's mean angle adds its
  // radial velocity's 2 sigma_v / n (mean_angle_sigma_m).
  EXPECT_NEAR(z.sigma_theta_rad, std::hypot(1000.0, std::hypot(10.0, 2.0 * 0.01 / n)) / a, 1e-15);
  // The TLE's rate from its sigma_a; the GPS fix's from the a its radial position and velocity imply (vis-viva:
  // 2 sigma_r and 2 sigma_v / n), both through Kepler's third law, 1.5 n sigma_a / a.
  EXPECT_NEAR(z.sigma_theta_dot_rad_s, std::hypot(1.5 * n * 30.0 / a, 1.5 * n * std::hypot(2.0 * 10.0, 2.0 * 0.01 / n) / a),
              1e-18);
  // Symmetric, and the TLE's theta is ~35 x worse than a GPS pair's (20.9 m each) while its rate is comparable.
  const PairMeasurement swapped = measurement_from_od_noise(0.0, 0.0, gps, tle, a);
  EXPECT_DOUBLE_EQ(swapped.sigma_theta_rad, z.sigma_theta_rad);
  const PairMeasurement both_gps = measurement_from_od_noise(0.0, 0.0, gps, gps, a);
  EXPECT_GT(z.sigma_theta_rad / both_gps.sigma_theta_rad, 30.0);
  EXPECT_LT(z.sigma_theta_dot_rad_s / both_gps.sigma_theta_dot_rad_s, 3.0);
}
