# The narrow read-only interface the planner reads the maps through: header-only, its own target, so
# that planning sees it and nothing else of the map.
add_library(slopenav_map_query INTERFACE)
add_library(slopenav::map_query ALIAS slopenav_map_query)
target_include_directories(slopenav_map_query INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/query/include>)
target_link_libraries(slopenav_map_query INTERFACE slopenav::common)

slopenav_module(mapping
  SOURCES map_config.cpp log_odds.cpp ring_window.cpp cell_offsets.cpp inflation_counters.cpp
          occupancy_map.cpp map_sliding.cpp ply_export.cpp slot_owner.cpp slab_sums.cpp
  DEPS slopenav::common slopenav::msgs slopenav::map_query)
