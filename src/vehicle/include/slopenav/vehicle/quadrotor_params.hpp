#pragma once
// Physical parameters of the paper's quadrotor (the `quadrotor` section of config/vehicle.yaml).
//
// Defaults are the drone of the paper: 2.1 kg, 320 mm wheelbase X frame, 422 x 422 x 260 mm
// overall, 7-inch propellers, thrust-to-weight ratio 3. What the paper does not give (inertia,
// motor lag, rotor drag, yaw torque) is estimated in docs/vehicle.md.
//
// Body frame FLU, origin at the centre of mass. Motors are numbered as on a PX4 quad X:
//   0 front-right (propeller turning counter-clockwise seen from above)
//   1 rear-left   (counter-clockwise)
//   2 front-left  (clockwise)
//   3 rear-right  (clockwise)
// A propeller turning counter-clockwise pushes the body clockwise: its yaw torque is negative.

#include <array>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/common/pose.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::vehicle {

inline constexpr int kMotorCount = 4;
using MotorArray = std::array<double, kMotorCount>;

struct QuadrotorParams {
  double mass_kg = 2.1;
  /// Centre of mass to motor axis (half the 320 mm motor-to-motor wheelbase).
  double arm_length_m = 0.16;
  /// Overall length (x), width (y) and height (z) of the airframe, propeller guards included.
  Vec3 overall_size_m{0.422, 0.422, 0.26};
  double propeller_diameter_m = 7.0 * 0.0254;
  /// Maximum total thrust over weight.
  double thrust_to_weight = 3.0;
  /// Principal moments of inertia about body x, y, z (lumped-mass estimate, docs/vehicle.md).
  Vec3 inertia_kgm2{0.013, 0.015, 0.018};
  /// First-order lag of each motor's thrust to its command (ESC + rotor spin-up).
  double motor_time_constant_s = 0.03;
  /// Rotor drag: force = -diag(c) * (body-frame airspeed), N per m/s.
  Vec3 rotor_drag_n_per_mps{0.75, 0.75, 0.2};
  /// Reaction torque about the motor axis per newton of thrust (m).
  double yaw_torque_per_thrust_m = 0.016;
  /// Height of the rotor plane above the centre of mass (places the guard spheres).
  double rotor_height_m = 0.02;
  /// Radius of the collision sphere around each propeller guard (covers the propeller disc).
  double guard_sphere_radius_m = 0.098;
  /// Radius of the collision sphere around the central body (computer, battery, LiDAR).
  double core_sphere_radius_m = 0.13;
  /// Centre of mass to the feet of the landing gear: where the drone stands on the ground. Below
  /// every collision sphere, so that standing is not a contact.
  double landing_gear_height_m = 0.16;
  /// Rate of the RK4 integration (>= 500 Hz).
  double integration_rate_hz = 1000.0;

  static QuadrotorParams fromYaml(const ConfigNode& node);

  /// Thrust of one motor at full command, N.
  double maxMotorThrust() const;
  /// Collective throttle that holds the weight: weight / maximum thrust.
  double hoverThrottle() const;
  /// Propeller disc area of one rotor, m^2.
  double rotorDiscArea() const;
  /// The drone's "size" used by the planner as the obstacle-avoidance distance: the radius of
  /// the vertical cylinder that encloses the overall 422 x 422 mm footprint, half its diagonal
  /// (0.298 m). It contains every body sphere (they reach 0.258 m from the centre).
  double size() const;

  /// Motor positions in the body frame, in the numbering above (z = rotor_height_m).
  std::array<Vec3, kMotorCount> motorPositions() const;
  /// Sign of each motor's reaction torque about body z.
  static constexpr std::array<double, kMotorCount> yawTorqueSigns() { return {-1.0, -1.0, 1.0, 1.0}; }

  /// The collision spheres of the body (centre, then the four guards) placed at `pose` (body to
  /// world), in the world frame. The overload writing into `out` does not allocate once `out`
  /// has room.
  std::vector<Sphere> bodySpheres(const Pose& pose) const;
  void bodySpheres(const Pose& pose, std::vector<Sphere>& out) const;
};

}  // namespace slopenav::vehicle
