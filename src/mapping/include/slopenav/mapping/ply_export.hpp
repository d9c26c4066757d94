#pragma once
// Export of the Occupied cells as a PLY point cloud (cell centres, world frame, metres), for
// the flight report and any point-cloud viewer.

#include <filesystem>
#include <ostream>

#include "slopenav/mapping/occupancy_map.hpp"

namespace slopenav::mapping {

/// ASCII PLY with one vertex (x, y, z as float) per Occupied cell of the window. Returns the
/// number of vertices written.
std::size_t writeOccupiedCellsPly(const OccupancyMap& map, std::ostream& out);
/// The same into a file; throws std::runtime_error when it cannot be written.
std::size_t writeOccupiedCellsPly(const OccupancyMap& map, const std::filesystem::path& file);

}  // namespace slopenav::mapping
