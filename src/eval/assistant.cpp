#include "slopenav/eval/assistant.hpp"

namespace slopenav::eval {

void NavAssistant::onOutputs(const sim::SensorOutputs& outputs, const sim::Simulator& sim) {
  if (outputs.imu) {
    if (stack_.config().settings.ground_truth_odometry) {
      msgs::Odometry truth = sim.truthOdometry();
      truth.stamp = outputs.imu->stamp;
      stack_.onTruthOdometry(truth);
    }
    stack_.onImu(*outputs.imu);
  }
  if (outputs.lidar) stack_.onLidarFrame(*outputs.lidar);
  if (outputs.joystick) stack_.onJoystick(*outputs.joystick);
  if (auto frame = stack_.takeRegisteredFrame()) {
    for (const auto& p : frame->points) cloud_.add(p.position);
  }
}

}  // namespace slopenav::eval
