# astro/: the physics core. Each area is its own static library (dragfleet_astro_<area>) with its dependencies
# declared; dragfleet_astro aggregates them. Areas, in dependency order:
#   core <- time <- frames <- elements <- gravity <- propagation <- relative
#   frames <- ephemeris (the Sun's position, the Earth's shadow)
#   time <- sgp4 (SGP4/SDP4, GP element sets, TLE text)
#   spaceweather, atmosphere, aero, forces (environment, drag/lift surface forces)
set(DRAGFLEET_ASTRO_AREAS core time frames ephemeris elements sgp4 gravity propagation relative spaceweather atmosphere aero forces)
foreach(area IN LISTS DRAGFLEET_ASTRO_AREAS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

add_library(dragfleet_astro INTERFACE)
foreach(area IN LISTS DRAGFLEET_ASTRO_AREAS)
  if(TARGET dragfleet_astro_${area})
    target_link_libraries(dragfleet_astro INTERFACE dragfleet_astro_${area})
  endif()
endforeach()
