#pragma once
// Registration of LiDAR frames with the simulator's true poses, for the ground-truth-odometry
// switch: what the LIO would output if it were perfect. Frames are stamped GroundTruth.

#include <deque>
#include <optional>

#include "slopenav/msgs/lidar.hpp"
#include "slopenav/msgs/odometry.hpp"
#include "slopenav/msgs/registered_frame.hpp"

namespace slopenav::eval {

class TruthRegistration {
 public:
  explicit TruthRegistration(const Pose& lidar_in_body) : lidar_in_body_(lidar_in_body) {}

  void addTruth(const msgs::Odometry& truth);
  void addFrame(msgs::LidarFrame frame);
  /// The oldest buffered frame, once the truth covers its last firing.
  std::optional<msgs::RegisteredFrame> takeRegistered();

 private:
  Pose lidar_in_body_;
  std::deque<StampedPose> body_poses_;  // a few frames' worth
  std::deque<msgs::LidarFrame> frames_;
};

}  // namespace slopenav::eval
