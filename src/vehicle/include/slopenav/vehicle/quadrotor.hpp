#pragma once
// The quadrotor's rigid-body dynamics, integrated with fixed-step RK4.
//
// World frame ENU (gravity (0, 0, -g)), body frame FLU. Each motor's thrust is linear in its
// normalised command in [0, 1] (as a calibrated PX4 thrust curve makes it) and follows the
// command with a first-order lag. Rotor drag is linear in the body-frame airspeed (velocity
// relative to the wind) and acts at the centre of mass. An external world-frame force (e.g. a
// contact) can be added. The inputs are held constant over a step.
//
// Standing on the ground (land()) the vehicle is held by its landing gear: level at its heading,
// at rest, its feet on the given ground height, only its motors spinning. It lifts off at the
// first step whose collective thrust exceeds its weight.
//
// No clock is read: step() advances the vehicle's own time by one integration period.

#include "slopenav/common/pose.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/msgs/odometry.hpp"
#include "slopenav/vehicle/quadrotor_params.hpp"

namespace slopenav::vehicle {

struct QuadrotorState {
  Vec3 position = Vec3::Zero();         ///< world, m
  Vec3 velocity = Vec3::Zero();         ///< world, m/s
  Quat orientation = Quat::Identity();  ///< body to world
  Vec3 body_rate = Vec3::Zero();        ///< body, rad/s
  MotorArray motor_thrust{};            ///< N, each motor

  /// At rest in the air at `position` with heading `yaw`, motors at hover thrust.
  static QuadrotorState hovering(const QuadrotorParams& params, const Vec3& position, double yaw);
  /// Standing on its landing gear on ground at `ground_height` below (x, y), heading `yaw`,
  /// motors stopped.
  static QuadrotorState standing(const QuadrotorParams& params, const Vec2& xy, double ground_height,
                                 double yaw);
};

/// The truth an inertial sensor on the body sees at one instant.
struct RigidBodyMotion {
  Quat orientation = Quat::Identity();       ///< body to world
  Vec3 body_rate = Vec3::Zero();             ///< body, rad/s
  Vec3 angular_acceleration = Vec3::Zero();  ///< body, rad/s^2
  Vec3 linear_acceleration = Vec3::Zero();   ///< of the body origin, world, m/s^2 (kinematic)
  /// Mean rotor thrust over hover thrust (0 motors stopped, 1 at hover): drives vibration.
  double rotor_load = 0.0;
};

class Quadrotor {
 public:
  Quadrotor(const QuadrotorParams& params, const QuadrotorState& initial, TimeNs start_time = 0);

  const QuadrotorParams& params() const { return params_; }
  /// Integration period (1 / integration_rate_hz, rounded to the nanosecond).
  TimeNs period() const { return period_; }
  TimeNs time() const { return time_; }

  /// Advances one period with the motor commands (clamped to [0, 1]), the wind velocity at the
  /// vehicle (world, m/s) and an external world-frame force (N). Non-finite inputs throw
  /// std::invalid_argument.
  void step(const MotorArray& motor_commands, const Vec3& wind_velocity = Vec3::Zero(),
            const Vec3& external_force = Vec3::Zero());

  const QuadrotorState& state() const { return state_; }
  Pose pose() const { return {state_.position, state_.orientation}; }
  /// Kinematic acceleration of the centre of mass at the end of the last step (world, m/s^2;
  /// zero at hover, -g in free fall).
  const Vec3& linearAcceleration() const { return linear_acceleration_; }
  /// Angular acceleration at the end of the last step (body, rad/s^2).
  const Vec3& angularAcceleration() const { return angular_acceleration_; }
  RigidBodyMotion motion() const;
  /// The true state as an odometry message (source GroundTruth).
  msgs::Odometry truthOdometry() const;

  /// Replaces the state (e.g. to restart a flight); accelerations are recomputed for zero input.
  void reset(const QuadrotorState& state, TimeNs time);

  /// Sets the vehicle down on its landing gear on ground at `ground_height` (see above): the
  /// motors keep their thrust, everything else comes to rest.
  void land(double ground_height);
  /// Standing on the ground (until the thrust lifts it).
  bool landed() const { return landed_; }

 private:
  struct Derivative;
  Derivative derivative(const QuadrotorState& s, const MotorArray& commands, const Vec3& wind,
                        const Vec3& external_force) const;
  /// One period standing on the ground: only the motors respond, until they lift the weight.
  void stepLanded(const MotorArray& motor_commands);

  QuadrotorParams params_;
  TimeNs period_;
  double dt_s_;
  double max_motor_thrust_;
  double hover_motor_thrust_;
  std::array<Vec3, kMotorCount> motor_positions_;
  Mat3 inertia_;
  Mat3 inertia_inverse_;
  QuadrotorState state_;
  TimeNs time_;
  Vec3 linear_acceleration_ = Vec3::Zero();
  Vec3 angular_acceleration_ = Vec3::Zero();
  bool landed_ = false;
};

}  // namespace slopenav::vehicle
