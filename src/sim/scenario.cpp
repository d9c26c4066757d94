#include "slopenav/sim/scenario.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "slopenav/common/time.hpp"

namespace slopenav::sim {

Scenario Scenario::load(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::loadFile(file);
  Scenario s;
  s.name = file.stem().string();
  s.file = file;
  root.require("description");
  root.read("description", s.description);
  root.read("duration_s", s.duration_s, Range{0.0, kMaxFlightSeconds, true, false});
  root.read("avoidance_distance_m", s.avoidance_distance_m, kAvoidanceDistanceRange);
  if (root.has("unknown_inflation_m")) {
    double r_unk = 0.0;
    root.read("unknown_inflation_m", r_unk, Range::closed(0.0, 5.0));
    s.unknown_inflation_m = r_unk;
  }
  s.world = world::readScenarioWorld(root);
  root.read("targets", s.targets, Range::closed(-1e4, 1e4));
  root.require("pilot");
  const ConfigNode pilot = root.child("pilot");
  s.pilot = vehicle::PilotScript::fromYaml(pilot);
  // The pilot script cannot check this itself: the actors are another section of the file.
  const std::vector<ConfigNode> segments = pilot.childList("segments");
  for (std::size_t i = 0; i < s.pilot.segments.size(); ++i) {
    const std::optional<std::size_t> actor = s.pilot.segments[i].push_toward_actor;
    if (actor && *actor >= s.world.actors.size()) {
      segments[i].fail("push_toward_actor",
                       fmt::format("no actor {} in this scenario (its actors: list has {}, numbered from 0)",
                                   *actor, s.world.actors.size()));
    }
  }
  for (const ConfigNode& item : root.childList("faults")) s.faults.push_back(Fault::fromYaml(item));
  root.finish();
  return s;
}

namespace {

// The entries of a folder named *.yaml, sorted (folders of that name included: they are errors).
std::vector<std::filesystem::path> scenarioFiles(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(folder)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::vector<ScenarioListing> listScenarios(const std::filesystem::path& folder) {
  std::vector<ScenarioListing> out;
  for (const auto& file : scenarioFiles(folder)) {
    ScenarioListing listing{file.stem().string(), "", file, ""};
    try {
      listing.description = Scenario::load(file).description;
    } catch (const std::exception& e) {
      listing.error = e.what();
    }
    out.push_back(std::move(listing));
  }
  return out;
}

std::filesystem::path resolveScenario(const std::string& name_or_path,
                                      const std::filesystem::path& config_dir) {
  const std::filesystem::path as_path(name_or_path);
  if (as_path.extension() == ".yaml" || as_path.extension() == ".yml") {
    if (!std::filesystem::exists(as_path))
      throw ConfigError(fmt::format("{}: scenario file not found", name_or_path));
    return as_path;
  }
  const std::filesystem::path builtin = config_dir / "scenarios" / (name_or_path + ".yaml");
  if (std::filesystem::exists(builtin)) return builtin;
  std::vector<std::string> names;
  for (const auto& file : scenarioFiles(config_dir / "scenarios")) names.push_back(file.stem().string());
  throw ConfigError(
      fmt::format("no scenario '{}' (built-in: {}; or give the path of a scenario .yaml or .yml file)",
                  name_or_path, names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
}

}  // namespace slopenav::sim
