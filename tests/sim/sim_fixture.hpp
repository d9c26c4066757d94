#pragma once
// Small worlds and configurations for simulator tests.

#include <fstream>
#include <string>

#include "slopenav/sim/simulator.hpp"

namespace slopenav::sim::fixture {

inline std::filesystem::path configDir() { return SLOPENAV_CONFIG_DIR; }

/// The simulator configuration of the project, loaded once per test program.
inline const SimulatorConfig& config() {
  static const SimulatorConfig c = SimulatorConfig::load(configDir());
  return c;
}

/// A scenario from YAML text (written to a temporary file, so the loader is the real one).
inline Scenario scenarioFromText(const std::string& name, const std::string& yaml) {
  const auto file = std::filesystem::temp_directory_path() / (name + ".yaml");
  std::ofstream(file) << yaml;
  return Scenario::load(file);
}

/// Flat ground, one 2 cm wire rope across x = 3 m at 1.5 m height, the drone spawned hovering at
/// the origin 1.5 m up, a pilot that does nothing.
inline const char* kRopeScenario = R"(
description: "test: a rope ahead"
seed: 5
duration_s: 10
start: {position: [0, 0, 1.5], yaw_deg: 0, on_ground: false}
world:
  terrain: {min_xy: [-10, -10], max_xy: [10, 10], inclination_deg: 0, roughness_m: 0.0, cell_m: 1.0}
  ropes:
    - {from: [3, -5, 1.5], to: [3, 5, 1.5], diameter_m: 0.02}
pilot:
  waypoints: [{p: [0, 0, 1.5], hold_s: 100}]
)";

}  // namespace slopenav::sim::fixture
