# Per-target build settings of dragfleet: warnings and sanitizers are attached to targets, not set globally.
function(dragfleet_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wpedantic)
  if(DRAGFLEET_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# dragfleet_library(NAME SOURCES ... [PUBLIC_LINKS ...] [PRIVATE_LINKS ...])
# A static library whose headers are included as "module/area/file.hpp" from the repository root.
function(dragfleet_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINKS;PRIVATE_LINKS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LINKS} PRIVATE ${ARG_PRIVATE_LINKS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  dragfleet_target_options(${name})
endfunction()

# dragfleet_test(NAME SOURCES ... LINKS ... [LABELS ...])
# One GoogleTest executable; every TEST is registered with ctest (label "unit" unless told otherwise).
function(dragfleet_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINKS} GTest::gtest GTest::gtest_main)
  # Test support headers are included from the source root ("tests/temp_dir.hpp").
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE DRAGFLEET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                             DRAGFLEET_DATA_DIR="${DRAGFLEET_DATA_DIR}"
                                             DRAGFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  dragfleet_target_options(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

# dragfleet_bench(NAME SOURCES ... LINKS ...)
function(dragfleet_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINKS} benchmark::benchmark benchmark::benchmark_main)
  dragfleet_target_options(${name})
endfunction()
