#include "slopenav/ros/bag_recorder.hpp"

#include "slopenav/ros/conversions.hpp"
#include "slopenav/ros/rc_mapping.hpp"

namespace slopenav::ros {

SimBagRecorder::SimBagRecorder(const std::filesystem::path& file, const RosConfig& config, bool imu_in_g)
    : bag_(file.string()),
      config_(config),
      epoch_(fromSeconds(config.sim.epoch_s)),
      accel_to_g_(imu_in_g ? 1.0 : kMetresPerSecondSquaredToG) {}

void SimBagRecorder::record(const sim::Simulator& sim, const sim::SensorOutputs& outputs) {
  const TimeNs now = sim.now() + epoch_;
  if (outputs.imu) {
    msgs::ImuSample sample = *outputs.imu;
    sample.stamp += epoch_;
    sample.linear_acceleration *= accel_to_g_;
    bag_.write(config_.topics.imu, now, toImu(sample, "livox_frame"));
    ++imu_samples_;
    msgs::Odometry truth = sim.truthOdometry();
    truth.stamp = outputs.imu->stamp + epoch_;
    bag_.write(config_.topics.ground_truth, now, toOdometry(truth, config_.frames));
  }
  if (outputs.lidar) {
    msgs::LidarFrame frame = *outputs.lidar;
    frame.timebase_ns += epoch_;
    bag_.write(config_.topics.lidar, now, toCustomMsg(frame, "livox_frame"));
    ++lidar_frames_;
  }
  if (outputs.joystick) {
    mavros_msgs::RCIn rc;
    rc.header.stamp = toRosTime(outputs.joystick->stamp + epoch_);
    rc.rssi = 255;
    rc.channels = pwmFromSticks(*outputs.joystick, config_.rc);
    bag_.write(config_.topics.rc, now, rc);
    ++rc_messages_;
  }
}

}  // namespace slopenav::ros
