#include "slopenav/kdtree/incremental_kdtree.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace slopenav::kdtree {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr double kMaxBalanceAlpha = 0.95;
constexpr int kMaxMinRebuildSize = 4096;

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

// Sorts `count` node indices of a pool of `pool_size` nodes ascending. A rebuild sorts every slot
// of its subtree; for the large ones (tens of thousands) a stable two-pass radix sort on 11-bit
// digits, through `buffer`, is several times cheaper than a comparison sort. Pools of more than
// 2^22 nodes, and short ranges, use std::sort.
void sortSlots(std::int32_t* slots, std::size_t count, std::size_t pool_size,
               std::vector<std::int32_t>& buffer) {
  constexpr int kDigitBits = 11;
  constexpr std::size_t kDigits = std::size_t{1} << kDigitBits;
  constexpr std::size_t kRadixMinCount = 512;
  if (count < kRadixMinCount || pool_size > (std::size_t{1} << (2 * kDigitBits))) {
    std::sort(slots, slots + count);
    return;
  }
  if (buffer.size() < count) buffer.resize(count);
  std::int32_t* from = slots;
  std::int32_t* to = buffer.data();
  for (int shift = 0; shift < 2 * kDigitBits; shift += kDigitBits) {
    std::array<std::uint32_t, kDigits> start{};
    for (std::size_t i = 0; i < count; ++i)
      ++start[(static_cast<std::uint32_t>(from[i]) >> shift) & (kDigits - 1)];
    std::uint32_t sum = 0;
    for (std::uint32_t& s : start) sum += std::exchange(s, sum);
    for (std::size_t i = 0; i < count; ++i)
      to[start[(static_cast<std::uint32_t>(from[i]) >> shift) & (kDigits - 1)]++] = from[i];
    std::swap(from, to);
  }
  // Two passes: the sorted slots are back in `slots`.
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
// vectors. `bound` is the squared distance a subtree must not exceed to hold a candidate (a tie
// may still enter: pruning is strict).
struct IncrementalKdTree::KnnSearch {
  Vec3f query;
  int k;
  float bound;
  Vec3f* points;
  float* squared_distances;
  int count = 0;

  void offer(const Vec3f& p) {
    const float d = squaredDistance(p, query);
    if (d <= bound) insert(p, d);
  }

  void insert(const Vec3f& p, float d) {
    if (count == k && !nearerThan(d, p, squared_distances[k - 1], points[k - 1])) return;
    int i = count == k ? k - 1 : count++;
    // Past the farther candidates, then past those as far but with larger coordinates.
    while (i > 0 && squared_distances[i - 1] > d) {
      points[i] = points[i - 1];
      squared_distances[i] = squared_distances[i - 1];
      --i;
    }
    while (i > 0 && squared_distances[i - 1] == d && lexicographicallyLess(p, points[i - 1])) {
      points[i] = points[i - 1];
      squared_distances[i] = squared_distances[i - 1];
      --i;
    }
    points[i] = p;
    squared_distances[i] = d;
    if (count == k) bound = squared_distances[k - 1];
  }
};

// A radius search: every point within the fixed bound, unsorted.
struct IncrementalKdTree::RadiusSearch {
  Vec3f query;
  float bound;
  std::vector<Vec3f>* out;

  void offer(const Vec3f& p) {
    if (squaredDistance(p, query) <= bound) out->push_back(p);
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

bool IncrementalKdTree::violatesCriteria(const Counts& counts, std::uint32_t left_size) const {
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
  return violatesCriteria(counts_[n], left == kNoNode ? 0 : counts_[left].size);
}

// Rebuilds subtree n as a balanced tree of its valid points. The new nodes take the subtree's
// own slots, lowest first in build (depth-first) order, so that the new subtree lies compactly
// in memory in the order a search walks it; the slots of dropped deleted nodes are freed. The
// whole tree restarts the pool instead: it then lies contiguously.
IncrementalKdTree::Outcome IncrementalKdTree::replaceByRebuild(NodeIndex n) {
  const std::uint32_t old_size = counts_[n].size;
  const std::uint32_t kept = counts_[n].valid;  // exact: only live subtrees are rebuilt
  const std::uint8_t old_axis = nodes_[n].axis;
  if (scratch_points_.size() < kept) scratch_points_.resize(kept);
  if (scratch_slots_.size() < old_size) scratch_slots_.resize(old_size);
  Gathering gathering{scratch_points_.data(),
                      scratch_slots_.data(),
                      {Vec3f::Constant(kInfinity), Vec3f::Constant(-kInfinity)}};
  gather(n, false, gathering);
  ++rebuild_count_;
  NodeIndex* const slots = scratch_slots_.data();
  if (n == root_) {
    // The whole tree: restart the pool, so that the new tree lies contiguously, in build order.
    nodes_.resize(kept);
    counts_.resize(kept);
    free_nodes_.clear();
    std::iota(slots, slots + kept, NodeIndex{0});
  } else {
    sortSlots(slots, old_size, nodes_.size(), slot_sort_buffer_);
    free_nodes_.insert(free_nodes_.end(), slots + kept, slots + old_size);
  }
  next_slot_ = 0;
  Cell extent;
  const NodeIndex root = buildBalanced(scratch_points_.data(), kept, gathering.cell, extent, old_axis);
  if (n == root_) bounds_ = extent;
  return {root, static_cast<std::int64_t>(kept) - static_cast<std::int64_t>(old_size)};
}

// Collects subtree n's slots (all of them) and valid points (below a tree_deleted node there are
// none, whatever the stale flags there say), depth-first, and the bounding box of the points.
void IncrementalKdTree::gather(NodeIndex n, bool deleted, Gathering& gathering) const {
  const Node& node = nodes_[n];
  *gathering.slots++ = n;
  deleted = deleted || !node.has_valid || node.tree_deleted;
  if (!deleted && !node.point_deleted) {
    *gathering.points++ = BuildPoint::of(node.point);
    gathering.cell.lo = gathering.cell.lo.cwiseMin(node.point);
    gathering.cell.hi = gathering.cell.hi.cwiseMax(node.point);
  }
  if (node.left != kNoNode) gather(node.left, deleted, gathering);
  if (node.right != kNoNode) gather(node.right, deleted, gathering);
}

namespace {

// Puts the median of [first, first + count) along `axis` at first + count / 2, the smaller ones
// before it and the larger ones after it (count >= 2). The axis is a constant of each instance.
//
// A quickselect whose partition has no data-dependent branch: every element is swapped with the
// boundary and the boundary advances by the comparison's result (a branch on it would be
// mispredicted half the time on a kd-tree's points). The pivot is the median of the first, middle
// and last elements (of three such medians on long ranges). Equal keys all go right, so many
// equal keys make little progress per pass: past a budget of passes the rest is left to
// std::nth_element (introselect, O(n) worst case). Three elements or fewer are sorted directly.
template <int axis, typename BuildPoint>
void selectMedianOn(BuildPoint* first, std::uint32_t count) {
  const auto less = [](const BuildPoint& a, const BuildPoint& b) { return a.c[axis] < b.c[axis]; };
  BuildPoint* lo = first;
  BuildPoint* hi = first + count;
  BuildPoint* const nth = first + count / 2;
  constexpr std::ptrdiff_t kNintherRange = 128;
  int passes_left = 2 * static_cast<int>(std::bit_width(count)) + 4;
  while (hi - lo > 3) {
    if (passes_left-- == 0) {
      std::nth_element(lo, nth, hi, less);
      return;
    }
    BuildPoint* const mid = lo + (hi - lo) / 2;
    BuildPoint* const last = hi - 1;
    // Puts the median of a, b, c at c.
    const auto median_to = [&less](BuildPoint* a, BuildPoint* b, BuildPoint* c) {
      if (less(*b, *a)) std::swap(*a, *b);
      if (less(*c, *a)) std::swap(*c, *a);
      if (less(*b, *c)) std::swap(*b, *c);
    };
    if (hi - lo > kNintherRange) {
      // A long range: the median of three medians of three, a pivot nearer the true median, so
      // fewer passes over the range.
      const std::ptrdiff_t eighth = (hi - lo) / 8;
      median_to(lo + 1, lo + 2, lo);
      median_to(mid - eighth, mid + eighth, mid);
      median_to(last - 2, last - 1, last);
    }
    median_to(lo, mid, last);  // the pivot is now last
    const float pivot = last->c[axis];
    BuildPoint* boundary = lo;  // [lo, boundary) < pivot <= [boundary, p)
    for (BuildPoint* p = lo; p < last; ++p) {
      const BuildPoint moved = *p;
      *p = *boundary;
      *boundary = moved;
      boundary += moved.c[axis] < pivot ? 1 : 0;
    }
    std::swap(*boundary, *last);
    if (boundary == nth) return;
    if (boundary < nth) {
      lo = boundary + 1;
    } else {
      hi = boundary;
    }
  }
  if (hi - lo >= 2 && less(lo[1], lo[0])) std::swap(lo[0], lo[1]);
  if (hi - lo == 3) {
    if (less(lo[2], lo[1])) std::swap(lo[1], lo[2]);
    if (less(lo[1], lo[0])) std::swap(lo[0], lo[1]);
  }
}

template <typename BuildPoint>
void selectMedian(BuildPoint* first, std::uint32_t count, int axis) {
  switch (axis) {
    case 0:
      selectMedianOn<0>(first, count);
      break;
    case 1:
      selectMedianOn<1>(first, count);
      break;
    default:
      selectMedianOn<2>(first, count);
      break;
  }
}

}  // namespace

// Builds a balanced subtree of points[0, count) in the slots scratch_slots_[next_slot_, ...),
// depth-first; returns its root (kNoNode if empty) and the exact bounding box of its points in
// `extent` (empty: lo +inf, hi -inf), computed bottom-up. Each node splits its range at the median
// along the axis where `cell` (a box known to hold the range: the caller's, narrowed at each level
// to the median on the split axis) is widest, which needs no pass over the points; a single point
// becomes a leaf splitting on `leaf_axis` (for later insertions). The children's exact extents
// give the node's left_max and right_min.
IncrementalKdTree::NodeIndex IncrementalKdTree::buildBalanced(BuildPoint* points, std::uint32_t count,
                                                              const Cell& cell, Cell& extent,
                                                              std::uint8_t leaf_axis) {
  if (count == 0) {
    extent = {Vec3f::Constant(kInfinity), Vec3f::Constant(-kInfinity)};
    return kNoNode;
  }
  const NodeIndex n = scratch_slots_[next_slot_++];
  counts_[n] = {count, count};
  Node& node = nodes_[n];  // the pool does not grow during a build: stays valid
  node.point_deleted = false;
  node.tree_deleted = false;
  node.has_valid = true;
  if (count == 1) {
    node.point = points[0].point();
    node.axis = leaf_axis;
    node.left = kNoNode;
    node.right = kNoNode;
    node.left_max = -kInfinity;
    node.right_min = kInfinity;
    extent = {node.point, node.point};
    return n;
  }
  int axis = 0;
  (cell.hi - cell.lo).maxCoeff(&axis);
  const std::uint32_t mid = count / 2;
  selectMedian(points, count, axis);
  const Vec3f median = points[mid].point();
  node.point = median;
  node.axis = static_cast<std::uint8_t>(axis);
  const auto child_axis = static_cast<std::uint8_t>((axis + 1) % 3);
  Cell child_cell = cell;
  child_cell.hi[axis] = median[axis];
  Cell left_extent;
  node.left = buildBalanced(points, mid, child_cell, left_extent, child_axis);
  child_cell.hi[axis] = cell.hi[axis];
  child_cell.lo[axis] = median[axis];
  Cell right_extent;
  node.right = buildBalanced(points + mid + 1, count - mid - 1, child_cell, right_extent, child_axis);
  node.left_max = left_extent.hi[axis];
  node.right_min = right_extent.lo[axis];
  extent.lo = median.cwiseMin(left_extent.lo).cwiseMin(right_extent.lo);
  extent.hi = median.cwiseMax(left_extent.hi).cwiseMax(right_extent.hi);
  return n;
}

// ---------------------------------------------------------------------------------------------
// Modifications

void IncrementalKdTree::build(const std::vector<Vec3f>& points) {
  scratch_points_.clear();
  Cell cell{Vec3f::Constant(kInfinity), Vec3f::Constant(-kInfinity)};
  for (const Vec3f& p : points) {
    if (!isFinite(p)) {
      ++skipped_point_count_;
      continue;
    }
    scratch_points_.push_back(BuildPoint::of(p));
    cell.lo = cell.lo.cwiseMin(p);
    cell.hi = cell.hi.cwiseMax(p);
  }
  const auto count = static_cast<std::uint32_t>(scratch_points_.size());
  nodes_.resize(count);
  counts_.resize(count);
  free_nodes_.clear();
  if (scratch_slots_.size() < count) scratch_slots_.resize(count);
  std::iota(scratch_slots_.begin(), scratch_slots_.begin() + count, NodeIndex{0});
  next_slot_ = 0;
  root_ = buildBalanced(scratch_points_.data(), count, cell, bounds_, 0);
  ++rebuild_count_;
}

void IncrementalKdTree::relink(NodeIndex parent, NodeIndex old_child, NodeIndex new_child) {
  if (parent == kNoNode) {
    root_ = new_child;
  } else if (nodes_[parent].left == old_child) {
    nodes_[parent].left = new_child;
  } else {
    nodes_[parent].right = new_child;
  }
}

// Inserts p down the split comparisons to an empty child. The criteria are checked on the way
// down with the counts the insertion gives (the sibling's size follows from the node's and the
// child's, so the sibling is not touched); only the top-most subtree on the path that breaks one
// is rebuilt, once, after the insertion, and nothing below it is checked. Only when that rebuild
// drops deleted nodes are the nodes above it checked again, bottom-up, since their balance changed.
void IncrementalKdTree::insertOne(const Vec3f& p) {
  bounds_.lo = bounds_.lo.cwiseMin(p);
  bounds_.hi = bounds_.hi.cwiseMax(p);
  if (root_ == kNoNode) {
    root_ = newLeaf(p, 0);
    return;
  }
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::size_t violating = kNone;  // depth of the top-most node breaking a criterion
  path_.clear();
  NodeIndex n = root_;
  for (;;) {
    pushDown(n);
    Node& node = nodes_[n];
    Counts& counts = counts_[n];
    ++counts.size;
    ++counts.valid;
    node.has_valid = true;
    const std::uint8_t axis = node.axis;
    const bool go_left = p[axis] < node.point[axis];
    NodeIndex child;
    if (go_left) {
      node.left_max = std::max(node.left_max, p[axis]);
      child = node.left;
    } else {
      node.right_min = std::min(node.right_min, p[axis]);
      child = node.right;
    }
    if (violating == kNone) {
      const std::uint32_t child_size = (child == kNoNode ? 0 : counts_[child].size) + 1;
      if (violatesCriteria(counts, go_left ? child_size : counts.size - 1 - child_size))
        violating = path_.size();
    }
    path_.push_back(n);
    if (child == kNoNode) {
      const NodeIndex leaf = newLeaf(p, static_cast<std::uint8_t>((axis + 1) % 3));  // may grow the pool
      (go_left ? nodes_[n].left : nodes_[n].right) = leaf;
      break;
    }
    n = child;
  }
  if (violating == kNone) return;
  std::int64_t change = 0;
  for (std::size_t depth = violating + 1; depth-- > 0;) {
    const NodeIndex a = path_[depth];
    if (depth < violating) {
      if (change == 0) return;
      counts_[a].size = static_cast<std::uint32_t>(counts_[a].size + change);
      if (!violatesCriteria(a)) continue;
    }
    const Outcome rebuilt = replaceByRebuild(a);
    relink(depth == 0 ? kNoNode : path_[depth - 1], a, rebuilt.root);
    change += rebuilt.size_change;
  }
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

// Deletion, second pass over the same region: finds the top-most subtrees that now break a
// criterion, without rebuilding anything yet; returns subtree n's node count once they are
// rebuilt. A subtree that passes is checked again with the counts its children will have once
// their planned rebuilds dropped their deleted nodes, since that changes its balance; if it then
// breaks a criterion it is rebuilt itself, in place of its descendants' planned rebuilds (a
// subtree rebuilt first and then again inside its parent's rebuild would be wasted work).
template <typename Region>
std::uint32_t IncrementalKdTree::planRebuilds(NodeIndex n, NodeIndex parent, const Cell& cell,
                                              const Region& region) {
  if (n == kNoNode) return 0;
  const Counts counts = counts_[n];
  if (region.isDisjointFrom(cell.lo, cell.hi)) return counts.size;
  if (violatesCriteria(n)) {
    planned_rebuilds_.push_back({n, parent});
    return counts.valid;
  }
  const Node& node = nodes_[n];               // nothing is modified while planning: stays valid
  if (node.tree_deleted) return counts.size;  // too small to rebuild; its descendants are stale
  const std::size_t first_below = planned_rebuilds_.size();
  const std::uint32_t left = planRebuilds(node.left, n, leftCell(cell, node), region);
  const std::uint32_t right = planRebuilds(node.right, n, rightCell(cell, node), region);
  const Counts after{1 + left + right, counts.valid};
  if (after.size == counts.size) return counts.size;
  if (violatesCriteria(after, left)) {
    // Its own counts are still those of the nodes it holds, which is what the rebuild gathers.
    planned_rebuilds_.resize(first_below);
    planned_rebuilds_.push_back({n, parent});
    return counts.valid;
  }
  counts_[n].size = after.size;
  return after.size;
}

template <typename Region>
std::size_t IncrementalKdTree::deleteRegion(const Region& region) {
  const std::size_t deleted = markDeleted(root_, bounds_, region);
  if (deleted == 0) return 0;
  planned_rebuilds_.clear();
  planRebuilds(root_, kNoNode, bounds_, region);
  // The planned subtrees are disjoint and none holds another's parent: each rebuild
  // touches its own slots only (the whole tree, when planned, is the only one).
  for (const PlannedRebuild& planned : planned_rebuilds_) {
    relink(planned.parent, planned.node, replaceByRebuild(planned.node).root);
  }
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

// A lower bound of the computed squared distance from the query to any point of a cell: per axis
// the gap between the query and the cell (0 inside) and its square, and their sum in the order of
// squaredDistance. For a point p of the cell, the computed |p - q| on each axis is never smaller
// than the computed gap (float subtraction is monotonic), and so neither are the squares and
// their sum (the same operations in the same order): pruning on the bound is exact.
struct IncrementalKdTree::CellBound {
  float gaps[3];
  float squares[3];
  float distance;

  static CellBound of(const Cell& cell, const Vec3f& query) {
    CellBound bound;
    for (int axis = 0; axis < 3; ++axis) {
      bound.gaps[axis] = std::max(std::max(cell.lo[axis] - query[axis], query[axis] - cell.hi[axis]), 0.0f);
      bound.squares[axis] = bound.gaps[axis] * bound.gaps[axis];
    }
    bound.distance = (bound.squares[0] + bound.squares[1]) + bound.squares[2];
    return bound;
  }
  // The distance with the square on `axis` replaced.
  float distanceWith(int axis, float square) const {
    const float s0 = axis == 0 ? square : squares[0];
    const float s1 = axis == 1 ? square : squares[1];
    const float s2 = axis == 2 ? square : squares[2];
    return (s0 + s1) + s2;
  }
  void set(int axis, float gap, float square, float new_distance) {
    gaps[axis] = gap;
    squares[axis] = square;
    distance = new_distance;
  }
};

// Visits subtree `start`, whose cell bound is within the search bound, depth-first and nearer
// child first, each child only if its cell is still within the bound. Iterative: a farther child
// within the bound waits on a small stack with its cell bound while the nearer one is visited
// (when the stack is full, the nearer child is searched by a recursive call instead).
//
// It starts with a descent along the nearer children to a leaf, stacking every farther child, and
// offers the points of that path bottom-up: the nearest first, so that a k-nearest search fills
// up with good candidates instead of taking in the far points near the root and pushing them out
// again. From then on each node's point is offered when the node is visited.
//
// A child's cell differs from its parent's on the split axis only, by the child's extent there:
// its gap on that axis is max(parent gap, q - left_max) on the left and max(parent gap,
// right_min - q) on the right (a max of lower bounds of the computed |p - q|), so no cell is
// stored, and the child with the smaller gap is the nearer one.
template <typename Search>
void IncrementalKdTree::searchFrom(NodeIndex start, const CellBound& start_bound, Search& search) const {
  struct Pending {
    NodeIndex node;
    NodeIndex parent;  // during the first descent, whose point is still to be offered
    CellBound bound;
  };
  constexpr int kStackSize = 64;
  Pending stack[kStackSize];
  int top = 0;
  NodeIndex n = start;
  CellBound cell = start_bound;

  // The children of node n that a search visits, nearer first (kNoNode: none): the nearer one if
  // within the search bound, the farther one if within `far_limit`.
  struct Children {
    NodeIndex near = kNoNode;
    NodeIndex far = kNoNode;
    int axis = 0;
    float near_gap, near_square, near_distance;
    float far_gap, far_square, far_distance;
  };
  const auto children = [&](const Node& node, float far_limit) {
    Children c;
    c.axis = node.axis;
    const float q = search.query[c.axis];
    const float left_gap = std::max(cell.gaps[c.axis], q - node.left_max);
    const float right_gap = std::max(cell.gaps[c.axis], node.right_min - q);
    const bool left_first = left_gap <= right_gap;
    c.near_gap = left_first ? left_gap : right_gap;
    c.far_gap = left_first ? right_gap : left_gap;
    c.near_square = c.near_gap * c.near_gap;
    c.far_square = c.far_gap * c.far_gap;
    c.near_distance = cell.distanceWith(c.axis, c.near_square);
    c.far_distance = cell.distanceWith(c.axis, c.far_square);
    const NodeIndex near = left_first ? node.left : node.right;
    const NodeIndex far = left_first ? node.right : node.left;
    // The nearer child is read right away; the farther one, if visited at all, only after the
    // nearer subtree: its load starts now, so that it is in the cache by then (in a tree far
    // larger than the cache, most visited nodes would otherwise be a miss each).
    if (far != kNoNode) __builtin_prefetch(&nodes_[far]);
    if (c.near_distance <= search.bound) c.near = near;
    if (c.far_distance <= far_limit) c.far = far;
    return c;
  };
  const auto push_far = [&](const Children& c, NodeIndex parent) {
    Pending& pending = stack[top++];
    pending.node = c.far;
    pending.parent = parent;
    pending.bound = cell;
    pending.bound.set(c.axis, c.far_gap, c.far_square, c.far_distance);
  };

  // The first descent. It stops early on a full stack, leaving n to the rest of the search.
  bool n_visited = true;
  for (;;) {
    if (top == kStackSize) {
      n_visited = false;
      break;
    }
    const Node& node = nodes_[n];
    if (!node.has_valid) break;
    if (node.isLeaf()) {
      if (!node.point_deleted) search.offer(node.point);
      break;
    }
    const Children c = children(node, kInfinity);
    if (c.near == kNoNode && c.far == kNoNode) {
      if (!node.point_deleted) search.offer(node.point);
      break;
    }
    push_far(c, n);
    if (c.near == kNoNode) break;
    cell.set(c.axis, c.near_gap, c.near_square, c.near_distance);
    n = c.near;
  }
  for (int i = top; i-- > 0;) {
    const Node& parent = nodes_[stack[i].parent];
    if (!parent.point_deleted) search.offer(parent.point);
  }

  // The rest, from the waiting children (and from n if the first descent left it).
  const auto next_pending = [&]() {
    while (top > 0) {
      const Pending& pending = stack[--top];
      if (pending.node != kNoNode && pending.bound.distance <= search.bound) {
        n = pending.node;
        cell = pending.bound;
        return true;
      }
    }
    return false;
  };
  if (n_visited && !next_pending()) return;
  for (;;) {
    const Node& node = nodes_[n];
    if (node.has_valid) {
      if (!node.point_deleted) search.offer(node.point);
      if (node.isLeaf()) {
        if (next_pending()) continue;
        return;
      }
      const Children c = children(node, search.bound);
      if (c.near != kNoNode) {
        if (c.far != kNoNode) {
          if (top < kStackSize) {
            push_far(c, kNoNode);
          } else {
            CellBound near_cell = cell;
            near_cell.set(c.axis, c.near_gap, c.near_square, c.near_distance);
            searchFrom(c.near, near_cell, search);
            if (c.far_distance <= search.bound) {
              cell.set(c.axis, c.far_gap, c.far_square, c.far_distance);
              n = c.far;
              continue;
            }
            if (next_pending()) continue;
            return;
          }
        }
        cell.set(c.axis, c.near_gap, c.near_square, c.near_distance);
        n = c.near;
        continue;
      }
      if (c.far != kNoNode) {
        cell.set(c.axis, c.far_gap, c.far_square, c.far_distance);
        n = c.far;
        continue;
      }
    }
    if (!next_pending()) return;
  }
}

template <typename Search>
void IncrementalKdTree::search(Search& search) const {
  if (root_ == kNoNode) return;
  const CellBound bound = CellBound::of(bounds_, search.query);
  if (bound.distance <= search.bound) searchFrom(root_, bound, search);
}

void IncrementalKdTree::nearest(const Vec3f& query, int k, std::vector<Vec3f>& points,
                                std::vector<float>& squared_distances, float max_distance) const {
  if (k < 0) throw std::invalid_argument("IncrementalKdTree: k must be >= 0, got " + std::to_string(k));
  requireNonNegative(max_distance, "max_distance");
  points.clear();
  squared_distances.clear();
  if (k == 0 || !isFinite(query) || size() == 0) return;
  const auto slots = static_cast<std::size_t>(std::min<std::size_t>(static_cast<std::size_t>(k), size()));
  points.resize(slots);
  squared_distances.resize(slots);
  KnnSearch knn{query, static_cast<int>(slots), max_distance * max_distance, points.data(),
                squared_distances.data()};
  search(knn);
  points.resize(static_cast<std::size_t>(knn.count));
  squared_distances.resize(static_cast<std::size_t>(knn.count));
}

void IncrementalKdTree::radiusSearch(const Vec3f& query, float radius, std::vector<Vec3f>& points) const {
  requireNonNegative(radius, "radius");
  points.clear();
  if (!isFinite(query)) return;
  RadiusSearch radius_search{query, radius * radius, &points};
  search(radius_search);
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
