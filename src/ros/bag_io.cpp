// Compiled as C++17 (see transport.hpp): rosbag reads and writes the messages here.
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <stdexcept>

#include "slopenav/ros/transport.hpp"

namespace slopenav::ros {

namespace {

::ros::Time rosTime(std::int64_t ns) {
  ::ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(ns < 1 ? 1 : ns));  // a bag has no time 0
  return t;
}

template <typename M>
bool deliver(const rosbag::MessageInstance& m, MessageVisitor& visitor) {
  if (auto msg = m.instantiate<M>()) {
    visitor.on(m.getTopic(), *msg);
    return true;
  }
  return false;
}

}  // namespace

struct BagReader::Impl {
  rosbag::Bag bag;
  std::map<std::string, BagTopic> topics;
};

BagReader::BagReader(const std::string& file) : impl_(std::make_unique<Impl>()) {
  try {
    impl_->bag.open(file, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(file + ": cannot read the bag: " + e.what());
  }
  rosbag::View view(impl_->bag);
  for (const rosbag::ConnectionInfo* c : view.getConnections()) impl_->topics[c->topic].type = c->datatype;
  for (const rosbag::MessageInstance& m : view) ++impl_->topics[m.getTopic()].messages;
}

BagReader::~BagReader() = default;

const std::map<std::string, BagTopic>& BagReader::topics() const { return impl_->topics; }

void BagReader::visit(MessageVisitor& visitor) const {
  rosbag::View view(impl_->bag);  // time order over every topic
  for (const rosbag::MessageInstance& m : view) {
    visitor.at(static_cast<std::int64_t>(m.getTime().toNSec()));
    deliver<livox_ros_driver2::CustomMsg>(m, visitor) || deliver<sensor_msgs::PointCloud2>(m, visitor) ||
        deliver<sensor_msgs::Imu>(m, visitor) || deliver<mavros_msgs::RCIn>(m, visitor) ||
        deliver<sensor_msgs::Joy>(m, visitor) || deliver<mavros_msgs::State>(m, visitor) ||
        deliver<nav_msgs::Odometry>(m, visitor);
  }
}

struct BagWriter::Impl {
  rosbag::Bag bag;
};

BagWriter::BagWriter(const std::string& file) : impl_(std::make_unique<Impl>()) {
  try {
    impl_->bag.open(file, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(file + ": cannot write the bag: " + e.what());
  }
}

BagWriter::~BagWriter() { impl_->bag.close(); }

#define SLOPENAV_BAG_WRITE(Type)                                                          \
  void BagWriter::write(const std::string& topic, std::int64_t time_ns, const Type& msg) { \
    impl_->bag.write(topic, rosTime(time_ns), msg);                                       \
  }
SLOPENAV_BAG_WRITE(livox_ros_driver2::CustomMsg)
SLOPENAV_BAG_WRITE(sensor_msgs::Imu)
SLOPENAV_BAG_WRITE(mavros_msgs::RCIn)
SLOPENAV_BAG_WRITE(mavros_msgs::AttitudeTarget)
SLOPENAV_BAG_WRITE(nav_msgs::Odometry)
SLOPENAV_BAG_WRITE(tf2_msgs::TFMessage)
SLOPENAV_BAG_WRITE(sensor_msgs::PointCloud2)
SLOPENAV_BAG_WRITE(visualization_msgs::Marker)
SLOPENAV_BAG_WRITE(std_msgs::String)
#undef SLOPENAV_BAG_WRITE

}  // namespace slopenav::ros
