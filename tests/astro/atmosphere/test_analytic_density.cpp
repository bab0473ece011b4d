// Traub's analytic density model (Traub, Fasoulas, Herdrich, Sec. 3.1.1, Eq. 28) and its least-squares fit
// (Eq. 29). References: Eq. 28 in closed form; the model's own output as synthetic reference data (the fit must
// give the generating coefficients back); Vallado Table 8-4 (ExponentialAtmosphere) for the scale height a fit to
// an exponential atmosphere must find; Traub Table 1 for the chief orbit (a = 6678.137 km, e = 0.001, i = 98 deg,
// Omega = 10 deg, omega = 30 deg, epoch 2016-10-22 00:00 UTC).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "astro/atmosphere/analytic_density.hpp"
#include "astro/atmosphere/exponential_atmosphere.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

using dragfleet::InvalidArgument;
using dragfleet::NumericalError;
using dragfleet::astro::AnalyticDensityCoefficients;
using dragfleet::astro::AnalyticDensityFit;
using dragfleet::astro::AnalyticDensityFitStatus;
using dragfleet::astro::AnalyticDensityModel;
using dragfleet::astro::Atmosphere;
using dragfleet::astro::AtmosphereSample;
using dragfleet::astro::DensitySample;
using dragfleet::astro::Epoch;
using dragfleet::astro::ExponentialAtmosphere;
using dragfleet::astro::fit_analytic_density;
using dragfleet::astro::Keplerian;
using dragfleet::astro::sample_density_along_orbit;
using dragfleet::astro::Vec3;
namespace constants = dragfleet::astro::constants;

namespace {

constexpr double kDeg = constants::kDegToRad;

Keplerian traub_chief() {
  Keplerian k;
  k.epoch = Epoch::from_utc(2016, 10, 22);
  k.a_m = 6678.137e3;
  k.e = 0.001;
  k.i_rad = 98.0 * kDeg;
  k.raan_rad = 10.0 * kDeg;
  k.argp_rad = 30.0 * kDeg;
  k.M_rad = 60.0 * kDeg;  // Table 1 gives theta = 60 deg; the start point on the orbit does not matter here
  return k;
}

// An "atmosphere" that returns Eq. 28 itself for an orbit plane (raan, i): u is recovered from the position by
// the same in-plane geometry, so the fit sees exactly the model's values.
class Eq28Atmosphere : public Atmosphere {
 public:
  Eq28Atmosphere(AnalyticDensityCoefficients c, double raan, double i) : c_(c), raan_(raan), i_(i) {}
  AtmosphereSample sample(const Epoch& epoch, const Vec3& r) const override {
    AtmosphereSample s;
    s.density_kg_m3 = density(epoch, r);
    return s;
  }
  double density(const Epoch&, const Vec3& r) const override {
    const Vec3 n(std::cos(raan_), std::sin(raan_), 0.0);
    const Vec3 m(-std::cos(i_) * std::sin(raan_), std::cos(i_) * std::cos(raan_), std::sin(i_));
    const double u = std::atan2(r.dot(m), r.dot(n));
    return AnalyticDensityModel{}.density(c_, u, r.norm(), i_);
  }

 private:
  AnalyticDensityCoefficients c_;
  double raan_, i_;
};

}  // namespace

TEST(AnalyticDensityModel, Eq28ClosedForm) {
  const AnalyticDensityModel model;
  const AnalyticDensityCoefficients c{1e-8, 0.25, 1.0, -50e3};
  // Equatorial orbit (i = 0): the exponent is (r - R_e) / D.
  const double r = constants::kWgs84A + 300e3;
  EXPECT_NEAR(model.density(c, 1.0, r, 0.0) / (1e-8 * 1.25 * std::exp(-6.0)), 1.0, 1e-14);
  // Polar orbit over the pole (i = u = 90 deg): R_e sqrt(1 - e^2) = b, the polar radius.
  const double b = constants::kWgs84A * (1.0 - constants::kWgs84F);
  const double rp = b + 300e3;
  const double expected = 1e-8 * (1.0 + 0.25 * std::cos(90.0 * kDeg - 1.0)) * std::exp(-6.0);
  EXPECT_NEAR(model.density(c, 90.0 * kDeg, rp, 90.0 * kDeg) / expected, 1.0, 1e-12);
  EXPECT_NEAR(model.altitude(90.0 * kDeg, rp, 90.0 * kDeg), 300e3, 1e-7);
  // Both overloads agree.
  EXPECT_EQ(model.density(c, 0.3, r, 1.7), model.density(c.A_kg_m3, c.B, c.C_rad, c.D_m, 0.3, r, 1.7));
}

TEST(AnalyticDensityModel, DifferentiatesWithAnAutomaticDifferentiationScalar) {
  // Eigen's forward-mode AutoDiffScalar through the template: d rho / d r = rho / D and
  // d rho / d u against a central difference.
  using AD = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  const AnalyticDensityModel model;
  const AnalyticDensityCoefficients c{1e-8, 0.25, 1.0, -50e3};
  const double u0 = 0.7, r0 = constants::kWgs84A + 300e3, i0 = 98.0 * kDeg;
  const AD u(u0, 2, 0), r(r0, 2, 1), i(i0);
  const AD rho = model.density(c, u, r, i);
  const double rho0 = model.density(c, u0, r0, i0);
  EXPECT_NEAR(rho.value() / rho0, 1.0, 1e-15);
  EXPECT_NEAR(rho.derivatives()[1] / (rho0 / c.D_m), 1.0, 1e-12);
  // Closed form: d rho / d u = rho (-B sin(u - C) / (1 + B cos(u - C)) + (dh/du) / D),
  // dh/du = R_e e^2 sin^2(i) sin(u) cos(u) / sqrt(1 - e^2 sin^2(i) sin^2(u)).
  const double e2 = model.earth_eccentricity_sq, si = std::sin(i0);
  const double dh_du = model.equatorial_radius_m * e2 * si * si * std::sin(u0) * std::cos(u0) /
                       std::sqrt(1.0 - e2 * si * si * std::sin(u0) * std::sin(u0));
  const double drho_du = rho0 * (-c.B * std::sin(u0 - c.C_rad) / (1.0 + c.B * std::cos(u0 - c.C_rad)) + dh_du / c.D_m);
  EXPECT_NEAR(rho.derivatives()[0] / drho_du, 1.0, 1e-12);
  // The all-templated overload with AD coefficients: d rho / d A = rho / A.
  const AD A(c.A_kg_m3, 1, 0);
  const auto rho_a = model.density(A, AD(c.B), AD(c.C_rad), AD(c.D_m), AD(u0), AD(r0), AD(i0));
  EXPECT_NEAR(rho_a.derivatives()[0] / (rho0 / c.A_kg_m3), 1.0, 1e-14);
}

TEST(AnalyticDensityFit, RecoversTheGeneratingCoefficients) {
  // Synthetic reference: Eq. 28 itself along Traub's chief orbit, 300 km, D = -50 km, bulge 30 % peaking at
  // u = 2 rad. The fit starts from its own linearised guess.
  const Keplerian chief = traub_chief();
  const AnalyticDensityCoefficients truth{2.4e-11 * std::exp(300.0 / 50.0), 0.3, 2.0, -50e3};
  const Eq28Atmosphere atm(truth, chief.raan_rad, chief.i_rad);
  const std::vector<DensitySample> samples = sample_density_along_orbit(atm, chief, 200);
  const AnalyticDensityFit fit = fit_analytic_density(samples);
  EXPECT_EQ(fit.status, AnalyticDensityFitStatus::kConverged) << fit.message;
  EXPECT_NEAR(fit.coefficients.A_kg_m3 / truth.A_kg_m3, 1.0, 1e-8);
  EXPECT_NEAR(fit.coefficients.B / truth.B, 1.0, 1e-8);
  EXPECT_NEAR(fit.coefficients.C_rad / truth.C_rad, 1.0, 1e-8);
  EXPECT_NEAR(fit.coefficients.D_m / truth.D_m, 1.0, 1e-8);
  EXPECT_LT(fit.relative_rms, 1e-12);
  RecordProperty("iterations", fit.iterations);
}

TEST(AnalyticDensityFit, RecoversCoefficientsOnAnEquatorialEccentricOrbit) {
  // No oblateness term when i = 0: the altitude varies through e only (a e = 66.8 km with e = 0.01).
  Keplerian chief = traub_chief();
  chief.i_rad = 0.0;
  chief.e = 0.01;
  const AnalyticDensityCoefficients truth{5e-9, 0.45, 5.5, -62e3};
  const Eq28Atmosphere atm(truth, chief.raan_rad, chief.i_rad);
  const AnalyticDensityFit fit = fit_analytic_density(sample_density_along_orbit(atm, chief, 120));
  EXPECT_EQ(fit.status, AnalyticDensityFitStatus::kConverged);
  EXPECT_NEAR(fit.coefficients.A_kg_m3 / truth.A_kg_m3, 1.0, 1e-8);
  EXPECT_NEAR(fit.coefficients.B / truth.B, 1.0, 1e-8);
  EXPECT_NEAR(fit.coefficients.C_rad / truth.C_rad, 1.0, 1e-8);
  EXPECT_NEAR(fit.coefficients.D_m / truth.D_m, 1.0, 1e-8);
}

TEST(AnalyticDensityFit, ExponentialAtmosphereAlongTraubsChiefOrbit) {
  // Vallado Table 8-4 along the 300 km chief of Traub Table 1 (radius a (1 -/+ e) = a -/+ 6.7 km; geodetic
  // altitude about 293..328 km), across the 300 km band base: Eq. 28 cannot follow the kink in the scale height
  // (45.546 km below, 53.628 km above) nor exactly the geodetic altitude, so a residual remains; it is the figure
  // reported. Measured: RMS 8.78e-14 kg/m^3, relative RMS 4.34e-3, max relative error 9.07e-3, D = -52.32 km.
  const ExponentialAtmosphere atm;
  const std::vector<DensitySample> samples = sample_density_along_orbit(atm, traub_chief(), 360);
  const AnalyticDensityFit fit = fit_analytic_density(samples);
  EXPECT_EQ(fit.status, AnalyticDensityFitStatus::kConverged) << fit.message;
  RecordProperty("relative_rms", std::to_string(fit.relative_rms));
  RecordProperty("rms_kg_m3", std::to_string(fit.rms_kg_m3));
  RecordProperty("max_relative_error", std::to_string(fit.max_relative_error));
  RecordProperty("D_m", std::to_string(fit.coefficients.D_m));
  EXPECT_LT(fit.relative_rms, 4.5e-3);
  EXPECT_LT(fit.max_relative_error, 9.5e-3);
  EXPECT_GT(fit.coefficients.D_m, -53.628e3);
  EXPECT_LT(fit.coefficients.D_m, -45.546e3);
  // The result is a minimum of Eq. 29: a small change of any coefficient does not lower the MSE.
  auto mse = [&](const AnalyticDensityCoefficients& c) {
    double sq = 0.0;
    for (const auto& s : samples) {
      const double d = AnalyticDensityModel{}.density(c, s.u_rad, s.r_m, s.i_rad) - s.density_kg_m3;
      sq += d * d;
    }
    return sq / samples.size();
  };
  for (int k = 0; k < 4; ++k) {
    for (double sign : {-1.0, 1.0}) {
      AnalyticDensityCoefficients c = fit.coefficients;
      double* v[4] = {&c.A_kg_m3, &c.B, &c.C_rad, &c.D_m};
      *v[k] += sign * (k == 1 ? 1e-4 : k == 2 ? 1e-2 : 1e-5 * std::abs(*v[k]));
      EXPECT_GE(mse(c), fit.mse_kg2_m6 * (1.0 - 1e-12)) << "coefficient " << k << " sign " << sign;
    }
  }
  // MSE of Eq. 29 recomputed from the samples.
  double sum = 0.0;
  for (const auto& s : samples) {
    const double d = AnalyticDensityModel{}.density(fit.coefficients, s.u_rad, s.r_m, s.i_rad) - s.density_kg_m3;
    sum += d * d;
  }
  EXPECT_NEAR(fit.mse_kg2_m6 / (sum / samples.size()), 1.0, 1e-12);
}

TEST(AnalyticDensityFit, SingleBandCircularOrbitFindsTheScaleHeight) {
  // Circular orbit 310 km above the equator radius, i = 98 deg: geodetic altitude 310..331 km, all in the
  // 300 km band (H = 53.628 km). Eq. 28 with D = -H reproduces the band up to its first-order ellipsoid radius,
  // so the fit finds D = -H to better than 0.1 % and no bulge. Measured: relative RMS 2.15e-4 (the second-order
  // ellipsoid term, a f^2 ~ 70 m of altitude at most), D = -53605 m. Eq. 28 takes the orbit's inclination on the
  // GCRF equator; the atmosphere's ellipsoid is on the true equator of date (ITRF), ~1.6e-3 rad away at this epoch:
  // up to 21 km x 1.6e-3 = 34 m of altitude, relative RMS measured 4.9e-4.
  Keplerian chief = traub_chief();
  chief.a_m = constants::kWgs84A + 310e3;
  chief.e = 0.0;
  const AnalyticDensityFit fit = fit_analytic_density(sample_density_along_orbit(ExponentialAtmosphere(), chief, 180));
  EXPECT_NEAR(fit.coefficients.D_m / -53.628e3, 1.0, 1e-3);
  EXPECT_LT(fit.coefficients.B, 1e-3);
  EXPECT_LT(fit.relative_rms, 6.0e-4);
}

TEST(SampleDensityAlongOrbit, EquallySpacedOverOnePeriod) {
  const Keplerian chief = traub_chief();
  const ExponentialAtmosphere atm;
  const auto samples = sample_density_along_orbit(atm, chief, 90);
  ASSERT_EQ(samples.size(), 90u);
  const double period = constants::kTwoPi * std::sqrt(std::pow(chief.a_m, 3) / chief.mu_m3_s2);
  EXPECT_EQ(samples[0].t_s, 0.0);
  EXPECT_NEAR(samples[89].t_s, period * 89.0 / 90.0, 1e-9);
  // First sample: u = omega + nu(M = 60 deg, e = 0.001); nu - M = 2 e sin M to first order.
  const double nu0 = 60.0 * kDeg + 2.0 * 0.001 * std::sin(60.0 * kDeg) + 1.25 * 0.001 * 0.001 * std::sin(120.0 * kDeg);
  EXPECT_NEAR(samples[0].u_rad, 30.0 * kDeg + nu0, 1e-8);
  for (const auto& s : samples) {
    EXPECT_EQ(s.i_rad, chief.i_rad);
    EXPECT_GE(s.u_rad, 0.0);
    EXPECT_LT(s.u_rad, constants::kTwoPi);
    EXPECT_GT(s.r_m, chief.a_m * (1 - chief.e) - 1e-3);
    EXPECT_LT(s.r_m, chief.a_m * (1 + chief.e) + 1e-3);
  }
  EXPECT_THROW(sample_density_along_orbit(atm, chief, 0), InvalidArgument);
}

TEST(AnalyticDensityFit, RejectsUndeterminedOrInvalidInput) {
  std::vector<DensitySample> s(3, DensitySample{0.0, 0.0, 6.7e6, 0.0, 1e-11});
  EXPECT_THROW(fit_analytic_density(s), InvalidArgument);  // fewer than 4
  // Equatorial circular orbit: constant altitude, D undetermined.
  std::vector<DensitySample> flat;
  for (int k = 0; k < 10; ++k) flat.push_back({0.0, 0.6 * k, 6.7e6, 0.0, 1e-11 * (1 + 0.1 * std::cos(0.6 * k))});
  EXPECT_THROW(fit_analytic_density(flat), InvalidArgument);
  // All samples at one u: B and C not separable.
  std::vector<DensitySample> one_u;
  for (int k = 0; k < 10; ++k) one_u.push_back({0.0, 0.5, 6.7e6 + 1e3 * k, 0.0, 1e-11 * std::exp(-k / 50.0)});
  EXPECT_THROW(fit_analytic_density(one_u), NumericalError);
  // Non-positive density.
  std::vector<DensitySample> bad = one_u;
  bad[3].density_kg_m3 = 0.0;
  EXPECT_THROW(fit_analytic_density(bad), InvalidArgument);
}
