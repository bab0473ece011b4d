#pragma once
// The initialised state of SGP4/SDP4 (the "elsetrec" of AIAA 2006-6753's code): the coefficients sgp4init
// computes once from the mean elements, in canonical units (Earth radii, minutes, radians). Internal to
// astro/sgp4: users hold an Sgp4Propagator.
#include "astro/sgp4/sgp4_gravity_model.hpp"

namespace dragfleet::astro::sgp4 {

/// 'i' (improved, the default of the paper's code) or 'a' (the AFSPC operational code's choices: its GMST
/// formula and its quadrant handling of the node in the Lyddane branch of dpper).
enum class OpsMode { kImproved, kAfspc };

namespace detail {

/// Lunar-solar periodic coefficients from dscom, applied by dpper (the "e3 .. zmos" of the paper's code; its
/// peo .. plo, the periodics at epoch, stay zero in the paper's code - dpper's init call sets nothing - so they
/// are not kept).
struct LunarSolarPeriodics {
  double e3 = 0, ee2 = 0;
  double se2 = 0, se3 = 0, sgh2 = 0, sgh3 = 0, sgh4 = 0, sh2 = 0, sh3 = 0, si2 = 0, si3 = 0, sl2 = 0, sl3 = 0,
         sl4 = 0;
  double xgh2 = 0, xgh3 = 0, xgh4 = 0, xh2 = 0, xh3 = 0, xi2 = 0, xi3 = 0, xl2 = 0, xl3 = 0, xl4 = 0;
  double zmol = 0, zmos = 0;
};

/// Secular lunar-solar rates and the geopotential resonance terms from dsinit, used by dspace.
struct DeepSpaceSecular {
  int irez = 0;  //!< 0 none, 1 synchronous (24 h), 2 half-day (12 h, e >= 0.5)
  double d2201 = 0, d2211 = 0, d3210 = 0, d3222 = 0, d4410 = 0, d4422 = 0, d5220 = 0, d5232 = 0, d5421 = 0,
         d5433 = 0;
  double dedt = 0, didt = 0, dmdt = 0, dnodt = 0, domdt = 0;
  double del1 = 0, del2 = 0, del3 = 0;
  double xfact = 0, xlamo = 0;
};

struct Sgp4Record {
  GravityConstants k;
  OpsMode opsmode = OpsMode::kImproved;

  // Mean elements at epoch (rad, rad/min).
  double ecco = 0, inclo = 0, nodeo = 0, argpo = 0, mo = 0, no_kozai = 0, no_unkozai = 0, bstar = 0;
  double epoch_days_1950 = 0;  //!< [d] epoch in days since 1950 Jan 0.0 UTC
  double gsto = 0;             //!< [rad] Greenwich sidereal angle at epoch

  bool deep_space = false;  //!< method 'd' (period >= 225 min)
  bool isimp = false;       //!< simplified drag (perigee < 220 km, and every deep-space orbit)
  double perigee_radius_er = 0;  //!< [earth radii] a (1 - e) at epoch

  // Near-earth coefficients.
  double aycof = 0, con41 = 0, cc1 = 0, cc4 = 0, cc5 = 0, d2 = 0, d3 = 0, d4 = 0, delmo = 0, eta = 0;
  double argpdot = 0, omgcof = 0, sinmao = 0, t2cof = 0, t3cof = 0, t4cof = 0, t5cof = 0;
  double x1mth2 = 0, x7thm1 = 0, mdot = 0, nodedot = 0, xlcof = 0, xmcof = 0, nodecf = 0;

  LunarSolarPeriodics lunar_solar;
  DeepSpaceSecular secular;
};

}  // namespace detail
}  // namespace dragfleet::astro::sgp4
