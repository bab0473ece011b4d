#pragma once
// SDP4, the deep-space part of SGP4 (orbits with a period >= 225 min), after Vallado, Crawford, Hujsak & Kelso,
// "Revisiting Spacetrack Report #3", AIAA 2006-6753, Sec. "Deep space" and Hujsak, Spacetrack Report #6 (1979):
//   dscom  - the lunar and solar perturbation coefficients at epoch (Sun and Moon on their mean orbits),
//   dpper  - the long-period lunar-solar periodics, with Lyddane's modification below 0.2 rad inclination,
//   dsinit - the secular lunar-solar rates and the 12-h / 24-h geopotential resonance terms,
//   dspace - the secular update and the resonance integration (Euler-Maclaurin, 720-min steps).
// Canonical units: Earth radii, minutes, radians.
#include "astro/sgp4/sgp4_record.hpp"

namespace dragfleet::astro::sgp4::detail {

/// What dscom computes: the shared angle terms, the solar (ss*, sz*) and lunar (s*, z*) coefficients that dsinit
/// turns into secular rates, and the periodic coefficients dpper applies.
struct DeepSpaceCommon {
  double sinim = 0, cosim = 0, emsq = 0;
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0;
  double ss1 = 0, ss2 = 0, ss3 = 0, ss4 = 0, ss5 = 0;
  double z1 = 0, z3 = 0, z11 = 0, z13 = 0, z21 = 0, z23 = 0, z31 = 0, z33 = 0;
  double sz1 = 0, sz3 = 0, sz11 = 0, sz13 = 0, sz21 = 0, sz23 = 0, sz31 = 0, sz33 = 0;
  LunarSolarPeriodics periodics;
};

/// dscom at time tc [min] after epoch (sgp4init calls it at tc = 0).
DeepSpaceCommon dscom(double epoch_days_1950, double ep, double argpp, double tc, double inclp, double nodep,
                      double np);

/// The elements the periodics act on: e, i, node, argument of perigee, mean anomaly.
struct PeriodicElements {
  double ep = 0, inclp = 0, nodep = 0, argpp = 0, mp = 0;
};

/// dpper at t [min] after epoch (the paper's init = 'n' call; its init = 'y' call at epoch changes nothing).
void dpper(const LunarSolarPeriodics& c, double t, OpsMode opsmode, PeriodicElements& el);

/// dsinit at epoch: the secular rates and resonance terms. `rec` must hold the mean elements, gsto and the
/// near-earth secular rates (mdot, nodedot, argpdot); xpidot = argpdot + nodedot.
DeepSpaceSecular dsinit(const Sgp4Record& rec, const DeepSpaceCommon& common, double eccsq, double xpidot);

/// The mean elements dspace updates.
struct SecularElements {
  double em = 0, argpm = 0, inclm = 0, mm = 0, nodem = 0, nm = 0;
};

/// dspace at t [min]: secular lunar-solar drift and the resonance integration, always from epoch (the result
/// does not depend on earlier calls).
void dspace(const Sgp4Record& rec, double t, SecularElements& el);

}  // namespace dragfleet::astro::sgp4::detail
