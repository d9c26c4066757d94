// `slopenav sim`: fly the simulator alone in the unassisted mode and record what the drone's
// sensors produced, with the ground truth.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.hpp"
#include "progress.hpp"
#include "slopenav/cli/options.hpp"
#include "slopenav/common/output_files.hpp"
#include "slopenav/common/tum.hpp"
#include "slopenav/sim/recording.hpp"
#include "slopenav/sim/unassisted_flight.hpp"
#include "slopenav/world/ply.hpp"

#if SLOPENAV_WITH_ROS
#include "slopenav/ros/bag_recorder.hpp"
#endif

namespace slopenav::app {

namespace {

struct SimOptions {
  std::string scenario = "narrow";
  std::optional<double> duration_s;  // absent: the scenario's own duration
  std::filesystem::path out = "out/sim";
  std::optional<std::uint64_t> seed;  // absent: the scenario's seed
  std::filesystem::path rosbag;       // empty: no bag
};

void runSim(const SimOptions& o, const GlobalOptions& g) {
  const sim::Scenario scenario = sim::Scenario::load(sim::resolveScenario(o.scenario, g.config_dir));
  const sim::SimulatorConfig config = sim::SimulatorConfig::load(g.config_dir);
  const std::uint64_t seed = o.seed.value_or(scenario.world.seed);
  const double duration_s = o.duration_s.value_or(scenario.duration_s);
  prepareOutputFolder(o.out, "--out");

  spdlog::info("building the world of '{}'", scenario.name);
  sim::Simulator sim(scenario, config, seed);
  world::writePly(sim.world(), o.out / "world.ply");

  TumWriter truth(o.out / "trajectory_truth.tum");
  sim::ImuLogWriter imu(o.out / "imu.csv", config.vehicle.imu.output_in_g);
  sim::LidarLogWriter lidar(o.out / "lidar.bin");
  std::ofstream joystick(o.out / "joystick.csv");
  joystick << "stamp_ns,forward,left,up,yaw,mode,gain_level,gimbal_pitch\n";
  const TimeNs truth_period = periodOf(100.0);
  std::size_t frames = 0, imu_samples = 0;
#if SLOPENAV_WITH_ROS
  std::optional<ros::SimBagRecorder> bag;
  if (!o.rosbag.empty())
    bag.emplace(o.rosbag, ros::RosConfig::load(g.config_dir), config.vehicle.imu.output_in_g);
#endif
  Progress progress(duration_s);
  sim::flyUnassisted(
      sim, fromSeconds(duration_s), 100.0, [&](const sim::Simulator& s, const sim::SensorOutputs& out) {
#if SLOPENAV_WITH_ROS
        if (bag) bag->record(s, out);
#endif
        if (s.now() % truth_period == 0)
          truth.write(s.now(), {s.truthState().position, s.truthState().orientation});
        if (out.imu) {
          imu.write(*out.imu);
          ++imu_samples;
        }
        if (out.lidar) {
          lidar.write(*out.lidar);
          ++frames;
        }
        if (const auto& j = out.joystick) {
          joystick << fmt::format(
              "{},{:.4f},{:.4f},{:.4f},{:.4f},{},{},{:.4f}\n", j->stamp, j->forward, j->left, j->up, j->yaw,
              j->mode == msgs::FlightMode::Assisted ? "assisted" : "manual", j->gain_level, j->gimbal_pitch);
        }
        progress.update(toSeconds(s.now()),
                        fmt::format("{} frames, {} contacts", frames, s.contacts().size()));
      });
  progress.finish();

  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : sim.contacts()) {
    contacts.push_back({{"time_s", toSeconds(c.time)},
                        {"kind", world::toString(c.kind)},
                        {"position", {c.drone_position.x(), c.drone_position.y(), c.drone_position.z()}}});
  }
  const nlohmann::json summary = {
      {"scenario", scenario.name},
      {"seed", seed},
      {"mode", "unassisted (no obstacle avoidance)"},
      {"duration_s", toSeconds(sim.now())},
      {"lidar_frames", frames},
      {"imu_samples", imu_samples},
      {"imu_acceleration_unit", config.vehicle.imu.output_in_g ? "g" : "m/s^2"},
      {"contacts", contacts},
      {"battery_percent", 100.0 * sim.battery().stateOfCharge()},
      {"files", {"trajectory_truth.tum", "imu.csv", "lidar.bin", "joystick.csv", "world.ply"}}};
  std::ofstream(o.out / "summary.json") << summary.dump(2) << "\n";
  spdlog::info("wrote {} ({} LiDAR frames, {} IMU samples, {} contacts)", o.out.string(), frames, imu_samples,
               sim.contacts().size());
}

}  // namespace

void addSimCommand(CLI::App& app, const GlobalOptions& options) {
  auto o = std::make_shared<SimOptions>();
  auto* cmd =
      app.add_subcommand("sim", "fly the simulator unassisted and record its sensors and ground truth");
  cmd->add_option("--scenario", o->scenario,
                  "built-in scenario name, or the path of a scenario .yaml or .yml file")
      ->capture_default_str();
  cli::addDuration(*cmd, "--duration", o->duration_s, "simulated seconds (default: the scenario's)");
  cmd->add_option("--out", o->out, "output folder")->capture_default_str();
  cli::addSeed(*cmd, "--seed", o->seed, "seed of the flight's random processes (default: the scenario's)");
#if SLOPENAV_WITH_ROS
  cmd->add_option(
      "--rosbag", o->rosbag,
      "also record the flight as a ROS bag with the real drone's topics and types (see docs/ros.md)");
#endif
  cmd->callback([o, &options] { runSim(*o, options); });
}

}  // namespace slopenav::app
