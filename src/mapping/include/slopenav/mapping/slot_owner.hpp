#pragma once
// Which member of a task team writes a cell during a parallel stage of a frame.
//
// The window's slots are dealt out in stripes along y, round robin over the members. y is the
// slowest axis of the slot layout, so a stripe is one block of memory; it is a whole number of
// bricks thick, so a brick and every row of cells belong to one member: writes of different
// members never touch the same cell, brick count, counter or
// cache line, so the parallel stages need no locks, and the map they leave does not depend on
// how many members there are (the updates of a frame commute). Stripes are as thick as the
// window allows up to kMaxStripeLayers, so that most neighbourhoods a counter update scatters over
// lie in one stripe and concern one member only.

#include <cstdint>

#include "slopenav/mapping/ring_window.hpp"

namespace slopenav::mapping {

class SlotOwner {
 public:
  static constexpr int kMaxStripeLayers = 32;

  /// Who writes a neighbourhood's y layers y + lower .. y + upper.
  enum class Share { All, None, Some };

  /// Member 0 of a team of one: owns every slot.
  SlotOwner() = default;
  /// Member `member` of `members`, a power of two with members * RingWindow::kBrickSide <= the
  /// window's y side (MapConfig::check guarantees it).
  SlotOwner(const RingWindow& window, int members, int member);

  /// The y coordinate of a slot in the ring buffer.
  std::uint32_t layerOf(std::uint32_t slot) const { return (slot >> y_shift_) & y_mask_; }
  /// True when this member writes the cells whose slot y coordinate is `layer`.
  bool ownsLayer(std::uint32_t layer) const { return ((layer >> stripe_shift_) & member_mask_) == member_; }
  bool owns(std::uint32_t slot) const { return ownsLayer(layerOf(slot)); }
  /// The member that writes a slot.
  std::uint32_t ownerOf(std::uint32_t slot) const { return (layerOf(slot) >> stripe_shift_) & member_mask_; }
  /// Whether this member writes all, none or some of the layers layer + lower .. layer + upper
  /// (lower <= upper; layers beyond the window's side count as Some).
  Share shareOfLayers(std::uint32_t layer, int lower, int upper) const {
    if (member_mask_ == 0) return Share::All;
    const int first = static_cast<int>(layer) + lower;
    const int last = static_cast<int>(layer) + upper;
    if (first < 0 || last > static_cast<int>(y_mask_)) return Share::Some;
    const int first_stripe = first >> stripe_shift_;
    const int last_stripe = last >> stripe_shift_;
    if (first_stripe == last_stripe)
      return ownsLayer(static_cast<std::uint32_t>(first)) ? Share::All : Share::None;
    if (last_stripe == first_stripe + 1 && !ownsLayer(static_cast<std::uint32_t>(first)) &&
        !ownsLayer(static_cast<std::uint32_t>(last))) {
      return Share::None;
    }
    return Share::Some;
  }

 private:
  int y_shift_ = 0;
  int stripe_shift_ = RingWindow::kBrickShift;
  std::uint32_t y_mask_ = 0;
  std::uint32_t member_mask_ = 0;
  std::uint32_t member_ = 0;
};

}  // namespace slopenav::mapping
