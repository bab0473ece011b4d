#include "astro/atmosphere/nrlmsise00_thermosphere.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "astro/atmosphere/nrlmsise00_coefficients.hpp"
#include "astro/atmosphere/nrlmsise00_corrections.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::astro::nrlmsise00_detail {

namespace {

// Species masses [amu], thermal diffusion factors alpha and the altitudes below which the departures from
// diffusive equilibrium are applied (ALPHA and ALTL of GTS7).
constexpr double kMassHe = 4.0, kMassO = 16.0, kMassN2 = 28.0, kMassO2 = 32.0, kMassAr = 40.0, kMassH = 1.0,
                 kMassN = 14.0;
constexpr double kAlphaHe = -0.38, kAlphaAr = 0.17, kAlphaH = -0.38;  // 0 for the others
constexpr double kMixingCeilingHeKm = 200.0, kMixingCeilingOKm = 300.0, kMixingCeilingN2Km = 160.0,
                 kMixingCeilingO2Km = 250.0, kMixingCeilingArKm = 240.0, kMixingCeilingHKm = 320.0,
                 kMixingCeilingNKm = 450.0;
/// Above this altitude the lower-thermosphere node temperatures keep their means (variations do not matter for
/// the density there).
constexpr double kNodeVariationCeilingKm = 300.0;

// Rows of kPdm (per-species constants) and kPd (density expansions).
enum PdmRow { kPdmHe = 0, kPdmO, kPdmN2, kPdmO2, kPdmAr, kPdmH, kPdmN, kPdmHotO };
enum PdRow { kPdHe = 0, kPdO, kPdN2, kPdTlb, kPdO2, kPdAr, kPdH, kPdN, kPdHotO };

/// Diffusive density of a species at z, and the density "B" at its turbopause height z_h of the fictitious gas of
/// mass M - M_mix and alpha - 1 (Hedin 1987): the fully mixed density is B carried with the mean mass M_mix.
struct SpeciesProfile {
  double diffusive = 0.0;   //!< at z
  double turbopause = 0.0;  //!< B at z_h
  double mixed = 0.0;       //!< fully mixed density at z
};

/// Profile points at the turbopause heights, which repeat among the species (most are 105 km): each is computed once.
class TurbopausePoints {
 public:
  explicit TurbopausePoints(const ThermosphereProfile& profile) : profile_(profile) {}
  ThermosphereProfile::Point at(double z_km) {
    for (std::size_t i = 0; i < count_; ++i) {
      if (z_km_[i] == z_km) return points_[i];
    }
    const ThermosphereProfile::Point p = profile_.at(z_km);
    if (count_ < z_km_.size()) {
      z_km_[count_] = z_km;
      points_[count_++] = p;
    }
    return p;
  }

 private:
  const ThermosphereProfile& profile_;
  std::array<double, 8> z_km_{};
  std::array<ThermosphereProfile::Point, 8> points_{};
  std::size_t count_ = 0;
};

SpeciesProfile species_profile(const ThermosphereProfile& profile, const ThermosphereProfile::Point& at_z,
                               TurbopausePoints& turbopause, double n_lb, double mass, double alpha, double zh_km,
                               double mass_mixed, bool with_mixing, double alpha_mixed = 0.0) {
  SpeciesProfile s;
  s.diffusive = profile.density(at_z, n_lb, mass, alpha);
  if (with_mixing) {
    s.turbopause = profile.density(turbopause.at(zh_km), n_lb, mass - mass_mixed, alpha - 1.0);
    s.mixed = profile.density(at_z, s.turbopause, mass_mixed, alpha_mixed);
  }
  return s;
}

void require_physical(double t_inf, double t_lb, double shape) {
  if (!(t_inf > t_lb) || !(t_lb > 0.0) || !(shape > 0.0) || !std::isfinite(t_inf) || !std::isfinite(shape)) {
    throw NumericalError("NRLMSISE-00: unphysical thermosphere profile (T_inf = " + std::to_string(t_inf) +
                         " K, T_lb = " + std::to_string(t_lb) + " K, s = " + std::to_string(shape) + " /km)");
  }
}

}  // namespace

ThermosphereResult thermosphere(double z, const ModelContext& ctx, ThermosphereScope scope) {
  const PreparedTables& tables = ctx.tables;
  const SwitchFactors& switches = ctx.switches;
  const auto& sw = switches.main;
  const Harmonics& h = ctx.harmonics;
  const bool all_species = scope == ThermosphereScope::kAllSpecies;
  ThermosphereResult out;

  // G(L) of the tables this altitude needs, four at a time (thermosphere_expansion_quad: the values of the scalar
  // expansion to the bit): T_inf, the gradient, T_lb and N2; He, O, O2 and Ar; H, N and anomalous O. T_inf and the
  // gradient are only read where they vary (above z_a, above 72.5 km), H, N and O* only for all species.
  const HarmonicsLanes lanes = harmonics_lanes(h);
  const auto g_quad = [&](ThermosphereQuadIndex quad) {
    return thermosphere_expansion_quad(tables.quads[quad], h, lanes, switches);
  };
  const bool t_inf_varies = z > bates_junction_km();
  const bool gradient_varies = z > kMesosphereTopKm;
  const std::array<double, 4> g_temperatures_n2 = g_quad(kQuadTemperaturesN2);
  const std::array<double, 4> g_he_o_o2_ar = g_quad(kQuadHeOO2Ar);
  std::array<double, 4> g_h_n_hot_o{};
  if (all_species) g_h_n_hot_o = g_quad(kQuadHNHotO);
  const std::array<double, 2> g_temperature{g_temperatures_n2[0], g_temperatures_n2[1]};
  const std::array<double, 2> g_tlb_n2{g_temperatures_n2[2], g_temperatures_n2[3]};
  const std::array<double, 2> g_he_o{g_he_o_o2_ar[0], g_he_o_o2_ar[1]};
  const std::array<double, 2> g_o2_ar{g_he_o_o2_ar[2], g_he_o_o2_ar[3]};
  const std::array<double, 2> g_h_n{g_h_n_hot_o[0], g_h_n_hot_o[1]};
  const double g_hot_o = g_h_n_hot_o[2];

  // Exospheric temperature, T_lb and the gradient at z_lb; the variations of T_inf do not matter below z_a and
  // those of the gradient not below 72.5 km.
  out.t_inf_K = kPtm[0] * kPt[0];
  if (t_inf_varies) out.t_inf_K *= 1.0 + sw[16] * g_temperature[0];
  double gradient = kPtm[3] * kPs[0];
  if (gradient_varies) gradient *= 1.0 + sw[19] * g_temperature[1];
  const double t_lb = kPtm[1] * (1.0 + sw[17] * g_tlb_n2[0]) * kPd[kPdTlb][0];
  const double shape = gradient / (out.t_inf_K - t_lb);  // s of the Bates profile [1/km]
  require_physical(out.t_inf_K, t_lb, shape);

  // Lower-thermosphere nodes (110, 100, 90, 72.5 km): mean temperature / (1 - G(L)), and the gradient at 72.5 km.
  out.tlb_activity = geomagnetic_activity(tables.density[kPdTlb], h, switches);
  const auto g7s = [&](const LowerAtmosphereTable& table) {
    return lower_atmosphere_expansion(table, h, switches, out.tlb_activity);
  };
  const double t_node_bottom_mean = kPtm[4] * kPtl[3][0];
  auto& node_t = out.nodes.temperature_K;
  if (z < kNodeVariationCeilingKm) {
    node_t[0] = kPtm[6] * kPtl[0][0] / (1.0 - sw[18] * g7s(tables.lower_thermosphere[0]));
    node_t[1] = kPtm[2] * kPtl[1][0] / (1.0 - sw[18] * g7s(tables.lower_thermosphere[1]));
    node_t[2] = kPtm[7] * kPtl[2][0] / (1.0 - sw[18] * g7s(tables.lower_thermosphere[2]));
    node_t[3] = t_node_bottom_mean / (1.0 - sw[18] * sw[20] * g7s(tables.lower_thermosphere[3]));
    out.nodes.gradient_bottom_K_km = kPtm[8] * kPma[8][0] * (1.0 + sw[18] * sw[20] * g7s(tables.middle_atmosphere[8])) *
                                     node_t[3] * node_t[3] / (t_node_bottom_mean * t_node_bottom_mean);
  } else {
    node_t = {kPtm[6] * kPtl[0][0], kPtm[2] * kPtl[1][0], kPtm[7] * kPtl[2][0], t_node_bottom_mean};
    out.nodes.gradient_bottom_K_km = kPtm[8] * kPma[8][0];
  }

  // The lower spline serves altitudes below z_a and the turbopause heights of the species mixed at z (no species
  // mixes above the N ceiling, 450 km): above both it is not built.
  const bool needs_lower_spline = z < bates_junction_km() || z <= kMixingCeilingNKm;
  const ThermosphereProfile profile(out.t_inf_K, t_lb, shape, ctx.gravity, out.nodes, needs_lower_spline);
  const ThermosphereProfile::Point at_z = profile.at(z);
  out.temperature_K = at_z.temperature_K;
  TurbopausePoints turbopause(profile);

  const bool departures = sw[15] != 0.0;      // departures from diffusive equilibrium
  const double mass_mixed = kPdm[kPdmN2][4];  // mean molecular mass below the turbopause (28.95)
  const double dfa = h.dfa;
  const auto n_lb_of = [&](PdmRow pdm, PdRow pd, double g) {  // density at z_lb: mean exp(G(L))
    return kPdm[pdm][0] * std::exp(sw[21] * g) * kPd[pd][0];
  };

  // Turbopause height variation (latitude x annual) and the transition scale length shared by all species.
  const double zh_factor =
      kPdl[1][24] * (1.0 + sw[5] * kPdl[0][24] * h.p10 * cos_day_minus(h, tables.t_inf.annual_asym));
  const double zhm = kPdm[kPdmN2][3] * kPdl[1][5];

  // N2. Its turbopause density B28 also sets the mixing ratios of the other species at the ground (needed up to
  // the highest mixing ceiling, that of N).
  const SpeciesProfile n2 = species_profile(profile, at_z, turbopause, n_lb_of(kPdmN2, kPdN2, g_tlb_n2[1]), kMassN2, 0.0,
                                            kPdm[kPdmN2][2] * zh_factor, mass_mixed, z <= kMixingCeilingNKm);
  const double b28 = n2.turbopause;
  out.n_N2 = n2.diffusive;
  out.n_N2_mixed = n2.mixed;
  if (departures && z <= kMixingCeilingN2Km)
    out.n_N2 = turbopause_blend(n2.diffusive, n2.mixed, zhm, mass_mixed, kMassN2);

  // He: mixing, then the correction to the specified mixing ratio at the ground.
  {
    const bool mix = departures && z < kMixingCeilingHeKm;
    const SpeciesProfile he = species_profile(profile, at_z, turbopause, n_lb_of(kPdmHe, kPdHe, g_he_o[0]), kMassHe, kAlphaHe,
                                              kPdm[kPdmHe][2], mass_mixed, mix);
    out.n_He = he.diffusive;
    if (mix) {
      out.n_He = turbopause_blend(he.diffusive, he.mixed, zhm, mass_mixed, kMassHe);
      const double ratio = std::log(b28 * kPdm[kPdmHe][1] / he.turbopause);
      out.n_He *= chemistry_correction(z, ratio, kPdm[kPdmHe][5] * kPdl[1][1], kPdm[kPdmHe][4] * kPdl[1][0]);
    }
  }

  // O: mixing, dissociation (two scale lengths, F10.7-dependent ratio) and chemistry corrections.
  if (all_species) {
    const bool mix = departures && z <= kMixingCeilingOKm;
    const SpeciesProfile o =
        species_profile(profile, at_z, turbopause, n_lb_of(kPdmO, kPdO, g_he_o[1]), kMassO, 0.0, kPdm[kPdmO][2], mass_mixed, mix);
    out.n_O = o.diffusive;
    if (mix) {
      out.n_O = turbopause_blend(o.diffusive, o.mixed, zhm, mass_mixed, kMassO);
      const double ratio = kPdm[kPdmO][1] * kPdl[1][16] * (1.0 + sw[1] * kPdl[0][23] * dfa);
      out.n_O *= chemistry_correction2(z, ratio, kPdm[kPdmO][5] * kPdl[1][3], kPdm[kPdmO][4] * kPdl[1][2],
                                       kPdm[kPdmO][5] * kPdl[1][4]);
      out.n_O *= chemistry_correction(z, kPdm[kPdmO][3] * kPdl[1][14], kPdm[kPdmO][7] * kPdl[1][13],
                                      kPdm[kPdmO][6] * kPdl[1][12]);
    }
  }

  // O2: mixing and ground mixing ratio below its ceiling; the departure from diffusive equilibrium above z_lb
  // applies at every altitude.
  {
    const bool mix = departures && z <= kMixingCeilingO2Km;
    const SpeciesProfile o2 = species_profile(profile, at_z, turbopause, n_lb_of(kPdmO2, kPdO2, g_o2_ar[0]), kMassO2, 0.0,
                                              kPdm[kPdmO2][2], mass_mixed, mix);
    out.n_O2 = o2.diffusive;
    if (mix) {
      out.n_O2 = turbopause_blend(o2.diffusive, o2.mixed, zhm, mass_mixed, kMassO2);
      const double ratio = std::log(b28 * kPdm[kPdmO2][1] / o2.turbopause);
      out.n_O2 *= chemistry_correction(z, ratio, kPdm[kPdmO2][5] * kPdl[1][7], kPdm[kPdmO2][4] * kPdl[1][6]);
    }
    if (departures) {
      const double ratio = kPdm[kPdmO2][3] * kPdl[1][23] * (1.0 + sw[1] * kPdl[0][23] * dfa);
      out.n_O2 *= chemistry_correction2(z, ratio, kPdm[kPdmO2][7] * kPdl[1][22], kPdm[kPdmO2][6] * kPdl[1][21],
                                        kPdm[kPdmO2][7] * kPdl[0][22]);
    }
  }

  // Ar: mixing and ground mixing ratio.
  {
    const bool mix = departures && z <= kMixingCeilingArKm;
    const SpeciesProfile ar = species_profile(profile, at_z, turbopause, n_lb_of(kPdmAr, kPdAr, g_o2_ar[1]), kMassAr, kAlphaAr,
                                              kPdm[kPdmAr][2], mass_mixed, mix);
    out.n_Ar = ar.diffusive;
    if (mix) {
      out.n_Ar = turbopause_blend(ar.diffusive, ar.mixed, zhm, mass_mixed, kMassAr);
      const double ratio = std::log(b28 * kPdm[kPdmAr][1] / ar.turbopause);
      out.n_Ar *= chemistry_correction(z, ratio, kPdm[kPdmAr][5] * kPdl[1][9], kPdm[kPdmAr][4] * kPdl[1][8]);
    }
  }

  // H: mixing, ground mixing ratio and chemistry.
  if (all_species) {
    const bool mix = departures && z <= kMixingCeilingHKm;
    const SpeciesProfile hy = species_profile(profile, at_z, turbopause, n_lb_of(kPdmH, kPdH, g_h_n[0]), kMassH, kAlphaH,
                                              kPdm[kPdmH][2], mass_mixed, mix);
    out.n_H = hy.diffusive;
    if (mix) {
      out.n_H = turbopause_blend(hy.diffusive, hy.mixed, zhm, mass_mixed, kMassH);
      const double ratio = std::log(b28 * kPdm[kPdmH][1] * std::abs(kPdl[1][17]) / hy.turbopause);
      out.n_H *= chemistry_correction(z, ratio, kPdm[kPdmH][5] * kPdl[1][11], kPdm[kPdmH][4] * kPdl[1][10]);
      out.n_H *= chemistry_correction(z, kPdm[kPdmH][3] * kPdl[1][20], kPdm[kPdmH][7] * kPdl[1][19],
                                      kPdm[kPdmH][6] * kPdl[1][18]);
    }
  }

  // N: mixing, ground mixing ratio and chemistry.
  if (all_species) {
    const bool mix = departures && z <= kMixingCeilingNKm;
    const SpeciesProfile n =
        species_profile(profile, at_z, turbopause, n_lb_of(kPdmN, kPdN, g_h_n[1]), kMassN, 0.0, kPdm[kPdmN][2], mass_mixed, mix);
    out.n_N = n.diffusive;
    if (mix) {
      out.n_N = turbopause_blend(n.diffusive, n.mixed, zhm, mass_mixed, kMassN);
      const double ratio = std::log(b28 * kPdm[kPdmN][1] * std::abs(kPdl[0][2]) / n.turbopause);
      out.n_N *= chemistry_correction(z, ratio, kPdm[kPdmN][5] * kPdl[0][1], kPdm[kPdmN][4] * kPdl[0][0]);
      out.n_N *= chemistry_correction(z, kPdm[kPdmN][3] * kPdl[0][5], kPdm[kPdmN][7] * kPdl[0][4],
                                      kPdm[kPdmN][6] * kPdl[0][3]);
    }
  }

  // Anomalous (hot) oxygen: diffusive equilibrium at the constant temperature T_ho (the same lower-thermosphere
  // nodes below z_a), times exp(-(H_s / H_o) (exp(-(z - z_mho) / H_s) - 1)) with the shape height H_s and the
  // scale height H_o of O at T_ho and z_mho.
  if (all_species) {
    const double t_hot = kPdm[kPdmHotO][9] * kPdl[0][6];
    const ThermosphereProfile hot(t_hot, t_hot, shape, ctx.gravity, out.nodes, z < bates_junction_km());
    const double diffusive = hot.density(hot.at(z), n_lb_of(kPdmHotO, kPdHotO, g_hot_o), kMassO, 0.0);
    const double shape_height = kPdm[kPdmHotO][5];
    const double z_hot = kPdm[kPdmHotO][4];
    const double scale_height = scale_height_km(z_hot, kMassO, t_hot, ctx.gravity);
    out.n_anomalous_O =
        diffusive * std::exp(-shape_height / scale_height * (std::exp(-(z - z_hot) / shape_height) - 1.0));
  }

  out.rho_g_cm3 = kNrlmsise00AmuGrams * (kMassHe * out.n_He + kMassO * out.n_O + kMassN2 * out.n_N2 +
                                         kMassO2 * out.n_O2 + kMassAr * out.n_Ar + kMassH * out.n_H + kMassN * out.n_N);
  return out;
}

}  // namespace dragfleet::astro::nrlmsise00_detail
