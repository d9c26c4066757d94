slopenav_test(test_mapping
  SOURCES test_config_and_model.cpp test_ray_casting.cpp test_enhancements.cpp
          test_queries.cpp test_bad_input.cpp test_shared_map.cpp test_random_flights.cpp test_threads.cpp
          test_slab_sums.cpp
  DEPS slopenav::mapping Threads::Threads)
