# Tests of command_gen/: phasing (Planet) sources first; the LQR tests are appended to the same target.
set(DRAGFLEET_TEST_COMMAND_GEN_PHASING_SOURCES
  test_coupled_dynamics.cpp
  test_coupled_reachability.cpp
  test_command_annealer.cpp
  test_high_drag_windows.cpp
  test_station_keeping.cpp
  test_switching_feedback.cpp
  test_feedback_anchor.cpp
  test_phasing_command_generator.cpp
)
set(DRAGFLEET_TEST_COMMAND_GEN_LQR_SOURCES
  lqr/test_lqr_plant.cpp
  lqr/test_care_solver.cpp
  lqr/test_lqr_gain.cpp
  lqr/test_pitch_allocation.cpp
  lqr/test_lqr_controller.cpp
  lqr/test_uncertainty_analysis.cpp
  lqr/test_pitch_schedule.cpp
)
dragfleet_test(test_command_gen
  SOURCES ${DRAGFLEET_TEST_COMMAND_GEN_PHASING_SOURCES} ${DRAGFLEET_TEST_COMMAND_GEN_LQR_SOURCES}
  LINKS dragfleet_command_gen)
