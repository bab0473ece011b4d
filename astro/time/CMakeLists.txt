dragfleet_library(dragfleet_astro_time
  SOURCES epoch.cpp leap_seconds.cpp earth_rotation.cpp earth_orientation_parameters.cpp
  PUBLIC_LINKS dragfleet_astro_core)
