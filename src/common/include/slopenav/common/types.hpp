#pragma once
// Math types shared by every module.
//
// Frames: the world frame is ENU with z up; body and sensor frames are FLU (x forward, y left,
// z up). Units are SI throughout (metres, seconds, radians); degrees appear only at the edges
// (configuration files and reports).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace slopenav {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec3f = Eigen::Vector3f;
using Vec3i = Eigen::Vector3i;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// A sphere, e.g. one of the spheres that approximate the drone's body for collision checks.
struct Sphere {
  Vec3 center = Vec3::Zero();  ///< m
  double radius = 0.0;         ///< m
};

/// Standard gravity (m/s^2). The world's gravity vector is (0, 0, -kGravity).
inline constexpr double kGravity = 9.80665;
inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
inline constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

/// Wraps an angle to (-pi, pi].
double wrapAngle(double angle);

/// Yaw (rotation about world z) of an orientation, in (-pi, pi].
double yawOf(const Quat& orientation);

/// Rotation about world z by `yaw`.
Quat yawRotation(double yaw);

/// Rotation from roll, pitch, yaw (radians): R = Rz(yaw) * Ry(pitch) * Rx(roll).
Quat rotationFromRollPitchYaw(const Vec3& rpy);

/// Skew-symmetric matrix with skew(a) * b == a.cross(b).
Mat3 skew(const Vec3& a);

/// True when every component is finite (no NaN, no infinity).
template <typename Derived>
bool allFinite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}

}  // namespace slopenav
