// The manifold operations and the IMU propagation against exact references.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "slopenav/common/rng.hpp"
#include "slopenav/lio/imu_propagation.hpp"
#include "slopenav/lio/navigation_state.hpp"
#include "slopenav/lio/so3.hpp"
#include "synthetic_world.hpp"

using namespace slopenav;
using namespace slopenav::lio;

namespace {

Vec3 randomVector(Rng& rng, double scale) { return scale * Vec3(rng.normal(), rng.normal(), rng.normal()); }

ErrorState randomError(Rng& rng, double scale) {
  ErrorState e;
  for (int i = 0; i < kStateDim; ++i) e(i) = scale * rng.normal();
  return e;
}

NavigationState randomState(Rng& rng) {
  NavigationState s;
  s.position = randomVector(rng, 5.0);
  s.attitude = expSO3(randomVector(rng, 1.0));
  s.lidar_rotation = expSO3(randomVector(rng, 0.1));
  s.lidar_position = randomVector(rng, 0.05);
  s.velocity = randomVector(rng, 2.0);
  s.gyro_bias = randomVector(rng, 0.01);
  s.accel_bias = randomVector(rng, 0.05);
  s.gravity = expSO3(Vec3(0.05, -0.03, 0.0)) * Vec3(0.0, 0.0, -kGravity);
  return s;
}

}  // namespace

TEST(So3, ExpAndLogAreInverseAndMatchEigen) {
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const Vec3 phi = randomVector(rng, i < 20 ? 1e-8 : 1.0);
    const Quat q = expSO3(phi);
    const Eigen::AngleAxisd reference(phi.norm(),
                                      phi.norm() > 0 ? Vec3(phi.normalized()) : Vec3(Vec3::UnitX()));
    EXPECT_LT((q.toRotationMatrix() - reference.toRotationMatrix()).norm(), 1e-12);
    if (phi.norm() < kPi) {
      EXPECT_LT((logSO3(q) - phi).norm(), 1e-10);
    }
  }
}

TEST(So3, RightJacobiansMatchFiniteDifferences) {
  Rng rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 phi = randomVector(rng, 0.8);
    const Mat3 jr = rightJacobianSO3(phi);
    EXPECT_LT((rightJacobianInverseSO3(phi) * jr - Mat3::Identity()).norm(), 1e-9);
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      const Vec3 d = h * Vec3::Unit(k);
      // Exp(phi + d) = Exp(phi) Exp(Jr d)
      const Vec3 numeric = logSO3(expSO3(phi).conjugate() * expSO3(phi + d)) / h;
      EXPECT_LT((numeric - jr.col(k)).norm(), 1e-5);
    }
  }
}

TEST(NavigationState, BoxminusInvertsBoxplusOnEveryBlock) {
  Rng rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    const NavigationState x = randomState(rng);
    const ErrorState dx = randomError(rng, 0.2);
    const NavigationState y = x.boxplus(dx);
    EXPECT_LT((y.boxminus(x) - dx).norm(), 1e-9);
    EXPECT_NEAR(y.gravity.norm(), kGravity, 1e-9);  // gravity stays on its sphere
    EXPECT_LT(x.boxminus(x).norm(), 1e-12);
  }
}

TEST(ImuPropagation, ExactImuReproducesAnAnalyticTrajectory) {
  // Noise-free IMU at 200 Hz along a manoeuvring trajectory: the mid-point scheme must follow
  // the truth closely over several seconds of pure dead reckoning.
  synthetic::Trajectory trajectory = synthetic::makeCourtyardFlight();
  trajectory.static_duration = 0.0;
  trajectory.ramp_duration = 0.5;
  Rng rng(1);
  const synthetic::ImuErrors perfect;
  const TimeNs period = periodOf(200.0);
  const auto reading = [&](TimeNs t) {
    const msgs::ImuSample s = synthetic::imuSampleAt(trajectory, t, perfect, rng);
    return ImuReading{t, s.angular_velocity, s.linear_acceleration};
  };
  NavigationState state;
  const synthetic::MotionSample start = trajectory.at(0);
  state.position = start.pose.position;
  state.attitude = start.pose.orientation;
  state.velocity = start.velocity;
  ImuReading previous = reading(0);
  const TimeNs end = fromSeconds(5.0);
  for (TimeNs t = period; t <= end; t += period) {
    const ImuReading r = reading(t);
    integrate(state, previous, r);
    previous = r;
  }
  const synthetic::MotionSample truth = trajectory.at(previous.stamp);
  EXPECT_LT((state.position - truth.pose.position).norm(), 0.02);
  EXPECT_LT((state.velocity - truth.velocity).norm(), 0.01);
  EXPECT_LT(logSO3(truth.pose.orientation.conjugate() * state.attitude).norm(), degToRad(0.05));
}

TEST(ImuPropagation, TransitionMatrixMatchesNumericalJacobian) {
  // Column k of F is how the end state moves when the start state moves along error dim k.
  Rng rng(3);
  const NavigationState start = randomState(rng);
  const ImuReading a{0, Vec3(0.3, -0.5, 1.2), Vec3(0.5, 1.0, 9.5)};
  const ImuReading b{periodOf(200.0), Vec3(0.35, -0.45, 1.1), Vec3(0.7, 0.8, 9.9)};
  NavigationState nominal = start;
  const ImuInterval interval = integrate(nominal, a, b);
  const StateCovariance f = transitionMatrix(interval, start.gravity);
  const double h = 1e-6;
  for (int k = 0; k < kStateDim; ++k) {
    NavigationState perturbed = start.boxplus(h * ErrorState::Unit(k));
    integrate(perturbed, a, b);
    const ErrorState column = perturbed.boxminus(nominal) / h;
    EXPECT_LT((column - f.col(k)).norm(), 2e-4) << "error dimension " << k;
  }
}

TEST(ImuPropagation, CovarianceGrowsAndStaysSymmetric) {
  StateCovariance p = StateCovariance::Identity() * 1e-4;
  p.block<6, 6>(idx::kLidarRotation, idx::kLidarRotation).setZero();
  NavigationState s;
  const ImuReading a{0, Vec3(0.1, 0.0, 0.2), Vec3(0.0, 0.0, kGravity)};
  const ImuReading b{periodOf(200.0), Vec3(0.1, 0.0, 0.2), Vec3(0.0, 0.0, kGravity)};
  const ImuNoise noise;
  const double trace_before = p.trace();
  const ImuInterval in = integrate(s, a, b);
  propagateCovariance(p, in, s.gravity, noise);
  EXPECT_GT(p.trace(), trace_before);
  EXPECT_LT((p - p.transpose()).norm(), 1e-15);
  // A fixed extrinsic (zero variance) stays exactly fixed.
  EXPECT_EQ((p.block<6, 6>(idx::kLidarRotation, idx::kLidarRotation).norm()), 0.0);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<StateCovariance>(p).eigenvalues().minCoeff(), -1e-15);
}
