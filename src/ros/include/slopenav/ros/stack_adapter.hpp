#pragma once
// The navigation stack behind ROS 1 messages: what slopenav_node runs on the drone and what
// `slopenav replay` runs over a bag. It feeds the stack the driver's and the autopilot's messages
// as they come and hands what the stack produces to an OutputSink (publishers on the drone, the
// output bag in a replay). It adds no safety logic of its own: losing the RC, the LiDAR or the
// IMU brakes and holds through the stack's own fallbacks, exactly as in simulation.
//
// Hand-over to the pilot: the stack's setpoints stream (at each MPC tick, which PX4 needs before
// it accepts OFFBOARD and during it) while the pilot's mode switch is at assisted. At manual they
// stop, and PX4 leaves OFFBOARD (at once when the same switch is its offboard switch, else on
// the stream's loss), so the pilot flies; the stack goes on seeing the sensors meanwhile.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "slopenav/common/log.hpp"
#include "slopenav/common/stats.hpp"
#include "slopenav/common/stopwatch.hpp"
#include "slopenav/msgs/beam_pattern.hpp"
#include "slopenav/nav/navigation_stack.hpp"
#include "slopenav/ros/ros_config.hpp"
#include "slopenav/ros/transport.hpp"

namespace slopenav::ros {

/// A scan pattern whose time 0 falls at `epoch` on the shared clock (the unit's firing sequence
/// started then).
class EpochShiftedPattern final : public msgs::BeamPattern {
 public:
  EpochShiftedPattern(std::shared_ptr<const msgs::BeamPattern> pattern, TimeNs epoch)
      : pattern_(std::move(pattern)), epoch_(epoch) {}
  int lines() const override { return pattern_->lines(); }
  Vec3 direction(TimeNs t, int line) const override { return pattern_->direction(t - epoch_, line); }

 private:
  std::shared_ptr<const msgs::BeamPattern> pattern_;
  TimeNs epoch_;
};

/// Messages the adapter refused, by reason (each also logged at its 1st, 10th, 100th, ...).
struct AdapterStats {
  std::uint64_t lidar_frames = 0, imu_samples = 0, rc_messages = 0, state_messages = 0;
  std::uint64_t rc_too_few_channels = 0;  ///< RC messages without the channels of the map (RC lost)
  std::uint64_t clouds_refused = 0;       ///< PointCloud2 frames without the needed fields
  std::uint64_t setpoints = 0;            ///< AttitudeTargets sent
  std::uint64_t setpoints_withheld = 0;   ///< MPC commands not sent: the pilot's switch at manual
  std::uint64_t setpoints_withheld_no_odometry = 0;  ///< not sent: the stack has had no odometry yet
  /// Wall time from a LiDAR frame's arrival to the first setpoint computed with it in the map, ms.
  StreamingSummary frame_to_command_ms;
};

class StackAdapter {
 public:
  /// `pattern` is the LiDAR's scan pattern with its time 0 at the sensor's start; the adapter
  /// shifts it to ros.yaml's pattern epoch.
  StackAdapter(const nav::NavConfig& nav_config, const RosConfig& config,
               std::shared_ptr<const msgs::BeamPattern> pattern, OutputSink& sink, Logger log = Logger());

  void onLidar(const livox_ros_driver2::CustomMsg& msg);
  void onPointCloud(const sensor_msgs::PointCloud2& msg);
  /// Feeds the sample, publishes the odometry (and tf) it gives, and runs the stack's due work
  /// at the sample's stamp.
  void onImu(const sensor_msgs::Imu& msg);
  void onRc(const mavros_msgs::RCIn& msg);
  void onJoy(const sensor_msgs::Joy& msg);
  void onState(const mavros_msgs::State& msg);
  /// Runs the stack's due work at `now` (never before an earlier call's time): the node calls it
  /// from a timer too, so that braking setpoints go on when the sensors fall silent.
  void tick(TimeNs now);

  const nav::NavigationStack& stack() const { return stack_; }
  const AdapterStats& stats() const { return stats_; }
  /// The pilot's mode switch lets the stack fly, and the autopilot is in offboard control.
  bool stackFlies() const { return pilot_assisted_ && offboard_; }
  TimeNs lastTick() const { return last_tick_; }

 private:
  void acceptFrame(msgs::LidarFrame frame);
  void publishOutputs(TimeNs now);
  std::string statusText() const;

  RosConfig config_;
  OutputSink& sink_;
  Logger log_;
  nav::NavigationStack stack_;
  double stack_hover_throttle_;

  bool pilot_assisted_ = false;
  bool offboard_ = false;
  bool armed_ = false;
  TimeNs last_tick_ = 0;
  TimeNs last_odometry_ = -1;
  TimeNs last_plan_ = -1;
  TimeNs next_map_ = 0, next_status_ = 0;
  nav::FallbackCause last_cause_ = nav::FallbackCause::None;
  // The frame-to-command latency: each frame's arrival until it is mapped, then until the next
  // setpoint goes out.
  std::deque<std::pair<TimeNs, Stopwatch>> frames_arrived_;
  std::optional<Stopwatch> mapped_frame_arrival_;
  AdapterStats stats_;
};

}  // namespace slopenav::ros
