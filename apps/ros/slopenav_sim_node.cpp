// slopenav_sim_node: the simulator over ROS 1, for software in the loop. It publishes what the
// real drone's drivers publish (CustomMsg on /livox/lidar, Imu in g on /livox/imu, RCIn on
// /mavros/rc/in, State on /mavros/state), the truth on /ground_truth and the simulated time on
// /clock, and flies the vehicle from /mavros/setpoint_raw/attitude through an emulation of PX4's
// offboard rules: OFFBOARD once the pilot's switch is at assisted and setpoints have streamed for
// offboard_warmup_s, back to position control (the pilot's sticks through the autopilot's manual
// mode) when the switch goes to manual or the stream is silent for offboard_loss_s.
//
// Lockstep: after each IMU sample, the simulation waits (up to ~lockstep_timeout_s of wall time)
// until the stack's setpoints have caught up with it, so a slow machine slows the flight down
// instead of degrading it. At the end it writes the flight's safety figures as JSON (~summary).
//
// Private parameters: ~config_dir, ~scenario (name or file), ~duration_s, ~seed (-1: the
// scenario's), ~summary (JSON output file), ~lockstep_timeout_s.

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <cmath>
#include <fstream>
#include <string>

#include "slopenav/ros/bag_recorder.hpp"
#include "slopenav/ros/conversions.hpp"
#include "slopenav/ros/rc_mapping.hpp"
#include "slopenav/sim/simulator.hpp"
#include "slopenav/vehicle/manual_flight_controller.hpp"

using namespace slopenav;

namespace {

// A distance for JSON: nothing within the search radius is null.
std::string json(double v) { return std::isfinite(v) ? std::to_string(v) : "null"; }

}  // namespace

int main(int argc, char** argv) {
  ::ros::init(argc, argv, "slopenav_sim_node");
  ::ros::NodeHandle nh, pnh("~");
  const std::string config_dir = pnh.param<std::string>("config_dir", SLOPENAV_CONFIG_DIR);
  const std::string scenario_name = pnh.param<std::string>("scenario", "narrow");
  const double duration_s = pnh.param<double>("duration_s", 10.0);
  const int seed_param = pnh.param<int>("seed", -1);
  const std::string summary_file = pnh.param<std::string>("summary", "");
  const double lockstep_timeout_s = pnh.param<double>("lockstep_timeout_s", 2.0);
  try {
    const sim::Scenario scenario = sim::Scenario::load(sim::resolveScenario(scenario_name, config_dir));
    const sim::SimulatorConfig sim_config = sim::SimulatorConfig::load(config_dir);
    const nav::NavConfig nav_config = nav::NavConfig::load(config_dir);
    const slopenav::ros::RosConfig config = slopenav::ros::RosConfig::load(config_dir);
    const std::uint64_t seed = seed_param >= 0 ? static_cast<std::uint64_t>(seed_param) : scenario.world.seed;
    ROS_INFO("slopenav_sim_node: building '%s'", scenario.name.c_str());
    sim::Simulator sim(scenario, sim_config, seed);
    const TimeNs epoch = fromSeconds(config.sim.epoch_s);
    const double accel_to_g =
        sim_config.vehicle.imu.output_in_g ? 1.0 : slopenav::ros::kMetresPerSecondSquaredToG;
    const double stack_hover = nav_config.controller.flatness.hover_throttle;

    auto clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    auto lidar = nh.advertise<livox_ros_driver2::CustomMsg>(config.topics.lidar, 10);
    auto imu = nh.advertise<sensor_msgs::Imu>(config.topics.imu, 400);
    auto rc = nh.advertise<mavros_msgs::RCIn>(config.topics.rc, 10);
    auto state = nh.advertise<mavros_msgs::State>(config.topics.state, 10, true);
    auto truth = nh.advertise<nav_msgs::Odometry>(config.topics.ground_truth, 400);

    std::optional<msgs::BodyRateThrust> setpoint;
    TimeNs stream_start = -1;  // simulated time the setpoint stream began
    std::uint64_t setpoints = 0;
    const auto sub = nh.subscribe<mavros_msgs::AttitudeTarget>(
        config.topics.attitude, 100,
        [&](const mavros_msgs::AttitudeTarget::ConstPtr& m) {
          if (auto command =
                  slopenav::ros::fromAttitudeTarget(*m, stack_hover, config.autopilot.hover_thrust)) {
            command->stamp -= epoch;
            setpoint = command;
            ++setpoints;
          }
        },
        ::ros::VoidConstPtr(), ::ros::TransportHints().tcpNoDelay());

    // Wait for the stack to listen before the flight starts (its IMU subscription).
    const ::ros::WallTime wait_until = ::ros::WallTime::now() + ::ros::WallDuration(30.0);
    while (::ros::ok() && imu.getNumSubscribers() == 0 && ::ros::WallTime::now() < wait_until)
      ::ros::WallDuration(0.05).sleep();

    vehicle::ManualFlightController manual(sim_config.vehicle.vehicle.manual_flight);
    const TimeNs manual_period = periodOf(100.0);
    const TimeNs imu_period = periodOf(sim_config.vehicle.imu.rate_hz);
    const TimeNs mpc_period = periodOf(nav_config.settings.mpc_rate_hz);
    TimeNs next_manual = 0;
    msgs::JoystickCommand joystick;
    bool offboard = false;
    double offboard_s = 0.0;
    std::uint64_t lockstep_timeouts = 0;
    double min_clearance = std::numeric_limits<double>::infinity(), d_min = min_clearance;
    const TimeNs end = fromSeconds(duration_s);
    const ::ros::WallTime wall_start = ::ros::WallTime::now();

    const auto publishState = [&] {
      mavros_msgs::State s;
      s.header.stamp = slopenav::ros::toRosTime(sim.now() + epoch);
      s.connected = true;
      s.armed = true;
      s.mode = offboard ? config.autopilot.offboard_mode : "POSCTL";
      state.publish(s);
    };
    publishState();
    while (::ros::ok() && sim.now() < end && !sim.finished()) {
      sim.step();
      const sim::SensorOutputs out = sim.takeOutputs();
      const TimeNs now = sim.now();
      rosgraph_msgs::Clock c;
      c.clock = slopenav::ros::toRosTime(now + epoch);
      if (out.imu || out.lidar || out.joystick) clock.publish(c);
      if (out.lidar) {
        msgs::LidarFrame frame = *out.lidar;
        frame.timebase_ns += epoch;
        lidar.publish(slopenav::ros::toCustomMsg(frame, "livox_frame"));
      }
      if (out.joystick) {
        joystick = *out.joystick;
        mavros_msgs::RCIn m;
        m.header.stamp = slopenav::ros::toRosTime(joystick.stamp + epoch);
        m.rssi = 255;
        m.channels = slopenav::ros::pwmFromSticks(joystick, config.rc);
        rc.publish(m);
      }
      if (out.imu) {
        msgs::ImuSample sample = *out.imu;
        sample.stamp += epoch;
        sample.linear_acceleration *= accel_to_g;
        imu.publish(slopenav::ros::toImu(sample, "livox_frame"));
        msgs::Odometry t = sim.truthOdometry();
        t.stamp += epoch;
        truth.publish(slopenav::ros::toOdometry(t, config.frames));
        // Lockstep: the stack's latest setpoint must be within one MPC period of this sample.
        const bool expecting = joystick.mode == msgs::FlightMode::Assisted;
        const ::ros::WallTime give_up = ::ros::WallTime::now() + ::ros::WallDuration(lockstep_timeout_s);
        while (::ros::ok()) {
          ::ros::spinOnce();
          if (!expecting || (setpoint && setpoint->stamp + mpc_period > now - imu_period)) break;
          if (::ros::WallTime::now() > give_up) {
            ++lockstep_timeouts;
            break;
          }
          ::ros::WallDuration(0.0002).sleep();
        }
      }
      // PX4's offboard rules, emulated.
      const bool streaming = setpoint && now - setpoint->stamp < fromSeconds(config.sim.offboard_loss_s);
      if (!streaming)
        stream_start = -1;
      else if (stream_start < 0)
        stream_start = now;
      const bool was = offboard;
      offboard = joystick.mode == msgs::FlightMode::Assisted && streaming &&
                 (offboard || now - stream_start >= fromSeconds(config.sim.offboard_warmup_s));
      if (offboard != was || out.joystick) publishState();
      if (offboard) {
        msgs::BodyRateThrust command = *setpoint;
        command.stamp = now;
        sim.setCommand(command);
        offboard_s += toSeconds(sim.physicsPeriod());
      } else if (now >= next_manual) {
        sim.setCommand(manual.update(now, sim.truthOdometry(), joystick));
        next_manual = now + manual_period;
      }
      min_clearance = std::min(min_clearance, sim.proximity().body_clearance);
      d_min = std::min(d_min, sim.proximity().centre_distance);
    }
    const double wall_s = (::ros::WallTime::now() - wall_start).toSec();
    const double size = sim_config.vehicle.vehicle.quadrotor.size();
    ROS_INFO(
        "slopenav_sim_node: %.1f s flown (%.1f s offboard) in %.1f s of wall time, %zu collisions, d_min "
        "%.2f m",
        toSeconds(sim.now()), offboard_s, wall_s, sim.contacts().size(), d_min);
    if (!summary_file.empty()) {
      std::ofstream f(summary_file);
      f << "{\"scenario\": \"" << scenario.name << "\", \"flight_time_s\": " << toSeconds(sim.now())
        << ", \"offboard_s\": " << offboard_s << ", \"wall_time_s\": " << wall_s
        << ", \"collisions\": " << sim.contacts().size() << ", \"d_min_m\": " << json(d_min)
        << ", \"min_clearance_m\": " << json(min_clearance) << ", \"drone_size_m\": " << size
        << ", \"setpoints_received\": " << setpoints << ", \"lockstep_timeouts\": " << lockstep_timeouts
        << "}\n";
    }
  } catch (const std::exception& e) {
    ROS_FATAL("slopenav_sim_node: %s", e.what());
    return 1;
  }
  return 0;
}
