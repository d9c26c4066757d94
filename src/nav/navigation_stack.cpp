#include "slopenav/nav/navigation_stack.hpp"

#include "slopenav/common/stopwatch.hpp"

namespace slopenav::nav {

namespace {

// The next tick of a fixed-rate task: on schedule, or one period from now after a late call.
TimeNs nextTick(TimeNs scheduled, TimeNs period, TimeNs now) {
  const TimeNs next = scheduled + period;
  return next > now ? next : now + period;
}

std::shared_ptr<const msgs::BeamPattern> required(std::shared_ptr<const msgs::BeamPattern> pattern) {
  if (!pattern) {
    throw ConfigError(
        "the navigation stack needs the LiDAR's scan pattern (to recover the beams of no-return points)");
  }
  return pattern;
}

// Standing, the odometry says the drone left the ground by other means (the pilot took off in
// the autopilot's own mode) once it rose this much or moves this fast: it is flying.
constexpr double kRiseOffTheGround = 0.3;   // m
constexpr double kSpeedOffTheGround = 0.5;  // m/s
// A take-off ends at its hover point once the drone is this close to it and this slow.
constexpr double kTakeoffArrival = 0.1;      // m
constexpr double kTakeoffSettleSpeed = 0.2;  // m/s

}  // namespace

const char* toString(FlightPhase phase) {
  switch (phase) {
    case FlightPhase::OnGround:
      return "on_ground";
    case FlightPhase::TakingOff:
      return "taking_off";
    case FlightPhase::Flying:
      return "flying";
  }
  return "unknown";
}

NavigationStack::NavigationStack(const NavConfig& config, std::shared_ptr<const msgs::BeamPattern> pattern,
                                 Logger log)
    : config_(config),
      pattern_(required(std::move(pattern))),
      lio_(std::make_unique<lio::LidarInertialOdometry>(config.lio, std::move(log))),
      map_(std::make_unique<mapping::OccupancyMap>(config.map)),
      frontend_(config.planner),
      controller_(std::make_unique<control::MpcController>(config.controller)),
      phase_(config.settings.takeoff.on_ground ? FlightPhase::OnGround : FlightPhase::Flying),
      path_period_(periodOf(config.settings.path_rate_hz)),
      mpc_period_(periodOf(config.settings.mpc_rate_hz)) {}

void NavigationStack::onImu(const msgs::ImuSample& sample) {
  if (!ownLio()) return;
  const std::size_t processed_before = lio_->stats().frames_processed;
  Stopwatch watch;
  std::optional<msgs::Odometry> odometry = lio_->addImu(sample);
  timings_.lio_imu.add(watch.elapsedMs());
  if (odometry) odometry_ = *odometry;
  // Frames the IMU now covers are registered after the odometry went out (its latency stays low).
  watch.restart();
  lio_->process();
  if (lio_->stats().frames_processed != processed_before) timings_.lio_scan.add(watch.elapsedMs());

  // Degeneracy is judged per measurement update: a streak of degenerate ones brakes.
  const auto& stats = lio_->stats();
  if (stats.updates != seen_updates_) {
    const bool degenerate = stats.degenerate_updates != seen_degenerate_updates_;
    degenerate_streak_ = degenerate ? degenerate_streak_ + 1 : 0;
    seen_updates_ = stats.updates;
    seen_degenerate_updates_ = stats.degenerate_updates;
  }
  while (auto frame = lio_->takeRegisteredFrame()) insertIntoMap(std::move(*frame));
}

void NavigationStack::onLidarFrame(msgs::LidarFrame frame) {
  if (!ownLio()) {
    ++skipped_.lidar_frames;
    return;
  }
  lio_->addLidar(std::move(frame));
}

void NavigationStack::onOdometry(const msgs::Odometry& odometry) {
  if (ownLio()) {
    ++skipped_.odometry;
    return;
  }
  odometry_ = odometry;
}

void NavigationStack::onRegisteredFrame(msgs::RegisteredFrame frame) {
  if (ownLio()) {
    ++skipped_.registered_frames;
    return;
  }
  insertIntoMap(std::move(frame));
}

void NavigationStack::onJoystick(const msgs::JoystickCommand& joystick) { joystick_ = joystick; }

void NavigationStack::insertIntoMap(msgs::RegisteredFrame frame) {
  Stopwatch watch;
  map_stats_ = map_->insertFrame(frame, *pattern_);
  timings_.map.add(watch.elapsedMs());
  registered_out_ = std::move(frame);
}

FallbackCause NavigationStack::inputFailure(TimeNs now) const {
  if (!odometry_) return FallbackCause::LioNotReady;
  if (!joystick_ || toSeconds(now - joystick_->stamp) > config_.settings.joystick_timeout_s) {
    return FallbackCause::StaleJoystick;
  }
  if (map_->lastUpdateStamp() == 0 ||
      toSeconds(now - map_->lastUpdateStamp()) > config_.settings.map_timeout_s) {
    return FallbackCause::StaleMap;
  }
  if (degenerate_streak_ >= config_.settings.degenerate_updates_to_brake) return FallbackCause::LioDegenerate;
  return FallbackCause::None;
}

void NavigationStack::runFrontend(TimeNs now) {
  FallbackCause cause = inputFailure(now);
  Stopwatch watch;
  if (cause == FallbackCause::None) {
    msgs::Odometry at_now = *odometry_;
    at_now.stamp = now;
    frontend_.plan(*map_, at_now, *joystick_, plan_);
    if (!plan_.local_goal.valid()) {
      cause = FallbackCause::InvalidJoystick;
    } else if (!plan_.ok()) {
      cause = FallbackCause::CorridorFailure;
      const std::string stage = !plan_.path.usable()
                                    ? std::string("path: ") + planning::toString(plan_.path.status)
                                    : std::string("corridor: ") + planning::toString(plan_.corridor.status);
      ++fallbacks_.planning_failures[stage];
    }
  }
  timings_.frontend.add(watch.elapsedMs());
  plan_cause_ = cause;
}

bool NavigationStack::takeoffRequested(TimeNs now) const {
  return joystick_ && toSeconds(now - joystick_->stamp) <= config_.settings.joystick_timeout_s &&
         joystick_->mode == msgs::FlightMode::Assisted && joystick_->up >= config_.settings.takeoff.stick;
}

const control::Command& NavigationStack::onGround(TimeNs now, FallbackCause& cause) {
  if (odometry_) {
    if (!stood_at_) stood_at_ = odometry_->position;
    if (odometry_->position.z() - stood_at_->z() > kRiseOffTheGround ||
        odometry_->velocity.norm() > kSpeedOffTheGround) {
      // Already flying (taken off by hand): idling the motors now would drop it.
      phase_ = FlightPhase::Flying;
      next_path_tick_ = now;
      return controller_->brake(*odometry_, nullptr, now);
    }
  }
  // Standing, nothing is flown until every input is healthy and the pilot asks.
  if (cause != FallbackCause::None || !takeoffRequested(now)) return controller_->idle(now);
  if (planning::takeoffBlocked(*map_, odometry_->position, config_.settings.takeoff.climb)) {
    cause = FallbackCause::TakeoffBlocked;
    return controller_->idle(now);
  }
  phase_ = FlightPhase::TakingOff;
  takeoff_from_ = odometry_->position;
  takeoff_yaw_ = yawOf(odometry_->orientation);
  takeoff_start_ = now;
  return takingOff(now, cause);
}

const control::Command& NavigationStack::takingOff(TimeNs now, FallbackCause cause) {
  if (cause != FallbackCause::None)
    return controller_->brake(*odometry_, controller_->lastValidCorridor(), now);
  const auto& climb = config_.settings.takeoff.climb;
  takeoff_plan_ = planning::planTakeoff(takeoff_from_, odometry_->position, takeoff_yaw_, climb, now);
  const control::Command& command =
      controller_->track(*odometry_, takeoff_plan_.path, takeoff_plan_.corridor, now);
  if ((odometry_->position - takeoff_plan_.path.goal).norm() < kTakeoffArrival &&
      odometry_->velocity.norm() < kTakeoffSettleSpeed) {
    phase_ = FlightPhase::Flying;
    takeoff_end_ = now;
    next_path_tick_ = now;  // the frontend plans the assisted flight from the next tick on
  }
  return command;
}

const control::Command& NavigationStack::runBackend(TimeNs now, FallbackCause& cause) {
  if (phase_ == FlightPhase::OnGround) return onGround(now, cause);
  if (!odometry_) return controller_->hoverWithoutEstimate(now);
  if (phase_ == FlightPhase::TakingOff) return takingOff(now, cause);
  if (cause == FallbackCause::None) cause = plan_cause_;
  if (cause != FallbackCause::None)
    return controller_->brake(*odometry_, controller_->lastValidCorridor(), now);
  return controller_->track(*odometry_, plan_.path.path, plan_.corridor.corridor, now);
}

void NavigationStack::countCause(FallbackCause cause) {
  const auto i = static_cast<std::size_t>(cause);
  if (phase_ == FlightPhase::OnGround) {
    ++fallbacks_.ground_wait_ticks[i];
    return;
  }
  ++fallbacks_.ticks[i];
  if (cause != last_cause_ && cause != FallbackCause::None) ++fallbacks_.episodes[i];
  last_cause_ = cause;
}

std::optional<NavCommand> NavigationStack::tick(TimeNs now) {
  if (phase_ == FlightPhase::Flying && now >= next_path_tick_) {
    runFrontend(now);
    next_path_tick_ = nextTick(next_path_tick_, path_period_, now);
  }
  if (now < next_mpc_tick_) return std::nullopt;
  next_mpc_tick_ = nextTick(next_mpc_tick_, mpc_period_, now);

  Stopwatch watch;
  // Failures detected now (e.g. the joystick just went silent) win over an older plan; a fault
  // the controller finds in what it was given (invalid odometry, an infeasible QP) wins over both.
  FallbackCause cause = inputFailure(now);
  const control::Command& command = runBackend(now, cause);
  if (command.fault != control::ControlFault::None) cause = causeOf(command.fault);
  timings_.mpc.add(watch.elapsedMs());
  last_command_ = &command;
  ++fallbacks_.mpc_ticks;
  countCause(cause);
  return NavCommand{command.output, command.mode, cause, phase_};
}

}  // namespace slopenav::nav
