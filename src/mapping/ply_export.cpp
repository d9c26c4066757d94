#include "slopenav/mapping/ply_export.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>
#include <vector>

namespace slopenav::mapping {

std::size_t writeOccupiedCellsPly(const OccupancyMap& map, std::ostream& out) {
  std::vector<Vec3> cells;
  map.collectOccupiedCells(map.windowBounds(), cells);
  out << "ply\nformat ascii 1.0\ncomment slopenav occupied cells, resolution " << map.resolution()
      << " m\nelement vertex " << cells.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const Vec3& c : cells) out << fmt::format("{:.4f} {:.4f} {:.4f}\n", c.x(), c.y(), c.z());
  return cells.size();
}

std::size_t writeOccupiedCellsPly(const OccupancyMap& map, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", file.string()));
  const std::size_t n = writeOccupiedCellsPly(map, out);
  out.flush();
  if (!out) throw std::runtime_error(fmt::format("error while writing {}", file.string()));
  return n;
}

}  // namespace slopenav::mapping
