#pragma once
// Trajectories in the TUM RGB-D format, which evo and most evaluation tools read: one line per
// pose, "timestamp tx ty tz qx qy qz qw", timestamp in seconds, position in metres, orientation
// as a unit quaternion (child to world).

#include <filesystem>
#include <iosfwd>
#include <vector>

#include "slopenav/common/pose.hpp"

namespace slopenav::lio {

/// Writes the poses, one per line, timestamps with nanosecond digits.
void writeTum(std::ostream& out, const std::vector<StampedPose>& trajectory);
/// Writes a TUM file; throws std::runtime_error naming the file when it cannot be written.
void saveTum(const std::filesystem::path& file, const std::vector<StampedPose>& trajectory);

}  // namespace slopenav::lio
