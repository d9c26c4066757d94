#pragma once
// Faults of the drone's sensors and radio link, injected into what the simulator delivers, for
// testing that every one of them ends in a counted fallback and no collision. A scenario lists
// them under `faults:` (keys and units in docs/vehicle.md, "Fault injection"); each is active
// over [start_s, start_s + duration_s) of simulated time.
//
//   lidar_dropout     no LiDAR frame is delivered
//   lidar_frame_drop  each frame is lost with `probability`
//   imu_gap           no IMU sample is delivered
//   imu_spike         each IMU sample, with `probability`, gets `accel_mps2` / `gyro_rad_s` added
//                     along a random direction (an electrical glitch)
//   imu_saturation    readings are clipped per axis to `accel_limit_mps2` / `gyro_limit_rad_s`
//                     (a sensor range set too small)
//   timestamp_jump    stamps of `sensor` (imu, lidar or joystick) are shifted by `jump_s`
//                     (negative: backwards)
//   corrupt_points    a `fraction` of each frame's points become `kind`: nan, huge (1e9 m) or
//                     origin (all at the sensor origin, a frame that looks like no returns)
//   joystick_loss     no RC command is delivered (the link is lost)
//   stuck_sticks      RC commands keep coming with fresh stamps but the values the sticks had
//                     when the fault began (a frozen receiver)
//   invalid_sticks    RC commands carry NaN sticks
//
// Deterministic: the random choices come from the flight's seed.

#include <cstdint>
#include <optional>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/msgs/imu.hpp"
#include "slopenav/msgs/joystick.hpp"
#include "slopenav/msgs/lidar.hpp"

namespace slopenav::sim {

enum class FaultType : std::uint8_t {
  LidarDropout,
  LidarFrameDrop,
  ImuGap,
  ImuSpike,
  ImuSaturation,
  TimestampJump,
  CorruptPoints,
  JoystickLoss,
  StuckSticks,
  InvalidSticks,
};
const char* toString(FaultType type);

enum class FaultSensor : std::uint8_t { Imu, Lidar, Joystick };
enum class PointCorruption : std::uint8_t { NotANumber, Huge, Origin };

struct Fault {
  FaultType type = FaultType::LidarDropout;
  double start_s = 0.0;
  double duration_s = 0.0;
  double probability = 1.0;               ///< lidar_frame_drop, imu_spike: per frame / sample
  double accel_mps2 = 0.0;                ///< imu_spike: added; imu_saturation: the clip limit
  double gyro_rad_s = 0.0;                ///< imu_spike: added; imu_saturation: the clip limit
  FaultSensor sensor = FaultSensor::Imu;  ///< timestamp_jump
  double jump_s = 0.0;                    ///< timestamp_jump
  PointCorruption corruption = PointCorruption::NotANumber;  ///< corrupt_points
  double fraction = 1.0;                                     ///< corrupt_points

  bool activeAt(TimeNs t) const;
  /// One item of a scenario's `faults:` list (only the keys of its type are allowed).
  static Fault fromYaml(const ConfigNode& node);
};

/// Applies a scenario's faults to the outputs of one simulator step. Counts what it did, so a
/// test can check that a fault really happened.
class FaultInjector {
 public:
  FaultInjector(std::vector<Fault> faults, std::uint64_t seed);

  bool empty() const { return faults_.empty(); }
  const std::vector<Fault>& faults() const { return faults_; }

  /// Each returns false when the sample is lost.
  bool applyToImu(msgs::ImuSample& sample, TimeNs now);
  bool applyToLidar(msgs::LidarFrame& frame, TimeNs now);
  bool applyToJoystick(msgs::JoystickCommand& command, TimeNs now);

  /// Samples changed or lost so far, per fault (same order as faults()).
  const std::vector<std::uint64_t>& hits() const { return hits_; }

 private:
  std::vector<Fault> faults_;
  std::vector<std::uint64_t> hits_;
  Rng rng_;
  /// The sticks frozen by each stuck_sticks fault, from its first command on.
  std::vector<std::optional<msgs::JoystickCommand>> frozen_;
};

}  // namespace slopenav::sim
