#pragma once
// The kd-tree part of `slopenav bench lio`: our incremental kd-tree against nanoflann on the
// ikd-Tree paper's style of workload (a map that grows under a moving sensor, with kNN queries
// and periodic box deletions), the same seeded workload for every structure, in one run.

#include <cstdint>
#include <nlohmann/json.hpp>

namespace slopenav::bench {

struct KdTreeBenchOptions {
  std::uint64_t seed = 1;
  int initial_points = 5'000;  ///< uniform in a cube of cube_side_m
  double cube_side_m = 10.0;   ///< side of the initial cube and of the sensor's cube
  int rounds = 1'000;
  int insertions_per_round = 200;  ///< uniform in the cube centred on the sensor
  int queries_per_round = 200;     ///< k-nearest queries, uniform in the same cube
  int k = 5;
  double drift_per_round_m = 0.01;    ///< sensor motion along x per round
  int deletion_period_rounds = 100;   ///< every this many rounds, a box deletion ...
  double map_behind_sensor_m = 10.0;  ///< ... of the slab more than this far behind the sensor
  int checked_queries_per_round = 5;  ///< queries of each round checked against brute force
  bool run_static_rebuild = true;     ///< the static nanoflann rebuild takes ~30 s (run once)
  int repetitions = 3;                ///< runs of ours and of the dynamic index; the fastest counts
};

/// Runs the workload through our tree, nanoflann's KDTreeSingleIndexDynamicAdaptor and a static
/// nanoflann KDTreeSingleIndexAdaptor rebuilt before each round's queries (wall-clock time of the
/// tree operations only; generating points and brute-force checks are not timed). Fields: kdtree_total_ms,
/// nanoflann_dynamic_total_ms, nanoflann_static_total_ms (null when not run),
/// kdtree_speedup_vs_nanoflann (against the dynamic index), knn_mismatches_vs_bruteforce, final
/// sizes, per-phase times and the workload's parameters.
nlohmann::json benchKdTree(const KdTreeBenchOptions& options);

}  // namespace slopenav::bench
