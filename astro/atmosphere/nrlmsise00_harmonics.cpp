#include "astro/atmosphere/nrlmsise00_harmonics.hpp"
#include "astro/atmosphere/nrlmsise00_expansion_kernel.hpp"

#include <algorithm>
#include <cmath>

namespace dragfleet::astro::nrlmsise00_detail {

namespace {

Phase phase_of(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

/// cos(a - b) from cos/sin of a and the prepared phase b.
inline double cos_minus(double cos_a, double sin_a, const Phase& b) { return cos_a * b.c + sin_a * b.s; }

/// Index of `shape` in the list of distinct shapes, appended if new.
int shape_index(PreparedTables& tables, const ApShape& shape) {
  for (int i = 0; i < tables.ap_shape_count; ++i) {
    const ApShape& known = tables.ap_shapes[static_cast<std::size_t>(i)];
    if (known.daily_rate == shape.daily_rate && known.daily_weight == shape.daily_weight &&
        known.history_rate == shape.history_rate && known.history_weight == shape.history_weight) {
      return i;
    }
  }
  tables.ap_shapes[static_cast<std::size_t>(tables.ap_shape_count)] = shape;
  return tables.ap_shape_count++;
}

ThermosphereTable prepare_thermosphere(const ThermosphereExpansion& p, PreparedTables& tables) {
  ThermosphereTable t;
  t.p = &p;
  t.annual_asym = phase_of(kDayToRad * p[13]);
  t.semiannual_sym = phase_of(2.0 * kDayToRad * p[17]);
  t.annual_sym = phase_of(kDayToRad * p[31]);
  t.semiannual_asym = phase_of(2.0 * kDayToRad * p[38]);
  t.ut = phase_of(kSecondToRad * p[71]);
  t.ut_longitude = phase_of(kSecondToRad * p[79]);
  t.daily_ap_lst = phase_of(kHourToRad * p[124]);
  t.daily_ap_lon = phase_of(kDegToRad * p[63]);
  t.daily_ap_lon_annual = phase_of(kDegToRad * p[118]);
  t.daily_ap_ut = phase_of(kSecondToRad * p[75]);
  t.history_ap_lst = phase_of(kHourToRad * p[131]);
  t.history_ap_lon = phase_of(kDegToRad * p[97]);
  t.history_ap_lon_annual = phase_of(kDegToRad * p[136]);
  t.history_ap_ut = phase_of(kSecondToRad * p[58]);
  // The distribution guards the daily-Ap rate against a negative value (1e-5) and the history rate against values
  // below 1e-4 (it overwrites p[24]); both are used as magnitudes.
  ApShape shape;
  shape.daily_rate = p[43] < 0.0 ? 1.0e-5 : p[43];
  shape.daily_weight = p[44];
  shape.history_rate = std::max(p[24], 1.0e-4);
  shape.history_weight = p[25];
  t.ap_shape = shape_index(tables, shape);
  return t;
}

LowerAtmosphereTable prepare_lower(const LowerAtmosphereExpansion& p) {
  LowerAtmosphereTable t;
  t.p = &p;
  t.annual_asym = phase_of(kDayToRad * p[13]);
  t.semiannual_sym = phase_of(2.0 * kDayToRad * p[17]);
  t.annual_sym = phase_of(kDayToRad * p[31]);
  t.semiannual_asym = phase_of(2.0 * kDayToRad * p[38]);
  t.lon_annual_asym = phase_of(kDayToRad * p[81]);
  t.lon_semiannual_asym = phase_of(2.0 * kDayToRad * p[86]);
  t.lon_annual_sym = phase_of(kDayToRad * p[84]);
  t.lon_semiannual_sym = phase_of(2.0 * kDayToRad * p[88]);
  return t;
}

PreparedTables build_tables() {
  PreparedTables tables;
  tables.t_inf = prepare_thermosphere(kPt, tables);
  tables.gradient = prepare_thermosphere(kPs, tables);
  for (std::size_t i = 0; i < kPd.size(); ++i) tables.density[i] = prepare_thermosphere(kPd[i], tables);
  for (std::size_t i = 0; i < kPtl.size(); ++i) tables.lower_thermosphere[i] = prepare_lower(kPtl[i]);
  for (std::size_t i = 0; i < kPma.size(); ++i) tables.middle_atmosphere[i] = prepare_lower(kPma[i]);
  // Indices of kPd rows (nrlmsise00_thermosphere.cpp): He 0, O 1, N2 2, T_lb 3, O2 4, Ar 5, H 6, N 7, anomalous O 8.
  const auto& d = tables.density;
  tables.quads[kQuadTemperaturesN2] = make_thermosphere_quad(tables.t_inf, tables.gradient, d[3], d[2]);
  tables.quads[kQuadHeOO2Ar] = make_thermosphere_quad(d[0], d[1], d[4], d[5]);
  tables.quads[kQuadHNHotO] = make_thermosphere_quad(d[6], d[7], d[8], d[8]);
  return tables;
}

/// The model's response to magnetic activity a = Ap - 4 (G0 of the distribution; APDF for the daily Ap):
/// linear for small a, levelling to slope `weight` for large a with e-folding 1 / rate.
inline double ap_response(double a_minus_4, double rate, double weight) {
  return a_minus_4 + (weight - 1.0) * (a_minus_4 + (std::exp(-rate * a_minus_4) - 1.0) / rate);
}

}  // namespace

SwitchFactors switch_factors(const Nrlmsise00Flags& flags) {
  SwitchFactors sw;
  for (int i = 1; i <= Nrlmsise00Flags::kSwitchCount; ++i) {
    const int value = flags.get(static_cast<Nrlmsise00Switch>(i));
    const auto k = static_cast<std::size_t>(i);
    sw.main[k] = value == 1 ? 1.0 : (value == -1 ? -1.0 : 0.0);
    sw.cross[k] = value != 0 ? 1.0 : 0.0;
  }
  sw.ap_history = flags.uses_ap_history();
  for (std::size_t k = 0; k < sw.main.size(); ++k) {
    const double m = std::abs(sw.main[k]), c = sw.cross[k];
    sw.abs_main_lanes[k] = Lanes4{m, m, m, m};
    sw.cross_lanes[k] = Lanes4{c, c, c, c};
  }
  return sw;
}

const PreparedTables& prepared_tables() {
  static const PreparedTables tables = build_tables();
  return tables;
}

Harmonics make_harmonics(const Nrlmsise00Input& in, const SwitchFactors& sw, const PreparedTables& tables) {
  Harmonics h{};
  // Legendre functions of x = sin(lat), with s = cos(lat): closed forms to degree 5, then the recurrence
  // (n - m + 1) P_{n+1}^m = (2n + 1) x P_n^m - (n + m) P_{n-1}^m.
  const double x = std::sin(kDegToRad * in.latitude_deg);
  const double s = std::cos(kDegToRad * in.latitude_deg);
  const double x2 = x * x, x4 = x2 * x2, s2 = s * s;
  h.p10 = x;
  h.p20 = 0.5 * (3.0 * x2 - 1.0);
  h.p30 = 0.5 * (5.0 * x * x2 - 3.0 * x);
  h.p40 = (35.0 * x4 - 30.0 * x2 + 3.0) / 8.0;
  h.p50 = (63.0 * x4 * x - 70.0 * x2 * x + 15.0 * x) / 8.0;
  h.p60 = (11.0 * x * h.p50 - 5.0 * h.p40) / 6.0;
  h.p11 = s;
  h.p21 = 3.0 * x * s;
  h.p31 = 1.5 * (5.0 * x2 - 1.0) * s;
  h.p41 = 2.5 * (7.0 * x2 * x - 3.0 * x) * s;
  h.p51 = 1.875 * (21.0 * x4 - 14.0 * x2 + 1.0) * s;
  h.p61 = (11.0 * x * h.p51 - 6.0 * h.p41) / 5.0;
  h.p22 = 3.0 * s2;
  h.p32 = 15.0 * s2 * x;
  h.p42 = 7.5 * (7.0 * x2 - 1.0) * s2;
  h.p52 = 3.0 * x * h.p42 - 2.0 * h.p32;
  h.p62 = (11.0 * x * h.p52 - 7.0 * h.p42) / 4.0;
  h.p72 = (13.0 * x * h.p62 - 8.0 * h.p52) / 5.0;
  h.p33 = 15.0 * s2 * s;
  h.p43 = 105.0 * s2 * s * x;
  const double p53 = (9.0 * x * h.p43 - 7.0 * h.p33) / 2.0;
  h.p63 = (11.0 * x * p53 - 8.0 * h.p43) / 3.0;

  // Local time harmonics (multiple angles by the Chebyshev recurrences).
  h.cos_lst1 = std::cos(kHourToRad * in.local_solar_time_h);
  h.sin_lst1 = std::sin(kHourToRad * in.local_solar_time_h);
  h.cos_lst2 = 2.0 * h.cos_lst1 * h.cos_lst1 - 1.0;
  h.sin_lst2 = 2.0 * h.sin_lst1 * h.cos_lst1;
  h.cos_lst3 = h.cos_lst2 * h.cos_lst1 - h.sin_lst2 * h.sin_lst1;
  h.sin_lst3 = h.sin_lst2 * h.cos_lst1 + h.cos_lst2 * h.sin_lst1;

  // The day of year changes once a day: this thread's last one is kept.
  thread_local int memo_day = 0;
  thread_local double memo_cos_doy = 1.0, memo_sin_doy = 0.0;
  if (in.day_of_year != memo_day) {
    const double day = static_cast<double>(in.day_of_year);
    memo_cos_doy = std::cos(kDayToRad * day);
    memo_sin_doy = std::sin(kDayToRad * day);
    memo_day = in.day_of_year;
  }
  h.cos_doy1 = memo_cos_doy;
  h.sin_doy1 = memo_sin_doy;
  h.cos_doy2 = 2.0 * h.cos_doy1 * h.cos_doy1 - 1.0;
  h.sin_doy2 = 2.0 * h.sin_doy1 * h.cos_doy1;

  h.cos_lon1 = std::cos(kDegToRad * in.longitude_deg);
  h.sin_lon1 = std::sin(kDegToRad * in.longitude_deg);
  const double cos_lon2 = 2.0 * h.cos_lon1 * h.cos_lon1 - 1.0;
  const double sin_lon2 = 2.0 * h.sin_lon1 * h.cos_lon1;
  h.cos_ut = std::cos(kSecondToRad * in.ut_seconds);
  h.sin_ut = std::sin(kSecondToRad * in.ut_seconds);
  h.cos_ut_lon2 = h.cos_ut * cos_lon2 - h.sin_ut * sin_lon2;
  h.sin_ut_lon2 = h.sin_ut * cos_lon2 + h.cos_ut * sin_lon2;

  h.df = in.f107 - in.f107a;
  h.dfa = in.f107a - 150.0;
  h.abs_latitude_deg = std::abs(in.latitude_deg);
  // The magnetic-activity functions depend on the table only through its ApShape: evaluated once per shape, and
  // only when the indices differ from this thread's last call (they change every 3 hours at most).
  if (!sw.ap_history) {
    thread_local bool memo_valid = false;
    thread_local double memo_ap = 0.0;
    thread_local std::array<double, kMaxApShapes> memo_activity{};
    if (!memo_valid || in.ap != memo_ap) {
      for (int k = 0; k < tables.ap_shape_count; ++k) {
        const ApShape& shape = tables.ap_shapes[static_cast<std::size_t>(k)];
        memo_activity[static_cast<std::size_t>(k)] = ap_response(in.ap - 4.0, shape.daily_rate, shape.daily_weight);
      }
      memo_ap = in.ap;
      memo_valid = true;
    }
    h.daily_activity = memo_activity;
  } else {
    const std::array<double, 7>& ap = *in.ap_history;
    thread_local bool memo_valid = false;
    thread_local std::array<double, 7> memo_ap{};
    thread_local std::array<std::array<double, 6>, kMaxApShapes> memo_g0{};
    if (!memo_valid || ap != memo_ap) {
      for (int k = 0; k < tables.ap_shape_count; ++k) {
        const ApShape& shape = tables.ap_shapes[static_cast<std::size_t>(k)];
        for (std::size_t j = 0; j < 6; ++j) {
          memo_g0[static_cast<std::size_t>(k)][j] =
              ap_response(ap[j + 1] - 4.0, shape.history_rate, shape.history_weight);
        }
      }
      memo_ap = ap;
      memo_valid = true;
    }
    h.history_g0 = memo_g0;
  }
  return h;
}

double geomagnetic_activity(const ThermosphereTable& table, const Harmonics& h, const SwitchFactors& sw) {
  const ThermosphereExpansion& p = *table.p;
  if (!sw.ap_history) return h.daily_activity[static_cast<std::size_t>(table.ap_shape)];
  if (p[51] == 0.0) return 0.0;
  // Weight of one 3-hour step back in time: exp(-3 h * decay rate), the rate depending on |latitude|.
  const double ex =
      std::min(std::exp(-10800.0 * std::abs(p[51]) / (1.0 + p[138] * (45.0 - h.abs_latitude_deg))), 0.99999);
  const double ex2 = ex * ex, ex3 = ex2 * ex, ex4 = ex2 * ex2, ex8 = ex4 * ex4, ex12 = ex8 * ex4;
  const double ex19 = ex12 * ex4 * ex3;
  const std::array<double, 6>& g = h.history_g0[static_cast<std::size_t>(table.ap_shape)];
  // ap[1..4] weighted ex^0..ex^3; the 8-interval means ap[5] and ap[6] weighted ex^4..ex^11 and ex^12..ex^19,
  // normalised by the model's SUMEX.
  const double eight_steps = (1.0 - ex8) / (1.0 - ex);
  const double weighted = g[0] + (g[1] * ex + g[2] * ex2 + g[3] * ex3 + (g[4] * ex4 + g[5] * ex12) * eight_steps);
  const double normalisation = 1.0 + (1.0 - ex19) / (1.0 - ex) * std::sqrt(ex);
  return weighted / normalisation;
}

ThermosphereQuad make_thermosphere_quad(const ThermosphereTable& a, const ThermosphereTable& b,
                                        const ThermosphereTable& c, const ThermosphereTable& d) {
  ThermosphereQuad t;
  t.tables = {a, b, c, d};
  for (std::size_t i = 0; i < 150; ++i) t.p[i] = Lanes4{(*a.p)[i], (*b.p)[i], (*c.p)[i], (*d.p)[i]};
  for (std::size_t k = 0; k < 4; ++k) t.history_terms[k] = (*t.tables[k].p)[51] != 0.0;
  const auto quad = [&](Phase ThermosphereTable::*m) {
    return PhaseQuad{Lanes4{(a.*m).c, (b.*m).c, (c.*m).c, (d.*m).c}, Lanes4{(a.*m).s, (b.*m).s, (c.*m).s, (d.*m).s}};
  };
  t.annual_asym = quad(&ThermosphereTable::annual_asym);
  t.semiannual_sym = quad(&ThermosphereTable::semiannual_sym);
  t.annual_sym = quad(&ThermosphereTable::annual_sym);
  t.semiannual_asym = quad(&ThermosphereTable::semiannual_asym);
  t.ut = quad(&ThermosphereTable::ut);
  t.ut_longitude = quad(&ThermosphereTable::ut_longitude);
  t.daily_ap_lst = quad(&ThermosphereTable::daily_ap_lst);
  t.daily_ap_lon = quad(&ThermosphereTable::daily_ap_lon);
  t.daily_ap_lon_annual = quad(&ThermosphereTable::daily_ap_lon_annual);
  t.daily_ap_ut = quad(&ThermosphereTable::daily_ap_ut);
  t.history_ap_lst = quad(&ThermosphereTable::history_ap_lst);
  t.history_ap_lon = quad(&ThermosphereTable::history_ap_lon);
  t.history_ap_lon_annual = quad(&ThermosphereTable::history_ap_lon_annual);
  t.history_ap_ut = quad(&ThermosphereTable::history_ap_ut);
  return t;
}

HarmonicsLanes harmonics_lanes(const Harmonics& h) {
  // (each lane set in place: a lambda returning the 256-bit vector would change its calling convention with AVX)
  const auto all = [](Lanes4& lanes, double v) { lanes = Lanes4{v, v, v, v}; };
  HarmonicsLanes l;
  all(l.p10, h.p10); all(l.p20, h.p20); all(l.p30, h.p30); all(l.p40, h.p40); all(l.p50, h.p50); all(l.p60, h.p60);
  all(l.p11, h.p11); all(l.p21, h.p21); all(l.p31, h.p31); all(l.p41, h.p41); all(l.p51, h.p51); all(l.p61, h.p61);
  all(l.p22, h.p22); all(l.p32, h.p32); all(l.p42, h.p42); all(l.p52, h.p52); all(l.p62, h.p62); all(l.p72, h.p72);
  all(l.p33, h.p33); all(l.p43, h.p43); all(l.p63, h.p63); all(l.cos_lst1, h.cos_lst1); all(l.sin_lst1, h.sin_lst1);
  all(l.cos_lst2, h.cos_lst2); all(l.sin_lst2, h.sin_lst2); all(l.cos_lst3, h.cos_lst3); all(l.sin_lst3, h.sin_lst3);
  all(l.cos_doy1, h.cos_doy1); all(l.sin_doy1, h.sin_doy1); all(l.cos_doy2, h.cos_doy2); all(l.sin_doy2, h.sin_doy2);
  all(l.cos_lon1, h.cos_lon1); all(l.sin_lon1, h.sin_lon1); all(l.cos_ut, h.cos_ut); all(l.sin_ut, h.sin_ut);
  all(l.cos_ut_lon2, h.cos_ut_lon2); all(l.sin_ut_lon2, h.sin_ut_lon2); all(l.df, h.df); all(l.dfa, h.dfa);
  return l;
}

// The AVX2 build of the kernel (nrlmsise00_expansion_avx2.cpp).
void expansion_quad_avx2(const ThermosphereQuad& tables, const HarmonicsLanes& lanes, const double* main,
                         const Lanes4* cross, const Lanes4* abs_main, bool history, const Lanes4& activity,
                         double* out);

namespace {

using QuadKernel = void (*)(const ThermosphereQuad&, const HarmonicsLanes&, const double*, const Lanes4*,
                            const Lanes4*, bool, const Lanes4&, double*);

std::array<double, 4> expand_quad(QuadKernel kernel, const ThermosphereQuad& tables, const Harmonics& h,
                                  const HarmonicsLanes& lanes, const SwitchFactors& sw) {
  const Lanes4 activity{geomagnetic_activity(tables.tables[0], h, sw), geomagnetic_activity(tables.tables[1], h, sw),
                        geomagnetic_activity(tables.tables[2], h, sw), geomagnetic_activity(tables.tables[3], h, sw)};
  std::array<double, 4> out{};
  kernel(tables, lanes, sw.main.data(), sw.cross_lanes.data(), sw.abs_main_lanes.data(), sw.ap_history, activity,
         out.data());
  return out;
}

}  // namespace

std::array<double, 4> thermosphere_expansion_quad_portable(const ThermosphereQuad& tables, const Harmonics& h,
                                                           const HarmonicsLanes& lanes, const SwitchFactors& sw) {
  return expand_quad(&expansion_quad_kernel, tables, h, lanes, sw);
}

bool thermosphere_expansion_uses_avx2() {
#if defined(__x86_64__) || defined(__i386__)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
#else
  return false;
#endif
}

std::array<double, 4> thermosphere_expansion_quad(const ThermosphereQuad& tables, const Harmonics& h,
                                                  const HarmonicsLanes& lanes, const SwitchFactors& sw) {
  return expand_quad(thermosphere_expansion_uses_avx2() ? &expansion_quad_avx2 : &expansion_quad_kernel, tables, h,
                     lanes, sw);
}

double thermosphere_expansion(const ThermosphereTable& table, const Harmonics& h, const SwitchFactors& sw) {
  return thermosphere_expansion_quad(make_thermosphere_quad(table, table, table, table), h, harmonics_lanes(h), sw)[0];
}

double lower_atmosphere_expansion(const LowerAtmosphereTable& table, const Harmonics& h, const SwitchFactors& sw,
                                  double activity) {
  const LowerAtmosphereExpansion& p = *table.p;
  const auto& main = sw.main;
  const auto& cross = sw.cross;
  const double cd14 = cos_minus(h.cos_doy1, h.sin_doy1, table.annual_asym);
  const double cd18 = cos_minus(h.cos_doy2, h.sin_doy2, table.semiannual_sym);
  const double cd32 = cos_minus(h.cos_doy1, h.sin_doy1, table.annual_sym);
  const double cd39 = cos_minus(h.cos_doy2, h.sin_doy2, table.semiannual_asym);
  const double annual_cross = cd14 * cross[5];

  std::array<double, 14> t{};
  t[0] = p[21] * h.dfa;  // F10.7
  t[1] = p[1] * h.p20 + p[2] * h.p40 + p[22] * h.p60 + p[26] * h.p10 + p[14] * h.p30 + p[59] * h.p50;
  t[2] = (p[18] + p[47] * h.p20 + p[29] * h.p40) * cd32;         // symmetrical annual
  t[3] = (p[15] + p[16] * h.p20 + p[30] * h.p40) * cd18;         // symmetrical semiannual
  t[4] = (p[9] * h.p10 + p[10] * h.p30 + p[20] * h.p50) * cd14;  // asymmetrical annual
  t[5] = p[37] * h.p10 * cd39;                                   // asymmetrical semiannual
  if (main[7] != 0.0) {                                          // diurnal
    const double a = p[3] * h.p11 + p[4] * h.p31 + p[11] * h.p21 * annual_cross;
    const double b = p[6] * h.p11 + p[7] * h.p31 + p[12] * h.p21 * annual_cross;
    t[6] = a * h.cos_lst1 + b * h.sin_lst1;
  }
  if (main[8] != 0.0) {  // semidiurnal
    const double a = p[5] * h.p22 + p[41] * h.p42 + (p[23] * h.p32 + p[35] * h.p52) * annual_cross;
    const double b = p[8] * h.p22 + p[42] * h.p42 + (p[33] * h.p32 + p[36] * h.p52) * annual_cross;
    t[7] = a * h.cos_lst2 + b * h.sin_lst2;
  }
  if (main[14] != 0.0) t[13] = p[39] * h.p33 * h.sin_lst3 + p[40] * h.p33 * h.cos_lst3;  // terdiurnal
  if (main[9] != 0.0) {  // magnetic activity (of the T_lb table)
    t[8] = sw.ap_history ? p[50] * activity + p[96] * h.p20 * activity * cross[2]
                         : activity * (p[32] + p[45] * h.p20 * cross[2]);
  }
  if (main[10] != 0.0 && main[11] != 0.0) {  // longitudinal, with seasonal modulation
    const double season = 1.0 +
                          h.p10 * (p[80] * cross[5] * cos_minus(h.cos_doy1, h.sin_doy1, table.lon_annual_asym) +
                                   p[85] * cross[6] * cos_minus(h.cos_doy2, h.sin_doy2, table.lon_semiannual_asym)) +
                          p[83] * cross[3] * cos_minus(h.cos_doy1, h.sin_doy1, table.lon_annual_sym) +
                          p[87] * cross[4] * cos_minus(h.cos_doy2, h.sin_doy2, table.lon_semiannual_sym);
    const double a = p[64] * h.p21 + p[65] * h.p41 + p[66] * h.p61 + p[74] * h.p11 + p[75] * h.p31 + p[76] * h.p51;
    const double b = p[90] * h.p21 + p[91] * h.p41 + p[92] * h.p61 + p[77] * h.p11 + p[78] * h.p31 + p[79] * h.p51;
    t[10] = season * (a * h.cos_lon1 + b * h.sin_lon1);
  }
  double g = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) g += std::abs(main[i + 1]) * t[i];
  return g;
}

}  // namespace dragfleet::astro::nrlmsise00_detail
