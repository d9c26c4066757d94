#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "control_fixtures.hpp"
#include "slopenav/common/config.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/common/stats.hpp"
#include "slopenav/control/mpc_controller.hpp"

namespace slopenav::control {
namespace {

using testing::boxCorridor;
using testing::LaggedVehicle;
using testing::odometryOf;
using testing::straightPath;

constexpr double kTick = 0.01;

// Largest violation by the predicted trajectory of any box limit or corridor row, in the row's
// units (m/s, m/s^2, m/s^3, m).
double worstViolation(const Command& cmd, const MpcConfig& c, const msgs::Corridor& corridor) {
  const MpcLimits& lim = c.limits;
  double worst = -1e9;
  for (int n = 1; n <= c.horizon_steps; ++n) {
    const KinematicState& s = cmd.predicted[static_cast<std::size_t>(n)];
    const Vec3& u = cmd.jerks[static_cast<std::size_t>(n - 1)];
    for (int axis = 0; axis < 3; ++axis) {
      worst = std::max(worst, std::abs(s.velocity[axis]) - lim.velocity[axis]);
      worst = std::max(worst, s.acceleration[axis] - lim.accelerationMax(axis));
      worst = std::max(worst, lim.accelerationMin(axis) - s.acceleration[axis]);
      worst = std::max(worst, std::abs(u[axis]) - lim.jerk[axis]);
    }
    for (const msgs::Halfspace& f : corridor.faces) worst = std::max(worst, f.signedDistance(s.position));
  }
  return worst;
}

TEST(MpcController, PredictionsRespectEveryBoundAndCorridorRow) {
  // Random corridors (a box cut by random planes), random states inside, references that run
  // out of the corridor so that its faces bind. The predicted states themselves are checked.
  const ControllerConfig config;
  MpcController mpc(config);
  Rng rng(8);
  int solved = 0, with_active_face = 0;
  for (int trial = 0; trial < 60; ++trial) {
    msgs::Corridor corridor = boxCorridor(Vec3(-2, -2, -1), Vec3(2, 2, 1), 0);
    for (int k = 0; k < 8; ++k) {
      Vec3 n(rng.normal(), rng.normal(), 0.3 * rng.normal());
      n.normalize();
      corridor.faces.push_back({n, rng.uniform(0.6, 1.5)});
    }
    KinematicState x0;
    x0.position = Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2));
    x0.velocity = Vec3(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-0.5, 0.5));
    x0.acceleration = Vec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-1, 1));
    const Vec3 goal(rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-2, 2));
    const auto path = straightPath(x0.position, goal, rng.uniform(1.0, 4.0), 0);
    const Command& cmd = mpc.track(odometryOf(x0, 0), path, corridor, 0);
    ASSERT_TRUE(testing::commandIsBounded(cmd, config.flatness));
    if (cmd.mode != CommandMode::Tracking || cmd.corridor_relaxed) continue;
    ++solved;
    ASSERT_TRUE(cmd.has_prediction);
    EXPECT_LT(worstViolation(cmd, config.mpc, corridor), 1e-6) << "trial " << trial;
    double closest = -1e9;
    for (int n = 1; n <= config.mpc.horizon_steps; ++n) {
      for (const auto& f : corridor.faces)
        closest = std::max(closest, f.signedDistance(cmd.predicted[static_cast<std::size_t>(n)].position));
    }
    if (closest > -1e-3) ++with_active_face;
  }
  EXPECT_GE(solved, 50);
  EXPECT_GE(with_active_face, 20);  // the corridor really constrained these plans
}

TEST(MpcController, TracksAStraightReferenceAndStopsAtItsEnd) {
  const ControllerConfig config;
  MpcController mpc(config);
  LaggedVehicle vehicle;
  vehicle.state.position = Vec3(0, 0, 1);
  const Vec3 end(6, 0, 1);
  std::vector<double> speeds;
  for (int tick = 0; tick < 800; ++tick) {
    const TimeNs now = fromSeconds(tick * kTick);
    const auto corridor = boxCorridor(Vec3(-1, -1, 0), Vec3(7, 1, 2), now);
    const auto path = straightPath(Vec3(0, 0, 1), end, 1.5, now);
    const Command& cmd = mpc.track(odometryOf(vehicle.state, now), path, corridor, now);
    ASSERT_EQ(cmd.mode, CommandMode::Tracking) << "tick " << tick;
    ASSERT_TRUE(testing::commandIsBounded(cmd, config.flatness));
    vehicle.step(cmd, kTick);
    speeds.push_back(vehicle.state.velocity.x());
  }
  EXPECT_LT(std::abs(vehicle.state.position.y()), 1e-6);
  EXPECT_LT(std::abs(vehicle.state.position.z() - 1.0), 1e-6);
  // Cruises steadily in the middle of the run. The references advance at v_r = 1.5 m/s from the
  // drone's own closest point, and the terminal-velocity weight of eq. 11 holds the cruise a
  // little below v_r (1.29 m/s with the field weights).
  for (int tick = 200; tick < 300; ++tick)
    EXPECT_NEAR(speeds[static_cast<std::size_t>(tick)], 1.29, 0.05) << tick;
  // ... and holds at the end of P.
  EXPECT_LT((vehicle.state.position - end).norm(), 0.02);
  EXPECT_LT(vehicle.state.velocity.norm(), 0.02);
}

TEST(MpcController, ReturnsIntoTheCorridorFromOutside) {
  // A gust has pushed the drone 0.25 m out of its corridor, still moving outwards: the rows are
  // relaxed by the overshoot of a maximal stop and then tightened, so the plan comes back inside,
  // and so does the drone.
  const ControllerConfig config;
  MpcController mpc(config);
  LaggedVehicle vehicle;
  vehicle.state.position = Vec3(1.25, 0, 1);
  vehicle.state.velocity = Vec3(0.5, 0, 0);
  const auto path = straightPath(Vec3(0, 0, 1), Vec3(0.8, 0, 1), 1.0);
  double outermost = 0.0;
  for (int tick = 0; tick < 300; ++tick) {
    const TimeNs now = fromSeconds(tick * kTick);
    auto corridor = boxCorridor(Vec3(-1, -1, 0), Vec3(1.0, 1, 2), now);
    auto p = path;
    p.stamp = now;
    const Command& cmd = mpc.track(odometryOf(vehicle.state, now), p, corridor, now);
    ASSERT_EQ(cmd.mode, CommandMode::Tracking) << "tick " << tick;
    if (tick == 0) {
      EXPECT_TRUE(cmd.corridor_relaxed);
      EXPECT_NEAR(cmd.corridor_violation, 0.25, 1e-12);
      // The end of the plan is back inside the corridor.
      EXPECT_LE(cmd.predicted.back().position.x(), 1.0 + 1e-6);
    }
    vehicle.step(cmd, kTick);
    outermost = std::max(outermost, vehicle.state.position.x());
    if (tick >= 150) {
      EXPECT_LE(vehicle.state.position.x(), 1.0) << "tick " << tick;  // back inside after 1.5 s
    }
  }
  // It stopped about as soon as a maximal stop would (0.5 m/s at 10 m/s^2 takes ~0.04 m).
  EXPECT_LT(outermost, 1.25 + 0.1);
  EXPECT_NEAR(vehicle.state.position.x(), 0.8, 0.05);
}

TEST(MpcController, BrakesAsHardAsAllowedWhenItCannotStopInside) {
  // 6 m/s towards a face 1 m ahead cannot stop in time (that takes ~2.3 m): the hard QP is
  // infeasible, the relaxed one (admitting the overshoot of a maximal stop) is solved.
  const ControllerConfig config;
  MpcController mpc(config);
  KinematicState x0;
  x0.velocity = Vec3(6, 0, 0);
  const auto corridor = boxCorridor(Vec3(-5, -2, -2), Vec3(1, 2, 2));
  const auto path = straightPath(Vec3::Zero(), Vec3(0.9, 0, 0), 2.0);
  const Command& cmd = mpc.track(odometryOf(x0, 0), path, corridor, 0);
  ASSERT_EQ(cmd.mode, CommandMode::Tracking);
  EXPECT_TRUE(cmd.corridor_relaxed);
  EXPECT_EQ(cmd.qp_solves, 2);
  // The plan brakes at the acceleration limit within a few steps.
  EXPECT_LT(cmd.predicted[4].acceleration.x(), -0.9 * config.mpc.limits.acceleration_x);
  // And no further than the maximal stop would go.
  double furthest = 0.0;
  for (const auto& s : cmd.predicted) furthest = std::max(furthest, s.position.x());
  EXPECT_LT(furthest, 6.0 * 6.0 / (2 * 10.0) + 6.0 * 0.1 + 0.05);
}

TEST(MpcController, WarmStartsAcrossTicksWithoutRefactoring) {
  // The solver persists: with an unchanged corridor a tick changes only q, l, u, so nothing is
  // refactored, and the last solution's duals name the active set at the first check.
  const ControllerConfig config;
  MpcController mpc(config);
  LaggedVehicle vehicle;
  std::vector<double> iterations;
  int refactored = 0;
  for (int tick = 0; tick < 300; ++tick) {
    const TimeNs now = fromSeconds(tick * kTick);
    const auto corridor = boxCorridor(Vec3(-1, -0.2, -1), Vec3(4, 1, 1), now);  // y >= -0.2 binds
    const auto path = straightPath(Vec3::Zero(), Vec3(3, -1, 0), 1.5, now);
    const Command& cmd = mpc.track(odometryOf(vehicle.state, now), path, corridor, now);
    ASSERT_EQ(cmd.mode, CommandMode::Tracking);
    if (tick > 0) {
      iterations.push_back(cmd.qp.iterations);
      refactored += cmd.qp.factorizations > 0 ? 1 : 0;
    }
    vehicle.step(cmd, kTick);
  }
  EXPECT_LE(median(iterations), config.mpc.solver.check_interval);
  EXPECT_LT(refactored, 10);  // adaptive rho may refactor now and then
  EXPECT_GE(vehicle.state.position.y(), -0.2 - 1e-6);
}

TEST(MpcController, GrowsForACorridorWithMoreFacesThanReserved) {
  const ControllerConfig config;
  MpcController mpc(config);
  msgs::Corridor corridor = boxCorridor(Vec3(-2, -2, -2), Vec3(2, 2, 2));
  for (int k = 0; k < 24; ++k) {
    const double angle = 2.0 * kPi * k / 24.0;
    corridor.faces.push_back({Vec3(std::cos(angle), std::sin(angle), 0.0), 1.0});
  }
  const Command& cmd = mpc.track(odometryOf(KinematicState{}, 0),
                                 straightPath(Vec3::Zero(), Vec3(3, 0.5, 0), 2.0), corridor, 0);
  ASSERT_EQ(cmd.mode, CommandMode::Tracking);
  EXPECT_TRUE(cmd.solver_rebuilt);
  EXPECT_GE(mpc.problem().faceCapacity(), 30);
  EXPECT_LT(worstViolation(cmd, config.mpc, corridor), 1e-6);
}

TEST(MpcController, IsDeterministic) {
  const ControllerConfig config;
  MpcController a(config), b(config);
  LaggedVehicle va, vb;
  for (int tick = 0; tick < 100; ++tick) {
    const TimeNs now = fromSeconds(tick * kTick);
    const auto corridor = boxCorridor(Vec3(-1, -1, -1), Vec3(2, 0.3, 1), now);
    const auto path = straightPath(Vec3::Zero(), Vec3(3, 1, 0), 2.0, now);
    const Command& ca = a.track(odometryOf(va.state, now), path, corridor, now);
    const Command& cb = b.track(odometryOf(vb.state, now), path, corridor, now);
    ASSERT_EQ(ca.output.body_rate, cb.output.body_rate);
    ASSERT_EQ(ca.output.throttle, cb.output.throttle);
    va.step(ca, kTick);
    vb.step(cb, kTick);
  }
}

TEST(ControllerConfig, LoadsTheShippedFileAndRejectsBadValues) {
  const ControllerConfig shipped =
      ControllerConfig::loadFile(std::string(SLOPENAV_CONFIG_DIR) + "/control.yaml");
  const ControllerConfig defaults;
  EXPECT_EQ(shipped.mpc.horizon_steps, defaults.mpc.horizon_steps);
  EXPECT_DOUBLE_EQ(shipped.mpc.step, defaults.mpc.step);
  EXPECT_EQ(shipped.mpc.weights.position, defaults.mpc.weights.position);
  EXPECT_EQ(shipped.mpc.weights.jerk_change, defaults.mpc.weights.jerk_change);
  EXPECT_DOUBLE_EQ(shipped.mpc.limits.acceleration_z_min, defaults.mpc.limits.acceleration_z_min);
  EXPECT_DOUBLE_EQ(shipped.flatness.hover_throttle, defaults.flatness.hover_throttle);
  EXPECT_NEAR(shipped.flatness.max_tilt, defaults.flatness.max_tilt, 1e-12);
  EXPECT_EQ(shipped.mpc.solver.max_iterations, defaults.mpc.solver.max_iterations);
  EXPECT_EQ(shipped.mpc.solver.polish, defaults.mpc.solver.polish);
  EXPECT_DOUBLE_EQ(shipped.fallback.odometry_timeout, defaults.fallback.odometry_timeout);
  EXPECT_DOUBLE_EQ(shipped.mpc.limits.jerk.x(), defaults.mpc.limits.jerk.x());
  EXPECT_DOUBLE_EQ(shipped.brake.acceleration_time_constant, defaults.brake.acceleration_time_constant);
  EXPECT_DOUBLE_EQ(shipped.brake.velocity_time_constant, defaults.brake.velocity_time_constant);
  EXPECT_DOUBLE_EQ(shipped.brake.speed_scale, defaults.brake.speed_scale);
  EXPECT_DOUBLE_EQ(shipped.brake.position_time_constant, defaults.brake.position_time_constant);
  EXPECT_DOUBLE_EQ(shipped.brake.max_hold_speed, defaults.brake.max_hold_speed);
  EXPECT_DOUBLE_EQ(shipped.brake.hold_settle_speed, defaults.brake.hold_settle_speed);

  auto load = [](const std::string& text) {
    const ConfigNode root = ConfigNode::fromString(text, "control.yaml");
    ControllerConfig c = ControllerConfig::fromYaml(root);
    root.finish();
    return c;
  };
  EXPECT_THROW(load("mpc: {horizon_step: 15}\n"), ConfigError);                   // typo
  EXPECT_THROW(load("mpc: {limits: {acceleration_z_min: -12}}\n"), ConfigError);  // below -g
  EXPECT_THROW(load("mpc: {command_lookahead_s: 0.9, horizon_steps: 5}\n"), ConfigError);
  EXPECT_THROW(load("mpc: {weights: {position: [0, 1, 1]}}\n"), ConfigError);
  EXPECT_THROW(load("flatness: {hover_throttle: 0.95}\n"), ConfigError);
  EXPECT_THROW(load("solver: {check_interval: 10, adaptive_rho_interval: 15}\n"), ConfigError);
  EXPECT_THROW(load("brake: {velocity_time_constant_s: 0.1}\n"), ConfigError);  // below 4 tau_a
  EXPECT_THROW(load("brake: {speed_scale: 2}\n"), ConfigError);                 // unit suffix missing
  EXPECT_EQ(load("mpc: {horizon_steps: 20}\nsolver: {polish: false}\n").mpc.horizon_steps, 20);
}

}  // namespace
}  // namespace slopenav::control
