#include "slopenav/eval/assistant.hpp"

namespace slopenav::eval {

nav::NavConfig NavAssistant::localizedFor(nav::NavConfig config, const NavAssistantOptions& options) {
  if (options.ground_truth_odometry) config.settings.localization = nav::Localization::External;
  return config;
}

NavAssistant::NavAssistant(nav::NavConfig config, std::shared_ptr<const msgs::BeamPattern> pattern,
                           const NavAssistantOptions& options)
    : options_(options),
      stack_(localizedFor(std::move(config), options), std::move(pattern)),
      truth_registration_(stack_.config().lio.extrinsics.lidar_in_body),
      cloud_(options.cloud_voxel) {}

TimeNs NavAssistant::commandLatency() const {
  return options_.inject_latency ? fromSeconds(stack_.timings().mpc.last() * 1e-3) : 0;
}

void NavAssistant::deliverDueFrames(TimeNs now) {
  while (!frames_in_flight_.empty() && frames_in_flight_.front().first <= now) {
    msgs::LidarFrame frame = std::move(frames_in_flight_.front().second);
    frames_in_flight_.pop_front();
    if (options_.ground_truth_odometry) {
      truth_registration_.addFrame(std::move(frame));
    } else {
      stack_.onLidarFrame(std::move(frame));
    }
  }
}

void NavAssistant::onOutputs(const sim::SensorOutputs& outputs, const sim::Simulator& sim) {
  if (outputs.imu) {
    if (options_.ground_truth_odometry) {
      msgs::Odometry truth = sim.truthOdometry();
      truth.stamp = outputs.imu->stamp;
      truth.source = msgs::OdometrySource::GroundTruth;
      stack_.onOdometry(truth);
      truth_registration_.addTruth(truth);
    }
    stack_.onImu(*outputs.imu);
  }
  if (outputs.lidar) {
    // The pipeline's latency: the previous frame's LIO and map time (zero without injection).
    const auto& t = stack_.timings();
    const double delay_ms = options_.inject_latency ? t.lio_scan.last() + t.map.last() : 0.0;
    frames_in_flight_.emplace_back(sim.now() + fromSeconds(delay_ms * 1e-3), *outputs.lidar);
  }
  deliverDueFrames(sim.now());
  while (auto frame = truth_registration_.takeRegistered()) stack_.onRegisteredFrame(std::move(*frame));
  if (outputs.joystick) stack_.onJoystick(*outputs.joystick);
  if (auto frame = stack_.takeRegisteredFrame()) {
    for (const auto& p : frame->points) cloud_.add(p.position);
  }
}

}  // namespace slopenav::eval
