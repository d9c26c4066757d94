slopenav_test(test_common
  SOURCES test_config.cpp test_parse_number.cpp test_output_files.cpp test_rng.cpp test_stats.cpp test_types.cpp test_voxel_traversal.cpp test_tum.cpp test_huge_page_allocator.cpp
          test_trajectory_cursor.cpp test_task_team.cpp
  DEPS slopenav::common)
