#include "slopenav/control/flatness.hpp"

#include <algorithm>
#include <cmath>

#include "slopenav/common/config.hpp"

namespace slopenav::control {

FlatnessConfig FlatnessConfig::fromYaml(const ConfigNode& node) {
  FlatnessConfig c;
  node.read("hover_throttle", c.hover_throttle, Range::open(0.0, 1.0));
  node.read("throttle_min", c.throttle_min, Range::closed(0.0, 1.0));
  node.read("throttle_max", c.throttle_max, Range::closed(0.0, 1.0));
  node.readDegrees("max_tilt_deg", c.max_tilt, Range{0.0, 80.0, true, false});
  node.read("min_vertical_acceleration", c.min_vertical_acceleration, Range{0.0, kGravity, true, false});
  node.readDegrees("max_roll_pitch_rate_deg", c.max_roll_pitch_rate, Range{0.0, 3600.0, true, false});
  node.readDegrees("max_yaw_rate_deg", c.max_yaw_rate, Range{0.0, 3600.0, true, false});
  node.read("yaw_gain", c.yaw_gain, Range::closed(0.0, 20.0));
  if (c.throttle_min >= c.throttle_max) node.fail("throttle_min", "must be below throttle_max");
  if (c.hover_throttle <= c.throttle_min || c.hover_throttle >= c.throttle_max) {
    node.fail("hover_throttle", "must lie between throttle_min and throttle_max");
  }
  return c;
}

FlatnessCommand bodyRatesFromFlatOutputs(const Vec3& acceleration, const Vec3& jerk, double yaw_reference,
                                         const Quat& attitude, const FlatnessConfig& config, TimeNs stamp) {
  FlatnessCommand out;
  const double yaw = yawOf(attitude);
  out.command.stamp = stamp;
  Vec3 t = acceleration + Vec3(0.0, 0.0, kGravity);
  if (t.z() < config.min_vertical_acceleration) {
    t.z() = config.min_vertical_acceleration;
    out.tilt_clamped = true;
  }
  const double horizontal = t.head<2>().norm();
  const double horizontal_max = std::tan(config.max_tilt) * t.z();
  if (horizontal > horizontal_max) {
    t.head<2>() *= horizontal_max / horizontal;
    out.tilt_clamped = true;
  }
  const double thrust = t.norm();
  const Vec3 z_b = t / thrust;
  const Vec3 x_c(std::cos(yaw), std::sin(yaw), 0.0);
  const Vec3 y_b = z_b.cross(x_c).normalized();  // regular: the tilt stays below 90 degrees
  const Vec3 x_b = y_b.cross(z_b);
  const Vec3 h_w = (jerk - z_b.dot(jerk) * z_b) / thrust;
  Vec3 rate(-h_w.dot(y_b), h_w.dot(x_b), config.yaw_gain * wrapAngle(yaw_reference - yaw) * z_b.z());
  const double roll_pitch = rate.head<2>().norm();
  if (roll_pitch > config.max_roll_pitch_rate) {
    rate.head<2>() *= config.max_roll_pitch_rate / roll_pitch;
    out.rate_clamped = true;
  }
  if (std::abs(rate.z()) > config.max_yaw_rate) {
    rate.z() = std::copysign(config.max_yaw_rate, rate.z());
    out.rate_clamped = true;
  }
  // Eq. 14 along the actual thrust axis (see the header): the planned vertical part of t.
  const double actual_vertical = std::max((attitude * Vec3::UnitZ()).z(), std::cos(config.max_tilt));
  const double throttle = config.throttleCoefficient() * t.z() / actual_vertical;
  out.command.throttle = std::clamp(throttle, config.throttle_min, config.throttle_max);
  out.throttle_clamped = out.command.throttle != throttle;
  out.command.body_rate = rate;
  out.thrust_direction = z_b;
  return out;
}

}  // namespace slopenav::control
