slopenav_test(test_planning
  SOURCES test_joystick_mapping.cpp test_nearest_free_cell_search.cpp test_farthest_free_cell.cpp
          test_reference_path_search.cpp test_segment_ellipsoid.cpp test_corridor_generator.cpp
          test_planner_config.cpp test_frontend.cpp test_dense_grid_map.cpp
  DEPS slopenav::planning GTest::gmock)
