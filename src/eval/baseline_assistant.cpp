#include "slopenav/eval/baseline_assistant.hpp"

#include <cmath>

namespace slopenav::eval {

namespace {

// Two unit vectors across a unit direction: the horizontal `side` and `up` = side x direction
// (a vertical direction takes +x as its side).
struct Across {
  Vec3 side, up;
};

Across acrossOf(const Vec3& direction) {
  Vec3 side = direction.cross(Vec3::UnitZ());
  if (side.norm() < 1e-6) side = Vec3::UnitX();
  side.normalize();
  return {side, side.cross(direction)};
}

}  // namespace

const char* toString(BaselineMode mode) {
  switch (mode) {
    case BaselineMode::Brake:
      return "brake";
    case BaselineMode::NormalBypass:
      return "normal_bypass";
    case BaselineMode::NiftyBypass:
      return "nifty_bypass";
  }
  return "brake";
}

bool DepthPerception::sees(world::ObjectKind kind, double thickness_m, double distance_m) const {
  if (distance_m > range_m) return false;
  if (kind == world::ObjectKind::Net && !sees_nets) return false;
  if (thickness_m <= 0.0) return true;  // surfaces (meshes) have texture
  return thickness_m >= min_visible_thickness_m && thickness_m >= distance_m * angular_resolution;
}

BaselineParams BaselineParams::forMode(BaselineMode mode) {
  BaselineParams p;
  p.mode = mode;
  switch (mode) {
    case BaselineMode::Brake:
      p.clearance_m = 1.0;
      p.brake_margin_m = 1.5;
      break;
    case BaselineMode::NormalBypass:
      p.clearance_m = 1.0;  // "highly conservative in dense vegetation"
      p.brake_margin_m = 1.2;
      break;
    case BaselineMode::NiftyBypass:
      p.clearance_m = 0.35;  // "maintains a smaller clearance with obstacles"
      p.brake_margin_m = 0.6;
      break;
  }
  return p;
}

BaselineAssistant::BaselineAssistant(const BaselineParams& params, const vehicle::ManualFlightParams& flight)
    : params_(params), flight_params_(flight), controller_(flight) {}

std::string BaselineAssistant::name() const { return std::string("baseline_") + toString(params_.mode); }

double BaselineAssistant::seenDepth(const sim::Simulator& sim, Vec3 origin, const Vec3& direction,
                                    double limit) const {
  // Walk the ray through what the cameras cannot see; foliage they see as a surface.
  double travelled = 0.0;
  while (travelled < limit) {
    const world::RayQuery ray{origin, direction, limit - travelled, 0, /*opaque_partial_occluders=*/true};
    const auto hit = sim.scene().intersect(ray, sim.now());
    if (!hit) break;
    travelled += hit->distance;
    if (params_.perception.sees(hit->kind, hit->thickness_m, travelled)) return std::min(limit, travelled);
    const double step = std::max(0.05, static_cast<double>(hit->thickness_m)) + 0.01;
    origin += direction * (hit->distance + step);
    travelled += step;
  }
  return limit;
}

double BaselineAssistant::freeDistance(const sim::Simulator& sim, const Vec3& direction) const {
  const auto [side, up] = acrossOf(direction);
  const double body = sim.config().vehicle.vehicle.quadrotor.size();
  const double half_width = body + params_.clearance_m;
  const double half_height = body + params_.vertical_clearance_share * params_.clearance_m;
  const double spacing = params_.tube_sample_spacing_m;
  const Vec3& p = sim.truthState().position;
  // The centre, then rings out to the tube's elliptical border, each sampled every `spacing`.
  double free = seenDepth(sim, p, direction, params_.perception.range_m);
  const int rings = static_cast<int>(std::ceil(half_width / spacing));
  for (int k = 1; k <= rings; ++k) {
    const double scale = static_cast<double>(k) / rings;
    const int samples = static_cast<int>(std::ceil(2.0 * kPi * half_width * scale / spacing));
    for (int j = 0; j < samples; ++j) {
      const double angle = 2.0 * kPi * j / samples;
      const Vec3 offset = scale * (half_width * std::cos(angle) * side + half_height * std::sin(angle) * up);
      free = seenDepth(sim, p + offset, direction, free);
    }
  }
  return free;
}

void BaselineAssistant::decide(const sim::Simulator& sim) {
  passed_on_ = pilot_;
  const double yaw = yawOf(state_.orientation);
  const Vec3 sticks(pilot_.forward, pilot_.left, pilot_.up);
  if (sticks.norm() < flight_params_.deadband) return;
  const Vec3 full(flight_params_.full_stick_speed_mps, flight_params_.full_stick_speed_mps,
                  flight_params_.full_stick_climb_mps);
  const Vec3 wanted_world = yawRotation(yaw) * sticks.cwiseProduct(full);
  const double speed = wanted_world.norm();
  const Vec3 wanted = wanted_world / speed;
  const double stop = speed * speed / (2.0 * params_.braking_deceleration) + params_.brake_margin_m;
  auto hover = [this] { passed_on_.forward = passed_on_.left = passed_on_.up = 0.0; };
  // Every mode keeps its clearance around the body along the commanded direction.
  if (freeDistance(sim, wanted) > stop) return;
  if (params_.mode == BaselineMode::Brake) return hover();
  // Bypass: the closest direction to the commanded one (deviations of 15..75 deg, around the
  // commanded direction) whose corridor with the clearance is free far enough.
  const double needed = speed * params_.lookahead_s + params_.brake_margin_m;
  const auto [side, up] = acrossOf(wanted);
  for (double deviation_deg = 15.0; deviation_deg <= 75.0; deviation_deg += 15.0) {
    const double dev = degToRad(deviation_deg);
    for (int k = 0; k < 8; ++k) {
      const double around = k * kPi / 4.0;
      const Vec3 d =
          (std::cos(dev) * wanted + std::sin(dev) * (std::cos(around) * side + std::sin(around) * up))
              .normalized();
      if (freeDistance(sim, d) > needed) {
        const Vec3 v_yaw = yawRotation(yaw).conjugate() * (d * speed);
        passed_on_.forward = std::clamp(v_yaw.x() / full.x(), -1.0, 1.0);
        passed_on_.left = std::clamp(v_yaw.y() / full.y(), -1.0, 1.0);
        passed_on_.up = std::clamp(v_yaw.z() / full.z(), -1.0, 1.0);
        return;
      }
    }
  }
  hover();
}

void BaselineAssistant::onOutputs(const sim::SensorOutputs& outputs, const sim::Simulator& sim) {
  if (outputs.joystick) pilot_ = *outputs.joystick;
  state_ = sim.truthOdometry();
  has_state_ = true;
  if (sim.now() >= next_decision_) {
    next_decision_ = sim.now() + periodOf(params_.rate_hz);
    decide(sim);
  }
}

std::optional<nav::NavCommand> BaselineAssistant::tick(TimeNs now) {
  if (!has_state_ || now < next_control_) return std::nullopt;
  next_control_ = now + periodOf(100.0);
  msgs::JoystickCommand sticks = passed_on_;
  sticks.stamp = now;  // the assistant's sticks are fresh (the pilot's age is the pilot's)
  nav::NavCommand out;
  out.command = controller_.update(now, state_, sticks);
  out.mode = control::CommandMode::Tracking;
  return out;
}

}  // namespace slopenav::eval
