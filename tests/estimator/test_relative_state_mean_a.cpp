// The relative-state estimator's averaged mean a on a numerically propagated track under EGM96's zonal field
// J2..J8 evaluated in ITRF (astro/propagation, RKF7(8) at 1e-13; no drag). Reference: under an axisymmetric field the mean
// semi-major axis is constant (Brouwer 1959), so the fitted mean a must not depend on where along the track the
// fit starts, and its fitted rate must vanish. The span is deliberately short and not a whole number of orbits
// (3 h, about two revolutions), where a per-sample mean a with short-period terms left in it (the first-order
// Brouwer fixed point: a 35 m J2^2 ripple plus J3's 64 m once-per-orbit term at 400 km) does not average out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/gravity/egm96.hpp"
#include "astro/gravity/spherical_harmonic_gravity.hpp"
#include "astro/propagation/propagator.hpp"
#include "estimator/relative_state_estimator.hpp"

using namespace dragfleet;
using namespace dragfleet::estimator;

namespace {

class ZonalSource : public TrajectorySource {
 public:
  std::vector<astro::CartesianState> propagate(const std::string&, const astro::CartesianState& initial,
                                               const std::vector<astro::Epoch>& epochs) const override {
    astro::PropagatorOptions o;
    o.method = astro::IntegrationMethod::kRungeKuttaFehlberg78;
    o.rel_tolerance = 1e-13;
    o.abs_tolerance = 1e-9;
    o.max_step_s = 60.0;
    const astro::TrajectoryResult t = astro::propagate_to(force_, initial, epochs, o);
    if (!t.summary.ok()) throw Error(t.summary.message);
    return t.states;
  }

 private:
  // EGM96's zonal terms evaluated in ITRF (axisymmetric about the Earth's pole, as the estimator's mean a assumes);
  // the ZonalGravity model is symmetric about the GCRF z axis instead, 0.1 deg away.
  astro::ForceModel force_{std::make_shared<astro::SphericalHarmonicGravity>(astro::egm96(), 8, 0)};
};

}  // namespace

TEST(RelativeStateMeanA, FittedMeanAIsTheSameWhereverTheShortFitStarts) {
  astro::MeanKeplerian m0;
  m0.epoch = astro::Epoch::from_utc(2016, 6, 22);
  m0.a_m = astro::constants::kEarthRadius + 400e3;
  m0.e = 1e-3;
  m0.i_rad = 97.0 * astro::constants::kDegToRad;
  m0.raan_rad = 0.3;
  const astro::CartesianState od = astro::mean_to_cartesian(m0);
  const ZonalSource source;
  for (const double span_h : {3.0, 24.0}) {  // 24 h: the default span
    RelativeStateOptions fit;
    fit.fit_span_s = span_h * 3600.0;
    fit.sample_step_s = 60.0;
    double first = 0.0, worst_diff = 0.0, worst_rate = 0.0;
    for (int k = 0; k < 8; ++k) {  // cycle epochs 0, 20, ..., 140 min after the OD: every phase of the orbit
      const RelativeStateEstimate est = estimate_relative_state({{"sat", od}}, od.epoch + 1200.0 * k, source, fit);
      const SatelliteRelativeState& s = est.satellites.at(0);
      if (k == 0) first = s.mean_a_m;
      worst_diff = std::max(worst_diff, std::abs(s.mean_a_m - first));
      worst_rate = std::max(worst_rate, std::abs(s.mean_a_rate_m_s));
    }
    std::printf("[figure] %.0f h fits started at 8 phases of a J2..J8 track: fitted mean a within %.4f m of the "
                "first, |rate| <= %.3f m/day\n", span_h, worst_diff, worst_rate * 86400.0);
    EXPECT_LT(worst_diff, 0.05) << span_h << " h";
    EXPECT_LT(worst_rate * 86400.0, 0.1) << span_h << " h";  // < 0.1 m/day of spurious decay
  }
}
