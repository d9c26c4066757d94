// slopenav_node: the navigation stack on the drone (ROS 1). Subscribes the Livox driver's LiDAR
// and IMU, the pilot's RC through MAVROS (or /joy) and the autopilot's state; publishes body-rate
// and thrust setpoints to MAVROS, odometry and tf, the registered cloud, the maps, the reference
// path and corridor, and the stack's status. Topics and every parameter: config/ros.yaml and the
// stack's YAML files of the folder given by ~config_dir. ~stats_file: where to write the node's
// statistics (JSON) at shutdown. Compiled as C++17 (see transport.hpp).

#include <ros/ros.h>

#include <fstream>
#include <map>

#include "slopenav/ros/transport.hpp"

namespace {

using namespace slopenav::ros;

class Publishers final : public OutputSink {
 public:
  explicit Publishers(::ros::NodeHandle& nh) : nh_(nh) {}
  void publish(const std::string& t, const mavros_msgs::AttitudeTarget& m) override { send(t, m); }
  void publish(const std::string& t, const nav_msgs::Odometry& m) override { send(t, m); }
  void publish(const std::string& t, const tf2_msgs::TFMessage& m) override { send(t, m); }
  void publish(const std::string& t, const sensor_msgs::PointCloud2& m) override { send(t, m); }
  void publish(const std::string& t, const visualization_msgs::Marker& m) override { send(t, m); }
  void publish(const std::string& t, const std_msgs::String& m) override { send(t, m); }

 private:
  template <typename M>
  void send(const std::string& topic, const M& msg) {
    auto it = publishers_.find(topic);
    if (it == publishers_.end()) it = publishers_.emplace(topic, nh_.advertise<M>(topic, 10)).first;
    it->second.publish(msg);
  }
  ::ros::NodeHandle& nh_;
  std::map<std::string, ::ros::Publisher> publishers_;
};

template <typename M>
::ros::Subscriber subscribe(::ros::NodeHandle& nh, const std::string& topic, std::uint32_t queue, StackPort& port) {
  return nh.subscribe<M>(
      topic, queue, [&port, topic](const typename M::ConstPtr& m) { port.on(topic, *m); }, ::ros::VoidConstPtr(),
      ::ros::TransportHints().tcpNoDelay());
}

}  // namespace

int main(int argc, char** argv) {
  ::ros::init(argc, argv, "slopenav_node");
  ::ros::NodeHandle nh, pnh("~");
  const std::string config_dir = pnh.param<std::string>("config_dir", SLOPENAV_CONFIG_DIR);
  const std::string stats_file = pnh.param<std::string>("stats_file", "");
  try {
    Publishers sink(nh);
    const auto port = makeStackPort(config_dir, sink, [](bool warning, const std::string& m) {
      if (warning) ROS_WARN("%s", m.c_str());
      else ROS_INFO("%s", m.c_str());
    });
    const StackPort::Inputs& in = port->inputs();
    std::vector<::ros::Subscriber> subscribers;
    if (in.point_cloud) subscribers.push_back(subscribe<sensor_msgs::PointCloud2>(nh, in.lidar, 10, *port));
    else subscribers.push_back(subscribe<livox_ros_driver2::CustomMsg>(nh, in.lidar, 10, *port));
    subscribers.push_back(subscribe<sensor_msgs::Imu>(nh, in.imu, 400, *port));
    if (in.joy_source) subscribers.push_back(subscribe<sensor_msgs::Joy>(nh, in.joy, 10, *port));
    else subscribers.push_back(subscribe<mavros_msgs::RCIn>(nh, in.rc, 10, *port));
    subscribers.push_back(subscribe<mavros_msgs::State>(nh, in.state, 10, *port));
    // The stack ticks with every IMU sample; the timer keeps the (braking) setpoints going when
    // the sensors fall silent.
    const std::int64_t period = port->setpointPeriodNs();
    const ::ros::Timer timer = nh.createTimer(::ros::Duration(static_cast<double>(period) * 1e-9), [&](const ::ros::TimerEvent&) {
      const auto now = static_cast<std::int64_t>(::ros::Time::now().toNSec());
      if (now - port->lastTick() >= period) port->tick(now);
    });
    ROS_INFO("slopenav_node: configuration %s, LiDAR on %s, IMU on %s", config_dir.c_str(), in.lidar.c_str(),
             in.imu.c_str());
    ::ros::spin();
    if (!stats_file.empty()) std::ofstream(stats_file) << port->statsJson() << "\n";
  } catch (const std::exception& e) {
    ROS_FATAL("slopenav_node: %s", e.what());
    return 1;
  }
  return 0;
}
