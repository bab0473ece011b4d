# sim/formation tests: the scenario reader and a short closed loop (default suite, seconds), and the Traub cases 1-3
# in closed loop against the issue-26 acceptance (label "scenario": minutes each).
dragfleet_test(test_sim_formation
  SOURCES test_formation_scenario.cpp test_formation_closed_loop.cpp
  LINKS dragfleet_sim)
dragfleet_test(test_sim_formation_cases
  SOURCES test_formation_cases.cpp
  LINKS dragfleet_sim
  LABELS scenario)
