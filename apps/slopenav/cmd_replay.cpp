// `slopenav replay`: the whole stack over a recorded flight (a ROS bag), without a ROS master.

#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "slopenav/msgs/mid360_pattern.hpp"
#include "slopenav/ros/replay.hpp"
#include "slopenav/sim/simulator.hpp"

namespace slopenav::app {

namespace {

struct ReplayOptions {
  std::filesystem::path bag;
  std::filesystem::path out = "out/replay";
};

void runReplay(const ReplayOptions& o, const GlobalOptions& g) {
  const sim::SimulatorConfig sim_config = sim::SimulatorConfig::load(g.config_dir);
  ros::ReplayInputs inputs{nav::NavConfig::load(g.config_dir), ros::RosConfig::load(g.config_dir),
                           std::make_shared<msgs::Mid360Pattern>(sim_config.lidar.pattern),
                           sim_config.vehicle.vehicle.quadrotor.size()};
  spdlog::info("replaying {} -> {}", o.bag.string(), o.out.string());
  const nlohmann::json s =
      ros::replayBag(inputs, o.bag, o.out, Logger([](LogLevel level, const std::string& m) {
                       if (level == LogLevel::Warn)
                         spdlog::warn("{}", m);
                       else
                         spdlog::info("{}", m);
                     }));
  const auto& r = s["replay"];
  spdlog::info("{:.1f} s of flight in {:.1f} s (x{:.1f} real time), LIO ATE {} m, {} setpoints; report: {}",
               r["bag_duration_s"].get<double>(), r["wall_time_s"].get<double>(),
               r["speed_x_real_time"].get<double>(), s["ate_rmse_m"].dump(),
               r["setpoints"].get<std::uint64_t>(), (o.out / "report.html").string());
}

}  // namespace

void addReplayCommand(CLI::App& app, const GlobalOptions& options) {
  auto o = std::make_shared<ReplayOptions>();
  auto* cmd =
      app.add_subcommand("replay", "run the whole stack over a recorded flight (ROS bag), without a master");
  cmd->add_option("--bag", o->bag,
                  "the recorded bag (livox_ros_driver2 CustomMsg, sensor_msgs/Imu, mavros RCIn)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output folder")->capture_default_str();
  cmd->callback([o, &options] { runReplay(*o, options); });
}

}  // namespace slopenav::app
