slopenav_module(common
  SOURCES types.cpp rng.cpp stats.cpp config.cpp parse_number.cpp output_files.cpp tum.cpp point_cloud_ply.cpp huge_page_allocator.cpp
          trajectory_cursor.cpp task_team.cpp log.cpp
  DEPS Eigen3::Eigen yaml-cpp fmt::fmt Threads::Threads)
