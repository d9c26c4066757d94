#include "bench_sim.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "machine_load.hpp"
#include "slopenav/cli/options.hpp"
#include "slopenav/common/stopwatch.hpp"
#include "slopenav/sim/unassisted_flight.hpp"
#include "slopenav/world/world_generator.hpp"

namespace slopenav::bench {

namespace {

struct BenchSimOptions {
  bool json = false;
  std::string scenario = std::string(SLOPENAV_CONFIG_DIR) + "/scenarios/mavic-bench.yaml";
  std::string lidar_config = std::string(SLOPENAV_CONFIG_DIR) + "/lidar.yaml";
  double seconds = 2.0;  // simulated LiDAR time per repetition
  double speed = 1.0;    // m/s along the scenario's route
  int repeats = 3;       // the best repetition is reported (the machine may be shared)
};

constexpr double kRealSensorPointsPerSecond = 200'000.0;  // the Livox Mid-360
constexpr double kTargetRealtimeFactor = 20.0;            // one core: campaigns of many flights stay cheap

/// The body flying the route at constant speed, facing along it.
class RouteFlight {
 public:
  RouteFlight(std::vector<Vec3> route, double speed) : route_(std::move(route)), speed_(speed) {
    cumulative_.push_back(0.0);
    for (std::size_t i = 1; i < route_.size(); ++i)
      cumulative_.push_back(cumulative_.back() + (route_[i] - route_[i - 1]).norm());
  }
  Pose bodyAt(TimeNs t) const {
    const double s = std::min(cumulative_.back(), speed_ * toSeconds(t));
    std::size_t i = 1;
    while (i + 1 < route_.size() && cumulative_[i] < s) ++i;
    const double len = std::max(1e-9, cumulative_[i] - cumulative_[i - 1]);
    const Vec3 d = route_[i] - route_[i - 1];
    const Vec3 p = route_[i - 1] + d * std::clamp((s - cumulative_[i - 1]) / len, 0.0, 1.0);
    const double yaw = std::hypot(d.x(), d.y()) > 1e-6 ? std::atan2(d.y(), d.x()) : 0.0;
    return Pose{p, yawRotation(yaw)};
  }

 private:
  std::vector<Vec3> route_;
  std::vector<double> cumulative_;
  double speed_;
};

/// Share of 0.5 x 0.5 degree bins of the field of view that beams fired in [0, duration) fall
/// in, binned from their direction vectors.
double patternCoverage(const msgs::Mid360Pattern& pattern, double duration_s) {
  const double bin = degToRad(0.5);
  const auto& c = pattern.config();
  const int az_bins = static_cast<int>(std::lround(2.0 * kPi / bin));
  const int el_bins = static_cast<int>(std::ceil((c.elevation_max - c.elevation_min) / bin - 1e-9));
  std::vector<char> covered(static_cast<std::size_t>(az_bins) * static_cast<std::size_t>(el_bins), 0);
  const std::uint64_t n = pattern.firstFiringAtOrAfter(fromSeconds(duration_s));
  for (std::uint64_t k = 0; k < n; ++k) {
    const Vec3 d = pattern.direction(pattern.firingTime(k), pattern.firingLine(k));
    const double az = std::atan2(d.y(), d.x()) + kPi;
    const double el = std::asin(std::clamp(d.z(), -1.0, 1.0));
    const int a = std::clamp(static_cast<int>(az / bin), 0, az_bins - 1);
    const int e = std::clamp(static_cast<int>((el - c.elevation_min) / bin), 0, el_bins - 1);
    covered[static_cast<std::size_t>(a) * static_cast<std::size_t>(el_bins) + static_cast<std::size_t>(e)] =
        1;
  }
  return static_cast<double>(std::count(covered.begin(), covered.end(), 1)) /
         static_cast<double>(covered.size());
}

/// Simulated seconds per wall second of the whole simulator, one thread: the vehicle at 1 kHz,
/// the IMU, the Mid-360 at full rate, the pilot, contacts, flown unassisted through the
/// scenario. The best of `repeats` runs.
double realtimeFactor(const BenchSimOptions& o) {
  const std::filesystem::path file(o.scenario);
  const sim::Scenario scenario = sim::Scenario::load(file);
  const sim::SimulatorConfig config =
      sim::SimulatorConfig::load(std::filesystem::path(o.lidar_config).parent_path());
  double best = 0.0;
  for (int r = 0; r < o.repeats; ++r) {
    sim::Simulator simulator(scenario, config, scenario.world.seed);
    Stopwatch clock;
    sim::flyUnassisted(simulator, fromSeconds(o.seconds), 100.0, {});
    best = std::max(best, toSeconds(simulator.now()) / (clock.elapsedMs() * 1e-3));
  }
  return best;
}

void runBenchSim(const BenchSimOptions& o) {
  Stopwatch clock;
  const world::ScenarioWorldSpec scenario = world::readScenarioWorld(ConfigNode::loadFile(o.scenario));
  const world::World world = world::buildScenarioWorld(scenario);
  const double generation_ms = clock.elapsedMs();
  clock.restart();
  const world::Scene scene(world);
  const double build_ms = clock.elapsedMs();
  const world::Mid360SensorConfig lidar = world::Mid360SensorConfig::loadFile(o.lidar_config);
  const world::Mid360Sensor sensor(lidar, scene, scenario.seed);
  spdlog::info("bench sim: {} ({} triangles, {} curve segments), {} s of LiDAR x {}", o.scenario,
               scene.triangleCount(), scene.curveSegmentCount(), o.seconds, o.repeats);

  const RouteFlight flight(scenario.world.route, o.speed);
  const Pose body_from_lidar = sensor.bodyFromLidar();
  const auto sensor_pose_at = [&](TimeNs t) { return flight.bodyAt(t).compose(body_from_lidar); };
  const TimeNs period = sensor.framePeriod();
  const int frames = std::max(1, static_cast<int>(std::lround(o.seconds / toSeconds(period))));

  // LiDAR simulation: whole frames, each ray from the pose at its firing time.
  double best_lidar_ms = 1e300;
  std::size_t points = 0, valid = 0;
  for (int r = 0; r < o.repeats; ++r) {
    points = valid = 0;
    clock.restart();
    for (int f = 0; f < frames; ++f) {
      world::CaptureStats stats;
      const auto frame = sensor.capture(f * period, (f + 1) * period, sensor_pose_at, f * period, &stats);
      points += frame.points.size();
      valid += stats.valid;
    }
    best_lidar_ms = std::min(best_lidar_ms, clock.elapsedMs());
  }

  // Ray casting alone, on the same rays (directions and origins computed beforehand).
  const msgs::Mid360Pattern& pattern = sensor.pattern();
  std::vector<world::RayQuery> rays(points);
  for (std::size_t k = 0; k < points; ++k) {
    const TimeNs t = pattern.firingTime(k);
    const Pose pose = sensor_pose_at(t);
    rays[k] = {pose.position, pose.orientation * pattern.direction(t, pattern.firingLine(k)),
               sensor.castRange(), k};
  }
  std::vector<world::ActorShape> actors;
  scene.actorShapesAt(0, actors);
  std::vector<std::optional<world::RayHit>> hits(rays.size());
  double best_batch_ms = 1e300, best_single_ms = 1e300;
  constexpr std::size_t kBatch = 256;
  for (int r = 0; r < o.repeats; ++r) {
    clock.restart();
    for (std::size_t i = 0; i < rays.size(); i += kBatch) {
      const std::size_t n = std::min(kBatch, rays.size() - i);
      scene.intersect(std::span<const world::RayQuery>(rays.data() + i, n), actors,
                      std::span<std::optional<world::RayHit>>(hits.data() + i, n));
    }
    best_batch_ms = std::min(best_batch_ms, clock.elapsedMs());
    clock.restart();
    for (const auto& q : rays) hits[0] = scene.intersect(q.origin, q.direction, q.max_range, q.id, 0);
    best_single_ms = std::min(best_single_ms, clock.elapsedMs());
  }

  nlohmann::json result;
  result["scenario"] = std::filesystem::path(o.scenario).stem().string();
  result["triangles"] = scene.triangleCount();
  result["curve_segments"] = scene.curveSegmentCount();
  result["objects"] = scene.objectCount();
  result["generation_ms"] = generation_ms;
  result["scene_build_ms"] = build_ms;
  result["lidar_points"] = points;
  result["lidar_valid_share"] = points ? static_cast<double>(valid) / static_cast<double>(points) : 0.0;
  result["lidar_points_per_s"] = static_cast<double>(points) / (best_lidar_ms * 1e-3);
  // The peer of a simulated sensor is the real one: how many times faster than a Mid-360.
  result["lidar_vs_real_sensor"] =
      static_cast<double>(points) / (best_lidar_ms * 1e-3) / kRealSensorPointsPerSecond;
  result["raycast_rays_per_s"] = static_cast<double>(rays.size()) / (best_batch_ms * 1e-3);
  result["raycast_single_ray_rays_per_s"] = static_cast<double>(rays.size()) / (best_single_ms * 1e-3);
  result["coverage_0_1s"] = patternCoverage(pattern, 0.1);
  result["coverage_0_5s"] = patternCoverage(pattern, 0.5);
  result["coverage_1s"] = patternCoverage(pattern, 1.0);
  result["realtime_factor"] = realtimeFactor(o);
  // What ray casting alone allows: the real-time factor of a simulator that did nothing but cast
  // its sensor's beams (the same rays, batch API). No simulator of this scene can run faster.
  result["realtime_factor_ceiling_raycast_only"] =
      static_cast<double>(rays.size()) / (best_batch_ms * 1e-3) / pattern.config().points_per_second;
  result["target_realtime_factor"] = kTargetRealtimeFactor;
  result["load_average_after"] = loadAverage();
  std::cout << (o.json ? result.dump() : result.dump(2)) << std::endl;
}

}  // namespace

void addBenchSimCommand(CLI::App& bench_group) {
  auto options = std::make_shared<BenchSimOptions>();
  CLI::App* cmd = bench_group.add_subcommand(
      "sim", "LiDAR simulation and ray-casting throughput on a dense-vegetation scene (JSON on stdout)");
  cmd->add_flag("--json", options->json, "one-line JSON (the default is indented JSON)");
  cmd->add_option("--scenario", options->scenario, "scenario file whose world is scanned")
      ->check(CLI::ExistingFile);
  cmd->add_option("--lidar-config", options->lidar_config,
                  "LiDAR configuration file (the simulator's other files are read beside it)")
      ->check(CLI::ExistingFile);
  cli::addNumber(*cmd, "--seconds", options->seconds, "simulated LiDAR time per repetition, s",
                 Range::closed(0.05, 60.0));
  cli::addNumber(*cmd, "--speed", options->speed, "flight speed along the scenario's route, m/s",
                 Range::closed(0.0, 10.0));
  cli::addInteger(*cmd, "--repeats", options->repeats, "repetitions; the best is reported", 1, 20);
  cmd->callback([options] { runBenchSim(*options); });
}

}  // namespace slopenav::bench
