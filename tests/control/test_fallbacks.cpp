#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <set>
#include <string>

#include "control_fixtures.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/control/braking_profile.hpp"
#include "slopenav/control/mpc_controller.hpp"

namespace slopenav::control {
namespace {

using testing::boxCorridor;
using testing::LaggedVehicle;
using testing::odometryOf;
using testing::straightPath;

constexpr double kTick = 0.01;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// --- The closed-form brake --------------------------------------------------------------------

TEST(BrakingProfile, StopsExactlyWithinTheLimits) {
  const MpcLimits limits;
  Rng rng(2);
  for (int trial = 0; trial < 300; ++trial) {
    KinematicState start;
    start.position = Vec3(rng.normal(), rng.normal(), rng.normal());
    start.velocity = Vec3(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(-8, 8));
    start.acceleration = Vec3(rng.uniform(-10, 10), rng.uniform(-10, 10),
                              rng.uniform(limits.acceleration_z_min, limits.acceleration_z_max));
    const BrakingProfile profile(start, limits);
    const double T = profile.duration();
    const KinematicState end = profile.stateAt(T);
    const KinematicState later = profile.stateAt(T + 1.0);
    EXPECT_LT(end.velocity.norm(), 1e-9) << "trial " << trial;
    EXPECT_LT(end.acceleration.norm(), 1e-9) << "trial " << trial;
    EXPECT_EQ(later.velocity, Vec3::Zero());  // at rest it holds exactly
    EXPECT_LT((later.position - end.position).norm(), 1e-12);
    const double h = T / 200.0;
    for (double t = 0.0; t <= T; t += h) {
      const KinematicState s = profile.stateAt(t);
      const Vec3 j = (profile.stateAt(t + h).acceleration - s.acceleration) / h;  // mean jerk over [t, t + h]
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_LE(std::abs(j[axis]), limits.jerk[axis] + 1e-6);
        EXPECT_LE(s.acceleration[axis], limits.accelerationMax(axis) + 1e-9);
        EXPECT_GE(s.acceleration[axis], limits.accelerationMin(axis) - 1e-9);
      }
    }
  }
}

TEST(BrakingProfile, MatchesTheAnalyticTrapezoidalStop) {
  // From 4 m/s at rest acceleration with |a| <= 10, |j| <= 100: 0.1 s ramp, 0.3 s hold, 0.1 s
  // ramp; a symmetric trapezoid, so the distance is v0 T / 2 = 1 m.
  KinematicState start;
  start.velocity = Vec3(4, 0, 0);
  MpcLimits limits;
  limits.jerk = Vec3::Constant(100.0);
  const BrakingProfile profile(start, limits);
  EXPECT_NEAR(profile.duration(), 0.5, 1e-12);
  EXPECT_NEAR(profile.stateAt(0.5).position.x(), 1.0, 1e-12);
  EXPECT_NEAR(profile.stateAt(0.25).acceleration.x(), -10.0, 1e-12);
}

TEST(BrakingProfile, BringsAnOutOfLimitAccelerationBackAndStops) {
  KinematicState start;
  start.acceleration = Vec3(15, 0, -9.0);
  const BrakingProfile profile(start, MpcLimits{});
  const KinematicState end = profile.stateAt(profile.duration());
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_LT(end.acceleration.norm(), 1e-9);
}

// --- Every fallback cause ---------------------------------------------------------------------

// One fallback scenario: what the controller is asked each tick, given the tick's time and the
// vehicle state.
using Call = std::function<const Command&(MpcController&, const KinematicState&, TimeNs)>;

struct Outcome {
  ControlFault fault = ControlFault::None;
  CommandMode mode = CommandMode::Tracking;
  double final_speed = 0.0;
  double peak_speed = 0.0;
  bool bounded = true;
};

// Flies 3 s of fallback from 3 m/s with a lagged double integrator, after 1 s of normal tracking
// that leaves a valid corridor behind.
Outcome flyFallback(const ControllerConfig& config, const Call& call) {
  MpcController mpc(config);
  LaggedVehicle vehicle;
  vehicle.state.position = Vec3(0, 0, 1);
  const auto corridor_at = [](TimeNs now) { return boxCorridor(Vec3(-20, -5, 0), Vec3(20, 5, 3), now); };
  // Track first so that a last valid corridor exists, speeding up to about 3 m/s.
  for (int tick = 0; tick < 200; ++tick) {
    const TimeNs now = fromSeconds(tick * kTick);
    const Command& cmd =
        mpc.track(odometryOf(vehicle.state, now), straightPath(Vec3(0, 0, 1), Vec3(40, 0, 1), 3.0, now),
                  corridor_at(now), now);
    EXPECT_EQ(cmd.mode, CommandMode::Tracking);
    vehicle.step(cmd, kTick);
  }
  Outcome out;
  for (int tick = 200; tick < 500; ++tick) {
    const TimeNs now = fromSeconds(tick * kTick);
    const Command& cmd = call(mpc, vehicle.state, now);
    if (tick == 200) {
      out.fault = cmd.fault;
      out.mode = cmd.mode;
    }
    out.bounded = out.bounded && testing::commandIsBounded(cmd, config.flatness);
    vehicle.step(cmd, kTick);
    out.peak_speed = std::max(out.peak_speed, vehicle.state.velocity.norm());
  }
  out.final_speed = vehicle.state.velocity.norm();
  return out;
}

void expectBrakes(const Outcome& o, ControlFault fault, CommandMode mode) {
  EXPECT_EQ(o.fault, fault) << toString(o.fault);
  EXPECT_EQ(o.mode, mode) << toString(o.mode);
  EXPECT_TRUE(o.bounded);
  EXPECT_LT(o.peak_speed, 3.3);    // it never speeds up
  EXPECT_LT(o.final_speed, 0.02);  // and comes to a stop
}

const msgs::ReferencePath kPath = straightPath(Vec3(0, 0, 1), Vec3(40, 0, 1), 3.0);

msgs::ReferencePath pathAt(TimeNs now) {
  auto p = kPath;
  p.stamp = now;
  return p;
}

msgs::Corridor corridorAt(TimeNs now) { return boxCorridor(Vec3(-20, -5, 0), Vec3(20, 5, 3), now); }

TEST(Fallbacks, StaleOdometryBrakesInTheLastValidCorridor) {
  const ControllerConfig config;
  const Outcome o =
      flyFallback(config, [](MpcController& mpc, const KinematicState& s, TimeNs now) -> const Command& {
        // The estimate is fresh enough to brake from, but 0.1 s old: beyond the 0.05 s timeout.
        return mpc.track(odometryOf(s, now - fromSeconds(0.1)), pathAt(now), corridorAt(now), now);
      });
  expectBrakes(o, ControlFault::StaleOdometry, CommandMode::BrakeInCorridor);
}

TEST(Fallbacks, StalePathOrCorridorBrakes) {
  const ControllerConfig config;
  const Outcome path =
      flyFallback(config, [](MpcController& mpc, const KinematicState& s, TimeNs now) -> const Command& {
        return mpc.track(odometryOf(s, now), pathAt(now - fromSeconds(0.5)), corridorAt(now), now);
      });
  expectBrakes(path, ControlFault::StalePlan, CommandMode::BrakeInCorridor);
  const Outcome corridor =
      flyFallback(config, [](MpcController& mpc, const KinematicState& s, TimeNs now) -> const Command& {
        return mpc.track(odometryOf(s, now), pathAt(now), corridorAt(now - fromSeconds(0.5)), now);
      });
  expectBrakes(corridor, ControlFault::StalePlan, CommandMode::BrakeInCorridor);
}

TEST(Fallbacks, CorridorFailureBrakesInTheLastValidCorridor) {
  const ControllerConfig config;
  const Outcome empty =
      flyFallback(config, [](MpcController& mpc, const KinematicState& s, TimeNs now) -> const Command& {
        msgs::Corridor none;
        none.stamp = now;
        return mpc.track(odometryOf(s, now), pathAt(now), none, now);
      });
  expectBrakes(empty, ControlFault::CorridorFailure, CommandMode::BrakeInCorridor);
  const Outcome nan_face =
      flyFallback(config, [](MpcController& mpc, const KinematicState& s, TimeNs now) -> const Command& {
        auto c = corridorAt(now);
        c.faces[2].offset = kNaN;
        return mpc.track(odometryOf(s, now), pathAt(now), c, now);
      });
  expectBrakes(nan_face, ControlFault::CorridorFailure, CommandMode::BrakeInCorridor);
}

TEST(Fallbacks, InvalidPathBrakes) {
  const ControllerConfig config;
  const Outcome o =
      flyFallback(config, [](MpcController& mpc, const KinematicState& s, TimeNs now) -> const Command& {
        auto p = pathAt(now);
        p.points[1].y() = kNaN;
        return mpc.track(odometryOf(s, now), p, corridorAt(now), now);
      });
  expectBrakes(o, ControlFault::InvalidPath, CommandMode::BrakeInCorridor);
  const Outcome negative =
      flyFallback(config, [](MpcController& mpc, const KinematicState& s, TimeNs now) -> const Command& {
        auto p = pathAt(now);
        p.reference_speed = -1.0;
        return mpc.track(odometryOf(s, now), p, corridorAt(now), now);
      });
  expectBrakes(negative, ControlFault::InvalidPath, CommandMode::BrakeInCorridor);
}

TEST(Fallbacks, ABrakeTheCallerAsksForStopsInTheGivenCorridorWithNoFaultOfItsOwn) {
  const ControllerConfig config;
  const Outcome o =
      flyFallback(config, [](MpcController& mpc, const KinematicState& s, TimeNs now) -> const Command& {
        return mpc.brake(odometryOf(s, now), mpc.lastValidCorridor(), now);
      });
  expectBrakes(o, ControlFault::None, CommandMode::BrakeInCorridor);
}

TEST(Fallbacks, WithoutACorridorTheJerkLimitedBrakeStops) {
  const ControllerConfig config;
  const Outcome o =
      flyFallback(config, [](MpcController& mpc, const KinematicState& s, TimeNs now) -> const Command& {
        return mpc.brake(odometryOf(s, now), nullptr, now);
      });
  expectBrakes(o, ControlFault::None, CommandMode::BrakeJerkLimited);
}

TEST(Fallbacks, AFrozenEstimateLevelsOffInsteadOfTurningOn) {
  // The estimate stops updating (the caller keeps passing the last one): the brake follows its
  // own prediction from that estimate over its age, so the commanded rates die out as the
  // predicted motion comes to rest, instead of repeating the first tick's turn.
  const ControllerConfig config;
  MpcController mpc(config);
  KinematicState s;
  s.position = Vec3(0, 0, 1);
  s.velocity = Vec3(2, 0, 0);
  const msgs::Odometry frozen = odometryOf(s, 0);
  const Command& first = mpc.brake(frozen, nullptr, 0);
  EXPECT_LT(first.output.body_rate.y(), -1.0);  // pitching back hard
  for (double t = 0.01; t < 1.5; t += kTick) {
    const Command& cmd = mpc.brake(frozen, nullptr, fromSeconds(t));
    EXPECT_TRUE(testing::commandIsBounded(cmd, config.flatness));
    if (t > 1.2) {
      EXPECT_LT(cmd.output.body_rate.norm(), 0.05) << t;
      EXPECT_NEAR(cmd.output.throttle, config.flatness.hover_throttle, 0.01) << t;
    }
  }
}

TEST(Fallbacks, ABrakeEpisodeKeepsOneHoldPoint) {
  // At rest with a noisy estimate, every brake tick of an episode holds the same point, so the
  // hold cannot wander with the noise. Tracking ends the episode, and so does a pause longer than
  // the plan timeout; the next brake then holds where the drone is then.
  const ControllerConfig config;
  MpcController mpc(config);
  Rng rng(3);
  const auto noisy = [&rng](const Vec3& p, TimeNs now) {
    KinematicState s;
    s.position = p + 0.01 * Vec3(rng.normal(), rng.normal(), rng.normal());
    s.velocity = 0.02 * Vec3(rng.normal(), rng.normal(), rng.normal());
    s.acceleration = 0.3 * Vec3(rng.normal(), rng.normal(), rng.normal());
    return odometryOf(s, now);
  };
  const Vec3 here(1, 2, 1);
  const Vec3 hold = mpc.brake(noisy(here, 0), nullptr, 0).hold_point;
  EXPECT_LT((hold - here).norm(), 0.05);
  for (int tick = 1; tick < 100; ++tick) {
    const TimeNs now = fromSeconds(tick * kTick);
    EXPECT_EQ(mpc.brake(noisy(here, now), nullptr, now).hold_point, hold);
  }
  // A pause beyond plan_timeout: a new episode, holding the new place.
  const Vec3 there(3, 2, 1);
  const TimeNs later = fromSeconds(1.0 + 2 * config.fallback.plan_timeout);
  EXPECT_LT((mpc.brake(noisy(there, later), nullptr, later).hold_point - there).norm(), 0.05);
  // Tracking in between: a new episode as well.
  const TimeNs t1 = later + fromSeconds(kTick);
  const msgs::Odometry at_rest = odometryOf(KinematicState{here, Vec3::Zero(), Vec3::Zero()}, t1);
  ASSERT_EQ(mpc.track(at_rest, pathAt(t1), corridorAt(t1), t1).mode, CommandMode::Tracking);
  const TimeNs t2 = t1 + fromSeconds(kTick);
  EXPECT_LT((mpc.brake(noisy(here, t2), nullptr, t2).hold_point - here).norm(), 0.05);
}

TEST(Fallbacks, InfeasibleQpBrakes) {
  // A corridor with no inside (x <= -1 and x >= 1): infeasible even when relaxed. The older valid
  // corridor differs, so the brake holds inside that one.
  const ControllerConfig config;
  const Outcome o =
      flyFallback(config, [](MpcController& mpc, const KinematicState& s, TimeNs now) -> const Command& {
        msgs::Corridor c = corridorAt(now);
        c.faces.push_back({Vec3(1, 0, 0), -1.0});
        c.faces.push_back({Vec3(-1, 0, 0), -1.0});
        return mpc.track(odometryOf(s, now), pathAt(now), c, now);
      });
  expectBrakes(o, ControlFault::QpInfeasible, CommandMode::BrakeInCorridor);
}

TEST(Fallbacks, UnsolvedQpBrakes) {
  // An iteration budget far too small to converge, and no polish to finish early: the QP is
  // reported unsolved, and the brake (whose QP the same budget cannot solve either) falls through
  // to the jerk-limited stop.
  ControllerConfig config;
  config.mpc.solver.polish = false;
  config.mpc.solver.max_iterations = 1;
  config.mpc.solver.check_interval = 1;
  config.mpc.solver.adaptive_rho_interval = 1;
  MpcController mpc(config);
  KinematicState s;
  s.velocity = Vec3(2, 0, 0);
  const Command& cmd = mpc.track(odometryOf(s, 0), pathAt(0), corridorAt(0), 0);
  EXPECT_EQ(cmd.fault, ControlFault::QpNotSolved);
  EXPECT_EQ(cmd.mode, CommandMode::BrakeJerkLimited);
  EXPECT_TRUE(testing::commandIsBounded(cmd, config.flatness));
  // Braking: the rates pitch back, and the predicted acceleration is negative after one step.
  EXPECT_LT(cmd.jerk_setpoint.x(), 0.0);
  EXPECT_LT(cmd.output.body_rate.y(), 0.0);
  EXPECT_LT(cmd.predicted[1].acceleration.x(), 0.0);
}

TEST(Fallbacks, InvalidOdometryLevelsTheAttitude) {
  const ControllerConfig config;
  MpcController mpc(config);
  KinematicState s;
  s.velocity = Vec3(kNaN, 0, 0);
  msgs::Odometry odom = odometryOf(s, 0);
  odom.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX()));  // rolled 0.3 rad left
  const Command& cmd = mpc.track(odom, pathAt(0), corridorAt(0), 0);
  EXPECT_EQ(cmd.fault, ControlFault::InvalidOdometry);
  EXPECT_EQ(cmd.mode, CommandMode::LevelHover);
  EXPECT_DOUBLE_EQ(cmd.output.throttle, config.flatness.hover_throttle);
  EXPECT_LT(cmd.output.body_rate.x(), 0.0);  // rolls back right
  EXPECT_NEAR(cmd.output.body_rate.y(), 0.0, 1e-12);
  odom.orientation.coeffs().setConstant(kNaN);
  const Command& blind = mpc.track(odom, pathAt(0), corridorAt(0), 0);
  EXPECT_EQ(blind.output.body_rate, Vec3::Zero());
  EXPECT_TRUE(testing::commandIsBounded(blind, config.flatness));
}

TEST(Fallbacks, WithoutAnEstimateItHovers) {
  const ControllerConfig config;
  MpcController mpc(config);
  const Command& cmd = mpc.hoverWithoutEstimate(0);
  EXPECT_EQ(cmd.fault, ControlFault::None);
  EXPECT_EQ(cmd.mode, CommandMode::LevelHover);
  EXPECT_EQ(cmd.output.body_rate, Vec3::Zero());
  EXPECT_DOUBLE_EQ(cmd.output.throttle, config.flatness.hover_throttle);
  // A braking request with an unusable estimate is an invalid-odometry hover.
  msgs::Odometry broken;
  broken.position = Vec3::Constant(kNaN);
  const Command& other = mpc.brake(broken, nullptr, 0);
  EXPECT_EQ(other.fault, ControlFault::InvalidOdometry);
  EXPECT_EQ(other.mode, CommandMode::LevelHover);
}

}  // namespace
}  // namespace slopenav::control
