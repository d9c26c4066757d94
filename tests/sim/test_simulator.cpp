#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sim_fixture.hpp"
#include "slopenav/sim/unassisted_flight.hpp"

using namespace slopenav;
using namespace slopenav::sim;

namespace {

// Steps with the current command for `seconds`, counting what the sensors produced.
struct Counts {
  int imu = 0, lidar = 0, joystick = 0;
  std::size_t lidar_points = 0;
};
Counts run(Simulator& sim, double seconds) {
  Counts c;
  const TimeNs end = sim.now() + fromSeconds(seconds);
  while (sim.now() < end) {
    sim.step();
    const SensorOutputs out = sim.takeOutputs();
    c.imu += out.imu.has_value();
    c.joystick += out.joystick.has_value();
    if (out.lidar) {
      ++c.lidar;
      c.lidar_points += out.lidar->points.size();
    }
  }
  return c;
}

}  // namespace

TEST(Simulator, SensorRatesAreThoseOfTheRealDrone) {
  Simulator sim(fixture::scenarioFromText("sim_rates", fixture::kRopeScenario), fixture::config(), 1);
  const Counts c = run(sim, 2.0);
  EXPECT_EQ(c.imu, 400);      // 200 Hz
  EXPECT_EQ(c.lidar, 60);     // 30 Hz
  EXPECT_EQ(c.joystick, 20);  // 10 Hz
  // 200,000 points per second, invalid returns included.
  EXPECT_NEAR(static_cast<double>(c.lidar_points), 400000.0, 400000.0 * 0.002);
}

TEST(Simulator, HoversInPlaceAtTheHoverThrottle) {
  Simulator sim(fixture::scenarioFromText("sim_hover", fixture::kRopeScenario), fixture::config(), 1);
  const Vec3 start = sim.truthState().position;
  run(sim, 5.0);
  EXPECT_LT((sim.truthState().position - start).norm(), 0.05);
  EXPECT_TRUE(sim.contacts().empty());
  EXPECT_NEAR(sim.proximity().centre_distance, 1.5, 0.05);  // the ground below
}

TEST(Simulator, FramesArePublishedAfterTheirEndWithTheirTimeBase) {
  Simulator sim(fixture::scenarioFromText("sim_frames", fixture::kRopeScenario), fixture::config(), 1);
  const TimeNs period = sim.lidar().framePeriod();
  const auto& pattern = sim.lidar().pattern();
  for (int i = 0; i < 5;) {
    sim.step();
    if (auto frame = sim.takeOutputs().lidar) {
      // Frame i covers [i T, (i + 1) T); its time base is its first firing.
      const TimeNs begin = i * period, end = begin + period;
      EXPECT_EQ(frame->timebase_ns, pattern.firingTime(pattern.firstFiringAtOrAfter(begin)));
      EXPECT_GE(sim.now(), end);
      EXPECT_LT(sim.now(), end + sim.physicsPeriod());
      EXPECT_LT(frame->timebase_ns + frame->points.back().offset_time_ns, end);
      ++i;
    }
  }
}

TEST(Simulator, SameSeedSameBytesOtherSeedOtherNoise) {
  const Scenario scenario = fixture::scenarioFromText("sim_det", fixture::kRopeScenario);
  auto record = [&](std::uint64_t seed) {
    Simulator sim(scenario, fixture::config(), seed);
    std::vector<msgs::LidarPoint> points;
    std::vector<double> imu;
    sim::flyUnassisted(sim, fromSeconds(1.0), 100.0, [&](const Simulator&, const SensorOutputs& out) {
      if (out.lidar) points.insert(points.end(), out.lidar->points.begin(), out.lidar->points.end());
      if (out.imu) imu.push_back(out.imu->linear_acceleration.z());
    });
    return std::make_pair(points, imu);
  };
  const auto a = record(7), b = record(7), c = record(8);
  ASSERT_EQ(a.first.size(), b.first.size());
  EXPECT_EQ(0, std::memcmp(a.first.data(), b.first.data(), a.first.size() * sizeof(msgs::LidarPoint)));
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.second, c.second);
}

TEST(Simulator, FlyingIntoAThinRopeIsAContactWithTheRope) {
  std::string yaml = fixture::kRopeScenario;
  // The pilot pushes forward, through the rope 3 m ahead.
  yaml += "  segments:\n    - {start_s: 1, duration_s: 6, forward: 0.6, left: 0, up: 0, yaw: 0}\n";
  Simulator sim(fixture::scenarioFromText("sim_rope", yaml), fixture::config(), 1);
  sim::flyUnassisted(sim, fromSeconds(8.0), 100.0, {});
  ASSERT_FALSE(sim.contacts().empty());
  const Contact& c = sim.contacts().front();
  EXPECT_EQ(c.kind, world::ObjectKind::WireRope);
  // The first contact happens when the body's front reaches the rope, not its centre.
  EXPECT_GT(c.drone_position.x(), 3.0 - 0.35);
  EXPECT_LT(c.drone_position.x(), 3.0);
  EXPECT_NEAR(c.point.x(), 3.0, 0.02);
}

TEST(Simulator, StopOnCollisionEndsTheFlightAtTheFirstContactAndOtherwiseItFliesOn) {
  std::string yaml = fixture::kRopeScenario;
  yaml += "  segments:\n    - {start_s: 1, duration_s: 6, forward: 0.6, left: 0, up: 0, yaw: 0}\n";
  const Scenario scenario = fixture::scenarioFromText("sim_rope_stop", yaml);
  for (const bool stop : {true, false}) {
    SCOPED_TRACE(stop ? "stop_on_collision" : "continue");
    SimulatorConfig c = fixture::config();
    c.settings.stop_on_collision = stop;
    Simulator sim(scenario, c, 1);
    sim::flyUnassisted(sim, fromSeconds(8.0), 100.0, {});
    ASSERT_FALSE(sim.contacts().empty());
    const TimeNs first_contact = sim.contacts().front().time;
    if (stop) {
      EXPECT_TRUE(sim.finished());
      EXPECT_EQ(sim.contacts().size(), 1u);
      // It ends at the contact check that found it.
      EXPECT_LE(sim.now() - first_contact, periodOf(c.settings.contact_check_rate_hz));
      const TimeNs ended = sim.now();
      sim.step();
      EXPECT_EQ(sim.now(), ended);  // a finished simulator no longer advances
    } else {
      EXPECT_FALSE(sim.finished());
      EXPECT_EQ(sim.now(), fromSeconds(8.0));
    }
  }
}

TEST(Simulator, ThePilotSeesTheActorsWhereTheyAreAtEachTick) {
  std::string yaml = fixture::kRopeScenario;
  // A person walks across the drone's nose, 3 m ahead; the pilot pushes toward it, with no lag
  // in the hands so the sticks are the aim itself. The drone, with no controller, keeps hovering.
  yaml += "  skill: {reaction_time_s: 0}\n";
  yaml += "  segments: [{start_s: 0, duration_s: 5, push_toward_actor: 0}]\n";
  yaml += "actors:\n  - {type: person, path: [{p: [3, -4, 0]}, {p: [3, 4, 0]}], speed_mps: 2}\n";
  Simulator sim(fixture::scenarioFromText("sim_push_actor", yaml), fixture::config(), 1);
  std::vector<double> left;
  while (sim.now() < fromSeconds(4.0)) {
    const TimeNs t = sim.now();
    const vehicle::QuadrotorState seen = sim.truthState();
    sim.step();
    if (auto joystick = sim.takeOutputs().joystick) {
      const Vec3 person = world::shapeAt(sim.world().actors.at(0), t).bound_center;
      const Vec3 aim =
          (yawRotation(yawOf(seen.orientation)).conjugate() * (person - seen.position)).normalized();
      EXPECT_NEAR(joystick->forward, aim.x(), 1e-9);
      EXPECT_NEAR(joystick->left, aim.y(), 1e-9);
      EXPECT_NEAR(joystick->up, aim.z(), 1e-9);
      left.push_back(joystick->left);
    }
  }
  ASSERT_EQ(left.size(), 40u);
  EXPECT_LT(left.front(), -0.7);  // toward the person on the right at the start...
  EXPECT_GT(left.back(), 0.7);    // ...and on the left once it has crossed
}

TEST(Simulator, ADroneStandingOnTheGroundTakesOffOnlyWhenItsThrustLiftsItAndATouchdownIsAContact) {
  std::string yaml = fixture::kRopeScenario;
  yaml.replace(yaml.find("on_ground: false"), std::string("on_ground: false").size(), "on_ground: true");
  Simulator sim(fixture::scenarioFromText("sim_ground", yaml), fixture::config(), 1);
  const auto& body = fixture::config().vehicle.vehicle.quadrotor;
  // It stands on its gear on the flat ground (z = 0), level, and at idle it stays there: the IMU
  // reads one g up and nothing else, and standing is not a contact.
  ASSERT_TRUE(sim.landed());
  EXPECT_FALSE(sim.airborne());
  EXPECT_NEAR(sim.truthState().position.z(), body.landing_gear_height_m, 0.01);
  msgs::BodyRateThrust idle;
  idle.throttle = 0.05;
  sim.setCommand(idle);
  Vec3 specific_force = Vec3::Zero();
  int samples = 0;
  for (int i = 0; i < 1000; ++i) {
    sim.step();
    if (auto imu = sim.takeOutputs().imu) {
      specific_force += imu->linear_acceleration;
      ++samples;
    }
  }
  EXPECT_TRUE(sim.landed());
  EXPECT_NEAR(sim.truthState().position.z(), body.landing_gear_height_m, 0.01);
  EXPECT_NEAR((specific_force / samples - Vec3(0, 0, kGravity)).norm(), 0.0, 0.1);
  EXPECT_TRUE(sim.contacts().empty());
  // More thrust than weight lifts it; once it has risen its own size it is airborne.
  msgs::BodyRateThrust climb;
  climb.throttle = 1.2 * body.hoverThrottle();
  sim.setCommand(climb);
  for (int i = 0; i < 3000 && !sim.airborne(); ++i) sim.step();
  EXPECT_FALSE(sim.landed());
  EXPECT_TRUE(sim.airborne());
  // Motors cut: it falls back, and the touchdown is a contact with the ground.
  msgs::BodyRateThrust cut;
  cut.throttle = 0.0;
  sim.setCommand(cut);
  for (int i = 0; i < 3000 && !sim.landed(); ++i) sim.step();
  EXPECT_TRUE(sim.landed());
  ASSERT_EQ(sim.contacts().size(), 1u);
  EXPECT_EQ(sim.contacts()[0].kind, world::ObjectKind::Terrain);
}
