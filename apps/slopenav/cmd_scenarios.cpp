// `slopenav scenarios`: the built-in scenarios.

#include <fmt/format.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "slopenav/common/config.hpp"
#include "slopenav/sim/scenario.hpp"

namespace slopenav::app {

void addScenariosCommand(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("scenarios", "list the built-in scenarios");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "print a JSON list of {name, description}");
  cmd->callback([&options, json] {
    const std::filesystem::path folder = options.config_dir / "scenarios";
    const auto scenarios = sim::listScenarios(folder);
    if (scenarios.empty())
      throw ConfigError(fmt::format("{}: no scenario files (*.yaml) in this folder", folder.string()));
    // The good ones are listed; each broken file is reported on stderr and makes the exit non-zero.
    nlohmann::json out = nlohmann::json::array();
    std::size_t broken = 0;
    for (const auto& s : scenarios) {
      if (!s.error.empty()) {
        std::fprintf(stderr, "slopenav: scenario '%s' cannot be used: %s\n", s.name.c_str(), s.error.c_str());
        ++broken;
      } else if (*json) {
        out.push_back({{"name", s.name}, {"description", s.description}});
      } else {
        std::cout << fmt::format("{:<16} {}\n", s.name, s.description);
      }
    }
    if (*json) std::cout << out.dump(2) << "\n";
    if (broken > 0) {
      throw ConfigError(fmt::format("{} of the {} scenario files in {} cannot be used (see above)", broken,
                                    scenarios.size(), folder.string()));
    }
  });
}

}  // namespace slopenav::app
