dragfleet_test(test_estimator
  SOURCES test_relative_angle.cpp test_linear_fit.cpp test_relative_state_estimator.cpp
          test_ballistic_coefficient_estimator.cpp test_control_authority.cpp test_relative_state_filter.cpp
          test_fleet_ballistic_estimator.cpp test_od_noise_model.cpp test_authority_scale_filter.cpp
  LINKS dragfleet_estimator)
dragfleet_test(test_estimator_mean_a
  SOURCES test_relative_state_mean_a.cpp
  LINKS dragfleet_estimator dragfleet_astro_propagation)
