#include "slopenav/kdtree/incremental_kdtree.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slopenav::kdtree {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr double kMaxBalanceAlpha = 0.95;
constexpr int kMaxMinRebuildSize = 4096;

// Squared distance from q to [lo, hi] along one axis, branch-free ((d + |d|) / 2 is exactly
// max(d, 0); a branch here is mispredicted half the time). Rounding is monotonic, so summed over
// the axes in the order of squaredDistance it never exceeds the computed distance of a point in
// the cell: pruning on it is exact.
float squaredGap(float lo, float hi, float q) {
  const float d = std::max(lo - q, q - hi);
  const float gap = 0.5f * (d + std::fabs(d));
  return gap * gap;
}

bool isFinite(const Vec3f& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

// The regions a deletion or a region search works on. Each answers, for a point and for a
// subtree's bounding box: inside, box entirely inside, box entirely outside. A box that is
// neither is descended into.

// An axis-aligned box, bounds included.
struct ClosedBox {
  Vec3f lo;
  Vec3f hi;
  bool contains(const Vec3f& p) const {
    return (lo.array() <= p.array()).all() && (p.array() <= hi.array()).all();
  }
  bool containsBox(const Vec3f& box_min, const Vec3f& box_max) const {
    return (lo.array() <= box_min.array()).all() && (box_max.array() <= hi.array()).all();
  }
  bool isDisjointFrom(const Vec3f& box_min, const Vec3f& box_max) const {
    return (box_max.array() < lo.array()).any() || (box_min.array() > hi.array()).any();
  }
};

// The points with exactly these coordinates.
struct ExactPoint {
  Vec3f p;
  bool contains(const Vec3f& q) const { return q == p; }
  bool containsBox(const Vec3f& box_min, const Vec3f& box_max) const { return box_min == p && box_max == p; }
  bool isDisjointFrom(const Vec3f& box_min, const Vec3f& box_max) const {
    return (p.array() < box_min.array()).any() || (p.array() > box_max.array()).any();
  }
};

// The downsampling voxel of a point: cell floor(p / side), half-open. Computed in double, where
// the cell coordinates are exact integers and monotonic in p, so a box whose corners are in the
// cell holds only points of the cell.
struct VoxelCell {
  Eigen::Vector3d cell;
  double side;

  VoxelCell(const Vec3f& p, double voxel_side) : cell(cellOf(p, voxel_side)), side(voxel_side) {}
  static Eigen::Vector3d cellOf(const Vec3f& p, double side) {
    return (p.cast<double>() / side).array().floor().matrix();
  }
  Eigen::Vector3d centre() const { return (cell.array() + 0.5).matrix() * side; }
  bool contains(const Vec3f& q) const { return cellOf(q, side) == cell; }
  bool containsBox(const Vec3f& box_min, const Vec3f& box_max) const {
    return cellOf(box_min, side) == cell && cellOf(box_max, side) == cell;
  }
  bool isDisjointFrom(const Vec3f& box_min, const Vec3f& box_max) const {
    return (cellOf(box_max, side).array() < cell.array()).any() ||
           (cellOf(box_min, side).array() > cell.array()).any();
  }
};

// Squared distance from a voxel centre, in double (the downsampling order).
double squaredDistanceToCentre(const Vec3f& p, const Eigen::Vector3d& centre) {
  const double dx = static_cast<double>(p.x()) - centre.x();
  const double dy = static_cast<double>(p.y()) - centre.y();
  const double dz = static_cast<double>(p.z()) - centre.z();
  return dx * dx + dy * dy + dz * dz;
}

bool lexicographicallyLess(const Vec3f& a, const Vec3f& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

void requireNonNegative(float value, const char* what) {
  if (std::isnan(value) || value < 0.0f) {
    throw std::invalid_argument(std::string("IncrementalKdTree: ") + what + " must be >= 0, got " +
                                std::to_string(value));
  }
}

}  // namespace

KdTreeConfig KdTreeConfig::fromYaml(const ConfigNode& node) {
  KdTreeConfig c;
  node.read("balance_alpha", c.balance_alpha, Range{0.5, kMaxBalanceAlpha, true, false});
  node.read("delete_alpha", c.delete_alpha, Range{0.0, 1.0, true, false});
  node.read("min_rebuild_size", c.min_rebuild_size, 1, kMaxMinRebuildSize);
  return c;
}

// A k-nearest search in progress: the k best candidates so far, kept sorted in the caller's output
// vectors, and the cell of the subtree being visited with its per-axis squared gaps to the query
// (changed in place on the way down, restored on the way up).
struct IncrementalKdTree::KnnSearch {
  Vec3f query;
  int k;
  float max_squared_distance;
  Vec3f* points;
  float* squared_distances;
  int count = 0;
  // Squared distance a subtree must not exceed to hold a candidate (a tie may still enter).
  float bound = max_squared_distance;
  Cell cell{};
  float gaps[3] = {0.0f, 0.0f, 0.0f};

  // The cell's squared distance with the gap on `axis` replaced, summed in the order of
  // squaredDistance: rounding is monotonic, so it never exceeds the computed distance of a point
  // in the cell, and pruning on it is exact.
  float distanceWithGap(int axis, float gap) const {
    const float g0 = axis == 0 ? gap : gaps[0];
    const float g1 = axis == 1 ? gap : gaps[1];
    const float g2 = axis == 2 ? gap : gaps[2];
    return (g0 + g1) + g2;
  }

  void offer(const Vec3f& p) {
    const float d = squaredDistance(p, query);
    if (d > bound) return;
    if (count == k && !nearerThan(d, p, squared_distances[k - 1], points[k - 1])) return;
    int i = count == k ? k - 1 : count++;
    while (i > 0 && nearerThan(d, p, squared_distances[i - 1], points[i - 1])) {
      points[i] = points[i - 1];
      squared_distances[i] = squared_distances[i - 1];
      --i;
    }
    points[i] = p;
    squared_distances[i] = d;
    if (count == k) bound = squared_distances[k - 1];
  }
};

IncrementalKdTree::IncrementalKdTree(const KdTreeConfig& config) : config_(config) {
  if (!(config.balance_alpha > 0.5 && config.balance_alpha <= kMaxBalanceAlpha)) {
    throw std::invalid_argument("IncrementalKdTree: balance_alpha must be in (0.5, 0.95], got " +
                                std::to_string(config.balance_alpha));
  }
  if (!(config.delete_alpha > 0.0 && config.delete_alpha <= 1.0)) {
    throw std::invalid_argument("IncrementalKdTree: delete_alpha must be in (0, 1], got " +
                                std::to_string(config.delete_alpha));
  }
  if (config.min_rebuild_size < 1 || config.min_rebuild_size > kMaxMinRebuildSize) {
    throw std::invalid_argument("IncrementalKdTree: min_rebuild_size must be in [1, 4096], got " +
                                std::to_string(config.min_rebuild_size));
  }
}

// ---------------------------------------------------------------------------------------------
// Cells, node pool and subtree bookkeeping

IncrementalKdTree::Cell IncrementalKdTree::leftCell(const Cell& cell, const Node& node) const {
  Cell c = cell;
  c.hi[node.axis] = std::min(c.hi[node.axis], node.left_max);
  return c;
}

IncrementalKdTree::Cell IncrementalKdTree::rightCell(const Cell& cell, const Node& node) const {
  Cell c = cell;
  c.lo[node.axis] = std::max(c.lo[node.axis], node.right_min);
  return c;
}

IncrementalKdTree::NodeIndex IncrementalKdTree::allocateNode() {
  if (!free_nodes_.empty()) {
    const NodeIndex n = free_nodes_.back();
    free_nodes_.pop_back();
    nodes_[n] = Node{};
    counts_[n] = Counts{};
    return n;
  }
  if (nodes_.size() >= static_cast<std::size_t>(std::numeric_limits<NodeIndex>::max())) {
    throw std::length_error("IncrementalKdTree: capacity of 2^31 - 1 nodes exceeded");
  }
  nodes_.emplace_back();
  counts_.emplace_back();
  return static_cast<NodeIndex>(nodes_.size() - 1);
}

IncrementalKdTree::NodeIndex IncrementalKdTree::newLeaf(const Vec3f& p, std::uint8_t axis) {
  const NodeIndex n = allocateNode();
  Node& node = nodes_[n];
  node.point = p;
  node.axis = axis;
  node.left_max = -kInfinity;  // no children yet
  node.right_min = kInfinity;
  return n;
}

void IncrementalKdTree::setValid(NodeIndex n, std::uint32_t valid) {
  counts_[n].valid = valid;
  nodes_[n].has_valid = valid > 0;
}

void IncrementalKdTree::markTreeDeleted(NodeIndex n) {
  nodes_[n].tree_deleted = true;
  nodes_[n].point_deleted = true;
  setValid(n, 0);
}

void IncrementalKdTree::pushDown(NodeIndex n) {
  Node& node = nodes_[n];
  if (!node.tree_deleted) return;
  if (node.left != kNoNode) markTreeDeleted(node.left);
  if (node.right != kNoNode) markTreeDeleted(node.right);
  node.tree_deleted = false;
}

bool IncrementalKdTree::violatesCriteria(NodeIndex n, std::uint32_t left_size) const {
  const Counts& counts = counts_[n];
  if (counts.size < static_cast<std::uint32_t>(config_.min_rebuild_size)) return false;
  const std::uint32_t others = counts.size - 1;
  const std::uint32_t larger = std::max(left_size, others - left_size);
  // A median split leaves the larger child ceil(others / 2) nodes; a subtree that balanced is not
  // rebuilt, whatever balance_alpha says (a rebuild could not improve it).
  if (larger > (others + 1) / 2 && static_cast<double>(larger) > config_.balance_alpha * others) return true;
  return static_cast<double>(counts.size - counts.valid) >
         config_.delete_alpha * static_cast<double>(counts.size);
}

bool IncrementalKdTree::violatesCriteria(NodeIndex n) const {
  const NodeIndex left = nodes_[n].left;
  return violatesCriteria(n, left == kNoNode ? 0 : counts_[left].size);
}

IncrementalKdTree::Outcome IncrementalKdTree::replaceByRebuild(NodeIndex n) {
  const std::uint32_t old_size = counts_[n].size;
  const NodeIndex root = rebuild(n).root;
  const std::uint32_t new_size = root == kNoNode ? 0 : counts_[root].size;
  return {root, static_cast<std::int64_t>(new_size) - static_cast<std::int64_t>(old_size)};
}

IncrementalKdTree::Built IncrementalKdTree::rebuild(NodeIndex n) {
  scratch_points_.clear();
  const std::size_t first_freed = free_nodes_.size();
  gatherAndFree(n);
  ++rebuild_count_;
  if (n == root_) {
    // The whole tree: restart the pool so the new tree is laid out contiguously, in build order.
    nodes_.clear();
    counts_.clear();
    free_nodes_.clear();
    const Built built = buildBalanced(0, scratch_points_.size());
    bounds_ = built.extent;
    return built;
  }
  // The new subtree takes the freed slots in the order they were freed (popped from the back):
  // built depth-first, it then lies in memory as the old one did, close to the order of a search.
  std::reverse(free_nodes_.begin() + static_cast<std::ptrdiff_t>(first_freed), free_nodes_.end());
  return buildBalanced(0, scratch_points_.size());
}

void IncrementalKdTree::gatherAndFree(NodeIndex n) {
  if (n == kNoNode) return;
  pushDown(n);  // a tree_deleted subtree's descendants learn they are deleted
  const Node& node = nodes_[n];
  if (!node.point_deleted) scratch_points_.push_back(node.point);
  const NodeIndex left = node.left;
  const NodeIndex right = node.right;
  free_nodes_.push_back(n);
  gatherAndFree(left);
  gatherAndFree(right);
}

IncrementalKdTree::Built IncrementalKdTree::buildBalanced(std::size_t begin, std::size_t end) {
  if (begin == end) return {kNoNode, {Vec3f::Constant(kInfinity), Vec3f::Constant(-kInfinity)}};
  const auto first = scratch_points_.begin() + static_cast<std::ptrdiff_t>(begin);
  const auto last = scratch_points_.begin() + static_cast<std::ptrdiff_t>(end);
  Cell extent{*first, *first};
  for (auto it = first; it != last; ++it) {
    extent.lo = extent.lo.cwiseMin(*it);
    extent.hi = extent.hi.cwiseMax(*it);
  }
  int axis = 0;
  (extent.hi - extent.lo).maxCoeff(&axis);
  const std::size_t mid = begin + (end - begin) / 2;
  const auto median = scratch_points_.begin() + static_cast<std::ptrdiff_t>(mid);
  std::nth_element(first, median, last, [axis](const Vec3f& a, const Vec3f& b) { return a[axis] < b[axis]; });

  const NodeIndex n = allocateNode();  // before the children: depth-first layout
  nodes_[n].point = *median;
  nodes_[n].axis = static_cast<std::uint8_t>(axis);
  const Built left = buildBalanced(begin, mid);
  const Built right = buildBalanced(mid + 1, end);
  Node& node = nodes_[n];
  node.left = left.root;
  node.right = right.root;
  node.left_max = left.extent.hi[axis];
  node.right_min = right.extent.lo[axis];
  counts_[n].size = static_cast<std::uint32_t>(end - begin);
  counts_[n].valid = static_cast<std::uint32_t>(end - begin);
  return {n, extent};
}

// ---------------------------------------------------------------------------------------------
// Modifications

void IncrementalKdTree::build(std::vector<Vec3f> points) {
  const auto finite_end = std::partition(points.begin(), points.end(), isFinite);
  skipped_point_count_ += static_cast<std::size_t>(points.end() - finite_end);
  points.erase(finite_end, points.end());
  scratch_points_ = std::move(points);
  nodes_.clear();
  counts_.clear();
  free_nodes_.clear();
  nodes_.reserve(scratch_points_.size());
  counts_.reserve(scratch_points_.size());
  const Built built = buildBalanced(0, scratch_points_.size());
  root_ = built.root;
  bounds_ = built.extent;
  ++rebuild_count_;
}

// Inserts p below n. The criteria are checked on the way down, with the counts the insertion
// gives, so that only the top-most subtree that breaks one is rebuilt (once, after the insertion)
// and nothing below it is checked. (Only when that rebuild drops deleted nodes are the subtrees
// above it checked again on the way up.)
IncrementalKdTree::Outcome IncrementalKdTree::insertInto(NodeIndex n, const Vec3f& p, bool may_rebuild) {
  pushDown(n);
  Node& node = nodes_[n];
  const std::uint8_t axis = node.axis;
  const bool go_left = p[axis] < node.point[axis];
  if (go_left) {
    node.left_max = std::max(node.left_max, p[axis]);
  } else {
    node.right_min = std::min(node.right_min, p[axis]);
  }
  const NodeIndex child = go_left ? node.left : node.right;
  Counts& counts = counts_[n];
  ++counts.size;
  setValid(n, counts.valid + 1);
  // The sibling's size follows from n's and the child's: the sibling is not touched.
  const std::uint32_t child_size = (child == kNoNode ? 0 : counts_[child].size) + 1;
  bool rebuild_here = may_rebuild && violatesCriteria(n, go_left ? child_size : counts.size - 1 - child_size);
  Outcome below{kNoNode, 1};
  if (child == kNoNode) {
    below.root = newLeaf(p, static_cast<std::uint8_t>((axis + 1) % 3));  // may grow the pool: `node` is stale
  } else {
    below = insertInto(child, p, may_rebuild && !rebuild_here);
  }
  (go_left ? nodes_[n].left : nodes_[n].right) = below.root;
  if (below.size_change != 1) {
    // A rebuild below dropped deleted nodes: n's balance changed and is checked again.
    counts_[n].size = static_cast<std::uint32_t>(counts_[n].size + below.size_change - 1);
    rebuild_here = may_rebuild && violatesCriteria(n);
  }
  if (!rebuild_here) return {n, below.size_change};
  const Outcome rebuilt = replaceByRebuild(n);
  return {rebuilt.root, rebuilt.size_change + below.size_change};
}

void IncrementalKdTree::insertOne(const Vec3f& p) {
  bounds_.lo = bounds_.lo.cwiseMin(p);
  bounds_.hi = bounds_.hi.cwiseMax(p);
  root_ = root_ == kNoNode ? newLeaf(p, 0) : insertInto(root_, p, true).root;
}

void IncrementalKdTree::insert(const std::vector<Vec3f>& points) {
  for (const Vec3f& p : points) {
    if (!isFinite(p)) {
      ++skipped_point_count_;
      continue;
    }
    insertOne(p);
  }
}

void IncrementalKdTree::insertDownsampled(const std::vector<Vec3f>& points, float voxel) {
  if (!(std::isfinite(voxel) && voxel > 0.0f)) {
    throw std::invalid_argument(
        "IncrementalKdTree: the downsampling voxel must be positive and finite, got " +
        std::to_string(voxel));
  }
  for (const Vec3f& p : points) {
    if (!isFinite(p)) {
      ++skipped_point_count_;
      continue;
    }
    const VoxelCell cell(p, voxel);
    voxel_points_.clear();
    collectIn(root_, bounds_, cell, voxel_points_);
    if (voxel_points_.empty()) {
      insertOne(p);
      continue;
    }
    // The new point is offered last and must be strictly better, so an identical point already
    // in the voxel stays.
    const Eigen::Vector3d centre = cell.centre();
    Vec3f best = voxel_points_.front();
    double best_distance = squaredDistanceToCentre(best, centre);
    bool new_point_wins = false;
    for (std::size_t i = 1; i <= voxel_points_.size(); ++i) {
      const bool is_new = i == voxel_points_.size();
      const Vec3f& candidate = is_new ? p : voxel_points_[i];
      const double d = squaredDistanceToCentre(candidate, centre);
      if (d < best_distance || (d == best_distance && lexicographicallyLess(candidate, best))) {
        best = candidate;
        best_distance = d;
        new_point_wins = is_new;
      }
    }
    if (!new_point_wins && voxel_points_.size() == 1) continue;  // the voxel's single point stays
    // Otherwise the voxel is emptied and gets its best point (the new one, or the best of several
    // tree points left by plain insertions).
    deleteRegion(cell);
    insertOne(best);
  }
}

// Deletion, first pass: flags the valid points in the region (whole subtrees at once when their
// cell lies inside it) and updates the counts; returns how many were deleted.
template <typename Region>
std::size_t IncrementalKdTree::markDeleted(NodeIndex n, const Cell& cell, const Region& region) {
  // Decided from the cell alone where possible, without touching the subtree.
  if (n == kNoNode || region.isDisjointFrom(cell.lo, cell.hi)) return 0;
  Node& node = nodes_[n];
  // A subtree without valid points (this includes every tree_deleted one) has nothing to lose.
  if (!node.has_valid) return 0;
  if (region.containsBox(cell.lo, cell.hi)) {
    const std::size_t deleted = counts_[n].valid;
    markTreeDeleted(n);
    return deleted;
  }
  std::size_t deleted = 0;
  if (!node.point_deleted && region.contains(node.point)) {
    node.point_deleted = true;
    deleted = 1;
  }
  deleted += markDeleted(node.left, leftCell(cell, node), region);
  deleted += markDeleted(node.right, rightCell(cell, node), region);
  if (deleted > 0) setValid(n, counts_[n].valid - static_cast<std::uint32_t>(deleted));
  return deleted;
}

// Deletion, second pass over the same region: rebuilds the top-most subtrees that now break a
// criterion. A subtree that passes is checked again after its children were rebuilt, since
// dropping their deleted nodes changes its balance.
template <typename Region>
IncrementalKdTree::Outcome IncrementalKdTree::rebuildViolating(NodeIndex n, const Cell& cell,
                                                               const Region& region) {
  if (n == kNoNode || region.isDisjointFrom(cell.lo, cell.hi)) return {n, 0};
  if (violatesCriteria(n)) return replaceByRebuild(n);
  const Node& node = nodes_[n];
  if (node.tree_deleted) return {n, 0};  // too small to rebuild; its descendants are stale
  const Cell left_cell = leftCell(cell, node);
  const Cell right_cell = rightCell(cell, node);
  const Outcome left = rebuildViolating(node.left, left_cell, region);
  const Outcome right = rebuildViolating(nodes_[n].right, right_cell, region);
  nodes_[n].left = left.root;
  nodes_[n].right = right.root;
  const std::int64_t change = left.size_change + right.size_change;
  if (change == 0) return {n, 0};
  counts_[n].size = static_cast<std::uint32_t>(counts_[n].size + change);
  if (!violatesCriteria(n)) return {n, change};
  const Outcome rebuilt = replaceByRebuild(n);
  return {rebuilt.root, rebuilt.size_change + change};
}

template <typename Region>
std::size_t IncrementalKdTree::deleteRegion(const Region& region) {
  const std::size_t deleted = markDeleted(root_, bounds_, region);
  if (deleted > 0) root_ = rebuildViolating(root_, bounds_, region).root;
  return deleted;
}

std::size_t IncrementalKdTree::deleteBox(const Eigen::AlignedBox3f& box) {
  if (box.min().array().isNaN().any() || box.max().array().isNaN().any() || box.isEmpty()) return 0;
  return deleteRegion(ClosedBox{box.min(), box.max()});
}

std::size_t IncrementalKdTree::deletePoints(const std::vector<Vec3f>& points) {
  std::size_t deleted = 0;
  for (const Vec3f& p : points) {
    if (isFinite(p)) deleted += deleteRegion(ExactPoint{p});
  }
  return deleted;
}

// ---------------------------------------------------------------------------------------------
// Searches

template <typename Region>
void IncrementalKdTree::collectIn(NodeIndex n, const Cell& cell, const Region& region,
                                  std::vector<Vec3f>& out) const {
  if (n == kNoNode || region.isDisjointFrom(cell.lo, cell.hi)) return;
  const Node& node = nodes_[n];
  if (!node.has_valid) return;
  if (!node.point_deleted && region.contains(node.point)) out.push_back(node.point);
  collectIn(node.left, leftCell(cell, node), region, out);
  collectIn(node.right, rightCell(cell, node), region, out);
}

namespace {

float cellDistance(const Vec3f& lo, const Vec3f& hi, const Vec3f& query) {
  return (squaredGap(lo.x(), hi.x(), query.x()) + squaredGap(lo.y(), hi.y(), query.y())) +
         squaredGap(lo.z(), hi.z(), query.z());
}

}  // namespace

// Visits subtree n, whose cell (search.cell) is within the search bound. Children are visited
// nearer first, each only if its cell is still within the bound.
void IncrementalKdTree::searchNearest(NodeIndex n, KnnSearch& search) const {
  const Node& node = nodes_[n];
  if (!node.has_valid) return;
  if (!node.point_deleted) search.offer(node.point);

  // The children's cells differ from this one on the split axis only.
  const int axis = node.axis;
  const float q = search.query[axis];
  const float lo = search.cell.lo[axis];
  const float hi = search.cell.hi[axis];
  const float gap = search.gaps[axis];
  const float left_hi = std::min(hi, node.left_max);
  const float right_lo = std::max(lo, node.right_min);
  const float left_gap = squaredGap(lo, left_hi, q);
  const float right_gap = squaredGap(right_lo, hi, q);
  const float left_distance = node.left == kNoNode ? kInfinity : search.distanceWithGap(axis, left_gap);
  const float right_distance = node.right == kNoNode ? kInfinity : search.distanceWithGap(axis, right_gap);
  // Visits a child with the cell bound it changes (hi for the left child, lo for the right one)
  // set, then restores the cell.
  const auto visit = [&](NodeIndex child, float distance, float& cell_bound, float child_bound,
                         float child_gap) {
    if (child == kNoNode || distance > search.bound) return;
    const float saved_bound = cell_bound;
    cell_bound = child_bound;
    search.gaps[axis] = child_gap;
    searchNearest(child, search);
    cell_bound = saved_bound;
    search.gaps[axis] = gap;
  };
  if (left_distance <= right_distance) {
    visit(node.left, left_distance, search.cell.hi[axis], left_hi, left_gap);
    visit(node.right, right_distance, search.cell.lo[axis], right_lo, right_gap);
  } else {
    visit(node.right, right_distance, search.cell.lo[axis], right_lo, right_gap);
    visit(node.left, left_distance, search.cell.hi[axis], left_hi, left_gap);
  }
}

void IncrementalKdTree::nearest(const Vec3f& query, int k, std::vector<Vec3f>& points,
                                std::vector<float>& squared_distances, float max_distance) const {
  if (k < 0) throw std::invalid_argument("IncrementalKdTree: k must be >= 0, got " + std::to_string(k));
  requireNonNegative(max_distance, "max_distance");
  points.clear();
  squared_distances.clear();
  if (k == 0 || !isFinite(query) || size() == 0) return;
  points.resize(static_cast<std::size_t>(k));
  squared_distances.resize(static_cast<std::size_t>(k));
  KnnSearch search{query, k, max_distance * max_distance, points.data(), squared_distances.data()};
  search.cell = bounds_;
  for (int axis = 0; axis < 3; ++axis)
    search.gaps[axis] = squaredGap(bounds_.lo[axis], bounds_.hi[axis], query[axis]);
  if (search.distanceWithGap(0, search.gaps[0]) <= search.bound) searchNearest(root_, search);
  points.resize(static_cast<std::size_t>(search.count));
  squared_distances.resize(static_cast<std::size_t>(search.count));
}

void IncrementalKdTree::searchRadius(NodeIndex n, const Cell& cell, const Vec3f& query, float squared_radius,
                                     std::vector<Vec3f>& out) const {
  if (n == kNoNode || cellDistance(cell.lo, cell.hi, query) > squared_radius) return;
  const Node& node = nodes_[n];
  if (!node.has_valid) return;
  if (!node.point_deleted && squaredDistance(node.point, query) <= squared_radius) out.push_back(node.point);
  searchRadius(node.left, leftCell(cell, node), query, squared_radius, out);
  searchRadius(node.right, rightCell(cell, node), query, squared_radius, out);
}

void IncrementalKdTree::radiusSearch(const Vec3f& query, float radius, std::vector<Vec3f>& points) const {
  requireNonNegative(radius, "radius");
  points.clear();
  if (!isFinite(query)) return;
  searchRadius(root_, bounds_, query, radius * radius, points);
  std::sort(points.begin(), points.end(), [&query](const Vec3f& a, const Vec3f& b) {
    return nearerThan(squaredDistance(a, query), a, squaredDistance(b, query), b);
  });
}

// ---------------------------------------------------------------------------------------------
// Inspection

std::size_t IncrementalKdTree::size() const { return root_ == kNoNode ? 0 : counts_[root_].valid; }

std::size_t IncrementalKdTree::nodeCount() const { return root_ == kNoNode ? 0 : counts_[root_].size; }

int IncrementalKdTree::heightOf(NodeIndex n) const {
  if (n == kNoNode) return 0;
  return 1 + std::max(heightOf(nodes_[n].left), heightOf(nodes_[n].right));
}

int IncrementalKdTree::height() const { return heightOf(root_); }

IncrementalKdTree::Counts IncrementalKdTree::validateSubtree(NodeIndex n, const Cell& cell,
                                                             bool under_tree_deleted,
                                                             std::vector<bool>& seen) const {
  const auto fail = [n](const std::string& what) {
    throw std::logic_error("IncrementalKdTree::validate: node " + std::to_string(n) + ": " + what);
  };
  if (n < 0 || static_cast<std::size_t>(n) >= nodes_.size()) fail("index outside the pool");
  if (seen[static_cast<std::size_t>(n)]) fail("reached twice, or also in the free list");
  seen[static_cast<std::size_t>(n)] = true;
  const Node& node = nodes_[n];
  const Counts& counts = counts_[n];
  // Below a tree_deleted node, flags and valid counts are stale by design (lazy deletion).
  const bool live = !under_tree_deleted;
  if (live && node.tree_deleted && (counts.valid != 0 || node.has_valid || !node.point_deleted)) {
    fail("flagged tree_deleted but not marked empty");
  }
  const bool point_valid = live && !node.point_deleted && !node.tree_deleted;
  if (point_valid &&
      !((cell.lo.array() <= node.point.array()).all() && (node.point.array() <= cell.hi.array()).all())) {
    fail("point outside its cell");
  }
  const bool below_deleted = under_tree_deleted || node.tree_deleted;
  Counts below{0, 0};
  if (node.left != kNoNode) {
    const Counts left = validateSubtree(node.left, leftCell(cell, node), below_deleted, seen);
    below.size += left.size;
    below.valid += left.valid;
  }
  if (node.right != kNoNode) {
    const Counts right = validateSubtree(node.right, rightCell(cell, node), below_deleted, seen);
    below.size += right.size;
    below.valid += right.valid;
  }
  if (counts.size != 1 + below.size)
    fail("size " + std::to_string(counts.size) + ", counted " + std::to_string(1 + below.size));
  if (live && !node.tree_deleted) {
    const std::uint32_t valid = (point_valid ? 1u : 0u) + below.valid;
    if (counts.valid != valid)
      fail("valid " + std::to_string(counts.valid) + ", counted " + std::to_string(valid));
    if (node.has_valid != (valid > 0)) fail("has_valid disagrees with the count");
  }
  if (live && violatesCriteria(n)) fail("breaks a rebuild criterion");
  return {counts.size, live ? counts.valid : 0u};
}

void IncrementalKdTree::validate() const {
  if (counts_.size() != nodes_.size())
    throw std::logic_error("IncrementalKdTree::validate: pool arrays differ in size");
  std::vector<bool> seen(nodes_.size(), false);
  for (const NodeIndex f : free_nodes_) {
    if (f < 0 || static_cast<std::size_t>(f) >= nodes_.size() || seen[static_cast<std::size_t>(f)]) {
      throw std::logic_error("IncrementalKdTree::validate: bad free list entry " + std::to_string(f));
    }
    seen[static_cast<std::size_t>(f)] = true;
  }
  if (root_ != kNoNode) validateSubtree(root_, bounds_, false, seen);
  if (nodeCount() + free_nodes_.size() != nodes_.size()) {
    throw std::logic_error(
        "IncrementalKdTree::validate: " + std::to_string(nodes_.size() - nodeCount() - free_nodes_.size()) +
        " nodes neither in the tree nor free");
  }
}

void IncrementalKdTree::collectValid(NodeIndex n, std::vector<Vec3f>& out) const {
  if (n == kNoNode || !nodes_[n].has_valid) return;
  const Node& node = nodes_[n];
  collectValid(node.left, out);
  if (!node.point_deleted) out.push_back(node.point);
  collectValid(node.right, out);
}

void IncrementalKdTree::collectPoints(std::vector<Vec3f>& out) const {
  out.clear();
  out.reserve(size());
  collectValid(root_, out);
}

}  // namespace slopenav::kdtree
