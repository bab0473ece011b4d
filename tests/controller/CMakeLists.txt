# controller/ tests: the phasing cycle and campaign, the options codec, the fit propagator, the high-drag schedule.
dragfleet_test(test_controller
  SOURCES test_high_drag_schedule.cpp test_numerical_trajectory_source.cpp test_phasing_controller.cpp
          test_phasing_campaign.cpp
  LINKS dragfleet_controller)
