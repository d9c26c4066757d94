slopenav_module(planning
  SOURCES takeoff.cpp joystick_mapping.cpp nearest_free_cell_search.cpp farthest_free_cell.cpp reference_path_search.cpp
          segment_ellipsoid.cpp corridor_generator.cpp planner_config.cpp frontend.cpp
  DEPS slopenav::common slopenav::msgs slopenav::map_query)
