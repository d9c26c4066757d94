#include "slopenav/lio/scan_points.hpp"

#include <algorithm>
#include <cmath>

namespace slopenav::lio {

void splitFrame(const msgs::LidarFrame& frame, FrameSplit& out) {
  out.clear();
  out.valid.reserve(frame.points.size());
  std::size_t invalid_seen = 0;  // the invalid returns' directions, when given, are in their order
  for (const auto& p : frame.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ++out.non_finite;
    } else if (msgs::isInvalidReturn(p)) {
      const std::size_t k = invalid_seen++;
      const Vec3f direction =
          k < frame.invalid_directions.size() ? frame.invalid_directions[k] : Vec3f::Zero().eval();
      out.invalid.push_back({p.offset_time_ns, p.line, direction});
    } else {
      out.valid.push_back(
          {Vec3(p.x, p.y, p.z), frame.timebase_ns + static_cast<TimeNs>(p.offset_time_ns), p.offset_time_ns});
    }
  }
}

TimeNs frameEndTime(const msgs::LidarFrame& frame) {
  std::uint32_t last = 0;
  for (const auto& p : frame.points) last = std::max(last, p.offset_time_ns);
  return frame.timebase_ns + static_cast<TimeNs>(last);
}

}  // namespace slopenav::lio
