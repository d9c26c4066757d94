#pragma once
// The state of the LiDAR-inertial odometry on its manifold, and its 23-dimensional error state.
//
// The filter estimates the IMU's pose in the world frame (ENU, z up), the LiDAR's pose in the IMU
// frame (the extrinsic), the IMU's velocity, the gyro and accelerometer biases and the gravity
// vector, whose norm is fixed (a point on the 2-sphere S2, 2 degrees of freedom).
//
// Error state layout (ErrorState indices):
//   [0, 3)  position          world, m           p = p^ + dp
//   [3, 6)  attitude          rad                R = R^ * Exp(dtheta)   (IMU to world)
//   [6, 9)  LiDAR rotation    rad                R_IL = R_IL^ * Exp(d)  (LiDAR to IMU)
//   [9, 12) LiDAR position    IMU frame, m
//   [12,15) velocity          world, m/s
//   [15,18) gyro bias         rad/s
//   [18,21) accel bias        m/s^2
//   [21,23) gravity           rad                g = Exp(B(g^) * dg) * g^  (B: tangent basis)

#include <Eigen/Core>

#include "slopenav/common/pose.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::lio {

inline constexpr int kStateDim = 23;
using ErrorState = Eigen::Matrix<double, kStateDim, 1>;
using StateCovariance = Eigen::Matrix<double, kStateDim, kStateDim>;

/// First index of each block of the error state.
namespace idx {
inline constexpr int kPosition = 0;
inline constexpr int kAttitude = 3;
inline constexpr int kLidarRotation = 6;
inline constexpr int kLidarPosition = 9;
inline constexpr int kVelocity = 12;
inline constexpr int kGyroBias = 15;
inline constexpr int kAccelBias = 18;
inline constexpr int kGravity = 21;
/// The point-to-plane measurement depends only on the first 12 dimensions (the two poses).
inline constexpr int kMeasuredDim = 12;
}  // namespace idx

using GravityBasis = Eigen::Matrix<double, 3, 2>;

/// Two orthonormal vectors spanning the plane perpendicular to g; a smooth function of g's
/// direction near "down" (the only place gravity lives in this filter).
GravityBasis gravityTangentBasis(const Vec3& gravity);

struct NavigationState {
  Vec3 position = Vec3::Zero();            ///< IMU origin in the world frame, m
  Quat attitude = Quat::Identity();        ///< IMU to world
  Quat lidar_rotation = Quat::Identity();  ///< LiDAR to IMU
  Vec3 lidar_position = Vec3::Zero();      ///< LiDAR origin in the IMU frame, m
  Vec3 velocity = Vec3::Zero();            ///< IMU velocity in the world frame, m/s
  Vec3 gyro_bias = Vec3::Zero();           ///< rad/s
  Vec3 accel_bias = Vec3::Zero();          ///< m/s^2
  Vec3 gravity{0.0, 0.0, -kGravity};       ///< world frame, m/s^2, norm kept fixed

  /// IMU to world.
  Pose imuPose() const { return {position, attitude}; }
  /// LiDAR to IMU.
  Pose lidarInImu() const { return {lidar_position, lidar_rotation}; }
  /// LiDAR to world.
  Pose lidarPose() const { return imuPose().compose(lidarInImu()); }

  /// x [+] dx: the state moved by an error-state increment.
  NavigationState boxplus(const ErrorState& dx) const;
  /// this [-] reference: the increment that moves `reference` to this state.
  ErrorState boxminus(const NavigationState& reference) const;
};

/// d(Exp(B(g) * dg) * g) / d(dg) at dg = 0: how gravity moves with its 2 error coordinates.
Eigen::Matrix<double, 3, 2> gravityJacobian(const Vec3& gravity);

}  // namespace slopenav::lio
