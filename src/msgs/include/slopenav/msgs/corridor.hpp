#pragma once
// A safe flight corridor: one convex polyhedron {p : n_i . p <= d_i for every face i}, in the
// world frame. Produced by the planner's frontend, consumed by the MPC backend.

#include <vector>

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::msgs {

struct Halfspace {
  Vec3 normal = Vec3::UnitX();  ///< unit outward normal
  double offset = 0.0;          ///< d in n . p <= d

  /// Signed distance of p from the face plane: negative inside.
  double signedDistance(const Vec3& p) const { return normal.dot(p) - offset; }
};

struct Corridor {
  TimeNs stamp = 0;
  std::vector<Halfspace> faces;
  Vec3 seed = Vec3::Zero();  ///< the point the polyhedron was grown around

  /// True when p is inside every face by at least `margin` metres.
  bool contains(const Vec3& p, double margin = 0.0) const {
    for (const auto& f : faces) {
      if (f.signedDistance(p) > -margin) return false;
    }
    return !faces.empty();
  }
};

}  // namespace slopenav::msgs
