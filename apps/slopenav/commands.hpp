#pragma once
// The subcommands of the `slopenav` program. Each lives in its own file and registers itself on
// the parent it is given; a command's callback throws on failure and main() reports the error.

#include <CLI/CLI.hpp>
#include <filesystem>

namespace slopenav::app {

/// Options shared by every subcommand.
struct GlobalOptions {
  std::filesystem::path config_dir;  ///< folder of the YAML configuration (vehicle.yaml, ...)
};

void addScenariosCommand(CLI::App& app, const GlobalOptions& options);
void addSimCommand(CLI::App& app, const GlobalOptions& options);
void addFlyCommand(CLI::App& app, const GlobalOptions& options);
void addExperimentsCommand(CLI::App& app, const GlobalOptions& options);
void addCampaignCommand(CLI::App& app, const GlobalOptions& options);
/// `replay --bag`: built with the ROS adapter only.
void addReplayCommand(CLI::App& app, const GlobalOptions& options);

}  // namespace slopenav::app
