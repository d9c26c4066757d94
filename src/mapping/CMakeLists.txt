slopenav_module(mapping
  SOURCES map_config.cpp log_odds.cpp ring_window.cpp cell_offsets.cpp inflation_counters.cpp
          occupancy_map.cpp map_sliding.cpp ply_export.cpp slot_owner.cpp slab_sums.cpp
  DEPS slopenav::common slopenav::msgs)
