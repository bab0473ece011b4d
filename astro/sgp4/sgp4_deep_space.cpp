#include "astro/sgp4/sgp4_deep_space.hpp"

#include <cmath>

#include "astro/core/constants.hpp"

namespace dragfleet::astro::sgp4::detail {

namespace {

using constants::kPi;
using constants::kTwoPi;

// Lunar and solar constants of Spacetrack Report #3 (AIAA 2006-6753, dscom / dpper / dsinit).
constexpr double kZes = 0.01675;         //!< solar eccentricity
constexpr double kZel = 0.05490;         //!< lunar eccentricity
constexpr double kC1ss = 2.9864797e-6;   //!< solar perturbation coefficient
constexpr double kC1l = 4.7968065e-7;    //!< lunar perturbation coefficient
constexpr double kZsinis = 0.39785416;   //!< sin, cos of the obliquity
constexpr double kZcosis = 0.91744867;
constexpr double kZcosgs = 0.1945905;    //!< solar perigee terms
constexpr double kZsings = -0.98088458;
constexpr double kZns = 1.19459e-5;      //!< [rad/min] solar mean motion
constexpr double kZnl = 1.5835218e-4;    //!< [rad/min] lunar mean motion
constexpr double kRptim = 4.37526908801129966e-3;  //!< [rad/min] Earth rotation rate

/// One body's (Sun's or Moon's) coefficients of dscom.
struct BodyTerms {
  double s1, s2, s3, s4, s5, s6, s7;
  double z1, z2, z3, z11, z12, z13, z21, z22, z23, z31, z32, z33;
};

/// The body terms for a perturber whose orbit has the given angles (Spacetrack Report #3, DSCOM loop body).
BodyTerms body_terms(double zcosg, double zsing, double zcosi, double zsini, double zcosh, double zsinh, double cc,
                     double xnoi, double cosim, double sinim, double cosomm, double sinomm, double em, double emsq,
                     double betasq, double rtemsq) {
  const double a1 = zcosg * zcosh + zsing * zcosi * zsinh;
  const double a3 = -zsing * zcosh + zcosg * zcosi * zsinh;
  const double a7 = -zcosg * zsinh + zsing * zcosi * zcosh;
  const double a8 = zsing * zsini;
  const double a9 = zsing * zsinh + zcosg * zcosi * zcosh;
  const double a10 = zcosg * zsini;
  const double a2 = cosim * a7 + sinim * a8;
  const double a4 = cosim * a9 + sinim * a10;
  const double a5 = -sinim * a7 + cosim * a8;
  const double a6 = -sinim * a9 + cosim * a10;

  const double x1 = a1 * cosomm + a2 * sinomm;
  const double x2 = a3 * cosomm + a4 * sinomm;
  const double x3 = -a1 * sinomm + a2 * cosomm;
  const double x4 = -a3 * sinomm + a4 * cosomm;
  const double x5 = a5 * sinomm;
  const double x6 = a6 * sinomm;
  const double x7 = a5 * cosomm;
  const double x8 = a6 * cosomm;

  BodyTerms b{};
  b.z31 = 12.0 * x1 * x1 - 3.0 * x3 * x3;
  b.z32 = 24.0 * x1 * x2 - 6.0 * x3 * x4;
  b.z33 = 12.0 * x2 * x2 - 3.0 * x4 * x4;
  b.z1 = 3.0 * (a1 * a1 + a2 * a2) + b.z31 * emsq;
  b.z2 = 6.0 * (a1 * a3 + a2 * a4) + b.z32 * emsq;
  b.z3 = 3.0 * (a3 * a3 + a4 * a4) + b.z33 * emsq;
  b.z11 = -6.0 * a1 * a5 + emsq * (-24.0 * x1 * x7 - 6.0 * x3 * x5);
  b.z12 = -6.0 * (a1 * a6 + a3 * a5) + emsq * (-24.0 * (x2 * x7 + x1 * x8) - 6.0 * (x3 * x6 + x4 * x5));
  b.z13 = -6.0 * a3 * a6 + emsq * (-24.0 * x2 * x8 - 6.0 * x4 * x6);
  b.z21 = 6.0 * a2 * a5 + emsq * (24.0 * x1 * x5 - 6.0 * x3 * x7);
  b.z22 = 6.0 * (a4 * a5 + a2 * a6) + emsq * (24.0 * (x2 * x5 + x1 * x6) - 6.0 * (x4 * x7 + x3 * x8));
  b.z23 = 6.0 * a4 * a6 + emsq * (24.0 * x2 * x6 - 6.0 * x4 * x8);
  b.z1 = b.z1 + b.z1 + betasq * b.z31;
  b.z2 = b.z2 + b.z2 + betasq * b.z32;
  b.z3 = b.z3 + b.z3 + betasq * b.z33;
  b.s3 = cc * xnoi;
  b.s2 = -0.5 * b.s3 / rtemsq;
  b.s4 = b.s3 * rtemsq;
  b.s1 = -15.0 * em * b.s4;
  b.s5 = x1 * x3 + x2 * x4;
  b.s6 = x2 * x3 + x1 * x4;
  b.s7 = x2 * x4 - x1 * x3;
  return b;
}

}  // namespace

DeepSpaceCommon dscom(double epoch_days_1950, double ep, double argpp, double tc, double inclp, double nodep,
                      double np) {
  DeepSpaceCommon out;
  const double nm = np;
  const double em = ep;
  const double snodm = std::sin(nodep);
  const double cnodm = std::cos(nodep);
  const double sinomm = std::sin(argpp);
  const double cosomm = std::cos(argpp);
  out.sinim = std::sin(inclp);
  out.cosim = std::cos(inclp);
  out.emsq = em * em;
  const double betasq = 1.0 - out.emsq;
  const double rtemsq = std::sqrt(betasq);

  // The Moon's node and orbit at this day (days since 1900 Jan 0.5: 18261.5 days before 1950 Jan 0.0).
  const double day = epoch_days_1950 + 18261.5 + tc / 1440.0;
  const double xnodce = std::fmod(4.5236020 - 9.2422029e-4 * day, kTwoPi);
  const double stem = std::sin(xnodce);
  const double ctem = std::cos(xnodce);
  const double zcosil = 0.91375164 - 0.03568096 * ctem;
  const double zsinil = std::sqrt(1.0 - zcosil * zcosil);
  const double zsinhl = 0.089683511 * stem / zsinil;
  const double zcoshl = std::sqrt(1.0 - zsinhl * zsinhl);
  const double gam = 5.8351514 + 0.0019443680 * day;
  double zx = 0.39785416 * stem / zsinil;
  const double zy = zcoshl * ctem + 0.91744867 * zsinhl * stem;
  zx = std::atan2(zx, zy);
  zx = gam + zx - xnodce;
  const double zcosgl = std::cos(zx);
  const double zsingl = std::sin(zx);

  const double xnoi = 1.0 / nm;
  // Sun first (fixed orbit angles, the satellite's node), then the Moon (its node rotated by the lunar node).
  const BodyTerms sun = body_terms(kZcosgs, kZsings, kZcosis, kZsinis, cnodm, snodm, kC1ss, xnoi, out.cosim,
                                   out.sinim, cosomm, sinomm, em, out.emsq, betasq, rtemsq);
  const double zcosh_l = zcoshl * cnodm + zsinhl * snodm;
  const double zsinh_l = snodm * zcoshl - cnodm * zsinhl;
  const BodyTerms moon = body_terms(zcosgl, zsingl, zcosil, zsinil, zcosh_l, zsinh_l, kC1l, xnoi, out.cosim,
                                    out.sinim, cosomm, sinomm, em, out.emsq, betasq, rtemsq);

  out.s1 = moon.s1; out.s2 = moon.s2; out.s3 = moon.s3; out.s4 = moon.s4; out.s5 = moon.s5;
  out.ss1 = sun.s1; out.ss2 = sun.s2; out.ss3 = sun.s3; out.ss4 = sun.s4; out.ss5 = sun.s5;
  out.z1 = moon.z1; out.z3 = moon.z3; out.z11 = moon.z11; out.z13 = moon.z13;
  out.z21 = moon.z21; out.z23 = moon.z23; out.z31 = moon.z31; out.z33 = moon.z33;
  out.sz1 = sun.z1; out.sz3 = sun.z3; out.sz11 = sun.z11; out.sz13 = sun.z13;
  out.sz21 = sun.z21; out.sz23 = sun.z23; out.sz31 = sun.z31; out.sz33 = sun.z33;

  LunarSolarPeriodics& p = out.periodics;
  p.zmol = std::fmod(4.7199672 + 0.22997150 * day - gam, kTwoPi);
  p.zmos = std::fmod(6.2565837 + 0.017201977 * day, kTwoPi);
  // Solar periodic coefficients.
  p.se2 = 2.0 * sun.s1 * sun.s6;
  p.se3 = 2.0 * sun.s1 * sun.s7;
  p.si2 = 2.0 * sun.s2 * sun.z12;
  p.si3 = 2.0 * sun.s2 * (sun.z13 - sun.z11);
  p.sl2 = -2.0 * sun.s3 * sun.z2;
  p.sl3 = -2.0 * sun.s3 * (sun.z3 - sun.z1);
  p.sl4 = -2.0 * sun.s3 * (-21.0 - 9.0 * out.emsq) * kZes;
  p.sgh2 = 2.0 * sun.s4 * sun.z32;
  p.sgh3 = 2.0 * sun.s4 * (sun.z33 - sun.z31);
  p.sgh4 = -18.0 * sun.s4 * kZes;
  p.sh2 = -2.0 * sun.s2 * sun.z22;
  p.sh3 = -2.0 * sun.s2 * (sun.z23 - sun.z21);
  // Lunar periodic coefficients.
  p.ee2 = 2.0 * moon.s1 * moon.s6;
  p.e3 = 2.0 * moon.s1 * moon.s7;
  p.xi2 = 2.0 * moon.s2 * moon.z12;
  p.xi3 = 2.0 * moon.s2 * (moon.z13 - moon.z11);
  p.xl2 = -2.0 * moon.s3 * moon.z2;
  p.xl3 = -2.0 * moon.s3 * (moon.z3 - moon.z1);
  p.xl4 = -2.0 * moon.s3 * (-21.0 - 9.0 * out.emsq) * kZel;
  p.xgh2 = 2.0 * moon.s4 * moon.z32;
  p.xgh3 = 2.0 * moon.s4 * (moon.z33 - moon.z31);
  p.xgh4 = -18.0 * moon.s4 * kZel;
  p.xh2 = -2.0 * moon.s2 * moon.z22;
  p.xh3 = -2.0 * moon.s2 * (moon.z23 - moon.z21);
  return out;
}

namespace {

/// The periodic terms of one body at mean anomaly zm: f2 = sin^2(zf)/2 - 1/4, f3 = -sin(zf) cos(zf)/2 with
/// zf = zm + 2 e sin(zm) (first-order true anomaly of the Sun or Moon).
struct BodyPeriodics {
  double pe, pinc, pl, pgh, ph;
};

BodyPeriodics body_periodics(double zm, double ecc, double e2, double e3, double i2, double i3, double l2,
                             double l3, double l4, double gh2, double gh3, double gh4, double h2, double h3) {
  const double zf = zm + 2.0 * ecc * std::sin(zm);
  const double sinzf = std::sin(zf);
  const double f2 = 0.5 * sinzf * sinzf - 0.25;
  const double f3 = -0.5 * sinzf * std::cos(zf);
  return {e2 * f2 + e3 * f3, i2 * f2 + i3 * f3, l2 * f2 + l3 * f3 + l4 * sinzf, gh2 * f2 + gh3 * f3 + gh4 * sinzf,
          h2 * f2 + h3 * f3};
}

}  // namespace

void dpper(const LunarSolarPeriodics& c, double t, OpsMode opsmode, PeriodicElements& el) {
  const BodyPeriodics sun = body_periodics(c.zmos + kZns * t, kZes, c.se2, c.se3, c.si2, c.si3, c.sl2, c.sl3,
                                           c.sl4, c.sgh2, c.sgh3, c.sgh4, c.sh2, c.sh3);
  const BodyPeriodics moon = body_periodics(c.zmol + kZnl * t, kZel, c.ee2, c.e3, c.xi2, c.xi3, c.xl2, c.xl3,
                                            c.xl4, c.xgh2, c.xgh3, c.xgh4, c.xh2, c.xh3);
  const double pe = sun.pe + moon.pe;
  const double pinc = sun.pinc + moon.pinc;
  const double pl = sun.pl + moon.pl;
  double pgh = sun.pgh + moon.pgh;
  double ph = sun.ph + moon.ph;

  el.inclp = el.inclp + pinc;
  el.ep = el.ep + pe;
  const double sinip = std::sin(el.inclp);
  const double cosip = std::cos(el.inclp);

  // The Lyddane choice on the perturbed inclination (GSFC; AIAA 2006-6753 "Lyddane modification"): direct
  // periodics at i >= 0.2 rad, Lyddane's nonsingular form below.
  if (el.inclp >= 0.2) {
    ph = ph / sinip;
    pgh = pgh - cosip * ph;
    el.argpp = el.argpp + pgh;
    el.nodep = el.nodep + ph;
    el.mp = el.mp + pl;
    return;
  }
  const double sinop = std::sin(el.nodep);
  const double cosop = std::cos(el.nodep);
  double alfdp = sinip * sinop;
  double betdp = sinip * cosop;
  const double dalf = ph * cosop + pinc * cosip * sinop;
  const double dbet = -ph * sinop + pinc * cosip * cosop;
  alfdp = alfdp + dalf;
  betdp = betdp + dbet;
  el.nodep = std::fmod(el.nodep, kTwoPi);
  // AFSPC mode: the node is used in [0, 2 pi) where no trigonometric function precedes it.
  if (el.nodep < 0.0 && opsmode == OpsMode::kAfspc) el.nodep = el.nodep + kTwoPi;
  double xls = el.mp + el.argpp + cosip * el.nodep;
  const double dls = pl + pgh - pinc * el.nodep * sinip;
  xls = xls + dls;
  const double xnoh = el.nodep;
  el.nodep = std::atan2(alfdp, betdp);
  if (el.nodep < 0.0 && opsmode == OpsMode::kAfspc) el.nodep = el.nodep + kTwoPi;
  if (std::fabs(xnoh - el.nodep) > kPi) {
    if (el.nodep < xnoh) el.nodep = el.nodep + kTwoPi;
    else el.nodep = el.nodep - kTwoPi;
  }
  el.mp = el.mp + pl;
  el.argpp = xls - el.mp - cosip * el.nodep;
}

namespace {

/// The half-day resonance's eccentricity functions G_lmpq(e) (Spacetrack Report #3, DSINIT, fits in e).
void half_day_resonance(const Sgp4Record& rec, const DeepSpaceCommon& cm, double eccsq, double aonv, double nm,
                        double theta, DeepSpaceSecular& s) {
  constexpr double kRoot22 = 1.7891679e-6, kRoot32 = 3.7393792e-7, kRoot44 = 7.3636953e-9,
                   kRoot52 = 1.1428639e-7, kRoot54 = 2.1765803e-9;
  const double cosim = cm.cosim, sinim = cm.sinim;
  const double cosisq = cosim * cosim;
  const double em = rec.ecco;
  const double emsq = eccsq;
  const double eoc = em * emsq;
  const double g201 = -0.306 - (em - 0.64) * 0.440;
  double g211, g310, g322, g410, g422, g520, g533, g521, g532;
  if (em <= 0.65) {
    g211 = 3.616 - 13.2470 * em + 16.2900 * emsq;
    g310 = -19.302 + 117.3900 * em - 228.4190 * emsq + 156.5910 * eoc;
    g322 = -18.9068 + 109.7927 * em - 214.6334 * emsq + 146.5816 * eoc;
    g410 = -41.122 + 242.6940 * em - 471.0940 * emsq + 313.9530 * eoc;
    g422 = -146.407 + 841.8800 * em - 1629.014 * emsq + 1083.4350 * eoc;
    g520 = -532.114 + 3017.977 * em - 5740.032 * emsq + 3708.2760 * eoc;
  } else {
    g211 = -72.099 + 331.819 * em - 508.738 * emsq + 266.724 * eoc;
    g310 = -346.844 + 1582.851 * em - 2415.925 * emsq + 1246.113 * eoc;
    g322 = -342.585 + 1554.908 * em - 2366.899 * emsq + 1215.972 * eoc;
    g410 = -1052.797 + 4758.686 * em - 7193.992 * emsq + 3651.957 * eoc;
    g422 = -3581.690 + 16178.110 * em - 24462.770 * emsq + 12422.520 * eoc;
    if (em > 0.715) g520 = -5149.66 + 29936.92 * em - 54087.36 * emsq + 31324.56 * eoc;
    else g520 = 1464.74 - 4664.75 * em + 3763.64 * emsq;
  }
  if (em < 0.7) {
    g533 = -919.22770 + 4988.6100 * em - 9064.7700 * emsq + 5542.21 * eoc;
    g521 = -822.71072 + 4568.6173 * em - 8491.4146 * emsq + 5337.524 * eoc;
    g532 = -853.66600 + 4690.2500 * em - 8624.7700 * emsq + 5341.4 * eoc;
  } else {
    g533 = -37995.780 + 161616.52 * em - 229838.20 * emsq + 109377.94 * eoc;
    g521 = -51752.104 + 218913.95 * em - 309468.16 * emsq + 146349.42 * eoc;
    g532 = -40023.880 + 170470.89 * em - 242699.48 * emsq + 115605.82 * eoc;
  }
  // Inclination functions F_lmp(i).
  const double sini2 = sinim * sinim;
  const double f220 = 0.75 * (1.0 + 2.0 * cosim + cosisq);
  const double f221 = 1.5 * sini2;
  const double f321 = 1.875 * sinim * (1.0 - 2.0 * cosim - 3.0 * cosisq);
  const double f322 = -1.875 * sinim * (1.0 + 2.0 * cosim - 3.0 * cosisq);
  const double f441 = 35.0 * sini2 * f220;
  const double f442 = 39.3750 * sini2 * sini2;
  const double f522 = 9.84375 * sinim *
                      (sini2 * (1.0 - 2.0 * cosim - 5.0 * cosisq) + 0.33333333 * (-2.0 + 4.0 * cosim + 6.0 * cosisq));
  const double f523 = sinim * (4.92187512 * sini2 * (-2.0 - 4.0 * cosim + 10.0 * cosisq) +
                               6.56250012 * (1.0 + 2.0 * cosim - 3.0 * cosisq));
  const double f542 = 29.53125 * sinim * (2.0 - 8.0 * cosim + cosisq * (-12.0 + 8.0 * cosim + 10.0 * cosisq));
  const double f543 = 29.53125 * sinim * (-2.0 - 8.0 * cosim + cosisq * (12.0 + 8.0 * cosim - 10.0 * cosisq));

  const double xno2 = nm * nm;
  const double ainv2 = aonv * aonv;
  double temp1 = 3.0 * xno2 * ainv2;
  double temp = temp1 * kRoot22;
  s.d2201 = temp * f220 * g201;
  s.d2211 = temp * f221 * g211;
  temp1 = temp1 * aonv;
  temp = temp1 * kRoot32;
  s.d3210 = temp * f321 * g310;
  s.d3222 = temp * f322 * g322;
  temp1 = temp1 * aonv;
  temp = 2.0 * temp1 * kRoot44;
  s.d4410 = temp * f441 * g410;
  s.d4422 = temp * f442 * g422;
  temp1 = temp1 * aonv;
  temp = temp1 * kRoot52;
  s.d5220 = temp * f522 * g520;
  s.d5232 = temp * f523 * g532;
  temp = 2.0 * temp1 * kRoot54;
  s.d5421 = temp * f542 * g521;
  s.d5433 = temp * f543 * g533;
  s.xlamo = std::fmod(rec.mo + rec.nodeo + rec.nodeo - theta - theta, kTwoPi);
  s.xfact = rec.mdot + s.dmdt + 2.0 * (rec.nodedot + s.dnodt - kRptim) - rec.no_unkozai;
}

/// The synchronous (24 h) resonance terms (Spacetrack Report #3, DSINIT).
void synchronous_resonance(const Sgp4Record& rec, const DeepSpaceCommon& cm, double aonv, double nm, double theta,
                           double xpidot, DeepSpaceSecular& s) {
  constexpr double kQ22 = 1.7891679e-6, kQ31 = 2.1460748e-6, kQ33 = 2.2123015e-7;
  const double emsq = cm.emsq, cosim = cm.cosim, sinim = cm.sinim;
  const double g200 = 1.0 + emsq * (-2.5 + 0.8125 * emsq);
  const double g310 = 1.0 + 2.0 * emsq;
  const double g300 = 1.0 + emsq * (-6.0 + 6.60937 * emsq);
  const double f220 = 0.75 * (1.0 + cosim) * (1.0 + cosim);
  const double f311 = 0.9375 * sinim * sinim * (1.0 + 3.0 * cosim) - 0.75 * (1.0 + cosim);
  double f330 = 1.0 + cosim;
  f330 = 1.875 * f330 * f330 * f330;
  s.del1 = 3.0 * nm * nm * aonv * aonv;
  s.del2 = 2.0 * s.del1 * f220 * g200 * kQ22;
  s.del3 = 3.0 * s.del1 * f330 * g300 * kQ33 * aonv;
  s.del1 = s.del1 * f311 * g310 * kQ31 * aonv;
  s.xlamo = std::fmod(rec.mo + rec.nodeo + rec.argpo - theta, kTwoPi);
  s.xfact = rec.mdot + xpidot - kRptim + s.dmdt + s.domdt + s.dnodt - rec.no_unkozai;
}

}  // namespace

DeepSpaceSecular dsinit(const Sgp4Record& rec, const DeepSpaceCommon& cm, double eccsq, double xpidot) {
  DeepSpaceSecular s;
  const double nm = rec.no_unkozai;
  const double em = rec.ecco;
  const double inclm = rec.inclo;
  const double emsq = cm.emsq, cosim = cm.cosim, sinim = cm.sinim;

  // Resonance classes: 24 h (n in (0.0034906585, 0.0052359877) rad/min) and 12 h with e >= 0.5.
  if (nm < 0.0052359877 && nm > 0.0034906585) s.irez = 1;
  if (nm >= 8.26e-3 && nm <= 9.24e-3 && em >= 0.5) s.irez = 2;

  // Solar secular rates.
  const double ses = cm.ss1 * kZns * cm.ss5;
  const double sis = cm.ss2 * kZns * (cm.sz11 + cm.sz13);
  const double sls = -kZns * cm.ss3 * (cm.sz1 + cm.sz3 - 14.0 - 6.0 * emsq);
  const double sghs = cm.ss4 * kZns * (cm.sz31 + cm.sz33 - 6.0);
  double shs = -kZns * cm.ss2 * (cm.sz21 + cm.sz23);
  // Near-equatorial (and near-180 deg) orbits: no node rate from the periodics (sgp4fix for 180 deg).
  const bool equatorial = inclm < 5.2359877e-2 || inclm > kPi - 5.2359877e-2;
  if (equatorial) shs = 0.0;
  if (sinim != 0.0) shs = shs / sinim;
  const double sgs = sghs - cosim * shs;

  // Lunar secular rates.
  s.dedt = ses + cm.s1 * kZnl * cm.s5;
  s.didt = sis + cm.s2 * kZnl * (cm.z11 + cm.z13);
  s.dmdt = sls - kZnl * cm.s3 * (cm.z1 + cm.z3 - 14.0 - 6.0 * emsq);
  const double sghl = cm.s4 * kZnl * (cm.z31 + cm.z33 - 6.0);
  double shll = -kZnl * cm.s2 * (cm.z21 + cm.z23);
  if (equatorial) shll = 0.0;
  s.domdt = sgs + sghl;
  s.dnodt = shs;
  if (sinim != 0.0) {
    s.domdt = s.domdt - cosim / sinim * shll;
    s.dnodt = s.dnodt + shll / sinim;
  }

  if (s.irez == 0) return s;
  const double theta = std::fmod(rec.gsto, kTwoPi);  // tc = 0 at initialisation
  const double aonv = std::pow(nm / rec.k.xke, 2.0 / 3.0);
  if (s.irez == 2) half_day_resonance(rec, cm, eccsq, aonv, nm, theta, s);
  else synchronous_resonance(rec, cm, aonv, nm, theta, xpidot, s);
  return s;
}

void dspace(const Sgp4Record& rec, double t, SecularElements& el) {
  constexpr double kFasx2 = 0.13130908, kFasx4 = 2.8843198, kFasx6 = 0.37448087;
  constexpr double kG22 = 5.7686396, kG32 = 0.95240898, kG44 = 1.8014998, kG52 = 1.0508330, kG54 = 4.4108898;
  constexpr double kStep = 720.0;       //!< [min] integration step
  constexpr double kStep2 = 259200.0;   //!< [min^2] step^2 / 2
  const DeepSpaceSecular& s = rec.secular;

  const double theta = std::fmod(rec.gsto + t * kRptim, kTwoPi);
  el.em = el.em + s.dedt * t;
  el.inclm = el.inclm + s.didt * t;
  el.argpm = el.argpm + s.domdt * t;
  el.nodem = el.nodem + s.dnodt * t;
  el.mm = el.mm + s.dmdt * t;
  if (s.irez == 0) return;

  // Resonance: Euler-Maclaurin integration of the mean longitude xli and mean motion xni from epoch in 720-min
  // steps, then a Taylor step of ft < 720 min to t.
  double atime = 0.0;
  double xni = rec.no_unkozai;
  double xli = s.xlamo;
  const double delt = t > 0.0 ? kStep : -kStep;
  double xndt = 0, xldot = 0, xnddt = 0, ft = 0;
  for (;;) {
    if (s.irez != 2) {
      // Near-synchronous resonance terms.
      xndt = s.del1 * std::sin(xli - kFasx2) + s.del2 * std::sin(2.0 * (xli - kFasx4)) +
             s.del3 * std::sin(3.0 * (xli - kFasx6));
      xldot = xni + s.xfact;
      xnddt = s.del1 * std::cos(xli - kFasx2) + 2.0 * s.del2 * std::cos(2.0 * (xli - kFasx4)) +
              3.0 * s.del3 * std::cos(3.0 * (xli - kFasx6));
      xnddt = xnddt * xldot;
    } else {
      // Near-half-day resonance terms.
      const double xomi = rec.argpo + rec.argpdot * atime;
      const double x2omi = xomi + xomi;
      const double x2li = xli + xli;
      xndt = s.d2201 * std::sin(x2omi + xli - kG22) + s.d2211 * std::sin(xli - kG22) +
             s.d3210 * std::sin(xomi + xli - kG32) + s.d3222 * std::sin(-xomi + xli - kG32) +
             s.d4410 * std::sin(x2omi + x2li - kG44) + s.d4422 * std::sin(x2li - kG44) +
             s.d5220 * std::sin(xomi + xli - kG52) + s.d5232 * std::sin(-xomi + xli - kG52) +
             s.d5421 * std::sin(xomi + x2li - kG54) + s.d5433 * std::sin(-xomi + x2li - kG54);
      xldot = xni + s.xfact;
      xnddt = s.d2201 * std::cos(x2omi + xli - kG22) + s.d2211 * std::cos(xli - kG22) +
              s.d3210 * std::cos(xomi + xli - kG32) + s.d3222 * std::cos(-xomi + xli - kG32) +
              s.d5220 * std::cos(xomi + xli - kG52) + s.d5232 * std::cos(-xomi + xli - kG52) +
              2.0 * (s.d4410 * std::cos(x2omi + x2li - kG44) + s.d4422 * std::cos(x2li - kG44) +
                     s.d5421 * std::cos(xomi + x2li - kG54) + s.d5433 * std::cos(-xomi + x2li - kG54));
      xnddt = xnddt * xldot;
    }
    if (std::fabs(t - atime) < kStep) {
      ft = t - atime;
      break;
    }
    xli = xli + xldot * delt + xndt * kStep2;
    xni = xni + xndt * delt + xnddt * kStep2;
    atime = atime + delt;
  }
  el.nm = xni + xndt * ft + xnddt * ft * ft * 0.5;
  const double xl = xli + xldot * ft + xndt * ft * ft * 0.5;
  if (s.irez != 1) el.mm = xl - 2.0 * el.nodem + 2.0 * theta;
  else el.mm = xl - el.nodem - el.argpm + theta;
  const double dndt = el.nm - rec.no_unkozai;
  el.nm = rec.no_unkozai + dndt;
}

}  // namespace dragfleet::astro::sgp4::detail
