// End-to-end tests of the odometry on synthetic flights.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "slopenav/common/stats.hpp"
#include "slopenav/lio/lidar_inertial_odometry.hpp"
#include "synthetic_world.hpp"

using namespace slopenav;
using namespace slopenav::lio;
using namespace slopenav::lio::synthetic;

namespace {

// Sensor errors of the order of the Mid-360's (range noise 2 cm, ICM-40609-class IMU), with
// biases the filter has to estimate.
FlightOptions realisticFlight(double duration_s) {
  FlightOptions o;
  o.duration_s = duration_s;
  o.range_std = 0.02;
  o.imu.gyro_std = 0.002;
  o.imu.accel_std = 0.03;
  o.imu.gyro_bias = Vec3(0.004, -0.003, 0.002);
  o.imu.accel_bias = Vec3(0.05, -0.04, 0.03);
  o.imu.report_in_g = true;
  return o;
}

double pathLength(const std::vector<StampedPose>& trajectory) {
  double length = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    length += (trajectory[i].pose.position - trajectory[i - 1].pose.position).norm();
  }
  return length;
}

// The courtyard flight, the default rig, and an odometry whose world frame is the truth's.
class CourtyardFlight : public ::testing::Test {
 protected:
  LioConfig config() const { return configMatchingTruth(flight, rig); }

  const Scene scene = makeCourtyard();
  const Trajectory flight = makeCourtyardFlight();
  const Rig rig;
};

}  // namespace

TEST_F(CourtyardFlight, StaysUnderTheAteBound) {
  LidarInertialOdometry lio(config());
  fly(lio, scene, flight, rig, realisticFlight(15.0));

  ASSERT_TRUE(lio.initialised());
  EXPECT_EQ(lio.initStatus(), InitStatus::Initialised);
  EXPECT_EQ(lio.accelUnit(), AccelUnit::StandardGravity);
  const double length = pathLength(lio.trajectory());
  const double ate = alignedAte(lio.trajectory(), flight, rig);
  const LioStats& stats = lio.stats();
  const Summary scan = summarize(stats.scan_ms);
  std::printf(
      "flight: %zu frames, %.1f m, ATE RMSE %.4f m; per scan: %.0f registered points, %.0f searches, "
      "%.2f iterations, median %.2f ms (registration %.2f, map %.2f), p99 %.2f ms; map %zu points\n",
      stats.frames_processed, length, ate, static_cast<double>(stats.registered_points),
      static_cast<double>(stats.searches) / static_cast<double>(stats.updates),
      static_cast<double>(stats.iterations) / static_cast<double>(stats.updates), scan.median,
      median(stats.registration_ms), median(stats.map_ms), scan.p99, stats.map_points);
  EXPECT_GT(length, 18.0);
  // The stated bound: ATE RMSE below 5 cm over a ~20 m flight.
  EXPECT_LT(ate, 0.05);
  // Without any alignment the estimate is in the truth's frame too, up to the tilt that the
  // accelerometer bias gives the initial gravity direction (|b_a| / g = 6.5 mrad, unobservable
  // at rest): 0.13 m at 20 m from the start.
  const Pose end_truth = trueBodyPose(flight, rig, lio.trajectory().back().stamp);
  EXPECT_LT((lio.trajectory().back().pose.position - end_truth.position).norm(), 0.25);
  EXPECT_EQ(stats.updates_skipped, 0u);
}

TEST(LioFlight, RecoversAKnownPoseOffsetInAPriorMap) {
  // A static sensor in a prebuilt map, started 0.4 m and 4 degrees of yaw away from the truth:
  // the filter must converge onto the truth.
  const Scene scene = makeCourtyard();
  Trajectory still;
  still.x.base = 6.0;
  still.y.base = -0.5;
  still.z.base = 1.5;
  still.yaw.base = degToRad(20.0);
  still.static_duration = 100.0;
  const Rig rig;
  const Pose lidar_truth = still.at(0).pose.compose(rig.lidarInImu());
  const msgs::Mid360Pattern pattern;
  const std::vector<Vec3f> prior = scanFromPose(scene, lidar_truth, pattern, 30, 30.0);

  LioConfig config = configMatchingTruth(still, rig);
  const Vec3 position_offset(0.3, -0.25, 0.1);
  const double yaw_offset = degToRad(4.0);
  config.initial_state.body_position += position_offset;
  config.initial_state.body_yaw += yaw_offset;
  LidarInertialOdometry lio(config);
  lio.loadPriorMap(prior);
  FlightOptions o;
  o.duration_s = 2.0;
  o.range_std = 0.02;
  o.imu.gyro_std = 0.002;
  o.imu.accel_std = 0.03;
  const FlightResult result = fly(lio, scene, still, rig, o);

  ASSERT_GT(lio.trajectory().size(), 30u);
  // It starts where it was told, 0.4 m off ...
  const Pose start_truth = trueBodyPose(still, rig, result.odometry.front().stamp);
  EXPECT_NEAR((result.odometry.front().position - start_truth.position).norm(), position_offset.norm(), 1e-3);
  // ... and ends on the truth.
  const Pose truth = trueBodyPose(still, rig, lio.trajectory().back().stamp);
  const Pose& estimate = lio.trajectory().back().pose;
  EXPECT_LT((estimate.position - truth.position).norm(), 0.02);
  EXPECT_LT(std::fabs(wrapAngle(yawOf(estimate.orientation) - yawOf(truth.orientation))), degToRad(0.2));
  EXPECT_EQ(lio.stats().updates_skipped, 0u);
}

TEST_F(CourtyardFlight, OdometryComesAtEveryImuSampleWithLowLatency) {
  LidarInertialOdometry lio(config());
  FlightOptions o = realisticFlight(4.0);
  const FlightResult result = fly(lio, scene, flight, rig, o);

  // One odometry per IMU sample once initialised (the first 100 samples are the static window,
  // the 100th initialises and already gets its odometry).
  const std::size_t window = static_cast<std::size_t>(lio.config().initialisation.samples);
  EXPECT_EQ(result.odometry.size(), result.imu_samples_fed - window + 1);
  for (std::size_t i = 1; i < result.odometry.size(); ++i) {
    ASSERT_EQ(result.odometry[i].stamp - result.odometry[i - 1].stamp, periodOf(200.0));
  }
  const double span = toSeconds(result.odometry.back().stamp - result.odometry.front().stamp);
  EXPECT_NEAR((result.odometry.size() - 1) / span, 200.0, 1e-6);
  const Summary latency = summarize(lio.stats().odometry_latency_ms);
  std::printf("odometry latency: median %.4f ms, p99 %.4f ms, max %.4f ms\n", latency.median, latency.p99,
              latency.max);
  EXPECT_LT(median(lio.stats().odometry_latency_ms), 1.0);
  EXPECT_LT(quantile(lio.stats().odometry_latency_ms, 0.99), 1.0);

  // The 200 Hz output follows the truth, body frame, between the scan updates too.
  std::vector<double> position_errors, velocity_errors, acceleration_errors, rate_errors;
  for (const auto& odom : result.odometry) {
    if (toSeconds(odom.stamp) < 2.0) continue;  // let the biases settle
    const MotionSample m = flight.at(odom.stamp);
    const Pose body = trueBodyPose(flight, rig, odom.stamp);
    const Vec3 lever = rig.bodyInImu().position;
    const Vec3 body_velocity = m.velocity + m.pose.orientation * m.angular_velocity.cross(lever);
    position_errors.push_back((odom.position - body.position).norm());
    velocity_errors.push_back((odom.velocity - body_velocity).norm());
    rate_errors.push_back(
        (odom.angular_velocity - rig.bodyInImu().inverse().rotate(m.angular_velocity)).norm());
    // Truth body acceleration by central differences of the body velocity.
    const TimeNs h = 100'000;
    const auto velocityAt = [&](TimeNs t) {
      const MotionSample s = flight.at(t);
      return Vec3(s.velocity + s.pose.orientation * s.angular_velocity.cross(lever));
    };
    const Vec3 body_acceleration =
        (velocityAt(odom.stamp + h) - velocityAt(odom.stamp - h)) / toSeconds(2 * h);
    acceleration_errors.push_back((odom.acceleration - body_acceleration).norm());
  }
  ASSERT_GT(position_errors.size(), 300u);
  EXPECT_LT(quantile(position_errors, 0.95), 0.05);
  EXPECT_LT(quantile(velocity_errors, 0.95), 0.05);
  EXPECT_LT(quantile(rate_errors, 0.95), 0.01);
  EXPECT_LT(quantile(acceleration_errors, 0.95), 0.6);  // differentiated gyro noise dominates
}

TEST_F(CourtyardFlight, SurvivesDroppedFramesAnImuGapAndNanPointsWithCountedWarnings) {
  LidarInertialOdometry lio(config());
  FlightOptions o = realisticFlight(10.0);
  o.dropped_frames = {80, 81, 150, 200, 201, 202};                // three short gaps of missing frames
  for (int k = 230; k < 260; ++k) o.dropped_frames.push_back(k);  // and a LiDAR silent for 1 s
  o.imu_gap = std::make_pair(5.0, 5.1);                           // 100 ms without IMU during the flight
  o.nan_points_per_frame = 7;
  const FlightResult result = fly(lio, scene, flight, rig, o);

  const LioStats& s = lio.stats();
  EXPECT_EQ(s.lidar_gaps, 4u);
  EXPECT_EQ(s.lidar_silences, 1u);  // the 1 s silence ran the filter on the IMU alone
  EXPECT_EQ(s.imu_gaps, 1u);
  EXPECT_EQ(s.non_finite_points, 7u * s.frames_processed);
  EXPECT_EQ(s.updates_skipped, 0u);
  EXPECT_EQ(s.frames_processed + s.framesDropped(), s.frames_received);
  EXPECT_LT(alignedAte(lio.trajectory(), flight, rig), 0.08);
  EXPECT_FALSE(result.odometry.empty());
}

TEST(LioFlight, SkipsBadImuSamplesAndFramesWithCounts) {
  const Rig rig;
  Trajectory still;
  still.z.base = 1.5;
  still.static_duration = 100.0;
  LidarInertialOdometry lio(configMatchingTruth(still, rig));
  Rng rng(3);
  const msgs::Mid360Pattern pattern;
  const Scene scene = makeCourtyard();

  // A frame before initialisation, then the static window.
  lio.addLidar(lidarFrame(scene, still, rig, pattern, 0, 30.0, 0.0, rng));
  for (int i = 0; i < 100; ++i) lio.addImu(imuSampleAt(still, i * periodOf(200.0), ImuErrors{}, rng));
  ASSERT_TRUE(lio.initialised());
  EXPECT_EQ(lio.stats().frames_before_init, 1u);

  const TimeNs t = 100 * periodOf(200.0);
  msgs::ImuSample good = imuSampleAt(still, t, ImuErrors{}, rng);
  EXPECT_TRUE(lio.addImu(good).has_value());
  EXPECT_FALSE(lio.addImu(good).has_value());  // duplicate stamp
  msgs::ImuSample older = good;
  older.stamp -= 1000;
  EXPECT_FALSE(lio.addImu(older).has_value());  // out of order
  msgs::ImuSample broken = imuSampleAt(still, t + periodOf(200.0), ImuErrors{}, rng);
  broken.angular_velocity.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(lio.addImu(broken).has_value());
  EXPECT_EQ(lio.stats().imu_out_of_order, 2u);
  EXPECT_EQ(lio.stats().imu_non_finite, 1u);

  msgs::LidarFrame empty;
  empty.timebase_ns = t;
  lio.addLidar(empty);
  msgs::LidarFrame frame = lidarFrame(scene, still, rig, pattern, 20, 30.0, 0.0, rng);
  msgs::LidarFrame duplicate = frame;
  lio.addLidar(std::move(frame));
  lio.addLidar(std::move(duplicate));
  msgs::LidarFrame stretched = lidarFrame(scene, still, rig, pattern, 21, 30.0, 0.0, rng);
  stretched.points.back().offset_time_ns = 900'000'000;  // spans 0.9 s
  lio.addLidar(std::move(stretched));
  EXPECT_EQ(lio.stats().frames_corrupt, 2u);
  EXPECT_EQ(lio.stats().frames_out_of_order, 1u);
}

TEST_F(CourtyardFlight, RegisteredFramesCarryUndistortedPointsInvalidReturnsAndTheSensorPath) {
  LidarInertialOdometry lio(config());
  FlightOptions o = realisticFlight(5.0);
  o.range_std = 0.0;
  o.imu.accel_bias = Vec3::Zero();  // no initial tilt: the estimate's frame is the truth's
  o.keep_registered_frames = true;
  const FlightResult result = fly(lio, scene, flight, rig, o);
  ASSERT_EQ(result.registered.size(), lio.stats().frames_processed);

  const msgs::Mid360Pattern pattern;
  const msgs::RegisteredFrame& f = result.registered.back();
  EXPECT_EQ(f.source, msgs::OdometrySource::Lio);
  EXPECT_FALSE(f.invalid.empty());  // the sky
  const std::uint64_t first_firing = pattern.firstFiringAtOrAfter(f.timebase_ns);
  // Points and invalid returns together are the whole frame, in firing order.
  const TimeNs frame_index = f.timebase_ns / periodOf(30.0);
  EXPECT_EQ(f.points.size() + f.invalid.size(),
            pattern.firstFiringAtOrAfter((frame_index + 1) * periodOf(30.0)) - first_firing);
  // The sensor trajectory spans every firing and matches the truth within the odometry error.
  ASSERT_GE(f.sensor_trajectory.size(), 2u);
  EXPECT_LE(f.sensor_trajectory.front().stamp, f.timebase_ns);
  EXPECT_EQ(f.sensor_trajectory.back().stamp, f.stamp);
  for (const auto& s : f.sensor_trajectory) {
    const Pose truth = flight.at(s.stamp).pose.compose(rig.lidarInImu());
    EXPECT_LT((s.pose.position - truth.position).norm(), 0.03);
  }
  // Each point is its beam's measurement placed by the frame's own sensor trajectory at its
  // firing time (undistortion and registration follow the path the frame hands the map, which
  // takes its ray origins from it); the points lie where the beams hit up to the odometry's
  // error; and each invalid return's beam, rebuilt from the pattern, points at the empty sky or
  // beyond range.
  std::vector<double> errors, off_trajectory;
  std::size_t point = 0, invalid = 0;
  for (std::uint64_t k = first_firing; point < f.points.size() || invalid < f.invalid.size(); ++k) {
    const TimeNs offset = pattern.firingTime(k) - f.timebase_ns;
    const auto hit = worldHit(scene, flight, rig, pattern, k);
    if (hit) {
      ASSERT_LT(point, f.points.size());
      ASSERT_EQ(f.points[point].offset_time_ns, offset);
      const Vec3 registered = f.points[point].position.cast<double>();
      errors.push_back((registered - *hit).norm());
      const TimeNs t = f.timebase_ns + offset;
      const Vec3 measured =
          flight.at(t).pose.compose(rig.lidarInImu()).inverse().apply(*hit);  // no range noise
      off_trajectory.push_back((registered - f.sensorPoseAt(t).apply(measured)).norm());
      ++point;
    } else {
      ASSERT_LT(invalid, f.invalid.size());
      ASSERT_EQ(f.invalid[invalid].offset_time_ns, offset);
      ASSERT_EQ(f.invalid[invalid].line, pattern.firingLine(k));
      ++invalid;
    }
  }
  // Float rounding of the points is ~3 um here; a frame left distorted is off by centimetres.
  ASSERT_FALSE(off_trajectory.empty());
  EXPECT_LT(*std::max_element(off_trajectory.begin(), off_trajectory.end()), 1e-4);
  // The trajectory is within 3 cm of the truth (above), and so are the points (median ~2 cm).
  EXPECT_LT(median(errors), 0.03);
  EXPECT_LT(quantile(errors, 0.99), 0.08);
}

TEST_F(CourtyardFlight, SameInputSameOutput) {
  LidarInertialOdometry a(config()), b(config());
  const FlightOptions o = realisticFlight(3.0);
  const FlightResult ra = fly(a, scene, flight, rig, o), rb = fly(b, scene, flight, rig, o);
  ASSERT_EQ(ra.odometry.size(), rb.odometry.size());
  for (std::size_t i = 0; i < ra.odometry.size(); ++i) {
    ASSERT_EQ(ra.odometry[i].position, rb.odometry[i].position);
    ASSERT_EQ(ra.odometry[i].orientation.coeffs(), rb.odometry[i].orientation.coeffs());
  }
}

TEST(LioFlight, FlatGroundIsFlaggedDegenerate) {
  // Only a ground plane: horizontal position is unconstrained, and the odometry says so.
  const Scene scene = makeFlatGround();
  Trajectory flight = makeCourtyardFlight();
  flight.z.base = 1.0;
  flight.pitch.base = 0.6;  // tilt the sensor so the ground fills its view
  const Rig rig;
  LidarInertialOdometry lio(configMatchingTruth(flight, rig));
  FlightOptions o = realisticFlight(3.0);
  const FlightResult result = fly(lio, scene, flight, rig, o);
  EXPECT_GT(lio.stats().updates, 10u);
  EXPECT_EQ(lio.stats().degenerate_updates, lio.stats().updates);
  EXPECT_LT(result.odometry.back().degeneracy, lio.config().degenerate_position_information);
}

TEST_F(CourtyardFlight, EstimatingTheExtrinsicCorrectsAWrongRotationAndKeepsTheTrajectory) {
  // The rig is the truth; the configuration below is wrong.
  LioConfig config = this->config();
  config.registration.estimate_extrinsic = true;
  config.initial_state.lidar_rotation_variance = 1e-3;
  config.initial_state.lidar_position_variance = 1e-3;
  // The configured IMU placement is 3.7 cm and 1 degree off.
  config.extrinsics.imu_in_lidar.position += Vec3(0.03, -0.02, 0.01);
  config.extrinsics.imu_in_lidar.orientation =
      Quat(Eigen::AngleAxisd(degToRad(1.0), Vec3(1, 1, 0).normalized()));
  LidarInertialOdometry lio(config);
  fly(lio, scene, flight, rig, realisticFlight(15.0));
  const Quat truth = rig.lidarInImu().orientation;
  const double rotation_error = lio.state().lidarInImu().orientation.angularDistance(truth);
  // The rotation is observable (through gravity and the turns) and improves, slowly in gentle
  // flight: after 8 s it has hardly moved (0.93 degrees, and 1.06 with a scan pattern whose nod
  // rate differs by 2.2e-4 Hz), after 15 s it is 0.27 (0.34 with that pattern), so the flight is
  // long enough for a gain no detail of the scan decides. The translation is nearly unobservable
  // in gentle flight (docs/lio.md), so only the trajectory is checked.
  EXPECT_LT(rotation_error, degToRad(0.5));
  EXPECT_LT(alignedAte(lio.trajectory(), flight, rig), 0.05);
}

TEST_F(CourtyardFlight, BlindDistanceKeepsPointsFromRegistrationButNotFromMapping) {
  LioConfig config = this->config();
  config.scan.blind_distance = 100.0;  // beyond every return
  LidarInertialOdometry lio(config);
  FlightOptions o = realisticFlight(1.5);
  o.keep_registered_frames = true;
  const FlightResult result = fly(lio, scene, flight, rig, o);
  ASSERT_GT(lio.stats().frames_processed, 10u);
  EXPECT_EQ(lio.stats().registered_points, 0u);
  EXPECT_EQ(lio.stats().updates, 0u);
  EXPECT_EQ(lio.stats().updates_skipped, lio.stats().frames_processed - 1);  // the first builds the map
  ASSERT_FALSE(result.registered.empty());
  EXPECT_GT(result.registered.back().points.size(), 2000u);  // mapping still gets every return
}
