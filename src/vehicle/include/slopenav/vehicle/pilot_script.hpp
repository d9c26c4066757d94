#pragma once
// The pilot's script: the `pilot:` section of a scenario file.
//
//   pilot:
//     rate_hz: 10                  # RC transmitter rate, Hz
//     speed_mps: 1.1               # cruise speed along the route
//     full_stick_speed_mps: 2.0    # what the pilot believes full stick means, horizontally
//     full_stick_climb_mps: 1.0    #   ... vertically
//     full_stick_yaw_rate_deg_s: 114.6
//     gain_level: 0                # gain switch position 0, 1, 2
//     mode: assisted               # mode switch: assisted | manual
//     gimbal: 0.0                  # gimbal channel, [-1, 1]
//                                  #   (these three at the start of the flight; see switches)
//     noise: 0.05                  # erratic stick noise (std of a filtered process); 0: none
//     noise_correlation_s: 0.5     # correlation time of that process
//     jerk_rate_hz: 0.05           # occasional jerky inputs (only when noise > 0)
//     jerk_amplitude: 0.5
//     jerk_duration_s: 0.3
//     arrival_radius_m: 0.3        # a waypoint is reached within this distance
//     takeoff_after_s: 1.0         # standing on the ground, the pilot pushes the up stick after
//                                  #   this long (arming, the stack's start-up), then until airborne
//     skill: {approach_gain_per_s: 1.0, speed_feedback_gain: 0.5, reaction_time_s: 0.2,
//             yaw_gain_per_s: 1.5, yaw_min_distance_m: 1.0}
//     waypoints:                   # followed in order
//       - {p: [x, y, z], hold_s: 0}
//     segments:                    # timed overrides, seconds from the start of the flight
//       - {start_s: 10, duration_s: 3, forward: 1.0, left: 0.0, up: 0.0, yaw: 0.0}
//       - {start_s: 20, duration_s: 5, push_toward: [x, y, z], strength: 1.0}
//       - {start_s: 30, duration_s: 4, push_toward_actor: 0, strength: 1.0}
//                                  #   toward the scenario's actors[0] where it is at each tick
//                                  #   (the centre of its bounding box): a walking person
//     switches:                    # timed flips, seconds from the start of the flight, each
//       - {at_s: 12, mode: manual} #   setting one or more of mode, gain_level, gimbal (ranges
//       - {at_s: 20, gain_level: 2, gimbal: -0.5}   # as above); a switch stays until flipped
//
// Validation: unknown keys (through the caller's finish()), ranges, a segment with both sticks
// and a push, with both push_toward and push_toward_actor, or with strength without a push,
// overlapping segments, and switch events that set nothing or are not in strictly increasing
// time are errors. Whether push_toward_actor names an actor of the scenario is checked by the
// scenario's loader, which knows the actors.

#include <cstddef>
#include <optional>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/msgs/joystick.hpp"

namespace slopenav::vehicle {

struct PilotWaypoint {
  Vec3 position = Vec3::Zero();  ///< world, m
  double hold_s = 0.0;           ///< hover there this long before going on
};

struct PilotSegment {
  double start_s = 0.0;
  double duration_s = 0.0;
  /// Fixed sticks (forward, left, up, yaw) when the segment is not a push.
  double forward = 0.0, left = 0.0, up = 0.0, yaw = 0.0;
  /// An adverse push: full-strength sticks toward this world point...
  std::optional<Vec3> push_toward;
  /// ... or toward where this actor (index in the scenario's `actors:`) is at each tick.
  std::optional<std::size_t> push_toward_actor;
  double strength = 1.0;

  bool contains(double elapsed_s) const { return elapsed_s >= start_s && elapsed_s < start_s + duration_s; }
  bool pushes() const { return push_toward.has_value() || push_toward_actor.has_value(); }
};

/// A flip of transmitter switches; a switch it leaves empty stays where it was (they latch).
struct PilotSwitchEvent {
  double at_s = 0.0;  ///< seconds from the start of the flight
  std::optional<msgs::FlightMode> mode;
  std::optional<int> gain_level;
  std::optional<double> gimbal;
};

/// How the emulated person flies (defaults: a calm, practised pilot).
struct PilotSkill {
  double approach_gain_per_s = 1.0;  ///< desired speed per metre to a waypoint when slowing
  double speed_feedback_gain = 0.5;  ///< extra stick per unit of speed error (of full stick)
  double reaction_time_s = 0.2;      ///< first-order lag of the hands
  double yaw_gain_per_s = 1.5;       ///< yaw rate per radian of heading error
  double yaw_min_distance_m = 1.0;   ///< turn toward the waypoint only when farther than this
};

struct PilotScript {
  double rate_hz = 10.0;
  double speed_mps = 1.1;
  double full_stick_speed_mps = 2.0;
  double full_stick_climb_mps = 1.0;
  double full_stick_yaw_rate = 2.0;  ///< rad/s
  // Switch positions at the start of the flight.
  int gain_level = 0;
  msgs::FlightMode mode = msgs::FlightMode::Assisted;
  double gimbal = 0.0;
  double noise = 0.0;
  double noise_correlation_s = 0.5;
  double jerk_rate_hz = 0.05;
  double jerk_amplitude = 0.5;
  double jerk_duration_s = 0.3;
  double arrival_radius_m = 0.3;
  double takeoff_after_s = 1.0;
  PilotSkill skill;
  std::vector<PilotWaypoint> waypoints;
  std::vector<PilotSegment> segments;
  std::vector<PilotSwitchEvent> switches;  ///< strictly increasing at_s

  /// Reads the `pilot:` mapping of a scenario.
  static PilotScript fromYaml(const ConfigNode& node);
};

}  // namespace slopenav::vehicle
