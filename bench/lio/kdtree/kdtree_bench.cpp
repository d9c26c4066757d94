#include "kdtree_bench.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

// nanoflann 1.4.3 copies a tree whose bounding box is not yet set (harmless, GCC 12 warns).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <nanoflann.hpp>
#pragma GCC diagnostic pop
#include <spdlog/spdlog.h>

#include "slopenav/common/rng.hpp"
#include "slopenav/common/stopwatch.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/kdtree/incremental_kdtree.hpp"

namespace slopenav::bench {

namespace {

using kdtree::IncrementalKdTree;
using kdtree::nearerThan;
using kdtree::squaredDistance;

// ---------------------------------------------------------------------------------------------
// The workload, generated once and replayed identically through every structure.

struct Round {
  std::optional<Eigen::AlignedBox3f> deletion;  // applied first
  std::vector<Vec3f> insertions;
  std::vector<Vec3f> queries;  // after the insertions
};

struct Workload {
  std::vector<Vec3f> initial;
  std::vector<Round> rounds;
  std::size_t total_insertions = 0;
};

// Coordinates drawn in the order x, y, z (function arguments have no evaluation order).
Vec3f uniformInCube(Rng& rng, const Vec3f& centre, double side) {
  const auto x = centre.x() + static_cast<float>(rng.uniform(-side / 2, side / 2));
  const auto y = centre.y() + static_cast<float>(rng.uniform(-side / 2, side / 2));
  const auto z = centre.z() + static_cast<float>(rng.uniform(-side / 2, side / 2));
  return {x, y, z};
}

Workload generateWorkload(const KdTreeBenchOptions& o) {
  const Rng root(o.seed);
  Rng initial_rng = root.fork(1);
  Rng insertion_rng = root.fork(2);
  Rng query_rng = root.fork(3);
  const Vec3f start = Vec3f::Constant(static_cast<float>(o.cube_side_m / 2));
  // y and z of the deleted slab: beyond anything the sensor's cube reaches.
  const float far = static_cast<float>(1e3 * o.cube_side_m);

  Workload w;
  for (int i = 0; i < o.initial_points; ++i)
    w.initial.push_back(uniformInCube(initial_rng, start, o.cube_side_m));
  w.total_insertions = w.initial.size();
  w.rounds.resize(static_cast<std::size_t>(o.rounds));
  for (int r = 0; r < o.rounds; ++r) {
    Round& round = w.rounds[static_cast<std::size_t>(r)];
    const Vec3f sensor = start + Vec3f(static_cast<float>(o.drift_per_round_m * r), 0.0f, 0.0f);
    if (r > 0 && r % o.deletion_period_rounds == 0) {
      round.deletion = Eigen::AlignedBox3f(
          Vec3f(-far, -far, -far), Vec3f(sensor.x() - static_cast<float>(o.map_behind_sensor_m), far, far));
    }
    for (int i = 0; i < o.insertions_per_round; ++i) {
      round.insertions.push_back(uniformInCube(insertion_rng, sensor, o.cube_side_m));
    }
    for (int i = 0; i < o.queries_per_round; ++i)
      round.queries.push_back(uniformInCube(query_rng, sensor, o.cube_side_m));
    w.total_insertions += round.insertions.size();
  }
  return w;
}

// ---------------------------------------------------------------------------------------------
// The structures under test, behind one small interface: deleteBox, insert, prepareQueries (the
// static index rebuilds there), query (the timed search, natural output), neighbours (the same
// search as points and squared distances, for checking), size.

using Neighbours = std::pair<std::vector<Vec3f>, std::vector<float>>;

// The final shape of our tree after a run (the same in every run: the tree is deterministic).
struct KdTreeShape {
  std::size_t nodes = 0;
  int height = 0;
  std::size_t rebuilds = 0;
};

class OurTree {
 public:
  OurTree(const std::vector<Vec3f>& initial, int k, KdTreeShape& shape) : k_(k), shape_(shape) {
    tree_.build(initial);
  }
  OurTree(const OurTree&) = delete;
  OurTree& operator=(const OurTree&) = delete;
  ~OurTree() { shape_ = {tree_.nodeCount(), tree_.height(), tree_.rebuildCount()}; }
  static constexpr const char* kName = "kdtree";
  void deleteBox(const Eigen::AlignedBox3f& box) { tree_.deleteBox(box); }
  void insert(const std::vector<Vec3f>& points) { tree_.insert(points); }
  void prepareQueries() {}
  void query(const Vec3f& q) { tree_.nearest(q, k_, points_, distances_); }
  void neighbours(const Vec3f& q, Neighbours& out) const { tree_.nearest(q, k_, out.first, out.second); }
  std::size_t size() const { return tree_.size(); }

 private:
  IncrementalKdTree tree_;
  int k_;
  KdTreeShape& shape_;
  std::vector<Vec3f> points_;
  std::vector<float> distances_;
};

// nanoflann's dataset adaptor over a vector of points.
struct PointVectorAdaptor {
  const std::vector<Vec3f>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  float kdtree_get_pt(std::size_t index, std::size_t dim) const {
    return (*points)[index][static_cast<int>(dim)];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using NanoflannMetric = nanoflann::L2_Simple_Adaptor<float, PointVectorAdaptor>;
constexpr std::size_t kNanoflannLeafSize = 10;  // nanoflann's default

// Queries through nanoflann's KNNResultSet; shared by both nanoflann structures.
class NanoflannQueries {
 protected:
  explicit NanoflannQueries(int k) : k_(static_cast<std::size_t>(k)), indices_(k_), distances_(k_) {}
  template <class Index>
  void search(const Index& index, const Vec3f& q) {
    nanoflann::KNNResultSet<float, std::size_t> result(k_);
    result.init(indices_.data(), distances_.data());
    index.findNeighbors(result, q.data(), nanoflann::SearchParams());
  }
  template <class Index>
  void searchPoints(const Index& index, const std::vector<Vec3f>& points, const Vec3f& q,
                    Neighbours& out) const {
    std::vector<std::size_t> indices(k_);
    std::vector<float> distances(k_);
    nanoflann::KNNResultSet<float, std::size_t> result(k_);
    result.init(indices.data(), distances.data());
    index.findNeighbors(result, q.data(), nanoflann::SearchParams());
    out.first.clear();
    out.second.clear();
    for (std::size_t i = 0; i < result.size(); ++i) {
      out.first.push_back(points[indices[i]]);
      out.second.push_back(distances[i]);
    }
  }

 private:
  std::size_t k_;
  std::vector<std::size_t> indices_;
  std::vector<float> distances_;
};

// nanoflann's incremental index: a logarithmic set of static trees, with removal by index.
class NanoflannDynamic : NanoflannQueries {
 public:
  using Index = nanoflann::KDTreeSingleIndexDynamicAdaptor<NanoflannMetric, PointVectorAdaptor, 3>;
  static constexpr const char* kName = "nanoflann_dynamic";

  NanoflannDynamic(const std::vector<Vec3f>& initial, int k, std::size_t capacity)
      : NanoflannQueries(k), all_(initial), alive_(initial.size(), true), live_(initial.size()) {
    all_.reserve(capacity);
    alive_.reserve(capacity);
    index_ = std::make_unique<Index>(3, adaptor_,
                                     nanoflann::KDTreeSingleIndexAdaptorParams(kNanoflannLeafSize), capacity);
  }
  // nanoflann has no box deletion: the points inside are found by a scan and removed one by one.
  void deleteBox(const Eigen::AlignedBox3f& box) {
    for (std::size_t i = 0; i < all_.size(); ++i) {
      if (alive_[i] && box.contains(all_[i])) {
        index_->removePoint(i);
        alive_[i] = false;
        --live_;
      }
    }
  }
  void insert(const std::vector<Vec3f>& points) {
    if (points.empty()) return;
    const auto first = static_cast<std::uint32_t>(all_.size());
    all_.insert(all_.end(), points.begin(), points.end());
    alive_.resize(all_.size(), true);
    live_ += points.size();
    index_->addPoints(first, static_cast<std::uint32_t>(all_.size() - 1));
  }
  void prepareQueries() {}
  void query(const Vec3f& q) { search(*index_, q); }
  void neighbours(const Vec3f& q, Neighbours& out) const { searchPoints(*index_, all_, q, out); }
  std::size_t size() const { return live_; }

 private:
  std::vector<Vec3f> all_;  // every point ever added: nanoflann's indices are positions here
  std::vector<bool> alive_;
  std::size_t live_;
  PointVectorAdaptor adaptor_{&all_};
  std::unique_ptr<Index> index_;
};

// A static nanoflann tree over the current points, rebuilt whenever they changed.
class NanoflannStatic : NanoflannQueries {
 public:
  using Index = nanoflann::KDTreeSingleIndexAdaptor<NanoflannMetric, PointVectorAdaptor, 3>;
  static constexpr const char* kName = "nanoflann_static";

  NanoflannStatic(const std::vector<Vec3f>& initial, int k)
      : NanoflannQueries(k),
        points_(initial),
        index_(3, adaptor_,
               nanoflann::KDTreeSingleIndexAdaptorParams(
                   kNanoflannLeafSize, nanoflann::KDTreeSingleIndexAdaptorFlags::SkipInitialBuildIndex)) {}
  void deleteBox(const Eigen::AlignedBox3f& box) {
    std::erase_if(points_, [&box](const Vec3f& p) { return box.contains(p); });
    changed_ = true;
  }
  void insert(const std::vector<Vec3f>& points) {
    points_.insert(points_.end(), points.begin(), points.end());
    changed_ = changed_ || !points.empty();
  }
  void prepareQueries() {
    if (!changed_) return;
    index_.buildIndex();
    changed_ = false;
  }
  void query(const Vec3f& q) { search(index_, q); }
  void neighbours(const Vec3f& q, Neighbours& out) const { searchPoints(index_, points_, q, out); }
  std::size_t size() const { return points_.size(); }

 private:
  std::vector<Vec3f> points_;
  PointVectorAdaptor adaptor_{&points_};
  Index index_;
  bool changed_ = true;
};

// The reference: every current point, searched exhaustively, results in the tree's order.
class BruteForce {
 public:
  explicit BruteForce(const std::vector<Vec3f>& initial) : points_(initial) {}
  void deleteBox(const Eigen::AlignedBox3f& box) {
    std::erase_if(points_, [&box](const Vec3f& p) { return box.contains(p); });
  }
  void insert(const std::vector<Vec3f>& points) {
    points_.insert(points_.end(), points.begin(), points.end());
  }
  void neighbours(const Vec3f& q, std::size_t k, Neighbours& out) const {
    out.first.clear();
    out.second.clear();
    for (const Vec3f& p : points_) {
      const float d = squaredDistance(p, q);
      if (out.first.size() == k && !nearerThan(d, p, out.second.back(), out.first.back())) continue;
      std::size_t i = out.first.size();
      if (i == k) {
        out.first.pop_back();
        out.second.pop_back();
        --i;
      }
      while (i > 0 && nearerThan(d, p, out.second[i - 1], out.first[i - 1])) --i;
      out.first.insert(out.first.begin() + static_cast<std::ptrdiff_t>(i), p);
      out.second.insert(out.second.begin() + static_cast<std::ptrdiff_t>(i), d);
    }
  }
  std::size_t size() const { return points_.size(); }

 private:
  std::vector<Vec3f> points_;
};

// ---------------------------------------------------------------------------------------------
// The replay.

struct RunResult {
  double total_ms = 0.0;
  double insert_ms = 0.0;
  double delete_ms = 0.0;
  double rebuild_ms = 0.0;
  double query_ms = 0.0;
  double worst_round_ms = 0.0;
  std::size_t checked_queries = 0;
  std::size_t mismatches = 0;
  std::size_t final_size = 0;

  nlohmann::json toJson() const {
    return {{"total_ms", total_ms},     {"insert_ms", insert_ms}, {"delete_ms", delete_ms},
            {"rebuild_ms", rebuild_ms}, {"query_ms", query_ms},   {"worst_round_ms", worst_round_ms},
            {"final_size", final_size}};
  }
};

// How a structure's checked results are compared with brute force: exactly (points and squared
// distances, in order) for ours; distances only for nanoflann, whose order among equal distances
// is its own.
enum class Check { kExact, kDistances };

// Replays the workload through `structure`, timing each phase. With `verify`, a brute-force
// reference follows along (untimed) and a sample of each round's queries is checked against it.
template <class Structure>
RunResult replay(const Workload& w, const KdTreeBenchOptions& o, Structure& structure, Check check,
                 bool verify) {
  BruteForce reference(verify ? w.initial : std::vector<Vec3f>{});
  RunResult result;
  Neighbours actual, expected;
  const auto checked_every =
      static_cast<std::size_t>(std::max(1, o.queries_per_round / std::max(1, o.checked_queries_per_round)));
  for (const Round& round : w.rounds) {
    double round_ms = 0.0;
    Stopwatch watch;
    if (round.deletion) {
      watch.restart();
      structure.deleteBox(*round.deletion);
      const double ms = watch.elapsedMs();
      result.delete_ms += ms;
      round_ms += ms;
      if (verify) reference.deleteBox(*round.deletion);
    }
    watch.restart();
    structure.insert(round.insertions);
    double ms = watch.elapsedMs();
    result.insert_ms += ms;
    round_ms += ms;
    if (verify) reference.insert(round.insertions);

    watch.restart();
    structure.prepareQueries();
    ms = watch.elapsedMs();
    result.rebuild_ms += ms;
    round_ms += ms;

    watch.restart();
    for (const Vec3f& q : round.queries) structure.query(q);
    ms = watch.elapsedMs();
    result.query_ms += ms;
    round_ms += ms;
    result.worst_round_ms = std::max(result.worst_round_ms, round_ms);

    if (!verify || o.checked_queries_per_round <= 0) continue;
    for (std::size_t i = 0; i < round.queries.size(); i += checked_every) {
      structure.neighbours(round.queries[i], actual);
      reference.neighbours(round.queries[i], static_cast<std::size_t>(o.k), expected);
      const bool same = check == Check::kExact ? actual == expected : actual.second == expected.second;
      result.mismatches += same ? 0 : 1;
      ++result.checked_queries;
    }
  }
  result.total_ms = result.insert_ms + result.delete_ms + result.rebuild_ms + result.query_ms;
  result.final_size = structure.size();
  if (verify && result.final_size != reference.size()) {
    throw std::logic_error(std::string(Structure::kName) + " ends with " + std::to_string(result.final_size) +
                           " points, the reference with " + std::to_string(reference.size()));
  }
  spdlog::info("bench lio/kdtree: {} {:.1f} ms (insert {:.1f}, delete {:.1f}, rebuild {:.1f}, query {:.1f})",
               Structure::kName, result.total_ms, result.insert_ms, result.delete_ms, result.rebuild_ms,
               result.query_ms);
  return result;
}

// Runs the workload `repetitions` times, each through a fresh structure from `make`, and keeps the
// fastest run's times (the machine is shared: the fastest run is the least disturbed one). The
// first run is verified against brute force.
template <class Make>
RunResult measure(const Workload& w, const KdTreeBenchOptions& o, int repetitions, Check check,
                  const Make& make) {
  RunResult best;
  for (int r = 0; r < repetitions; ++r) {
    auto structure = make();
    RunResult run = replay(w, o, *structure, check, r == 0);
    if (r == 0) {
      best = run;
      spdlog::info("bench lio/kdtree: {} mismatches in {} checked queries", run.mismatches,
                   run.checked_queries);
    } else if (run.total_ms < best.total_ms) {
      run.mismatches = best.mismatches;
      run.checked_queries = best.checked_queries;
      best = run;
    }
  }
  return best;
}

void validate(const KdTreeBenchOptions& o) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("bench lio kdtree: ") + what);
  };
  require(o.initial_points >= 0 && o.rounds >= 0 && o.insertions_per_round >= 0 && o.queries_per_round >= 0,
          "counts must be >= 0");
  require(o.k >= 1, "k must be >= 1");
  require(o.cube_side_m > 0.0, "cube_side_m must be > 0");
  require(o.deletion_period_rounds >= 1, "deletion_period_rounds must be >= 1");
  require(o.map_behind_sensor_m >= 0.0 && o.drift_per_round_m >= 0.0, "distances must be >= 0");
  require(o.repetitions >= 1, "repetitions must be >= 1");
}

}  // namespace

nlohmann::json benchKdTree(const KdTreeBenchOptions& options) {
  validate(options);
  const Workload workload = generateWorkload(options);

  KdTreeShape shape;
  const RunResult ours_result = measure(workload, options, options.repetitions, Check::kExact, [&] {
    return std::make_unique<OurTree>(workload.initial, options.k, shape);
  });
  const RunResult dynamic_result = measure(workload, options, options.repetitions, Check::kDistances, [&] {
    return std::make_unique<NanoflannDynamic>(workload.initial, options.k, workload.total_insertions);
  });
  std::optional<RunResult> static_result;
  if (options.run_static_rebuild) {
    static_result = measure(workload, options, 1, Check::kDistances,
                            [&] { return std::make_unique<NanoflannStatic>(workload.initial, options.k); });
  }

  const auto ratio = [](double peer_ms, double our_ms) { return our_ms > 0.0 ? peer_ms / our_ms : 0.0; };
  nlohmann::json out;
  out["kdtree_total_ms"] = ours_result.total_ms;
  out["nanoflann_dynamic_total_ms"] = dynamic_result.total_ms;
  out["nanoflann_static_total_ms"] =
      static_result ? nlohmann::json(static_result->total_ms) : nlohmann::json();
  out["kdtree_speedup_vs_nanoflann"] = ratio(dynamic_result.total_ms, ours_result.total_ms);
  out["kdtree_speedup_vs_nanoflann_static"] =
      static_result ? nlohmann::json(ratio(static_result->total_ms, ours_result.total_ms)) : nlohmann::json();
  out["knn_mismatches_vs_bruteforce"] = ours_result.mismatches;
  out["knn_checked_queries"] = ours_result.checked_queries;
  out["nanoflann_dynamic_knn_distance_mismatches"] = dynamic_result.mismatches;
  out["nanoflann_static_knn_distance_mismatches"] =
      static_result ? nlohmann::json(static_result->mismatches) : nlohmann::json();
  out["kdtree_final_size"] = ours_result.final_size;
  out["nanoflann_dynamic_final_size"] = dynamic_result.final_size;
  out["nanoflann_static_final_size"] =
      static_result ? nlohmann::json(static_result->final_size) : nlohmann::json();
  out["kdtree_final_nodes"] = shape.nodes;
  out["kdtree_final_height"] = shape.height;
  out["kdtree_rebuilds"] = shape.rebuilds;
  out["phases"] = {{"kdtree", ours_result.toJson()},
                   {"nanoflann_dynamic", dynamic_result.toJson()},
                   {"nanoflann_static", static_result ? static_result->toJson() : nlohmann::json()}};
  out["workload"] = {{"seed", options.seed},
                     {"initial_points", options.initial_points},
                     {"cube_side_m", options.cube_side_m},
                     {"rounds", options.rounds},
                     {"insertions_per_round", options.insertions_per_round},
                     {"queries_per_round", options.queries_per_round},
                     {"k", options.k},
                     {"drift_per_round_m", options.drift_per_round_m},
                     {"deletion_period_rounds", options.deletion_period_rounds},
                     {"map_behind_sensor_m", options.map_behind_sensor_m},
                     {"points_inserted", workload.total_insertions},
                     {"repetitions", options.repetitions},
                     {"nanoflann_leaf_size", kNanoflannLeafSize}};
  return out;
}

}  // namespace slopenav::bench
