dragfleet_library(dragfleet_astro_elements
  SOURCES kepler_equation.cpp keplerian_conversion.cpp nonsingular_conversion.cpp brouwer_lyddane.cpp
          energy_mean_semi_major_axis.cpp
  PUBLIC_LINKS dragfleet_astro_time dragfleet_astro_core)
