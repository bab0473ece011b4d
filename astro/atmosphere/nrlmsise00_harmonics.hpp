#pragma once
// NRLMSISE-00 G(L) expansions (Picone et al. 2002 Sec. 2; Hedin 1987 JGR 92(A5) 4649, Appendix): a quantity's
// relative variation as a sum of terms in associated Legendre functions of the latitude, the day of year (annual,
// semiannual), the local solar time (diurnal, semidiurnal, terdiurnal), longitude, UT, F10.7 and magnetic activity.
//   thermosphere_expansion   GLOBE7 of the distribution, 150 coefficients (T_inf, T_lb, gradient, densities)
//   lower_atmosphere_expansion  GLOB7S, 100 coefficients (node temperatures of the lower atmosphere)
//
// Everything that depends only on the call's inputs (Legendre functions, trigonometric terms, F10.7 differences,
// the magnetic-activity functions) is computed once per call in Harmonics; everything that depends only on a table
// (cosine and sine of its phase parameters) is computed once per program in PreparedTables. An expansion then costs
// products and sums only: cos(w (t - p)) = cos(w t) cos(w p) + sin(w t) sin(w p).
#include <array>

#include "astro/atmosphere/nrlmsise00.hpp"
#include "astro/atmosphere/nrlmsise00_coefficients.hpp"

namespace dragfleet::astro::nrlmsise00_detail {

// Angle conversions exactly as the model defines them (truncated values: the coefficients were fitted with them).
inline constexpr double kDegToRad = 1.74533e-2;    //!< DGTR [rad/deg]
inline constexpr double kDayToRad = 1.72142e-2;    //!< DR = 2 pi / 365 [rad/day]
inline constexpr double kHourToRad = 0.2618;       //!< HR = 2 pi / 24 [rad/h]
inline constexpr double kSecondToRad = 7.2722e-5;  //!< SR = 2 pi / 86400 [rad/s]

/// Switch factors as the expansions use them (TSELEC): main[i] is 1 for switch value 1, 0 for 0 and 2, and -1 for
/// switch 9 = -1; cross[i] is 1 for values 1 and 2 (and switch 9 = -1), else 0.
/// Four doubles in the four lanes of one AVX register (GCC/Clang vector extension; without AVX the compiler does
/// each operation as two SSE2 ones). Passed by reference only: by value their calling convention depends on AVX.
using Lanes4 = double __attribute__((vector_size(32)));

struct SwitchFactors {
  std::array<double, Nrlmsise00Flags::kSwitchCount + 1> main{};
  std::array<double, Nrlmsise00Flags::kSwitchCount + 1> cross{};
  bool ap_history = false;  //!< switch 9 = -1
  // The same in every lane, for thermosphere_expansion_quad.
  std::array<Lanes4, Nrlmsise00Flags::kSwitchCount + 1> abs_main_lanes{};  //!< |main[i]|
  std::array<Lanes4, Nrlmsise00Flags::kSwitchCount + 1> cross_lanes{};
};
SwitchFactors switch_factors(const Nrlmsise00Flags& flags);

/// cos and sin of one angle.
struct Phase {
  double c = 1.0;
  double s = 0.0;
};

/// Magnetic-activity function shape of a table (Hedin 1987, Appendix): the per-table constants of the daily-Ap
/// function (p[43], p[44]) and of the ap-history function (p[24] >= 1e-4, p[25]).
struct ApShape {
  double daily_rate = 0.0;      //!< p[43] (1e-5 if negative)
  double daily_weight = 0.0;    //!< p[44]
  double history_rate = 0.0;    //!< |p[24]|, at least 1e-4
  double history_weight = 0.0;  //!< p[25]
};

/// A thermosphere table with the cos/sin of its phase parameters.
struct ThermosphereTable {
  const ThermosphereExpansion* p = nullptr;
  Phase annual_asym;            //!< DR p[13]
  Phase semiannual_sym;         //!< 2 DR p[17]
  Phase annual_sym;             //!< DR p[31]
  Phase semiannual_asym;        //!< 2 DR p[38]
  Phase ut;                     //!< SR p[71]
  Phase ut_longitude;           //!< SR p[79]
  Phase daily_ap_lst;           //!< HR p[124]
  Phase daily_ap_lon;           //!< DGTR p[63]
  Phase daily_ap_lon_annual;    //!< DGTR p[118]
  Phase daily_ap_ut;            //!< SR p[75]
  Phase history_ap_lst;         //!< HR p[131]
  Phase history_ap_lon;         //!< DGTR p[97]
  Phase history_ap_lon_annual;  //!< DGTR p[136]
  Phase history_ap_ut;          //!< SR p[58]
  int ap_shape = 0;             //!< index into PreparedTables::ap_shapes
};

/// A lower-atmosphere table with the cos/sin of its phase parameters.
struct LowerAtmosphereTable {
  const LowerAtmosphereExpansion* p = nullptr;
  Phase annual_asym;          //!< DR p[13]
  Phase semiannual_sym;       //!< 2 DR p[17]
  Phase annual_sym;           //!< DR p[31]
  Phase semiannual_asym;      //!< 2 DR p[38]
  Phase lon_annual_asym;      //!< DR p[81]
  Phase lon_semiannual_asym;  //!< 2 DR p[86]
  Phase lon_annual_sym;       //!< DR p[84]
  Phase lon_semiannual_sym;   //!< 2 DR p[88]
};

inline constexpr int kMaxApShapes = 11;


/// cos and sin of one phase parameter of four tables (lane k: table k).
struct PhaseQuad {
  Lanes4 c;
  Lanes4 s;
};

/// Four thermosphere tables side by side, coefficients interleaved, for thermosphere_expansion_quad.
struct ThermosphereQuad {
  std::array<ThermosphereTable, 4> tables;  //!< lane k (copies: activity shape and coefficient table)
  Lanes4 p[150];                            //!< p[i] of each table
  PhaseQuad annual_asym, semiannual_sym, annual_sym, semiannual_asym, ut, ut_longitude, daily_ap_lst, daily_ap_lon,
      daily_ap_lon_annual, daily_ap_ut, history_ap_lst, history_ap_lon, history_ap_lon_annual, history_ap_ut;
  /// In ap-history mode a table without decay constant p[51] has no activity terms (the scalar GLOBE7 skips them).
  bool history_terms[4] = {false, false, false, false};
};
ThermosphereQuad make_thermosphere_quad(const ThermosphereTable& a, const ThermosphereTable& b,
                                        const ThermosphereTable& c, const ThermosphereTable& d);

/// The quads thermosphere() evaluates: (T_inf, gradient, T_lb, N2), (He, O, O2, Ar), (H, N, anomalous O, -).
enum ThermosphereQuadIndex { kQuadTemperaturesN2 = 0, kQuadHeOO2Ar, kQuadHNHotO, kQuadCount };

/// Every expansion of the model, prepared once from the generated coefficient tables.
struct PreparedTables {
  ThermosphereTable t_inf;                                 //!< kPt
  ThermosphereTable gradient;                              //!< kPs
  std::array<ThermosphereTable, 9> density;                //!< kPd rows (row 3 is T_lb)
  std::array<LowerAtmosphereTable, 4> lower_thermosphere;  //!< kPtl
  std::array<LowerAtmosphereTable, 10> middle_atmosphere;  //!< kPma
  std::array<ApShape, kMaxApShapes> ap_shapes{};           //!< distinct magnetic-activity shapes among the 11 tables
  int ap_shape_count = 0;
  std::array<ThermosphereQuad, kQuadCount> quads;          //!< ThermosphereQuadIndex
};
const PreparedTables& prepared_tables();

/// Per-call terms shared by every expansion.
struct Harmonics {
  // Associated Legendre functions P_n^m(sin(latitude)) (unnormalised, as the model uses them), named p<n><m>.
  double p10, p20, p30, p40, p50, p60;
  double p11, p21, p31, p41, p51, p61;
  double p22, p32, p42, p52, p62, p72;
  double p33, p43, p63;
  double cos_lst1, sin_lst1, cos_lst2, sin_lst2, cos_lst3, sin_lst3;  //!< cos/sin(k HR lst), k = 1..3
  double cos_doy1, sin_doy1, cos_doy2, sin_doy2;                      //!< cos/sin(k DR day), k = 1, 2
  double cos_lon1, sin_lon1;                                          //!< cos/sin(DGTR lon)
  double cos_ut, sin_ut;                                              //!< cos/sin(SR ut)
  double cos_ut_lon2, sin_ut_lon2;                                    //!< cos/sin(SR ut + 2 DGTR lon)
  double df;                                                          //!< F10.7 - F10.7A [sfu]
  double dfa;                                                         //!< F10.7A - 150 [sfu]
  double abs_latitude_deg;                                            //!< |latitude| [deg]
  /// Daily-Ap mode: the activity function APDF of the daily Ap for each ApShape.
  std::array<double, kMaxApShapes> daily_activity{};
  /// ap-history mode: the daily-Ap-like function g0 of the six 3-hourly entries ap[1..6] for each ApShape.
  std::array<std::array<double, 6>, kMaxApShapes> history_g0{};
};

/// The terms of Harmonics that GLOBE7 uses, each in every lane (built once per call for the quad expansions).
struct HarmonicsLanes {
  Lanes4 p10, p20, p30, p40, p50, p60;
  Lanes4 p11, p21, p31, p41, p51, p61;
  Lanes4 p22, p32, p42, p52, p62, p72;
  Lanes4 p33, p43, p63;
  Lanes4 cos_lst1, sin_lst1, cos_lst2, sin_lst2, cos_lst3, sin_lst3;
  Lanes4 cos_doy1, sin_doy1, cos_doy2, sin_doy2;
  Lanes4 cos_lon1, sin_lon1;
  Lanes4 cos_ut, sin_ut;
  Lanes4 cos_ut_lon2, sin_ut_lon2;
  Lanes4 df, dfa;
};
HarmonicsLanes harmonics_lanes(const Harmonics& h);

/// cos(DR (day - p)) and cos(2 DR (day - p)) for a prepared phase DR p (resp. 2 DR p).
inline double cos_day_minus(const Harmonics& h, const Phase& phase) {
  return h.cos_doy1 * phase.c + h.sin_doy1 * phase.s;
}
inline double cos_2day_minus(const Harmonics& h, const Phase& phase) {
  return h.cos_doy2 * phase.c + h.sin_doy2 * phase.s;
}

/// Builds the per-call terms. `ap_history` must be set when switches.ap_history.
Harmonics make_harmonics(const Nrlmsise00Input& input, const SwitchFactors& switches, const PreparedTables& tables);

/// Magnetic-activity function of a thermosphere table: APDF of the daily Ap, or APT, the exponentially weighted sum
/// over the ap history (SG0 of the distribution; zero for a table without decay constant p[51]).
double geomagnetic_activity(const ThermosphereTable& table, const Harmonics& h, const SwitchFactors& sw);

/// GLOBE7: G(L) of a thermosphere table (the relative variation; the caller multiplies by the table's mean).
double thermosphere_expansion(const ThermosphereTable& table, const Harmonics& h, const SwitchFactors& sw);
/// GLOBE7 of four tables at once (four SIMD lanes; each value is that of thermosphere_expansion to the bit): AVX2
/// where the processor has it (nrlmsise00_expansion_avx2.cpp), else the same code on SSE2.
std::array<double, 4> thermosphere_expansion_quad(const ThermosphereQuad& tables, const Harmonics& h,
                                                  const HarmonicsLanes& lanes, const SwitchFactors& sw);
/// The same always on the portable build (for the check that the AVX2 build gives the same bits).
std::array<double, 4> thermosphere_expansion_quad_portable(const ThermosphereQuad& tables, const Harmonics& h,
                                                           const HarmonicsLanes& lanes, const SwitchFactors& sw);
/// Whether thermosphere_expansion_quad runs the AVX2 build on this processor.
bool thermosphere_expansion_uses_avx2();

/// GLOB7S: G(L) of a lower-atmosphere table. `activity` is the magnetic-activity function of the thermosphere's
/// T_lb table (kPd row 3), which the model carries over to these expansions.
double lower_atmosphere_expansion(const LowerAtmosphereTable& table, const Harmonics& h, const SwitchFactors& sw,
                                  double activity);

}  // namespace dragfleet::astro::nrlmsise00_detail
