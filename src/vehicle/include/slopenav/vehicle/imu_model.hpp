#pragma once
// The inertial sensor (config/imu.yaml): the Mid-360's built-in ICM-40609-class IMU.
//
// A sample at time t reads, in the IMU frame (FLU):
//   angular velocity  = R_bi^T w + b_g + n_g
//   specific force    = R_bi^T (R_wb^T (a - g_w) + dw x r + w x (w x r)) + b_a + n_a
// with a the kinematic acceleration of the body origin, g_w = (0, 0, -g), r the IMU position
// in the body frame (lever arm) and R_bi the IMU-to-body rotation. A unit at rest reads +g on
// its z axis. n are white noises of the configured densities (std per sample = density *
// sqrt(rate)), b biases that start from a turn-on draw and random-walk with the configured
// densities; optional vibration noise scales with the rotor load. Output optionally in g.
//
// Samples are stamped on the shared clock at multiples of the period (k / rate_hz). Every
// random draw comes from the seed, a fixed number per sample, so the sequence is deterministic.

#include <cstdint>

#include "slopenav/common/config.hpp"
#include "slopenav/common/pose.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/msgs/imu.hpp"
#include "slopenav/vehicle/quadrotor.hpp"

namespace slopenav::vehicle {

struct ImuParams {
  double rate_hz = 200.0;
  /// The IMU in the body frame. Default: the LiDAR mount (0, 0, 0.10) m, level, plus the
  /// Mid-360's IMU offset (11.0, 23.29, -44.12) mm from the LiDAR origin. Not read from
  /// imu.yaml: the simulator derives it from the LiDAR mounting in lidar.yaml, the one place
  /// where the sensor's pose is configured.
  Pose imu_in_body{Vec3(0.011, 0.02329, 0.10 - 0.04412), Quat::Identity()};
  /// ICM-40609-D datasheet: 4.5 mdps/sqrt(Hz) and 100 ug/sqrt(Hz).
  double gyro_noise_density = degToRad(4.5e-3);    ///< rad/s/sqrt(Hz)
  double accel_noise_density = 100e-6 * kGravity;  ///< m/s^2/sqrt(Hz)
  /// Bias random walk (not in the datasheet; typical of the MEMS class, docs/vehicle.md).
  double gyro_bias_random_walk = 2.0e-5;   ///< rad/s^2/sqrt(Hz)
  double accel_bias_random_walk = 3.0e-3;  ///< m/s^3/sqrt(Hz)
  /// Standard deviation of the turn-on bias, per axis.
  double gyro_bias_initial_sigma = 0.002;  ///< rad/s
  double accel_bias_initial_sigma = 0.02;  ///< m/s^2
  /// Extra white noise from propeller vibration at hover load, per axis (0: off).
  double vibration_gyro_sigma = 0.0;   ///< rad/s
  double vibration_accel_sigma = 0.0;  ///< m/s^2
  /// Report specific force in g (as the Mid-360's own IMU does) instead of m/s^2.
  bool output_in_g = false;

  static ImuParams fromYaml(const ConfigNode& node);
  /// Standard deviations per sample of the white noises.
  double gyroNoiseSigma() const;
  double accelNoiseSigma() const;
};

/// Specific force (m/s^2) in the body frame at a point `lever_arm` of the body.
Vec3 specificForceAt(const RigidBodyMotion& motion, const Vec3& lever_arm);

class ImuModel {
 public:
  ImuModel(const ImuParams& params, std::uint64_t seed);

  const ImuParams& params() const { return params_; }
  TimeNs period() const { return period_; }
  /// Stamp of the next sample: the first multiple of the period after the last sample (or 0).
  TimeNs nextSampleTime() const { return next_sample_time_; }

  /// The sample at time t (normally nextSampleTime()) from the truth at that instant. Times
  /// must increase; a time in the past or a non-finite motion throws std::invalid_argument.
  msgs::ImuSample sample(TimeNs t, const RigidBodyMotion& motion);

  const Vec3& gyroBias() const { return gyro_bias_; }
  const Vec3& accelBias() const { return accel_bias_; }

 private:
  Vec3 gaussian(Rng& rng, double sigma);

  ImuParams params_;
  TimeNs period_;
  Rng gyro_noise_rng_;
  Rng accel_noise_rng_;
  Rng bias_walk_rng_;
  Rng vibration_rng_;
  Vec3 gyro_bias_;
  Vec3 accel_bias_;
  TimeNs last_sample_time_ = 0;
  bool has_sampled_ = false;
  TimeNs next_sample_time_ = 0;
};

}  // namespace slopenav::vehicle
