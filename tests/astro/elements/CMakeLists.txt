dragfleet_test(test_astro_elements
  SOURCES test_kepler_equation.cpp test_keplerian_conversion.cpp test_nonsingular_conversion.cpp
          test_brouwer_lyddane.cpp test_brouwer_flatness.cpp
  LINKS dragfleet_astro_elements Boost::headers)
dragfleet_test(test_astro_elements_energy_mean_a
  SOURCES test_energy_mean_semi_major_axis.cpp
  LINKS dragfleet_astro_elements dragfleet_astro_propagation)
