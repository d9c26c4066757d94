#include "slopenav/nav/navigation_stack.hpp"

#include <spdlog/spdlog.h>

#include "slopenav/common/stopwatch.hpp"

namespace slopenav::nav {

using control::FallbackCause;

namespace {

// The next tick of a fixed-rate task: on schedule, or one period from now after a late call.
TimeNs nextTick(TimeNs scheduled, TimeNs period, TimeNs now) {
  const TimeNs next = scheduled + period;
  return next > now ? next : now + period;
}

}  // namespace

NavigationStack::NavigationStack(const NavConfig& config)
    : config_(config),
      pattern_(config.pattern),
      lio_(std::make_unique<lio::LidarInertialOdometry>(config.lio)),
      map_(std::make_unique<mapping::OccupancyMap>(config.map)),
      frontend_(config.planner),
      controller_(std::make_unique<control::MpcController>(config.controller)),
      truth_registration_(config.lio.extrinsics.lidar_in_body),
      path_period_(periodOf(config.settings.path_rate_hz)),
      mpc_period_(periodOf(config.settings.mpc_rate_hz)) {}

TimeNs NavigationStack::delayOf(double compute_ms) const {
  return config_.settings.inject_latency ? fromSeconds(compute_ms * 1e-3) : 0;
}

void NavigationStack::onImu(const msgs::ImuSample& sample) {
  releaseDelayedFrames(sample.stamp);
  if (config_.settings.ground_truth_odometry) return;
  const std::size_t processed_before = lio_->stats().frames_processed;
  Stopwatch watch;
  std::optional<msgs::Odometry> odometry = lio_->addImu(sample);
  timings_.lio_imu_ms.push_back(watch.elapsedMs());
  if (odometry) odometry_ = *odometry;
  // Frames the IMU now covers are registered after the odometry went out (its latency stays low).
  watch.restart();
  lio_->process();
  const double elapsed = watch.elapsedMs();
  const bool scanned = lio_->stats().frames_processed != processed_before;
  if (scanned) timings_.lio_scan_ms.push_back(elapsed);

  // Degeneracy is judged per measurement update: a streak of degenerate ones brakes.
  const auto& stats = lio_->stats();
  if (stats.updates != seen_updates_) {
    const bool degenerate = stats.degenerate_updates != seen_degenerate_updates_;
    degenerate_streak_ = degenerate ? degenerate_streak_ + 1 : 0;
    seen_updates_ = stats.updates;
    seen_degenerate_updates_ = stats.degenerate_updates;
  }
  while (auto frame = lio_->takeRegisteredFrame())
    insertIntoMap(std::move(*frame), sample.stamp, scanned ? elapsed : 0.0);
}

void NavigationStack::onTruthOdometry(const msgs::Odometry& truth) {
  if (!config_.settings.ground_truth_odometry) return;
  releaseDelayedFrames(truth.stamp);
  odometry_ = truth;
  odometry_->source = msgs::OdometrySource::GroundTruth;
  truth_registration_.addTruth(truth);
  while (auto frame = truth_registration_.takeRegistered())
    insertIntoMap(std::move(*frame), truth.stamp, 0.0);
}

void NavigationStack::onLidarFrame(msgs::LidarFrame frame) {
  if (config_.settings.ground_truth_odometry) {
    truth_registration_.addFrame(std::move(frame));
  } else {
    lio_->addLidar(std::move(frame));
  }
}

void NavigationStack::onJoystick(const msgs::JoystickCommand& joystick) { joystick_ = joystick; }

void NavigationStack::insertIntoMap(msgs::RegisteredFrame frame, TimeNs now, double upstream_ms) {
  // With latency injection, the frame reaches the map when the LIO would have finished, and the
  // planner sees the update when the map would have (estimated by the previous frame's time).
  const TimeNs release = now + delayOf(upstream_ms + last_map_ms_);
  delayed_frames_.emplace_back(release, std::move(frame));
  releaseDelayedFrames(now);
}

void NavigationStack::releaseDelayedFrames(TimeNs now) {
  while (!delayed_frames_.empty() && delayed_frames_.front().first <= now) {
    msgs::RegisteredFrame frame = std::move(delayed_frames_.front().second);
    delayed_frames_.pop_front();
    Stopwatch watch;
    map_stats_ = map_->insertFrame(frame, pattern_);
    last_map_ms_ = watch.elapsedMs();
    timings_.map_ms.push_back(last_map_ms_);
    registered_out_ = std::move(frame);
  }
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
    frontend_.plan(*map_, at_now, *joystick_, pending_plan_);
    if (!pending_plan_.local_goal.valid()) {
      cause = FallbackCause::InvalidJoystick;
    } else if (!pending_plan_.ok()) {
      cause = FallbackCause::CorridorFailure;
      const std::string stage =
          !pending_plan_.path.usable()
              ? std::string("path: ") + planning::toString(pending_plan_.path.status)
              : std::string("corridor: ") + planning::toString(pending_plan_.corridor.status);
      ++fallbacks_.planning_failures[stage];
    }
  }
  const double elapsed = watch.elapsedMs();
  timings_.frontend_ms.push_back(elapsed);
  pending_plan_cause_ = cause;
  pending_plan_release_ = now + delayOf(elapsed);
}

const control::Command& NavigationStack::runBackend(TimeNs now) {
  if (pending_plan_release_ >= 0 && now >= pending_plan_release_) {
    std::swap(plan_, pending_plan_);
    plan_cause_ = pending_plan_cause_;
    pending_plan_release_ = -1;
  }
  // Failures detected now (e.g. the joystick just went silent) win over an older plan.
  FallbackCause cause = inputFailure(now);
  if (cause == FallbackCause::None) cause = plan_cause_;
  if (!odometry_) return controller_->hoverWithoutEstimate(cause, now);
  if (cause != FallbackCause::None)
    return controller_->brake(*odometry_, controller_->lastValidCorridor(), cause, now);
  return controller_->track(*odometry_, plan_.path.path, plan_.corridor.corridor, now);
}

void NavigationStack::countCause(FallbackCause cause) {
  const auto i = static_cast<std::size_t>(cause);
  ++fallbacks_.ticks[i];
  if (cause != last_cause_ && cause != FallbackCause::None) ++fallbacks_.episodes[i];
  last_cause_ = cause;
}

std::optional<NavCommand> NavigationStack::tick(TimeNs now) {
  releaseDelayedFrames(now);
  if (now >= next_path_tick_) {
    runFrontend(now);
    next_path_tick_ = nextTick(next_path_tick_, path_period_, now);
  }
  if (now < next_mpc_tick_) return std::nullopt;
  next_mpc_tick_ = nextTick(next_mpc_tick_, mpc_period_, now);

  Stopwatch watch;
  const control::Command& command = runBackend(now);
  const double elapsed = watch.elapsedMs();
  timings_.mpc_ms.push_back(elapsed);
  last_command_ = &command;
  ++fallbacks_.mpc_ticks;
  countCause(command.cause);
  return NavCommand{command.output, now + delayOf(elapsed), command.mode, command.cause};
}

}  // namespace slopenav::nav
