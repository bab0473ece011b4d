# estimator/: OD states -> mean relative along-track state, control authority, ballistic-coefficient estimates.
dragfleet_library(dragfleet_estimator
  SOURCES relative_angle.cpp linear_fit.cpp relative_state_estimator.cpp ballistic_coefficient_estimator.cpp
          control_authority.cpp relative_state_filter.cpp authority_scale_filter.cpp fleet_ballistic_estimator.cpp
          od_noise_model.cpp
  PUBLIC_LINKS dragfleet_astro_frames dragfleet_astro_elements dragfleet_astro_relative)
