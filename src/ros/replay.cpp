#include "slopenav/ros/replay.hpp"

#include <fmt/format.h>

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

// Every needed topic with an accepted type, or an error that says what is missing and what is there.
void requireTopics(const std::map<std::string, BagTopic>& topics, const RosConfig& c,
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
  BagSink(const std::filesystem::path& file, const std::string& cloud_topic)
      : bag_(file.string()), cloud_topic_(cloud_topic) {}
  void setTime(TimeNs t) { now_ = t; }
  const eval::VoxelCloud& cloud() const { return cloud_; }

  void publish(const std::string& topic, const mavros_msgs::AttitudeTarget& msg) override { bag_.write(topic, now_, msg); }
  void publish(const std::string& topic, const nav_msgs::Odometry& msg) override { bag_.write(topic, now_, msg); }
  void publish(const std::string& topic, const tf2_msgs::TFMessage& msg) override { bag_.write(topic, now_, msg); }
  void publish(const std::string& topic, const visualization_msgs::Marker& msg) override { bag_.write(topic, now_, msg); }
  void publish(const std::string& topic, const std_msgs::String& msg) override { bag_.write(topic, now_, msg); }
  void publish(const std::string& topic, const sensor_msgs::PointCloud2& msg) override {
    bag_.write(topic, now_, msg);
    if (topic != cloud_topic_) return;
    for (std::size_t i = 0; i < msg.width; ++i) {
      Vec3f p;
      std::memcpy(p.data(), msg.data.data() + i * msg.point_step, 3 * sizeof(float));
      cloud_.add(p);
    }
  }

 private:
  BagWriter bag_;
  TimeNs now_ = 0;
  std::string cloud_topic_;
  eval::VoxelCloud cloud_{0.1};
};

// Feeds the bag's messages to the adapter and records the flight for the summary and report.
class Replayer final : public MessageVisitor {
 public:
  Replayer(const ReplayInputs& inputs, BagSink& sink, StackAdapter& adapter)
      : c_(inputs.ros), sink_(sink), adapter_(adapter), sticks_(inputs.nav.planner.joystick) {
    record.assistant = "slopenav (replay)";
  }

  void at(std::int64_t t) override {
    sink_.setTime(t);
    if (!first) first = t;
    last = t;
  }
  void on(const std::string& topic, const livox_ros_driver2::CustomMsg& msg) override {
    if (topic != c_.topics.lidar) return;
    adapter_.onLidar(msg);
    after(topic);
  }
  void on(const std::string& topic, const sensor_msgs::PointCloud2& msg) override {
    if (topic != c_.topics.lidar) return;
    adapter_.onPointCloud(msg);
    after(topic);
  }
  void on(const std::string& topic, const sensor_msgs::Imu& msg) override {
    if (topic != c_.topics.imu) return;
    adapter_.onImu(msg);
    const auto& odometry = adapter_.stack().odometry();
    if (odometry && (record.estimated_trajectory.empty() || record.estimated_trajectory.back().stamp != odometry->stamp))
      record.estimated_trajectory.push_back({odometry->stamp, {odometry->position, odometry->orientation}});
    after(topic);
  }
  void on(const std::string& topic, const mavros_msgs::RCIn& msg) override {
    if (topic != c_.topics.rc) return;
    adapter_.onRc(msg);
    // The series keeps what the pilot asked for.
    if (auto asked = sticksFromPwm(msg.channels, toTimeNs(msg.header.stamp), c_.rc)) joystick_ = *asked;
    after(topic);
  }
  void on(const std::string& topic, const sensor_msgs::Joy& msg) override {
    if (topic != c_.topics.joy) return;
    adapter_.onJoy(msg);
    if (auto asked = sticksFromAxes(msg.axes, toTimeNs(msg.header.stamp), c_.rc)) joystick_ = *asked;
    after(topic);
  }
  void on(const std::string& topic, const mavros_msgs::State& msg) override {
    if (topic != c_.topics.state) return;
    adapter_.onState(msg);
    after(topic);
  }
  void on(const std::string& topic, const nav_msgs::Odometry& msg) override {
    if (topic != c_.topics.ground_truth) return;
    latest_truth_ = fromOdometry(msg);
    truth.push_back({latest_truth_->stamp, {latest_truth_->position, latest_truth_->orientation}});
    after(topic);
  }

  eval::FlightRecord record;
  std::vector<StampedPose> truth;
  std::map<std::string, std::uint64_t> used;
  std::optional<TimeNs> first;
  TimeNs last = 0;

 private:
  // The report's series at 10 Hz: the truth where the bag has it, else the stack's own estimate.
  void after(const std::string& topic) {
    ++used[topic];
    if (!next_series_) next_series_ = last;
    const std::optional<msgs::Odometry>& state = latest_truth_ ? latest_truth_ : adapter_.stack().odometry();
    if (last < *next_series_ || !state) return;
    *next_series_ += periodOf(10.0);
    eval::SeriesSample s;
    s.t = toSeconds(last - *first);
    s.position = state->position;
    s.velocity = state->velocity;
    s.d_min = s.clearance = std::numeric_limits<double>::infinity();
    const double yaw = yawOf(state->orientation);
    const planning::LocalGoal goal = sticks_.map(joystick_, state->position, yaw);
    s.stick_velocity = goal.valid() ? (yawRotation(yaw) * goal.velocity_yaw_frame).eval() : Vec3::Zero().eval();
    if (const control::Command* command = adapter_.stack().lastCommand()) s.mode = command->mode;
    s.pilot_manual = !adapter_.stackFlies();
    if (!record.series.empty()) record.trajectory_length += (state->position - previous_).norm();
    previous_ = state->position;
    record.max_speed = std::max(record.max_speed, state->velocity.norm());
    record.series.push_back(s);
  }

  const RosConfig& c_;
  BagSink& sink_;
  StackAdapter& adapter_;
  planning::JoystickMapping sticks_;
  msgs::JoystickCommand joystick_;
  std::optional<msgs::Odometry> latest_truth_;
  std::optional<TimeNs> next_series_;
  Vec3 previous_ = Vec3::Zero();
};

}  // namespace

nlohmann::json replayBag(const ReplayInputs& inputs, const std::filesystem::path& bag_file,
                         const std::filesystem::path& out, Logger log) {
  const RosConfig& c = inputs.ros;
  const BagReader bag(bag_file.string());
  requireTopics(bag.topics(), c, bag_file.string());

  std::filesystem::create_directories(out);
  BagSink sink(out / "stack_outputs.bag", c.topics.registered_cloud);
  StackAdapter adapter(inputs.nav, c, inputs.pattern, sink, log);
  // A recorded flight has no autopilot on the line: the pilot's switch alone says who flies.
  mavros_msgs::State offboard;
  offboard.connected = true;
  offboard.mode = c.autopilot.offboard_mode;
  adapter.onState(offboard);

  Replayer replay(inputs, sink, adapter);
  const Stopwatch wall;
  bag.visit(replay);
  const double wall_s = wall.elapsedMs() * 1e-3;
  const double bag_s = replay.first ? toSeconds(replay.last - *replay.first) : 0.0;
  eval::FlightRecord& record = replay.record;
  const std::vector<StampedPose>& truth = replay.truth;
  const std::map<std::string, std::uint64_t>& used = replay.used;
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
