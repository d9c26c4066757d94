// Builds the navigation stack from the installed headers, libraries and configuration, stands it
// still for two seconds on an IMU that reports in g (as the Mid-360's does), and checks what a
// user would: the odometry initialises, the unit is found, and every MPC tick commands a level
// hover within the throttle range. Exits non-zero, saying why, otherwise.

#include <cmath>
#include <cstdio>
#include <memory>

#include "slopenav/msgs/mid360_pattern.hpp"
#include "slopenav/nav/navigation_stack.hpp"

using namespace slopenav;

int main() {
  const nav::NavConfig config = nav::NavConfig::load(CONFIG_DIR);
  nav::NavigationStack stack(config, std::make_shared<msgs::Mid360Pattern>());
  int commands = 0;
  for (TimeNs t = 0; t <= fromSeconds(2.0); t += fromSeconds(0.005)) {
    msgs::ImuSample sample;
    sample.stamp = t;
    sample.linear_acceleration = Vec3(0.0, 0.0, 1.0);  // at rest, in g
    stack.onImu(sample);
    if (const auto command = stack.tick(t)) {
      ++commands;
      const double throttle = command->command.throttle;
      if (!(throttle >= 0.0 && throttle <= 1.0) || command->command.body_rate.norm() > 1e-6) {
        std::fprintf(stderr, "consumer: tick at %lld ns commanded throttle %g, rates %g rad/s\n",
                     static_cast<long long>(t), throttle, command->command.body_rate.norm());
        return 1;
      }
    }
  }
  if (!stack.lio().initialised() || stack.lio().accelUnit() != lio::AccelUnit::StandardGravity) {
    std::fprintf(stderr, "consumer: the LIO did not initialise on a static IMU in g\n");
    return 1;
  }
  if (commands < 150) {
    std::fprintf(stderr, "consumer: %d commands in 2 s (the MPC runs at 100 Hz)\n", commands);
    return 1;
  }
  std::printf("consumer: %d commands, LIO initialised, accelerometer in g\n", commands);
  return 0;
}
