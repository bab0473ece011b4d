# tests/fuzz: libFuzzer targets over the text entry points of dragfleet (see README.md here).
#
#  - DRAGFLEET_FUZZ=ON (clang++ only; the top-level CMakeLists instruments every library with
#    -fsanitize=address,undefined,fuzzer-no-link): one executable per target, linked with -fsanitize=fuzzer, the
#    umbrella target `fuzz_targets`, and one ctest `fuzz_short_<target>` each (label "fuzz", 30 s on a copy of its
#    corpus) -- the fuzz build dir has only these targets built, so run it with `ctest -L fuzz`.
#  - default build (GCC): if clang++ is on the PATH, one ctest `fuzz_smoke` (label "fuzz") that runs
#    deploy/fuzz.sh 30 (a second, separate clang + sanitizer build). It needs ~10 min of build on 2 cores, so it is
#    opt-in: without DRAGFLEET_FUZZ_SMOKE=1 in the environment it reports "skipped" at once.
#    Run: DRAGFLEET_FUZZ_SMOKE=1 ctest --test-dir build -L fuzz --output-on-failure
set(DRAGFLEET_FUZZ_TARGETS oem_reader state_vector_reader strict_json scenario options_codec http_target
    service_handle tle_reader omm_reader)
set(DRAGFLEET_FUZZ_TARGETS ${DRAGFLEET_FUZZ_TARGETS} PARENT_SCOPE)

if(DRAGFLEET_FUZZ)
  find_package(nlohmann_json REQUIRED)
  set(links_oem_reader dragfleet_ingest)
  set(links_state_vector_reader dragfleet_ingest)
  set(links_strict_json dragfleet_ingest)
  set(links_scenario dragfleet_sim)
  set(links_options_codec dragfleet_controller dragfleet_ingest)
  set(links_http_target dragfleet_service)
  set(links_service_handle dragfleet_service dragfleet_storage)
  set(links_tle_reader dragfleet_astro_sgp4)
  set(links_omm_reader dragfleet_ingest)
  add_custom_target(fuzz_targets)
  foreach(t ${DRAGFLEET_FUZZ_TARGETS})
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(fuzz_${t} PRIVATE ${links_${t}} nlohmann_json::nlohmann_json)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(fuzz_${t} PRIVATE DRAGFLEET_DATA_DIR="${DRAGFLEET_DATA_DIR}")
    dragfleet_target_options(fuzz_${t})
    add_dependencies(fuzz_targets fuzz_${t})
    add_test(NAME fuzz_short_${t}
             COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${t}>
                     -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/short_${t}
                     -DSECONDS=30 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_short.cmake)
    set_tests_properties(fuzz_short_${t} PROPERTIES LABELS fuzz TIMEOUT 300 RUN_SERIAL TRUE)
  endforeach()
else()
  find_program(DRAGFLEET_CLANGXX clang++)
  if(DRAGFLEET_CLANGXX)
    add_test(NAME fuzz_smoke COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_smoke.sh ${PROJECT_SOURCE_DIR}/deploy/fuzz.sh
                                     ${PROJECT_BINARY_DIR}/fuzz-build)
    set_tests_properties(fuzz_smoke PROPERTIES LABELS fuzz SKIP_RETURN_CODE 77 TIMEOUT 3600 RUN_SERIAL TRUE)
  endif()
endif()
