#pragma once
// What the simulator's sky does that the controller does not know (Foster et al., "Results"): true ballistic
// coefficients with per-satellite scatter and an authority shortfall against the nominal ones (Fig. 12: up to
// 50 %), a slow periodic density fluctuation (their BCs fluctuated with ~26 days, the solar synodic period), and OD
// errors. All draws come from a seeded generator passed in.
#include <memory>
#include <random>

#include "astro/atmosphere/atmosphere.hpp"
#include "astro/elements/orbit_state.hpp"
#include "astro/forces/ballistic_drag_force.hpp"

namespace dragfleet::sim {

struct TruthMismatch {
  /// True differential authority (1/BC_H - 1/BC_L) as a fraction of the nominal one (0.5 = Planet's 50 % less).
  double authority_factor = 1.0;
  double bc_scatter = 0.0;                      //!< relative 1-sigma scatter of each satellite's true BC_L and BC_H
  double density_fluctuation_amplitude = 0.0;   //!< relative amplitude of the unmodelled density variation
  double density_fluctuation_period_s = 26.0 * 86400.0;  //!< [s]
  void validate() const;
};

/// True per-mode ballistic coefficients of one satellite from its nominal ones. The "neither" attitude (imaging,
/// downlink) takes the harmonic mean of the true low and high values.
astro::ModeBallisticCoefficients draw_true_ballistics(double nominal_bc_low_kg_m2, double nominal_bc_high_kg_m2,
                                                      const TruthMismatch& mismatch, std::mt19937_64& rng);

/// An atmosphere whose density is the base model's times (1 + A sin(2 pi (t - t0)/P + phase)).
class FluctuatingAtmosphere final : public astro::Atmosphere {
 public:
  FluctuatingAtmosphere(std::shared_ptr<const astro::Atmosphere> base, double amplitude, double period_s,
                        double phase_rad, astro::Epoch t0);
  astro::AtmosphereSample sample(const astro::Epoch& epoch, const astro::Vec3& r_eci_m) const override;
  double density(const astro::Epoch& epoch, const astro::Vec3& r_eci_m) const override;
  double factor(const astro::Epoch& epoch) const;

 private:
  std::shared_ptr<const astro::Atmosphere> base_;
  double amplitude_, period_s_, phase_rad_;
  astro::Epoch t0_;
};

/// OD product: the true state plus Gaussian errors (1-sigma per axis).
astro::CartesianState noisy_od(const astro::CartesianState& truth, double position_sigma_m, double velocity_sigma_m_s,
                               std::mt19937_64& rng);

/// The error of a state SGP4 gives from a public element set near its epoch (estimator/od_noise_model.hpp cites
/// the figures): an orbit's error, not white noise per axis. In Hill's frame of the true orbit (x radial, y along,
/// z cross), with independent draws: the semi-major-axis error da, the radial oscillation c1 = A cos(alpha),
/// c2 = A sin(alpha) ~ N(0, radial_m) (an eccentricity error), the along-track offset y0 ~ N(0, along_track_m) (a
/// phase error), the cross-track oscillation d1, d2 ~ N(0, cross_track_m) (inclination/node):
///   x = da + c1, y = y0 - 2 c2, z = d1;  x' = -n c2, y' = -1.5 n da - 2 n c1, z' = -n d2 (Clohessy-Wiltshire),
/// inertial velocity error = rotating one + (n N) x (x R + y T), so the state's semi-major axis is off by da alone
/// (2 x + 2 dv_T / n = da) however large the along-track error.
struct TleLikeError {
  double radial_m = 200.0;
  double along_track_m = 1000.0;
  double cross_track_m = 200.0;
  double semi_major_axis_m = 30.0;
  void validate() const;
};

astro::CartesianState tle_like_od(const astro::CartesianState& truth, const TleLikeError& error, std::mt19937_64& rng);

}  // namespace dragfleet::sim
