#pragma once
// The simulated drone in its world, stepped on one clock.
//
// Each step() advances one physics period (1 ms by default) and, when due, produces what the
// drone's computer receives: an IMU sample (200 Hz), a Mid-360 frame (30 Hz, published at the
// first step after the frame's end, each point cast from the sensor's true pose at its own
// firing time), and a joystick command from the emulated pilot (10 Hz). The caller takes them
// with takeOutputs() and answers with setCommand() (body rates + throttle, held until replaced).
// The truth (state, distances, contacts) is exposed for the evaluator only.
//
// Same scenario, configuration and seed: same outputs, bit for bit.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "slopenav/msgs/body_rate_thrust.hpp"
#include "slopenav/msgs/imu.hpp"
#include "slopenav/msgs/joystick.hpp"
#include "slopenav/msgs/lidar.hpp"
#include "slopenav/msgs/odometry.hpp"
#include "slopenav/sim/faults.hpp"
#include "slopenav/sim/scenario.hpp"
#include "slopenav/vehicle/battery.hpp"
#include "slopenav/vehicle/gimbal.hpp"
#include "slopenav/vehicle/imu_model.hpp"
#include "slopenav/vehicle/pilot_emulator.hpp"
#include "slopenav/vehicle/quadrotor.hpp"
#include "slopenav/vehicle/rate_autopilot.hpp"
#include "slopenav/vehicle/vehicle_config.hpp"
#include "slopenav/vehicle/wind_model.hpp"
#include "slopenav/world/mid360_sensor.hpp"
#include "slopenav/world/scene.hpp"

namespace slopenav::sim {

/// config/sim.yaml: the simulator loop itself.
struct SimSettings {
  double contact_check_rate_hz = 200.0;   ///< body clearance and centre distance, Hz
  double obstacle_search_radius_m = 5.0;  ///< distances beyond this are reported as infinite
  bool stop_on_collision = false;         ///< end the flight at the first contact

  static SimSettings fromYaml(const ConfigNode& node);
};

/// Everything the simulator reads from the configuration folder.
struct SimulatorConfig {
  vehicle::VehicleFiles vehicle;    ///< vehicle.yaml, imu.yaml, wind.yaml
  world::Mid360SensorConfig lidar;  ///< lidar.yaml
  SimSettings settings;             ///< sim.yaml

  static SimulatorConfig load(const std::filesystem::path& config_dir);
};

/// What the drone's computer received during one step.
struct SensorOutputs {
  std::optional<msgs::ImuSample> imu;
  std::optional<msgs::LidarFrame> lidar;
  std::optional<msgs::JoystickCommand> joystick;
};

/// One contact episode between the drone's body and an object.
struct Contact {
  TimeNs time = 0;
  Vec3 drone_position = Vec3::Zero();
  Vec3 point = Vec3::Zero();  ///< the touched surface point
  world::ObjectKind kind = world::ObjectKind::Terrain;
  std::uint32_t object_id = 0;
};

/// The evaluator's view of the last contact check.
struct ProximityTruth {
  TimeNs time = 0;
  double body_clearance = std::numeric_limits<double>::infinity();   ///< <= 0: contact
  double centre_distance = std::numeric_limits<double>::infinity();  ///< d_min at that instant
  world::ObjectKind nearest_kind = world::ObjectKind::Terrain;
};

class Simulator {
 public:
  /// Builds the world of the scenario. `seed` keys every random process of the flight (sensor
  /// noise, IMU, wind, pilot); the world itself comes from the scenario's own seed.
  Simulator(const Scenario& scenario, const SimulatorConfig& config, std::uint64_t seed);
  ~Simulator();

  TimeNs now() const { return quadrotor_.time(); }
  TimeNs physicsPeriod() const { return quadrotor_.period(); }
  const Scenario& scenario() const { return scenario_; }
  const SimulatorConfig& config() const { return config_; }

  /// The autopilot's command, held until replaced. Non-finite commands are rejected by the
  /// autopilot, which keeps the last valid one (counted there).
  void setCommand(const msgs::BodyRateThrust& command) { command_ = command; }
  /// Advances one physics period. Does nothing once finished().
  void step();
  /// Stopped by a collision (when configured so) or by an empty battery.
  bool finished() const { return finished_; }
  /// The drone has taken off: it rose once at least its own size above the ground below it
  /// (true from the start when it starts hovering). The evaluator's clearances count from then.
  bool airborne() const { return airborne_; }
  /// It stands on the ground (at the start, before it took off, or after a touchdown).
  bool landed() const { return quadrotor_.landed(); }

  /// The sensor outputs produced since the last call (at most one of each per step).
  SensorOutputs takeOutputs() { return std::exchange(outputs_, SensorOutputs{}); }

  // The truth, for the evaluator only.
  const vehicle::QuadrotorState& truthState() const { return quadrotor_.state(); }
  msgs::Odometry truthOdometry() const { return quadrotor_.truthOdometry(); }
  /// The LiDAR's true world pose now.
  Pose truthLidarPose() const;
  const ProximityTruth& proximity() const { return proximity_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  const vehicle::Battery& battery() const { return battery_; }
  vehicle::LedState led() const { return battery_.led(now()); }
  double gimbalPitch() const { return gimbal_.pitch(); }
  const vehicle::PilotEmulator& pilot() const { return pilot_; }
  const vehicle::RateAutopilot& autopilot() const { return autopilot_; }
  const world::Scene& scene() const { return *scene_; }
  const world::World& world() const { return world_; }
  const world::Mid360Sensor& lidar() const { return *lidar_; }
  const world::CaptureStats& lastCaptureStats() const { return capture_stats_; }
  const msgs::BodyRateThrust& command() const { return command_; }
  /// The scenario's faults and what they did so far.
  const FaultInjector& faults() const { return faults_; }

 private:
  void captureLidarFrame();
  void checkContacts();
  void checkGround();
  struct GroundBelow {
    double height = 0.0;
    world::ObjectKind kind = world::ObjectKind::Terrain;
    std::uint32_t object_id = 0;
  };
  /// The first surface straight below `p` within `reach` (foliage and nets solid).
  std::optional<GroundBelow> groundBelow(const Vec3& p, double reach) const;

  Scenario scenario_;
  SimulatorConfig config_;
  world::World world_;
  std::unique_ptr<world::Scene> scene_;
  std::unique_ptr<world::Mid360Sensor> lidar_;
  vehicle::Quadrotor quadrotor_;
  vehicle::RateAutopilot autopilot_;
  vehicle::ImuModel imu_;
  vehicle::WindModel wind_;
  vehicle::Battery battery_;
  vehicle::Gimbal gimbal_;
  vehicle::PilotEmulator pilot_;
  FaultInjector faults_;
  msgs::BodyRateThrust command_;
  msgs::JoystickCommand last_joystick_;

  TimeNs frame_begin_ = 0;
  TimeNs contact_period_;
  TimeNs next_contact_check_ = 0;
  /// Body poses at every physics step of the frame being scanned (the first at frame_begin_).
  std::vector<StampedPose> frame_poses_;
  std::vector<Sphere> body_spheres_;
  std::vector<Vec3> actor_positions_;  ///< what the pilot saw of the actors at its last tick
  world::CaptureStats capture_stats_;
  ProximityTruth proximity_;
  std::vector<Contact> contacts_;
  bool in_contact_ = false;
  bool finished_ = false;
  bool airborne_ = false;

  SensorOutputs outputs_;
};

}  // namespace slopenav::sim
