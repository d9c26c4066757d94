#pragma once
// The robocentric occupancy map: ROG-Map's sliding probability map and incrementally inflated
// map, with the paper's Unknown Grid Cells Inflation, Infinite Points Ray Casting and
// Incremental Frontiers Update.
//
// One frame (insertFrame):
//  1. the window follows the sensor (slab by slab; a jump out of the window resets the map);
//  2. every valid point is cast from its own ray origin, the LiDAR position at its firing time,
//     with an exact voxel traversal; each cell changes at most once per frame: a hit if any
//     point of the frame ends in it, otherwise one miss if any ray crossed it;
//  3. each invalid return's beam is the one the sensor reported with it, or else recovered from
//     the scan pattern; if the probability map
//     (as updated by step 2) has an Occupied cell within blind_check_range along it, it is a
//     near-range blind point and is discarded, otherwise it is an infinite point and is cast as
//     a free ray, which updates only cells the frame has not updated yet;
//  4. the state changes of the frame update N_occ / N_unk, then N_f.
// Each stage runs on the map's own team of `threads` members (MapConfig::threads): the rays are
// shared out among them, and each writes only the cells it owns (SlotOwner), so the map after a
// frame is the same whatever the number of threads.
// Not thread-safe for its callers: single-threaded stepping, or the SharedMap wrapper.

#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "slopenav/common/huge_page_allocator.hpp"
#include "slopenav/common/task_team.hpp"
#include "slopenav/mapping/frame_stats.hpp"
#include "slopenav/mapping/inflation_counters.hpp"
#include "slopenav/mapping/log_odds.hpp"
#include "slopenav/mapping/map_config.hpp"
#include "slopenav/mapping/map_query.hpp"
#include "slopenav/mapping/ring_window.hpp"
#include "slopenav/mapping/slab_sums.hpp"
#include "slopenav/mapping/slot_owner.hpp"
#include "slopenav/msgs/beam_pattern.hpp"
#include "slopenav/msgs/registered_frame.hpp"

namespace slopenav::mapping {

/// The three counters of one cell.
struct CellCounters {
  std::uint16_t n_occ = 0;  ///< Occupied cells u with u - c in I_occ
  std::uint16_t n_unk = 0;  ///< Unknown cells u with u - c in I_unk (0 with unknown inflation off)
  std::uint8_t n_f = 0;     ///< Known Free cells among c and its 26 neighbours (0 with frontiers off)
  bool operator==(const CellCounters&) const = default;
};

/// A beam taken as an infinite point in the last frame (world frame; unit direction).
struct InfiniteRay {
  Vec3 origin;
  Vec3 direction;
};

class OccupancyMap final : public MapQuery {
 public:
  /// Coordinates beyond this (m) are absurd for a ray origin or a query.
  static constexpr double kMaxCoordinate = 1e6;

  /// An all-Unknown map whose window is centred on the world origin. The configuration must be
  /// valid (as MapConfig::fromYaml leaves it); throws std::invalid_argument otherwise.
  explicit OccupancyMap(const MapConfig& config = {});

  const MapConfig& config() const { return config_; }
  const LogOddsModel& model() const { return model_; }
  const RingWindow& window() const { return window_; }
  const InflationCounters& inflationCounters() const { return inflation_; }
  /// Memory of the map per cell of the window (all layers): log-odds, frame stamp and N_f in one
  /// 4-byte cell, the 16-bit inflation counters (the three bytes per 64-cell brick,
  /// 3/64 byte per cell, are left out).
  std::size_t bytesPerCell() const { return sizeof(Cell) + inflation_.bytesPerCell(); }

  /// Fuses one registered frame; `pattern` recovers the beams of its invalid returns that came
  /// without a direction.
  FrameStats insertFrame(const msgs::RegisteredFrame& frame, const msgs::BeamPattern& pattern);

  /// Clears the map (every cell Unknown) and centres the window on `center`.
  void reset(const Vec3& center);

  // MapQuery.
  double resolution() const override { return config_.resolution; }
  Box windowBounds() const override { return window_.bounds(config_.resolution); }
  bool inWindow(const Vec3i& idx) const override { return window_.contains(idx); }
  Occupancy occupancy(const Vec3i& idx) const override;
  Inflation inflation(const Vec3i& idx) const override;
  bool isFrontier(const Vec3i& idx) const override;
  /// Cells whose box overlaps `box`. With frontiers switched off, OccupiedAndFrontier answers
  /// Occupied + every Unknown cell (never fewer obstacles than the frontiers would give).
  /// Throws std::invalid_argument on a box with NaN bounds.
  void collectObstacleCells(const Box& box, ObstacleCells which, std::vector<Vec3>& out) const override;
  /// Throws std::invalid_argument on non-finite ends or ends beyond kMaxCoordinate. A cell
  /// outside the window counts as Unknown Inflation.
  std::optional<Vec3i> firstInflatedOnSegment(const Vec3& a, const Vec3& b) const override;
  TimeNs lastUpdateStamp() const override { return last_update_stamp_; }

  // Inspection (tests, diagnostics, the flight report).
  /// Fused log-odds of a cell; 0 (the prior) outside the window.
  LogOdds logOdds(const Vec3i& idx) const {
    return window_.contains(idx) ? cells_[window_.slotOf(idx)].log_odds : LogOdds{0};
  }
  /// Counters of a cell in the window; nullopt outside.
  std::optional<CellCounters> countersOf(const Vec3i& idx) const;
  /// Centres of the Occupied cells overlapping `box` (same conventions as collectObstacleCells).
  void collectOccupiedCells(const Box& box, std::vector<Vec3>& out) const;
  /// How many Occupied cells the slot brick holds, as the map counts them (the blind checks pass
  /// over the bricks that hold none).
  int occupiedCellsOfBrick(std::uint32_t brick_slot) const { return occupied_cells_.at(brick_slot); }
  /// The invalid returns of the last frame that were cast as infinite points.
  std::span<const InfiniteRay> lastInfiniteRays() const { return infinite_rays_; }

 private:
  // The probability layer of one cell. The frame stamp says whether the cell was already
  // updated in the current frame (stamp == frame_stamp_): deduplication without a touched list
  // to clear. N_f lives here too, beside the log-odds it is derived from.
  struct Cell {
    LogOdds log_odds = 0;
    std::uint8_t stamp = 0;
    std::uint8_t n_f = 0;
  };
  struct Ray {
    Vec3 origin;
    Vec3 end;
  };
  struct StateChange {
    std::uint32_t slot;
    Occupancy from;
    Occupancy to;
  };
  // A known cell of a slab, noted in a stage of sliding.
  struct KnownCell {
    Vec3i idx;
    Occupancy state;
  };
  // What one member of the team works on and produces in the stages of a frame.
  struct Lane {
    SlotOwner owner;        // the cells this member writes
    std::vector<Ray> rays;  // the rays this member walks
    // Per owner, the slots of the hit cells of this member's points and of the cells its rays
    // cross: written by this member, then read by the owner.
    std::vector<std::vector<std::uint32_t>> hits;
    std::vector<std::vector<std::uint32_t>> crossed;
    std::vector<std::uint32_t> run_slots;  // the cells of the run of a ray being walked
    std::vector<StateChange> changes;      // of the cells this member updated
    std::vector<InfiniteRay> infinite;
    std::vector<KnownCell> known;         // its known cells near the entering face of a slide
    std::vector<std::int32_t> withdrawn;  // per kind of SlabSums, a row of what a slide withdraws
    FrameStats counts;                    // the counts of its share (no times)
  };

  // Sliding (map_sliding.cpp).
  /// The axes of a slab across `axis`: the one with the smaller stride first.
  std::pair<int, int> slabAxes(int axis) const;
  /// How far beyond a cell its counters reach (the largest offset set's reach).
  int slideReach() const;
  /// What the cells beyond a departing slab count of it, per slide (axis, direction) and
  /// distance: the sections of the offset sets as runs along the slab's rows.
  void prepareSliding();
  void followSensor(const Vec3& sensor_position, FrameStats& stats);
  void slideOneSlab(int axis, int direction);

  // One frame (occupancy_map.cpp).
  void beginFrame();
  void castValidPoints(const msgs::RegisteredFrame& frame);
  void castInvalidReturns(const msgs::RegisteredFrame& frame, const msgs::BeamPattern& pattern,
                          FrameStats& stats);
  bool occupiedAlong(Vec3 a, Vec3 b) const;
  /// The first update of a cell in this frame (the caller checks the stamp), by its owner.
  void update(Cell& cell, std::uint32_t slot, bool hit, Lane& lane);
  /// True when no cell of the slot brick can change under a miss in this frame.
  bool brickSettled(std::uint32_t brick_slot) const { return settled_cells_[brick_slot] == kCellsPerBrick; }
  /// One miss for every cell of the lanes' (clipped) rays that this frame has not updated yet.
  void castFreeRays();
  /// Appends the cells `ray` crosses, except in settled bricks, to lane.crossed by owner.
  void collectRayCells(const Ray& ray, Lane& lane) const;
  /// One miss for each of `slots` (owned by the lane) that is not settled.
  void applyMisses(std::span<const std::uint32_t> slots, Lane& lane);
  void updateCounters(FrameStats& stats);
  /// N_f += delta over the owner's cells of the 3 x 3 x 3 block around idx, cell by cell (near
  /// the window's border, where the block may wrap or leave the window).
  void updateFrontierCounts(const Vec3i& idx, int delta, const SlotOwner& owner);
  /// N_f += delta over the owner's cells of the 3 x 3 x 3 block around a cell whose block
  /// holdsNeighbourhood.
  void addToFrontierBlock(std::uint32_t slot, int delta, const SlotOwner& owner);

  bool frontierAt(std::uint32_t slot, Occupancy state) const;
  /// Appends the centres of the cells overlapping `box` for which keep(slot, state).
  template <typename Predicate>
  void collectCells(const Box& box, Predicate&& keep, std::vector<Vec3>& out) const;

  MapConfig config_;
  LogOddsModel model_;
  RingWindow window_;
  InflationCounters inflation_;
  bool frontiers_;
  CellOffsets frontier_offsets_;
  int slide_threshold_cells_;
  HugePageVector<Cell> cells_;
  // Per slot brick, how many of its cells are at the free clamp (where a miss changes nothing),
  // and how many are settled: at the clamp or already updated in this frame (where a miss is
  // ignored). Rays pass over the bricks whose cells are all settled, since none can change. The
  // settled count starts each frame as the clamped count; the brick walk reads only it (one
  // byte per brick, so that its 128 KiB stay in cache beside the cells' traffic).
  static constexpr int kCellsPerBrick =
      RingWindow::kBrickSide * RingWindow::kBrickSide * RingWindow::kBrickSide;
  std::vector<std::uint8_t> saturated_cells_;
  std::vector<std::uint8_t> settled_cells_;
  // And how many are Occupied: the blind checks pass over the bricks that hold none.
  std::vector<std::uint8_t> occupied_cells_;
  // Per axis and slot layer, how many known cells the window's layer holds: sliding skips the
  // layers that hold none.
  std::vector<std::int32_t> known_in_layer_[3];
  std::uint8_t frame_stamp_ = 0;
  std::uint32_t stamp_sweep_position_ = 0;
  TimeNs last_update_stamp_ = 0;
  bool pristine_ = true;  // no cell updated since the map was made or last cleared

  // The team that runs the stages of a frame (a unique_ptr keeps the map movable), and one
  // lane per member, kept to avoid allocating in the update.
  std::unique_ptr<TaskTeam> team_;
  std::vector<Lane> lanes_;
  std::vector<InfiniteRay> infinite_rays_;
  // The departing slab of a slide, as row sums (map_sliding.cpp).
  SlabSums slab_sums_;
  // Per (axis, direction) as 2 * axis + (direction > 0), per distance from the slab (index 0
  // unused), the sections its cells count.
  std::vector<std::vector<std::vector<SlabSection>>> slide_sections_;
};

}  // namespace slopenav::mapping
