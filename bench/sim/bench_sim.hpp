#pragma once
// Registers `slopenav bench sim` on the `bench` group of the command-line program: simulated
// LiDAR points per wall second, Embree rays per second on a dense-vegetation scene (one core),
// coverage of the Mid-360 pattern after 0.1, 0.5 and 1 s, the scene's size, and the realtime
// factor of the whole simulator (vehicle at 1 kHz + IMU + Mid-360 at full rate, one thread).

#include <CLI/CLI.hpp>

namespace slopenav::bench {

void addBenchSimCommand(CLI::App& bench_group);

}  // namespace slopenav::bench
