#pragma once
// A built-in or user scenario: a world, the drone's start, a pilot script and inspection
// targets, read from one YAML file (config/scenarios/<name>.yaml). The whole file is validated:
// every section goes to its owner (world, actors and route to the world module, the pilot
// script to the vehicle module) and any key nobody reads is an error.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "slopenav/sim/faults.hpp"
#include "slopenav/vehicle/pilot_script.hpp"
#include "slopenav/world/scenario_world.hpp"

namespace slopenav::sim {

/// The obstacle avoidance distances d_0 a flight may use, m: a scenario's `avoidance_distance_m`
/// and `slopenav fly --avoidance-distance`.
inline constexpr Range kAvoidanceDistanceRange{0.0, 5.0, true, false};

struct Scenario {
  std::string name;            ///< the file's stem, e.g. "narrow"
  std::filesystem::path file;  ///< the file it was loaded from (named in error messages)
  std::string description;     ///< one line
  double duration_s = 120.0;
  /// The user-defined obstacle avoidance distance d_0 (= r_occ) this scenario flies with.
  double avoidance_distance_m = 0.3;
  /// The unknown inflation radius r_unk it flies with; absent: r_unk = d_0 (an Unknown cell may
  /// hide an obstacle, so by default it gets the same clearance).
  std::optional<double> unknown_inflation_m;
  world::ScenarioWorldSpec world;  ///< seed, world spec, actors, start, route
  std::vector<Vec3> targets;       ///< inspection targets, world frame
  vehicle::PilotScript pilot;
  std::vector<Fault> faults;  ///< injected sensor and radio faults (none in the built-in scenarios)

  static Scenario load(const std::filesystem::path& file);
};

struct ScenarioListing {
  std::string name;
  std::string description;
  std::filesystem::path file;
  /// Why the file cannot be used (not YAML, a bad key, a folder named x.yaml ...); empty when it
  /// loads completely.
  std::string error;
};

/// The scenarios of a folder (every entry named *.yaml), sorted by name, each loaded completely:
/// a broken file is listed with its error, so one bad file neither hides the others nor passes
/// as a scenario. Empty when the folder has none or does not exist.
std::vector<ScenarioListing> listScenarios(const std::filesystem::path& folder);

/// A scenario given by path to a YAML file (a name ending in .yaml or .yml) or by name (looked up
/// in <config_dir>/scenarios). Throws ConfigError when the file does not exist, listing the known
/// names when a name is unknown.
std::filesystem::path resolveScenario(const std::string& name_or_path,
                                      const std::filesystem::path& config_dir);

}  // namespace slopenav::sim
