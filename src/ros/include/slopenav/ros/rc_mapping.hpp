#pragma once
// The pilot's transmitter, channel by channel: raw channels (RC PWM or joystick axes) to the
// stack's normalized sticks and switches, and back (the simulator publishes its pilot's sticks as
// a receiver would). No ROS types: the same mapping serves any middleware.
//
// A stick's PWM is read as (pwm - pwm_center) / pwm_half_range, sign-flipped for a reversed
// channel, zeroed inside the deadband and clamped to [-1, 1]. A channel outside the valid PWM
// window (a receiver's failsafe value, a dead channel) is no stick position at all: that stick is
// passed as NaN, so the stack counts invalid sticks and brakes and holds, as in simulation.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "slopenav/common/time.hpp"
#include "slopenav/msgs/joystick.hpp"
#include "slopenav/ros/ros_config.hpp"

namespace slopenav::ros {

/// The sticks of one RC message; nullopt when it carries fewer channels than the map needs.
std::optional<msgs::JoystickCommand> sticksFromPwm(std::span<const std::uint16_t> channels, TimeNs stamp,
                                                   const RcConfig& config);
/// The sticks of one joystick message (axes in [-1, 1], the same channel numbers as axis
/// numbers; the mode axis above 0 is assisted, the gain axis' thirds are the gain levels).
std::optional<msgs::JoystickCommand> sticksFromAxes(std::span<const float> axes, TimeNs stamp,
                                                    const RcConfig& config);
/// The PWM channels a receiver would report for these sticks (inverse of sticksFromPwm up to
/// the deadband and the microsecond rounding).
std::vector<std::uint16_t> pwmFromSticks(const msgs::JoystickCommand& sticks, const RcConfig& config);

}  // namespace slopenav::ros
