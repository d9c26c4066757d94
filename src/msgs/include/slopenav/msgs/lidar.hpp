#pragma once
// LiDAR frames as a Livox driver delivers them (livox_ros_driver2 CustomMsg): a time base and,
// per point, a time offset, the position in the sensor frame, reflectivity, tag and line.

#include <cstdint>
#include <vector>

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::msgs {

/// Livox tag bits 0-1 (spatial confidence): 0 is a normal return. slopenav's simulator only
/// emits normal returns; the field exists so a real driver's frames copy over unchanged.
inline constexpr std::uint8_t kTagNormal = 0x00;

struct LidarPoint {
  float x = 0.0f;  ///< metres, sensor frame (FLU). An invalid return is exactly (0, 0, 0).
  float y = 0.0f;
  float z = 0.0f;
  std::uint32_t offset_time_ns = 0;  ///< firing time minus the frame's time base
  std::uint8_t reflectivity = 0;     ///< 0-150 diffuse (percent), 151-255 retro-reflective
  std::uint8_t tag = kTagNormal;
  std::uint8_t line = 0;  ///< laser line, 0-3 on a Mid-360
};

/// An invalid return (no echo: sky or too far; or lost in the near-range blind effect) is
/// reported by the Mid-360 as a point at the sensor origin. The two kinds are indistinguishable
/// in the data: telling them apart is the mapping module's job.
inline bool isInvalidReturn(const LidarPoint& p) { return p.x == 0.0f && p.y == 0.0f && p.z == 0.0f; }

struct LidarFrame {
  TimeNs timebase_ns = 0;  ///< firing time of the first point of the frame
  std::uint32_t lidar_id = 0;
  std::vector<LidarPoint> points;  ///< in firing order
  /// The beams of the frame's invalid returns, when the sensor reports them: unit directions,
  /// sensor frame, one per invalid return in the points' order (a Livox unit's spherical-
  /// coordinate output keeps the angles of a beam that returned nothing). Empty: the consumer
  /// recovers them from the scan pattern (msgs::BeamPattern).
  std::vector<Vec3f> invalid_directions;
};

}  // namespace slopenav::msgs
