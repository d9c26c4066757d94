#pragma once
// The pilot's remote controller, normalised (mavros RCIn after calibration).
//
// Sticks are expressed in the vehicle's yaw frame, FLU: a positive `forward` asks to fly
// forward, `left` to the left, `up` to climb, `yaw` to turn counter-clockwise seen from above.
// An adapter from raw PWM maps (pwm - 1500) / 450 with the transmitter's channel signs.

#include <cstdint>

#include "slopenav/common/time.hpp"

namespace slopenav::msgs {

enum class FlightMode : std::uint8_t {
  Manual,    ///< sticks drive the vehicle directly, no obstacle avoidance
  Assisted,  ///< sticks set the local goal; the planner keeps the vehicle safe
};

struct JoystickCommand {
  TimeNs stamp = 0;
  double forward = 0.0;  ///< [-1, 1]
  double left = 0.0;     ///< [-1, 1]
  double up = 0.0;       ///< [-1, 1]
  double yaw = 0.0;      ///< [-1, 1]
  FlightMode mode = FlightMode::Assisted;
  int gain_level = 0;         ///< speed gain switch position: 0, 1 or 2
  double gimbal_pitch = 0.0;  ///< camera gimbal channel, [-1, 1] (down to up)
};

}  // namespace slopenav::msgs
