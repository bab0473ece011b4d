# sim/ tests: unit tests of the truth model and the scenario reader, the smoke closed loop (CI), and the full
# scenarios (label "scenario").
dragfleet_test(test_sim
  SOURCES test_scenario.cpp test_truth_model.cpp test_truth_propagation.cpp
  LINKS dragfleet_sim)
dragfleet_test(test_sim_closed_loop
  SOURCES test_smoke_closed_loop.cpp
  LINKS dragfleet_sim
  LABELS integration)
dragfleet_test(test_sim_tle_closed_loop
  SOURCES test_tle_closed_loop.cpp
  LINKS dragfleet_sim
  LABELS integration)
dragfleet_test(test_sim_scenarios
  SOURCES test_full_scenarios.cpp
  LINKS dragfleet_sim
  LABELS scenario)
foreach(d lqr formation)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
