#include "astro/sgp4/sgp4_propagator.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/sgp4/sgp4_deep_space.hpp"

namespace dragfleet::astro::sgp4 {

namespace {

using constants::kPi;
using constants::kTwoPi;
using detail::Sgp4Record;

constexpr double kX2o3 = 2.0 / 3.0;
constexpr double kTemp4 = 1.5e-12;  //!< the paper's guard against 1 + cos(i) = 0 (i = 180 deg)
constexpr double kJdOf1950Jan0 = 2433281.5;  //!< 1950 Jan 0.0 UTC

/// Days since 1950 Jan 0.0 UTC, formed as the paper's code forms it: (JD of the day's 0h + fraction of the day)
/// - 2433281.5 in double precision (twoline2rv's jdsatepoch + jdsatepochF). The rounding of that Julian-date sum
/// (up to 2.3e-10 d) is part of the reference output: WIND (23333, e = 0.97, apogee near the Moon's distance)
/// moves by millimetres with it.
double epoch_days_since_1950(const Epoch& epoch) {
  const double mjd = epoch.mjd_utc();
  const double day = std::floor(mjd);
  const double jd0 = day + 2400000.5;
  const double fraction = epoch.seconds_of_day_utc() / 86400.0;
  return (jd0 + fraction) - kJdOf1950Jan0;
}

/// Greenwich mean sidereal time, IAU-82 (Vallado Eq. 3-45), of a UT1 Julian date [rad].
double gstime(double jdut1) {
  const double tut1 = (jdut1 - 2451545.0) / 36525.0;
  double temp = -6.2e-6 * tut1 * tut1 * tut1 + 0.093104 * tut1 * tut1 +
                (876600.0 * 3600.0 + 8640184.812866) * tut1 + 67310.54841;  // [s]
  temp = std::fmod(temp * constants::kDegToRad / 240.0, kTwoPi);  // 360 deg / 86400 s = 1/240 deg/s
  if (temp < 0.0) temp += kTwoPi;
  return temp;
}

/// The AFSPC code's sidereal angle (days since 1970 with the FK5 rate), AIAA 2006-6753 "initl".
double gsto_afspc(double epoch_days_1950) {
  const double ts70 = epoch_days_1950 - 7305.0;
  const double ds70 = std::floor(ts70 + 1.0e-8);
  const double tfrac = ts70 - ds70;
  constexpr double c1 = 1.72027916940703639e-2;
  constexpr double thgr70 = 1.7321343856509374;
  constexpr double fk5r = 5.07551419432269442e-15;
  const double c1p2p = c1 + kTwoPi;
  double gsto = std::fmod(thgr70 + c1 * ds70 + c1p2p * tfrac + ts70 * ts70 * fk5r, kTwoPi);
  if (gsto < 0.0) gsto += kTwoPi;
  return gsto;
}

/// What initl derives from e, i and the Kozai mean motion.
struct InitlResult {
  double ao = 0, con42 = 0, cosio = 0, cosio2 = 0, eccsq = 0, omeosq = 0, posq = 0, rp = 0, rteosq = 0,
         sinio = 0;
};

/// initl: Brouwer's (un-Kozai'd) mean motion from the Kozai one (Spacetrack Report #3 Eq. for a1, delta1, a0,
/// delta0, n0''), the geometric terms, and the sidereal angle at epoch.
InitlResult initl(Sgp4Record& rec) {
  InitlResult o;
  const double j2 = rec.k.j2;
  o.eccsq = rec.ecco * rec.ecco;
  o.omeosq = 1.0 - o.eccsq;
  o.rteosq = std::sqrt(o.omeosq);
  o.cosio = std::cos(rec.inclo);
  o.cosio2 = o.cosio * o.cosio;

  const double ak = std::pow(rec.k.xke / rec.no_kozai, kX2o3);
  const double d1 = 0.75 * j2 * (3.0 * o.cosio2 - 1.0) / (o.rteosq * o.omeosq);
  double del = d1 / (ak * ak);
  const double adel = ak * (1.0 - del * del - del * (1.0 / 3.0 + 134.0 * del * del / 81.0));
  del = d1 / (adel * adel);
  rec.no_unkozai = rec.no_kozai / (1.0 + del);

  o.ao = std::pow(rec.k.xke / rec.no_unkozai, kX2o3);
  o.sinio = std::sin(rec.inclo);
  const double po = o.ao * o.omeosq;
  o.con42 = 1.0 - 5.0 * o.cosio2;
  rec.con41 = -o.con42 - o.cosio2 - o.cosio2;  // 3 cos^2 i - 1
  o.posq = po * po;
  o.rp = o.ao * (1.0 - rec.ecco);

  rec.gsto = rec.opsmode == OpsMode::kAfspc ? gsto_afspc(rec.epoch_days_1950)
                                            : gstime(rec.epoch_days_1950 + kJdOf1950Jan0);
  return o;
}

/// The drag coefficients of the higher-order terms (C1^2 .. C5 powers; Spacetrack Report #3 Eq. for D2..D4 and
/// the t^3 .. t^5 coefficients of the mean longitude), used when the drag is not simplified.
void init_full_drag(Sgp4Record& rec, double ao, double tsi, double sfour) {
  const double cc1sq = rec.cc1 * rec.cc1;
  rec.d2 = 4.0 * ao * tsi * cc1sq;
  const double temp = rec.d2 * tsi * rec.cc1 / 3.0;
  rec.d3 = (17.0 * ao + sfour) * temp;
  rec.d4 = 0.5 * temp * ao * tsi * (221.0 * ao + 31.0 * sfour) * rec.cc1;
  rec.t3cof = rec.d2 + 2.0 * cc1sq;
  rec.t4cof = 0.25 * (3.0 * rec.d3 + rec.cc1 * (12.0 * rec.d2 + 10.0 * cc1sq));
  rec.t5cof = 0.2 * (3.0 * rec.d4 + 12.0 * rec.cc1 * rec.d3 + 6.0 * rec.d2 * rec.d2 +
                     15.0 * cc1sq * (2.0 * rec.d2 + cc1sq));
}

/// sgp4init's near-earth part: the atmospheric density parameters s and q0 (modified below a 156 km perigee),
/// the drag coefficients C1..C5 and the secular rates of M, omega and Omega (Spacetrack Report #3, SGP4).
/// Returns (through the arguments) xpidot and what the full-drag terms need.
void init_near_earth(Sgp4Record& rec, const InitlResult& in, double& xpidot, double& tsi, double& sfour) {
  const GravityConstants& k = rec.k;
  const double ss = 78.0 / k.radius_km + 1.0;
  const double qzms2ttemp = (120.0 - 78.0) / k.radius_km;
  const double qzms2t = qzms2ttemp * qzms2ttemp * qzms2ttemp * qzms2ttemp;

  rec.isimp = in.rp < (220.0 / k.radius_km + 1.0);
  sfour = ss;
  double qzms24 = qzms2t;
  const double perige = (in.rp - 1.0) * k.radius_km;
  if (perige < 156.0) {
    sfour = perige - 78.0;
    if (perige < 98.0) sfour = 20.0;
    const double qzms24temp = (120.0 - sfour) / k.radius_km;
    qzms24 = qzms24temp * qzms24temp * qzms24temp * qzms24temp;
    sfour = sfour / k.radius_km + 1.0;
  }
  const double ao = in.ao, ecco = rec.ecco, n = rec.no_unkozai;
  const double pinvsq = 1.0 / in.posq;
  tsi = 1.0 / (ao - sfour);
  rec.eta = ao * ecco * tsi;
  const double etasq = rec.eta * rec.eta;
  const double eeta = ecco * rec.eta;
  const double psisq = std::fabs(1.0 - etasq);
  const double coef = qzms24 * std::pow(tsi, 4.0);
  const double coef1 = coef / std::pow(psisq, 3.5);
  const double cc2 = coef1 * n *
                     (ao * (1.0 + 1.5 * etasq + eeta * (4.0 + etasq)) +
                      0.375 * k.j2 * tsi / psisq * rec.con41 * (8.0 + 3.0 * etasq * (8.0 + etasq)));
  rec.cc1 = rec.bstar * cc2;
  double cc3 = 0.0;
  if (ecco > 1.0e-4) cc3 = -2.0 * coef * tsi * k.j3oj2 * n * in.sinio / ecco;
  rec.x1mth2 = 1.0 - in.cosio2;
  rec.cc4 = 2.0 * n * coef1 * ao * in.omeosq *
            (rec.eta * (2.0 + 0.5 * etasq) + ecco * (0.5 + 2.0 * etasq) -
             k.j2 * tsi / (ao * psisq) *
                 (-3.0 * rec.con41 * (1.0 - 2.0 * eeta + etasq * (1.5 - 0.5 * eeta)) +
                  0.75 * rec.x1mth2 * (2.0 * etasq - eeta * (1.0 + etasq)) * std::cos(2.0 * rec.argpo)));
  rec.cc5 = 2.0 * coef1 * ao * in.omeosq * (1.0 + 2.75 * (etasq + eeta) + eeta * etasq);

  // Secular rates from J2 (first and second order) and J4.
  const double cosio2 = in.cosio2, cosio4 = cosio2 * cosio2;
  const double temp1 = 1.5 * k.j2 * pinvsq * n;
  const double temp2 = 0.5 * temp1 * k.j2 * pinvsq;
  const double temp3 = -0.46875 * k.j4 * pinvsq * pinvsq * n;
  rec.mdot = n + 0.5 * temp1 * in.rteosq * rec.con41 +
             0.0625 * temp2 * in.rteosq * (13.0 - 78.0 * cosio2 + 137.0 * cosio4);
  rec.argpdot = -0.5 * temp1 * in.con42 + 0.0625 * temp2 * (7.0 - 114.0 * cosio2 + 395.0 * cosio4) +
                temp3 * (3.0 - 36.0 * cosio2 + 49.0 * cosio4);
  const double xhdot1 = -temp1 * in.cosio;
  rec.nodedot = xhdot1 + (0.5 * temp2 * (4.0 - 19.0 * cosio2) + 2.0 * temp3 * (3.0 - 7.0 * cosio2)) * in.cosio;
  xpidot = rec.argpdot + rec.nodedot;
  rec.omgcof = rec.bstar * cc3 * std::cos(rec.argpo);
  rec.xmcof = 0.0;
  if (ecco > 1.0e-4) rec.xmcof = -kX2o3 * coef * rec.bstar / eeta;
  rec.nodecf = 3.5 * in.omeosq * xhdot1 * rec.cc1;
  rec.t2cof = 1.5 * rec.cc1;
  // Long-period coefficients of J3; the 1 + cos(i) divisor guarded at i = 180 deg (sgp4fix).
  if (std::fabs(in.cosio + 1.0) > kTemp4) {
    rec.xlcof = -0.25 * k.j3oj2 * in.sinio * (3.0 + 5.0 * in.cosio) / (1.0 + in.cosio);
  } else {
    rec.xlcof = -0.25 * k.j3oj2 * in.sinio * (3.0 + 5.0 * in.cosio) / kTemp4;
  }
  rec.aycof = -0.5 * k.j3oj2 * in.sinio;
  const double delmotemp = 1.0 + rec.eta * std::cos(rec.mo);
  rec.delmo = delmotemp * delmotemp * delmotemp;
  rec.sinmao = std::sin(rec.mo);
  rec.x7thm1 = 7.0 * cosio2 - 1.0;
}

void check_finite(const GpElementSet& e) {
  const double values[] = {e.mean_motion_rad_s,  e.eccentricity,     e.inclination_rad,     e.raan_rad,
                           e.arg_perigee_rad,    e.mean_anomaly_rad, e.bstar_per_earth_radius};
  for (const double v : values) {
    if (!std::isfinite(v)) {
      throw InvalidArgument("sgp4: non-finite element in the element set of catalogue number " +
                            std::to_string(e.catalog_number));
    }
  }
}

}  // namespace

Sgp4Propagator::Sgp4Propagator(GpElementSet elements, Sgp4Options options)
    : elements_(std::move(elements)), options_(options) {
  check_finite(elements_);
  Sgp4Record& rec = rec_;
  rec.k = gravity_constants(options_.gravity);
  rec.opsmode = options_.opsmode;
  rec.ecco = elements_.eccentricity;
  rec.inclo = elements_.inclination_rad;
  rec.nodeo = elements_.raan_rad;
  rec.argpo = elements_.arg_perigee_rad;
  rec.mo = elements_.mean_anomaly_rad;
  rec.no_kozai = elements_.mean_motion_rad_s * 60.0;  // [rad/min]
  rec.bstar = elements_.bstar_per_earth_radius;
  rec.epoch_days_1950 = epoch_days_since_1950(elements_.epoch);

  // Elements outside SGP4's domain: the codes the first propagation would give, without computing with them.
  if (!(rec.no_kozai > 0.0)) {
    epoch_status_ = Sgp4Status::kMeanMotionNegative;
    return;
  }
  if (rec.ecco >= 1.0 || rec.ecco < 0.0) {
    epoch_status_ = Sgp4Status::kMeanEccentricityOutOfRange;
    return;
  }

  in_domain_ = true;
  const InitlResult in = initl(rec);
  rec.perigee_radius_er = in.rp;
  double xpidot = 0.0, tsi = 0.0, sfour = 0.0;
  init_near_earth(rec, in, xpidot, tsi, sfour);

  // Deep space: period 2 pi / n >= 225 min.
  if (kTwoPi / rec.no_unkozai >= 225.0) {
    rec.deep_space = true;
    rec.isimp = true;
    const detail::DeepSpaceCommon common =
        detail::dscom(rec.epoch_days_1950, rec.ecco, rec.argpo, 0.0, rec.inclo, rec.nodeo, rec.no_unkozai);
    rec.lunar_solar = common.periodics;
    rec.secular = detail::dsinit(rec, common, in.eccsq, xpidot);
  }
  if (!rec.isimp) init_full_drag(rec, in.ao, tsi, sfour);

  Vec3 r, v;
  epoch_status_ = evaluate(0.0, r, v);
}

TemeState Sgp4Propagator::propagate_minutes(double tsince_min) const {
  if (!std::isfinite(tsince_min)) throw InvalidArgument("sgp4: non-finite time since epoch");
  TemeState out;
  out.tsince_min = tsince_min;
  out.epoch = elements_.epoch + tsince_min * 60.0;
  Vec3 r_km, v_km_s;
  out.status = evaluate(tsince_min, r_km, v_km_s);
  if (out.status == Sgp4Status::kOk && options_.refuse_sub_orbital_epoch && rec_.perigee_radius_er < 1.0) {
    out.status = Sgp4Status::kEpochElementsSubOrbital;
  }
  if (out.ok()) {
    out.r_teme_m = r_km * 1000.0;
    out.v_teme_m_s = v_km_s * 1000.0;
  } else {
    out.r_teme_m = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    out.v_teme_m_s = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

TemeState Sgp4Propagator::propagate(const Epoch& epoch) const {
  TemeState out = propagate_minutes((epoch - elements_.epoch) / 60.0);
  out.epoch = epoch;
  return out;
}

namespace {

/// The mean elements after the secular and drag update at t (the paper's sgp4, first part).
struct MeanElements {
  double am = 0, em = 0, inclm = 0, nodem = 0, argpm = 0, mm = 0, nm = 0;
};

/// Secular gravity and drag (Spacetrack Report #3 SGP4 "update for secular gravity and atmospheric drag"), then
/// dspace for deep-space orbits. Returns the status of the mean elements.
Sgp4Status secular_update(const Sgp4Record& rec, double t, MeanElements& m) {
  const double xmdf = rec.mo + rec.mdot * t;
  const double argpdf = rec.argpo + rec.argpdot * t;
  const double nodedf = rec.nodeo + rec.nodedot * t;
  double argpm = argpdf;
  double mm = xmdf;
  const double t2 = t * t;
  double nodem = nodedf + rec.nodecf * t2;
  double tempa = 1.0 - rec.cc1 * t;
  double tempe = rec.bstar * rec.cc4 * t;
  double templ = rec.t2cof * t2;
  if (!rec.isimp) {
    const double delomg = rec.omgcof * t;
    const double delmtemp = 1.0 + rec.eta * std::cos(xmdf);
    const double delm = rec.xmcof * (delmtemp * delmtemp * delmtemp - rec.delmo);
    const double temp = delomg + delm;
    mm = xmdf + temp;
    argpm = argpdf - temp;
    const double t3 = t2 * t;
    const double t4 = t3 * t;
    tempa = tempa - rec.d2 * t2 - rec.d3 * t3 - rec.d4 * t4;
    tempe = tempe + rec.bstar * rec.cc5 * (std::sin(mm) - rec.sinmao);
    templ = templ + rec.t3cof * t3 + t4 * (rec.t4cof + t * rec.t5cof);
  }

  detail::SecularElements s{rec.ecco, argpm, rec.inclo, mm, nodem, rec.no_unkozai};
  if (rec.deep_space) detail::dspace(rec, t, s);
  if (s.nm <= 0.0) return Sgp4Status::kMeanMotionNegative;

  m.am = std::pow(rec.k.xke / s.nm, kX2o3) * tempa * tempa;
  m.nm = rec.k.xke / std::pow(m.am, 1.5);
  m.em = s.em - tempe;
  // The paper's tolerance: e in [-0.001, 1) (a < 0.95 is not checked: the mrt test catches decay).
  if (m.em >= 1.0 || m.em < -0.001 || std::isnan(m.em)) return Sgp4Status::kMeanEccentricityOutOfRange;
  if (m.em < 1.0e-6) m.em = 1.0e-6;  // avoid a division by zero
  s.mm = s.mm + rec.no_unkozai * templ;
  double xlm = s.mm + s.argpm + s.nodem;
  m.nodem = std::fmod(s.nodem, kTwoPi);
  m.argpm = std::fmod(s.argpm, kTwoPi);
  xlm = std::fmod(xlm, kTwoPi);
  m.mm = std::fmod(xlm - m.argpm - m.nodem, kTwoPi);
  m.inclm = s.inclm;
  return Sgp4Status::kOk;
}

/// Kepler's equation in the Lyddane variables (U = E + omega), Newton-Raphson with steps capped at 0.95 rad and
/// at most 10 iterations, as in the paper's code.
void solve_kepler(double u, double axnl, double aynl, double& sineo1, double& coseo1) {
  double eo1 = u;
  double tem5 = 9999.9;
  int ktr = 1;
  sineo1 = 0.0;
  coseo1 = 0.0;
  while (std::fabs(tem5) >= 1.0e-12 && ktr <= 10) {
    sineo1 = std::sin(eo1);
    coseo1 = std::cos(eo1);
    tem5 = 1.0 - coseo1 * axnl - sineo1 * aynl;
    tem5 = (u - aynl * coseo1 + axnl * sineo1 - eo1) / tem5;
    if (std::fabs(tem5) >= 0.95) tem5 = tem5 > 0.0 ? 0.95 : -0.95;
    eo1 = eo1 + tem5;
    ++ktr;
  }
}

}  // namespace

Sgp4Status Sgp4Propagator::evaluate(double t, Vec3& r_km, Vec3& v_km_s) const {
  if (!in_domain_) return epoch_status_;
  const Sgp4Record& rec = rec_;
  const GravityConstants& k = rec.k;
  MeanElements m;
  if (const Sgp4Status s = secular_update(rec, t, m); s != Sgp4Status::kOk) return s;

  // Lunar-solar periodics (deep space), with the flip of a negative inclination.
  detail::PeriodicElements p{m.em, m.inclm, m.nodem, m.argpm, m.mm};
  double sinip = std::sin(m.inclm), cosip = std::cos(m.inclm);
  double aycof = rec.aycof, xlcof = rec.xlcof;
  if (rec.deep_space) {
    detail::dpper(rec.lunar_solar, t, rec.opsmode, p);
    if (p.inclp < 0.0) {
      p.inclp = -p.inclp;
      p.nodep = p.nodep + kPi;
      p.argpp = p.argpp - kPi;
    }
    if (p.ep < 0.0 || p.ep > 1.0) return Sgp4Status::kPerturbedEccentricityOutOfRange;
    sinip = std::sin(p.inclp);
    cosip = std::cos(p.inclp);
    aycof = -0.5 * k.j3oj2 * sinip;
    if (std::fabs(cosip + 1.0) > kTemp4) xlcof = -0.25 * k.j3oj2 * sinip * (3.0 + 5.0 * cosip) / (1.0 + cosip);
    else xlcof = -0.25 * k.j3oj2 * sinip * (3.0 + 5.0 * cosip) / kTemp4;
  }

  // Long-period periodics (J3), in the Lyddane variables axN = e cos(omega), ayN = e sin(omega) + ...
  const double axnl = p.ep * std::cos(p.argpp);
  double temp = 1.0 / (m.am * (1.0 - p.ep * p.ep));
  const double aynl = p.ep * std::sin(p.argpp) + temp * aycof;
  const double xl = p.mp + p.argpp + p.nodep + temp * xlcof * axnl;

  const double u = std::fmod(xl - p.nodep, kTwoPi);
  double sineo1 = 0.0, coseo1 = 0.0;
  solve_kepler(u, axnl, aynl, sineo1, coseo1);

  // Short-period preliminary quantities.
  const double ecose = axnl * coseo1 + aynl * sineo1;
  const double esine = axnl * sineo1 - aynl * coseo1;
  const double el2 = axnl * axnl + aynl * aynl;
  const double pl = m.am * (1.0 - el2);
  if (pl < 0.0) return Sgp4Status::kSemiLatusRectumNegative;
  const double rl = m.am * (1.0 - ecose);
  const double rdotl = std::sqrt(m.am) * esine / rl;
  const double rvdotl = std::sqrt(pl) / rl;
  const double betal = std::sqrt(1.0 - el2);
  temp = esine / (1.0 + betal);
  const double sinu = m.am / rl * (sineo1 - aynl - axnl * temp);
  const double cosu = m.am / rl * (coseo1 - axnl + aynl * temp);
  double su = std::atan2(sinu, cosu);
  const double sin2u = (cosu + cosu) * sinu;
  const double cos2u = 1.0 - 2.0 * sinu * sinu;
  temp = 1.0 / pl;
  const double temp1 = 0.5 * k.j2 * temp;
  const double temp2 = temp1 * temp;

  // Short-period periodics (J2); the inclination functions at the perturbed inclination in deep space.
  double con41 = rec.con41, x1mth2 = rec.x1mth2, x7thm1 = rec.x7thm1;
  if (rec.deep_space) {
    const double cosisq = cosip * cosip;
    con41 = 3.0 * cosisq - 1.0;
    x1mth2 = 1.0 - cosisq;
    x7thm1 = 7.0 * cosisq - 1.0;
  }
  const double mrt = rl * (1.0 - 1.5 * temp2 * betal * con41) + 0.5 * temp1 * x1mth2 * cos2u;
  su = su - 0.25 * temp2 * x7thm1 * sin2u;
  const double xnode = p.nodep + 1.5 * temp2 * cosip * sin2u;
  const double xinc = p.inclp + 1.5 * temp2 * cosip * sinip * cos2u;
  const double mvt = rdotl - m.nm * temp1 * x1mth2 * sin2u / k.xke;
  const double rvdot = rvdotl + m.nm * temp1 * (x1mth2 * cos2u + 1.5 * con41) / k.xke;

  // Orientation vectors and the state (Earth radii and radii per canonical minute -> km, km/s).
  const double sinsu = std::sin(su), cossu = std::cos(su);
  const double snod = std::sin(xnode), cnod = std::cos(xnode);
  const double sini = std::sin(xinc), cosi = std::cos(xinc);
  const double xmx = -snod * cosi;
  const double xmy = cnod * cosi;
  const Vec3 uvec(xmx * sinsu + cnod * cossu, xmy * sinsu + snod * cossu, sini * sinsu);
  const Vec3 vvec(xmx * cossu - cnod * sinsu, xmy * cossu - snod * sinsu, sini * cossu);
  const double vkmpersec = k.radius_km * k.xke / 60.0;
  r_km = (mrt * uvec) * k.radius_km;
  v_km_s = (mvt * uvec + rvdot * vvec) * vkmpersec;

  // Decay: the radius below one Earth radius.
  if (mrt < 1.0) return Sgp4Status::kDecayed;
  return Sgp4Status::kOk;
}

}  // namespace dragfleet::astro::sgp4
