// `slopenav experiments`: the paper's experiments, reproduced, with tables beside its numbers.

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "slopenav/cli/options.hpp"
#include "slopenav/common/output_files.hpp"
#include "slopenav/eval/experiments.hpp"

namespace slopenav::app {

void addExperimentsCommand(CLI::App& app, const GlobalOptions& options) {
  struct Options {
    std::vector<std::string> names;
    std::filesystem::path out = "out/experiments";
    std::filesystem::path markdown;
    double duration_scale = 1.0;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("experiments",
                                 "the paper's experiments, reproduced, with tables beside its numbers");
  cmd->add_option(
         "names", o->names,
         fmt::format("experiments to run (default all: {})", fmt::join(eval::experimentNames(), ", ")))
      ->check(CLI::IsMember(eval::experimentNames()));
  cmd->add_option("--out", o->out, "output folder (each flight's report and summary)")->capture_default_str();
  const CLI::Option* markdown_option =
      cmd->add_option("--markdown", o->markdown, "the tables as Markdown (default: <out>/experiments.md)");
  cli::addNumber(*cmd, "--duration-scale", o->duration_scale,
                 "scale of every flight's duration (quick checks)", Range::closed(0.01, 1.0));
  cmd->callback([o, markdown_option, &options] {
    const bool own_markdown = markdown_option->count() > 0;
    const auto markdown = own_markdown ? o->markdown : o->out / "experiments.md";
    // Before the first flight: hours of flights must not end in a file that cannot be written.
    prepareOutputFolder(o->out, "--out");
    checkOutputFile(markdown, own_markdown ? "--markdown" : "--out");
    eval::ExperimentSettings settings;
    settings.config_dir = options.config_dir;
    settings.out_dir = o->out;
    settings.duration_scale = o->duration_scale;
    settings.log = [](const std::string& line) { spdlog::info("{}", line); };
    eval::runExperiments(o->names, settings, markdown);
    spdlog::info("wrote {} and {}", markdown.string(), (o->out / "experiments.json").string());
  });
}

}  // namespace slopenav::app
