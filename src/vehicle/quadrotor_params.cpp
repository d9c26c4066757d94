#include "slopenav/vehicle/quadrotor_params.hpp"

#include <fmt/format.h>

#include <cmath>

namespace slopenav::vehicle {

QuadrotorParams QuadrotorParams::fromYaml(const ConfigNode& node) {
  QuadrotorParams p;
  node.read("mass_kg", p.mass_kg, Range::closed(0.1, 50.0));
  node.read("arm_length_m", p.arm_length_m, Range::closed(0.03, 2.0));
  node.read("overall_size_m", p.overall_size_m, Range::closed(0.05, 5.0));
  node.read("propeller_diameter_m", p.propeller_diameter_m, Range::closed(0.02, 2.0));
  node.read("thrust_to_weight", p.thrust_to_weight, Range{1.0, 10.0, true, false});
  node.read("inertia_kgm2", p.inertia_kgm2, Range{0.0, 10.0, true, false});
  node.read("motor_time_constant_s", p.motor_time_constant_s, Range{0.0, 0.5, true, false});
  node.read("rotor_drag_n_per_mps", p.rotor_drag_n_per_mps, Range::closed(0.0, 20.0));
  node.read("yaw_torque_per_thrust_m", p.yaw_torque_per_thrust_m, Range{0.0, 0.2, true, false});
  node.read("rotor_height_m", p.rotor_height_m, Range::closed(-0.5, 0.5));
  node.read("guard_sphere_radius_m", p.guard_sphere_radius_m, Range{0.0, 1.0, true, false});
  node.read("core_sphere_radius_m", p.core_sphere_radius_m, Range{0.0, 2.0, true, false});
  node.read("integration_rate_hz", p.integration_rate_hz, Range::closed(500.0, 20000.0));
  node.read("landing_gear_height_m", p.landing_gear_height_m, Range{0.0, 2.0, true, false});

  // Consistency of the geometry: what a typo would break without any single value being wrong.
  const double motor_spacing = std::sqrt(2.0) * p.arm_length_m;  // adjacent motors of the X
  if (p.propeller_diameter_m >= motor_spacing) {
    node.fail("propeller_diameter_m",
              fmt::format("propellers of {:g} m overlap: adjacent motors are {:.3f} m apart",
                          p.propeller_diameter_m, motor_spacing));
  }
  if (p.guard_sphere_radius_m < 0.5 * p.propeller_diameter_m) {
    node.fail("guard_sphere_radius_m",
              fmt::format("must cover the propeller disc (radius {:.4f} m), got {:g}",
                          0.5 * p.propeller_diameter_m, p.guard_sphere_radius_m));
  }
  const double lowest_sphere = std::max(p.core_sphere_radius_m, p.guard_sphere_radius_m - p.rotor_height_m);
  if (p.landing_gear_height_m <= lowest_sphere) {
    node.fail(
        "landing_gear_height_m",
        fmt::format("the feet must reach below the collision spheres (their lowest point is {:.3f} m below "
                    "the centre of mass), got {:g}",
                    lowest_sphere, p.landing_gear_height_m));
  }
  const Vec3& I = p.inertia_kgm2;
  if (I.x() + I.y() < I.z() || I.y() + I.z() < I.x() || I.z() + I.x() < I.y()) {
    node.fail("inertia_kgm2", "principal moments must satisfy the triangle inequality");
  }
  return p;
}

double QuadrotorParams::maxMotorThrust() const { return thrust_to_weight * mass_kg * kGravity / kMotorCount; }

double QuadrotorParams::hoverThrottle() const { return 1.0 / thrust_to_weight; }

double QuadrotorParams::rotorDiscArea() const {
  const double r = 0.5 * propeller_diameter_m;
  return kPi * r * r;
}

double QuadrotorParams::size() const { return 0.5 * std::hypot(overall_size_m.x(), overall_size_m.y()); }

std::array<Vec3, kMotorCount> QuadrotorParams::motorPositions() const {
  const double a = arm_length_m / std::sqrt(2.0);
  return {Vec3(a, -a, rotor_height_m), Vec3(-a, a, rotor_height_m), Vec3(a, a, rotor_height_m),
          Vec3(-a, -a, rotor_height_m)};
}

std::vector<Sphere> QuadrotorParams::bodySpheres(const Pose& pose) const {
  std::vector<Sphere> out;
  bodySpheres(pose, out);
  return out;
}

void QuadrotorParams::bodySpheres(const Pose& pose, std::vector<Sphere>& out) const {
  out.clear();
  out.push_back({pose.position, core_sphere_radius_m});
  for (const Vec3& motor : motorPositions()) out.push_back({pose.apply(motor), guard_sphere_radius_m});
}

}  // namespace slopenav::vehicle
