# astro/sgp4: SGP4/SDP4 (Vallado et al., AIAA 2006-6753), the GP element set and the TLE text format.
dragfleet_library(dragfleet_astro_sgp4
  SOURCES sgp4_gravity_model.cpp sgp4_status.cpp gp_element_set.cpp sgp4_deep_space.cpp sgp4_propagator.cpp
          tle.cpp
  PUBLIC_LINKS dragfleet_astro_time dragfleet_astro_core)
