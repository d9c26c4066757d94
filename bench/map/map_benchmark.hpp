#pragma once
// `slopenav bench map`: our map and OctoMap on the same frames, in the same run.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "slopenav/mapping/map_config.hpp"
#include "slopenav/msgs/mid360_pattern.hpp"
#include "slopenav/msgs/registered_frame.hpp"

namespace slopenav::bench {

struct MapBenchmarkOptions {
  std::string source = "simulator";  ///< where the frames come from, copied into the JSON
  std::string scenario;              ///< the simulator's scenario, copied into the JSON when set
  bool run_octomap = true;
  /// Hand the frames to our map at their own rate, as in flight (each at its stamp after the
  /// first, on the wall clock), instead of back to back: between frames the map's team then idles
  /// and must wake up, as it does in flight. OctoMap's frames stay back to back.
  bool paced = false;
  /// When set, one row per frame is written there (CSV with a header): the stage times and
  /// counts of our map (the configured threads) and OctoMap's time when it ran.
  std::string frames_csv;
};

/// Inserts every frame into an OccupancyMap, then into an OctoMap OcTree at the same
/// resolution, probabilities and ray range. OctoMap gets, per frame, the frame's valid points
/// and, as points 1 m beyond range_max along their beams, the invalid returns our map took as
/// infinite points (so that both clear the same beams up to the range), with the sensor
/// position at the frame's end as origin (insertPointCloud takes one origin), maxrange =
/// range_max, no discretisation, inner nodes updated (lazy_eval off). With config.threads > 1 the
/// frames are also replayed through a map of one thread, for the speedup of the threads, a
/// ratio to OctoMap (which runs on one thread) thread for thread, and the check that both maps
/// changed the same cells.
nlohmann::json runMapBenchmark(const std::vector<msgs::RegisteredFrame>& frames,
                               const mapping::MapConfig& config, const msgs::Mid360Pattern& pattern,
                               const MapBenchmarkOptions& options = {});

}  // namespace slopenav::bench
