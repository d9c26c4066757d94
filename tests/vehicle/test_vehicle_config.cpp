#include <gtest/gtest.h>

#include "slopenav/vehicle/vehicle_config.hpp"
#include "strict_load.hpp"

namespace slopenav::vehicle {
namespace {

void expectNear(const Vec3& a, const Vec3& b) {
  EXPECT_LT((a - b).norm(), 1e-5 * (1.0 + b.norm())) << a.transpose() << " vs " << b.transpose();
}
void expectNear(double a, double b) { EXPECT_NEAR(a, b, 1e-5 * (1.0 + std::abs(b))); }

// The shipped files document the defaults: they load without error and say what the structs say.
TEST(VehicleConfig, ShippedFilesLoadAndMatchTheDefaults) {
  const VehicleFiles files = VehicleFiles::load(SLOPENAV_CONFIG_DIR);
  const QuadrotorParams q;
  const QuadrotorParams& fq = files.vehicle.quadrotor;
  expectNear(fq.mass_kg, q.mass_kg);
  expectNear(fq.arm_length_m, q.arm_length_m);
  expectNear(fq.overall_size_m, q.overall_size_m);
  expectNear(fq.propeller_diameter_m, q.propeller_diameter_m);
  expectNear(fq.thrust_to_weight, q.thrust_to_weight);
  expectNear(fq.inertia_kgm2, q.inertia_kgm2);
  expectNear(fq.motor_time_constant_s, q.motor_time_constant_s);
  expectNear(fq.rotor_drag_n_per_mps, q.rotor_drag_n_per_mps);
  expectNear(fq.yaw_torque_per_thrust_m, q.yaw_torque_per_thrust_m);
  expectNear(fq.guard_sphere_radius_m, q.guard_sphere_radius_m);
  expectNear(fq.core_sphere_radius_m, q.core_sphere_radius_m);
  expectNear(fq.integration_rate_hz, q.integration_rate_hz);

  const RateAutopilotParams r;
  const RateAutopilotParams& fr = files.vehicle.rate_autopilot;
  expectNear(fr.kp_per_s, r.kp_per_s);
  expectNear(fr.ki_per_s2, r.ki_per_s2);
  expectNear(fr.kd, r.kd);
  expectNear(fr.kff_per_s, r.kff_per_s);
  expectNear(fr.integral_limit_rad_s2, r.integral_limit_rad_s2);
  expectNear(fr.max_rate, r.max_rate);
  expectNear(fr.max_thrust_boost, r.max_thrust_boost);

  const ManualFlightParams m;
  const ManualFlightParams& fm = files.vehicle.manual_flight;
  expectNear(fm.full_stick_speed_mps, m.full_stick_speed_mps);
  expectNear(fm.full_stick_yaw_rate, m.full_stick_yaw_rate);
  expectNear(fm.velocity_kp_horizontal, m.velocity_kp_horizontal);
  expectNear(fm.velocity_ki, m.velocity_ki);
  expectNear(fm.setpoint_acceleration_horizontal, m.setpoint_acceleration_horizontal);
  expectNear(fm.max_tilt, m.max_tilt);
  expectNear(fm.hover_throttle, q.hoverThrottle());

  const BatteryParams b;
  EXPECT_EQ(files.vehicle.battery.cells, b.cells);
  expectNear(files.vehicle.battery.capacity_mah, b.capacity_mah);
  expectNear(files.vehicle.battery.propulsive_efficiency, b.propulsive_efficiency);
  expectNear(files.vehicle.battery.green_above, b.green_above);
  expectNear(files.vehicle.battery.red_from, b.red_from);
  expectNear(files.vehicle.gimbal.min_pitch, GimbalParams{}.min_pitch);

  const ImuParams i;
  expectNear(files.imu.rate_hz, i.rate_hz);
  expectNear(files.imu.gyro_noise_density, i.gyro_noise_density);
  expectNear(files.imu.accel_noise_density, i.accel_noise_density);
  expectNear(files.imu.gyro_bias_random_walk, i.gyro_bias_random_walk);
  expectNear(files.imu.accel_bias_random_walk, i.accel_bias_random_walk);
  EXPECT_EQ(files.imu.output_in_g, i.output_in_g);

  expectNear(files.wind.mean_velocity_mps, WindParams{}.mean_velocity_mps);
  expectNear(files.wind.gust_correlation_time_s, WindParams{}.gust_correlation_time_s);
}

TEST(VehicleConfig, UnknownSectionOrKeyAndMissingFileAreErrors) {
  const auto load = [](const std::string& text) { testing::loadStrict<VehicleConfig>(text, "vehicle.yaml"); };
  EXPECT_NO_THROW(load("quadrotor: {mass_kg: 2.5}"));
  EXPECT_THROW(load("motors: {count: 6}"), ConfigError);
  EXPECT_THROW(load("battery: {cells: 6, chemistry: lipo}"), ConfigError);
  EXPECT_THROW(load("quadrotor: 3"), ConfigError);
  EXPECT_THROW(VehicleFiles::load("/nonexistent-folder"), ConfigError);
}

}  // namespace
}  // namespace slopenav::vehicle
