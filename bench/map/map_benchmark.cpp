#include "map_benchmark.hpp"

#include <fmt/format.h>
#include <octomap/OcTree.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <thread>

#include "slopenav/common/stats.hpp"
#include "slopenav/common/stopwatch.hpp"
#include "slopenav/mapping/occupancy_map.hpp"

namespace slopenav::bench {

namespace {

double ratio(double part, double whole) { return whole > 0.0 ? part / whole : 0.0; }

// Endpoints OctoMap clears up to maxrange without a hit.
constexpr double kBeyondRange = 1.0;

struct OctomapRun {
  std::vector<double> update_ms;
  std::size_t rays = 0;
};

OctomapRun runOctomap(const std::vector<msgs::RegisteredFrame>& frames,
                      const std::vector<std::vector<Vec3>>& infinite_endpoints,
                      const mapping::MapConfig& config) {
  octomap::OcTree tree(config.resolution);
  const mapping::ProbabilityConfig& p = config.probability;
  tree.setProbHit(p.p_hit);
  tree.setProbMiss(p.p_miss);
  tree.setClampingThresMin(p.p_min);
  tree.setClampingThresMax(p.p_max);
  tree.setOccupancyThres(p.p_occ);
  OctomapRun run;
  octomap::Pointcloud cloud;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const msgs::RegisteredFrame& f = frames[k];
    cloud.clear();
    cloud.reserve(f.points.size() + infinite_endpoints[k].size());
    for (const auto& pt : f.points) cloud.push_back(pt.position.x(), pt.position.y(), pt.position.z());
    for (const Vec3& e : infinite_endpoints[k])
      cloud.push_back(static_cast<float>(e.x()), static_cast<float>(e.y()), static_cast<float>(e.z()));
    run.rays += cloud.size();
    const Vec3& o = f.sensor_trajectory.back().pose.position;
    const octomap::point3d origin(static_cast<float>(o.x()), static_cast<float>(o.y()),
                                  static_cast<float>(o.z()));
    const Stopwatch sw;
    tree.insertPointCloud(cloud, origin, config.rays.range_max, false, false);
    run.update_ms.push_back(sw.elapsedMs());
    if ((k + 1) % 30 == 0) spdlog::info("octomap: frame {} / {}", k + 1, frames.size());
  }
  return run;
}

// Mean speed of the sensor over the flight: the length of its path over the time it took. The
// trajectories of consecutive frames overlap; each instant is counted once.
double meanSpeed(const std::vector<msgs::RegisteredFrame>& frames) {
  double path = 0.0;
  const StampedPose* first = nullptr;
  const StampedPose* last = nullptr;
  for (const msgs::RegisteredFrame& f : frames) {
    for (const StampedPose& p : f.sensor_trajectory) {
      if (last && p.stamp <= last->stamp) continue;
      if (last) path += (p.pose.position - last->pose.position).norm();
      if (!first) first = &p;
      last = &p;
    }
  }
  return first && last->stamp > first->stamp ? path / toSeconds(last->stamp - first->stamp) : 0.0;
}

// A digest of everything the map holds: the window's place, and every cell's log-odds and
// counters, in slot order (FNV-1a). Two maps with the same digest hold the same map.
std::uint64_t digestOf(const mapping::OccupancyMap& map) {
  std::uint64_t h = 14695981039346656037ull;
  auto add = [&h](std::int64_t value) {
    for (int byte = 0; byte < 8; ++byte) {
      h = (h ^ static_cast<std::uint64_t>((value >> (8 * byte)) & 0xff)) * 1099511628211ull;
    }
  };
  const mapping::RingWindow& w = map.window();
  for (int a = 0; a < 3; ++a) add(w.origin()[a]);
  for (std::uint32_t slot = 0; slot < w.cellCount(); ++slot) {
    const Vec3i idx = w.indexOfSlot(slot);
    const mapping::CellCounters c = *map.countersOf(idx);
    add(map.logOdds(idx));
    add((std::int64_t{c.n_occ} << 32) | (std::int64_t{c.n_unk} << 8) | c.n_f);
  }
  return h;
}

// One replay of the frames through our map.
struct MapRun {
  std::vector<double> update_ms;
  mapping::FrameTimes sum;
  double points = 0.0, valid = 0.0, infinite = 0.0, blind = 0.0, traversed = 0.0, cells = 0.0, changes = 0.0;
  std::vector<mapping::FrameStats> per_frame;
  std::vector<std::vector<Vec3>> infinite_endpoints;
  std::size_t bytes_per_cell = 0;
  std::uint64_t digest = 0;  // of the map the last frame left
};

MapRun replay(const std::vector<msgs::RegisteredFrame>& frames, const mapping::MapConfig& config,
              const msgs::Mid360Pattern& pattern, bool paced) {
  mapping::OccupancyMap map(config);
  MapRun run;
  run.bytes_per_cell = map.bytesPerCell();
  const auto start = std::chrono::steady_clock::now();
  for (const msgs::RegisteredFrame& f : frames) {
    if (paced)
      std::this_thread::sleep_until(start + std::chrono::nanoseconds(f.stamp - frames.front().stamp));
    const mapping::FrameStats s = map.insertFrame(f, pattern);
    run.update_ms.push_back(s.time.total_ms);
    run.sum.sliding_ms += s.time.sliding_ms;
    run.sum.ray_casting_ms += s.time.ray_casting_ms;
    run.sum.infinite_points_ms += s.time.infinite_points_ms;
    run.sum.inflation_ms += s.time.inflation_ms;
    run.sum.frontiers_ms += s.time.frontiers_ms;
    run.sum.total_ms += s.time.total_ms;
    run.points += static_cast<double>(s.points_received + s.invalid_received);
    run.valid += static_cast<double>(s.points_received);
    run.infinite += static_cast<double>(s.infinite_points);
    run.blind += static_cast<double>(s.blind_points);
    run.traversed += static_cast<double>(s.cells_traversed);
    run.cells += static_cast<double>(s.cells_updated);
    run.changes += static_cast<double>(s.state_changes);
    run.per_frame.push_back(s);
    auto& ends = run.infinite_endpoints.emplace_back();
    for (const auto& ray : map.lastInfiniteRays()) {
      ends.push_back(ray.origin + ray.direction * (config.rays.range_max + kBeyondRange));
    }
  }
  run.digest = digestOf(map);
  return run;
}

// One row per frame: its time from the first frame, our stage times and counts, OctoMap's time.
void writeFramesCsv(std::ofstream& out, const std::string& file,
                    const std::vector<msgs::RegisteredFrame>& frames,
                    const std::vector<mapping::FrameStats>& ours, const std::vector<double>& octomap_ms) {
  out << "frame,time_s,update_ms,sliding_ms,ray_casting_ms,infinite_points_ms,inflation_ms,frontiers_ms,"
         "slabs_slid,cells_traversed,bricks_passed_over,cells_updated,state_changes,infinite_points,blind_"
         "points"
      << (octomap_ms.empty() ? "" : ",octomap_update_ms") << "\n";
  for (std::size_t k = 0; k < ours.size(); ++k) {
    const mapping::FrameStats& s = ours[k];
    const mapping::FrameTimes& t = s.time;
    out << fmt::format("{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{},{},{},{},{},{}", k,
                       toSeconds(frames[k].stamp - frames.front().stamp), t.total_ms, t.sliding_ms,
                       t.ray_casting_ms, t.infinite_points_ms, t.inflation_ms, t.frontiers_ms, s.slabs_slid,
                       s.cells_traversed, s.bricks_passed_over, s.cells_updated, s.state_changes,
                       s.infinite_points, s.blind_points);
    if (!octomap_ms.empty()) out << fmt::format(",{:.4f}", octomap_ms[k]);
    out << "\n";
  }
  if (!out) throw std::runtime_error(fmt::format("--frames-csv {}: write failed", file));
}

}  // namespace

nlohmann::json runMapBenchmark(const std::vector<msgs::RegisteredFrame>& frames,
                               const mapping::MapConfig& config, const msgs::Mid360Pattern& pattern,
                               const MapBenchmarkOptions& options) {
  // Opened first: a path that cannot be written fails before the replays, not after them.
  std::ofstream csv;
  if (!options.frames_csv.empty()) {
    csv.open(options.frames_csv);
    if (!csv)
      throw std::runtime_error(fmt::format("--frames-csv {}: cannot open for writing", options.frames_csv));
  }
  const MapRun run = replay(frames, config, pattern, options.paced);
  const std::vector<double>& update_ms = run.update_ms;
  const mapping::FrameTimes& sum = run.sum;
  const double n = std::max<double>(1.0, static_cast<double>(frames.size()));
  const Summary ours = summarize(update_ms);
  // The first second fills an empty map (every cell it sees changes state): reported apart.
  std::vector<double> steady;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (frames[k].stamp >= frames.front().stamp + kNsPerSecond) steady.push_back(update_ms[k]);
  }
  const Summary ours_steady = summarize(steady);
  const Vec3i& w = config.window.size_cells;
  const double window_cells = static_cast<double>(w.x()) * w.y() * w.z();
  nlohmann::json j;
  j["source"] = options.source;
  if (!options.scenario.empty()) j["scenario"] = options.scenario;
  j["sensor_speed_mps"] = meanSpeed(frames);
  j["frames"] = frames.size();
  j["points_per_frame"] = run.points / n;
  j["valid_points_per_frame"] = run.valid / n;
  j["infinite_points_per_frame"] = run.infinite / n;
  j["blind_points_per_frame"] = run.blind / n;
  j["cells_traversed_per_frame"] = run.traversed / n;
  j["cells_updated_per_frame"] = run.cells / n;
  j["state_changes_per_frame"] = run.changes / n;
  j["update_ms_median"] = ours.median;
  j["update_ms_p99"] = ours.p99;
  j["update_ms_max"] = ours.max;
  j["update_ms_mean"] = ours.mean;
  j["first_frame_ms"] = update_ms.empty() ? 0.0 : update_ms.front();
  j["steady_frames"] = steady.size();
  j["update_ms_median_after_first_second"] = ours_steady.median;
  j["update_ms_p99_after_first_second"] = ours_steady.p99;
  j["share_ray_casting"] = ratio(sum.ray_casting_ms, sum.total_ms);
  j["share_infinite_points"] = ratio(sum.infinite_points_ms, sum.total_ms);
  j["share_inflation"] = ratio(sum.inflation_ms, sum.total_ms);
  j["share_frontiers"] = ratio(sum.frontiers_ms, sum.total_ms);
  j["share_sliding"] = ratio(sum.sliding_ms, sum.total_ms);
  j["map_threads"] = config.threads;
  j["paced"] = options.paced;
  j["bytes_per_cell"] = run.bytes_per_cell;
  j["window_cells"] = {w.x(), w.y(), w.z()};
  j["window_memory_mb"] = window_cells * static_cast<double>(run.bytes_per_cell) / (1024.0 * 1024.0);
  j["resolution_m"] = config.resolution;
  j["range_max_m"] = config.rays.range_max;
  j["r_occ_m"] = config.inflation.r_occ;
  j["r_unk_m"] = config.inflation.r_unk;
  // With a team of threads, the same frames again on one thread: what the team buys, and the
  // check that it leaves the same map (the same state changes in every frame, and at the end
  // the same log-odds and counters in every cell).
  std::optional<Summary> one_thread;
  if (config.threads > 1) {
    mapping::MapConfig single = config;
    single.threads = 1;
    const MapRun alone = replay(frames, single, pattern, options.paced);
    one_thread = summarize(alone.update_ms);
    j["update_ms_median_one_thread"] = one_thread->median;
    j["update_ms_p99_one_thread"] = one_thread->p99;
    j["speedup_of_the_threads"] = ratio(one_thread->median, ours.median);
    j["same_map_as_one_thread"] =
        alone.digest == run.digest &&
        std::equal(alone.per_frame.begin(), alone.per_frame.end(), run.per_frame.begin(), run.per_frame.end(),
                   [](const auto& a, const auto& b) { return a.state_changes == b.state_changes; });
  }
  std::vector<double> octomap_ms;
  if (options.run_octomap) {
    const OctomapRun peer = runOctomap(frames, run.infinite_endpoints, config);
    octomap_ms = peer.update_ms;
    const Summary theirs = summarize(peer.update_ms);
    j["octomap_rays_per_frame"] = static_cast<double>(peer.rays) / n;
    j["octomap_update_ms_median"] = theirs.median;
    j["octomap_update_ms_p99"] = theirs.p99;
    j["speedup_vs_octomap"] = ratio(theirs.median, ours.median);
    // OctoMap runs on one thread: the ratio of our one-thread update too.
    j["speedup_vs_octomap_one_thread"] = ratio(theirs.median, one_thread ? one_thread->median : ours.median);
  }
  j["target_speedup_vs_octomap"] = 50.0;
  j["target_update_ms_p99"] = 5.0;
  if (csv.is_open()) writeFramesCsv(csv, options.frames_csv, frames, run.per_frame, octomap_ms);
  return j;
}

}  // namespace slopenav::bench
