#pragma once
// The configuration of the navigation stack: its own settings (config/nav.yaml) and those of the
// modules it owns (lio.yaml, map.yaml, planner.yaml, control.yaml). The LiDAR's scan pattern is
// not configuration but a part of the sensor, given to the stack by whoever builds it.

#include <cstdint>
#include <filesystem>
#include <optional>

#include "slopenav/control/mpc_controller.hpp"
#include "slopenav/lio/lio_config.hpp"
#include "slopenav/mapping/map_config.hpp"
#include "slopenav/planning/planner_config.hpp"
#include "slopenav/planning/takeoff.hpp"

namespace slopenav::nav {

/// Where the stack's odometry and registered frames come from.
enum class Localization : std::uint8_t {
  Lio,       ///< its own LiDAR-inertial odometry, from the LiDAR frames and IMU samples
  External,  ///< given from outside: another estimator, or the simulator's truth (fault isolation)
};
const char* toString(Localization localization);

/// How the flight begins. A drone is armed standing on the ground; the stack idles its motors
/// until its odometry is initialised (on the ground, where the IMU is truly static) and the pilot
/// pushes the up stick, then climbs straight up and hands over to the assisted flight.
struct TakeoffSettings {
  bool on_ground = true;  ///< false: the stack starts in flight (for tests that spawn it hovering)
  double stick = 0.5;     ///< up stick that asks for the take-off
  planning::TakeoffParams climb;

  static TakeoffSettings fromYaml(const ConfigNode& node);
};

struct NavSettings {
  double path_rate_hz = 10.0;       ///< reference path and corridor (the paper's 10 Hz)
  double mpc_rate_hz = 100.0;       ///< MPC and command (the paper's 100 Hz)
  double joystick_timeout_s = 0.5;  ///< RC silence after which the drone brakes and holds
  double map_timeout_s = 0.2;       ///< map silence (LiDAR dropout) after which it brakes
  /// Consecutive degenerate LIO updates before braking (one odd frame is not a failure).
  int degenerate_updates_to_brake = 3;
  Localization localization = Localization::Lio;
  TakeoffSettings takeoff;

  static NavSettings fromYaml(const ConfigNode& node);
};

struct NavConfig {
  NavSettings settings;
  lio::LioConfig lio;
  mapping::MapConfig map;
  planning::PlannerConfig planner;
  control::ControllerConfig controller;

  /// Loads every file from the configuration folder; unknown keys are errors.
  static NavConfig load(const std::filesystem::path& config_dir);

  /// The user-defined obstacle avoidance distance d_0 is the occupied inflation radius r_occ;
  /// the unknown inflation radius r_unk is r_unk when given, else d_0 (a flight sets both, so
  /// map.yaml's radii apply only where no flight sets them, as in `bench map`). Throws
  /// ConfigError if the map rejects them.
  void setInflationRadii(double d0, std::optional<double> r_unk = std::nullopt);
};

}  // namespace slopenav::nav
