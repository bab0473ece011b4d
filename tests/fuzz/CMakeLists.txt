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
  # Every target's entry point, renamed, in one executable that replays the checked-in corpora (one ctest each,
  # in the default run): fuzz_corpus_replay.cpp.in.
  find_package(nlohmann_json REQUIRED)
  set(declarations "")
  set(entries "")
  set(replay_sources ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus_replay.cpp)
  foreach(t ${DRAGFLEET_FUZZ_TARGETS})
    string(APPEND declarations "extern \"C\" int dragfleet_fuzz_entry_${t}(const std::uint8_t*, std::size_t);\n")
    string(APPEND entries "    {\"${t}\", &dragfleet_fuzz_entry_${t}},\n")
    list(APPEND replay_sources fuzz_${t}.cpp)
    set_source_files_properties(fuzz_${t}.cpp PROPERTIES
                                COMPILE_DEFINITIONS "LLVMFuzzerTestOneInput=dragfleet_fuzz_entry_${t}")
  endforeach()
  set(DECLARATIONS "${declarations}")
  set(ENTRIES "${entries}")
  configure_file(fuzz_corpus_replay.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus_replay.cpp @ONLY)
  add_executable(fuzz_corpus_replay ${replay_sources})
  target_include_directories(fuzz_corpus_replay PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_corpus_replay PRIVATE dragfleet_service dragfleet_storage dragfleet_sim
                        dragfleet_controller dragfleet_ingest dragfleet_astro_sgp4 nlohmann_json::nlohmann_json)
  target_compile_definitions(fuzz_corpus_replay PRIVATE DRAGFLEET_DATA_DIR="${DRAGFLEET_DATA_DIR}")
  dragfleet_target_options(fuzz_corpus_replay)
  foreach(t ${DRAGFLEET_FUZZ_TARGETS})
    add_test(NAME fuzz_corpus_${t} COMMAND fuzz_corpus_replay ${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz_corpus_${t} PROPERTIES TIMEOUT 300)
  endforeach()

  find_program(DRAGFLEET_CLANGXX clang++)
  if(DRAGFLEET_CLANGXX)
    add_test(NAME fuzz_smoke COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_smoke.sh ${PROJECT_SOURCE_DIR}/deploy/fuzz.sh
                                     ${PROJECT_BINARY_DIR}/fuzz-build)
    set_tests_properties(fuzz_smoke PROPERTIES LABELS fuzz SKIP_RETURN_CODE 77 TIMEOUT 3600 RUN_SERIAL TRUE)
  endif()
endif()
