#pragma once
// The emulated pilot with an RC transmitter: msgs::JoystickCommand at the script's rate.
//
// The pilot sees the drone's true pose and velocity (through the FPV video) and, per
// transmitter tick:
//   - follows the waypoints: desired velocity toward the current waypoint at the cruise speed
//     (slowing near a waypoint it must hold at, and at the last one), sticks = desired
//     velocity over what full stick means, plus a correction on the observed speed error,
//     as a person closes the loop; yaws toward the direction of travel; hovers hold_s at a
//     waypoint, then goes on; after the last one, holds there;
//   - during a timed segment, gives its fixed sticks, or pushes with full strength toward a
//     point (a net) or toward where an actor is at that tick (a walking person) whatever the
//     drone does;
//   - flips the mode switch, the gain switch and the gimbal channel at the script's switch
//     times (the first tick at or after each); they hold until the next flip;
//   - moves the sticks through a first-order lag (the hands' reaction time);
//   - adds erratic input when noise > 0: a filtered random process per stick of that standard
//     deviation, plus occasional jerky flicks.
// Sticks are in the yaw frame, clamped to [-1, 1]. Deterministic given the seed: every tick
// draws the same number of random values.

#include <cstdint>
#include <optional>
#include <span>

#include "slopenav/common/rng.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/msgs/joystick.hpp"
#include "slopenav/vehicle/pilot_script.hpp"

namespace slopenav::vehicle {

/// What the pilot sees of the drone, and of the actors around it.
struct PilotObservation {
  Vec3 position = Vec3::Zero();  ///< world, m
  Vec3 velocity = Vec3::Zero();  ///< world, m/s
  double yaw = 0.0;              ///< rad
  /// Where each of the scenario's actors is now (world, m; the centre of its bounding box), in
  /// the order of its `actors:`. Only a push toward an actor reads it.
  std::span<const Vec3> actors;
  /// The drone stands on the ground: the pilot takes off (full up stick) before anything else.
  bool landed = false;
};

enum class PilotActivity : std::uint8_t { TakingOff, Cruising, Holding, Segment, Pushing, Finished };

class PilotEmulator {
 public:
  /// Segment times count from `start_time`, when the first command is sent.
  PilotEmulator(const PilotScript& script, std::uint64_t seed, TimeNs start_time);

  /// Call as often as wanted; returns a command when a transmitter tick is due at or before t
  /// (stamped t), nothing otherwise. Throws std::invalid_argument on a non-finite observation,
  /// or when a push toward an actor finds no such actor in it.
  std::optional<msgs::JoystickCommand> update(TimeNs t, const PilotObservation& seen);

  TimeNs nextTransmitTime() const { return next_transmit_; }
  const msgs::JoystickCommand& lastCommand() const { return last_command_; }
  PilotActivity activity() const { return activity_; }
  /// Index of the waypoint being flown to (== waypoints.size() when the route is done).
  std::size_t waypointIndex() const { return waypoint_index_; }
  bool routeFinished() const { return waypoint_index_ >= script_.waypoints.size(); }

 private:
  Vec4 followRoute(const PilotObservation& seen, double dt);
  Vec4 sticksToward(const Vec3& desired_velocity, const PilotObservation& seen) const;
  Vec4 erraticInput(double dt);

  PilotScript script_;
  TimeNs start_time_;
  TimeNs period_;
  TimeNs next_transmit_;
  Rng rng_;
  std::size_t waypoint_index_ = 0;
  std::size_t next_switch_ = 0;  // the first of script_.switches not yet flipped
  double hold_elapsed_s_ = 0.0;
  bool arrived_ = false;
  PilotActivity activity_ = PilotActivity::Cruising;
  Vec4 hands_ = Vec4::Zero();  // forward, left, up, yaw after the reaction lag
  Vec4 noise_ = Vec4::Zero();
  int jerk_axis_ = 0;
  double jerk_value_ = 0.0;
  double jerk_remaining_s_ = 0.0;
  msgs::JoystickCommand last_command_;
};

}  // namespace slopenav::vehicle
