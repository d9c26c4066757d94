#include "slopenav/vehicle/vehicle_config.hpp"

namespace slopenav::vehicle {

VehicleConfig VehicleConfig::fromYaml(const ConfigNode& node) {
  VehicleConfig c;
  if (auto n = node.optionalChild("quadrotor")) c.quadrotor = QuadrotorParams::fromYaml(*n);
  if (auto n = node.optionalChild("rate_autopilot")) c.rate_autopilot = RateAutopilotParams::fromYaml(*n);
  if (auto n = node.optionalChild("manual_flight")) c.manual_flight = ManualFlightParams::fromYaml(*n);
  if (auto n = node.optionalChild("battery")) c.battery = BatteryParams::fromYaml(*n);
  if (auto n = node.optionalChild("gimbal")) c.gimbal = GimbalParams::fromYaml(*n);
  return c;
}

VehicleFiles VehicleFiles::load(const std::filesystem::path& config_dir) {
  VehicleFiles files;
  const ConfigNode vehicle = ConfigNode::loadFile(config_dir / "vehicle.yaml");
  files.vehicle = VehicleConfig::fromYaml(vehicle);
  vehicle.finish();
  const ConfigNode imu = ConfigNode::loadFile(config_dir / "imu.yaml");
  files.imu = ImuParams::fromYaml(imu);
  imu.finish();
  const ConfigNode wind = ConfigNode::loadFile(config_dir / "wind.yaml");
  files.wind = WindParams::fromYaml(wind);
  wind.finish();
  return files;
}

}  // namespace slopenav::vehicle
