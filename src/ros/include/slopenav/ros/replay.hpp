#pragma once
// `slopenav replay`: the whole stack (LIO, map, frontend, MPC) over a recorded flight, message by
// message in the bag's time order, without a ROS master, through the same adapter as the drone's
// node. It reads the real drivers' types (livox_ros_driver2 or livox_ros_driver CustomMsg, or a
// PointCloud2; sensor_msgs/Imu; mavros_msgs/RCIn or sensor_msgs/Joy) and writes what `fly` writes:
//   summary.json, report.html         the flight's figures (ATE when the bag has the ground-truth
//                                     topic; collisions are not measured: a replay has no world)
//   trajectory.tum                    the stack's odometry
//   trajectory_truth.tum              the bag's ground truth, when it has one
//   map.ply, cloud.ply                the final map's Occupied cells, the registered cloud
//   stack_outputs.bag                 every message the stack published, on the node's topics
//                                     (play it beside the recorded bag)

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "slopenav/common/log.hpp"
#include "slopenav/msgs/beam_pattern.hpp"
#include "slopenav/nav/nav_config.hpp"
#include "slopenav/ros/ros_config.hpp"

namespace slopenav::ros {

struct ReplayInputs {
  nav::NavConfig nav;
  RosConfig ros;
  std::shared_ptr<const msgs::BeamPattern> pattern;  ///< the LiDAR's, with its time 0 at its start
  double drone_size_m = 0.3;                         ///< for the summary's drone-size line
};

/// Replays `bag` into `out`; returns the summary. Throws std::runtime_error for a bag that cannot
/// be read, or that lacks a needed topic (the message names each one missing and lists every
/// topic the bag has, with its type and message count).
nlohmann::json replayBag(const ReplayInputs& inputs, const std::filesystem::path& bag,
                         const std::filesystem::path& out, Logger log = Logger());

}  // namespace slopenav::ros
