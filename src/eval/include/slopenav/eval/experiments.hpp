#pragma once
// The paper's experiments, reproduced in simulation, with tables beside the paper's numbers:
//   narrow      narrow environment, d_0 = the drone's size (paper Fig. "indoor")
//   dynamic     a person walks toward the drone, d_0 = 0.9 m (Fig. "indoor_dyn")
//   field       the six field slopes (Table "flight_field")
//   commercial  our stack against emulations of a camera drone's Brake / Normal / Nifty modes
//   ablations   each mapping enhancement switched off in turn
// Each experiment writes its flights' outputs (summary.json, report.html, ...) under the output
// folder and returns a Markdown section; `runExperiments` writes all sections to one file.

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace slopenav::eval {

struct ExperimentSettings {
  std::filesystem::path config_dir;
  std::filesystem::path out_dir;
  /// Scales every flight's duration (1: the scenarios' own; less for a quick check).
  double duration_scale = 1.0;
  /// Called with a line of progress (flight started / finished).
  std::function<void(const std::string&)> log;
};

struct ExperimentResult {
  std::string name;
  std::string markdown;  ///< a section with its table(s)
  nlohmann::json data;   ///< the numbers behind it
};

std::vector<std::string> experimentNames();

/// Runs one experiment by name; throws std::invalid_argument for an unknown name.
ExperimentResult runExperiment(const std::string& name, const ExperimentSettings& settings);

/// Runs the named experiments (all when empty), writes `markdown_file` (a full page) and
/// `<out_dir>/experiments.json`.
std::vector<ExperimentResult> runExperiments(const std::vector<std::string>& names,
                                             const ExperimentSettings& settings,
                                             const std::filesystem::path& markdown_file);

}  // namespace slopenav::eval
