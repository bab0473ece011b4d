// The GLOBE7 quad kernel (nrlmsise00_expansion_kernel.hpp) compiled for AVX2 (this file alone gets -mavx2, not
// -mfma: astro/atmosphere/CMakeLists.txt), so that its four lanes are one 256-bit register. thermosphere_expansion_quad
// (nrlmsise00_harmonics.cpp) calls it only where the processor reports AVX2; the values are those of the portable
// build to the bit (Nrlmsise00Expansion.QuadLanesAreThePortableAndTheSingleTableValuesToTheBit).
#include "astro/atmosphere/nrlmsise00_expansion_kernel.hpp"

namespace dragfleet::astro::nrlmsise00_detail {

void expansion_quad_avx2(const ThermosphereQuad& tables, const HarmonicsLanes& lanes, const double* main,
                         const Lanes4* cross, const Lanes4* abs_main, bool history, const Lanes4& activity,
                         double* out) {
  expansion_quad_kernel(tables, lanes, main, cross, abs_main, history, activity, out);
}

}  // namespace dragfleet::astro::nrlmsise00_detail
