#include <gtest/gtest.h>

#include <cmath>

#include "slopenav/vehicle/quadrotor.hpp"
#include "slopenav/vehicle/rate_autopilot.hpp"
#include "strict_load.hpp"

namespace slopenav::vehicle {
namespace {

MotorArray uniform(double command) { return {command, command, command, command}; }

TEST(QuadrotorParams, DefaultsAreThePapersDrone) {
  const QuadrotorParams p;
  EXPECT_DOUBLE_EQ(p.mass_kg, 2.1);
  EXPECT_NEAR(2.0 * p.arm_length_m, 0.320, 1e-12);  // wheelbase
  EXPECT_NEAR(p.propeller_diameter_m, 0.1778, 1e-4);
  EXPECT_NEAR(kMotorCount * p.maxMotorThrust() / (p.mass_kg * kGravity), 3.0, 1e-12);
  EXPECT_NEAR(p.hoverThrottle(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(p.size(), 0.2984, 1e-3);
}

TEST(QuadrotorParams, BodySpheresCoverPropellersAndMatchOverallSize) {
  const QuadrotorParams p;
  const Pose pose{Vec3(1.0, -2.0, 3.0), Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()))};
  const auto spheres = p.bodySpheres(pose);
  ASSERT_EQ(spheres.size(), 5u);
  // Every point of every propeller disc is inside a sphere.
  const double prop_r = 0.5 * p.propeller_diameter_m;
  for (const Vec3& motor : p.motorPositions()) {
    for (int k = 0; k < 36; ++k) {
      const double a = 2.0 * kPi * k / 36.0;
      const Vec3 tip_world = pose.apply(motor + prop_r * Vec3(std::cos(a), std::sin(a), 0.0));
      bool inside = false;
      for (const Sphere& s : spheres) inside |= (tip_world - s.center).norm() <= s.radius + 1e-12;
      EXPECT_TRUE(inside);
    }
  }
  // The spheres' extent along body axes reproduces the 422 x 422 x 260 mm box within 1 cm.
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (const Sphere& s : p.bodySpheres(Pose{})) {
    lo = lo.cwiseMin(s.center - Vec3::Constant(s.radius));
    hi = hi.cwiseMax(s.center + Vec3::Constant(s.radius));
  }
  EXPECT_NEAR(hi.x() - lo.x(), 0.422, 0.01);
  EXPECT_NEAR(hi.y() - lo.y(), 0.422, 0.01);
  EXPECT_NEAR(hi.z() - lo.z(), 0.26, 0.01);
  // The planner's size encloses every sphere horizontally.
  for (const Sphere& s : p.bodySpheres(Pose{})) EXPECT_LE(s.center.head<2>().norm() + s.radius, p.size());
}

TEST(QuadrotorParams, ConfigErrorsNameTheKey) {
  const auto load = [](const std::string& text) {
    testing::loadStrict<QuadrotorParams>(text, "vehicle.yaml");
  };
  EXPECT_THROW(load("mass_kg: -1"), ConfigError);
  EXPECT_THROW(load("integration_rate_hz: 200"), ConfigError);          // below 500 Hz
  EXPECT_THROW(load("propeller_diameter_m: 0.25"), ConfigError);        // overlapping propellers
  EXPECT_THROW(load("inertia_kgm2: [0.01, 0.01, 0.05]"), ConfigError);  // not a physical body
  EXPECT_THROW(load("mass: 2.1"), ConfigError);                         // unknown key
  try {
    load("guard_sphere_radius_m: 0.05");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("guard_sphere_radius_m"), std::string::npos);
  }
}

TEST(Quadrotor, FreeFallMatchesClosedForm) {
  QuadrotorParams p;
  p.rotor_drag_n_per_mps.setZero();
  QuadrotorState s;
  s.position = Vec3(0.0, 0.0, 100.0);
  s.velocity = Vec3(1.0, -0.5, 2.0);
  Quadrotor quad(p, s);
  const int steps = 3000;
  for (int i = 0; i < steps; ++i) quad.step(uniform(0.0));
  const double t = toSeconds(quad.time());
  EXPECT_NEAR(t, 3.0, 1e-12);
  const Vec3 expected = s.position + s.velocity * t + 0.5 * Vec3(0, 0, -kGravity) * t * t;
  EXPECT_NEAR((quad.state().position - expected).norm(), 0.0, 1e-9);
  EXPECT_NEAR((quad.linearAcceleration() - Vec3(0, 0, -kGravity)).norm(), 0.0, 1e-12);
}

TEST(Quadrotor, TorqueFreeTumbleConservesEnergyAndAngularMomentum) {
  const QuadrotorParams p;
  QuadrotorState s;
  s.body_rate = Vec3(3.0, -2.0, 5.0);  // spin about no principal axis
  Quadrotor quad(p, s);
  const Mat3 inertia = p.inertia_kgm2.asDiagonal();
  const auto energy = [&](const QuadrotorState& x) { return 0.5 * x.body_rate.dot(inertia * x.body_rate); };
  const auto momentum = [&](const QuadrotorState& x) {
    return Vec3(x.orientation * (inertia * x.body_rate));
  };
  const double e0 = energy(quad.state());
  const Vec3 l0 = momentum(quad.state());
  for (int i = 0; i < 10000; ++i) quad.step(uniform(0.0));
  EXPECT_NEAR(energy(quad.state()) / e0, 1.0, 1e-8);
  EXPECT_NEAR((momentum(quad.state()) - l0).norm() / l0.norm(), 0.0, 1e-8);
}

TEST(Quadrotor, ConstantThrustClimbMatchesAnalytic) {
  // Level, motors already at the commanded thrust: a = (T - mg)/m - (c_z/m) v, so
  // v = v_inf (1 - e^(-t/tau)), z = v_inf (t - tau (1 - e^(-t/tau))), tau = m / c_z.
  const QuadrotorParams p;
  const double command = 0.5;
  QuadrotorState s;
  s.motor_thrust.fill(command * p.maxMotorThrust());
  Quadrotor quad(p, s);
  for (int i = 0; i < 5000; ++i) quad.step(uniform(command));
  const double t = toSeconds(quad.time());
  const double thrust = kMotorCount * command * p.maxMotorThrust();
  const double c = p.rotor_drag_n_per_mps.z();
  const double tau = p.mass_kg / c;
  const double v_inf = (thrust - p.mass_kg * kGravity) / c;
  EXPECT_NEAR(quad.state().velocity.z(), v_inf * (1.0 - std::exp(-t / tau)), 1e-9);
  EXPECT_NEAR(quad.state().position.z(), v_inf * (t - tau * (1.0 - std::exp(-t / tau))), 1e-8);
  EXPECT_NEAR(quad.state().position.head<2>().norm(), 0.0, 1e-12);
}

TEST(Quadrotor, MotorLagIsFirstOrder) {
  const QuadrotorParams p;
  QuadrotorState s;
  s.position.z() = 10.0;
  Quadrotor quad(p, s);
  const int steps = static_cast<int>(std::lround(p.motor_time_constant_s * p.integration_rate_hz));
  for (int i = 0; i < steps; ++i) quad.step(uniform(1.0));
  // After one time constant: 1 - 1/e of the full thrust.
  EXPECT_NEAR(quad.state().motor_thrust[0] / p.maxMotorThrust(), 1.0 - std::exp(-1.0), 1e-6);
}

TEST(Quadrotor, HoversAtWeightOverMaxThrust) {
  // Throttle = weight / max thrust, zero body-rate command: altitude holds within a few cm.
  const QuadrotorParams p;
  const Vec3 start(0.0, 0.0, 5.0);
  Quadrotor quad(p, QuadrotorState::hovering(p, start, 0.4));
  RateAutopilot autopilot(RateAutopilotParams{}, p);
  msgs::BodyRateThrust command;
  command.throttle = p.hoverThrottle();
  double worst = 0.0;
  while (quad.time() < fromSeconds(10.0)) {
    quad.step(autopilot.update(command, quad.state().body_rate, toSeconds(quad.period())));
    worst = std::max(worst, (quad.state().position - start).norm());
  }
  EXPECT_LT(worst, 0.03);
  EXPECT_NEAR(quad.linearAcceleration().norm(), 0.0, 1e-6);
}

TEST(Quadrotor, SevenMetrePerSecondWindPushesAZeroCommandDroneDownwind) {
  // Hover throttle and zero body rates: rotor drag accelerates the level drone toward the wind
  // velocity, v(t) = w (1 - e^(-t c / m)).
  const QuadrotorParams p;
  Quadrotor quad(p, QuadrotorState::hovering(p, Vec3(0, 0, 10), 0.0));
  RateAutopilot autopilot(RateAutopilotParams{}, p);
  msgs::BodyRateThrust command;
  command.throttle = p.hoverThrottle();
  const Vec3 wind(0.0, 7.0, 0.0);
  while (quad.time() < fromSeconds(5.0)) {
    quad.step(autopilot.update(command, quad.state().body_rate, toSeconds(quad.period())), wind);
  }
  const double t = toSeconds(quad.time());
  const double expected = 7.0 * (1.0 - std::exp(-t * p.rotor_drag_n_per_mps.y() / p.mass_kg));
  EXPECT_NEAR(quad.state().velocity.y(), expected, 0.01 * expected);
  EXPECT_GT(quad.state().position.y(), 5.0);
  EXPECT_LT(std::abs(quad.state().position.x()), 0.01);
}

TEST(Quadrotor, RejectsNonFiniteInputs) {
  const QuadrotorParams p;
  Quadrotor quad(p, QuadrotorState::hovering(p, Vec3::Zero(), 0.0));
  EXPECT_THROW(quad.step({0.3, NAN, 0.3, 0.3}), std::invalid_argument);
  EXPECT_THROW(quad.step(uniform(0.3), Vec3(INFINITY, 0, 0)), std::invalid_argument);
  EXPECT_EQ(quad.time(), 0);
}

TEST(Quadrotor, TruthOdometryIsTheState) {
  const QuadrotorParams p;
  Quadrotor quad(p, QuadrotorState::hovering(p, Vec3(1, 2, 3), 0.5));
  quad.step(uniform(0.4));
  const msgs::Odometry odom = quad.truthOdometry();
  EXPECT_EQ(odom.stamp, quad.time());
  EXPECT_EQ(odom.source, msgs::OdometrySource::GroundTruth);
  EXPECT_EQ(odom.position, quad.state().position);
  EXPECT_EQ(odom.acceleration, quad.linearAcceleration());
}

}  // namespace
}  // namespace slopenav::vehicle
