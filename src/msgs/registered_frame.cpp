#include "slopenav/msgs/registered_frame.hpp"

#include <algorithm>

namespace slopenav::msgs {

Pose RegisteredFrame::sensorPoseAt(TimeNs t) const {
  if (sensor_trajectory.empty()) return {};
  if (t <= sensor_trajectory.front().stamp) return sensor_trajectory.front().pose;
  if (t >= sensor_trajectory.back().stamp) return sensor_trajectory.back().pose;
  const auto after = std::upper_bound(sensor_trajectory.begin(), sensor_trajectory.end(), t,
                                      [](TimeNs time, const StampedPose& s) { return time < s.stamp; });
  const auto before = after - 1;
  const double s = static_cast<double>(t - before->stamp) / static_cast<double>(after->stamp - before->stamp);
  return interpolate(before->pose, after->pose, s);
}

}  // namespace slopenav::msgs
