// slopenav_node: the navigation stack on the drone (ROS 1). Subscribes the Livox driver's LiDAR
// and IMU, the pilot's RC through MAVROS (or /joy) and the autopilot's state; publishes body-rate
// and thrust setpoints to MAVROS, odometry and tf, the registered cloud, the maps, the reference
// path and corridor, and the stack's status. Topics and every parameter: config/ros.yaml and the
// stack's YAML files of the folder given by the private parameter ~config_dir.
//
// Private parameters: ~config_dir (the configuration folder), ~stats_file (where to write the
// node's statistics as JSON at shutdown; empty: none).

#include <ros/ros.h>

#include <cstdio>
#include <fstream>

#include "ros_publisher_sink.hpp"
#include "slopenav/msgs/mid360_pattern.hpp"
#include "slopenav/ros/conversions.hpp"
#include "slopenav/ros/stack_adapter.hpp"

using namespace slopenav;

namespace {

// The scan pattern of lidar.yaml's `pattern` section (the rest of the file is the simulator's).
std::shared_ptr<const msgs::BeamPattern> patternOf(const std::filesystem::path& config_dir) {
  const ConfigNode lidar = ConfigNode::loadFile(config_dir / "lidar.yaml");
  return std::make_shared<msgs::Mid360Pattern>(msgs::Mid360PatternConfig::fromYaml(lidar.child("pattern")));
}

void writeStats(const std::string& file, const slopenav::ros::AdapterStats& s) {
  if (file.empty()) return;
  std::ofstream out(file);
  const StreamingSummary& l = s.frame_to_command_ms;
  out << "{\"lidar_frames\": " << s.lidar_frames << ", \"imu_samples\": " << s.imu_samples
      << ", \"rc_messages\": " << s.rc_messages << ", \"setpoints\": " << s.setpoints
      << ", \"setpoints_withheld_manual\": " << s.setpoints_withheld
      << ", \"frame_to_command_ms\": {\"count\": " << l.count()
      << ", \"median\": " << (l.count() ? l.quantile(0.5) : 0.0)
      << ", \"p99\": " << (l.count() ? l.quantile(0.99) : 0.0) << "}}\n";
}

}  // namespace

int main(int argc, char** argv) {
  ::ros::init(argc, argv, "slopenav_node");
  ::ros::NodeHandle nh, pnh("~");
  const std::string config_dir = pnh.param<std::string>("config_dir", SLOPENAV_CONFIG_DIR);
  const std::string stats_file = pnh.param<std::string>("stats_file", "");
  try {
    const nav::NavConfig nav_config = nav::NavConfig::load(config_dir);
    const slopenav::ros::RosConfig config = slopenav::ros::RosConfig::load(config_dir);
    slopenav::ros::RosPublisherSink sink(nh);
    slopenav::ros::StackAdapter adapter(nav_config, config, patternOf(config_dir), sink,
                                        Logger([](LogLevel level, const std::string& m) {
                                          if (level == LogLevel::Warn)
                                            ROS_WARN("%s", m.c_str());
                                          else
                                            ROS_INFO("%s", m.c_str());
                                        }));
    const auto hints = ::ros::TransportHints().tcpNoDelay();
    std::vector<::ros::Subscriber> subscribers;
    if (config.lidar.input == slopenav::ros::LidarInput::CustomMsg) {
      subscribers.push_back(nh.subscribe<livox_ros_driver2::CustomMsg>(
          config.topics.lidar, 10,
          [&](const livox_ros_driver2::CustomMsg::ConstPtr& m) { adapter.onLidar(*m); },
          ::ros::VoidConstPtr(), hints));
    } else {
      subscribers.push_back(nh.subscribe<sensor_msgs::PointCloud2>(
          config.topics.lidar, 10,
          [&](const sensor_msgs::PointCloud2::ConstPtr& m) { adapter.onPointCloud(*m); },
          ::ros::VoidConstPtr(), hints));
    }
    subscribers.push_back(nh.subscribe<sensor_msgs::Imu>(
        config.topics.imu, 400, [&](const sensor_msgs::Imu::ConstPtr& m) { adapter.onImu(*m); },
        ::ros::VoidConstPtr(), hints));
    if (config.rc.source == slopenav::ros::RcSource::RcIn) {
      subscribers.push_back(nh.subscribe<mavros_msgs::RCIn>(
          config.topics.rc, 10, [&](const mavros_msgs::RCIn::ConstPtr& m) { adapter.onRc(*m); },
          ::ros::VoidConstPtr(), hints));
    } else {
      subscribers.push_back(nh.subscribe<sensor_msgs::Joy>(
          config.topics.joy, 10, [&](const sensor_msgs::Joy::ConstPtr& m) { adapter.onJoy(*m); },
          ::ros::VoidConstPtr(), hints));
    }
    subscribers.push_back(nh.subscribe<mavros_msgs::State>(
        config.topics.state, 10, [&](const mavros_msgs::State::ConstPtr& m) { adapter.onState(*m); }));
    // The stack ticks with every IMU sample; this timer keeps the setpoints (braking ones) going
    // when the sensors fall silent.
    const TimeNs period = periodOf(config.autopilot.setpoint_rate_hz);
    const ::ros::Timer timer =
        nh.createTimer(::ros::Duration(toSeconds(period)), [&](const ::ros::TimerEvent&) {
          const TimeNs now = slopenav::ros::toTimeNs(::ros::Time::now());
          if (now - adapter.lastTick() >= period) adapter.tick(now);
        });
    ROS_INFO("slopenav_node: configuration %s, LiDAR on %s, IMU on %s, setpoints to %s", config_dir.c_str(),
             config.topics.lidar.c_str(), config.topics.imu.c_str(), config.topics.attitude.c_str());
    ::ros::spin();
    writeStats(stats_file, adapter.stats());
  } catch (const std::exception& e) {
    ROS_FATAL("slopenav_node: %s", e.what());
    return 1;
  }
  return 0;
}
