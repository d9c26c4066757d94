// The simulator behind ROS messages (slopenav_sim_node): the real drivers' topics out, PX4's
// offboard rules emulated on the setpoints that come back.

#include <fmt/format.h>

#include <cmath>

#include "slopenav/nav/nav_config.hpp"
#include "slopenav/ros/bag_recorder.hpp"
#include "slopenav/ros/conversions.hpp"
#include "slopenav/ros/rc_mapping.hpp"
#include "slopenav/ros/transport.hpp"
#include "slopenav/sim/simulator.hpp"
#include "slopenav/vehicle/manual_flight_controller.hpp"

namespace slopenav::ros {

namespace {

std::string json(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }

class SimulatorPort final : public SimPort {
 public:
  SimulatorPort(const std::filesystem::path& dir, const sim::Scenario& scenario, double duration_s,
                std::int64_t seed)
      : config_(RosConfig::load(dir)),
        sim_config_(sim::SimulatorConfig::load(dir)),
        nav_(nav::NavConfig::load(dir)),
        sim_(scenario, sim_config_, seed >= 0 ? static_cast<std::uint64_t>(seed) : scenario.world.seed),
        manual_(sim_config_.vehicle.vehicle.manual_flight),
        epoch_(fromSeconds(config_.sim.epoch_s)),
        end_(fromSeconds(duration_s)),
        imu_period_(periodOf(sim_config_.vehicle.imu.rate_hz)),
        mpc_period_(periodOf(nav_.settings.mpc_rate_hz)) {
    topics_ = {config_.topics.lidar, config_.topics.imu,          config_.topics.rc,
               config_.topics.state, config_.topics.ground_truth, config_.topics.attitude};
  }

  const Topics& topics() const override { return topics_; }

  bool step(Step& out) override {
    out = Step{};
    if (sim_.now() >= end_ || sim_.finished()) return false;
    sim_.step();
    const sim::SensorOutputs s = sim_.takeOutputs();
    const TimeNs now = sim_.now();
    if (s.imu || s.lidar || s.joystick) {
      rosgraph_msgs::Clock clock;
      clock.clock = toRosTime(now + epoch_);
      out.clock = clock;
    }
    if (s.lidar) {
      msgs::LidarFrame frame = *s.lidar;
      frame.timebase_ns += epoch_;
      out.lidar = toCustomMsg(frame, "livox_frame");
    }
    if (s.joystick) {
      joystick_ = *s.joystick;
      mavros_msgs::RCIn rc;
      rc.header.stamp = toRosTime(joystick_.stamp + epoch_);
      rc.rssi = 255;
      rc.channels = pwmFromSticks(joystick_, config_.rc);
      out.rc = rc;
    }
    if (s.imu) {
      msgs::ImuSample sample = *s.imu;
      sample.stamp += epoch_;
      if (!sim_config_.vehicle.imu.output_in_g) sample.linear_acceleration *= kMetresPerSecondSquaredToG;
      out.imu = toImu(sample, "livox_frame");
      msgs::Odometry truth = sim_.truthOdometry();
      truth.stamp += epoch_;
      out.truth = toOdometry(truth, config_.frames);
    }
    // PX4's offboard rules, emulated.
    const bool streaming = setpoint_ && now - setpoint_->stamp < fromSeconds(config_.sim.offboard_loss_s);
    if (!streaming)
      stream_start_ = -1;
    else if (stream_start_ < 0)
      stream_start_ = now;
    const bool was = offboard_;
    offboard_ = joystick_.mode == msgs::FlightMode::Assisted && streaming &&
                (offboard_ || now - stream_start_ >= fromSeconds(config_.sim.offboard_warmup_s));
    if (offboard_ != was || s.joystick) {
      mavros_msgs::State state;
      state.header.stamp = toRosTime(now + epoch_);
      state.connected = state.armed = true;
      state.mode = offboard_ ? config_.autopilot.offboard_mode : "POSCTL";
      out.state = state;
    }
    if (offboard_) {
      msgs::BodyRateThrust command = *setpoint_;
      command.stamp = now;
      sim_.setCommand(command);
      offboard_s_ += toSeconds(sim_.physicsPeriod());
    } else if (now >= next_manual_) {
      // Position control: the pilot's sticks through the autopilot's manual mode.
      sim_.setCommand(manual_.update(now, sim_.truthOdometry(), joystick_));
      next_manual_ = now + periodOf(100.0);
    }
    if (sim_.airborne()) {  // standing on the ground and climbing off it are not close calls
      min_clearance_ = std::min(min_clearance_, sim_.proximity().body_clearance);
      d_min_ = std::min(d_min_, sim_.proximity().centre_distance);
    }
    return true;
  }

  void onSetpoint(const mavros_msgs::AttitudeTarget& msg) override {
    if (auto command = fromAttitudeTarget(msg, nav_.controller.flatness.hover_throttle,
                                          config_.autopilot.hover_thrust)) {
      command->stamp -= epoch_;
      setpoint_ = command;
      ++setpoints_;
    }
  }

  bool waitingForSetpoint() const override {
    // Within one MPC period of the last IMU sample, while the pilot lets the stack fly.
    return joystick_.mode == msgs::FlightMode::Assisted &&
           !(setpoint_ && setpoint_->stamp + mpc_period_ > sim_.now() - imu_period_);
  }
  void countLockstepTimeout() override { ++lockstep_timeouts_; }

  std::string summaryJson(double wall_s) const override {
    return fmt::format(
        "{{\"scenario\": \"{}\", \"flight_time_s\": {}, \"offboard_s\": {}, \"wall_time_s\": {}, "
        "\"collisions\": {}, "
        "\"d_min_m\": {}, \"min_clearance_m\": {}, \"drone_size_m\": {}, \"setpoints_received\": {}, "
        "\"lockstep_timeouts\": {}}}",
        sim_.scenario().name, toSeconds(sim_.now()), offboard_s_, wall_s, sim_.contacts().size(),
        json(d_min_), json(min_clearance_), sim_config_.vehicle.vehicle.quadrotor.size(), setpoints_,
        lockstep_timeouts_);
  }

 private:
  RosConfig config_;
  sim::SimulatorConfig sim_config_;
  nav::NavConfig nav_;
  sim::Simulator sim_;
  vehicle::ManualFlightController manual_;
  TimeNs epoch_, end_, imu_period_, mpc_period_;
  Topics topics_;
  msgs::JoystickCommand joystick_;
  std::optional<msgs::BodyRateThrust> setpoint_;
  TimeNs stream_start_ = -1, next_manual_ = 0;
  bool offboard_ = false;
  double offboard_s_ = 0.0;
  double min_clearance_ = std::numeric_limits<double>::infinity(), d_min_ = min_clearance_;
  std::uint64_t setpoints_ = 0, lockstep_timeouts_ = 0;
};

}  // namespace

std::unique_ptr<SimPort> makeSimPort(const std::string& config_dir, const std::string& scenario,
                                     double duration_s, std::int64_t seed, PortLog log) {
  log(false, "building the world of '" + scenario + "'");
  return std::make_unique<SimulatorPort>(
      config_dir, sim::Scenario::load(sim::resolveScenario(scenario, config_dir)), duration_s, seed);
}

}  // namespace slopenav::ros
