#pragma once
// The points of a LiDAR frame, sorted out for the odometry: valid returns with their firing
// time, invalid returns (at the sensor origin) kept for the mapping module, and non-finite
// points refused.

#include <cstddef>
#include <vector>

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/msgs/lidar.hpp"
#include "slopenav/msgs/registered_frame.hpp"

namespace slopenav::lio {

/// A valid return: its position in the LiDAR frame at its firing time.
struct TimedPoint {
  Vec3 position = Vec3::Zero();
  TimeNs time = 0;                   ///< absolute firing time
  std::uint32_t offset_time_ns = 0;  ///< firing time minus the frame's time base
};

struct FrameSplit {
  std::vector<TimedPoint> valid;             ///< in the frame's order
  std::vector<msgs::InvalidReturn> invalid;  ///< in the frame's order
  std::size_t non_finite = 0;                ///< NaN or infinite points, dropped

  void clear() {
    valid.clear();
    invalid.clear();
    non_finite = 0;
  }
};

/// Sorts the points of `frame` into `out` (reusing its capacity).
void splitFrame(const msgs::LidarFrame& frame, FrameSplit& out);

/// Time of the last firing of a frame: its time base plus the largest point offset.
TimeNs frameEndTime(const msgs::LidarFrame& frame);

}  // namespace slopenav::lio
