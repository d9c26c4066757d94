#include "slopenav/world/actors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace slopenav::world {

namespace {

// Proportions of a 1.75 m person, scaled to the configured height.
constexpr double kReferenceHeight = 1.75;
constexpr double kHipHeight = 0.92;
constexpr double kHipHalfWidth = 0.10;
constexpr double kLegRadius = 0.075;
constexpr double kTorsoBottom = 1.05;
constexpr double kTorsoTop = 1.40;
constexpr double kTorsoRadius = 0.16;
constexpr double kShoulderRadius = 0.08;
constexpr double kHeadRadius = 0.11;
constexpr double kStrideLength = 1.4;  // one full gait cycle (two steps), m
constexpr double kLegSwing = 0.45;     // peak leg angle from vertical while walking, rad

void finishBound(ActorShape& shape) {
  Aabb box;
  for (int i = 0; i < shape.capsule_count; ++i) {
    const Capsule& c = shape.capsules[static_cast<std::size_t>(i)];
    box.add(Aabb{c.a.cwiseMin(c.b) - Vec3::Constant(c.radius), c.a.cwiseMax(c.b) + Vec3::Constant(c.radius)});
  }
  shape.bound_center = 0.5 * (box.min + box.max);
  shape.bound_radius = 0.5 * (box.max - box.min).norm();
}

}  // namespace

WalkingPersonSpec WalkingPersonSpec::fromYaml(const ConfigNode& node) {
  WalkingPersonSpec s;
  node.require("path");
  for (const ConfigNode& item : node.childList("path")) {
    item.require("p");
    Vec3 p = Vec3::Zero();
    item.read("p", p, Range::closed(-1e5, 1e5));
    s.path.push_back(p);
  }
  if (s.path.empty()) node.fail("path", "expected at least one waypoint");
  node.read("speed_mps", s.speed_mps, Range::closed(0.0, 5.0));
  node.read("start_delay_s", s.start_delay_s, Range::closed(0.0, 1e5));
  node.read("height_m", s.height_m, Range::closed(1.0, 2.2));
  node.read("shoulder_width_m", s.shoulder_width_m, Range::closed(0.25, 0.7));
  double reflectivity = s.reflectivity;
  node.read("reflectivity", reflectivity, Range::closed(0.0, 1.0));
  s.reflectivity = static_cast<float>(reflectivity);
  return s;
}

SwayingBranchSpec SwayingBranchSpec::fromYaml(const ConfigNode& node) {
  SwayingBranchSpec s;
  node.require("base");
  node.require("tip");
  node.read("base", s.base, Range::closed(-1e5, 1e5));
  node.read("tip", s.tip, Range::closed(-1e5, 1e5));
  if ((s.tip - s.base).norm() < 0.05) node.fail("tip", "must be at least 0.05 m from base");
  node.read("base_diameter_m", s.base_diameter_m, Range::closed(0.002, 0.3));
  node.read("tip_diameter_m", s.tip_diameter_m, Range::closed(0.002, 0.3));
  node.read("segments", s.segments, 1, kMaxActorCapsules);
  node.readDegrees("amplitude_deg", s.amplitude, Range::closed(0.0, 45.0));
  node.read("period_s", s.period_s, Range::closed(0.1, 60.0));
  node.readDegrees("phase_deg", s.phase, Range::closed(-360.0, 360.0));
  node.read("axis", s.axis, Range::closed(-1.0, 1.0));
  double reflectivity = s.reflectivity;
  node.read("reflectivity", reflectivity, Range::closed(0.0, 1.0));
  s.reflectivity = static_cast<float>(reflectivity);
  return s;
}

WalkingPerson::WalkingPerson(WalkingPersonSpec spec) : spec_(std::move(spec)) {
  if (spec_.path.empty()) spec_.path.push_back(Vec3::Zero());
  cumulative_.assign(1, 0.0);
  for (std::size_t i = 1; i < spec_.path.size(); ++i) {
    cumulative_.push_back(cumulative_.back() + (spec_.path[i] - spec_.path[i - 1]).norm());
  }
}

double WalkingPerson::distanceWalkedAt(TimeNs t) const {
  const double walking_time = std::max(0.0, toSeconds(t) - spec_.start_delay_s);
  return std::min(cumulative_.back(), walking_time * spec_.speed_mps);
}

Vec3 WalkingPerson::feetAt(TimeNs t) const {
  const double s = distanceWalkedAt(t);
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i =
      it == cumulative_.end() ? cumulative_.size() - 1 : static_cast<std::size_t>(it - cumulative_.begin());
  if (i == 0 || i >= spec_.path.size()) return spec_.path[std::min(i, spec_.path.size() - 1)];
  const double len = cumulative_[i] - cumulative_[i - 1];
  const double u = len > 0.0 ? (s - cumulative_[i - 1]) / len : 0.0;
  return spec_.path[i - 1] + u * (spec_.path[i] - spec_.path[i - 1]);
}

ActorShape WalkingPerson::shapeAt(TimeNs t) const {
  const double s = distanceWalkedAt(t);
  const Vec3 feet = feetAt(t);
  // Heading: the horizontal direction of the segment being walked (or last walked).
  Vec3 heading = Vec3::UnitX();
  for (std::size_t i = 1; i < spec_.path.size(); ++i) {
    Vec3 d = spec_.path[i] - spec_.path[i - 1];
    d.z() = 0.0;
    if (d.norm() > 1e-9) heading = d.normalized();
    if (cumulative_[i] >= s && d.norm() > 1e-9) break;
  }
  const Vec3 up = Vec3::UnitZ();
  const Vec3 side = up.cross(heading);
  const double k = spec_.height_m / kReferenceHeight;
  const bool walking = s > 0.0 && s < cumulative_.back();
  const double swing = walking ? kLegSwing * std::sin(2.0 * kPi * s / (kStrideLength * k)) : 0.0;

  ActorShape shape;
  shape.kind = ObjectKind::Person;
  shape.reflectivity = spec_.reflectivity;
  auto add = [&](const Vec3& a, const Vec3& b, double r) {
    shape.capsules[static_cast<std::size_t>(shape.capsule_count++)] = Capsule{a, b, r};
  };
  const double leg_length = (kHipHeight - kLegRadius) * k;
  for (const double sign : {1.0, -1.0}) {
    const Vec3 hip = feet + up * (kHipHeight * k) + side * (sign * kHipHalfWidth * k);
    const double angle = sign * swing;
    add(hip, hip + leg_length * (std::sin(angle) * heading - std::cos(angle) * up), kLegRadius * k);
  }
  add(feet + up * (kTorsoBottom * k), feet + up * (kTorsoTop * k), kTorsoRadius * k);
  const double shoulder_half = std::max(0.0, 0.5 * spec_.shoulder_width_m - kShoulderRadius * k);
  const Vec3 shoulders = feet + up * (kTorsoTop * k);
  add(shoulders - side * shoulder_half, shoulders + side * shoulder_half, kShoulderRadius * k);
  const Vec3 head = feet + up * (spec_.height_m - kHeadRadius * k);
  add(head, head, kHeadRadius * k);
  finishBound(shape);
  return shape;
}

SwayingBranch::SwayingBranch(SwayingBranchSpec spec) : spec_(std::move(spec)) {
  spec_.segments = std::clamp(spec_.segments, 1, kMaxActorCapsules);
  const Vec3 dir = (spec_.tip - spec_.base).normalized();
  if (spec_.axis.norm() > 1e-9) {
    axis_ = spec_.axis.normalized();
  } else {
    const Vec3 horizontal = dir.cross(Vec3::UnitZ());
    axis_ = horizontal.norm() > 1e-6 ? Vec3(horizontal.normalized()) : Vec3::UnitX();
  }
}

ActorShape SwayingBranch::shapeAt(TimeNs t) const {
  const double angle = spec_.amplitude * std::sin(2.0 * kPi * toSeconds(t) / spec_.period_s + spec_.phase);
  const Eigen::AngleAxisd rotation(angle, axis_);
  ActorShape shape;
  shape.kind = ObjectKind::Branch;
  shape.reflectivity = spec_.reflectivity;
  const Vec3 arm = rotation * (spec_.tip - spec_.base);
  for (int i = 0; i < spec_.segments; ++i) {
    const double u0 = static_cast<double>(i) / spec_.segments;
    const double u1 = static_cast<double>(i + 1) / spec_.segments;
    const double um = 0.5 * (u0 + u1);
    // Each capsule has the branch's radius at its middle (actors use constant-radius capsules).
    const double radius = 0.5 * (spec_.base_diameter_m + um * (spec_.tip_diameter_m - spec_.base_diameter_m));
    shape.capsules[static_cast<std::size_t>(shape.capsule_count++)] =
        Capsule{spec_.base + u0 * arm, spec_.base + u1 * arm, radius};
  }
  finishBound(shape);
  return shape;
}

ActorShape shapeAt(const Actor& actor, TimeNs t) {
  return std::visit([t](const auto& a) { return a.shapeAt(t); }, actor);
}

std::vector<Actor> actorsFromYaml(const std::vector<ConfigNode>& items) {
  std::vector<Actor> actors;
  for (const ConfigNode& item : items) {
    item.require("type");
    std::string type;
    item.read("type", type, {"person", "branch"});
    if (type == "person") {
      actors.emplace_back(WalkingPerson(WalkingPersonSpec::fromYaml(item)));
    } else {
      actors.emplace_back(SwayingBranch(SwayingBranchSpec::fromYaml(item)));
    }
  }
  return actors;
}

}  // namespace slopenav::world
