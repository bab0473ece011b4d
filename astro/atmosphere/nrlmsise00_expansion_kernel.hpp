#pragma once
// GLOBE7 of four thermosphere tables in the four lanes of one vector (nrlmsise00_harmonics.hpp,
// thermosphere_expansion_quad). Every operation is the scalar expansion's, in its order, done on all lanes (a scalar
// operand is the same in each): each lane is the scalar result to the bit. No fused multiply-add: neither
// translation unit that includes this is compiled with FMA, so the compiler cannot contract a * b + c.
//
// Included by exactly two translation units: nrlmsise00_harmonics.cpp (the portable build: SSE2) and
// nrlmsise00_expansion_avx2.cpp (compiled with -mavx2, called only where the processor has AVX2). The kernel has
// internal linkage (anonymous namespace) so that each keeps its own copy compiled with its own instruction set - an
// inline function with external linkage would be merged by the linker into one of the two - and it calls no
// out-of-line function: plain arrays, lambdas and vector operators only.
#include "astro/atmosphere/nrlmsise00_harmonics.hpp"

namespace dragfleet::astro::nrlmsise00_detail {
namespace {

using Quad = Lanes4;
using QuadMask = long long __attribute__((vector_size(32)));

inline void expansion_quad_kernel(const ThermosphereQuad& tables, const HarmonicsLanes& lanes, const double* main,
                                  const Lanes4* cross, const Lanes4* abs_main, bool history, const Lanes4& activity,
                                  double* out) {
  const auto p = [&](int i) { return tables.p[i]; };
  const auto cos_minus = [&](Quad cos_x, Quad sin_x, PhaseQuad ThermosphereQuad::*m) {
    return cos_x * (tables.*m).c + sin_x * (tables.*m).s;
  };

  // Seasonal phases: cos(DR (day - p13)), cos(2 DR (day - p17)), cos(DR (day - p31)), cos(2 DR (day - p38)).
  const Quad cd14 = cos_minus(lanes.cos_doy1, lanes.sin_doy1, &ThermosphereQuad::annual_asym);
  const Quad cd18 = cos_minus(lanes.cos_doy2, lanes.sin_doy2, &ThermosphereQuad::semiannual_sym);
  const Quad cd32 = cos_minus(lanes.cos_doy1, lanes.sin_doy1, &ThermosphereQuad::annual_sym);
  const Quad cd39 = cos_minus(lanes.cos_doy2, lanes.sin_doy2, &ThermosphereQuad::semiannual_asym);
  const Quad df = lanes.df, dfa = lanes.dfa;
  const Quad annual_cross = cd14 * cross[5];  // asymmetrical annual modulation of other terms

  Quad t[14]{};
  // F10.7 effect on the mean, and the F10.7 multipliers of the asymmetrical annual (f1) and tidal (f2) terms.
  t[0] = p(19) * df * (1.0 + p(59) * dfa) + p(20) * df * df + p(21) * dfa + p(29) * dfa * dfa;
  const Quad f1 = 1.0 + (p(47) * dfa + p(19) * df + p(20) * df * df) * cross[1];
  const Quad f2 = 1.0 + (p(49) * dfa + p(19) * df + p(20) * df * df) * cross[1];
  // Time independent.
  t[1] = (p(1) * lanes.p20 + p(2) * lanes.p40 + p(22) * lanes.p60) + p(14) * lanes.p20 * dfa * cross[1] + p(26) * lanes.p10;
  t[2] = p(18) * cd32;                                // symmetrical annual
  t[3] = (p(15) + p(16) * lanes.p20) * cd18;              // symmetrical semiannual
  t[4] = f1 * (p(9) * lanes.p10 + p(10) * lanes.p30) * cd14;  // asymmetrical annual
  t[5] = p(37) * lanes.p10 * cd39;                        // asymmetrical semiannual
  if (main[7] != 0.0) {                               // diurnal
    const Quad a = p(3) * lanes.p11 + p(4) * lanes.p31 + p(27) * lanes.p51 + p(11) * lanes.p21 * annual_cross;
    const Quad b = p(6) * lanes.p11 + p(7) * lanes.p31 + p(28) * lanes.p51 + p(12) * lanes.p21 * annual_cross;
    t[6] = f2 * (a * lanes.cos_lst1 + b * lanes.sin_lst1);
  }
  if (main[8] != 0.0) {  // semidiurnal
    const Quad a = p(5) * lanes.p22 + p(41) * lanes.p42 + (p(23) * lanes.p32 + p(35) * lanes.p52) * annual_cross;
    const Quad b = p(8) * lanes.p22 + p(42) * lanes.p42 + (p(33) * lanes.p32 + p(36) * lanes.p52) * annual_cross;
    t[7] = f2 * (a * lanes.cos_lst2 + b * lanes.sin_lst2);
  }
  if (main[14] != 0.0) {  // terdiurnal
    const Quad a = p(39) * lanes.p33 + (p(93) * lanes.p43 + p(46) * lanes.p63) * annual_cross;
    const Quad b = p(40) * lanes.p33 + (p(94) * lanes.p43 + p(48) * lanes.p63) * annual_cross;
    t[13] = f2 * (a * lanes.sin_lst3 + b * lanes.cos_lst3);
  }

  // Magnetic activity, from the daily Ap or from the ap history (`activity`, per lane). In ap-history mode a table
  // without decay constant p[51] has no activity terms: its lane is left at zero, as the scalar expansion leaves them.
  QuadMask keep{-1LL, -1LL, -1LL, -1LL};
  bool any_terms = !history;
  if (history) {
    for (int k = 0; k < 4; ++k) {
      keep[k] = tables.history_terms[k] ? -1LL : 0LL;
      any_terms = any_terms || tables.history_terms[k];
    }
  }
  const auto kept = [&](Quad v) {
    QuadMask bits;
    __builtin_memcpy(&bits, &v, sizeof bits);
    bits &= keep;
    __builtin_memcpy(&v, &bits, sizeof v);
    return v;
  };
  if (main[9] != 0.0 && any_terms) {
    if (history) {
      t[8] = kept(activity * (p(50) + p(96) * lanes.p20 + p(54) * lanes.p40 +
                              (p(125) * lanes.p10 + p(126) * lanes.p30 + p(127) * lanes.p50) * annual_cross +
                              (p(128) * lanes.p11 + p(129) * lanes.p31 + p(130) * lanes.p51) * cross[7] *
                                  cos_minus(lanes.cos_lst1, lanes.sin_lst1, &ThermosphereQuad::history_ap_lst)));
    } else {
      t[8] = activity * (p(32) + p(45) * lanes.p20 + p(34) * lanes.p40 +
                         (p(100) * lanes.p10 + p(101) * lanes.p30 + p(102) * lanes.p50) * annual_cross +
                         (p(121) * lanes.p11 + p(122) * lanes.p31 + p(123) * lanes.p51) * cross[7] *
                             cos_minus(lanes.cos_lst1, lanes.sin_lst1, &ThermosphereQuad::daily_ap_lst));
    }
  }

  if (main[10] != 0.0) {
    if (main[11] != 0.0) {  // longitudinal
      const Quad a = p(64) * lanes.p21 + p(65) * lanes.p41 + p(66) * lanes.p61 + p(103) * lanes.p11 + p(104) * lanes.p31 +
                     p(105) * lanes.p51 + (p(109) * lanes.p11 + p(110) * lanes.p31 + p(111) * lanes.p51) * annual_cross;
      const Quad b = p(90) * lanes.p21 + p(91) * lanes.p41 + p(92) * lanes.p61 + p(106) * lanes.p11 + p(107) * lanes.p31 +
                     p(108) * lanes.p51 + (p(112) * lanes.p11 + p(113) * lanes.p31 + p(114) * lanes.p51) * annual_cross;
      t[10] = (1.0 + p(80) * dfa * cross[1]) * (a * lanes.cos_lon1 + b * lanes.sin_lon1);
    }
    if (main[12] != 0.0) {  // UT and mixed UT/longitude
      t[11] = (1.0 + p(95) * lanes.p10) * (1.0 + p(81) * dfa * cross[1]) * (1.0 + p(119) * lanes.p10 * annual_cross) *
              ((p(68) * lanes.p10 + p(69) * lanes.p30 + p(70) * lanes.p50) * cos_minus(lanes.cos_ut, lanes.sin_ut, &ThermosphereQuad::ut));
      t[11] += cross[11] * (p(76) * lanes.p32 + p(77) * lanes.p52 + p(78) * lanes.p72) *
               cos_minus(lanes.cos_ut_lon2, lanes.sin_ut_lon2, &ThermosphereQuad::ut_longitude) *
               (1.0 + p(137) * dfa * cross[1]);
    }
    if (main[13] != 0.0 && any_terms) {  // mixed magnetic activity / UT / longitude
      if (history) {
        t[12] = kept(activity * cross[11] * (1.0 + p(132) * lanes.p10) *
                         ((p(52) * lanes.p21 + p(98) * lanes.p41 + p(67) * lanes.p61) *
                          cos_minus(lanes.cos_lon1, lanes.sin_lon1, &ThermosphereQuad::history_ap_lon)) +
                     activity * cross[11] * annual_cross * (p(133) * lanes.p11 + p(134) * lanes.p31 + p(135) * lanes.p51) *
                         cos_minus(lanes.cos_lon1, lanes.sin_lon1, &ThermosphereQuad::history_ap_lon_annual) +
                     activity * cross[12] * (p(55) * lanes.p10 + p(56) * lanes.p30 + p(57) * lanes.p50) *
                         cos_minus(lanes.cos_ut, lanes.sin_ut, &ThermosphereQuad::history_ap_ut));
      } else {
        t[12] = activity * cross[11] * (1.0 + p(120) * lanes.p10) *
                    ((p(60) * lanes.p21 + p(61) * lanes.p41 + p(62) * lanes.p61) *
                     cos_minus(lanes.cos_lon1, lanes.sin_lon1, &ThermosphereQuad::daily_ap_lon)) +
                activity * cross[11] * annual_cross * (p(115) * lanes.p11 + p(116) * lanes.p31 + p(117) * lanes.p51) *
                    cos_minus(lanes.cos_lon1, lanes.sin_lon1, &ThermosphereQuad::daily_ap_lon_annual) +
                activity * cross[12] * (p(83) * lanes.p10 + p(84) * lanes.p30 + p(85) * lanes.p50) *
                    cos_minus(lanes.cos_ut, lanes.sin_ut, &ThermosphereQuad::daily_ap_ut);
      }
    }
  }

  // G(L) = p[30] + sum_i |main switch i+1| t_i (coefficients 82, 89, 99, 139-149 are not used by this version).
  Quad g = p(30);
  for (int i = 0; i < 14; ++i) g += abs_main[i + 1] * t[i];
  for (int k = 0; k < 4; ++k) out[k] = g[k];
}


}  // namespace
}  // namespace dragfleet::astro::nrlmsise00_detail
