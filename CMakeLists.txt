cmake_minimum_required(VERSION 3.25)
project(dragfleet VERSION 0.1.0 LANGUAGES CXX)

# C++20 everywhere, no compiler extensions; flags are set per target (cmake/DragfleetTarget.cmake), never globally.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DRAGFLEET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DRAGFLEET_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DRAGFLEET_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(DRAGFLEET_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; instruments every library)" OFF)
if(DRAGFLEET_FUZZ)
  # The one global exception to per-target flags: libFuzzer needs every library it calls instrumented
  # (coverage + ASan/UBSan), the same sanitizers as DRAGFLEET_SANITIZE (cmake/DragfleetTarget.cmake).
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DRAGFLEET_FUZZ=ON needs clang++ (libFuzzer); CMAKE_CXX_COMPILER is ${CMAKE_CXX_COMPILER} "
                        "(${CMAKE_CXX_COMPILER_ID}). Configure a separate build dir with CXX=clang++, e.g. deploy/fuzz.sh.")
  endif()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DragfleetTarget)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

# Where the program finds its model data at run time (space weather, ...); overridable by option/env at the edge.
set(DRAGFLEET_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data" CACHE PATH "Directory of dragfleet's data files")

# Modules, in dependency order: astro <- estimator/allocator/command_gen/planner3d <- sim <- services; storage <- services.
add_subdirectory(astro)
add_subdirectory(estimator)
add_subdirectory(allocator)
add_subdirectory(command_gen)
add_subdirectory(planner3d)
add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(storage)
add_subdirectory(services)

if(DRAGFLEET_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(DRAGFLEET_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
