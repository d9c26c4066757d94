#include <gtest/gtest.h>

#include <map>

#include "slopenav/msgs/mid360_pattern.hpp"
#include "slopenav/ros/conversions.hpp"
#include "slopenav/ros/rc_mapping.hpp"
#include "slopenav/ros/replay.hpp"
#include "slopenav/ros/stack_adapter.hpp"

using namespace slopenav;
namespace adapter = slopenav::ros;

namespace {

// Keeps every message the adapter publishes, by topic.
struct CollectingSink final : adapter::OutputSink {
  std::map<std::string, int> count;
  std::vector<mavros_msgs::AttitudeTarget> setpoints;
  void publish(const std::string& t, const mavros_msgs::AttitudeTarget& m) override {
    ++count[t];
    setpoints.push_back(m);
  }
  void publish(const std::string& t, const nav_msgs::Odometry&) override { ++count[t]; }
  void publish(const std::string& t, const tf2_msgs::TFMessage&) override { ++count[t]; }
  void publish(const std::string& t, const sensor_msgs::PointCloud2&) override { ++count[t]; }
  void publish(const std::string& t, const visualization_msgs::Marker&) override { ++count[t]; }
  void publish(const std::string& t, const std_msgs::String&) override { ++count[t]; }
};

struct Fixture {
  nav::NavConfig nav = nav::NavConfig::load(SLOPENAV_CONFIG_DIR);
  adapter::RosConfig config = adapter::RosConfig::load(SLOPENAV_CONFIG_DIR);
  CollectingSink sink;
  adapter::StackAdapter stack{nav, config, std::make_shared<msgs::Mid360Pattern>(), sink};
  TimeNs t = fromSeconds(1000.0);

  // A drone standing still for `seconds`: the IMU in g at 200 Hz, the RC at 10 Hz.
  void standStill(double seconds, msgs::FlightMode mode, bool rc = true) {
    const TimeNs end = t + fromSeconds(seconds);
    for (; t < end; t += fromSeconds(0.005)) {
      sensor_msgs::Imu imu;
      imu.header.stamp = adapter::toRosTime(t);
      imu.linear_acceleration.z = 1.0;  // g, as the Mid-360 reports it
      stack.onImu(imu);
      if (rc && t % fromSeconds(0.1) == 0) {
        msgs::JoystickCommand j;
        j.mode = mode;
        mavros_msgs::RCIn m;
        m.header.stamp = adapter::toRosTime(t);
        m.channels = adapter::pwmFromSticks(j, config.rc);
        stack.onRc(m);
      }
    }
  }
};

}  // namespace

TEST(StackAdapter, AnImuInGInitialisesTheLioAndEverySampleGivesOdometryAndTf) {
  Fixture f;
  f.standStill(2.0, msgs::FlightMode::Assisted);
  EXPECT_TRUE(f.stack.stack().lio().initialised());
  EXPECT_EQ(f.stack.stack().lio().accelUnit(), lio::AccelUnit::StandardGravity);
  const int odometry = f.sink.count[f.config.topics.odometry];
  EXPECT_GT(odometry, 300);  // 400 samples, less the static window
  EXPECT_EQ(f.sink.count["/tf"], odometry);
  EXPECT_GE(f.sink.count[f.config.topics.status], 19);  // 10 Hz
}

TEST(StackAdapter, SetpointsStreamAtTheMpcRateInAssistedAndStopAtTheManualSwitch) {
  Fixture f;
  f.standStill(1.0, msgs::FlightMode::Assisted);
  const int assisted = f.sink.count[f.config.topics.attitude];
  // 100 Hz, before and regardless of OFFBOARD (PX4 needs the stream), from the moment the stack
  // has odometry (the LIO's 0.5 s static window): nothing before, when it cannot tell standing
  // from flying.
  EXPECT_NEAR(assisted + static_cast<int>(f.stack.stats().setpoints_withheld_no_odometry), 100, 2);
  EXPECT_NEAR(assisted, 50, 3);
  for (const auto& s : f.sink.setpoints) {
    EXPECT_EQ(s.type_mask, mavros_msgs::AttitudeTarget::IGNORE_ATTITUDE);
    EXPECT_GE(s.thrust, 0.0f);
    EXPECT_LE(s.thrust, 1.0f);
  }
  f.standStill(1.0, msgs::FlightMode::Manual);
  EXPECT_LE(f.sink.count[f.config.topics.attitude] - assisted, 1);  // the pilot's switch: control handed back
  EXPECT_GE(f.stack.stats().setpoints_withheld, 99u);
}

TEST(StackAdapter, LosingTheRcBrakesAndHoldsThroughTheStacksOwnFallback) {
  Fixture f;
  f.standStill(1.0, msgs::FlightMode::Assisted);
  f.standStill(1.0, msgs::FlightMode::Assisted, /*rc=*/false);
  // Standing on the ground, the lost link is why the stack does not take off (a ground wait).
  const auto stale = static_cast<std::size_t>(nav::FallbackCause::StaleJoystick);
  EXPECT_GE(f.stack.stack().fallbacks().ground_wait_ticks[stale], 1u);
  // Still streaming: the brake-and-hold setpoints go out (no second safety logic stops them).
  EXPECT_GT(f.sink.count[f.config.topics.attitude], 140);  // all of the 2 s but the static window
}

TEST(Replay, ABagWithoutTheNeededTopicsIsRefusedListingWhatItHas) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "slopenav_replay_refusal";
  std::filesystem::create_directories(dir);
  const auto bag_file = dir / "imu_only.bag";
  {
    adapter::BagWriter bag(bag_file.string());
    sensor_msgs::Imu imu;
    imu.header.stamp = adapter::toRosTime(fromSeconds(1000.0));
    bag.write("/livox/imu", fromSeconds(1000.0), imu);
  }
  const adapter::ReplayInputs inputs{nav::NavConfig::load(SLOPENAV_CONFIG_DIR),
                                     adapter::RosConfig::load(SLOPENAV_CONFIG_DIR),
                                     std::make_shared<msgs::Mid360Pattern>()};
  try {
    adapter::replayBag(inputs, bag_file, dir / "out");
    FAIL() << "a bag without LiDAR and RC was replayed";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/livox/lidar (livox_ros_driver2/CustomMsg"), std::string::npos) << what;
    EXPECT_NE(what.find("/mavros/rc/in (mavros_msgs/RCIn)"), std::string::npos) << what;
    EXPECT_NE(what.find("/livox/imu (sensor_msgs/Imu, 1 messages)"), std::string::npos) << what;
  }
  std::filesystem::remove_all(dir);
}
