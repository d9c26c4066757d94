#include <gtest/gtest.h>

#include "../qp/allocation_counter.hpp"
#include "control_fixtures.hpp"

namespace slopenav::control {
namespace {

TEST(MpcControllerAllocation, TicksAllocateNothing) {
  // Tracking with a corridor that changes every 10 ticks, then the fallbacks: after the first tick
  // nothing is allocated (the corridor stays within the face capacity).
  const ControllerConfig config;
  MpcController mpc(config);
  testing::LaggedVehicle vehicle;
  msgs::Corridor corridor = testing::boxCorridor(Vec3(-1, -1, -1), Vec3(3, 1, 1));
  corridor.faces.reserve(static_cast<std::size_t>(config.mpc.corridor_face_capacity));
  msgs::ReferencePath path = testing::straightPath(Vec3::Zero(), Vec3(2.5, 0.5, 0.2), 2.0);
  long before = 0;
  for (int tick = 0; tick < 200; ++tick) {
    const TimeNs now = fromSeconds(tick * 0.01);
    if (tick == 1) before = slopenav::testing::allocationCount();
    if (tick % 10 == 0) {
      corridor.faces.resize(6);
      corridor.faces.push_back({Vec3(0.6, 0.8, 0.0), 1.0 + 0.01 * tick});
      corridor.faces.push_back({Vec3(0.0, -0.6, 0.8), 0.8});
    }
    corridor.stamp = now;
    path.stamp = now;
    const Command& cmd = mpc.track(testing::odometryOf(vehicle.state, now), path, corridor, now);
    vehicle.step(cmd, 0.01);
  }
  const TimeNs now = fromSeconds(2.0);
  mpc.brake(testing::odometryOf(vehicle.state, now), mpc.lastValidCorridor(), now);
  mpc.brake(testing::odometryOf(vehicle.state, now), nullptr, now);
  mpc.track(testing::odometryOf(vehicle.state, now - fromSeconds(1.0)), path, corridor, now);
  EXPECT_EQ(slopenav::testing::allocationCount(), before);
}

}  // namespace
}  // namespace slopenav::control
