#include "slopenav/vehicle/pilot_script.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace slopenav::vehicle {

namespace {

PilotSkill readSkill(const ConfigNode& node) {
  PilotSkill s;
  node.read("approach_gain_per_s", s.approach_gain_per_s, Range{0.0, 10.0, true, false});
  node.read("speed_feedback_gain", s.speed_feedback_gain, Range::closed(0.0, 5.0));
  node.read("reaction_time_s", s.reaction_time_s, Range::closed(0.0, 2.0));
  node.read("yaw_gain_per_s", s.yaw_gain_per_s, Range::closed(0.0, 10.0));
  node.read("yaw_min_distance_m", s.yaw_min_distance_m, Range::closed(0.0, 100.0));
  return s;
}

PilotWaypoint readWaypoint(const ConfigNode& node) {
  PilotWaypoint w;
  node.require("p");
  node.read("p", w.position, Range::closed(-1e5, 1e5));
  node.read("hold_s", w.hold_s, Range::closed(0.0, 3600.0));
  return w;
}

PilotSegment readSegment(const ConfigNode& node) {
  PilotSegment s;
  node.require("start_s");
  node.require("duration_s");
  node.read("start_s", s.start_s, Range::closed(0.0, 1e6));
  node.read("duration_s", s.duration_s, Range{0.0, 1e6, true, false});
  const bool has_sticks = node.has("forward") || node.has("left") || node.has("up") || node.has("yaw");
  const bool toward_point = node.has("push_toward");
  const bool toward_actor = node.has("push_toward_actor");
  if (toward_point && toward_actor) {
    node.fail("push_toward_actor",
              "a segment pushes toward either a point (push_toward) or an actor "
              "(push_toward_actor), not both");
  }
  if (toward_point || toward_actor) {
    if (has_sticks) {
      node.fail(toward_point ? "push_toward" : "push_toward_actor",
                "a segment gives either sticks (forward/left/up/yaw) or a push, not both");
    }
    if (toward_point) {
      Vec3 target = Vec3::Zero();
      node.read("push_toward", target, Range::closed(-1e5, 1e5));
      s.push_toward = target;
    } else {
      // Only the scenario knows how many actors there are: its loader checks the upper end.
      int actor = 0;
      node.read("push_toward_actor", actor, 0, std::numeric_limits<int>::max());
      s.push_toward_actor = static_cast<std::size_t>(actor);
    }
    node.read("strength", s.strength, Range{0.0, 1.0, true, false});
  } else {
    if (node.has("strength"))
      node.fail("strength", "only a push segment (push_toward, push_toward_actor) has a strength");
    node.read("forward", s.forward, Range::closed(-1.0, 1.0));
    node.read("left", s.left, Range::closed(-1.0, 1.0));
    node.read("up", s.up, Range::closed(-1.0, 1.0));
    node.read("yaw", s.yaw, Range::closed(-1.0, 1.0));
  }
  return s;
}

// The switch keys mean the same at the top level (positions at the start) and in a switch event
// (a flip); a key that is absent leaves its switch empty. Each is read even when absent, so that
// the message about a misspelt key lists it as allowed.
PilotSwitchEvent readSwitchPositions(const ConfigNode& node) {
  int gain_level = 0;
  std::string mode;
  double gimbal = 0.0;
  node.read("gain_level", gain_level, 0, 2);
  node.read("mode", mode, {"assisted", "manual"});
  node.read("gimbal", gimbal, Range::closed(-1.0, 1.0));
  PilotSwitchEvent e;
  if (node.has("gain_level")) e.gain_level = gain_level;
  if (node.has("mode")) e.mode = mode == "manual" ? msgs::FlightMode::Manual : msgs::FlightMode::Assisted;
  if (node.has("gimbal")) e.gimbal = gimbal;
  return e;
}

PilotSwitchEvent readSwitchEvent(const ConfigNode& node) {
  node.require("at_s");
  PilotSwitchEvent e = readSwitchPositions(node);
  node.read("at_s", e.at_s, Range::closed(0.0, 1e6));
  return e;
}

}  // namespace

PilotScript PilotScript::fromYaml(const ConfigNode& node) {
  PilotScript p;
  node.read("rate_hz", p.rate_hz, Range::closed(1.0, 100.0));
  node.read("speed_mps", p.speed_mps, Range{0.0, 20.0, true, false});
  node.read("full_stick_speed_mps", p.full_stick_speed_mps, Range{0.0, 30.0, true, false});
  node.read("full_stick_climb_mps", p.full_stick_climb_mps, Range{0.0, 10.0, true, false});
  node.readDegrees("full_stick_yaw_rate_deg_s", p.full_stick_yaw_rate, Range{0.0, 720.0, true, false});
  const PilotSwitchEvent at_start = readSwitchPositions(node);
  p.gain_level = at_start.gain_level.value_or(p.gain_level);
  p.mode = at_start.mode.value_or(p.mode);
  p.gimbal = at_start.gimbal.value_or(p.gimbal);
  node.read("noise", p.noise, Range::closed(0.0, 1.0));
  node.read("noise_correlation_s", p.noise_correlation_s, Range{0.0, 60.0, true, false});
  node.read("jerk_rate_hz", p.jerk_rate_hz, Range::closed(0.0, 10.0));
  node.read("jerk_amplitude", p.jerk_amplitude, Range::closed(0.0, 1.0));
  node.read("jerk_duration_s", p.jerk_duration_s, Range{0.0, 10.0, true, false});
  node.read("takeoff_after_s", p.takeoff_after_s, Range::closed(0.0, 600.0));
  node.read("arrival_radius_m", p.arrival_radius_m, Range{0.0, 10.0, true, false});
  if (auto skill = node.optionalChild("skill")) p.skill = readSkill(*skill);
  for (const ConfigNode& w : node.childList("waypoints")) p.waypoints.push_back(readWaypoint(w));
  const std::vector<ConfigNode> segment_nodes = node.childList("segments");
  for (const ConfigNode& s : segment_nodes) p.segments.push_back(readSegment(s));

  // Overlapping segments would leave the sticks ambiguous.
  std::vector<std::size_t> order(p.segments.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.segments[a].start_s < p.segments[b].start_s; });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const PilotSegment& before = p.segments[order[k - 1]];
    const PilotSegment& after = p.segments[order[k]];
    if (after.start_s < before.start_s + before.duration_s) {
      segment_nodes[order[k]].fail("start_s",
                                   fmt::format("overlaps the segment [{:g}, {:g}) s", before.start_s,
                                               before.start_s + before.duration_s));
    }
  }

  // Listed in time order, as a pilot's notes would be: a flip out of order is more likely a typo
  // than intended, and two flips at one time would leave the positions ambiguous.
  const std::vector<ConfigNode> switch_nodes = node.childList("switches");
  for (std::size_t k = 0; k < switch_nodes.size(); ++k) {
    const PilotSwitchEvent e = readSwitchEvent(switch_nodes[k]);
    if (!e.mode && !e.gain_level && !e.gimbal) {
      node.fail(fmt::format("switches[{}]", k),
                "flips no switch: give one or more of mode, gain_level, gimbal");
    }
    if (k > 0 && e.at_s <= p.switches.back().at_s) {
      switch_nodes[k].fail(
          "at_s", fmt::format("must be later than the previous event's {:g} s", p.switches.back().at_s));
    }
    p.switches.push_back(e);
  }
  return p;
}

}  // namespace slopenav::vehicle
