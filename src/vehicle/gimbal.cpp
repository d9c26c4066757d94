#include "slopenav/vehicle/gimbal.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slopenav::vehicle {

GimbalParams GimbalParams::fromYaml(const ConfigNode& node) {
  GimbalParams p;
  node.readDegrees("min_pitch_deg", p.min_pitch, Range::closed(-180.0, 180.0));
  node.readDegrees("max_pitch_deg", p.max_pitch, Range::closed(-180.0, 180.0));
  node.readDegrees("max_rate_deg_s", p.max_rate, Range{0.0, 3600.0, true, false});
  node.readDegrees("initial_pitch_deg", p.initial_pitch, Range::closed(-180.0, 180.0));
  if (p.max_pitch <= p.min_pitch) node.fail("max_pitch_deg", "must exceed min_pitch_deg");
  if (p.initial_pitch < p.min_pitch || p.initial_pitch > p.max_pitch) {
    node.fail("initial_pitch_deg", "must lie within [min_pitch_deg, max_pitch_deg]");
  }
  return p;
}

Gimbal::Gimbal(const GimbalParams& params)
    : params_(params), pitch_(params.initial_pitch), target_(params.initial_pitch) {}

void Gimbal::step(double channel, double dt_s) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("Gimbal::step: dt must be >= 0");
  if (std::isfinite(channel)) {
    const double c = std::clamp(channel, -1.0, 1.0);
    target_ = params_.min_pitch + 0.5 * (c + 1.0) * (params_.max_pitch - params_.min_pitch);
  } else {
    ++rejected_channels_;
  }
  const double max_step = params_.max_rate * dt_s;
  pitch_ += std::clamp(target_ - pitch_, -max_step, max_step);
}

Quat Gimbal::cameraInBody() const {
  // Looking up (positive elevation) is a negative rotation about the FLU y axis.
  return Quat(Eigen::AngleAxisd(-pitch_, Vec3::UnitY()));
}

}  // namespace slopenav::vehicle
