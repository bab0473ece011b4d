# controller/ tests: the phasing cycle and campaign, the options codec, the fit propagator, the high-drag schedule,
# the model factory's planning space weather.
dragfleet_test(test_controller
  SOURCES test_high_drag_schedule.cpp test_numerical_trajectory_source.cpp test_phasing_controller.cpp
          test_phasing_campaign.cpp test_model_factory.cpp
  LINKS dragfleet_controller)
# The LQR rendezvous cycle of Mazal et al. (the daemon's and the simulator's), its JSON state and options codec.
dragfleet_test(test_controller_lqr
  SOURCES test_lqr_cycle.cpp test_lqr_cycle_state.cpp test_lqr_options_codec.cpp
  LINKS dragfleet_controller)
# Close-approach screening against closed forms and brute force on exact two-body positions.
dragfleet_test(test_controller_close_approach SOURCES test_close_approach_screen.cpp LINKS dragfleet_controller)
# The plan screening's pruning bound against brute force on propagated flocks (full models, four solar epochs).
dragfleet_test(test_controller_close_approach_bound SOURCES test_close_approach_bound.cpp LINKS dragfleet_controller)
# Contacts against a closed form and against elevation every second of a propagated orbit.
dragfleet_test(test_controller_contacts SOURCES test_contact_predictor.cpp LINKS dragfleet_controller)
# Uplink at contacts: the contact chosen, the flown schedule, the property over random plans; the network reader.
dragfleet_test(test_controller_uplink SOURCES test_uplink_plan.cpp LINKS dragfleet_controller)
# Blackouts: shadow entry/exit against the beta-0 closed form and the exact orbit, the rules, the property over
# random plans.
dragfleet_test(test_controller_blackout SOURCES test_blackout.cpp LINKS dragfleet_controller)
# Closed-loop 3D formation maneuvers: the re-planning cycle, its state as JSON, its options codec, the OD arc fit
# (on the 2-orbit maneuver of tests/planner3d/test_short_maneuver.cpp: well under a minute).
dragfleet_test(test_controller_formation
  SOURCES test_formation_maneuver_state.cpp test_formation_replan_options_codec.cpp test_formation_replan.cpp
          test_formation_state_fit.cpp test_formation_commands.cpp
  LINKS dragfleet_controller dragfleet_planner3d)
# Honest predictions (issue 21): the phasing-time interval against the flip-flop closed form, ordering, determinism,
# unconverged and unreachable plans; the lifetime against closed forms, quadrature and the controller's propagation.
dragfleet_test(test_controller_prediction SOURCES test_phasing_time_prediction.cpp LINKS dragfleet_controller)
