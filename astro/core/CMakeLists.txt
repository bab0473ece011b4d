find_package(Threads REQUIRED)
dragfleet_library(dragfleet_astro_core
  SOURCES parallel_for.cpp
  PUBLIC_LINKS Eigen3::Eigen Threads::Threads)
