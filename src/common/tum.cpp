#include "slopenav/common/tum.hpp"

#include <fmt/format.h>

#include <sstream>
#include <stdexcept>

namespace slopenav {

TumWriter::TumWriter(const std::filesystem::path& file) : file_(file), out_(file) {
  if (!out_) throw std::runtime_error(fmt::format("{}: cannot open for writing", file.string()));
  out_ << "# timestamp tx ty tz qx qy qz qw\n";
}

void TumWriter::write(TimeNs stamp, const Pose& pose) {
  const Quat& q = pose.orientation;
  // Nanosecond stamps printed exactly; 6 decimals keep micrometres.
  out_ << fmt::format("{}.{:09d} {:.6f} {:.6f} {:.6f} {:.9f} {:.9f} {:.9f} {:.9f}\n", stamp / kNsPerSecond,
                      stamp % kNsPerSecond, pose.position.x(), pose.position.y(), pose.position.z(), q.x(),
                      q.y(), q.z(), q.w());
  if (!out_) throw std::runtime_error(fmt::format("{}: write failed", file_.string()));
}

void writeTum(const std::filesystem::path& file, const std::vector<StampedPose>& trajectory) {
  TumWriter writer(file);
  for (const auto& sample : trajectory) writer.write(sample);
}

std::vector<StampedPose> readTum(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", file.string()));
  std::vector<StampedPose> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double t = 0, x = 0, y = 0, z = 0, qx = 0, qy = 0, qz = 0, qw = 0;
    if (!(fields >> t >> x >> y >> z >> qx >> qy >> qz >> qw)) {
      throw std::runtime_error(
          fmt::format("{}:{}: expected 8 numbers (timestamp tx ty tz qx qy qz qw)", file.string(), number));
    }
    out.push_back({fromSeconds(t), {Vec3(x, y, z), Quat(qw, qx, qy, qz).normalized()}});
  }
  return out;
}

}  // namespace slopenav
