#include "slopenav/ros/rc_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slopenav::ros {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double stick(double normalized, bool reversed, double deadband) {
  const double x = std::clamp(reversed ? -normalized : normalized, -1.0, 1.0);
  return std::fabs(x) < deadband ? 0.0 : x;
}

// Reads channels through `normalized(channel)`, which gives the channel in [-1, 1] or NaN when
// it holds no valid position; the switches' thresholds are given in the same normalized units.
template <typename Normalized>
msgs::JoystickCommand sticksOf(TimeNs stamp, const RcConfig& c, double assisted_above, double gain_1_above,
                               double gain_2_above, Normalized normalized) {
  const auto read = [&](int channel, bool reversed) {
    const double x = normalized(channel);
    return std::isnan(x) ? kNaN : stick(x, reversed, c.deadband);
  };
  msgs::JoystickCommand j;
  j.stamp = stamp;
  j.forward = read(c.forward_channel, c.forward_reversed);
  j.left = read(c.left_channel, c.left_reversed);
  j.up = read(c.up_channel, c.up_reversed);
  j.yaw = read(c.yaw_channel, c.yaw_reversed);
  // A switch without a valid position reads as manual: the pilot's own control wins.
  const double mode = normalized(c.mode_channel);
  j.mode = !std::isnan(mode) && mode > assisted_above ? msgs::FlightMode::Assisted : msgs::FlightMode::Manual;
  const double gain = normalized(c.gain_channel);
  j.gain_level = std::isnan(gain) ? 0 : gain > gain_2_above ? 2 : gain > gain_1_above ? 1 : 0;
  const double gimbal = normalized(c.gimbal_channel);
  j.gimbal_pitch = std::isnan(gimbal) ? 0.0 : std::clamp(gimbal, -1.0, 1.0);
  return j;
}

}  // namespace

std::optional<msgs::JoystickCommand> sticksFromPwm(std::span<const std::uint16_t> channels, TimeNs stamp,
                                                   const RcConfig& c) {
  if (channels.size() < static_cast<std::size_t>(c.channelsNeeded())) return std::nullopt;
  const auto toNormalized = [&](double pwm) { return (pwm - c.pwm_center) / c.pwm_half_range; };
  return sticksOf(stamp, c, toNormalized(c.assisted_above_pwm), toNormalized(c.gain_1_above_pwm),
                  toNormalized(c.gain_2_above_pwm), [&](int channel) {
                    const double pwm = channels[static_cast<std::size_t>(channel - 1)];
                    return pwm < c.pwm_valid_min || pwm > c.pwm_valid_max ? kNaN : toNormalized(pwm);
                  });
}

std::optional<msgs::JoystickCommand> sticksFromAxes(std::span<const float> axes, TimeNs stamp,
                                                    const RcConfig& c) {
  if (axes.size() < static_cast<std::size_t>(c.channelsNeeded())) return std::nullopt;
  return sticksOf(stamp, c, 0.0, -1.0 / 3.0, 1.0 / 3.0, [&](int channel) {
    const double x = axes[static_cast<std::size_t>(channel - 1)];
    return std::isfinite(x) && std::fabs(x) <= 1.0 + 1e-6 ? x : kNaN;
  });
}

std::vector<std::uint16_t> pwmFromSticks(const msgs::JoystickCommand& j, const RcConfig& c) {
  std::vector<std::uint16_t> channels(static_cast<std::size_t>(c.channelsNeeded()),
                                      static_cast<std::uint16_t>(std::lround(c.pwm_center)));
  const auto set = [&](int channel, double normalized) {
    const double pwm = c.pwm_center + std::clamp(normalized, -1.0, 1.0) * c.pwm_half_range;
    channels[static_cast<std::size_t>(channel - 1)] = static_cast<std::uint16_t>(std::lround(pwm));
  };
  set(c.forward_channel, c.forward_reversed ? -j.forward : j.forward);
  set(c.left_channel, c.left_reversed ? -j.left : j.left);
  set(c.up_channel, c.up_reversed ? -j.up : j.up);
  set(c.yaw_channel, c.yaw_reversed ? -j.yaw : j.yaw);
  // Switches sit well inside their positions' PWM bands.
  const auto pwmToNormalized = [&](double pwm) { return (pwm - c.pwm_center) / c.pwm_half_range; };
  const double high =
      pwmToNormalized(c.assisted_above_pwm) + 0.5 * (1.0 - pwmToNormalized(c.assisted_above_pwm));
  const double low =
      pwmToNormalized(c.assisted_above_pwm) - 0.5 * (1.0 + pwmToNormalized(c.assisted_above_pwm));
  set(c.mode_channel, j.mode == msgs::FlightMode::Assisted ? high : low);
  const double g1 = pwmToNormalized(c.gain_1_above_pwm), g2 = pwmToNormalized(c.gain_2_above_pwm);
  set(c.gain_channel, j.gain_level >= 2   ? 0.5 * (g2 + 1.0)
                      : j.gain_level == 1 ? 0.5 * (g1 + g2)
                                          : 0.5 * (g1 - 1.0));
  set(c.gimbal_channel, j.gimbal_pitch);
  return channels;
}

}  // namespace slopenav::ros
