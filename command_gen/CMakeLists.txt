# command_gen/: high-drag command generation.
#   Phasing (Foster et al., Planet): coupled Eq. 6 dynamics, simulated-annealing schedule (Algorithm 3), station
#   keeping. LQR (Mazal et al.): pitch controller with saturation — the lqr helper appends its sources below.
set(DRAGFLEET_COMMAND_GEN_PHASING_SOURCES
  coupled_dynamics.cpp
  coupled_reachability.cpp
  command_annealer.cpp
  high_drag_windows.cpp
  station_keeping.cpp
  switching_feedback.cpp
  feedback_anchor.cpp
  phasing_command_generator.cpp
)
set(DRAGFLEET_COMMAND_GEN_LQR_SOURCES
  lqr/mean_relative_state.cpp
  lqr/lqr_plant.cpp
  lqr/care_solver.cpp
  lqr/lqr_gain.cpp
  lqr/drag_geometry.cpp
  lqr/pitch_allocation.cpp
  lqr/lqr_controller.cpp
  lqr/uncertainty_analysis.cpp
  lqr/pitch_schedule.cpp
)
dragfleet_library(dragfleet_command_gen
  SOURCES ${DRAGFLEET_COMMAND_GEN_PHASING_SOURCES} ${DRAGFLEET_COMMAND_GEN_LQR_SOURCES}
  PUBLIC_LINKS dragfleet_allocator dragfleet_astro_core)
