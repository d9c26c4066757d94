#pragma once
// Registers `slopenav bench map` on the `bench` group of the command-line program.

#include <CLI/CLI.hpp>

namespace slopenav::bench {

void addBenchMapCommand(CLI::App& bench_group);

}  // namespace slopenav::bench
