#pragma once
// The controller flying the real vehicle model: vehicle::Quadrotor with vehicle::RateAutopilot at
// 1 kHz, the controller at 100 Hz, fed with the true state plus white, seeded estimation noise
// (what a LiDAR-inertial odometry delivers, per component and axis).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "slopenav/common/rng.hpp"
#include "slopenav/control/mpc_controller.hpp"
#include "slopenav/vehicle/quadrotor.hpp"
#include "slopenav/vehicle/rate_autopilot.hpp"

namespace slopenav::control::testing {

/// Standard deviations of the noise on the odometry the controller sees.
struct EstimateNoise {
  double position = 0.01;     ///< m
  double velocity = 0.02;     ///< m/s
  double acceleration = 0.3;  ///< m/s^2
};

/// One controller tick: the command for the (noisy) odometry at `now`.
using Decide = std::function<const Command&(MpcController&, const msgs::Odometry&, TimeNs)>;

/// The truth and the command at one controller tick.
struct FlightSample {
  double t = 0.0;  ///< s
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 body_rate = Vec3::Zero();       ///< true, rad/s
  Vec3 commanded_rate = Vec3::Zero();  ///< rad/s
  double throttle = 0.0;
  CommandMode mode = CommandMode::Tracking;
  ControlFault fault = ControlFault::None;
  double tilt = 0.0;  ///< rad, angle of body z from vertical
  Vec3 hold_point = Vec3::Zero();
};

class ClosedLoopFlight {
 public:
  ClosedLoopFlight(const ControllerConfig& config, const vehicle::QuadrotorState& start,
                   const EstimateNoise& noise, std::uint64_t seed)
      : controller_(config),
        quadrotor_(vehicle::QuadrotorParams{}, start),
        autopilot_(vehicle::RateAutopilotParams{}, vehicle::QuadrotorParams{}),
        noise_(noise),
        rng_(seed) {}

  /// At rest at `position` (level, hover thrust), moving at `velocity`.
  static vehicle::QuadrotorState startAt(const Vec3& position, const Vec3& velocity = Vec3::Zero()) {
    vehicle::QuadrotorState s = vehicle::QuadrotorState::hovering(vehicle::QuadrotorParams{}, position, 0.0);
    s.velocity = velocity;
    return s;
  }

  /// A steady wind (world frame, m/s) from now on.
  void setWind(const Vec3& wind) { wind_ = wind; }

  /// Flies `seconds` more; every 10th vehicle step is a controller tick.
  void fly(double seconds, const Decide& decide) {
    const double dt = toSeconds(quadrotor_.period());
    const long steps = std::lround(seconds / dt);
    for (long k = 0; k < steps; ++k, ++step_) {
      if (step_ % kStepsPerTick == 0) tick(decide);
      quadrotor_.step(autopilot_.update(command_, quadrotor_.state().body_rate, dt), wind_);
    }
  }

  const std::vector<FlightSample>& samples() const { return samples_; }
  const vehicle::Quadrotor& quadrotor() const { return quadrotor_; }
  MpcController& controller() { return controller_; }

 private:
  static constexpr long kStepsPerTick = 10;  // 1 kHz vehicle, 100 Hz controller

  Vec3 gaussian(double sigma) { return sigma * Vec3(rng_.normal(), rng_.normal(), rng_.normal()); }

  void tick(const Decide& decide) {
    const TimeNs now = quadrotor_.time();
    msgs::Odometry odom = quadrotor_.truthOdometry();
    odom.position += gaussian(noise_.position);
    odom.velocity += gaussian(noise_.velocity);
    odom.acceleration += gaussian(noise_.acceleration);
    odom.source = msgs::OdometrySource::Lio;
    const Command& cmd = decide(controller_, odom, now);
    command_ = cmd.output;
    const vehicle::QuadrotorState& s = quadrotor_.state();
    FlightSample sample;
    sample.t = toSeconds(now);
    sample.position = s.position;
    sample.velocity = s.velocity;
    sample.body_rate = s.body_rate;
    sample.commanded_rate = cmd.output.body_rate;
    sample.throttle = cmd.output.throttle;
    sample.mode = cmd.mode;
    sample.fault = cmd.fault;
    sample.hold_point = cmd.hold_point;
    sample.tilt = std::acos(std::clamp((s.orientation * Vec3::UnitZ()).z(), -1.0, 1.0));
    samples_.push_back(sample);
  }

  MpcController controller_;
  vehicle::Quadrotor quadrotor_;
  vehicle::RateAutopilot autopilot_;
  EstimateNoise noise_;
  Rng rng_;
  msgs::BodyRateThrust command_;
  Vec3 wind_ = Vec3::Zero();
  long step_ = 0;
  std::vector<FlightSample> samples_;
};

}  // namespace slopenav::control::testing
