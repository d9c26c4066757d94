// `slopenav campaign`: many randomized assisted flights and their safety statistics.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>
#include <tuple>

#include "commands.hpp"
#include "slopenav/cli/options.hpp"
#include "slopenav/common/output_files.hpp"
#include "slopenav/eval/campaign.hpp"

namespace slopenav::app {

namespace {

// Prints a campaign's JSON; a campaign with failed flights is then an error (a non-zero exit),
// its results printed all the same.
void report(const nlohmann::json& result, bool one_line) {
  std::cout << (one_line ? result.dump() : result.dump(2)) << std::endl;
  const auto& failed = result["failed_flights"];
  if (failed.empty()) return;
  throw std::runtime_error(
      fmt::format("campaign: {} of {} flights failed (see failed_flights); the first: {}", failed.size(),
                  failed.size() + result["flights"].get<std::size_t>(), failed.front().dump()));
}

}  // namespace

void addCampaignCommand(CLI::App& app, const GlobalOptions& options) {
  struct Options {
    std::vector<std::string> scenarios{"narrow",     "field-nd3",   "field-nd6",
                                       "field-bnd2", "mavic-bench", "dynamic"};
    int seeds = 10;
    std::string shard = "0/1";
    double duration_s = 60.0;
    int jobs = 1;
    bool json = false;
    std::filesystem::path out;
    std::vector<std::filesystem::path> merge;
  };
  auto o = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("campaign", "randomized assisted flights: collisions per km, clearances, fallbacks");
  auto* scenarios = cmd->add_option("--scenarios", o->scenarios, "scenarios to randomize")
                        ->delimiter(',')
                        ->capture_default_str();
  auto* seeds = cli::addInteger(*cmd, "--seeds", o->seeds, "randomized variants per scenario", 1, 100000);
  auto* shard = cmd->add_option("--shard", o->shard,
                                fmt::format("i/n: run every n-th flight starting at i (0 <= i < n <= {})",
                                            eval::kMaxShards))
                    ->capture_default_str();
  auto* duration =
      cli::addNumber(*cmd, "--duration", o->duration_s, "simulated seconds per flight (0: the scenario's)",
                     Range::closed(0.0, kMaxFlightSeconds));
  auto* jobs = cli::addInteger(*cmd, "--jobs", o->jobs, "flights run in parallel", 1, 256);
  auto* out = cmd->add_option("--out", o->out, "folder for each flight's summary.json");
  cmd->add_option("--merge", o->merge,
                  "instead of flying: combine the JSON results of every shard of one campaign into one")
      ->check(CLI::ExistingFile)
      ->excludes(scenarios, seeds, shard, duration, jobs, out);
  cmd->add_flag("--json", o->json, "one-line JSON (the default is indented JSON)");
  cmd->callback([o, out, &options] {
    if (!o->merge.empty()) {
      std::vector<nlohmann::json> shards;
      for (const auto& file : o->merge) {
        std::ifstream in(file);
        try {
          shards.push_back(nlohmann::json::parse(in));
        } catch (const nlohmann::json::exception& e) {
          throw std::runtime_error(fmt::format("campaign merge: {}: not JSON ({})", file.string(), e.what()));
        }
      }
      report(eval::mergeCampaignShards(shards), o->json);
      return;
    }
    eval::CampaignSettings s;
    s.config_dir = options.config_dir;
    s.scenarios = o->scenarios;
    s.seeds = o->seeds;
    const auto shard = eval::parseShard(o->shard);
    if (!shard) {
      throw CLI::ValidationError(
          "--shard", fmt::format("expected i/n with 0 <= i < n <= {}, got '{}'", eval::kMaxShards, o->shard));
    }
    std::tie(s.shard_index, s.shard_count) = *shard;
    s.duration_s = o->duration_s;
    s.jobs = o->jobs;
    s.out_dir = o->out;
    if (out->count() > 0) prepareOutputFolder(o->out, "--out");  // `--out ""` too
    report(eval::runCampaign(s), o->json);
  });
}

}  // namespace slopenav::app
