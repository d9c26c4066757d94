#pragma once
// The reference path of the planner's frontend (the paper's Algorithm 1): P = P_inf followed by
// P_no_inf, as a polyline in the world frame.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::msgs {

struct ReferencePath {
  TimeNs stamp = 0;
  /// Polyline vertices. Vertices [0, no_inflation_begin) are P_inf, the escape from inflation
  /// (empty when the drone starts in No Inflation); the rest is P_no_inf.
  std::vector<Vec3> points;
  std::size_t no_inflation_begin = 0;
  Vec3 goal = Vec3::Zero();      ///< final local goal (end of P_no_inf)
  double yaw_reference = 0.0;    ///< psi_r of eq. (10), radians
  double reference_speed = 0.0;  ///< v_r, m/s: the speed the MPC samples the path at
};

}  // namespace slopenav::msgs
