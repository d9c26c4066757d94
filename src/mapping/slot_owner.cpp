#include "slopenav/mapping/slot_owner.hpp"

#include <bit>

namespace slopenav::mapping {

SlotOwner::SlotOwner(const RingWindow& window, int members, int member)
    : y_shift_(std::countr_zero(static_cast<std::uint32_t>(window.stride(RingWindow::kSlowAxis)))),
      y_mask_(static_cast<std::uint32_t>(window.size().y() - 1)),
      member_mask_(static_cast<std::uint32_t>(members - 1)),
      member_(static_cast<std::uint32_t>(member)) {
  // The thickest stripes that still give every member two of them (balance), at least a brick.
  int layers = kMaxStripeLayers;
  while (layers > RingWindow::kBrickSide && members * layers * 2 > window.size().y()) layers /= 2;
  stripe_shift_ = std::countr_zero(static_cast<std::uint32_t>(layers));
}

}  // namespace slopenav::mapping
