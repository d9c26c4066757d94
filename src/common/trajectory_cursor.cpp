#include "slopenav/common/trajectory_cursor.hpp"

#include <algorithm>

namespace slopenav {

long TrajectoryCursor::seek(TimeNs t) {
  const long last = static_cast<long>(trajectory_.size()) - 1;
  if (t <= trajectory_.front().stamp) return segment_ = -1;
  if (t >= trajectory_.back().stamp) return segment_ = last;
  // Queries come in time order: try the current segment and the next few before searching.
  if (segment_ >= 0 && segment_ < last && trajectory_[static_cast<std::size_t>(segment_)].stamp <= t) {
    for (int step = 0; step < 4 && segment_ < last; ++step) {
      if (t < trajectory_[static_cast<std::size_t>(segment_ + 1)].stamp) return segment_;
      ++segment_;
    }
  }
  const auto after = std::upper_bound(trajectory_.begin(), trajectory_.end(), t,
                                      [](TimeNs time, const StampedPose& s) { return time < s.stamp; });
  return segment_ = static_cast<long>(after - trajectory_.begin()) - 1;
}

double TrajectoryCursor::fractionOf(TimeNs t) const {
  const StampedPose& before = trajectory_[static_cast<std::size_t>(segment_)];
  const StampedPose& after = trajectory_[static_cast<std::size_t>(segment_ + 1)];
  return static_cast<double>(t - before.stamp) / static_cast<double>(after.stamp - before.stamp);
}

Vec3 TrajectoryCursor::positionAt(TimeNs t) {
  const long segment = seek(t);
  if (segment < 0) return trajectory_.front().pose.position;
  if (segment >= static_cast<long>(trajectory_.size()) - 1) return trajectory_.back().pose.position;
  const Vec3& a = trajectory_[static_cast<std::size_t>(segment)].pose.position;
  const Vec3& b = trajectory_[static_cast<std::size_t>(segment + 1)].pose.position;
  // The position part of slopenav::interpolate.
  return a + fractionOf(t) * (b - a);
}

Pose TrajectoryCursor::poseAt(TimeNs t) {
  const long segment = seek(t);
  if (segment < 0) return trajectory_.front().pose;
  if (segment >= static_cast<long>(trajectory_.size()) - 1) return trajectory_.back().pose;
  const Pose& a = trajectory_[static_cast<std::size_t>(segment)].pose;
  const Pose& b = trajectory_[static_cast<std::size_t>(segment + 1)].pose;
  if (segment != arc_segment_) {
    arc_ = SlerpArc::between(a.orientation, b.orientation);
    arc_segment_ = segment;
  }
  // slopenav::interpolate with the arc set up once per segment.
  const double s = fractionOf(t);
  return {a.position + s * (b.position - a.position), arc_.at(a.orientation, b.orientation, s)};
}

}  // namespace slopenav
