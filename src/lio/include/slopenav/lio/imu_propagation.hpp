#pragma once
// IMU forward propagation of the state and of its covariance.
//
// Between two IMU readings the filter holds the mid-point of their angular velocities and of
// their specific forces constant (FAST-LIO2's mid-point integration). With those, over an
// interval of dt seconds starting at the state (R, p, v):
//   w = (w_a + w_b) / 2 - b_g,   f = (f_a + f_b) / 2 - b_a
//   R(tau) = R Exp(w tau)
//   a      = R Exp(w dt / 2) f + g                      (world acceleration, constant)
//   v(tau) = v + a tau,   p(tau) = p + v tau + a tau^2 / 2
// which is second-order accurate in dt. The same closed form places every LiDAR point of a
// frame at its own firing time (undistortion), so propagation and undistortion agree exactly.

#include <Eigen/Core>

#include "slopenav/common/pose.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/lio/navigation_state.hpp"

namespace slopenav::lio {

/// An IMU reading in SI units (accelerometer already rescaled to m/s^2).
struct ImuReading {
  TimeNs stamp = 0;
  Vec3 angular_velocity = Vec3::Zero();  ///< IMU frame, rad/s
  Vec3 specific_force = Vec3::Zero();    ///< IMU frame, m/s^2 (+g upward at rest)
};

/// Linear interpolation of two readings at time t (a.stamp <= t <= b.stamp, a.stamp < b.stamp).
ImuReading interpolateReading(const ImuReading& a, const ImuReading& b, TimeNs t);

/// Variances of the IMU noise, per reading (FAST-LIO2's convention): the propagation adds
/// (dt * noise) to the integrated quantities, i.e. dt^2 * variance per step.
struct ImuNoise {
  double gyro_variance = 0.1;              ///< (rad/s)^2
  double accel_variance = 0.1;             ///< (m/s^2)^2
  double gyro_bias_walk_variance = 1e-4;   ///< (rad/s)^2 per step of one second
  double accel_bias_walk_variance = 1e-4;  ///< (m/s^2)^2 per step of one second
};

/// The motion of the IMU over one propagation interval, in closed form (see above).
struct ImuInterval {
  TimeNs start = 0;
  TimeNs end = 0;
  Vec3 position = Vec3::Zero();          ///< at start, world
  Quat attitude = Quat::Identity();      ///< at start, IMU to world
  Vec3 velocity = Vec3::Zero();          ///< at start, world
  Vec3 angular_velocity = Vec3::Zero();  ///< bias-corrected mid-point rate, IMU frame
  Vec3 specific_force = Vec3::Zero();    ///< bias-corrected mid-point specific force, IMU frame
  Vec3 acceleration = Vec3::Zero();      ///< world acceleration including gravity

  double duration() const { return toSeconds(end - start); }
  /// IMU pose at time t (extrapolated by the same closed form outside [start, end]).
  Pose imuPoseAt(TimeNs t) const;
};

/// Advances `state` from reading a to reading b (a.stamp < b.stamp) and returns the interval.
ImuInterval integrate(NavigationState& state, const ImuReading& a, const ImuReading& b);

/// Error-state transition matrix F of an interval (dx_end = F dx_start), linearised at the
/// state the interval started from, whose gravity is `gravity`.
StateCovariance transitionMatrix(const ImuInterval& interval, const Vec3& gravity);

/// P <- F P F^T + G Q G^T for one interval. Dimensions without process noise (extrinsic) keep
/// the variance they have, so a fixed extrinsic (zero variance) stays fixed.
void propagateCovariance(StateCovariance& covariance, const ImuInterval& interval, const Vec3& gravity,
                         const ImuNoise& noise);

}  // namespace slopenav::lio
