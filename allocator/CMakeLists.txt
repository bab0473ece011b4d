# allocator/: flip-flop two-satellite solutions, slot vectors, phasing-time matrix and slot assignment
# (Foster et al., Planet: Appendix B, Algorithms 1-2).
find_package(Threads REQUIRED)
dragfleet_library(dragfleet_allocator
  SOURCES
    authority_profile.cpp
    flip_flop.cpp
    slot_vector.cpp
    phasing_time_matrix.cpp
    bottleneck_assignment.cpp
    annealing_assignment.cpp
    crossing_free_assignment.cpp
    allocate.cpp
  PUBLIC_LINKS dragfleet_astro_core
  PRIVATE_LINKS Threads::Threads)
