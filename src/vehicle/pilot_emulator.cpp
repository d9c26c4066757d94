#include "slopenav/vehicle/pilot_emulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slopenav::vehicle {

namespace {

Vec3 pushTarget(const PilotSegment& segment, const PilotObservation& seen) {
  if (segment.push_toward) return *segment.push_toward;
  const std::size_t actor = *segment.push_toward_actor;
  if (actor >= seen.actors.size()) {
    throw std::invalid_argument(fmt::format(
        "PilotEmulator::update: a segment pushes toward actor {}, but the observation has {} actors", actor,
        seen.actors.size()));
  }
  return seen.actors[actor];
}

}  // namespace

PilotEmulator::PilotEmulator(const PilotScript& script, std::uint64_t seed, TimeNs start_time)
    : script_(script),
      start_time_(start_time),
      period_(periodOf(script.rate_hz)),
      next_transmit_(start_time),
      rng_(Rng(seed).fork(0x50494C4F54)) {
  last_command_.stamp = start_time;
  last_command_.mode = script.mode;
  last_command_.gain_level = script.gain_level;
  last_command_.gimbal_pitch = script.gimbal;
  if (script.waypoints.empty()) activity_ = PilotActivity::Finished;
}

Vec4 PilotEmulator::sticksToward(const Vec3& desired_velocity, const PilotObservation& seen) const {
  // Aim past the desired velocity by the observed shortfall, as a person pushes harder when
  // the drone is slower than wanted.
  const Vec3 aim = desired_velocity + script_.skill.speed_feedback_gain * (desired_velocity - seen.velocity);
  const Vec3 in_yaw_frame = yawRotation(seen.yaw).conjugate() * aim;
  return {in_yaw_frame.x() / script_.full_stick_speed_mps, in_yaw_frame.y() / script_.full_stick_speed_mps,
          in_yaw_frame.z() / script_.full_stick_climb_mps, 0.0};
}

Vec4 PilotEmulator::followRoute(const PilotObservation& seen, double dt) {
  if (script_.waypoints.empty()) {
    activity_ = PilotActivity::Finished;
    return Vec4::Zero();
  }
  if (!routeFinished()) {
    const PilotWaypoint& wp = script_.waypoints[waypoint_index_];
    if (!arrived_ && (wp.position - seen.position).norm() <= script_.arrival_radius_m) arrived_ = true;
    if (arrived_) {
      hold_elapsed_s_ += dt;
      if (hold_elapsed_s_ >= wp.hold_s) {
        ++waypoint_index_;
        arrived_ = false;
        hold_elapsed_s_ = 0.0;
      }
    }
  }
  const bool finished = routeFinished();
  const std::size_t target_index = finished ? script_.waypoints.size() - 1 : waypoint_index_;
  const PilotWaypoint& target = script_.waypoints[target_index];
  const Vec3 to_target = target.position - seen.position;
  const double distance = to_target.norm();
  const bool holding = finished || arrived_;
  activity_ = finished ? PilotActivity::Finished : holding ? PilotActivity::Holding : PilotActivity::Cruising;

  // Slow down where the drone must stop; fly through the others at the cruise speed.
  const bool stops_here = target.hold_s > 0.0 || target_index + 1 == script_.waypoints.size();
  double speed = script_.speed_mps;
  if (stops_here || holding) speed = std::min(speed, script_.skill.approach_gain_per_s * distance);
  const Vec3 desired_velocity = distance > 1e-9 ? Vec3(to_target * (speed / distance)) : Vec3::Zero();
  Vec4 sticks = sticksToward(desired_velocity, seen);

  const double horizontal = to_target.head<2>().norm();
  if (!holding && horizontal > script_.skill.yaw_min_distance_m) {
    const double heading_error = wrapAngle(std::atan2(to_target.y(), to_target.x()) - seen.yaw);
    sticks[3] = script_.skill.yaw_gain_per_s * heading_error / script_.full_stick_yaw_rate;
  }
  return sticks;
}

Vec4 PilotEmulator::erraticInput(double dt) {
  // Always draw the same values, so the random sequence does not depend on the flight.
  Vec4 draws;
  for (int i = 0; i < 4; ++i) draws[i] = rng_.normal();
  const double jerk_start = rng_.uniform();
  const double jerk_axis = rng_.uniform();
  const double jerk_sign = rng_.uniform();
  if (script_.noise <= 0.0) return Vec4::Zero();

  const double decay = std::exp(-dt / script_.noise_correlation_s);
  noise_ = decay * noise_ + script_.noise * std::sqrt(1.0 - decay * decay) * draws;
  Vec4 out = noise_;
  if (jerk_remaining_s_ <= 0.0 && jerk_start < script_.jerk_rate_hz * dt) {
    jerk_axis_ = std::min(3, static_cast<int>(jerk_axis * 4.0));
    jerk_value_ = jerk_sign < 0.5 ? -script_.jerk_amplitude : script_.jerk_amplitude;
    jerk_remaining_s_ = script_.jerk_duration_s;
  }
  if (jerk_remaining_s_ > 0.0) {
    out[jerk_axis_] += jerk_value_;
    jerk_remaining_s_ -= dt;
  }
  return out;
}

std::optional<msgs::JoystickCommand> PilotEmulator::update(TimeNs t, const PilotObservation& seen) {
  if (t < next_transmit_) return std::nullopt;
  if (!seen.position.allFinite() || !seen.velocity.allFinite() || !std::isfinite(seen.yaw) ||
      !std::all_of(seen.actors.begin(), seen.actors.end(), [](const Vec3& a) { return a.allFinite(); })) {
    throw std::invalid_argument("PilotEmulator::update: non-finite observation");
  }
  while (next_transmit_ <= t) next_transmit_ += period_;
  const double dt = toSeconds(period_);
  const double elapsed = toSeconds(t - start_time_);

  // Compared in nanoseconds, so that a flip at a tick's time is in that tick's command whatever
  // the rounding of seconds.
  for (; next_switch_ < script_.switches.size(); ++next_switch_) {
    const PilotSwitchEvent& flip = script_.switches[next_switch_];
    if (fromSeconds(flip.at_s) > t - start_time_) break;
    if (flip.mode) last_command_.mode = *flip.mode;
    if (flip.gain_level) last_command_.gain_level = *flip.gain_level;
    if (flip.gimbal) last_command_.gimbal_pitch = *flip.gimbal;
  }

  const auto segment = std::find_if(script_.segments.begin(), script_.segments.end(),
                                    [&](const PilotSegment& s) { return s.contains(elapsed); });
  Vec4 wanted;
  if (seen.landed) {
    activity_ = PilotActivity::TakingOff;
    wanted = Vec4(0.0, 0.0, elapsed >= script_.takeoff_after_s ? 1.0 : 0.0, 0.0);
  } else if (segment == script_.segments.end()) {
    wanted = followRoute(seen, dt);
  } else if (segment->pushes()) {
    activity_ = PilotActivity::Pushing;
    const Vec3 toward = yawRotation(seen.yaw).conjugate() * (pushTarget(*segment, seen) - seen.position);
    const double norm = toward.norm();
    const Vec3 direction = norm > 1e-9 ? Vec3(toward / norm) : Vec3::Zero();
    wanted = Vec4(direction.x(), direction.y(), direction.z(), 0.0) * segment->strength;
  } else {
    activity_ = PilotActivity::Segment;
    wanted = Vec4(segment->forward, segment->left, segment->up, segment->yaw);
  }
  wanted = wanted.cwiseMax(-1.0).cwiseMin(1.0);

  const double follow =
      script_.skill.reaction_time_s > 0.0 ? 1.0 - std::exp(-dt / script_.skill.reaction_time_s) : 1.0;
  hands_ += follow * (wanted - hands_);
  const Vec4 sticks = (hands_ + erraticInput(dt)).cwiseMax(-1.0).cwiseMin(1.0);

  msgs::JoystickCommand cmd = last_command_;
  cmd.stamp = t;
  cmd.forward = sticks[0];
  cmd.left = sticks[1];
  cmd.up = sticks[2];
  cmd.yaw = sticks[3];
  last_command_ = cmd;
  return cmd;
}

}  // namespace slopenav::vehicle
