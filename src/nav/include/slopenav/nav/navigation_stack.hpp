#pragma once
// The navigation stack of the drone: localization, mapping, planning and control at the paper's
// rates, fed only with what a real drone has (IMU samples, LiDAR frames, joystick commands) and
// commanding body rates and throttle. It holds only what flies: the same object runs in the
// simulator's closed loop, in a recorded flight's replay and on the drone.
//
//   onImu()        200 Hz  LIO propagation -> odometry; a frame the LIO registers is inserted
//                          into the map at once (30 Hz)
//   onLidarFrame() 30 Hz   buffered by the LIO until the IMU covers the frame
//   onJoystick()   10 Hz   the pilot's latest sticks
//   tick(now)              call at least at the MPC rate: runs the frontend when due (10 Hz:
//                          local goal, reference path, corridor) and the MPC when due (100 Hz),
//                          and returns the command when the MPC ran
//
// With `localization: external` the stack's own LIO is off and the odometry and registered
// frames come from outside, through onOdometry() and onRegisteredFrame() (another estimator on
// the drone, or the simulator's truth when a flight isolates faults).
//
// A flight begins on the ground (takeoff.on_ground): the motors idle until the odometry is
// initialised and the pilot pushes the up stick, then the stack climbs straight up in a column
// (planning/takeoff.hpp) and, at the take-off height, starts the assisted flight. A drone the
// pilot took off in the autopilot's own mode is seen rising on the odometry and flown assisted
// at once (braking to a hold first), never idled.
//
// Failures brake and hold, inside the last valid corridor when there is one: invalid or lost
// joystick, stale map (LiDAR dropout), stale odometry (IMU gap), LIO not ready or degenerate,
// no path or no corridor, an infeasible or unsolved QP. Each is counted by cause, as episodes
// (a change into that cause) and as MPC ticks spent in it. Nothing is ever commanded without
// the MPC's limits, and no valid corridor is ever ignored.

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "slopenav/common/log.hpp"
#include "slopenav/common/stats.hpp"
#include "slopenav/control/mpc_controller.hpp"
#include "slopenav/lio/lidar_inertial_odometry.hpp"
#include "slopenav/mapping/occupancy_map.hpp"
#include "slopenav/msgs/beam_pattern.hpp"
#include "slopenav/msgs/body_rate_thrust.hpp"
#include "slopenav/msgs/imu.hpp"
#include "slopenav/msgs/joystick.hpp"
#include "slopenav/msgs/lidar.hpp"
#include "slopenav/msgs/odometry.hpp"
#include "slopenav/msgs/registered_frame.hpp"
#include "slopenav/nav/fallback_cause.hpp"
#include "slopenav/nav/nav_config.hpp"
#include "slopenav/planning/frontend.hpp"

namespace slopenav::nav {

enum class FlightPhase : std::uint8_t {
  OnGround,   ///< standing, motors idle, waiting for the odometry and the pilot's take-off
  TakingOff,  ///< climbing in the take-off column
  Flying,     ///< the assisted flight
};
const char* toString(FlightPhase phase);

/// The command of one MPC tick.
struct NavCommand {
  msgs::BodyRateThrust command;
  control::CommandMode mode = control::CommandMode::LevelHover;
  FallbackCause cause = FallbackCause::None;
  FlightPhase phase = FlightPhase::Flying;
};

/// Compute time of each module, milliseconds, in bounded memory (see StreamingSummary).
struct NavTimings {
  StreamingSummary lio_imu;   ///< IMU propagation to odometry (the 200 Hz output's latency)
  StreamingSummary lio_scan;  ///< one LiDAR frame: undistortion, update
  StreamingSummary map;       ///< one registered frame into the occupancy map
  StreamingSummary frontend;  ///< local goal + reference path + corridor
  StreamingSummary mpc;       ///< MPC + flatness
};

/// Fallbacks from the take-off on (standing on the ground, why the stack has not taken off yet is
/// counted apart, in ground_wait_ticks: the odometry initialising, the pilot not asking, ...).
struct FallbackStats {
  std::array<std::uint64_t, kFallbackCauseCount> episodes{};
  std::array<std::uint64_t, kFallbackCauseCount> ticks{};
  std::array<std::uint64_t, kFallbackCauseCount> ground_wait_ticks{};
  std::uint64_t mpc_ticks = 0;
  /// Frontend runs whose plan failed (the corridor_failure fallback), by the stage that failed
  /// and its status, e.g. "corridor: seed_too_close_to_obstacle", "path: start_escape_failed".
  std::map<std::string, std::uint64_t> planning_failures;

  std::uint64_t episodesOf(FallbackCause c) const { return episodes[static_cast<std::size_t>(c)]; }
  std::uint64_t ticksOf(FallbackCause c) const { return ticks[static_cast<std::size_t>(c)]; }
};

/// Inputs the stack skipped because its localization does not use them (a wiring fault of the
/// integration: LiDAR frames with external localization, odometry or registered frames with
/// its own LIO).
struct SkippedInputs {
  std::uint64_t lidar_frames = 0;
  std::uint64_t odometry = 0;
  std::uint64_t registered_frames = 0;
};

class NavigationStack {
 public:
  /// `pattern` is the LiDAR's scan pattern, which recovers the beams of returns that came back as
  /// points at the origin (no return, or the near-range blind zone). Throws ConfigError without one.
  /// `log` receives the modules' notes on skipped inputs (stderr by default).
  NavigationStack(const NavConfig& config, std::shared_ptr<const msgs::BeamPattern> pattern,
                  Logger log = Logger());

  void onImu(const msgs::ImuSample& sample);
  void onLidarFrame(msgs::LidarFrame frame);
  void onJoystick(const msgs::JoystickCommand& joystick);
  /// External localization only: the odometry to fly with (its source is kept as given).
  void onOdometry(const msgs::Odometry& odometry);
  /// External localization only: a frame registered in the world, into the map.
  void onRegisteredFrame(msgs::RegisteredFrame frame);

  std::optional<NavCommand> tick(TimeNs now);

  const NavConfig& config() const { return config_; }
  FlightPhase phase() const { return phase_; }
  /// When the take-off began and when it ended (the assisted flight began); -1 until then.
  TimeNs takeoffStart() const { return takeoff_start_; }
  TimeNs takeoffEnd() const { return takeoff_end_; }
  const mapping::OccupancyMap& map() const { return *map_; }
  const lio::LidarInertialOdometry& lio() const { return *lio_; }
  /// The latest odometry the stack flies with.
  const std::optional<msgs::Odometry>& odometry() const { return odometry_; }
  const planning::FrontendOutput& lastPlan() const { return plan_; }
  /// The controller's last command with its prediction; null before the first MPC tick.
  const control::Command* lastCommand() const { return last_command_; }
  /// The MPC controller (its last QP, for benchmarks).
  const control::MpcController& controller() const { return *controller_; }
  const NavTimings& timings() const { return timings_; }
  const FallbackStats& fallbacks() const { return fallbacks_; }
  const SkippedInputs& skippedInputs() const { return skipped_; }
  const mapping::FrameStats& lastMapStats() const { return map_stats_; }
  /// The last frame inserted into the map (kept until taken), for a viewer or a recorded cloud.
  std::optional<msgs::RegisteredFrame> takeRegisteredFrame() {
    return std::exchange(registered_out_, std::nullopt);
  }

 private:
  bool ownLio() const { return config_.settings.localization == Localization::Lio; }
  void insertIntoMap(msgs::RegisteredFrame frame);
  void runFrontend(TimeNs now);
  const control::Command& runBackend(TimeNs now, FallbackCause& cause);
  const control::Command& onGround(TimeNs now, FallbackCause& cause);
  const control::Command& takingOff(TimeNs now, FallbackCause cause);
  bool takeoffRequested(TimeNs now) const;
  FallbackCause inputFailure(TimeNs now) const;
  void countCause(FallbackCause cause);

  NavConfig config_;
  std::shared_ptr<const msgs::BeamPattern> pattern_;
  std::unique_ptr<lio::LidarInertialOdometry> lio_;
  std::unique_ptr<mapping::OccupancyMap> map_;
  planning::Frontend frontend_;
  std::unique_ptr<control::MpcController> controller_;

  std::optional<msgs::Odometry> odometry_;
  std::optional<msgs::JoystickCommand> joystick_;
  planning::FrontendOutput plan_;
  FallbackCause plan_cause_ = FallbackCause::LioNotReady;
  const control::Command* last_command_ = nullptr;
  FallbackCause last_cause_ = FallbackCause::None;
  int degenerate_streak_ = 0;
  std::size_t seen_degenerate_updates_ = 0;
  std::size_t seen_updates_ = 0;

  FlightPhase phase_ = FlightPhase::Flying;
  std::optional<Vec3> stood_at_;      ///< the first odometry while standing on the ground
  Vec3 takeoff_from_ = Vec3::Zero();  ///< where the drone stood when the take-off began
  double takeoff_yaw_ = 0.0;
  TimeNs takeoff_start_ = -1;
  TimeNs takeoff_end_ = -1;
  planning::TakeoffPlan takeoff_plan_;

  std::optional<msgs::RegisteredFrame> registered_out_;
  mapping::FrameStats map_stats_;

  TimeNs path_period_;
  TimeNs mpc_period_;
  TimeNs next_path_tick_ = 0;
  TimeNs next_mpc_tick_ = 0;
  NavTimings timings_;
  FallbackStats fallbacks_;
  SkippedInputs skipped_;
};

}  // namespace slopenav::nav
