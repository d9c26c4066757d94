#pragma once
// The FPV camera's pitch gimbal (the `gimbal` section of config/vehicle.yaml).
//
// The pilot's gimbal channel in [-1, 1] selects an absolute pitch between min_pitch (channel
// -1, looking down) and max_pitch (channel +1); the gimbal slews toward it at max_rate.
// Pitch is the camera's elevation: positive looks up. A non-finite channel holds the current
// target and is counted.

#include <cstdint>

#include "slopenav/common/config.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::vehicle {

struct GimbalParams {
  double min_pitch = degToRad(-90.0);  ///< rad (yaml: min_pitch_deg)
  double max_pitch = degToRad(30.0);   ///< rad (yaml: max_pitch_deg)
  double max_rate = degToRad(90.0);    ///< rad/s (yaml: max_rate_deg_s)
  double initial_pitch = 0.0;          ///< rad (yaml: initial_pitch_deg)

  static GimbalParams fromYaml(const ConfigNode& node);
};

class Gimbal {
 public:
  explicit Gimbal(const GimbalParams& params);

  /// Advances dt_s seconds toward the pitch the channel selects.
  void step(double channel, double dt_s);

  double pitch() const { return pitch_; }         ///< rad
  double targetPitch() const { return target_; }  ///< rad
  /// Camera orientation in the body frame (camera x = optical axis, FLU).
  Quat cameraInBody() const;
  std::uint64_t rejectedChannels() const { return rejected_channels_; }

 private:
  GimbalParams params_;
  double pitch_;
  double target_;
  std::uint64_t rejected_channels_ = 0;
};

}  // namespace slopenav::vehicle
