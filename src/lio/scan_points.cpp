#include "slopenav/lio/scan_points.hpp"

#include <algorithm>
#include <cmath>

namespace slopenav::lio {

void splitFrame(const msgs::LidarFrame& frame, FrameSplit& out) {
  out.clear();
  out.valid.reserve(frame.points.size());
  for (const auto& p : frame.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ++out.non_finite;
    } else if (msgs::isInvalidReturn(p)) {
      out.invalid.push_back({p.offset_time_ns, p.line});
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
