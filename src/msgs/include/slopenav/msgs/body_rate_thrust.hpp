#pragma once
// The command sent to the autopilot (mavros AttitudeTarget with the attitude ignored).

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::msgs {

struct BodyRateThrust {
  TimeNs stamp = 0;
  Vec3 body_rate = Vec3::Zero();  ///< (p, q, r) about body x, y, z (FLU), rad/s
  double throttle = 0.0;          ///< collective throttle, [0, 1]
};

}  // namespace slopenav::msgs
