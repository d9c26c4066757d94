#pragma once
// The adapter's outputs as ROS 1 publishers, one per topic, advertised at the first message.

#include <ros/ros.h>

#include <map>
#include <string>

#include "slopenav/ros/stack_adapter.hpp"

namespace slopenav::ros {

class RosPublisherSink final : public OutputSink {
 public:
  explicit RosPublisherSink(::ros::NodeHandle& nh) : nh_(nh) {}
  void publish(const std::string& topic, const mavros_msgs::AttitudeTarget& msg) override {
    send(topic, msg);
  }
  void publish(const std::string& topic, const nav_msgs::Odometry& msg) override { send(topic, msg); }
  void publish(const std::string& topic, const tf2_msgs::TFMessage& msg) override { send(topic, msg); }
  void publish(const std::string& topic, const sensor_msgs::PointCloud2& msg) override { send(topic, msg); }
  void publish(const std::string& topic, const visualization_msgs::Marker& msg) override { send(topic, msg); }
  void publish(const std::string& topic, const std_msgs::String& msg) override { send(topic, msg); }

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

}  // namespace slopenav::ros
