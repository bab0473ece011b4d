# planner3d: optimal 3D formation maneuvers with differential lift and drag via yaw (Traub et al.): LGR
# collocation with mesh refinement, the Ipopt adapter, the Traub dynamics, pre-processing fits and verification.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(nlohmann_json REQUIRED)

# The built-in maneuver requests (cases/*.json) become a generated source: the planner reads no file at run time.
set(PLANNER3D_CASES ${CMAKE_CURRENT_SOURCE_DIR}/cases/traub-1.json ${CMAKE_CURRENT_SOURCE_DIR}/cases/traub-2.json
                    ${CMAKE_CURRENT_SOURCE_DIR}/cases/traub-3.json)
set(PLANNER3D_CASES_SOURCE ${PROJECT_BINARY_DIR}/generated/planner3d/builtin_cases.cpp)
add_custom_command(
  OUTPUT ${PLANNER3D_CASES_SOURCE}
  COMMAND ${CMAKE_COMMAND} "-DCASES=${PLANNER3D_CASES}" -DOUTPUT=${PLANNER3D_CASES_SOURCE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/embed_cases.cmake
  DEPENDS ${PLANNER3D_CASES} ${CMAKE_CURRENT_SOURCE_DIR}/cases/embed_cases.cmake
  COMMENT "Embedding planner3d maneuver cases"
  VERBATIM)

dragfleet_library(dragfleet_planner3d
  SOURCES
    lgr.cpp
    bernstein_enclosure.cpp
    mesh.cpp
    collocated_trajectory.cpp
    lgr_transcription.cpp
    collocation_error.cpp
    ipopt_adapter.cpp
    collocation_solver.cpp
    traub_dynamics.cpp
    traub_maneuver_problem.cpp
    preprocessing.cpp
    verification.cpp
    maneuver_request.cpp
    maneuver_planner.cpp
    ${PLANNER3D_CASES_SOURCE}
  PUBLIC_LINKS dragfleet_astro_relative dragfleet_astro_atmosphere dragfleet_astro_aero dragfleet_astro_elements
               dragfleet_astro_frames dragfleet_astro_forces dragfleet_astro_propagation dragfleet_astro_gravity
               dragfleet_astro_spaceweather dragfleet_astro_core Boost::headers
  PRIVATE_LINKS PkgConfig::IPOPT nlohmann_json::nlohmann_json)
