#pragma once
// The navigation stack of the drone: localization, mapping, planning and control at the paper's
// rates, fed only with what a real drone has (IMU samples, LiDAR frames, joystick commands) and
// commanding body rates and throttle.
//
//   onImu()        200 Hz  LIO propagation -> odometry; a frame the LIO registers is inserted
//                          into the map at once (30 Hz)
//   onLidarFrame() 30 Hz   buffered by the LIO until the IMU covers the frame
//   onJoystick()   10 Hz   the pilot's latest sticks
//   tick(now)              call at least at the MPC rate: runs the frontend when due (10 Hz:
//                          local goal, reference path, corridor) and the MPC when due (100 Hz),
//                          and returns the command when the MPC ran
//
// Failures brake and hold, inside the last valid corridor when there is one: invalid or lost
// joystick, stale map (LiDAR dropout), stale odometry (IMU gap), LIO not ready or degenerate,
// no path or no corridor, an infeasible or unsolved QP. Each is counted by cause, as episodes
// (a change into that cause) and as MPC ticks spent in it. Nothing is ever commanded without
// the MPC's limits, and no valid corridor is ever ignored.

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "slopenav/control/mpc_controller.hpp"
#include "slopenav/lio/lidar_inertial_odometry.hpp"
#include "slopenav/mapping/occupancy_map.hpp"
#include "slopenav/msgs/body_rate_thrust.hpp"
#include "slopenav/msgs/imu.hpp"
#include "slopenav/msgs/joystick.hpp"
#include "slopenav/msgs/lidar.hpp"
#include "slopenav/msgs/odometry.hpp"
#include "slopenav/nav/nav_config.hpp"
#include "slopenav/nav/truth_registration.hpp"
#include "slopenav/planning/frontend.hpp"

namespace slopenav::nav {

/// The command of one MPC tick.
struct NavCommand {
  msgs::BodyRateThrust command;
  /// When the command reaches the autopilot: the tick time, plus the MPC's compute time when
  /// latency injection is on.
  TimeNs apply_at = 0;
  control::CommandMode mode = control::CommandMode::LevelHover;
  control::FallbackCause cause = control::FallbackCause::None;
};

/// Compute time of each module, one sample per call, milliseconds.
struct NavTimings {
  std::vector<double> lio_imu_ms;   ///< IMU propagation to odometry (the 200 Hz output's latency)
  std::vector<double> lio_scan_ms;  ///< one LiDAR frame: undistortion, update, map insertion
  std::vector<double> map_ms;       ///< one registered frame into the occupancy map
  std::vector<double> frontend_ms;  ///< local goal + reference path + corridor
  std::vector<double> mpc_ms;       ///< MPC + flatness
};

struct FallbackStats {
  std::array<std::uint64_t, control::kFallbackCauseCount> episodes{};
  std::array<std::uint64_t, control::kFallbackCauseCount> ticks{};
  std::uint64_t mpc_ticks = 0;
  /// Frontend runs whose plan failed (the corridor_failure fallback), by the stage that failed
  /// and its status, e.g. "corridor: seed_too_close_to_obstacle", "path: start_escape_failed".
  std::map<std::string, std::uint64_t> planning_failures;
};

class NavigationStack {
 public:
  explicit NavigationStack(const NavConfig& config);

  void onImu(const msgs::ImuSample& sample);
  void onLidarFrame(msgs::LidarFrame frame);
  void onJoystick(const msgs::JoystickCommand& joystick);
  /// The simulator's truth, used only when settings.ground_truth_odometry is on (else ignored).
  void onTruthOdometry(const msgs::Odometry& truth);

  std::optional<NavCommand> tick(TimeNs now);

  const NavConfig& config() const { return config_; }
  const mapping::OccupancyMap& map() const { return *map_; }
  const lio::LidarInertialOdometry& lio() const { return *lio_; }
  /// The latest odometry the stack flies with (LIO, or truth with the switch on).
  const std::optional<msgs::Odometry>& odometry() const { return odometry_; }
  const planning::FrontendOutput& lastPlan() const { return plan_; }
  /// The controller's last command with its prediction; null before the first MPC tick.
  const control::Command* lastCommand() const { return last_command_; }
  /// The MPC controller (its last QP, for benchmarks).
  const control::MpcController& controller() const { return *controller_; }
  const NavTimings& timings() const { return timings_; }
  const FallbackStats& fallbacks() const { return fallbacks_; }
  const mapping::FrameStats& lastMapStats() const { return map_stats_; }
  /// The last frame registered in the world (kept until taken), for the evaluator's point cloud.
  std::optional<msgs::RegisteredFrame> takeRegisteredFrame() {
    return std::exchange(registered_out_, std::nullopt);
  }

 private:
  void insertIntoMap(msgs::RegisteredFrame frame, TimeNs now, double upstream_ms);
  void releaseDelayedFrames(TimeNs now);
  void runFrontend(TimeNs now);
  const control::Command& runBackend(TimeNs now);
  control::FallbackCause inputFailure(TimeNs now) const;
  void countCause(control::FallbackCause cause);
  TimeNs delayOf(double compute_ms) const;

  NavConfig config_;
  msgs::Mid360Pattern pattern_;
  std::unique_ptr<lio::LidarInertialOdometry> lio_;
  std::unique_ptr<mapping::OccupancyMap> map_;
  planning::Frontend frontend_;
  std::unique_ptr<control::MpcController> controller_;
  TruthRegistration truth_registration_;

  std::optional<msgs::Odometry> odometry_;
  std::optional<msgs::JoystickCommand> joystick_;
  planning::FrontendOutput plan_;
  planning::FrontendOutput pending_plan_;
  TimeNs pending_plan_release_ = -1;
  control::FallbackCause plan_cause_ = control::FallbackCause::LioNotReady;
  control::FallbackCause pending_plan_cause_ = control::FallbackCause::LioNotReady;
  const control::Command* last_command_ = nullptr;
  control::FallbackCause last_cause_ = control::FallbackCause::None;
  int degenerate_streak_ = 0;
  std::size_t seen_degenerate_updates_ = 0;
  std::size_t seen_updates_ = 0;

  /// Registered frames waiting for the time their computation would have ended (latency).
  std::deque<std::pair<TimeNs, msgs::RegisteredFrame>> delayed_frames_;
  double last_map_ms_ = 0.0;
  std::optional<msgs::RegisteredFrame> registered_out_;
  mapping::FrameStats map_stats_;

  TimeNs path_period_;
  TimeNs mpc_period_;
  TimeNs next_path_tick_ = 0;
  TimeNs next_mpc_tick_ = 0;
  NavTimings timings_;
  FallbackStats fallbacks_;
};

}  // namespace slopenav::nav
