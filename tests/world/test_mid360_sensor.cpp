#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "slopenav/common/stats.hpp"
#include "slopenav/world/mid360_sensor.hpp"

using namespace slopenav;
using namespace slopenav::world;

namespace {

TriangleMesh wall(double x, double half, float reflectivity = 0.5f) {
  TriangleMesh m;
  m.kind = ObjectKind::Box;
  m.reflectivity = reflectivity;
  m.vertices = {Vec3f(x, -half, -half), Vec3f(x, half, -half), Vec3f(x, half, half), Vec3f(x, -half, half)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// A closed box room around the origin (every beam returns).
World room(double half) {
  World w;
  TriangleMesh m;
  m.kind = ObjectKind::Box;
  m.reflectivity = 0.5f;
  for (int k = 0; k < 8; ++k) {
    m.vertices.emplace_back((k & 1) ? half : -half, (k & 2) ? half : -half, (k & 4) ? half : -half);
  }
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  w.meshes.push_back(m);
  w.updateBounds();
  return w;
}

Mid360SensorConfig noiseless() {
  Mid360SensorConfig c;
  c.range_noise_sigma_m = 0.0;
  return c;
}

auto still(const Vec3& p = Vec3::Zero()) {
  return [p](TimeNs) { return Pose{p, Quat::Identity()}; };
}

bool identical(const msgs::LidarFrame& a, const msgs::LidarFrame& b) {
  if (a.timebase_ns != b.timebase_ns || a.points.size() != b.points.size()) return false;
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const auto& p = a.points[i];
    const auto& q = b.points[i];
    if (p.x != q.x || p.y != q.y || p.z != q.z || p.offset_time_ns != q.offset_time_ns || p.line != q.line ||
        p.reflectivity != q.reflectivity || p.tag != q.tag) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST(Mid360Sensor, OneSecondCaptureHasTheFieldOfViewRateAndLines) {
  const World w = room(20.0);
  const Scene scene(w);
  const Mid360Sensor sensor(Mid360SensorConfig{}, scene, 1);
  const TimeNs period = sensor.framePeriod();
  EXPECT_EQ(period, periodOf(30.0));
  std::size_t points = 0;
  std::set<int> lines;
  double el_min = 90, el_max = -90;
  std::vector<int> azimuth_sectors(36, 0);
  TimeNs last_time = -1;
  for (int f = 0; f < 30; ++f) {
    const auto frame = sensor.capture(f * period, (f + 1) * period, still(), 0);
    points += frame.points.size();
    for (const auto& p : frame.points) {
      ASSERT_FALSE(msgs::isInvalidReturn(p)) << "a closed room returns every beam";
      const TimeNs t = frame.timebase_ns + p.offset_time_ns;
      ASSERT_GT(t, last_time) << "points are in firing order";
      last_time = t;
      lines.insert(p.line);
      const double el = radToDeg(std::atan2(p.z, std::hypot(p.x, p.y)));
      el_min = std::min(el_min, el);
      el_max = std::max(el_max, el);
      const double az = std::atan2(p.y, p.x) + kPi;
      azimuth_sectors[std::min(35, static_cast<int>(az / (2 * kPi) * 36))]++;
    }
  }
  EXPECT_EQ(points, 200000u);  // 200,000 points per second
  EXPECT_EQ(lines, (std::set<int>{0, 1, 2, 3}));
  EXPECT_NEAR(el_min, -7.0, 0.1);
  EXPECT_NEAR(el_max, 52.0, 0.1);
  for (const int n : azimuth_sectors)
    EXPECT_NEAR(n, 200000 / 36, 200000 / 36 * 0.05) << "360 degrees, evenly";
}

TEST(Mid360Sensor, PatternDirectionIsTheClosedFormOfItsAzimuthAndElevation) {
  // direction() avoids libm for speed; it must stay the function of (time, line) that its
  // azimuth and elevation define, far below the 1e-6 rad a consumer could notice.
  const msgs::Mid360Pattern pattern;
  double worst = 0.0;
  for (const TimeNs start : {TimeNs{0}, fromSeconds(3600.0) + 123}) {
    const std::uint64_t k0 = pattern.firstFiringAtOrAfter(start);
    for (std::uint64_t k = k0; k < k0 + 200000; ++k) {
      const TimeNs t = pattern.firingTime(k);
      const int line = pattern.firingLine(k);
      const double az = pattern.azimuth(t), el = pattern.elevation(t, line);
      const Vec3 expected(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      worst = std::max(worst, (pattern.direction(t, line) - expected).norm());
    }
  }
  EXPECT_LT(worst, 1e-13) << "rad";
}

TEST(Mid360Sensor, SkyGivesInvalidPointsExactlyAtTheOrigin) {
  const World empty;
  const Scene scene(empty);
  const Mid360Sensor sensor(Mid360SensorConfig{}, scene, 1);
  CaptureStats stats;
  const auto frame = sensor.capture(0, sensor.framePeriod(), still(Vec3(3, 4, 5)), 0, &stats);
  ASSERT_FALSE(frame.points.empty());
  for (const auto& p : frame.points) {
    EXPECT_EQ(p.x, 0.0f);
    EXPECT_EQ(p.y, 0.0f);
    EXPECT_EQ(p.z, 0.0f);
    EXPECT_EQ(p.tag, msgs::kTagNormal);
    EXPECT_LT(p.line, 4);
  }
  EXPECT_EQ(stats.no_echo, frame.points.size());
}

TEST(Mid360Sensor, NearRangeInvalidRatioFollowsThePaperCurve) {
  const Mid360SensorConfig config;
  for (const double d : {0.2, 0.5, 0.8, 1.5}) {
    World w;
    w.meshes.push_back(wall(d, 50.0));
    const Scene scene(w);
    const Mid360Sensor sensor(config, scene, 7);
    const auto frame = sensor.capture(0, kNsPerSecond, still(), 0);
    // Beams within ~8 degrees of the wall's normal meet it within 1 % of d.
    int total = 0, invalid = 0;
    for (const auto& p : frame.points) {
      const Vec3 dir = sensor.pattern().direction(frame.timebase_ns + p.offset_time_ns, p.line);
      if (dir.x() < 0.99) continue;
      ++total;
      if (msgs::isInvalidReturn(p)) {
        ++invalid;
        EXPECT_EQ(p.x, 0.0f);
      } else {
        EXPECT_NEAR(p.x, d, 0.1) << "valid points lie on the wall";
      }
    }
    ASSERT_GT(total, 1000);
    const double expected = config.blindInvalidRatio(d);
    EXPECT_NEAR(static_cast<double>(invalid) / total, expected, 0.04) << "wall at " << d << " m";
  }
  // The curve itself: ~80 % very close, 10 % at 1 m, nothing beyond 1.2 m.
  EXPECT_NEAR(config.blindInvalidRatio(0.1), 0.8, 1e-12);
  EXPECT_NEAR(config.blindInvalidRatio(1.0), 0.1, 1e-12);
  EXPECT_EQ(config.blindInvalidRatio(1.5), 0.0);
}

TEST(Mid360Sensor, RangeNoiseHasTheConfiguredSigma) {
  World w;
  w.meshes.push_back(wall(10.0, 50.0));
  const Scene scene(w);
  const Mid360SensorConfig config;
  const Mid360Sensor sensor(config, scene, 3);
  const auto frame = sensor.capture(0, kNsPerSecond, still(), 0);
  std::vector<double> errors;
  for (const auto& p : frame.points) {
    if (msgs::isInvalidReturn(p)) continue;
    const Vec3 dir = sensor.pattern().direction(frame.timebase_ns + p.offset_time_ns, p.line);
    const double measured = Vec3(p.x, p.y, p.z).norm();
    errors.push_back(measured - 10.0 / dir.x());
    // The point lies along its beam.
    EXPECT_NEAR(Vec3(p.x, p.y, p.z).normalized().dot(dir), 1.0, 1e-6);
  }
  ASSERT_GT(errors.size(), 10000u);
  EXPECT_NEAR(mean(errors), 0.0, 0.002);
  EXPECT_NEAR(rms(errors), config.range_noise_sigma_m, 0.15 * config.range_noise_sigma_m);
}

TEST(Mid360Sensor, MaximumRangeDependsOnReflectivity) {
  const Mid360SensorConfig config = noiseless();
  EXPECT_NEAR(config.maxRangeFor(0.1), 40.0, 1e-9);
  EXPECT_NEAR(config.maxRangeFor(0.8), 70.0, 1e-9);
  for (const float reflectivity : {0.1f, 0.8f}) {
    const double range = config.maxRangeFor(reflectivity);
    for (const double distance : {range - 1.0, range + 1.0}) {
      World w;
      w.meshes.push_back(wall(distance, 200.0, reflectivity));
      TriangleMesh bright = wall(300.0, 1.0, 1.0f);  // sets the cast range beyond both walls
      w.meshes.push_back(bright);
      const Scene scene(w);
      const Mid360Sensor sensor(config, scene, 5);
      const auto frame = sensor.capture(0, sensor.framePeriod() * 10, still(), 0);
      int valid = 0, invalid = 0;
      for (const auto& p : frame.points) {
        const Vec3 dir = sensor.pattern().direction(frame.timebase_ns + p.offset_time_ns, p.line);
        if (dir.x() < 0.999) continue;  // beams that meet the wall within 0.1 % of its distance
        if (msgs::isInvalidReturn(p)) {
          ++invalid;
        } else {
          ++valid;
          EXPECT_EQ(p.reflectivity, static_cast<int>(std::lround(100 * reflectivity)));
        }
      }
      ASSERT_GT(valid + invalid, 20);
      if (distance < range) {
        EXPECT_EQ(invalid, 0) << "wall of " << reflectivity << " at " << distance << " m is within range";
      } else {
        EXPECT_EQ(valid, 0) << "wall of " << reflectivity << " at " << distance << " m is out of range";
      }
    }
  }
}

TEST(Mid360Sensor, MotionDistortionIsConsistentWithThePoseAtEachFiring) {
  const World w = room(8.0);
  const Scene scene(w);
  const Mid360Sensor sensor(noiseless(), scene, 2);
  // 5 m/s along x, yawing at 90 deg/s.
  auto pose_at = [](TimeNs t) {
    const double s = toSeconds(t);
    return Pose{Vec3(-2.0 + 5.0 * s, 0.5, 0.3), Quat(Eigen::AngleAxisd(degToRad(90.0) * s, Vec3::UnitZ()))};
  };
  const TimeNs t0 = fromSeconds(0.2);
  const auto frame = sensor.capture(t0, t0 + sensor.framePeriod(), pose_at, t0);
  const Pose start = pose_at(frame.timebase_ns);
  std::vector<double> with_firing_pose, with_start_pose;
  for (const auto& p : frame.points) {
    ASSERT_FALSE(msgs::isInvalidReturn(p));
    const Vec3 local(p.x, p.y, p.z);
    const Vec3 at_firing = pose_at(frame.timebase_ns + p.offset_time_ns).apply(local);
    with_firing_pose.push_back(std::fabs(scene.nearest(at_firing, 5.0, 0).distance));
    with_start_pose.push_back(std::fabs(scene.nearest(start.apply(local), 5.0, 0).distance));
  }
  // Re-projected with the pose of its own firing, every point lies on a wall.
  EXPECT_LT(quantile(with_firing_pose, 1.0), 1e-3);
  // With the frame's start pose the frame is visibly smeared (up to 0.17 m and 3 degrees).
  EXPECT_GT(quantile(with_start_pose, 0.9), 0.08);
}

TEST(Mid360Sensor, CaptureFromATrajectoryMatchesThePoseCallback) {
  // The trajectory overload walks the samples and sets the slerp up once per interval; its frames
  // must be those of poseAt() composed with the extrinsic, for dense (1 kHz) and sparse (0.1 s:
  // large angles) samples, quaternions of either sign, and frames running past the last sample.
  const World w = room(8.0);
  const Scene scene(w);
  const Mid360Sensor sensor(Mid360SensorConfig{}, scene, 5);
  const Vec3 axis = Vec3(0.3, -0.2, 1.0).normalized();
  for (const TimeNs spacing : {fromSeconds(0.001), fromSeconds(0.1)}) {
    std::vector<StampedPose> body;
    for (TimeNs t = 0; t <= fromSeconds(0.3); t += spacing) {
      const double s = toSeconds(t);
      Quat q(Eigen::AngleAxisd(degToRad(150.0) * s, axis));
      if ((t / spacing) % 2 == 1) q.coeffs() = -q.coeffs();  // the same rotation
      body.push_back({t, Pose{Vec3(-2.0 + 4.0 * s, 0.5 * s * s, 0.3), q}});
    }
    const auto pose_at = [&](TimeNs t) { return poseAt(body, t).compose(sensor.bodyFromLidar()); };
    const TimeNs period = sensor.framePeriod();
    std::size_t compared = 0;
    for (TimeNs t0 = 0; t0 < fromSeconds(0.35); t0 += period) {
      const auto expected = sensor.capture(t0, t0 + period, pose_at, t0);
      const auto frame = sensor.capture(t0, t0 + period, body, t0);
      ASSERT_EQ(frame.points.size(), expected.points.size());
      for (std::size_t i = 0; i < frame.points.size(); ++i) {
        const auto& p = frame.points[i];
        const auto& q = expected.points[i];
        ASSERT_EQ(msgs::isInvalidReturn(p), msgs::isInvalidReturn(q))
            << "point " << i << " of the frame at " << t0;
        EXPECT_LT((Vec3(p.x, p.y, p.z) - Vec3(q.x, q.y, q.z)).norm(), 1e-5);
        EXPECT_EQ(p.reflectivity, q.reflectivity);
        ++compared;
      }
    }
    EXPECT_GT(compared, 60000u);
  }
  EXPECT_THROW(sensor.capture(0, sensor.framePeriod(), std::vector<StampedPose>{}, 0), std::invalid_argument);
}

TEST(Mid360Sensor, FramesAreDeterministicWhateverTheCaptureOrder) {
  World w = room(6.0);
  TriangleMesh net = wall(2.0, 3.0);
  net.kind = ObjectKind::Net;
  net.return_probability = 0.6f;
  w.meshes.push_back(net);
  const Scene scene(w);
  const Mid360Sensor a(Mid360SensorConfig{}, scene, 42), b(Mid360SensorConfig{}, scene, 42),
      c(Mid360SensorConfig{}, scene, 43);
  const TimeNs p = a.framePeriod();
  const auto a1 = a.capture(0, p, still(), 0);
  const auto a2 = a.capture(p, 2 * p, still(), 0);
  const auto b2 = b.capture(p, 2 * p, still(), 0);  // captured first here
  const auto b1 = b.capture(0, p, still(), 0);
  EXPECT_TRUE(identical(a1, b1));
  EXPECT_TRUE(identical(a2, b2));
  EXPECT_FALSE(identical(a1, c.capture(0, p, still(), 0))) << "another seed, other noise";
  // Splitting a capture differently does not change any point.
  const auto whole = a.capture(0, 2 * p, still(), 0);
  ASSERT_EQ(whole.points.size(), a1.points.size() + a2.points.size());
  for (std::size_t i = 0; i < a2.points.size(); ++i) {
    EXPECT_EQ(std::memcmp(&whole.points[a1.points.size() + i].x, &a2.points[i].x, 3 * sizeof(float)), 0);
  }
}

TEST(Mid360Sensor, ConfigLoadsAndRejectsBadValues) {
  const auto c = Mid360SensorConfig::loadFile(std::string(SLOPENAV_CONFIG_DIR) + "/lidar.yaml");
  EXPECT_DOUBLE_EQ(c.frame_rate_hz, 30.0);
  EXPECT_DOUBLE_EQ(c.range_noise_sigma_m, 0.02);
  EXPECT_NEAR((c.imu_offset_m - Vec3(0.011, 0.02329, -0.04412)).norm(), 0.0, 1e-12);
  EXPECT_EQ(c.pattern.lines, 4);
  auto parse = [](const std::string& text) {
    const ConfigNode root = ConfigNode::fromString(text, "lidar.yaml");
    Mid360SensorConfig::fromYaml(root);
    root.finish();
  };
  EXPECT_NO_THROW(parse("sensor:\n  range_noise_sigma_m: 0.03\n"));
  EXPECT_THROW(parse("sensor:\n  range_noise_sigma: 0.03\n"), ConfigError);  // unknown key
  EXPECT_THROW(parse("sensor:\n  range_noise_sigma_m: -1\n"), ConfigError);
  EXPECT_THROW(parse("sensor:\n  max_range_at_10pct_m: 80\n  max_range_at_80pct_m: 70\n"), ConfigError);
  EXPECT_THROW(parse("sensor:\n  blind_zone: {distance_m: [0.5, 0.2], invalid_ratio: [0.8, 0.1]}\n"),
               ConfigError);
  EXPECT_THROW(parse("sensor:\n  blind_zone: {distance_m: [0.1, 1.0], invalid_ratio: [0.8]}\n"), ConfigError);
  EXPECT_THROW(parse("extrinsic:\n  rpy_deg: [0, 0]\n"), ConfigError);
  try {
    parse("sensor:\n  frame_rate_hz: 500\n");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor.frame_rate_hz"), std::string::npos) << e.what();
  }
}

TEST(Mid360Sensor, RejectsBadTimesAndPoses) {
  const World w = room(5.0);
  const Scene scene(w);
  const Mid360Sensor sensor(Mid360SensorConfig{}, scene, 1);
  EXPECT_THROW(sensor.capture(10, 5, still(), 0), std::invalid_argument);
  EXPECT_THROW(sensor.capture(0, 5 * kNsPerSecond, still(), 0), std::invalid_argument);
  EXPECT_THROW(sensor.capture(0, sensor.framePeriod(), still(Vec3(NAN, 0, 0)), 0), std::invalid_argument);
  EXPECT_TRUE(sensor.capture(100, 100, still(), 0).points.empty());
}
