// `slopenav scenarios`: the built-in scenarios.

#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "slopenav/sim/scenario.hpp"

namespace slopenav::app {

void addScenariosCommand(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("scenarios", "list the built-in scenarios");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "print a JSON list of {name, description}");
  cmd->callback([&options, json] {
    const auto scenarios = sim::listScenarios(options.config_dir / "scenarios");
    if (*json) {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& s : scenarios) out.push_back({{"name", s.name}, {"description", s.description}});
      std::cout << out.dump(2) << "\n";
      return;
    }
    for (const auto& s : scenarios) std::cout << fmt::format("{:<16} {}\n", s.name, s.description);
  });
}

}  // namespace slopenav::app
