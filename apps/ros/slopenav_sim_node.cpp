// slopenav_sim_node: the simulator over ROS 1, for software in the loop. It publishes what the
// real drone's drivers publish (CustomMsg on /livox/lidar, Imu in g on /livox/imu, RCIn on
// /mavros/rc/in, State on /mavros/state), the truth on /ground_truth and the simulated time on
// /clock, and flies the vehicle from /mavros/setpoint_raw/attitude through an emulation of PX4's
// offboard rules (see sim_port.cpp). Lockstep: after each IMU sample it waits, up to
// ~lockstep_timeout_s of wall time, until the stack's setpoints have caught up, so a slow machine
// slows the flight down instead of degrading it. At the end it writes the flight's safety
// figures as JSON to ~summary.
// Private parameters: ~config_dir, ~scenario, ~duration_s, ~seed (-1: the scenario's), ~summary,
// ~lockstep_timeout_s. Compiled as C++17 (see transport.hpp).

#include <ros/ros.h>

#include <fstream>

#include "slopenav/ros/transport.hpp"

using namespace slopenav::ros;

int main(int argc, char** argv) {
  ::ros::init(argc, argv, "slopenav_sim_node");
  ::ros::NodeHandle nh, pnh("~");
  const std::string config_dir = pnh.param<std::string>("config_dir", SLOPENAV_CONFIG_DIR);
  const std::string scenario = pnh.param<std::string>("scenario", "narrow");
  const double duration_s = pnh.param<double>("duration_s", 10.0);
  const int seed = pnh.param<int>("seed", -1);
  const std::string summary = pnh.param<std::string>("summary", "");
  const double lockstep_timeout_s = pnh.param<double>("lockstep_timeout_s", 2.0);
  try {
    const auto port = makeSimPort(config_dir, scenario, duration_s, seed, [](bool warning, const std::string& m) {
      if (warning) ROS_WARN("%s", m.c_str());
      else ROS_INFO("%s", m.c_str());
    });
    const SimPort::Topics& t = port->topics();
    auto clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    auto lidar = nh.advertise<livox_ros_driver2::CustomMsg>(t.lidar, 10);
    auto imu = nh.advertise<sensor_msgs::Imu>(t.imu, 400);
    auto rc = nh.advertise<mavros_msgs::RCIn>(t.rc, 10);
    auto state = nh.advertise<mavros_msgs::State>(t.state, 10, true);
    auto truth = nh.advertise<nav_msgs::Odometry>(t.truth, 400);
    const auto sub = nh.subscribe<mavros_msgs::AttitudeTarget>(
        t.attitude, 100, [&](const mavros_msgs::AttitudeTarget::ConstPtr& m) { port->onSetpoint(*m); },
        ::ros::VoidConstPtr(), ::ros::TransportHints().tcpNoDelay());
    // The flight starts when the stack listens.
    const ::ros::WallTime wait_until = ::ros::WallTime::now() + ::ros::WallDuration(30.0);
    while (::ros::ok() && imu.getNumSubscribers() == 0 && ::ros::WallTime::now() < wait_until)
      ::ros::WallDuration(0.05).sleep();

    const ::ros::WallTime start = ::ros::WallTime::now();
    SimPort::Step out;
    while (::ros::ok() && port->step(out)) {
      if (out.clock) clock.publish(*out.clock);
      if (out.state) state.publish(*out.state);
      if (out.rc) rc.publish(*out.rc);
      if (out.lidar) lidar.publish(*out.lidar);
      if (!out.imu) continue;
      imu.publish(*out.imu);
      truth.publish(*out.truth);
      const ::ros::WallTime give_up = ::ros::WallTime::now() + ::ros::WallDuration(lockstep_timeout_s);
      for (::ros::spinOnce(); ::ros::ok() && port->waitingForSetpoint(); ::ros::spinOnce()) {
        if (::ros::WallTime::now() > give_up) {
          port->countLockstepTimeout();
          break;
        }
        ::ros::WallDuration(0.0002).sleep();
      }
    }
    const std::string figures = port->summaryJson((::ros::WallTime::now() - start).toSec());
    ROS_INFO("slopenav_sim_node: %s", figures.c_str());
    if (!summary.empty()) std::ofstream(summary) << figures << "\n";
  } catch (const std::exception& e) {
    ROS_FATAL("slopenav_sim_node: %s", e.what());
    return 1;
  }
  return 0;
}
