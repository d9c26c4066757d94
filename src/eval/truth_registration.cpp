#include "slopenav/eval/truth_registration.hpp"

namespace slopenav::eval {

namespace {
constexpr TimeNs kTruthHistory = kNsPerSecond / 2;
}

void TruthRegistration::addTruth(const msgs::Odometry& truth) {
  body_poses_.push_back({truth.stamp, {truth.position, truth.orientation}});
  while (!body_poses_.empty() && body_poses_.front().stamp < truth.stamp - kTruthHistory)
    body_poses_.pop_front();
}

void TruthRegistration::addFrame(msgs::LidarFrame frame) { frames_.push_back(std::move(frame)); }

std::optional<msgs::RegisteredFrame> TruthRegistration::takeRegistered() {
  if (frames_.empty() || body_poses_.empty()) return std::nullopt;
  const msgs::LidarFrame& frame = frames_.front();
  const TimeNs end = frame.timebase_ns + (frame.points.empty() ? 0 : frame.points.back().offset_time_ns);
  if (body_poses_.back().stamp < end) return std::nullopt;

  msgs::RegisteredFrame out;
  out.timebase_ns = frame.timebase_ns;
  out.stamp = end;
  out.source = msgs::OdometrySource::GroundTruth;
  for (const auto& body : body_poses_) {
    if (body.stamp + kNsPerSecond / 20 >= frame.timebase_ns && body.stamp - kNsPerSecond / 20 <= end) {
      out.sensor_trajectory.push_back({body.stamp, body.pose.compose(lidar_in_body_)});
    }
  }
  for (const auto& p : frame.points) {
    if (msgs::isInvalidReturn(p)) {
      out.invalid.push_back({p.offset_time_ns, p.line});
      continue;
    }
    const Pose sensor = out.sensorPoseAt(frame.timebase_ns + p.offset_time_ns);
    out.points.push_back({sensor.apply(Vec3(p.x, p.y, p.z)).cast<float>(), p.offset_time_ns});
  }
  frames_.pop_front();
  return out;
}

}  // namespace slopenav::eval
