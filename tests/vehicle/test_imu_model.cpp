#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "slopenav/vehicle/imu_model.hpp"
#include "strict_load.hpp"

namespace slopenav::vehicle {
namespace {

RigidBodyMotion atRest(const Quat& orientation = Quat::Identity()) {
  RigidBodyMotion m;
  m.orientation = orientation;
  return m;
}

ImuParams noiseless() {
  ImuParams p;
  p.gyro_noise_density = p.accel_noise_density = 0.0;
  p.gyro_bias_random_walk = p.accel_bias_random_walk = 0.0;
  p.gyro_bias_initial_sigma = p.accel_bias_initial_sigma = 0.0;
  return p;
}

struct Moments {
  Vec3 mean = Vec3::Zero();
  Vec3 stddev = Vec3::Zero();
};

Moments momentsOf(const std::vector<Vec3>& xs) {
  Moments m;
  for (const Vec3& x : xs) m.mean += x;
  m.mean /= static_cast<double>(xs.size());
  for (const Vec3& x : xs) m.stddev += (x - m.mean).cwiseAbs2();
  m.stddev = (m.stddev / static_cast<double>(xs.size() - 1)).cwiseSqrt();
  return m;
}

TEST(ImuModel, AtRestReadsGravityUpAndZeroRateWithinNoise) {
  ImuParams p;  // default noise, no turn-on bias so the mean is the truth
  p.gyro_bias_initial_sigma = p.accel_bias_initial_sigma = 0.0;
  ImuModel imu(p, 7);
  std::vector<Vec3> acc, gyro;
  for (int k = 0; k < 2000; ++k) {  // 10 s
    const msgs::ImuSample s = imu.sample(imu.nextSampleTime(), atRest());
    acc.push_back(s.linear_acceleration);
    gyro.push_back(s.angular_velocity);
  }
  const Moments a = momentsOf(acc), g = momentsOf(gyro);
  // Mean within 5 standard errors of white noise plus the bias walked over 10 s.
  const double acc_tol =
      5.0 * p.accelNoiseSigma() / std::sqrt(2000.0) + 5.0 * p.accel_bias_random_walk * std::sqrt(10.0);
  const double gyro_tol =
      5.0 * p.gyroNoiseSigma() / std::sqrt(2000.0) + 5.0 * p.gyro_bias_random_walk * std::sqrt(10.0);
  EXPECT_NEAR(a.mean.x(), 0.0, acc_tol);
  EXPECT_NEAR(a.mean.y(), 0.0, acc_tol);
  EXPECT_NEAR(a.mean.z(), kGravity, acc_tol);
  EXPECT_LT(g.mean.norm(), 2.0 * gyro_tol);
}

TEST(ImuModel, GModeReadsOneG) {
  ImuParams p = noiseless();
  p.output_in_g = true;
  ImuModel imu(p, 1);
  const msgs::ImuSample s = imu.sample(0, atRest());
  EXPECT_NEAR((s.linear_acceleration - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
}

TEST(ImuModel, WhiteNoiseMatchesTheConfiguredDensities) {
  ImuParams p;
  p.gyro_bias_random_walk = p.accel_bias_random_walk = 0.0;
  ImuModel imu(p, 3);
  std::vector<Vec3> acc, gyro;
  for (int k = 0; k < 20000; ++k) {
    const msgs::ImuSample s = imu.sample(imu.nextSampleTime(), atRest());
    acc.push_back(s.linear_acceleration);
    gyro.push_back(s.angular_velocity);
  }
  // std per sample = density * sqrt(rate); 20000 samples: the estimate is within ~1.5 % (3 sigma).
  const Moments a = momentsOf(acc), g = momentsOf(gyro);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(a.stddev[axis] / p.accelNoiseSigma(), 1.0, 0.03);
    EXPECT_NEAR(g.stddev[axis] / p.gyroNoiseSigma(), 1.0, 0.03);
  }
  EXPECT_NEAR(p.gyroNoiseSigma(), degToRad(4.5e-3) * std::sqrt(200.0), 1e-12);
}

TEST(ImuModel, BiasRandomWalkGrowsWithTheConfiguredDensity) {
  // Across many units, the bias after T seconds has variance sigma_bw^2 T per axis.
  ImuParams p = noiseless();
  p.gyro_bias_random_walk = 2.0e-5;
  p.accel_bias_random_walk = 3.0e-3;
  const int units = 300, samples = 4000;  // 20 s each
  double gyro_var = 0.0, accel_var = 0.0;
  for (int u = 0; u < units; ++u) {
    ImuModel imu(p, 1000 + u);
    msgs::ImuSample s;
    for (int k = 0; k < samples; ++k) s = imu.sample(imu.nextSampleTime(), atRest());
    gyro_var += s.angular_velocity.squaredNorm();
    accel_var += (s.linear_acceleration - Vec3(0, 0, kGravity)).squaredNorm();
  }
  const double elapsed = (samples - 1) / p.rate_hz;
  const double n = 3.0 * units;  // 900 independent axes: the variance estimate is within ~14 % (3 sigma)
  EXPECT_NEAR(gyro_var / n / (p.gyro_bias_random_walk * p.gyro_bias_random_walk * elapsed), 1.0, 0.15);
  EXPECT_NEAR(accel_var / n / (p.accel_bias_random_walk * p.accel_bias_random_walk * elapsed), 1.0, 0.15);
}

TEST(ImuModel, TurnOnBiasHasTheConfiguredSpread) {
  ImuParams p;
  std::vector<Vec3> gyro_bias, accel_bias;
  for (int u = 0; u < 2000; ++u) {
    const ImuModel imu(p, u);
    gyro_bias.push_back(imu.gyroBias());
    accel_bias.push_back(imu.accelBias());
  }
  const Moments g = momentsOf(gyro_bias), a = momentsOf(accel_bias);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(g.stddev[axis] / p.gyro_bias_initial_sigma, 1.0, 0.06);
    EXPECT_NEAR(a.stddev[axis] / p.accel_bias_initial_sigma, 1.0, 0.06);
  }
}

TEST(ImuModel, LeverArmAddsCentripetalAndTangentialTerms) {
  // The body spins about z at w and accelerates its spin at dw; an IMU at r reads, besides
  // gravity, the centripetal -w^2 r and the tangential dw x r of its own circular motion.
  ImuParams p = noiseless();
  p.imu_in_body.position = Vec3(0.1, 0.0, 0.0);
  ImuModel imu(p, 1);
  RigidBodyMotion m;
  m.body_rate = Vec3(0, 0, 4.0);
  m.angular_acceleration = Vec3(0, 0, 2.0);
  const msgs::ImuSample s = imu.sample(0, m);
  EXPECT_NEAR(s.linear_acceleration.x(), -16.0 * 0.1, 1e-12);
  EXPECT_NEAR(s.linear_acceleration.y(), 2.0 * 0.1, 1e-12);
  EXPECT_NEAR(s.linear_acceleration.z(), kGravity, 1e-12);
  EXPECT_NEAR((s.angular_velocity - m.body_rate).norm(), 0.0, 1e-12);
}

TEST(ImuModel, MountRotationAndAttitudeRotateTheReadings) {
  // IMU mounted upside down (roll 180 deg) on a drone pitched by 0.3 rad.
  ImuParams p = noiseless();
  p.imu_in_body = Pose{Vec3::Zero(), Quat(Eigen::AngleAxisd(kPi, Vec3::UnitX()))};  // no lever arm
  ImuModel imu(p, 1);
  const Quat pitched(Eigen::AngleAxisd(0.3, Vec3::UnitY()));
  RigidBodyMotion m = atRest(pitched);
  m.body_rate = Vec3(0.0, 0.5, 0.2);
  const msgs::ImuSample s = imu.sample(0, m);
  const Vec3 up_in_body = pitched.conjugate() * Vec3(0, 0, kGravity);
  EXPECT_NEAR((s.linear_acceleration - Vec3(up_in_body.x(), -up_in_body.y(), -up_in_body.z())).norm(), 0.0,
              1e-9);
  EXPECT_NEAR((s.angular_velocity - Vec3(0.0, -0.5, -0.2)).norm(), 0.0, 1e-12);
}

TEST(ImuModel, HoveringQuadrotorReadsGravityAtTheDefaultMount) {
  const QuadrotorParams qp;
  const Quadrotor quad(qp, QuadrotorState::hovering(qp, Vec3(0, 0, 2), 1.0));
  ImuModel imu(noiseless(), 1);
  const msgs::ImuSample s = imu.sample(0, quad.motion());
  EXPECT_NEAR((s.linear_acceleration - Vec3(0, 0, kGravity)).norm(), 0.0, 1e-9);
  // The default mount: LiDAR origin 0.10 m above the centre plus the Mid-360's IMU offset.
  EXPECT_NEAR((ImuParams{}.imu_in_body.position - Vec3(0.011, 0.02329, 0.10 - 0.04412)).norm(), 0.0, 1e-12);
}

TEST(ImuModel, StampsAre200HzOnTheSharedClockAndTimeMustIncrease) {
  ImuModel imu(ImuParams{}, 1);
  EXPECT_EQ(imu.period(), 5'000'000);
  imu.sample(imu.nextSampleTime(), atRest());
  EXPECT_EQ(imu.nextSampleTime(), 5'000'000);
  const msgs::ImuSample s = imu.sample(imu.nextSampleTime(), atRest());
  EXPECT_EQ(s.stamp, 5'000'000);
  EXPECT_THROW(imu.sample(5'000'000, atRest()), std::invalid_argument);
  RigidBodyMotion bad = atRest();
  bad.linear_acceleration.x() = NAN;
  EXPECT_THROW(imu.sample(10'000'000, bad), std::invalid_argument);
}

TEST(ImuModel, DeterministicGivenTheSeed) {
  ImuParams p;
  p.vibration_accel_sigma = 0.5;
  ImuModel a(p, 42), b(p, 42), c(p, 43);
  RigidBodyMotion m = atRest();
  m.rotor_load = 1.0;
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const TimeNs t = a.nextSampleTime();
    const msgs::ImuSample sa = a.sample(t, m), sb = b.sample(t, m), sc = c.sample(t, m);
    EXPECT_EQ(sa.linear_acceleration, sb.linear_acceleration);
    EXPECT_EQ(sa.angular_velocity, sb.angular_velocity);
    differs |= sa.linear_acceleration != sc.linear_acceleration;
  }
  EXPECT_TRUE(differs);
}

TEST(ImuModel, VibrationNoiseScalesWithRotorLoad) {
  ImuParams p = noiseless();
  p.vibration_accel_sigma = 0.8;
  ImuModel imu(p, 5);
  RigidBodyMotion m = atRest();
  std::vector<Vec3> stopped, hover;
  for (int k = 0; k < 4000; ++k) {
    m.rotor_load = k % 2 == 0 ? 0.0 : 1.0;
    const Vec3 a = imu.sample(imu.nextSampleTime(), m).linear_acceleration;
    (k % 2 == 0 ? stopped : hover).push_back(a);
  }
  EXPECT_LT(momentsOf(stopped).stddev.norm(), 1e-12);
  EXPECT_NEAR(momentsOf(hover).stddev.x() / 0.8, 1.0, 0.1);
}

TEST(ImuParams, ConfigErrors) {
  const auto load = [](const std::string& text) { testing::loadStrict<ImuParams>(text, "imu.yaml"); };
  EXPECT_NO_THROW(load("rate_hz: 400\noutput_in_g: true"));
  EXPECT_THROW(load("gyro_noise_density: -1"), ConfigError);
  EXPECT_THROW(load("output_in_g: maybe"), ConfigError);
  EXPECT_THROW(load("imu_in_body: {position: [0, 0, 0]}"), ConfigError);  // set in lidar.yaml
  EXPECT_THROW(load("rate: 200"), ConfigError);
}

}  // namespace
}  // namespace slopenav::vehicle
