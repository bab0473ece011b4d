# dragfleet_astro_atmosphere: thermosphere models behind the Atmosphere interface (atmosphere.hpp).
# NRLMSISE-00: the coefficient tables (data/nrlmsise00/coefficients.txt) become a generated source at build time;
# the model never reads a file at run time.
set(NRLMSISE00_COEFFICIENTS_INPUT ${PROJECT_SOURCE_DIR}/data/nrlmsise00/coefficients.txt)
set(NRLMSISE00_COEFFICIENTS_SOURCE ${PROJECT_BINARY_DIR}/generated/astro/atmosphere/nrlmsise00_coefficients_data.cpp)
add_custom_command(
  OUTPUT ${NRLMSISE00_COEFFICIENTS_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${NRLMSISE00_COEFFICIENTS_INPUT} -DOUTPUT=${NRLMSISE00_COEFFICIENTS_SOURCE}
          -DHEADER=astro/atmosphere/nrlmsise00_coefficients.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/nrlmsise00_embed_coefficients.cmake
  DEPENDS ${NRLMSISE00_COEFFICIENTS_INPUT} ${CMAKE_CURRENT_SOURCE_DIR}/nrlmsise00_embed_coefficients.cmake
  COMMENT "Embedding NRLMSISE-00 coefficients"
  VERBATIM)

set(DRAGFLEET_ASTRO_ATMOSPHERE_SOURCES
  nrlmsise00.cpp
  nrlmsise00_harmonics.cpp
  nrlmsise00_expansion_avx2.cpp
  nrlmsise00_profiles.cpp
  nrlmsise00_thermosphere.cpp
  nrlmsise00_lower_atmosphere.cpp
  nrlmsise00_atmosphere.cpp
  ${NRLMSISE00_COEFFICIENTS_SOURCE}
  exponential_atmosphere.cpp
  analytic_density.cpp
)

dragfleet_library(dragfleet_astro_atmosphere
  SOURCES ${DRAGFLEET_ASTRO_ATMOSPHERE_SOURCES}
  PUBLIC_LINKS dragfleet_astro_frames
  PRIVATE_LINKS dragfleet_astro_elements)

# The GLOBE7 quad kernel in one 256-bit register where the processor has AVX2 (chosen at run time in
# nrlmsise00_harmonics.cpp). Only this file: no FMA, so that every lane keeps the scalar expansion's roundings.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(nrlmsise00_expansion_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma")
  # The portable copy's lambdas pass 256-bit vectors by value: inlined, internal linkage, so the calling convention
  # GCC notes there (-Wpsabi: it differs with and without AVX) is never crossed.
  set_source_files_properties(nrlmsise00_harmonics.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
endif()
