// NRLMSISE-00's GLOBE7 four tables at a time (astro/atmosphere/nrlmsise00_harmonics.hpp,
// thermosphere_expansion_quad). Reference: an independent code path - the same kernel compiled for SSE2 (the
// portable build) - and each table alone in all four lanes. The AVX2 build is an optimisation only: its lanes must
// be the portable values to the bit, and no lane may depend on its neighbours (the ap-history masks, a duplicated
// table). The model's own published values are checked in test_nrlmsise00.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "astro/atmosphere/nrlmsise00_harmonics.hpp"

namespace dragfleet::astro::nrlmsise00_detail {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Nrlmsise00Expansion, QuadLanesAreThePortableAndTheSingleTableValuesToTheBit) {
  RecordProperty("avx2", thermosphere_expansion_uses_avx2() ? "yes" : "no (both paths are the portable build)");
  std::mt19937_64 rng(20261225);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const PreparedTables& tables = prepared_tables();
  int compared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Nrlmsise00Flags flags = trial % 2 == 0 ? Nrlmsise00Flags() : Nrlmsise00Flags::with_ap_history();
    if (trial % 5 == 0) {  // some terms off, or cross terms only
      flags.set(Nrlmsise00Switch(7), 0).set(Nrlmsise00Switch(11), 2).set(Nrlmsise00Switch(13), trial % 3);
    }
    Nrlmsise00Input in;
    in.day_of_year = 1 + static_cast<int>(365.0 * u(rng));
    in.ut_seconds = 86400.0 * u(rng);
    in.altitude_km = 100.0 + 800.0 * u(rng);
    in.latitude_deg = -90.0 + 180.0 * u(rng);
    in.longitude_deg = -180.0 + 360.0 * u(rng);
    in.local_solar_time_h = in.ut_seconds / 3600.0 + in.longitude_deg / 15.0;
    in.f107a = 65.0 + 200.0 * u(rng);
    in.f107 = 65.0 + 250.0 * u(rng);
    in.ap = 400.0 * u(rng) * u(rng);
    if (flags.uses_ap_history()) {
      std::array<double, 7> ap{};
      for (double& a : ap) a = 300.0 * u(rng) * u(rng);
      in.ap_history = ap;
    }
    const SwitchFactors sw = switch_factors(flags);
    const Harmonics h = make_harmonics(in, sw, tables);
    const HarmonicsLanes lanes = harmonics_lanes(h);
    for (const ThermosphereQuad& quad : tables.quads) {
      const std::array<double, 4> fast = thermosphere_expansion_quad(quad, h, lanes, sw);
      const std::array<double, 4> portable = thermosphere_expansion_quad_portable(quad, h, lanes, sw);
      for (std::size_t k = 0; k < 4; ++k) {
        ASSERT_TRUE(same_bits(fast[k], portable[k])) << "trial " << trial << " lane " << k << ": " << fast[k]
                                                     << " vs " << portable[k];
        const double alone = thermosphere_expansion(quad.tables[k], h, sw);
        ASSERT_TRUE(same_bits(fast[k], alone)) << "trial " << trial << " lane " << k;
        ASSERT_TRUE(std::isfinite(alone));
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 400 * kQuadCount * 4);
}

}  // namespace
}  // namespace dragfleet::astro::nrlmsise00_detail
