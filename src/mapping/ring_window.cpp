#include "slopenav/mapping/ring_window.hpp"

#include <fmt/format.h>

#include <bit>
#include <stdexcept>

namespace slopenav::mapping {

RingWindow::RingWindow(const Vec3i& size_cells) : size_(size_cells) {
  std::uint64_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    const int n = size_[a];
    if (n < 4 || n > 4096 || !std::has_single_bit(static_cast<unsigned>(n))) {
      throw std::invalid_argument(fmt::format("window side {} must be a power of two in [4, 4096]", n));
    }
    mask_[a] = n - 1;
    cells *= static_cast<std::uint64_t>(n);
  }
  if (cells > (std::uint64_t{1} << 30)) throw std::invalid_argument("window of more than 2^30 cells");
  cell_count_ = static_cast<std::uint32_t>(cells);
  shift_x_ = std::countr_zero(static_cast<unsigned>(size_.z()));
  shift_y_ = shift_x_ + std::countr_zero(static_cast<unsigned>(size_.x()));
  brick_shift_x_ = shift_x_ - kBrickShift;
  brick_shift_y_ = shift_y_ - 2 * kBrickShift;
  stride_[2] = 1;
  stride_[0] = size_.z();
  stride_[1] = size_.z() * size_.x();
}

Box RingWindow::bounds(double resolution) const {
  return Box(origin_.cast<double>() * resolution, (origin_ + size_).cast<double>() * resolution);
}

}  // namespace slopenav::mapping
