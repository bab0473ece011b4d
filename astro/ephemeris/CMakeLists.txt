# dragfleet_astro_ephemeris: the Sun's position (Astronomical Almanac low-precision formulae) and the Earth's shadow
# (conical umbra/penumbra). Pure.
dragfleet_library(dragfleet_astro_ephemeris
  SOURCES sun_position.cpp eclipse.cpp
  PUBLIC_LINKS dragfleet_astro_frames)
