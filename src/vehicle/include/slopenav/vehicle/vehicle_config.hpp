#pragma once
// The whole of config/vehicle.yaml: one section per part of the vehicle; an absent section
// keeps its defaults. IMU and wind have their own files (config/imu.yaml, config/wind.yaml).

#include <filesystem>

#include "slopenav/common/config.hpp"
#include "slopenav/vehicle/battery.hpp"
#include "slopenav/vehicle/gimbal.hpp"
#include "slopenav/vehicle/imu_model.hpp"
#include "slopenav/vehicle/manual_flight_controller.hpp"
#include "slopenav/vehicle/quadrotor_params.hpp"
#include "slopenav/vehicle/rate_autopilot.hpp"
#include "slopenav/vehicle/wind_model.hpp"

namespace slopenav::vehicle {

struct VehicleConfig {
  QuadrotorParams quadrotor;
  RateAutopilotParams rate_autopilot;
  ManualFlightParams manual_flight;
  BatteryParams battery;
  GimbalParams gimbal;

  static VehicleConfig fromYaml(const ConfigNode& node);
};

/// Loads vehicle.yaml, imu.yaml and wind.yaml from a configuration folder (finish() included:
/// unknown keys are errors).
struct VehicleFiles {
  VehicleConfig vehicle;
  ImuParams imu;
  WindParams wind;

  static VehicleFiles load(const std::filesystem::path& config_dir);
};

}  // namespace slopenav::vehicle
