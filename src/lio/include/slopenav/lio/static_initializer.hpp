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
// mean norm, that norm is within max_norm_error of one g (in either unit: a sensor's scale error
// is far smaller, a vehicle that accelerates or is pushed by the wind is not), and the gyro
// neither varies nor reads more than a plausible bias. Nothing else initialises: a start that is
// never static is refused for as long as it lasts (the windows turned down are counted), because
// gravity taken from a moving window tilts the whole estimate. Even a static window in the air
// only shows the thrust's direction; a drone starts standing on the ground for that reason.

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
  double max_norm_error = 0.02;       ///< | |mean| / (1 g) - 1 | in the detected unit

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
  ImuReading last_reading;  ///< the window's last sample, rescaled
};

class StaticInitializer {
 public:
  explicit StaticInitializer(const StaticInitConfig& config = {});

  /// Adds a finite sample, in time order. Returns the initialisation as soon as the window is
  /// static; nothing before.
  std::optional<ImuInitialisation> add(const msgs::ImuSample& sample);

  /// Full windows turned down as not static, so far.
  std::size_t rejectedWindows() const { return rejected_windows_; }

 private:
  StaticInitConfig config_;
  std::vector<msgs::ImuSample> window_;  // ring buffer of the last `samples` samples
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  std::size_t rejected_windows_ = 0;
};

}  // namespace slopenav::lio
