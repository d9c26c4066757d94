#pragma once
// Parameters of the LiDAR-inertial odometry (config/lio.yaml). Defaults are FAST-LIO2's (its
// code and its Mid-360 configuration) unless documented otherwise in docs/lio.md.

#include "slopenav/common/config.hpp"
#include "slopenav/common/pose.hpp"
#include "slopenav/kdtree/incremental_kdtree.hpp"
#include "slopenav/lio/imu_propagation.hpp"
#include "slopenav/lio/iterated_update.hpp"
#include "slopenav/lio/local_map.hpp"
#include "slopenav/lio/static_initializer.hpp"

namespace slopenav::lio {

/// Where the sensors sit. The filter runs in the IMU frame; the body frame is the vehicle's
/// (FLU, origin at the centre of mass), in which the odometry is published.
struct ExtrinsicsConfig {
  /// LiDAR to body: the mount of the Mid-360 on the vehicle.
  Pose lidar_in_body{Vec3(0.0, 0.0, 0.1), Quat::Identity()};
  /// IMU to LiDAR: the Mid-360's built-in IMU, (11.0, 23.29, -44.12) mm from the LiDAR origin.
  Pose imu_in_lidar{Vec3(0.011, 0.02329, -0.04412), Quat::Identity()};

  Pose imuInBody() const { return lidar_in_body.compose(imu_in_lidar); }
  static ExtrinsicsConfig fromYaml(const ConfigNode& node);
};

/// Prior of the state at initialisation: the world frame's placement and the initial variances.
struct InitialStateConfig {
  Vec3 body_position = Vec3::Zero();  ///< body origin in the world at initialisation, m
  double body_yaw = 0.0;              ///< rad (roll and pitch come from gravity)
  // Initial variances (FAST-LIO2's): the pose is free relative to a prior map, the extrinsic and
  // gravity are trusted, the biases nearly so.
  double position_variance = 1.0;         ///< m^2
  double attitude_variance = 1.0;         ///< rad^2
  double velocity_variance = 1.0;         ///< (m/s)^2
  double lidar_rotation_variance = 1e-5;  ///< rad^2
  double lidar_position_variance = 1e-5;  ///< m^2
  double gyro_bias_variance = 1e-4;       ///< (rad/s)^2
  double accel_bias_variance = 1e-3;      ///< (m/s^2)^2
  double gravity_variance = 1e-5;         ///< rad^2

  static InitialStateConfig fromYaml(const ConfigNode& node);
};

/// Which points of a frame are registered.
struct ScanConfig {
  double voxel = 0.5;           ///< downsampling voxel of the scan, m (FAST-LIO2's filter_size_surf)
  double blind_distance = 0.1;  ///< closer returns are not registered (Mid-360 blind zone), m

  static ScanConfig fromYaml(const ConfigNode& node);
};

/// Robustness against the input streams.
struct InputConfig {
  double max_imu_gap_s = 0.02;        ///< a longer silence of the IMU is counted and warned about
  int max_pending_frames = 5;         ///< frames waiting for IMU data; older ones are dropped
  double max_frame_duration_s = 0.5;  ///< a frame spanning more is refused as corrupt
  /// How late a frame may arrive after its IMU data. Without frames, the filter itself is
  /// propagated on the IMU to this far behind the newest sample (so IMU data does not pile up,
  /// and a dead LiDAR is noticed); a frame starting before the filter's time is then refused.
  double max_lidar_latency_s = 0.5;

  static InputConfig fromYaml(const ConfigNode& node);
};

struct LioConfig {
  ImuNoise imu_noise;
  StaticInitConfig initialisation;
  InitialStateConfig initial_state;
  ScanConfig scan;
  RegistrationConfig registration;
  LocalMapConfig map;
  kdtree::KdTreeConfig kdtree;
  ExtrinsicsConfig extrinsics;
  InputConfig input;
  /// An update whose smallest position information eigenvalue (1/m^2) is below this is counted
  /// as degenerate: 1e4 is ten perfectly aligned residuals at measurement_variance 1e-3.
  double degenerate_position_information = 1e4;

  /// Reads every section of lio.yaml (all optional); the caller calls root.finish().
  static LioConfig fromYaml(const ConfigNode& root);
};

}  // namespace slopenav::lio
