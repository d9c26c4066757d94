#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "closed_loop_fixture.hpp"
#include "control_fixtures.hpp"
#include "slopenav/control/braking_profile.hpp"

// The controller flying the real vehicle model (quadrotor dynamics, motor lag, rotor drag, the
// PX4-like rate autopilot at 1 kHz) at 100 Hz, fed with the true state plus white noise of
// sigma 0.01 m, 0.02 m/s and 0.3 m/s^2 per axis, as a LiDAR-inertial odometry delivers it.

namespace slopenav::control {
namespace {

using testing::boxCorridor;
using testing::ClosedLoopFlight;
using testing::EstimateNoise;
using testing::FlightSample;
using testing::straightPath;

const Vec3 kStart(0, 0, 2);

const Command& brakeWithoutCorridor(MpcController& mpc, const msgs::Odometry& odom, TimeNs now) {
  return mpc.brake(odom, nullptr, now);
}

/// RMS over samples [from, end) of a per-sample value.
template <typename F>
double rmsOf(const std::vector<FlightSample>& samples, std::size_t from, F value) {
  double sum = 0.0;
  for (std::size_t i = from; i < samples.size(); ++i) sum += value(samples[i]);
  return std::sqrt(sum / static_cast<double>(samples.size() - from));
}

double rollPitchRateRms(const std::vector<FlightSample>& s, std::size_t from) {
  return rmsOf(s, from, [](const FlightSample& x) { return x.body_rate.head<2>().squaredNorm(); });
}

double speedRms(const std::vector<FlightSample>& s, std::size_t from) {
  return rmsOf(s, from, [](const FlightSample& x) { return x.velocity.squaredNorm(); });
}

double farthestFrom(const std::vector<FlightSample>& s, std::size_t from, const Vec3& point) {
  double far = 0.0;
  for (std::size_t i = from; i < s.size(); ++i) far = std::max(far, (s[i].position - point).norm());
  return far;
}

TEST(ClosedLoop, BrakeAndHoldFromRestIsQuietAndStaysPut) {
  // The failure seen in the first flights: the time-optimal brake, re-planned on a noisy estimate
  // at rest, chattered at saturated rates and drifted off at 2 m/s within 2 s. Now, for 10 s and
  // three seeds: within 0.1 m of the start, under 0.05 m/s RMS, rates under 0.5 rad/s RMS.
  const ControllerConfig config;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ClosedLoopFlight flight(config, ClosedLoopFlight::startAt(kStart), EstimateNoise{}, seed);
    flight.fly(10.0, brakeWithoutCorridor);
    const auto& s = flight.samples();
    EXPECT_LT(farthestFrom(s, 0, kStart), 0.1) << "seed " << seed;
    EXPECT_LT(speedRms(s, 0), 0.05) << "seed " << seed;
    EXPECT_LT(rollPitchRateRms(s, 0), 0.5) << "seed " << seed;
    const std::string tag = "seed" + std::to_string(seed) + "_";
    RecordProperty(tag + "farthest_m", std::to_string(farthestFrom(s, 0, kStart)));
    RecordProperty(tag + "speed_rms_mps", std::to_string(speedRms(s, 0)));
    RecordProperty(tag + "rate_rms_rad_s", std::to_string(rollPitchRateRms(s, 0)));
    RecordProperty(tag + "commanded_rate_rms_rad_s", std::to_string(rmsOf(s, 0, [](const FlightSample& x) {
                     return x.commanded_rate.head<2>().squaredNorm();
                   })));
    for (const FlightSample& x : s) {
      ASSERT_EQ(x.mode, CommandMode::BrakeJerkLimited);
      ASSERT_LE(x.commanded_rate.head<2>().norm(), config.flatness.max_roll_pitch_rate + 1e-9);
    }
  }
}

TEST(ClosedLoop, BrakeAndHoldHoldsAgainstWind) {
  // A 3 m/s wind from the start: the drone leans into it and holds its place (the acceleration
  // loop closes on the measured acceleration, which integrates the tilt), within 0.15 m.
  const ControllerConfig config;
  ClosedLoopFlight flight(config, ClosedLoopFlight::startAt(kStart), EstimateNoise{}, 4);
  flight.setWind(Vec3(3.0, 0, 0));
  flight.fly(10.0, brakeWithoutCorridor);
  const auto& s = flight.samples();
  EXPECT_LT(farthestFrom(s, 0, kStart), 0.15);
  RecordProperty("farthest_m", std::to_string(farthestFrom(s, 0, kStart)));
  const FlightSample& last = s.back();
  RecordProperty("final_horizontal_offset_m", std::to_string((last.position - kStart).head<2>().norm()));
  EXPECT_LT((last.position - kStart).head<2>().norm(), 0.05);  // no horizontal offset left
  EXPECT_GT(last.tilt, 0.05);                                  // leaning into the wind
}

TEST(ClosedLoop, BrakesFromThreeMetresPerSecondAsShortAsTheLimitsAllowAndHolds) {
  // The distance the limits allow: the time-optimal stop within the MPC's acceleration limit and
  // the jerk that the body-rate limit allows at hover thrust (max_roll_pitch_rate g; the MPC's
  // own jerk limit is higher than the vehicle can fly). The margin, 0.12 m, is the 0.04 s the rate
  // loop takes to respond, at 3 m/s.
  const ControllerConfig config;
  const Vec3 v0(3, 0, 0);
  ClosedLoopFlight flight(config, ClosedLoopFlight::startAt(kStart, v0), EstimateNoise{}, 5);
  flight.fly(5.0, brakeWithoutCorridor);
  const auto& s = flight.samples();
  MpcLimits flyable = config.mpc.limits;
  flyable.jerk = flyable.jerk.cwiseMin(Vec3::Constant(config.flatness.max_roll_pitch_rate * kGravity));
  KinematicState start;
  start.velocity = v0;
  const BrakingProfile optimal(start, flyable);
  const double allowed = optimal.stateAt(optimal.duration()).position.x();
  double furthest = 0.0;
  for (const FlightSample& x : s) furthest = std::max(furthest, x.position.x() - kStart.x());
  RecordProperty("stop_m", std::to_string(furthest));
  RecordProperty("allowed_m", std::to_string(allowed));
  EXPECT_LT(furthest, allowed + 0.12);
  EXPECT_GT(furthest, 0.8 * allowed);  // and it did not stop by magic
  // Straight: no sideways or vertical excursion to speak of.
  for (const FlightSample& x : s) EXPECT_LT(std::hypot(x.position.y(), x.position.z() - kStart.z()), 0.05);
  // Holds: over the last 3 s, within 5 cm of where it is at t = 2 s, quietly.
  const std::size_t settled = 200;
  EXPECT_LT(farthestFrom(s, settled, s[settled].position), 0.05);
  EXPECT_LT(speedRms(s, settled), 0.05);
  EXPECT_LT(rollPitchRateRms(s, settled), 0.5);
}

TEST(ClosedLoop, TracksAStraightPathInsideItsCorridor) {
  // A 7 m straight path at v_r = 1.5 m/s in a corridor 1 m wide and 1 m high: the drone follows
  // within 5 cm laterally and vertically, never leaves the corridor, cruises above 1.2 m/s and
  // stops at the path's end.
  const ControllerConfig config;
  ClosedLoopFlight flight(config, ClosedLoopFlight::startAt(kStart), EstimateNoise{}, 6);
  const Vec3 end = kStart + Vec3(7, 0, 0);
  const Vec3 lo(-1, -0.5, 1.5), hi(8, 0.5, 2.5);
  flight.fly(9.0, [&](MpcController& mpc, const msgs::Odometry& odom, TimeNs now) -> const Command& {
    return mpc.track(odom, straightPath(kStart, end, 1.5, now), boxCorridor(lo, hi, now), now);
  });
  const auto& s = flight.samples();
  double cross_track = 0.0, cruise = 0.0;
  for (const FlightSample& x : s) {
    ASSERT_EQ(x.mode, CommandMode::Tracking);
    cross_track = std::max(cross_track, std::hypot(x.position.y(), x.position.z() - kStart.z()));
    cruise = std::max(cruise, x.velocity.x());
    EXPECT_TRUE((x.position.array() >= lo.array()).all() && (x.position.array() <= hi.array()).all());
  }
  RecordProperty("cross_track_m", std::to_string(cross_track));
  RecordProperty("cruise_mps", std::to_string(cruise));
  RecordProperty("end_error_m", std::to_string((s.back().position - end).norm()));
  EXPECT_LT(cross_track, 0.05);
  EXPECT_GT(cruise, 1.2);
  EXPECT_LT(cruise, 1.6);
  EXPECT_LT((s.back().position - end).norm(), 0.1);
  EXPECT_LT(s.back().velocity.norm(), 0.1);
}

TEST(ClosedLoop, BrakesInTheCorridorBeforeItsFace) {
  // At 2 m/s towards a corridor face 0.8 m ahead (the maximal stop takes 0.3 m, the vehicle's own
  // lags about 0.2 m more): braking inside the corridor stops before the face, for three seeds,
  // and then holds.
  const ControllerConfig config;
  const double face = 0.8;
  const msgs::Corridor corridor = boxCorridor(Vec3(-3, -1, 1), Vec3(face, 1, 3), 0);
  for (std::uint64_t seed : {7u, 8u, 9u}) {
    ClosedLoopFlight flight(config, ClosedLoopFlight::startAt(kStart, Vec3(2, 0, 0)), EstimateNoise{}, seed);
    flight.fly(4.0, [&](MpcController& mpc, const msgs::Odometry& odom, TimeNs now) -> const Command& {
      return mpc.brake(odom, &corridor, now);
    });
    const auto& s = flight.samples();
    double furthest = 0.0;
    for (const FlightSample& x : s) {
      ASSERT_EQ(x.mode, CommandMode::BrakeInCorridor);
      furthest = std::max(furthest, x.position.x());
    }
    EXPECT_LT(furthest, face) << "seed " << seed;
    RecordProperty("seed" + std::to_string(seed) + "_stop_m", std::to_string(furthest));
    EXPECT_LT(speedRms(s, 200), 0.05) << "seed " << seed;
  }
}

}  // namespace
}  // namespace slopenav::control
