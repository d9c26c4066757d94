#pragma once
// An incremental kd-tree for the LiDAR-inertial odometry's map (ikd-Tree style).
//
// One point per node. Points are deleted lazily: a deleted node stays in the tree, flagged, until
// the subtree holding it is rebuilt; a box deletion flags whole subtrees at once when their
// region lies inside the box. A subtree is rebuilt (balanced, without its deleted nodes) when one
// of its children holds more than `balance_alpha` of its other nodes or when more than
// `delete_alpha` of its nodes are deleted; an operation rebuilds only the top-most such subtrees
// it touched. Rebuilds run inline, in the thread that calls the modifying operation, so the tree
// is a deterministic function of the sequence of operations.
//
// Every node keeps the extent of its two subtrees along its split axis, so the region (cell) of
// each subtree is known on the way down; searches and deletions prune on it without touching the
// subtrees they skip. Neighbours are ordered by squared distance, ties by x, then y, then z
// (nearerThan), so every search result depends on the tree's content only, not on its shape.
//
// Coordinates are whatever frame the caller uses (the odometry uses the world frame), in metres.
// Capacity: 2^31 - 1 nodes. Not thread-safe: concurrent const calls are fine, a modification must
// not overlap any other call.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::kdtree {

// The ranges keep the tree's height, and so the depth of its recursive operations, bounded by
// log(n) / log(1 / balance_alpha) + min_rebuild_size.
struct KdTreeConfig {
  /// A subtree is rebuilt when one child holds more than this share of its other nodes
  /// (ikd-Tree's alpha_bal; a fresh balanced subtree has shares ~0.5). Range (0.5, 0.95].
  double balance_alpha = 0.6;
  /// ... or when more than this share of its nodes are deleted (alpha_del). Range (0, 1]; 1 never
  /// rebuilds for deletions (deleted nodes then stay until a rebuild for balance).
  double delete_alpha = 0.5;
  /// Subtrees with fewer nodes are never checked (ikd-Tree's value): rebuilding a tiny subtree
  /// costs more than its imbalance. (Whatever the size, a subtree already as balanced as a median
  /// split makes it is never rebuilt for balance.) Range [1, 4096].
  int min_rebuild_size = 10;

  /// Reads `balance_alpha`, `delete_alpha`, `min_rebuild_size` (all optional).
  static KdTreeConfig fromYaml(const ConfigNode& node);
};

/// Squared distance as the tree computes it (x, then y, then z term), for bit-identical references.
inline float squaredDistance(const Vec3f& a, const Vec3f& b) {
  const float dx = a.x() - b.x();
  const float dy = a.y() - b.y();
  const float dz = a.z() - b.z();
  return dx * dx + dy * dy + dz * dz;
}

/// The order of search results: nearer first; at equal distance, smaller x, then y, then z.
inline bool nearerThan(float squared_distance_a, const Vec3f& a, float squared_distance_b, const Vec3f& b) {
  if (squared_distance_a != squared_distance_b) return squared_distance_a < squared_distance_b;
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

class IncrementalKdTree {
 public:
  /// Throws std::invalid_argument when a parameter is outside the range documented above.
  explicit IncrementalKdTree(const KdTreeConfig& config = {});

  /// Replaces the content with `points`, as one balanced tree. Non-finite points are skipped
  /// (counted in skippedPointCount()).
  void build(const std::vector<Vec3f>& points);
  /// Adds each point as its own node (duplicates are kept). Non-finite points are skipped.
  void insert(const std::vector<Vec3f>& points);
  /// On-tree downsampling: for each point in turn, the voxel of side `voxel` (metres, cells
  /// floor(p / voxel)) containing it keeps only the point nearest the voxel's centre among the
  /// new point and the tree's points in that voxel (at equal distance the smaller x, then y, then
  /// z wins; a point already in the tree is not added again). Throws std::invalid_argument unless
  /// voxel is positive and finite. Non-finite points are skipped.
  void insertDownsampled(const std::vector<Vec3f>& points, float voxel);

  /// Deletes every valid point inside `box` (bounds included); returns how many. Lazy: a subtree
  /// whose cell lies inside the box is flagged in O(1). An empty box, or one with a NaN bound,
  /// deletes nothing (infinite bounds are fine).
  std::size_t deleteBox(const Eigen::AlignedBox3f& box);
  /// Deletes every valid point whose coordinates equal one of `points` exactly (all copies of a
  /// duplicated point); returns how many were deleted.
  std::size_t deletePoints(const std::vector<Vec3f>& points);

  /// The min(k, size()) nearest valid points within `max_distance` (squared distance <=
  /// max_distance^2), in nearerThan order, with their squared distances. A non-finite query or
  /// k == 0 gives no neighbours; a negative k or a NaN or negative max_distance throws
  /// std::invalid_argument. Reuses the capacity of the output vectors (no allocation once they
  /// have held k elements).
  void nearest(const Vec3f& query, int k, std::vector<Vec3f>& points, std::vector<float>& squared_distances,
               float max_distance = std::numeric_limits<float>::infinity()) const;
  /// Every valid point with squared distance <= radius^2, in nearerThan order. A non-finite
  /// query gives none; a NaN or negative radius throws std::invalid_argument.
  void radiusSearch(const Vec3f& query, float radius, std::vector<Vec3f>& points) const;

  /// Valid (not deleted) points.
  std::size_t size() const;
  /// Nodes held, including lazily deleted ones not yet removed by a rebuild.
  std::size_t nodeCount() const;
  /// Nodes on the longest root-to-leaf path (0 for an empty tree).
  int height() const;
  /// Subtree rebuilds so far (partial and whole-tree, build() included).
  std::size_t rebuildCount() const { return rebuild_count_; }
  /// Non-finite input points refused so far.
  std::size_t skippedPointCount() const { return skipped_point_count_; }
  /// Replaces `out` with all valid points (in tree order: deterministic, not sorted).
  void collectPoints(std::vector<Vec3f>& out) const;

  const KdTreeConfig& config() const { return config_; }

  /// Checks every internal invariant (subtree counts, every valid point inside its subtree's
  /// cell, the rebuild criteria at every live node, the node pool); throws std::logic_error
  /// naming the first violation. O(n): for tests and debugging.
  void validate() const;

 private:
  using NodeIndex = std::int32_t;
  static constexpr NodeIndex kNoNode = -1;

  // What a search reads, 32 bytes: a search touches one such block per visited node and decides
  // which children to visit from it alone. The children's extents along the split axis bound
  // the region (cell) a subtree's points lie in; they are conservative (a deletion does not
  // shrink them, a rebuild makes them exact again). An absent child has the empty extent
  // (left_max -inf, right_min +inf).
  struct alignas(32) Node {
    Vec3f point = Vec3f::Zero();
    NodeIndex left = kNoNode;
    NodeIndex right = kNoNode;
    float left_max = 0.0f;   // no point of the left subtree has a larger coordinate on `axis`
    float right_min = 0.0f;  // no point of the right subtree has a smaller one
    std::uint8_t axis = 0;
    bool point_deleted = false;  // this node's point is deleted
    bool tree_deleted = false;   // the whole subtree is deleted; children not yet told (pushDown)
    bool has_valid = true;       // the subtree holds a valid point
    bool isLeaf() const { return left == kNoNode && right == kNoNode; }
  };
  // What only modifications read, kept apart so that searches do not carry it through the cache.
  struct Counts {
    std::uint32_t size = 1;   // nodes in the subtree, deleted ones included
    std::uint32_t valid = 1;  // valid points in the subtree
  };
  // An axis-aligned region holding every point of a subtree (not necessarily tight).
  struct Cell {
    Vec3f lo;
    Vec3f hi;
  };

  // A point as a rebuild moves it around: 16 bytes, trivially copyable.
  struct alignas(16) BuildPoint {
    float c[4];
    static BuildPoint of(const Vec3f& p) { return {{p.x(), p.y(), p.z(), 0.0f}}; }
    Vec3f point() const { return {c[0], c[1], c[2]}; }
  };

  // Result of modifying a subtree: its (possibly new) root and the change of its node count
  // (a rebuild drops the deleted nodes).
  struct Outcome {
    NodeIndex root;
    std::int64_t size_change;
  };

  struct KnnSearch;
  struct RadiusSearch;
  struct CellBound;

  Cell leftCell(const Cell& cell, const Node& node) const;
  Cell rightCell(const Cell& cell, const Node& node) const;
  NodeIndex allocateNode();
  NodeIndex newLeaf(const Vec3f& p, std::uint8_t axis);
  void pushDown(NodeIndex n);
  void markTreeDeleted(NodeIndex n);
  void setValid(NodeIndex n, std::uint32_t valid);
  bool violatesCriteria(NodeIndex n) const;
  bool violatesCriteria(const Counts& counts, std::uint32_t left_size) const;
  Outcome replaceByRebuild(NodeIndex n);
  // Where a rebuild's gathering writes, and the bounding box of the points gathered so far.
  struct Gathering {
    BuildPoint* points;
    NodeIndex* slots;
    Cell cell;
  };
  void gather(NodeIndex n, bool deleted, Gathering& gathering) const;
  NodeIndex buildBalanced(BuildPoint* points, std::uint32_t count, const Cell& cell, Cell& extent,
                          std::uint8_t leaf_axis);
  void relink(NodeIndex parent, NodeIndex old_child, NodeIndex new_child);

  void insertOne(const Vec3f& p);
  template <typename Region>
  std::size_t markDeleted(NodeIndex n, const Cell& cell, const Region& region);
  template <typename Region>
  std::uint32_t planRebuilds(NodeIndex n, NodeIndex parent, const Cell& cell, const Region& region);
  template <typename Region>
  std::size_t deleteRegion(const Region& region);
  template <typename Region>
  void collectIn(NodeIndex n, const Cell& cell, const Region& region, std::vector<Vec3f>& out) const;

  template <typename Search>
  void search(Search& search) const;
  template <typename Search>
  void searchFrom(NodeIndex start, const CellBound& start_bound, Search& search) const;
  int heightOf(NodeIndex n) const;
  Counts validateSubtree(NodeIndex n, const Cell& cell, bool under_tree_deleted,
                         std::vector<bool>& seen) const;
  void collectValid(NodeIndex n, std::vector<Vec3f>& out) const;

  KdTreeConfig config_;
  std::vector<Node> nodes_;     // the node pool; nodes refer to each other by index
  std::vector<Counts> counts_;  // parallel to nodes_
  std::vector<NodeIndex> free_nodes_;
  NodeIndex root_ = kNoNode;
  Cell bounds_ = {Vec3f::Constant(std::numeric_limits<float>::infinity()),
                  Vec3f::Constant(-std::numeric_limits<float>::infinity())};  // holds every point
  // Buffers of the modifications, kept to avoid reallocating: an insertion's path, a rebuild's
  // points, the slots its new nodes take and the radix sort's buffer for them, the points of a
  // downsampling voxel.
  std::vector<NodeIndex> path_;
  std::vector<BuildPoint> scratch_points_;
  std::vector<NodeIndex> scratch_slots_;
  std::vector<NodeIndex> slot_sort_buffer_;
  std::size_t next_slot_ = 0;
  std::vector<Vec3f> voxel_points_;
  // The subtrees a deletion rebuilds (found first, then rebuilt), with their parents to relink.
  struct PlannedRebuild {
    NodeIndex node;
    NodeIndex parent;  // kNoNode for the root
  };
  std::vector<PlannedRebuild> planned_rebuilds_;
  std::size_t rebuild_count_ = 0;
  std::size_t skipped_point_count_ = 0;
};

}  // namespace slopenav::kdtree
