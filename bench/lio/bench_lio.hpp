#pragma once
// Registers `slopenav bench lio` on the `bench` group of the command-line program: the LIO on
// simulated flights (estimator/) and the incremental kd-tree against nanoflann (kdtree/), in
// one run, one JSON object on stdout.

#include <CLI/CLI.hpp>
#include <filesystem>

namespace slopenav::bench {

/// `config_dir` is read when the command runs (it is the program's --config option).
void addBenchLioCommand(CLI::App& bench_group, const std::filesystem::path& config_dir);

}  // namespace slopenav::bench
