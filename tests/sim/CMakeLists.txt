# sim/ tests: unit tests of the pieces, the smoke closed loop (CI), and the full scenarios (label "scenario").
dragfleet_test(test_sim
  SOURCES test_high_drag_schedule.cpp test_fleet_ballistic_estimator.cpp test_scenario.cpp test_truth_model.cpp test_numerical_trajectory_source.cpp
          test_phasing_controller.cpp
  LINKS dragfleet_sim)
dragfleet_test(test_sim_closed_loop
  SOURCES test_smoke_closed_loop.cpp
  LINKS dragfleet_sim
  LABELS integration)
dragfleet_test(test_sim_scenarios
  SOURCES test_full_scenarios.cpp
  LINKS dragfleet_sim
  LABELS scenario)
foreach(d lqr)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
