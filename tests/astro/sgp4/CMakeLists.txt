dragfleet_test(test_astro_sgp4
  SOURCES test_sgp4_verification.cpp test_tle.cpp test_sgp4_propagator.cpp
  LINKS dragfleet_astro_sgp4)
