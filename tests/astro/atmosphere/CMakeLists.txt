set(TEST_ASTRO_ATMOSPHERE_SOURCES
  test_nrlmsise00.cpp
  test_nrlmsise00_spline.cpp
  test_nrlmsise00_expansion.cpp
  test_nrlmsise00_atmosphere.cpp
  test_exponential_atmosphere.cpp
  test_analytic_density.cpp
)
dragfleet_test(test_astro_atmosphere
  SOURCES ${TEST_ASTRO_ATMOSPHERE_SOURCES}
  LINKS dragfleet_astro_atmosphere)
