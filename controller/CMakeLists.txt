# controller/: the controllers the daemon and the simulator both run - the Planet-style phasing campaign (daily
# cycle, BC estimation, state that carries from cycle to cycle), its options codec, the fit propagator, the
# high-drag schedule, and the one factory that turns model names into models.
find_package(nlohmann_json REQUIRED)
dragfleet_library(dragfleet_controller
  SOURCES json_reader.cpp model_factory.cpp high_drag_schedule.cpp numerical_trajectory_source.cpp phasing_controller.cpp
          phasing_campaign.cpp phasing_campaign_state.cpp phasing_options_codec.cpp
  PUBLIC_LINKS dragfleet_astro_gravity dragfleet_astro_propagation dragfleet_astro_forces dragfleet_astro_atmosphere
               dragfleet_astro_spaceweather dragfleet_astro_elements dragfleet_estimator dragfleet_allocator
               dragfleet_command_gen nlohmann_json::nlohmann_json
  PRIVATE_LINKS dragfleet_astro_aero)
# The LQR rendezvous cycle of Mazal et al. (the daemon's lqr runner and the sim/lqr closed loop), its carried state
# as JSON, and its options codec.
target_sources(dragfleet_controller PRIVATE lqr_cycle.cpp lqr_cycle_state.cpp lqr_options_codec.cpp)
# Close-approach screening between fleet members (pure: trajectories in, approaches out).
target_sources(dragfleet_controller PRIVATE close_approach_screen.cpp close_approach_bound.cpp plan_screening.cpp)
# Ground-station contacts (pure: a trajectory and stations in, rise/set out).
target_sources(dragfleet_controller PRIVATE contact_predictor.cpp ground_station_network.cpp)
# Uplink at contacts: the contact each satellite's new commands go up at, and what it flies until then.
target_sources(dragfleet_controller PRIVATE uplink_plan.cpp)
# Drag-mode blackouts: rules (eclipse, sunlight, near contacts) and operator windows cut out of the flown schedule.
target_sources(dragfleet_controller PRIVATE blackout.cpp blackout_options_codec.cpp)
target_link_libraries(dragfleet_controller PUBLIC dragfleet_astro_ephemeris)
# Closed-loop 3D formation maneuvers (Traub's planner re-planned from OD): the cycle, its carried state, its options.
target_sources(dragfleet_controller PRIVATE formation_maneuver_state.cpp formation_replan.cpp formation_state_fit.cpp
               formation_replan_options_codec.cpp formation_maneuver_request.cpp yaw_command_profile.cpp
               replan_record_codec.cpp)
target_link_libraries(dragfleet_controller PUBLIC dragfleet_planner3d)
# Honest predictions (issue 21): the fleet's phasing time as P10/P50/P90 with a status, and each satellite's
# remaining lifetime at its planned duty (both pure).
target_sources(dragfleet_controller PRIVATE phasing_time_prediction.cpp decay_lifetime.cpp)
