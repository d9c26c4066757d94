#include "slopenav/ros/stack_adapter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <span>
#include <variant>

#include "slopenav/ros/conversions.hpp"
#include "slopenav/ros/rc_mapping.hpp"

namespace slopenav::ros {

namespace {

// Repeated input problems are logged at their 1st, 10th, 100th, ... occurrence.
bool worthLogging(std::uint64_t count) {
  while (count >= 10 && count % 10 == 0) count /= 10;
  return count == 1;
}

std_msgs::String text(std::string s) {
  std_msgs::String msg;
  msg.data = std::move(s);
  return msg;
}

}  // namespace

StackAdapter::StackAdapter(const nav::NavConfig& nav_config, const RosConfig& config,
                           std::shared_ptr<const msgs::BeamPattern> pattern, OutputSink& sink, Logger log)
    : config_(config),
      sink_(sink),
      log_(log),
      stack_(nav_config,
             pattern ? std::make_shared<EpochShiftedPattern>(std::move(pattern),
                                                             fromSeconds(config.lidar.pattern_epoch_s))
                     : nullptr,
             std::move(log)),
      stack_hover_throttle_(nav_config.controller.flatness.hover_throttle) {}

void StackAdapter::acceptFrame(msgs::LidarFrame frame) {
  ++stats_.lidar_frames;
  frames_arrived_.emplace_back(frame.timebase_ns, Stopwatch());
  // Frames the stack refuses (out of order, empty) never map; keep the arrivals bounded.
  if (frames_arrived_.size() > 16) frames_arrived_.pop_front();
  stack_.onLidarFrame(std::move(frame));
}

void StackAdapter::onLidar(const livox_ros_driver2::CustomMsg& msg) { acceptFrame(fromCustomMsg(msg)); }

void StackAdapter::onPointCloud(const sensor_msgs::PointCloud2& msg) {
  auto frame = fromPointCloud2(msg, config_.lidar.no_return_directions == NoReturnDirections::Spherical);
  if (const auto* error = std::get_if<CloudError>(&frame)) {
    if (worthLogging(++stats_.clouds_refused))
      log_.warn("ros: refused a LiDAR cloud on {}: {} ({} so far)", config_.topics.lidar, error->what,
                stats_.clouds_refused);
    return;
  }
  acceptFrame(std::move(std::get<msgs::LidarFrame>(frame)));
}

void StackAdapter::onImu(const sensor_msgs::Imu& msg) {
  ++stats_.imu_samples;
  const msgs::ImuSample sample = fromImu(msg);
  stack_.onImu(sample);
  if (const auto& odometry = stack_.odometry(); odometry && odometry->stamp != last_odometry_) {
    last_odometry_ = odometry->stamp;
    sink_.publish(config_.topics.odometry, toOdometry(*odometry, config_.frames));
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(toTransform(*odometry, config_.frames));
    sink_.publish("/tf", tf);
  }
  tick(sample.stamp);
}

void StackAdapter::onRc(const mavros_msgs::RCIn& msg) {
  ++stats_.rc_messages;
  const auto sticks = sticksFromPwm(msg.channels, toTimeNs(msg.header.stamp), config_.rc);
  if (!sticks) {
    // No sticks at all: the stack's joystick timeout brakes and holds if it lasts.
    if (worthLogging(++stats_.rc_too_few_channels))
      log_.warn("ros: RC message with {} channels, the channel map needs {} ({} so far)", msg.channels.size(),
                config_.rc.channelsNeeded(), stats_.rc_too_few_channels);
    return;
  }
  pilot_assisted_ = sticks->mode == msgs::FlightMode::Assisted;
  stack_.onJoystick(*sticks);
}

void StackAdapter::onJoy(const sensor_msgs::Joy& msg) {
  ++stats_.rc_messages;
  const auto sticks = sticksFromAxes(msg.axes, toTimeNs(msg.header.stamp), config_.rc);
  if (!sticks) {
    if (worthLogging(++stats_.rc_too_few_channels))
      log_.warn("ros: joystick message with {} axes, the channel map needs {} ({} so far)", msg.axes.size(),
                config_.rc.channelsNeeded(), stats_.rc_too_few_channels);
    return;
  }
  pilot_assisted_ = sticks->mode == msgs::FlightMode::Assisted;
  stack_.onJoystick(*sticks);
}

void StackAdapter::onState(const mavros_msgs::State& msg) {
  ++stats_.state_messages;
  const bool offboard = msg.connected && msg.mode == config_.autopilot.offboard_mode;
  if (offboard != offboard_ || msg.armed != armed_)
    log_.info("ros: autopilot {}, mode {}{}", msg.armed ? "armed" : "disarmed", msg.mode,
              offboard ? " (the stack flies while the pilot's switch is at assisted)" : "");
  offboard_ = offboard;
  armed_ = msg.armed;
}

void StackAdapter::tick(TimeNs now) {
  now = std::max(now, last_tick_);
  last_tick_ = now;
  const auto command = stack_.tick(now);
  publishOutputs(now);
  if (!command) return;
  if (command->cause != last_cause_) {
    sink_.publish(config_.topics.fallbacks,
                  text(fmt::format("{} -> {}", nav::toString(last_cause_), nav::toString(command->cause))));
    last_cause_ = command->cause;
  }
  if (!pilot_assisted_) {
    ++stats_.setpoints_withheld;
    return;
  }
  // Nothing is streamed before the stack's odometry exists: PX4 then stays in the pilot's mode,
  // because a stack that does not know where the drone is cannot tell standing from flying.
  if (!stack_.odometry()) {
    ++stats_.setpoints_withheld_no_odometry;
    return;
  }
  sink_.publish(config_.topics.attitude,
                toAttitudeTarget(command->command, stack_hover_throttle_, config_.autopilot.hover_thrust));
  ++stats_.setpoints;
  if (mapped_frame_arrival_) {
    stats_.frame_to_command_ms.add(mapped_frame_arrival_->elapsedMs());
    mapped_frame_arrival_.reset();
  }
}

void StackAdapter::publishOutputs(TimeNs now) {
  const std::string& world = config_.frames.world;
  if (auto frame = stack_.takeRegisteredFrame()) {
    while (!frames_arrived_.empty() && frames_arrived_.front().first < frame->timebase_ns)
      frames_arrived_.pop_front();
    if (!frames_arrived_.empty() && frames_arrived_.front().first == frame->timebase_ns) {
      mapped_frame_arrival_ = frames_arrived_.front().second;
      frames_arrived_.pop_front();
    }
    std::vector<Vec3f> points;
    points.reserve(frame->points.size());
    for (const auto& p : frame->points) points.push_back(p.position);
    sink_.publish(config_.topics.registered_cloud, toPointCloud2(points, frame->stamp, world));
  }
  const planning::FrontendOutput& plan = stack_.lastPlan();
  if (plan.path.usable() && plan.corridor.ok() && plan.path.path.stamp != last_plan_) {
    last_plan_ = plan.path.path.stamp;
    sink_.publish(config_.topics.path, toPathMarker(plan.path.path, world));
    sink_.publish(config_.topics.corridor, toCorridorMarker(plan.corridor.corridor, world));
  }
  if (now >= next_map_ && stack_.odometry()) {
    next_map_ = now + periodOf(config_.output.map_rate_hz);
    const mapping::OccupancyMap& map = stack_.map();
    std::vector<Vec3> cells;
    map.collectOccupiedCells(map.windowBounds(), cells);
    std::vector<Vec3f> occupied(cells.size());
    std::transform(cells.begin(), cells.end(), occupied.begin(),
                   [](const Vec3& c) { return c.cast<float>().eval(); });
    sink_.publish(config_.topics.occupied, toPointCloud2(occupied, now, world));
    // The inflated cells in a box around the drone (the whole window would be millions).
    const Vec3 centre = stack_.odometry()->position;
    const Vec3& half = config_.output.inflated_half_extent_m;
    const Vec3i lo = map.indexOf(centre - half), hi = map.indexOf(centre + half);
    std::vector<Vec3f> inflated;
    std::vector<float> state;
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) {
          const Vec3i idx(x, y, z);
          if (!map.inWindow(idx)) continue;
          const mapping::Inflation s = map.inflation(idx);
          if (s == mapping::Inflation::None) continue;
          inflated.push_back(map.centerOf(idx).cast<float>());
          state.push_back(static_cast<float>(s));
        }
    sink_.publish(config_.topics.inflated, toPointCloud2(inflated, now, world, state));
  }
  if (now >= next_status_) {
    next_status_ = now + periodOf(config_.output.status_rate_hz);
    sink_.publish(config_.topics.status, text(statusText()));
  }
}

std::string StackAdapter::statusText() const {
  const control::Command* last = stack_.lastCommand();
  std::string episodes;
  const nav::FallbackStats& f = stack_.fallbacks();
  for (std::size_t c = 1; c < nav::kFallbackCauseCount; ++c) {
    if (f.episodes[c] == 0) continue;
    episodes += fmt::format("{}{}={}", episodes.empty() ? "" : ",",
                            nav::toString(static_cast<nav::FallbackCause>(c)), f.episodes[c]);
  }
  return fmt::format("mode={} cause={} pilot={} autopilot={}{} lio={} fallback_episodes={}",
                     last ? control::toString(last->mode) : "none", nav::toString(last_cause_),
                     pilot_assisted_ ? "assisted" : "manual", offboard_ ? "offboard" : "not_offboard",
                     armed_ ? ",armed" : "", stack_.lio().initialised() ? "ready" : "initialising",
                     episodes.empty() ? "none" : episodes);
}

}  // namespace slopenav::ros
