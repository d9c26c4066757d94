#include "slopenav/ros/replay.hpp"

#include <fmt/format.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>

#include "slopenav/common/point_cloud_ply.hpp"
#include "slopenav/common/stopwatch.hpp"
#include "slopenav/common/tum.hpp"
#include "slopenav/eval/metrics.hpp"
#include "slopenav/eval/report.hpp"
#include "slopenav/eval/voxel_cloud.hpp"
#include "slopenav/planning/joystick_mapping.hpp"
#include "slopenav/ros/conversions.hpp"
#include "slopenav/ros/rc_mapping.hpp"
#include "slopenav/ros/stack_adapter.hpp"

namespace slopenav::ros {

namespace {

struct TopicInfo {
  std::string type;
  std::uint64_t messages = 0;
};

// The bag's topics by name.
std::map<std::string, TopicInfo> topicsOf(const rosbag::Bag& bag) {
  std::map<std::string, TopicInfo> topics;
  rosbag::View view(bag);
  for (const rosbag::ConnectionInfo* c : view.getConnections()) topics[c->topic].type = c->datatype;
  for (const rosbag::MessageInstance& m : view) ++topics[m.getTopic()].messages;
  return topics;
}

// Every needed topic with an accepted type, or an error that says what is missing and what is there.
void requireTopics(const std::map<std::string, TopicInfo>& topics, const RosConfig& c,
                   const std::string& bag) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> needed = {
      {c.topics.lidar,
       c.lidar.input == LidarInput::CustomMsg
           ? std::vector<std::string>{"livox_ros_driver2/CustomMsg", "livox_ros_driver/CustomMsg"}
           : std::vector<std::string>{"sensor_msgs/PointCloud2"}},
      {c.topics.imu, {"sensor_msgs/Imu"}},
      {c.topics.rc, c.rc.source == RcSource::RcIn ? std::vector<std::string>{"mavros_msgs/RCIn"}
                                                  : std::vector<std::string>{"sensor_msgs/Joy"}}};
  std::string missing;
  for (const auto& [topic, types] : needed) {
    const auto it = topics.find(c.rc.source == RcSource::Joy && topic == c.topics.rc ? c.topics.joy : topic);
    const bool ok = it != topics.end() && it->second.messages > 0 &&
                    std::find(types.begin(), types.end(), it->second.type) != types.end();
    if (!ok)
      missing += fmt::format("\n  {} ({})", it == topics.end() ? topic : it->first, fmt::join(types, " or "));
  }
  if (missing.empty()) return;
  std::string found;
  for (const auto& [topic, info] : topics)
    found += fmt::format("\n  {} ({}, {} messages)", topic, info.type, info.messages);
  throw std::runtime_error(fmt::format("{}: the bag lacks what the stack needs:{}\nit has:{}", bag, missing,
                                       found.empty() ? "\n  nothing" : found));
}

// The stack's outputs into a bag at the replay's time, and the registered cloud for cloud.ply.
class BagSink final : public OutputSink {
 public:
  BagSink(const std::filesystem::path& file, const std::string& cloud_topic) : cloud_topic_(cloud_topic) {
    bag_.open(file.string(), rosbag::bagmode::Write);
  }
  void setTime(TimeNs t) { now_ = toRosTime(t); }
  const eval::VoxelCloud& cloud() const { return cloud_; }

  void publish(const std::string& topic, const mavros_msgs::AttitudeTarget& msg) override {
    write(topic, msg);
  }
  void publish(const std::string& topic, const nav_msgs::Odometry& msg) override { write(topic, msg); }
  void publish(const std::string& topic, const tf2_msgs::TFMessage& msg) override { write(topic, msg); }
  void publish(const std::string& topic, const visualization_msgs::Marker& msg) override {
    write(topic, msg);
  }
  void publish(const std::string& topic, const std_msgs::String& msg) override { write(topic, msg); }
  void publish(const std::string& topic, const sensor_msgs::PointCloud2& msg) override {
    write(topic, msg);
    if (topic != cloud_topic_) return;
    for (std::size_t i = 0; i < msg.width; ++i) {
      Vec3f p;
      std::memcpy(p.data(), msg.data.data() + i * msg.point_step, 3 * sizeof(float));
      cloud_.add(p);
    }
  }

 private:
  template <typename M>
  void write(const std::string& topic, const M& msg) {
    bag_.write(topic, now_, msg);
  }
  rosbag::Bag bag_;
  ::ros::Time now_ = ::ros::TIME_MIN;
  std::string cloud_topic_;
  eval::VoxelCloud cloud_{0.1};
};

}  // namespace

nlohmann::json replayBag(const ReplayInputs& inputs, const std::filesystem::path& bag_file,
                         const std::filesystem::path& out, Logger log) {
  const RosConfig& c = inputs.ros;
  rosbag::Bag bag;
  try {
    bag.open(bag_file.string(), rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(bag_file.string() + ": cannot read the bag: " + e.what());
  }
  const auto topics = topicsOf(bag);
  requireTopics(topics, c, bag_file.string());

  std::filesystem::create_directories(out);
  BagSink sink(out / "stack_outputs.bag", c.topics.registered_cloud);
  StackAdapter adapter(inputs.nav, c, inputs.pattern, sink, log);
  // A recorded flight has no autopilot on the line: the pilot's switch alone says who flies.
  mavros_msgs::State offboard;
  offboard.connected = true;
  offboard.mode = c.autopilot.offboard_mode;
  adapter.onState(offboard);

  eval::FlightRecord record;
  record.assistant = "slopenav (replay)";
  std::vector<StampedPose> truth;
  std::optional<msgs::Odometry> latest_truth;
  const planning::JoystickMapping sticks(inputs.nav.planner.joystick);
  msgs::JoystickCommand joystick;
  const TimeNs series_period = periodOf(10.0);
  std::optional<TimeNs> first, next_series;
  TimeNs last = 0;
  Vec3 previous = Vec3::Zero();
  std::map<std::string, std::uint64_t> used;

  const Stopwatch wall;
  rosbag::View view(bag);  // in time order over every topic
  for (const rosbag::MessageInstance& m : view) {
    const TimeNs t = toTimeNs(m.getTime());
    sink.setTime(t);
    if (!first) first = t;
    last = t;
    const std::string& topic = m.getTopic();
    ++used[topic];
    if (topic == c.topics.lidar) {
      if (auto msg = m.instantiate<livox_ros_driver2::CustomMsg>())
        adapter.onLidar(*msg);
      else if (auto cloud = m.instantiate<sensor_msgs::PointCloud2>())
        adapter.onPointCloud(*cloud);
    } else if (topic == c.topics.imu) {
      if (auto msg = m.instantiate<sensor_msgs::Imu>()) adapter.onImu(*msg);
      const auto& odometry = adapter.stack().odometry();
      if (odometry && (record.estimated_trajectory.empty() ||
                       record.estimated_trajectory.back().stamp != odometry->stamp))
        record.estimated_trajectory.push_back({odometry->stamp, {odometry->position, odometry->orientation}});
    } else if (topic == c.topics.rc || topic == c.topics.joy) {
      // The adapter feeds the stack; the series keeps what the pilot asked for.
      std::optional<msgs::JoystickCommand> asked;
      if (auto rc = m.instantiate<mavros_msgs::RCIn>()) {
        adapter.onRc(*rc);
        asked = sticksFromPwm(rc->channels, toTimeNs(rc->header.stamp), c.rc);
      } else if (auto joy = m.instantiate<sensor_msgs::Joy>()) {
        adapter.onJoy(*joy);
        asked = sticksFromAxes(joy->axes, toTimeNs(joy->header.stamp), c.rc);
      }
      if (asked) joystick = *asked;
    } else if (topic == c.topics.state) {
      if (auto msg = m.instantiate<mavros_msgs::State>()) adapter.onState(*msg);
    } else if (topic == c.topics.ground_truth) {
      if (auto msg = m.instantiate<nav_msgs::Odometry>()) {
        latest_truth = fromOdometry(*msg);
        truth.push_back({latest_truth->stamp, {latest_truth->position, latest_truth->orientation}});
      }
    } else {
      --used[topic];
      continue;
    }
    // The report's series: the truth where the bag has it, else the stack's own estimate.
    if (!next_series) next_series = t;
    const std::optional<msgs::Odometry>& state = latest_truth ? latest_truth : adapter.stack().odometry();
    if (t >= *next_series && state) {
      *next_series += series_period;
      eval::SeriesSample s;
      s.t = toSeconds(t - *first);
      s.position = state->position;
      s.velocity = state->velocity;
      s.d_min = s.clearance = std::numeric_limits<double>::infinity();
      const planning::LocalGoal goal = sticks.map(joystick, state->position, yawOf(state->orientation));
      s.stick_velocity = goal.valid()
                             ? (yawRotation(yawOf(state->orientation)) * goal.velocity_yaw_frame).eval()
                             : Vec3::Zero().eval();
      if (const control::Command* command = adapter.stack().lastCommand()) s.mode = command->mode;
      s.pilot_manual = !adapter.stackFlies();
      if (!record.series.empty()) record.trajectory_length += (state->position - previous).norm();
      previous = state->position;
      record.max_speed = std::max(record.max_speed, state->velocity.norm());
      record.series.push_back(s);
    }
  }
  const double wall_s = wall.elapsedMs() * 1e-3;
  const double bag_s = first ? toSeconds(last - *first) : 0.0;
  record.flight_time_s = bag_s;

  // The truth at each estimate's stamp, where the truth covers it.
  std::vector<StampedPose> estimates;
  for (const StampedPose& e : record.estimated_trajectory) {
    if (truth.size() < 2 || e.stamp < truth.front().stamp || e.stamp > truth.back().stamp) continue;
    estimates.push_back(e);
    record.truth_at_estimates.push_back({e.stamp, poseAt(truth, e.stamp)});
  }
  record.truth_trajectory = truth;
  const std::vector<StampedPose> flown = record.estimated_trajectory;
  record.estimated_trajectory = estimates;

  eval::SummaryContext context;
  context.scenario = bag_file.filename().string();
  context.avoidance_distance_m = inputs.nav.map.inflation.r_occ;
  context.unknown_inflation_m = inputs.nav.map.inflation.r_unk;
  context.drone_size_m = inputs.drone_size_m;
  context.stack = &adapter.stack();
  nlohmann::json summary = eval::summaryOf(record, context);
  summary["collisions"] = {{"count", nullptr}, {"events", nlohmann::json::array()}};
  const AdapterStats& a = adapter.stats();
  nlohmann::json messages = nlohmann::json::object();
  for (const auto& [topic, count] : used) messages[topic] = count;
  summary["replay"] = {{"bag", bag_file.string()},
                       {"bag_duration_s", bag_s},
                       {"wall_time_s", wall_s},
                       {"speed_x_real_time", wall_s > 0.0 ? bag_s / wall_s : 0.0},
                       {"messages", messages},
                       {"ground_truth", !truth.empty()},
                       {"imu_acceleration_unit",
                        adapter.stack().lio().accelUnit() == lio::AccelUnit::StandardGravity ? "g" : "m/s^2"},
                       {"setpoints", a.setpoints},
                       {"setpoints_withheld_manual", a.setpoints_withheld},
                       {"rc_too_few_channels", a.rc_too_few_channels},
                       {"clouds_refused", a.clouds_refused},
                       {"frame_to_command_ms",
                        {{"median", a.frame_to_command_ms.quantile(0.5)},
                         {"p99", a.frame_to_command_ms.quantile(0.99)},
                         {"count", a.frame_to_command_ms.count()}}}};

  std::ofstream(out / "summary.json") << summary.dump(2) << "\n";
  writeTum(out / "trajectory.tum", flown);
  if (!truth.empty()) writeTum(out / "trajectory_truth.tum", truth);
  std::vector<Vec3> occupied;
  adapter.stack().map().collectOccupiedCells(adapter.stack().map().windowBounds(), occupied);
  std::vector<Vec3f> occupied_f;
  for (const Vec3& p : occupied) occupied_f.push_back(p.cast<float>());
  writePointCloudPly(out / "map.ply", occupied_f);
  writePointCloudPly(out / "cloud.ply", sink.cloud().points());
  const world::World no_world;
  eval::writeReport(out / "report.html", {record, summary, no_world, sink.cloud().points()});
  return summary;
}

}  // namespace slopenav::ros
