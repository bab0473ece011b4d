dragfleet_test(test_allocator
  SOURCES test_flip_flop.cpp test_slot_vector.cpp test_bottleneck_assignment.cpp test_allocate.cpp test_crossing_free_assignment.cpp
  LINKS dragfleet_allocator)
