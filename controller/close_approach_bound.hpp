#pragma once
// A cheap lower bound on how close two fleet members can come over a span, from their states at its start: the
// plan's close-approach screening (controller/plan_screening.hpp) propagates only the satellites of the pairs this
// cannot prove to stay far beyond the threshold (issue 21: the screening was 21.5 % of a simulated cycle, and in
// most cycles of a spread-out fleet no pair is anywhere near 1 km).
//
// The bound, for near-circular, nearly coplanar orbits (the members of one launch): the distance of two position
// vectors r_i, r_j at angle phi is d = sqrt((r_i - r_j)^2 + 4 r_i r_j sin^2(phi/2)) >= 2 r_low sin(phi/2)
// (r_low: a lower bound of both radii). The angle phi is at least the in-plane angle of r_j seen in satellite i's
// orbit plane minus the angle gamma between the two planes (a rotation of a plane by gamma moves its points by at
// most gamma). The in-plane angle starts at phi_0 (exact, from the two states) and drifts at the difference of the
// mean motions dn_0 = n_j - n_i (Brouwer mean a, astro/elements/brouwer_lyddane.hpp), so over [0, T]
//   phi(t) >= dist(phi_0 + dn_0 t, 2 pi Z) - [ 2 (eps_i + eps_j)         osculating minus uniform angular motion
//                                            + (3/2) (n/a) 2 da T        error of the mean a (da per satellite)
//                                            + 0.01 |dn_0| T             J2 secular part of the drift of u
//                                            + (1/2) max(N_i, N_j) T^2   drag (both decay: the difference of the
//                                                                         two n-dot is at most the larger one)
//                                            + gamma ]
// with eps = 2 e + 3e-3 rad per satellite (the equation of centre, nu - M = 2 e sin M + O(e^2); the J2
// short-period terms of the argument of latitude, of order (J2/4)(R/p)^2 |7 cos^2 i - 1| <= 1.4e-3 rad (Kozai
// 1959, first order), doubled), da = 200 m (J3 and the 10x10 field's tesseral terms that Brouwer's J2 theory
// leaves in the mean a are a few tens of metres at LEO) and N = (3/2) (n/a) adot_max,
// adot_max = 1.2 rho_max sqrt(mu a) / B_min (the decay of a circular orbit, da/dt = -rho sqrt(mu a) / B, King-Hele
// "Satellite Orbits in an Atmosphere" 1987 Ch. 4; 1.2 for the wind of the rotating atmosphere, |v_rel|^2 |v| up
// to 1.15 v^3), rho_max the controller's own density sampled on 12 points of the orbit at radius a (1 - e) - 10 km
// every 3 h of the span (NRLMSISE-00's Ap is 3-hourly), taken 3 times over (between the samples, and the decay).
// The pieces are each a generous margin; the bound as a whole is checked against the exact screening (propagated
// pair minima) in tests/controller/test_close_approach_bound.cpp.
//
// Satellites the bound does not hold for get no bound (every pair with them is screened in full): eccentricity
// above 0.01, perigee below 300 km (their propagation may stop at re-entry, which the screening must report), a
// state at another epoch than the first satellite's; pairs whose planes are more than 0.02 rad apart.
//
// Pure: values in, values out (the atmosphere is a model, evaluated).
#include <memory>
#include <string>
#include <vector>

#include "astro/atmosphere/atmosphere.hpp"
#include "astro/elements/orbit_state.hpp"

namespace dragfleet::controller {

struct ApproachBoundSatellite {
  std::string id;
  astro::CartesianState state;     //!< at the span's start (the OD the screening propagates from)
  double min_bc_kg_m2 = 0.0;       //!< the most-drag ballistic coefficient it may fly
};

/// Lower bounds [m] of the distance of each pair (i < j, row-major i * n + j) over [state epoch, to]; 0 where no
/// bound holds (see the header comment).
std::vector<double> pair_distance_lower_bounds(const std::vector<ApproachBoundSatellite>& satellites,
                                               const astro::Atmosphere& atmosphere, const astro::Epoch& to);

}  // namespace dragfleet::controller
