#pragma once
// Poses along a frame's sensor trajectory for many increasing times, without a binary search
// per point. Gives exactly what RegisteredFrame::sensorPoseAt gives (same bracketing, same
// interpolation), which the tests check.

#include <vector>

#include "slopenav/common/pose.hpp"

namespace slopenav::mapping {

class TrajectoryCursor {
 public:
  /// `trajectory`: non-empty, sorted by stamp; it must outlive the cursor.
  explicit TrajectoryCursor(const std::vector<StampedPose>& trajectory) : trajectory_(trajectory) {}

  Vec3 positionAt(TimeNs t);
  Pose poseAt(TimeNs t);

 private:
  // After seek(t): t is before the first sample (segment_ < 0), after the last one
  // (segment_ == last index), or in [stamp(segment_), stamp(segment_ + 1)).
  void seek(TimeNs t);
  double fractionOf(TimeNs t) const;

  const std::vector<StampedPose>& trajectory_;
  long segment_ = 0;
};

}  // namespace slopenav::mapping
