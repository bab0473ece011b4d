// Ground-station contacts (controller/contact_predictor.hpp) against answers found without the predictor:
// - closed form: a circular orbit in the equator of the terrestrial intermediate frame (TIRS) moving at a constant
//   rate w relative to the Earth, over a station on the equator (where the WGS-84 normal is radial and the
//   geocentric radius is the semi-major axis a_E): visible while the central angle is below
//   lambda = acos(a_E cos(e) / r) - e (e the mask), so rise and set are at (-/+lambda - lambda_0) / w;
// - brute force (the acceptance): a 97.4 deg, 500 km orbit propagated (two-body, RKF7(8)) and evaluated
//   every second over a day above KSAT Svalbard (15.41 E, 78.23 N: data/groundstations/ksat.json), the elevation
//   by a separate formula (topocentric SEZ rotation R2(pi/2 - lat) R3(lon), not the predictor's dot product with
//   the normal): every rise and set within 1 s, and at each of them that elevation of the exactly propagated state
//   equals the mask to 1e-3 deg.
#include <gtest/gtest.h>

#include <cmath>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/elements/keplerian_conversion.hpp"
#include "astro/frames/elementary_rotations.hpp"
#include "astro/frames/frames.hpp"
#include "astro/gravity/point_mass_gravity.hpp"
#include "astro/propagation/propagator.hpp"
#include "controller/contact_predictor.hpp"

namespace dragfleet::controller {
namespace {

using astro::constants::kDegToRad;
using astro::constants::kRadToDeg;

const astro::Epoch kT0 = astro::Epoch::from_utc(2016, 6, 22);
constexpr double kEarthA = 6378137.0;  // WGS-84 semi-major axis

TEST(ContactPredictor, EquatorialCircleOverAnEquatorialStationMatchesTheClosedForm) {
  const auto earth = astro::EarthOrientation::without_eop();
  const double r = kEarthA + 500e3, w = 1.0e-3, lambda0 = -0.6;  // rad/s relative to the Earth; start 34 deg west
  SampledTrajectory t{"sat", {}};
  for (double x = 0.0; x <= 3000.0; x += 60.0) {
    const double l = lambda0 + w * x;
    const astro::Vec3 r_tirs(r * std::cos(l), r * std::sin(l), 0.0), v_tirs(-r * w * std::sin(l), r * w * std::cos(l), 0.0);
    const astro::StateTransform m = earth->tirs_to_gcrf(kT0 + x);
    astro::CartesianState s;
    s.epoch = kT0 + x;
    s.r_eci_m = m.position(r_tirs);
    s.v_eci_m_s = m.velocity(r_tirs, v_tirs);
    t.states.push_back(s);
  }
  double worst_s = 0.0;
  for (const double mask_deg : {0.0, 5.0, 10.0}) {
    const double e = mask_deg * kDegToRad;
    const GroundStation station{"equator", 0.0, 0.0, 0.0, e};
    const auto contacts = predict_contacts(t, {station}, *earth);
    ASSERT_EQ(contacts.size(), 1u) << mask_deg;
    const double lambda = std::acos(kEarthA * std::cos(e) / r) - e;
    worst_s = std::max({worst_s, std::abs(contacts[0].rise - kT0 - (-lambda - lambda0) / w),
                        std::abs(contacts[0].set - kT0 - (lambda - lambda0) / w)});
    EXPECT_NEAR(contacts[0].rise - kT0, (-lambda - lambda0) / w, 1e-2) << mask_deg;
    EXPECT_NEAR(contacts[0].set - kT0, (lambda - lambda0) / w, 1e-2) << mask_deg;
    EXPECT_NEAR(contacts[0].max_elevation_rad, 0.5 * astro::constants::kPi, 1e-4);
    EXPECT_NEAR(contacts[0].culmination - kT0, -lambda0 / w, 1.0);
  }
  RecordProperty("worst_time_error_s", std::to_string(worst_s));
}

/// The separate elevation: topocentric south-east-zenith components of the line of sight.
double elevation_sez_rad(const GroundStation& g, const astro::Vec3& r_itrf_m) {
  const astro::Vec3 site = astro::geodetic_to_ecef({g.latitude_rad, g.longitude_rad, g.altitude_m});
  const astro::Vec3 sez =
      astro::rot2(0.5 * astro::constants::kPi - g.latitude_rad) * astro::rot3(g.longitude_rad) * (r_itrf_m - site);
  return std::atan2(sez.z(), std::hypot(sez.x(), sez.y()));
}

TEST(ContactPredictor, SvalbardPassesAgainstElevationEverySecondOfAPropagatedOrbit) {
  const auto earth = astro::EarthOrientation::without_eop();
  astro::Keplerian k;
  k.epoch = kT0;
  k.a_m = kEarthA + 500e3;
  k.e = 0.001;
  k.i_rad = 97.4 * kDegToRad;
  k.raan_rad = 0.3;
  k.argp_rad = 0.0;
  k.M_rad = 0.0;
  const astro::CartesianState x0 = astro::keplerian_to_cartesian(k);
  astro::PropagatorOptions po;
  po.method = astro::IntegrationMethod::kRungeKuttaFehlberg78;
  po.rel_tolerance = 1e-12;
  po.abs_tolerance = 1e-6;
  const astro::Propagator prop(po);
  const astro::ForceModel force(std::make_shared<astro::PointMassGravity>());
  const double span = 86400.0;
  std::vector<astro::Epoch> every_second, every_minute;
  for (double s = 1.0; s <= span; s += 1.0) every_second.push_back(kT0 + s);
  for (double s = 60.0; s <= span; s += 60.0) every_minute.push_back(kT0 + s);
  const auto dense = prop.propagate_to(force, x0, every_second).states;
  SampledTrajectory t{"sat", {x0}};
  for (const auto& s : prop.propagate_to(force, x0, every_minute).states) t.states.push_back(s);
  const GroundStation svalbard{"Svalbard", 78.23 * kDegToRad, 15.41 * kDegToRad, 0.0, 5.0 * kDegToRad};
  const auto contacts = predict_contacts(t, {svalbard}, *earth);
  // Brute force: the seconds at which the separate elevation crosses the mask.
  std::vector<double> rises, sets;
  double prev = elevation_sez_rad(svalbard, astro::eci_to_ecef_position(x0.r_eci_m, kT0, *earth)) - svalbard.min_elevation_rad;
  for (const auto& s : dense) {
    const double m = elevation_sez_rad(svalbard, astro::eci_to_ecef_position(s.r_eci_m, s.epoch, *earth)) -
                     svalbard.min_elevation_rad;
    // The crossing inside the second, by linear interpolation of the two samples.
    const double at = s.epoch - kT0 - m / (m - prev);
    if (prev <= 0.0 && m > 0.0) rises.push_back(at);
    if (prev > 0.0 && m <= 0.0) sets.push_back(at);
    prev = m;
  }
  ASSERT_GE(rises.size(), 10u);  // a polar station sees most of the 15 orbits of a day
  ASSERT_EQ(contacts.size(), rises.size());
  ASSERT_EQ(sets.size() + (contacts.back().set_clipped ? 1 : 0), rises.size());  // a pass may run past the day
  double worst_s = 0.0, worst_deg = 0.0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    worst_s = std::max(worst_s, std::abs(contacts[i].rise - kT0 - rises[i]));
    if (i < sets.size()) worst_s = std::max(worst_s, std::abs(contacts[i].set - kT0 - sets[i]));
    for (const astro::Epoch& at : {contacts[i].rise, contacts[i].set}) {
      if (at == contacts[i].set && contacts[i].set_clipped) continue;
      const astro::CartesianState exact = prop.propagate(force, x0, at).final_state;
      const double el = elevation_sez_rad(svalbard, astro::eci_to_ecef_position(exact.r_eci_m, at, *earth));
      worst_deg = std::max(worst_deg, std::abs(el - svalbard.min_elevation_rad) * kRadToDeg);
    }
  }
  RecordProperty("passes", std::to_string(contacts.size()));
  RecordProperty("worst_time_error_s", std::to_string(worst_s));
  RecordProperty("worst_elevation_error_deg", std::to_string(worst_deg));
  EXPECT_LE(worst_s, 1.0);  // acceptance: within 1 s of the elevation evaluated every second
  EXPECT_LE(worst_deg, 1e-3);
}

TEST(ContactPredictor, RefusesABadStation) {
  SampledTrajectory t{"sat", {astro::CartesianState{}, astro::CartesianState{}}};
  t.states[1].epoch = t.states[0].epoch + 60.0;
  const GroundStation bad{"bad", 2.0, 0.0, 0.0, 0.0};
  EXPECT_THROW((void)predict_contacts(t, {bad}, *astro::EarthOrientation::without_eop()), InvalidArgument);
}

}  // namespace
}  // namespace dragfleet::controller
