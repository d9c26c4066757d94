#include "slopenav/lio/scan_undistortion.hpp"

#include <algorithm>

namespace slopenav::lio {

std::size_t ScanTrajectory::intervalIndexAt(TimeNs t) const {
  const auto after = std::upper_bound(intervals_.begin(), intervals_.end(), t,
                                      [](TimeNs time, const ImuInterval& in) { return time < in.start; });
  if (after == intervals_.begin()) return 0;
  return static_cast<std::size_t>(after - intervals_.begin()) - 1;
}

void undistortToScanEnd(const ScanTrajectory& trajectory, const Pose& lidar_in_imu,
                        const std::vector<TimedPoint>& points, std::vector<Vec3>& out) {
  out.resize(points.size());
  if (points.empty()) return;
  const auto& intervals = trajectory.intervals();
  const Pose end_inverse = trajectory.imuPoseAt(trajectory.end()).compose(lidar_in_imu).inverse();
  std::size_t k = intervals.size() - 1;
  for (std::size_t i = points.size(); i-- > 0;) {
    const TimeNs t = points[i].time;
    while (k > 0 && t < intervals[k].start) --k;
    while (k + 1 < intervals.size() && t >= intervals[k + 1].start) ++k;
    const Pose lidar_at_t = intervals[k].imuPoseAt(t).compose(lidar_in_imu);
    out[i] = end_inverse.apply(lidar_at_t.apply(points[i].position));
  }
}

}  // namespace slopenav::lio
