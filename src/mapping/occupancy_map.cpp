#include "slopenav/mapping/occupancy_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>

#include "prefetch.hpp"
#include "segment_clip.hpp"
#include "slopenav/common/stopwatch.hpp"
#include "slopenav/common/trajectory_cursor.hpp"
#include "slopenav/common/voxel_traversal.hpp"

namespace slopenav::mapping {

namespace {

const MapConfig& validated(const MapConfig& config) {
  if (auto v = config.check()) throw std::invalid_argument("map configuration: " + v->key + ": " + v->what);
  return config;
}

bool withinSaneRange(const Vec3& p) {
  return p.allFinite() && p.cwiseAbs().maxCoeff() <= OccupancyMap::kMaxCoordinate;
}

FrameRejection checkTrajectory(const std::vector<StampedPose>& trajectory) {
  if (trajectory.empty()) return FrameRejection::EmptyTrajectory;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const Pose& pose = trajectory[i].pose;
    if (!pose.position.allFinite() || !pose.orientation.coeffs().allFinite() ||
        std::fabs(pose.orientation.norm() - 1.0) > 1e-3) {
      return FrameRejection::InvalidPose;
    }
    if (!withinSaneRange(pose.position)) return FrameRejection::AbsurdTrajectory;
    if (i > 0 && trajectory[i].stamp < trajectory[i - 1].stamp) return FrameRejection::UnsortedTrajectory;
  }
  return FrameRejection::None;
}

// The items [begin, end) of n that member k of a team of `members` takes.
std::pair<std::size_t, std::size_t> shareOf(std::size_t n, int k, int members) {
  const auto m = static_cast<std::size_t>(members);
  const auto i = static_cast<std::size_t>(k);
  return {n * i / m, n * (i + 1) / m};
}

// Adds the counts of a part of the frame's work (not its stamp, rejection or times).
void addCounts(FrameStats& total, const FrameStats& part) {
  static constexpr std::size_t FrameStats::*kCounts[] = {
      &FrameStats::points_used,        &FrameStats::points_beyond_range, &FrameStats::points_outside_window,
      &FrameStats::skipped_non_finite, &FrameStats::skipped_absurd,      &FrameStats::skipped_too_close,
      &FrameStats::infinite_points,    &FrameStats::blind_points,        &FrameStats::invalid_bad_line,
      &FrameStats::cells_traversed,    &FrameStats::bricks_passed_over,  &FrameStats::cells_updated,
      &FrameStats::cells_hit};
  for (const auto count : kCounts) total.*count += part.*count;
}

// Walks the segment [a, b] brick by brick (bricks of `brick_size`): passes over the bricks
// `pass_over` accepts and calls walk_run(from, to) on the stretch of the segment through each run
// of other bricks. Returns the number of bricks passed over. Where a brick boundary cannot be
// located (the segment grazes an edge) the stretch is extended, which only adds cells the segment
// crosses anyway.
template <typename PassOver, typename WalkRun>
std::uint64_t walkBrickRuns(const Vec3& a, const Vec3& b, double brick_size, PassOver&& pass_over,
                            WalkRun&& walk_run) {
  const Vec3 d = b - a;
  // Where the segment enters and leaves a brick (slab method with the inverse direction; an axis
  // the segment does not move along never bounds it).
  Vec3 inverse;
  for (int axis = 0; axis < 3; ++axis) inverse[axis] = d[axis] != 0.0 ? 1.0 / d[axis] : 0.0;
  auto enterAndLeave = [&](const Vec3i& brick, double& t_in, double& t_out) {
    t_in = 0.0;
    t_out = 1.0;
    for (int axis = 0; axis < 3; ++axis) {
      if (d[axis] == 0.0) continue;
      const double t_lo = (brick[axis] * brick_size - a[axis]) * inverse[axis];
      const double t_hi = ((brick[axis] + 1) * brick_size - a[axis]) * inverse[axis];
      t_in = std::max(t_in, std::min(t_lo, t_hi));
      t_out = std::min(t_out, std::max(t_lo, t_hi));
    }
  };
  // Most bricks are passed over or extend a run, so that is all the visitor of the brick walk
  // does; starting and ending a run are the rare cases.
  bool in_run = false;
  std::uint64_t passed_over = 0;
  Vec3 run_start = a;
  Vec3i last_in_run = Vec3i::Zero();
  auto startRun = [&](const Vec3i& brick) {
    in_run = true;
    double t_in, t_out;
    enterAndLeave(brick, t_in, t_out);
    // The bricks before a run are all passed over: with none yet, the run starts the segment.
    run_start = passed_over == 0 || t_in > t_out ? a : a + t_in * d;
  };
  auto endRun = [&] {
    in_run = false;
    double t_in, t_out;
    enterAndLeave(last_in_run, t_in, t_out);
    walk_run(run_start, t_in > t_out ? b : a + t_out * d);
  };
  traverseSegment(a, b, brick_size, [&](const Vec3i& brick) {
    if (pass_over(brick)) {
      if (in_run) endRun();
      ++passed_over;
    } else {
      if (!in_run) startRun(brick);
      last_in_run = brick;
    }
    return true;
  });
  if (in_run) walk_run(run_start, b);
  return passed_over;
}

}  // namespace

std::string_view toString(FrameRejection rejection) {
  switch (rejection) {
    case FrameRejection::None:
      return "none";
    case FrameRejection::EmptyTrajectory:
      return "empty sensor trajectory";
    case FrameRejection::InvalidPose:
      return "invalid sensor pose";
    case FrameRejection::AbsurdTrajectory:
      return "sensor position out of any sane range";
    case FrameRejection::UnsortedTrajectory:
      return "sensor trajectory not sorted by time";
  }
  return "unknown";
}

OccupancyMap::OccupancyMap(const MapConfig& config)
    : config_(validated(config)),
      model_(config_.probability),
      window_(config_.window.size_cells),
      inflation_(config_, window_),
      frontiers_(config_.frontiers.enabled),
      frontier_offsets_(CellOffsets::block27(window_)),
      slide_threshold_cells_(
          static_cast<int>(std::floor(config_.window.slide_threshold / config_.resolution + 1e-9))),
      cells_(window_.cellCount()),
      saturated_cells_(window_.brickCount(), 0),
      settled_cells_(window_.brickCount(), 0),
      occupied_cells_(window_.brickCount(), 0),
      team_(std::make_unique<TaskTeam>(config_.threads)),
      lanes_(static_cast<std::size_t>(config_.threads)) {
  for (int axis = 0; axis < 3; ++axis)
    known_in_layer_[axis].assign(static_cast<std::size_t>(window_.size()[axis]), 0);
  for (int k = 0; k < config_.threads; ++k) {
    Lane& lane = lanes_[static_cast<std::size_t>(k)];
    lane.owner = SlotOwner(window_, config_.threads, k);
    lane.hits.resize(lanes_.size());
    lane.crossed.resize(lanes_.size());
    lane.run_slots.resize(static_cast<std::size_t>(window_.size().sum()) + 1);
  }
  prepareSliding();
  window_.centerOn(Vec3i::Zero());
}

void OccupancyMap::reset(const Vec3& center) {
  if (!withinSaneRange(center)) throw std::invalid_argument("map reset: centre out of any sane range");
  window_.centerOn(cellIndexOf(center, config_.resolution));
  // A map no frame has written to since it was made or cleared holds only initial values: the
  // first frame of a flight, outside the window the map was made with, clears nothing (a clear
  // of the default window takes ~10 ms).
  if (pristine_) return;
  pristine_ = true;
  std::fill(cells_.begin(), cells_.end(), Cell{});
  std::fill(saturated_cells_.begin(), saturated_cells_.end(), 0);
  std::fill(settled_cells_.begin(), settled_cells_.end(), 0);
  std::fill(occupied_cells_.begin(), occupied_cells_.end(), 0);
  for (auto& layers : known_in_layer_) std::fill(layers.begin(), layers.end(), 0);
  inflation_.resetAll();
}

FrameStats OccupancyMap::insertFrame(const msgs::RegisteredFrame& frame, const msgs::BeamPattern& pattern) {
  const Stopwatch total;
  FrameStats stats;
  stats.stamp = frame.stamp;
  stats.points_received = frame.points.size();
  stats.invalid_received = frame.invalid.size();
  stats.rejection = checkTrajectory(frame.sensor_trajectory);
  if (stats.rejection != FrameRejection::None) {
    stats.time.total_ms = total.elapsedMs();
    return stats;
  }

  Stopwatch stage;
  for (Lane& lane : lanes_) lane.counts = FrameStats{};
  beginFrame();
  followSensor(frame.sensor_trajectory.back().pose.position, stats);
  stats.time.sliding_ms = stage.elapsedMs();

  stage.restart();
  castValidPoints(frame);
  stats.time.ray_casting_ms = stage.elapsedMs();

  stage.restart();
  castInvalidReturns(frame, pattern, stats);
  stats.time.infinite_points_ms = stage.elapsedMs();

  updateCounters(stats);
  for (const Lane& lane : lanes_) addCounts(stats, lane.counts);
  if (stats.cells_updated > 0) pristine_ = false;
  last_update_stamp_ = frame.stamp;
  stats.time.total_ms = total.elapsedMs();
  return stats;
}

void OccupancyMap::beginFrame() {
  frame_stamp_ = frame_stamp_ == 255 ? 1 : static_cast<std::uint8_t>(frame_stamp_ + 1);
  // A stamp comes back every 255 frames. Sweeping 1/128 of the cells per frame clears every
  // stale stamp long before its value returns, so "stamp == frame_stamp_" means "updated in
  // this frame" without clearing anything per frame.
  const std::uint32_t n = window_.cellCount();  // a power of two
  const std::uint32_t chunk = (n + 127) / 128;
  for (std::uint32_t i = 0; i < chunk; ++i) {
    Cell& c = cells_[(stamp_sweep_position_ + i) & (n - 1)];
    if (c.stamp != frame_stamp_) c.stamp = 0;
  }
  stamp_sweep_position_ = (stamp_sweep_position_ + chunk) & (n - 1);
  std::copy(saturated_cells_.begin(), saturated_cells_.end(), settled_cells_.begin());
}

void OccupancyMap::update(Cell& cell, std::uint32_t slot, bool hit, Lane& lane) {
  cell.stamp = frame_stamp_;
  const LogOdds before = cell.log_odds;
  const LogOdds after = hit ? model_.afterHit(before) : model_.afterMiss(before);
  cell.log_odds = after;
  ++lane.counts.cells_updated;
  lane.counts.cells_hit += hit ? 1 : 0;
  const LogOdds saturation = model_.clampMin();
  const std::uint32_t brick = window_.brickOfSlot(slot);
  // A brick count of the cells with a property follows the cell into or out of it.
  auto follow = [](std::uint8_t& count, bool was, bool is) {
    if (was != is) count = static_cast<std::uint8_t>(is ? count + 1 : count - 1);
  };
  follow(saturated_cells_[brick], before == saturation, after == saturation);
  // Now updated, the cell is settled for the rest of the frame; a cell that was at the clamp
  // already counted as settled.
  if (before != saturation) ++settled_cells_[brick];
  const Occupancy from = model_.classify(before);
  const Occupancy to = model_.classify(after);
  if (from != to) lane.changes.push_back({slot, from, to});
  follow(occupied_cells_[brick], from == Occupancy::Occupied, to == Occupancy::Occupied);
}

void OccupancyMap::collectRayCells(const Ray& ray, Lane& lane) const {
  const double resolution = config_.resolution;
  std::uint64_t collected = 0;
  // A run's slots go to a local buffer first and then to their owners in bulk: stored one by one
  // into the owners' vectors, each slot would make the compiler reload the vectors' ends and the
  // window's masks (a store may alias them) at every step. The local copy of the window cannot
  // alias the buffer. The cells of a run that lie in the window form a path that is monotonic
  // per axis, so there are fewer of them than the sum of the window's sides.
  const RingWindow window = window_;
  std::uint32_t* const run_begin = lane.run_slots.data();
  auto collectCells = [&](const Vec3& a, const Vec3& b) {
    std::uint32_t* out = run_begin;
    auto collect = [&](const Vec3i& idx) {
      *out++ = window.slotOf(idx);
      return true;
    };
    // The ends lie in the window box; a clipped end on its far faces falls in a cell just outside.
    // The walk stays in the box of its end cells (per axis it moves monotonically from one to
    // the other), so when both are in the window every cell is and the per-cell check is
    // dropped (most runs).
    if (window.contains(cellIndexOf(a, resolution)) && window.contains(cellIndexOf(b, resolution))) {
      traverseSegment(a, b, resolution, collect);
    } else {
      traverseSegment(a, b, resolution,
                      [&](const Vec3i& idx) { return !window.contains(idx) || collect(idx); });
    }
    collected += static_cast<std::uint64_t>(out - run_begin);
    // The owner changes only where the run crosses into another stripe: a few times per run.
    for (const std::uint32_t* first = run_begin; first != out;) {
      const std::uint32_t owner = lane.owner.ownerOf(*first);
      const std::uint32_t* last = first + 1;
      while (last != out && lane.owner.ownerOf(*last) == owner) ++last;
      std::vector<std::uint32_t>& to = lane.crossed[owner];
      to.insert(to.end(), first, last);
      first = last;
    }
  };
  // The ray walks the bricks first. A settled brick (each cell at the free clamp or already
  // updated in this frame, as close to the sensor, where the rays of a frame converge) cannot
  // change under a miss, so it is passed over; each run of other bricks is walked cell by cell
  // (an extended run only adds cells that a miss leaves unchanged or that the ray crosses anyway).
  const std::uint64_t passed_over = walkBrickRuns(
      ray.origin, ray.end, resolution * RingWindow::kBrickSide,
      [&](const Vec3i& brick) { return brickSettled(window.brickSlotOf(brick)); }, collectCells);
  lane.counts.bricks_passed_over += passed_over;
  lane.counts.cells_traversed += collected;
}

void OccupancyMap::castFreeRays() {
  // Every member walks its own rays and sorts the cells they cross by owner; then every member
  // applies the misses of its own cells. While the rays are walked no brick count changes, so
  // which bricks are passed over does not depend on how the rays are shared out.
  team_->run([&](int k) {
    Lane& lane = lanes_[static_cast<std::size_t>(k)];
    for (std::vector<std::uint32_t>& slots : lane.crossed) slots.clear();
    for (const Ray& ray : lane.rays) collectRayCells(ray, lane);
  });
  team_->run([&](int k) {
    for (const Lane& from : lanes_)
      applyMisses(from.crossed[static_cast<std::size_t>(k)], lanes_[static_cast<std::size_t>(k)]);
  });
}

void OccupancyMap::applyMisses(std::span<const std::uint32_t> slots, Lane& lane) {
  // Far cells are cache misses: each cell is requested some cells ahead, so that they overlap.
  constexpr std::size_t kAhead = 16;
  const LogOdds saturation = model_.clampMin();
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (i + kAhead < slots.size()) prefetchForWrite(&cells_[slots[i + kAhead]]);
    Cell& cell = cells_[slots[i]];
    // A cell at the free clamp is left as it is: a miss would not change it.
    if (cell.stamp != frame_stamp_ && cell.log_odds != saturation) update(cell, slots[i], false, lane);
  }
}

bool OccupancyMap::occupiedAlong(Vec3 a, Vec3 b) const {
  if (!clipSegmentToBox(a, b, windowBounds())) return false;
  // Bricks without an Occupied cell are passed over, and every brick once one is found.
  bool found = false;
  walkBrickRuns(
      a, b, config_.resolution * RingWindow::kBrickSide,
      [&](const Vec3i& brick) { return found || occupied_cells_[window_.brickSlotOf(brick)] == 0; },
      [&](const Vec3& from, const Vec3& to) {
        traverseSegment(from, to, config_.resolution, [&](const Vec3i& idx) {
          // A clipped end on the window's far faces falls in a cell just outside.
          found = window_.contains(idx) &&
                  model_.classify(cells_[window_.slotOf(idx)].log_odds) == Occupancy::Occupied;
          return !found;
        });
      });
  return found;
}

void OccupancyMap::castValidPoints(const msgs::RegisteredFrame& frame) {
  const RayConfig& rc = config_.rays;
  const Box clip = windowBounds();
  // Each member takes a share of the points: their rays, and their hit cells sorted by owner.
  team_->run([&](int k) {
    Lane& lane = lanes_[static_cast<std::size_t>(k)];
    lane.rays.clear();
    for (std::vector<std::uint32_t>& slots : lane.hits) slots.clear();
    TrajectoryCursor cursor(frame.sensor_trajectory);
    const auto [begin, end] = shareOf(frame.points.size(), k, team_->size());
    for (std::size_t i = begin; i < end; ++i) {
      const msgs::RegisteredPoint& p = frame.points[i];
      const Vec3 point = p.position.cast<double>();
      if (!point.allFinite()) {
        ++lane.counts.skipped_non_finite;
        continue;
      }
      const Vec3 origin = cursor.positionAt(frame.timebase_ns + static_cast<TimeNs>(p.offset_time_ns));
      const double distance = (point - origin).norm();
      if (!(distance <= rc.sanity_distance)) {
        ++lane.counts.skipped_absurd;
        continue;
      }
      if (distance < rc.range_min) {
        ++lane.counts.skipped_too_close;
        continue;
      }
      ++lane.counts.points_used;
      Ray ray{origin, point};
      if (distance > rc.range_max) {
        ray.end = origin + (point - origin) * (rc.range_max / distance);
        ++lane.counts.points_beyond_range;
      } else if (const Vec3i idx = cellIndexOf(point, config_.resolution); window_.contains(idx)) {
        const std::uint32_t slot = window_.slotOf(idx);
        lane.hits[lane.owner.ownerOf(slot)].push_back(slot);
      } else {
        ++lane.counts.points_outside_window;
      }
      if (clipSegmentToBox(ray.origin, ray.end, clip)) lane.rays.push_back(ray);
    }
  });
  // Hits first, each member on its own cells, so that a cell any point ends in is a hit however
  // many rays cross it.
  team_->run([&](int k) {
    Lane& lane = lanes_[static_cast<std::size_t>(k)];
    for (const Lane& from : lanes_) {
      for (const std::uint32_t slot : from.hits[static_cast<std::size_t>(k)]) {
        Cell& cell = cells_[slot];
        if (cell.stamp != frame_stamp_) update(cell, slot, true, lane);
      }
    }
  });
  // Then one miss for each cell crossed that no point ended in.
  castFreeRays();
}

void OccupancyMap::castInvalidReturns(const msgs::RegisteredFrame& frame, const msgs::BeamPattern& pattern,
                                      FrameStats& stats) {
  infinite_rays_.clear();
  const InfinitePointsConfig& ic = config_.infinite_points;
  if (!ic.enabled) {
    stats.invalid_ignored = frame.invalid.size();
    return;
  }
  const Box clip = windowBounds();
  // Each member takes a share of the returns. The blind checks only read the map, as the
  // frame's valid points left it: a net hit in this frame protects itself from the blind points
  // it causes.
  team_->run([&](int k) {
    Lane& lane = lanes_[static_cast<std::size_t>(k)];
    lane.infinite.clear();
    lane.rays.clear();
    TrajectoryCursor cursor(frame.sensor_trajectory);
    const auto [begin, end] = shareOf(frame.invalid.size(), k, team_->size());
    for (std::size_t i = begin; i < end; ++i) {
      const msgs::InvalidReturn& r = frame.invalid[i];
      // The beam the sensor reported, else the pattern's (which needs a line it has).
      const bool reported = !r.direction.isZero();
      if (!reported && r.line >= pattern.lines()) {
        ++lane.counts.invalid_bad_line;
        continue;
      }
      const TimeNs t = frame.timebase_ns + static_cast<TimeNs>(r.offset_time_ns);
      const Pose pose = cursor.poseAt(t);
      const Vec3 beam = reported ? r.direction.cast<double>().eval() : pattern.direction(t, r.line);
      const Vec3 direction = (pose.orientation * beam).normalized();
      if (occupiedAlong(pose.position, pose.position + direction * ic.blind_check_range)) {
        ++lane.counts.blind_points;
        continue;
      }
      ++lane.counts.infinite_points;
      lane.infinite.push_back({pose.position, direction});
      Ray ray{pose.position, pose.position + direction * ic.ray_length};
      if (clipSegmentToBox(ray.origin, ray.end, clip)) lane.rays.push_back(ray);
    }
  });
  for (const Lane& lane : lanes_)
    infinite_rays_.insert(infinite_rays_.end(), lane.infinite.begin(), lane.infinite.end());
  // Only cells the valid points left untouched: each cell changes at most once per frame.
  castFreeRays();
}

void OccupancyMap::updateFrontierCounts(const Vec3i& idx, int delta, const SlotOwner& owner) {
  window_.forEachInWindow(idx, frontier_offsets_.offsets(), [&](std::uint32_t target) {
    if (owner.owns(target)) cells_[target].n_f = static_cast<std::uint8_t>(cells_[target].n_f + delta);
  });
}

void OccupancyMap::addToFrontierBlock(std::uint32_t slot, int delta, const SlotOwner& owner) {
  // Each row (along RingWindow::kRowAxis) of the 3 x 3 x 3 block is three consecutive cells.
  // Their N_f bytes change with one 16-byte add per aligned block of four cells the row touches (one, or two
  // where it straddles blocks): 9 to 18 vector adds instead of 27 byte adds. Aligned, so that the updates of
  // neighbouring changes hit identical blocks (a partly overlapping one would stall on store
  // forwarding). The other bytes of the cells get 0.
  static_assert(sizeof(Cell) == 4);
  constexpr std::size_t kCellsPerBlock = 16 / sizeof(Cell);
  static constexpr auto kMasks = [] {
    std::array<std::array<std::uint8_t, 32>, kCellsPerBlock> masks{};
    for (std::size_t phase = 0; phase < kCellsPerBlock; ++phase)
      for (std::size_t i = 0; i < 3; ++i)
        masks[phase][(phase + i) * sizeof(Cell) + offsetof(Cell, n_f)] = 0xff;
    return masks;
  }();
  // Rows start at -1 along the row axis and hold a multiple of 4 cells (window sides are powers of two
  // >= 4): every row has the same phase.
  const std::uint32_t phase = (slot - 1) & (kCellsPerBlock - 1);
  const std::size_t blocks = phase + 3 > kCellsPerBlock ? 2 : 1;
  // delta = -1 adds 255 to the byte: the same modulo 256.
  const auto delta_byte = static_cast<std::uint8_t>(delta);
  std::array<std::uint8_t, 32> add;
  for (std::size_t i = 0; i < add.size(); ++i) add[i] = kMasks[phase][i] & delta_byte;
  const std::uint32_t centre_layer = owner.layerOf(slot);
  const SlotOwner::Share share = owner.shareOfLayers(centre_layer, -1, 1);
  if (share == SlotOwner::Share::None) return;
  for (const CellOffsets::RowStart& row : frontier_offsets_.rowStarts()) {
    if (share == SlotOwner::Share::Some && !owner.ownsLayer(centre_layer + static_cast<std::uint32_t>(row.y)))
      continue;
    auto* block = reinterpret_cast<std::uint8_t*>(cells_.data() +
                                                  (static_cast<std::int64_t>(slot) + row.linear - phase));
    for (std::size_t b = 0; b < blocks; ++b) {
      std::array<std::uint8_t, 16> bytes;
      std::memcpy(bytes.data(), block + 16 * b, sizeof(bytes));
      for (std::size_t i = 0; i < 16; ++i) bytes[i] = static_cast<std::uint8_t>(bytes[i] + add[16 * b + i]);
      std::memcpy(block + 16 * b, bytes.data(), sizeof(bytes));
    }
  }
}

void OccupancyMap::updateCounters(FrameStats& stats) {
  // Every member goes through all the changes of the frame and updates the counters it owns.
  // The counters a change updates are requested a few changes ahead, so that their cache misses
  // overlap.
  auto forEachChange = [this](auto&& hint, auto&& visit) {
    constexpr std::size_t kAhead = 4;
    for (const Lane& from : lanes_) {
      const std::vector<StateChange>& changes = from.changes;
      for (std::size_t i = 0; i < changes.size(); ++i) {
        if (i + kAhead < changes.size()) hint(changes[i + kAhead]);
        visit(changes[i]);
      }
    }
  };
  Stopwatch stage;
  team_->run([&](int k) {
    const SlotOwner& owner = lanes_[static_cast<std::size_t>(k)].owner;
    forEachChange([&](const StateChange& c) { inflation_.prefetch(c.slot, c.from, c.to, owner); },
                  [&](const StateChange& c) {
                    inflation_.apply(window_, window_.indexOfSlot(c.slot), c.slot, c.from, c.to, owner);
                  });
  });
  forEachChange([](const StateChange&) {},
                [this](const StateChange& c) {
                  if ((c.from == Occupancy::Unknown) == (c.to == Occupancy::Unknown)) return;
                  const int delta = c.from == Occupancy::Unknown ? 1 : -1;
                  const Vec3i idx = window_.indexOfSlot(c.slot);
                  for (int axis = 0; axis < 3; ++axis) {
                    known_in_layer_[axis][static_cast<std::size_t>(idx[axis] & (window_.size()[axis] - 1))] +=
                        delta;
                  }
                });
  stats.time.inflation_ms = stage.elapsedMs();
  stage.restart();
  if (frontiers_) {
    team_->run([&](int k) {
      const SlotOwner& owner = lanes_[static_cast<std::size_t>(k)].owner;
      forEachChange(
          [&](const StateChange& c) {
            const std::uint32_t layer = owner.layerOf(c.slot);
            const SlotOwner::Share share = owner.shareOfLayers(layer, -1, 1);
            if (share == SlotOwner::Share::None) return;
            for (const CellOffsets::RowStart& start : frontier_offsets_.rowStarts()) {
              if (share == SlotOwner::Share::All ||
                  owner.ownsLayer(layer + static_cast<std::uint32_t>(start.y))) {
                prefetchForWrite(cells_.data() + c.slot + start.linear);
              }
            }
          },
          [&](const StateChange& c) {
            const int delta = (c.to == Occupancy::Free ? 1 : 0) - (c.from == Occupancy::Free ? 1 : 0);
            if (delta == 0) return;
            const Vec3i idx = window_.indexOfSlot(c.slot);
            if (window_.holdsNeighbourhood(idx, frontier_offsets_.lower(), frontier_offsets_.upper())) {
              addToFrontierBlock(c.slot, delta, owner);
            } else {
              updateFrontierCounts(idx, delta, owner);
            }
          });
    });
  }
  stats.time.frontiers_ms = stage.elapsedMs();
  stats.state_changes = 0;
  for (Lane& lane : lanes_) {
    stats.state_changes += lane.changes.size();
    lane.changes.clear();
  }
}

// Queries.

Occupancy OccupancyMap::occupancy(const Vec3i& idx) const {
  return window_.contains(idx) ? model_.classify(cells_[window_.slotOf(idx)].log_odds) : Occupancy::Unknown;
}

Inflation OccupancyMap::inflation(const Vec3i& idx) const {
  return window_.contains(idx) ? inflation_.inflationAt(window_.slotOf(idx)) : Inflation::Unknown;
}

bool OccupancyMap::frontierAt(std::uint32_t slot, Occupancy state) const {
  const std::uint8_t n_f = cells_[slot].n_f;
  return frontiers_ && state == Occupancy::Unknown && n_f > 0 && n_f < 27;
}

bool OccupancyMap::isFrontier(const Vec3i& idx) const {
  if (!window_.contains(idx)) return false;
  const std::uint32_t slot = window_.slotOf(idx);
  return frontierAt(slot, model_.classify(cells_[slot].log_odds));
}

std::optional<CellCounters> OccupancyMap::countersOf(const Vec3i& idx) const {
  if (!window_.contains(idx)) return std::nullopt;
  const std::uint32_t slot = window_.slotOf(idx);
  return CellCounters{inflation_.occupiedCount(slot), inflation_.unknownCount(slot), cells_[slot].n_f};
}

template <typename Predicate>
void OccupancyMap::collectCells(const Box& box, Predicate&& keep, std::vector<Vec3>& out) const {
  if (box.min().array().isNaN().any() || box.max().array().isNaN().any()) {
    throw std::invalid_argument("map box query: NaN in the box");
  }
  const Box clipped = box.intersection(windowBounds());
  if (clipped.isEmpty()) return;
  const Vec3i last_cell = window_.origin() + window_.size() - Vec3i::Ones();
  const Vec3i lo = cellIndexOf(clipped.min(), config_.resolution).cwiseMax(window_.origin());
  const Vec3i hi = cellIndexOf(clipped.max(), config_.resolution).cwiseMin(last_cell);
  Vec3i idx;
  for (idx.z() = lo.z(); idx.z() <= hi.z(); ++idx.z())
    for (idx.y() = lo.y(); idx.y() <= hi.y(); ++idx.y())
      for (idx.x() = lo.x(); idx.x() <= hi.x(); ++idx.x()) {
        const std::uint32_t slot = window_.slotOf(idx);
        if (keep(slot, model_.classify(cells_[slot].log_odds))) out.push_back(centerOf(idx));
      }
}

void OccupancyMap::collectObstacleCells(const Box& box, ObstacleCells which, std::vector<Vec3>& out) const {
  if (which == ObstacleCells::OccupiedAndFrontier && frontiers_) {
    collectCells(
        box,
        [this](std::uint32_t slot, Occupancy state) {
          return state == Occupancy::Occupied || frontierAt(slot, state);
        },
        out);
  } else {
    collectCells(
        box, [](std::uint32_t, Occupancy state) { return state != Occupancy::Free; }, out);
  }
}

void OccupancyMap::collectOccupiedCells(const Box& box, std::vector<Vec3>& out) const {
  collectCells(
      box, [](std::uint32_t, Occupancy state) { return state == Occupancy::Occupied; }, out);
}

std::optional<Vec3i> OccupancyMap::firstInflatedOnSegment(const Vec3& a, const Vec3& b) const {
  if (!withinSaneRange(a) || !withinSaneRange(b)) {
    throw std::invalid_argument("map segment query: end not finite or out of any sane range");
  }
  std::optional<Vec3i> found;
  traverseSegment(a, b, config_.resolution, [&](const Vec3i& cell) {
    if (!window_.contains(cell) || inflation_.inflationAt(window_.slotOf(cell)) != Inflation::None)
      found = cell;
    return !found;
  });
  return found;
}

}  // namespace slopenav::mapping
