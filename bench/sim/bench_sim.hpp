#pragma once
// Registers `slopenav bench sim` on the `bench` group of the command-line program: simulated
// LiDAR points per wall second, Embree rays per second on a dense-vegetation scene (one core),
// coverage of the Mid-360 pattern after 0.1, 0.5 and 1 s, and the scene's size.

#include <functional>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "slopenav/world/mid360_sensor.hpp"
#include "slopenav/world/scenario_world.hpp"
#include "slopenav/world/scene.hpp"

namespace slopenav::bench {

/// What the benchmark built, handed to extra measurements.
struct SimBenchContext {
  const world::ScenarioWorldSpec& scenario;
  const world::World& world;
  const world::Scene& scene;
  const world::Mid360SensorConfig& lidar;
};

/// Adds figures to the JSON result. The simulator's realtime factor (vehicle at 1 kHz + IMU +
/// Mid-360 at full rate, one thread) is measured by such a callback, supplied by the sim module
/// when it registers the command: it writes `realtime_factor` into the result.
using SimBenchFigures = std::function<void(const SimBenchContext& context, nlohmann::json& result)>;

void addBenchSimCommand(CLI::App& bench_group, SimBenchFigures add_realtime_factor = {});

}  // namespace slopenav::bench
