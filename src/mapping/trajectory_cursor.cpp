#include "trajectory_cursor.hpp"

#include <algorithm>

namespace slopenav::mapping {

void TrajectoryCursor::seek(TimeNs t) {
  const long last = static_cast<long>(trajectory_.size()) - 1;
  if (t <= trajectory_.front().stamp) {
    segment_ = -1;
    return;
  }
  if (t >= trajectory_.back().stamp) {
    segment_ = last;
    return;
  }
  // Points come in firing order: try the current segment and the next few before searching.
  if (segment_ >= 0 && segment_ < last && trajectory_[static_cast<std::size_t>(segment_)].stamp <= t) {
    for (int step = 0; step < 4 && segment_ < last; ++step) {
      if (t < trajectory_[static_cast<std::size_t>(segment_ + 1)].stamp) return;
      ++segment_;
    }
  }
  const auto after = std::upper_bound(trajectory_.begin(), trajectory_.end(), t,
                                      [](TimeNs time, const StampedPose& s) { return time < s.stamp; });
  segment_ = static_cast<long>(after - trajectory_.begin()) - 1;
}

double TrajectoryCursor::fractionOf(TimeNs t) const {
  const StampedPose& before = trajectory_[static_cast<std::size_t>(segment_)];
  const StampedPose& after = trajectory_[static_cast<std::size_t>(segment_ + 1)];
  return static_cast<double>(t - before.stamp) / static_cast<double>(after.stamp - before.stamp);
}

Vec3 TrajectoryCursor::positionAt(TimeNs t) {
  seek(t);
  const long last = static_cast<long>(trajectory_.size()) - 1;
  if (segment_ < 0) return trajectory_.front().pose.position;
  if (segment_ >= last) return trajectory_.back().pose.position;
  const Vec3& a = trajectory_[static_cast<std::size_t>(segment_)].pose.position;
  const Vec3& b = trajectory_[static_cast<std::size_t>(segment_ + 1)].pose.position;
  // The position part of slopenav::interpolate.
  return a + fractionOf(t) * (b - a);
}

Pose TrajectoryCursor::poseAt(TimeNs t) {
  seek(t);
  const long last = static_cast<long>(trajectory_.size()) - 1;
  if (segment_ < 0) return trajectory_.front().pose;
  if (segment_ >= last) return trajectory_.back().pose;
  return interpolate(trajectory_[static_cast<std::size_t>(segment_)].pose,
                     trajectory_[static_cast<std::size_t>(segment_ + 1)].pose, fractionOf(t));
}

}  // namespace slopenav::mapping
