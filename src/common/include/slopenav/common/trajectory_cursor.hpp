#pragma once
// Poses along a stamped trajectory for many increasing times, without a binary search per
// query: the cursor remembers the samples around the last time and steps forward from them, and
// the slerp's arc between them. Its bracketing and interpolation are those of slopenav::poseAt,
// bit for bit.

#include <vector>

#include "slopenav/common/pose.hpp"

namespace slopenav {

class TrajectoryCursor {
 public:
  /// `trajectory`: non-empty, sorted by stamp; it must outlive the cursor.
  explicit TrajectoryCursor(const std::vector<StampedPose>& trajectory) : trajectory_(trajectory) {}

  /// Brackets t and returns the segment: -1 before the first sample, the last index at or after
  /// the last one, otherwise the index i with stamp(i) <= t < stamp(i + 1).
  long seek(TimeNs t);
  /// Where t lies in the current segment, in [0, 1) (after seek(t) found an inner segment).
  double fractionOf(TimeNs t) const;

  Vec3 positionAt(TimeNs t);
  Pose poseAt(TimeNs t);

 private:
  const std::vector<StampedPose>& trajectory_;
  long segment_ = 0;
  long arc_segment_ = -1;  // the segment `arc_` belongs to (-1: none yet)
  SlerpArc arc_;
};

}  // namespace slopenav
