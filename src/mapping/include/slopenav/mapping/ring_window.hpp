#pragma once
// Geometry of the robot-centred window: which world cells it holds and where each one lives in
// the ring buffer.
//
// The window holds the world indices [origin, origin + size) per axis; sizes are powers of two,
// so the slot of world index i along an axis is (i & mask): moving the window copies nothing,
// and a slot is reused by exactly one world index at a time. Every access checks contains()
// first, so a query outside the window never aliases the cell that now lives in its slot.
//
// Slot layout: z fastest, then x, then y (z-rows are contiguous in memory). Sliding the window
// horizontally (the common slide) resets a slab of whole z-rows, a few cache lines per row instead
// of one line per cell; the beams towards the sky step mostly along z; and y, the slowest axis, cuts
// the window into contiguous blocks of memory, the stripes of the team's members (SlotOwner).

#include <cstdint>

#include "slopenav/common/types.hpp"
#include "slopenav/mapping/map_query.hpp"

namespace slopenav::mapping {

class RingWindow {
 public:
  /// Each side must be a power of two in [4, 4096] and the total at most 2^30 cells; throws
  /// std::invalid_argument otherwise.
  explicit RingWindow(const Vec3i& size_cells);

  const Vec3i& size() const { return size_; }
  const Vec3i& origin() const { return origin_; }
  /// World index of the cell at the window's centre (origin + size / 2).
  Vec3i center() const { return origin_ + size_ / 2; }
  void setOrigin(const Vec3i& origin) { origin_ = origin; }
  /// Moves the window so that `center` is its centre.
  void centerOn(const Vec3i& center) { origin_ = center - size_ / 2; }

  std::uint32_t cellCount() const { return cell_count_; }
  /// The axes from the fastest to the slowest in the slot layout.
  static constexpr int kRowAxis = 2;
  static constexpr int kMiddleAxis = 0;
  static constexpr int kSlowAxis = 1;
  /// Distance in slots between neighbours along an axis (size.z * size.x along y, size.z along x,
  /// 1 along z).
  std::int32_t stride(int axis) const { return stride_[axis]; }

  bool contains(const Vec3i& idx) const {
    return static_cast<std::uint32_t>(idx.x() - origin_.x()) < static_cast<std::uint32_t>(size_.x()) &&
           static_cast<std::uint32_t>(idx.y() - origin_.y()) < static_cast<std::uint32_t>(size_.y()) &&
           static_cast<std::uint32_t>(idx.z() - origin_.z()) < static_cast<std::uint32_t>(size_.z());
  }

  /// Slot of a world index (meaningful only when contains(idx)).
  std::uint32_t slotOf(const Vec3i& idx) const {
    return static_cast<std::uint32_t>(idx.z() & mask_.z()) |
           (static_cast<std::uint32_t>(idx.x() & mask_.x()) << shift_x_) |
           (static_cast<std::uint32_t>(idx.y() & mask_.y()) << shift_y_);
  }

  /// World index currently held by a slot.
  Vec3i indexOfSlot(std::uint32_t slot) const {
    const Vec3i s(static_cast<int>((slot >> shift_x_) & static_cast<std::uint32_t>(mask_.x())),
                  static_cast<int>(slot >> shift_y_),
                  static_cast<int>(slot & static_cast<std::uint32_t>(mask_.z())));
    return {origin_.x() + ((s.x() - origin_.x()) & mask_.x()),
            origin_.y() + ((s.y() - origin_.y()) & mask_.y()),
            origin_.z() + ((s.z() - origin_.z()) & mask_.z())};
  }

  /// True when every cell idx + d with lower <= d <= upper (per axis) is in the window and is
  /// reached from idx's slot by a constant linear offset (no wrap-around between them).
  bool holdsNeighbourhood(const Vec3i& idx, const Vec3i& lower, const Vec3i& upper) const {
    for (int a = 0; a < 3; ++a) {
      const int rel = idx[a] - origin_[a];
      const int slot = idx[a] & mask_[a];
      if (rel + lower[a] < 0 || rel + upper[a] >= size_[a] || slot + lower[a] < 0 ||
          slot + upper[a] >= size_[a]) {
        return false;
      }
    }
    return true;
  }

  /// Calls visit(slot) for each cell idx + d (d in `offsets`) inside the window.
  template <typename Offsets, typename Visit>
  void forEachInWindow(const Vec3i& idx, const Offsets& offsets, Visit&& visit) const {
    for (const Vec3i& d : offsets) {
      const Vec3i target = idx + d;
      if (contains(target)) visit(slotOf(target));
    }
  }

  // Bricks: blocks of kBrickSide^3 cells aligned on the world grid (brick index = cell index >>
  // kBrickShift). A brick of the window occupies one aligned block of slots, the slot brick;
  // where the window is not aligned on bricks, a slot brick holds the window's cells of two
  // world bricks (one at each end of the window).
  static constexpr int kBrickShift = 2;
  static constexpr int kBrickSide = 1 << kBrickShift;
  std::uint32_t brickCount() const { return cell_count_ >> (3 * kBrickShift); }
  /// Slot brick of a cell's slot.
  std::uint32_t brickOfSlot(std::uint32_t slot) const {
    return ((slot & static_cast<std::uint32_t>(mask_.z())) >> kBrickShift) |
           ((((slot >> shift_x_) & static_cast<std::uint32_t>(mask_.x())) >> kBrickShift) << brick_shift_x_) |
           (((slot >> shift_y_) >> kBrickShift) << brick_shift_y_);
  }
  /// Slot brick of a world brick index (meaningful when the brick overlaps the window).
  std::uint32_t brickSlotOf(const Vec3i& brick) const {
    return static_cast<std::uint32_t>(brick.z() & (mask_.z() >> kBrickShift)) |
           (static_cast<std::uint32_t>(brick.x() & (mask_.x() >> kBrickShift)) << brick_shift_x_) |
           (static_cast<std::uint32_t>(brick.y() & (mask_.y() >> kBrickShift)) << brick_shift_y_);
  }

  /// World-frame box covered by the window.
  Box bounds(double resolution) const;

 private:
  Vec3i size_;
  Vec3i mask_;
  Vec3i origin_ = Vec3i::Zero();
  int shift_x_, shift_y_;
  int brick_shift_x_, brick_shift_y_;
  std::int32_t stride_[3];
  std::uint32_t cell_count_;
};

}  // namespace slopenav::mapping
