#pragma once
// What moves ROS 1 messages: publishers, subscribers and bags. ROS 1's serialization headers do
// not compile as C++20 (they use std::allocator<T>::rebind, removed in C++20), so the code that
// serializes (the programs' publishers and subscribers, bag_io.cpp) is compiled as C++17 and
// sees only this header: ROS message types and plain interfaces, no slopenav core header. The
// stack and the simulator are reached through the ports below, made by C++20 code.

#include <livox_ros_driver2/CustomMsg.h>
#include <mavros_msgs/AttitudeTarget.h>
#include <mavros_msgs/RCIn.h>
#include <mavros_msgs/State.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Joy.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/Marker.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace slopenav::ros {

/// Where the stack's outputs go, one call per message, with the topic from ros.yaml.
class OutputSink {
 public:
  virtual ~OutputSink() = default;
  virtual void publish(const std::string& topic, const mavros_msgs::AttitudeTarget& msg) = 0;
  virtual void publish(const std::string& topic, const nav_msgs::Odometry& msg) = 0;
  virtual void publish(const std::string& topic, const tf2_msgs::TFMessage& msg) = 0;
  virtual void publish(const std::string& topic, const sensor_msgs::PointCloud2& msg) = 0;
  virtual void publish(const std::string& topic, const visualization_msgs::Marker& msg) = 0;
  virtual void publish(const std::string& topic, const std_msgs::String& msg) = 0;
};

/// The messages of a bag, or of the network, as they arrive.
class MessageVisitor {
 public:
  virtual ~MessageVisitor() = default;
  /// Called before each message with its receipt time (ns).
  virtual void at(std::int64_t /*time_ns*/) {}
  virtual void on(const std::string& topic, const livox_ros_driver2::CustomMsg& msg) = 0;
  virtual void on(const std::string& topic, const sensor_msgs::PointCloud2& msg) = 0;
  virtual void on(const std::string& topic, const sensor_msgs::Imu& msg) = 0;
  virtual void on(const std::string& topic, const mavros_msgs::RCIn& msg) = 0;
  virtual void on(const std::string& topic, const sensor_msgs::Joy& msg) = 0;
  virtual void on(const std::string& topic, const mavros_msgs::State& msg) = 0;
  virtual void on(const std::string& topic, const nav_msgs::Odometry& msg) = 0;
};

struct BagTopic {
  std::string type;
  std::uint64_t messages = 0;
};

/// A bag opened for reading; throws std::runtime_error naming the file when it cannot be read.
class BagReader {
 public:
  explicit BagReader(const std::string& file);
  ~BagReader();
  const std::map<std::string, BagTopic>& topics() const;
  /// Every message of a type above, in time order over all topics; others are skipped.
  void visit(MessageVisitor& visitor) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A bag opened for writing; throws std::runtime_error naming the file when it cannot be written.
class BagWriter {
 public:
  explicit BagWriter(const std::string& file);
  ~BagWriter();
  void write(const std::string& topic, std::int64_t time_ns, const livox_ros_driver2::CustomMsg& msg);
  void write(const std::string& topic, std::int64_t time_ns, const sensor_msgs::Imu& msg);
  void write(const std::string& topic, std::int64_t time_ns, const mavros_msgs::RCIn& msg);
  void write(const std::string& topic, std::int64_t time_ns, const mavros_msgs::AttitudeTarget& msg);
  void write(const std::string& topic, std::int64_t time_ns, const nav_msgs::Odometry& msg);
  void write(const std::string& topic, std::int64_t time_ns, const tf2_msgs::TFMessage& msg);
  void write(const std::string& topic, std::int64_t time_ns, const sensor_msgs::PointCloud2& msg);
  void write(const std::string& topic, std::int64_t time_ns, const visualization_msgs::Marker& msg);
  void write(const std::string& topic, std::int64_t time_ns, const std_msgs::String& msg);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Log lines of the ports (warning or not).
using PortLog = std::function<void(bool warning, const std::string& message)>;

/// The navigation stack behind ROS messages, for slopenav_node (see stack_adapter.hpp).
class StackPort : public MessageVisitor {
 public:
  /// The ROS topics the port reads, from ros.yaml.
  struct Inputs {
    std::string lidar, imu, rc, joy, state;
    bool point_cloud = false, joy_source = false;
  };
  virtual const Inputs& inputs() const = 0;
  virtual std::int64_t setpointPeriodNs() const = 0;
  virtual void tick(std::int64_t now_ns) = 0;
  virtual std::int64_t lastTick() const = 0;
  /// The port's counters and its frame-to-command latency as JSON.
  virtual std::string statsJson() const = 0;
};
/// Loads the configuration folder; throws with a message naming the file and key on bad input.
std::unique_ptr<StackPort> makeStackPort(const std::string& config_dir, OutputSink& sink, PortLog log);

/// The simulator behind ROS messages, for slopenav_sim_node.
class SimPort {
 public:
  struct Step {
    std::optional<rosgraph_msgs::Clock> clock;
    std::optional<livox_ros_driver2::CustomMsg> lidar;
    std::optional<sensor_msgs::Imu> imu;
    std::optional<mavros_msgs::RCIn> rc;
    std::optional<mavros_msgs::State> state;
    std::optional<nav_msgs::Odometry> truth;
  };
  struct Topics {
    std::string lidar, imu, rc, state, truth, attitude;
  };
  virtual ~SimPort() = default;
  virtual const Topics& topics() const = 0;
  /// Advances one physics step; false once the flight is over.
  virtual bool step(Step& out) = 0;
  virtual void onSetpoint(const mavros_msgs::AttitudeTarget& msg) = 0;
  /// After an IMU sample: the stack's setpoints have not caught up with the simulation yet.
  virtual bool waitingForSetpoint() const = 0;
  virtual void countLockstepTimeout() = 0;
  virtual std::string summaryJson(double wall_s) const = 0;
};
std::unique_ptr<SimPort> makeSimPort(const std::string& config_dir, const std::string& scenario, double duration_s,
                                     std::int64_t seed, PortLog log);

}  // namespace slopenav::ros
