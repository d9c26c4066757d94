#pragma once
// Trajectories in the TUM format, one pose per line, so that evo and similar tools read them:
//   timestamp tx ty tz qx qy qz qw      (seconds; metres; unit quaternion, Hamilton)

#include <filesystem>
#include <fstream>
#include <vector>

#include "slopenav/common/pose.hpp"

namespace slopenav {

/// Writes poses as they come. Throws std::runtime_error when the file cannot be written.
class TumWriter {
 public:
  explicit TumWriter(const std::filesystem::path& file);
  void write(TimeNs stamp, const Pose& pose);
  void write(const StampedPose& sample) { write(sample.stamp, sample.pose); }

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

void writeTum(const std::filesystem::path& file, const std::vector<StampedPose>& trajectory);

/// Reads a TUM file; '#' lines are comments. Throws std::runtime_error naming the file and the
/// line on malformed input.
std::vector<StampedPose> readTum(const std::filesystem::path& file);

}  // namespace slopenav
