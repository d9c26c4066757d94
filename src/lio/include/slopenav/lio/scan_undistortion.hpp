#pragma once
// Undistortion (FAST-LIO2's backward propagation): a LiDAR frame is collected while the vehicle
// moves, so each point was measured from a different pose. Every point is moved, with its own
// firing time, into the LiDAR frame at the frame's end, using the IMU trajectory propagated over
// the frame. The registration then treats the frame as taken from a single pose.

#include <vector>

#include "slopenav/common/pose.hpp"
#include "slopenav/lio/imu_propagation.hpp"
#include "slopenav/lio/scan_points.hpp"

namespace slopenav::lio {

/// The IMU trajectory over a frame: the consecutive intervals of the propagation.
class ScanTrajectory {
 public:
  void clear() { intervals_.clear(); }
  void append(const ImuInterval& interval) { intervals_.push_back(interval); }
  bool empty() const { return intervals_.empty(); }
  const std::vector<ImuInterval>& intervals() const { return intervals_; }
  TimeNs start() const { return intervals_.front().start; }
  TimeNs end() const { return intervals_.back().end; }

  /// Index of the interval containing t (the first or last one outside the covered span).
  std::size_t intervalIndexAt(TimeNs t) const;
  /// IMU pose at time t; extrapolated from the end intervals outside the covered span.
  Pose imuPoseAt(TimeNs t) const { return intervals_[intervalIndexAt(t)].imuPoseAt(t); }

 private:
  std::vector<ImuInterval> intervals_;
};

/// Writes into `out[i]` the position of `points[i]` in the LiDAR frame at the trajectory's end.
/// Points are visited newest to oldest, so the interval lookup walks back through the
/// trajectory once for a frame in firing order (any order is handled correctly).
void undistortToScanEnd(const ScanTrajectory& trajectory, const Pose& lidar_in_imu,
                        const std::vector<TimedPoint>& points, std::vector<Vec3>& out);

}  // namespace slopenav::lio
