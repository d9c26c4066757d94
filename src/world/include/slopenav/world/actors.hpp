#pragma once
// Moving actors: evaluated analytically at a time t, never put in the Embree scene, so they
// move without any rebuild. Each is a handful of capsules at any instant.

#include <array>
#include <cstdint>
#include <variant>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/world/geometry.hpp"

namespace slopenav::world {

inline constexpr int kMaxActorCapsules = 8;

/// The shape of one actor at one instant.
struct ActorShape {
  ObjectKind kind = ObjectKind::Person;
  float reflectivity = 0.5f;
  std::array<Capsule, kMaxActorCapsules> capsules{};
  int capsule_count = 0;
  /// A sphere enclosing every capsule, for a cheap rejection test.
  Vec3 bound_center = Vec3::Zero();
  double bound_radius = 0.0;
};

/// A person walking a scripted path at constant speed (after an optional delay), then standing
/// still at its end. Modelled as two swinging legs, a torso and a head, scaled to `height_m`.
struct WalkingPersonSpec {
  std::vector<Vec3> path;      ///< feet positions (world), at least one
  double speed_mps = 1.0;      ///< walking speed
  double start_delay_s = 0.0;  ///< stands at path[0] until then
  double height_m = 1.75;      ///< top of the head above the feet
  double shoulder_width_m = 0.42;
  float reflectivity = 0.5f;  ///< clothing

  /// Reads `path` (list of {p: [x, y, z]}), `speed_mps`, `start_delay_s`, `height_m`,
  /// `shoulder_width_m`, `reflectivity`.
  static WalkingPersonSpec fromYaml(const ConfigNode& node);
};

/// A thin branch, a chain of capsules from its base to its tip, rotating about its base by
/// amplitude * sin(2 pi t / period + phase) around `axis`.
struct SwayingBranchSpec {
  Vec3 base = Vec3::Zero();
  Vec3 tip = Vec3::UnitX();
  double base_diameter_m = 0.03;
  double tip_diameter_m = 0.01;
  int segments = 4;  ///< capsules along the branch, 1..kMaxActorCapsules
  double amplitude = degToRad(8.0);
  double period_s = 2.5;
  double phase = 0.0;
  Vec3 axis = Vec3::Zero();  ///< zero: the horizontal perpendicular of the branch
  float reflectivity = 0.25f;

  /// Reads `base`, `tip`, `base_diameter_m`, `tip_diameter_m`, `segments`, `amplitude_deg`,
  /// `period_s`, `phase_deg`, `axis`, `reflectivity`.
  static SwayingBranchSpec fromYaml(const ConfigNode& node);
};

class WalkingPerson {
 public:
  explicit WalkingPerson(WalkingPersonSpec spec);
  const WalkingPersonSpec& spec() const { return spec_; }
  /// Feet position and walking direction (unit, horizontal) at time t.
  Vec3 feetAt(TimeNs t) const;
  ActorShape shapeAt(TimeNs t) const;

 private:
  double distanceWalkedAt(TimeNs t) const;
  WalkingPersonSpec spec_;
  std::vector<double> cumulative_;  ///< path length up to each waypoint
};

class SwayingBranch {
 public:
  explicit SwayingBranch(SwayingBranchSpec spec);
  const SwayingBranchSpec& spec() const { return spec_; }
  ActorShape shapeAt(TimeNs t) const;

 private:
  SwayingBranchSpec spec_;
  Vec3 axis_;
};

using Actor = std::variant<WalkingPerson, SwayingBranch>;

ActorShape shapeAt(const Actor& actor, TimeNs t);

/// Reads the `actors:` list of a scenario: each item has `type: person` or `type: branch` and
/// that type's keys.
std::vector<Actor> actorsFromYaml(const std::vector<ConfigNode>& items);

}  // namespace slopenav::world
