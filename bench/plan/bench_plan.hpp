#pragma once
// `slopenav bench plan`: the planner's and the controller's compute times on the problems of a
// flight, and our QP solver against Ipopt on the same QPs.

#include <CLI/CLI.hpp>
#include <filesystem>

namespace slopenav::bench {

void addBenchPlanCommand(CLI::App& bench_group, const std::filesystem::path& config_dir);

}  // namespace slopenav::bench
