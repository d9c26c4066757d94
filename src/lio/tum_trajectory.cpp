#include "slopenav/lio/tum_trajectory.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <fstream>
#include <ostream>
#include <stdexcept>

namespace slopenav::lio {

void writeTum(std::ostream& out, const std::vector<StampedPose>& trajectory) {
  for (const auto& s : trajectory) {
    // Integer nanoseconds printed exactly, without a round trip through a double.
    const TimeNs magnitude = s.stamp < 0 ? -s.stamp : s.stamp;
    const Quat q = s.pose.orientation.normalized();
    fmt::print(out, "{}{}.{:09d} {:.9f} {:.9f} {:.9f} {:.9f} {:.9f} {:.9f} {:.9f}\n", s.stamp < 0 ? "-" : "",
               magnitude / kNsPerSecond, magnitude % kNsPerSecond, s.pose.position.x(), s.pose.position.y(),
               s.pose.position.z(), q.x(), q.y(), q.z(), q.w());
  }
}

void saveTum(const std::filesystem::path& file, const std::vector<StampedPose>& trajectory) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", file.string()));
  writeTum(out, trajectory);
  out.flush();
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", file.string()));
}

}  // namespace slopenav::lio
