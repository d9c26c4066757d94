#include "slopenav/ros/conversions.hpp"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace slopenav::ros {

namespace {

geometry_msgs::Vector3 toVector3(const Vec3& v) {
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}
Vec3 fromVector3(const geometry_msgs::Vector3& m) { return {m.x, m.y, m.z}; }

geometry_msgs::Quaternion toQuaternion(const Quat& q) {
  geometry_msgs::Quaternion m;
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  return m;
}

// A field of a PointCloud2 by name and datatype; nullptr when missing or of another type.
const sensor_msgs::PointField* fieldOf(const sensor_msgs::PointCloud2& msg, const char* name,
                                       std::uint8_t type) {
  for (const auto& f : msg.fields)
    if (f.name == name) return f.datatype == type && f.count == 1 ? &f : nullptr;
  return nullptr;
}

template <typename T>
T read(const std::uint8_t* point, const sensor_msgs::PointField& field) {
  T value;
  std::memcpy(&value, point + field.offset, sizeof(T));
  return value;
}

}  // namespace

TimeNs toTimeNs(const ::ros::Time& t) { return static_cast<TimeNs>(t.toNSec()); }

::ros::Time toRosTime(TimeNs t) {
  if (t < 0) throw std::invalid_argument("a negative time has no ROS time");
  ::ros::Time r;
  r.fromNSec(static_cast<std::uint64_t>(t));
  return r;
}

msgs::LidarFrame fromCustomMsg(const livox_ros_driver2::CustomMsg& msg) {
  msgs::LidarFrame frame;
  frame.timebase_ns = static_cast<TimeNs>(msg.timebase);
  frame.lidar_id = msg.lidar_id;
  frame.points.reserve(msg.points.size());
  for (const auto& p : msg.points)
    frame.points.push_back({p.x, p.y, p.z, p.offset_time, p.reflectivity, p.tag, p.line});
  return frame;
}

livox_ros_driver2::CustomMsg toCustomMsg(const msgs::LidarFrame& frame, const std::string& frame_id) {
  livox_ros_driver2::CustomMsg msg;
  // The driver stamps the header with the frame's time base.
  msg.header.stamp = toRosTime(frame.timebase_ns);
  msg.header.frame_id = frame_id;
  msg.timebase = static_cast<std::uint64_t>(frame.timebase_ns);
  msg.point_num = static_cast<std::uint32_t>(frame.points.size());
  msg.lidar_id = static_cast<std::uint8_t>(frame.lidar_id);
  msg.points.resize(frame.points.size());
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    const msgs::LidarPoint& p = frame.points[i];
    auto& m = msg.points[i];
    m.offset_time = p.offset_time_ns;
    m.x = p.x;
    m.y = p.y;
    m.z = p.z;
    m.reflectivity = p.reflectivity;
    m.tag = p.tag;
    m.line = p.line;
  }
  return msg;
}

std::variant<msgs::LidarFrame, CloudError> fromPointCloud2(const sensor_msgs::PointCloud2& msg,
                                                           bool spherical) {
  using sensor_msgs::PointField;
  const PointField* x = fieldOf(msg, "x", PointField::FLOAT32);
  const PointField* y = fieldOf(msg, "y", PointField::FLOAT32);
  const PointField* z = fieldOf(msg, "z", PointField::FLOAT32);
  const PointField* offset = fieldOf(msg, "offset_time", PointField::UINT32);
  const PointField* stamp = fieldOf(msg, "timestamp", PointField::FLOAT64);
  const PointField* line = fieldOf(msg, "line", PointField::UINT8);
  const PointField* theta = fieldOf(msg, "theta", PointField::FLOAT32);
  const PointField* phi = fieldOf(msg, "phi", PointField::FLOAT32);
  std::string missing;
  if (!x || !y || !z) missing += " float32 x, y, z;";
  if (!offset && !stamp) missing += " uint32 offset_time or float64 timestamp;";
  if (spherical && (!theta || !phi))
    missing += " float32 theta, phi (lidar.no_return_directions: spherical);";
  const std::size_t points = static_cast<std::size_t>(msg.width) * msg.height;
  if (msg.data.size() < points * msg.point_step) missing += " data shorter than width x height x point_step;";
  if (!missing.empty()) return CloudError{"PointCloud2 without" + missing};

  const auto pointAt = [&](std::size_t i) { return msg.data.data() + i * msg.point_step; };
  // Absolute firing times (livox_ros_driver2's `timestamp`) become offsets from the earliest.
  const auto firingTime = [&](const std::uint8_t* point) {
    return static_cast<TimeNs>(std::llround(read<double>(point, *stamp)));
  };
  msgs::LidarFrame frame;
  frame.timebase_ns = toTimeNs(msg.header.stamp);
  if (!offset && points > 0) {
    frame.timebase_ns = firingTime(pointAt(0));
    for (std::size_t i = 1; i < points; ++i)
      frame.timebase_ns = std::min(frame.timebase_ns, firingTime(pointAt(i)));
  }
  frame.points.reserve(points);
  for (std::size_t i = 0; i < points; ++i) {
    const std::uint8_t* point = pointAt(i);
    msgs::LidarPoint p;
    p.x = read<float>(point, *x);
    p.y = read<float>(point, *y);
    p.z = read<float>(point, *z);
    if (line) p.line = read<std::uint8_t>(point, *line);
    p.offset_time_ns = offset ? read<std::uint32_t>(point, *offset)
                              : static_cast<std::uint32_t>(firingTime(point) - frame.timebase_ns);
    if (spherical && msgs::isInvalidReturn(p)) {
      const double th = read<float>(point, *theta), ph = read<float>(point, *phi);
      const bool finite = std::isfinite(th) && std::isfinite(ph);
      frame.invalid_directions.push_back(finite ? Vec3f(static_cast<float>(std::sin(th) * std::cos(ph)),
                                                        static_cast<float>(std::sin(th) * std::sin(ph)),
                                                        static_cast<float>(std::cos(th)))
                                                : Vec3f::Zero().eval());
    }
    frame.points.push_back(p);
  }
  return frame;
}

msgs::ImuSample fromImu(const sensor_msgs::Imu& msg) {
  msgs::ImuSample s;
  s.stamp = toTimeNs(msg.header.stamp);
  s.angular_velocity = fromVector3(msg.angular_velocity);
  s.linear_acceleration = fromVector3(msg.linear_acceleration);
  return s;
}

sensor_msgs::Imu toImu(const msgs::ImuSample& sample, const std::string& frame_id) {
  sensor_msgs::Imu msg;
  msg.header.stamp = toRosTime(sample.stamp);
  msg.header.frame_id = frame_id;
  msg.orientation_covariance[0] = -1.0;  // no orientation estimate
  msg.angular_velocity = toVector3(sample.angular_velocity);
  msg.linear_acceleration = toVector3(sample.linear_acceleration);
  return msg;
}

nav_msgs::Odometry toOdometry(const msgs::Odometry& o, const Frames& frames) {
  nav_msgs::Odometry msg;
  msg.header.stamp = toRosTime(o.stamp);
  msg.header.frame_id = frames.world;
  msg.child_frame_id = frames.body;
  msg.pose.pose.position.x = o.position.x();
  msg.pose.pose.position.y = o.position.y();
  msg.pose.pose.position.z = o.position.z();
  msg.pose.pose.orientation = toQuaternion(o.orientation);
  // nav_msgs/Odometry's twist is in the child (body) frame.
  msg.twist.twist.linear = toVector3(o.orientation.conjugate() * o.velocity);
  msg.twist.twist.angular = toVector3(o.angular_velocity);
  return msg;
}

geometry_msgs::TransformStamped toTransform(const msgs::Odometry& o, const Frames& frames) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = toRosTime(o.stamp);
  t.header.frame_id = frames.world;
  t.child_frame_id = frames.body;
  t.transform.translation = toVector3(o.position);
  t.transform.rotation = toQuaternion(o.orientation);
  return t;
}

msgs::Odometry fromOdometry(const nav_msgs::Odometry& msg) {
  msgs::Odometry o;
  o.stamp = toTimeNs(msg.header.stamp);
  const auto& p = msg.pose.pose;
  o.position = Vec3(p.position.x, p.position.y, p.position.z);
  o.orientation = Quat(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z).normalized();
  o.velocity = o.orientation * fromVector3(msg.twist.twist.linear);
  o.angular_velocity = fromVector3(msg.twist.twist.angular);
  o.source = msgs::OdometrySource::GroundTruth;
  return o;
}

mavros_msgs::AttitudeTarget toAttitudeTarget(const msgs::BodyRateThrust& command, double stack_hover_throttle,
                                             double hover_thrust) {
  mavros_msgs::AttitudeTarget msg;
  msg.header.stamp = toRosTime(command.stamp);
  msg.type_mask = mavros_msgs::AttitudeTarget::IGNORE_ATTITUDE;
  msg.orientation.w = 1.0;
  msg.body_rate = toVector3(command.body_rate);
  msg.thrust =
      static_cast<float>(std::clamp(command.throttle * hover_thrust / stack_hover_throttle, 0.0, 1.0));
  return msg;
}

std::optional<msgs::BodyRateThrust> fromAttitudeTarget(const mavros_msgs::AttitudeTarget& msg,
                                                       double stack_hover_throttle, double hover_thrust) {
  constexpr std::uint8_t kRates =
      mavros_msgs::AttitudeTarget::IGNORE_ROLL_RATE | mavros_msgs::AttitudeTarget::IGNORE_PITCH_RATE |
      mavros_msgs::AttitudeTarget::IGNORE_YAW_RATE | mavros_msgs::AttitudeTarget::IGNORE_THRUST;
  if ((msg.type_mask & kRates) != 0 || (msg.type_mask & mavros_msgs::AttitudeTarget::IGNORE_ATTITUDE) == 0)
    return std::nullopt;
  msgs::BodyRateThrust command;
  command.stamp = toTimeNs(msg.header.stamp);
  command.body_rate = fromVector3(msg.body_rate);
  command.throttle = static_cast<double>(msg.thrust) * stack_hover_throttle / hover_thrust;
  return command;
}

sensor_msgs::PointCloud2 toPointCloud2(std::span<const Vec3f> points, TimeNs stamp,
                                       const std::string& frame_id, std::span<const float> state) {
  sensor_msgs::PointCloud2 msg;
  msg.header.stamp = toRosTime(stamp);
  msg.header.frame_id = frame_id;
  sensor_msgs::PointCloud2Modifier modifier(msg);
  if (state.empty()) {
    modifier.setPointCloud2Fields(3, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1,
                                  sensor_msgs::PointField::FLOAT32, "z", 1, sensor_msgs::PointField::FLOAT32);
  } else {
    modifier.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1,
                                  sensor_msgs::PointField::FLOAT32, "z", 1, sensor_msgs::PointField::FLOAT32,
                                  "state", 1, sensor_msgs::PointField::FLOAT32);
  }
  modifier.resize(points.size());
  msg.height = 1;
  msg.width = static_cast<std::uint32_t>(points.size());
  msg.is_dense = true;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::uint8_t* p = msg.data.data() + i * msg.point_step;
    std::memcpy(p, points[i].data(), 3 * sizeof(float));
    if (!state.empty()) std::memcpy(p + 3 * sizeof(float), &state[i], sizeof(float));
  }
  return msg;
}

visualization_msgs::Marker toPathMarker(const msgs::ReferencePath& path, const std::string& frame_id) {
  visualization_msgs::Marker m;
  m.header.stamp = toRosTime(path.stamp);
  m.header.frame_id = frame_id;
  m.ns = "reference_path";
  m.type = visualization_msgs::Marker::LINE_STRIP;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = 0.05;
  m.color.g = 1.0f;
  m.color.a = 1.0f;
  for (const Vec3& p : path.points) {
    geometry_msgs::Point q;
    q.x = p.x();
    q.y = p.y();
    q.z = p.z();
    m.points.push_back(q);
  }
  return m;
}

visualization_msgs::Marker toCorridorMarker(const msgs::Corridor& corridor, const std::string& frame_id) {
  visualization_msgs::Marker m;
  m.header.stamp = toRosTime(corridor.stamp);
  m.header.frame_id = frame_id;
  m.ns = "corridor";
  m.type = visualization_msgs::Marker::TRIANGLE_LIST;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color.r = 0.2f;
  m.color.g = 0.6f;
  m.color.b = 1.0f;
  m.color.a = 0.25f;
  constexpr double kHalfSide = 0.5;  // m: a patch of each face plane, enough to see its place and tilt
  for (const msgs::Halfspace& face : corridor.faces) {
    const Vec3 n = face.normal.normalized();
    const Vec3 foot = corridor.seed - face.signedDistance(corridor.seed) * n;
    const Vec3 u = n.unitOrthogonal() * kHalfSide;
    const Vec3 v = n.cross(u);
    const Vec3 c[4] = {foot - u - v, foot + u - v, foot + u + v, foot - u + v};
    for (int k : {0, 1, 2, 0, 2, 3}) {
      geometry_msgs::Point q;
      q.x = c[k].x();
      q.y = c[k].y();
      q.z = c[k].z();
      m.points.push_back(q);
    }
  }
  return m;
}

}  // namespace slopenav::ros
