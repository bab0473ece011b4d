# Tests mirror the source tree: tests/<module>/<area>/test_<concept>.cpp, one executable per area.
foreach(dir astro estimator allocator command_gen planner3d controller sim storage services architecture web)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# Fuzz targets (DRAGFLEET_FUZZ=ON, clang) and, in a default build with clang++ on the PATH, the opt-in fuzz_smoke test.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
