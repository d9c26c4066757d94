#pragma once
// Mixer of the X quadrotor: collective throttle and body torques to four motor commands.
//
// Priorities when the motors saturate (commands outside [0, 1]), in this order:
//   1. roll and pitch: their per-motor spread is scaled down only if it alone exceeds the
//      whole [0, 1] range;
//   2. thrust: the collective is moved just enough to fit the roll/pitch spread — lowered
//      freely at the top (losing some lift is safer than losing attitude), raised at most by
//      `max_thrust_boost` at the bottom (beyond that roll/pitch is scaled instead);
//   3. yaw gets the headroom that is left, scaled as a whole, never changing 1 or 2.
// Unsaturated, the commands produce exactly the requested torques (the allocation is inverted).

#include "slopenav/common/types.hpp"
#include "slopenav/vehicle/quadrotor_params.hpp"

namespace slopenav::vehicle {

struct MixerOutput {
  MotorArray commands{};              ///< normalised motor commands in [0, 1]
  bool roll_pitch_saturated = false;  ///< the roll/pitch torque had to be scaled down
  bool yaw_saturated = false;         ///< the yaw torque had to be scaled down
  double thrust_shift = 0.0;          ///< change applied to the collective command
};

class QuadXMixer {
 public:
  QuadXMixer(const QuadrotorParams& params, double max_thrust_boost);

  /// `throttle` in [0, 1] (mean motor command), `torque` body frame in N m.
  MixerOutput mix(double throttle, const Vec3& torque) const;

 private:
  // Motor command per unit of collective throttle and per N m of each torque axis.
  Eigen::Matrix<double, kMotorCount, 4> command_per_input_;
  double max_thrust_boost_;
};

}  // namespace slopenav::vehicle
