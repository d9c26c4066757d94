#pragma once
// Static initialisation of the IMU: the direction of gravity, the gyro bias and the unit of the
// accelerometer, from a window of samples taken while the vehicle stands still.
//
// At rest the accelerometer reads +g along "up" and the gyro reads its bias. The unit is told
// apart by the norm of the mean specific force: ~1 means the sensor reports in g (the Mid-360's
// built-in IMU), ~9.8 means m/s^2. Every later reading is rescaled by kGravity / |mean|, which
// converts g to m/s^2 and also absorbs a small scale error (FAST-LIO2 does the same).
//
// A window counts as static when every axis of the specific force varies little relative to its
// mean norm and the gyro neither varies nor reads more than a plausible bias. When no static
// window is found within `max_wait_s`, the initialiser gives up waiting: it initialises from the
// latest window (gravity from its mean, gyro bias left at zero for the filter to estimate) and
// says so (static_start == false), because a vehicle that never stands still
// still needs an estimate, and the caller must know it is a poor one.

#include <optional>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/lio/imu_propagation.hpp"
#include "slopenav/msgs/imu.hpp"

namespace slopenav::lio {

struct StaticInitConfig {
  int samples = 100;                  ///< window length (0.5 s at 200 Hz)
  double max_accel_std_ratio = 0.05;  ///< per-axis std of the specific force / |mean|
  double max_gyro_std = 0.05;         ///< rad/s, per axis
  double max_gyro_mean = 0.1;         ///< rad/s: more is a rotation, not a bias
  double max_wait_s = 2.0;            ///< give up waiting for a static window after this

  /// Reads the `initialisation` section of lio.yaml.
  static StaticInitConfig fromYaml(const ConfigNode& node);
};

enum class AccelUnit {
  MetresPerSecondSquared,
  StandardGravity,  ///< the sensor reports in g
};

struct ImuInitialisation {
  TimeNs stamp = 0;                ///< the last sample of the window
  Vec3 up_in_imu = Vec3::UnitZ();  ///< unit direction of the mean specific force, IMU frame
  Vec3 gyro_bias = Vec3::Zero();   ///< rad/s
  double accel_scale = 1.0;        ///< raw accelerometer value times this is m/s^2
  AccelUnit unit = AccelUnit::MetresPerSecondSquared;
  bool static_start = true;  ///< false when the wait ran out (poor estimate)
  ImuReading last_reading;   ///< the window's last sample, rescaled
};

class StaticInitializer {
 public:
  explicit StaticInitializer(const StaticInitConfig& config = {});

  /// Adds a finite sample, in time order. Returns the initialisation as soon as the window is
  /// static (or the wait is over); nothing before.
  std::optional<ImuInitialisation> add(const msgs::ImuSample& sample);

  /// True once a full window was found moving (the caller's cue to warn).
  bool sawMotion() const { return saw_motion_; }

 private:
  StaticInitConfig config_;
  std::vector<msgs::ImuSample> window_;  // ring buffer of the last `samples` samples
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  TimeNs first_stamp_ = 0;
  bool saw_motion_ = false;
};

}  // namespace slopenav::lio
