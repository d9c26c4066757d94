#include "slopenav/sim/simulator.hpp"

#include <fmt/format.h>

#include <cmath>

#include "slopenav/sim/scenario_geometry.hpp"

namespace slopenav::sim {

namespace {

// Independent random streams of a flight, forked from its seed.
enum Stream : std::uint64_t {
  kLidarStream = 1,
  kImuStream = 2,
  kWindStream = 3,
  kPilotStream = 4,
  kFaultStream = 5
};

vehicle::ImuParams imuMountedInLidar(vehicle::ImuParams imu, const world::Mid360SensorConfig& lidar) {
  // The IMU is the Mid-360's built-in part: its pose follows the LiDAR's mounting.
  imu.imu_in_body = lidar.body_from_lidar.compose(Pose{lidar.imu_offset_m, Quat::Identity()});
  return imu;
}

}  // namespace

SimSettings SimSettings::fromYaml(const ConfigNode& node) {
  SimSettings s;
  node.read("contact_check_rate_hz", s.contact_check_rate_hz, Range::closed(10.0, 1000.0));
  node.read("obstacle_search_radius_m", s.obstacle_search_radius_m, Range::closed(0.5, 50.0));
  node.read("stop_on_collision", s.stop_on_collision);
  return s;
}

SimulatorConfig SimulatorConfig::load(const std::filesystem::path& config_dir) {
  SimulatorConfig c;
  c.vehicle = vehicle::VehicleFiles::load(config_dir);
  c.lidar = world::Mid360SensorConfig::loadFile(config_dir / "lidar.yaml");
  c.settings = loadConfigFile<SimSettings>(config_dir / "sim.yaml");
  c.vehicle.imu = imuMountedInLidar(c.vehicle.imu, c.lidar);
  return c;
}

Simulator::Simulator(const Scenario& scenario, const SimulatorConfig& config, std::uint64_t seed)
    : scenario_(scenario),
      config_(config),
      world_(world::buildScenarioWorld(scenario.world)),
      scene_(std::make_unique<world::Scene>(world_)),
      lidar_(
          std::make_unique<world::Mid360Sensor>(config.lidar, *scene_, Rng(seed).fork(kLidarStream).next())),
      quadrotor_(config.vehicle.vehicle.quadrotor,
                 vehicle::QuadrotorState::hovering(config.vehicle.vehicle.quadrotor,
                                                   scenario.world.start_position, scenario.world.start_yaw)),
      autopilot_(config.vehicle.vehicle.rate_autopilot, config.vehicle.vehicle.quadrotor),
      imu_(imuMountedInLidar(config.vehicle.imu, config.lidar), Rng(seed).fork(kImuStream).next()),
      wind_(config.vehicle.wind, Rng(seed).fork(kWindStream).next()),
      battery_(config.vehicle.vehicle.battery, config.vehicle.vehicle.quadrotor),
      gimbal_(config.vehicle.vehicle.gimbal),
      pilot_(scenario.pilot, Rng(seed).fork(kPilotStream).next(), 0),
      faults_(scenario.faults, Rng(seed).fork(kFaultStream).next()),
      contact_period_(periodOf(config.settings.contact_check_rate_hz)) {
  checkScenarioGeometry(scenario_, world_, *scene_, config.vehicle.vehicle.quadrotor.size());
  const auto& body = config.vehicle.vehicle.quadrotor;
  if (scenario.world.start_on_ground) {
    // Standing on whatever is below the start (terrain, or a box as a pad), motors stopped.
    constexpr double kGroundSearch = 100.0;  // m
    const Vec3& start = scenario.world.start_position;
    const std::optional<GroundBelow> ground = groundBelow(start, kGroundSearch);
    if (!ground) {
      throw ConfigError(
          fmt::format("scenario '{}': nothing to stand on within {:g} m below the start [{}, {}, {}]",
                      scenario.name, kGroundSearch, start.x(), start.y(), start.z()));
    }
    quadrotor_.reset(
        vehicle::QuadrotorState::standing(body, start.head<2>(), ground->height, scenario.world.start_yaw),
        0);
    quadrotor_.land(ground->height);
    command_.throttle = 0.0;
  } else {
    command_.throttle = body.hoverThrottle();
    airborne_ = true;
  }
  frame_poses_.reserve(static_cast<std::size_t>(lidar_->framePeriod() / quadrotor_.period()) + 2);
  actor_positions_.reserve(world_.actors.size());
  frame_poses_.push_back({now(), quadrotor_.pose()});
  checkContacts();
}

Simulator::~Simulator() = default;

Pose Simulator::truthLidarPose() const { return quadrotor_.pose().compose(config_.lidar.body_from_lidar); }

void Simulator::step() {
  if (finished_) return;
  const TimeNs t = now();
  const double dt = toSeconds(quadrotor_.period());
  const auto& state = quadrotor_.state();

  // The pilot looks at the drone and the actors and moves the sticks; the gimbal follows its
  // channel. The actors are placed only when a tick is due, the only times the pilot looks.
  if (t >= pilot_.nextTransmitTime()) {
    actor_positions_.clear();
    for (const world::Actor& actor : world_.actors)
      actor_positions_.push_back(world::shapeAt(actor, t).bound_center);
    const vehicle::PilotObservation seen{state.position, state.velocity, yawOf(state.orientation),
                                         actor_positions_, quadrotor_.landed()};
    if (auto joystick = pilot_.update(t, seen)) {
      last_joystick_ = *joystick;
      if (faults_.applyToJoystick(*joystick, t)) outputs_.joystick = *joystick;
    }
  }
  gimbal_.step(last_joystick_.gimbal_pitch, dt);

  // Sensors sample the truth at the start of the step.
  if (t >= imu_.nextSampleTime()) {
    msgs::ImuSample sample = imu_.sample(t, quadrotor_.motion());
    if (faults_.applyToImu(sample, t)) outputs_.imu = sample;
  }

  // Autopilot, then one integration period.
  const vehicle::MotorArray& motors = autopilot_.update(command_, state.body_rate, dt);
  quadrotor_.step(motors, wind_.velocityAt(t));
  battery_.step(dt, quadrotor_.state().motor_thrust);
  frame_poses_.push_back({now(), quadrotor_.pose()});

  if (now() - frame_begin_ >= lidar_->framePeriod()) captureLidarFrame();
  if (now() >= next_contact_check_) checkContacts();
  if (battery_.depleted()) finished_ = true;
}

void Simulator::captureLidarFrame() {
  const TimeNs frame_end = frame_begin_ + lidar_->framePeriod();
  msgs::LidarFrame frame = lidar_->capture(frame_begin_, frame_end, frame_poses_, frame_end, &capture_stats_);
  if (faults_.applyToLidar(frame, now())) outputs_.lidar = std::move(frame);
  frame_begin_ = frame_end;
  // Keep the poses the next frame still needs: the last two bracket its start.
  if (frame_poses_.size() > 2) frame_poses_.erase(frame_poses_.begin(), frame_poses_.end() - 2);
}

std::optional<Simulator::GroundBelow> Simulator::groundBelow(const Vec3& p, double reach) const {
  world::RayQuery ray;
  ray.origin = p;
  ray.direction = -Vec3::UnitZ();
  ray.max_range = reach;
  ray.opaque_partial_occluders = true;
  const std::optional<world::RayHit> hit = scene_->intersect(ray, now());
  if (!hit) return std::nullopt;
  return GroundBelow{p.z() - hit->distance, hit->kind, hit->object_id};
}

void Simulator::checkGround() {
  if (quadrotor_.landed()) return;
  const auto& body = config_.vehicle.vehicle.quadrotor;
  const Vec3& p = quadrotor_.state().position;
  const double gear = body.landing_gear_height_m;
  if (!airborne_) {
    const std::optional<GroundBelow> ground = groundBelow(p, gear + body.size() + 0.5);
    airborne_ = !ground || p.z() - gear - ground->height >= body.size();
  }
  // The feet touching down: it stands there (a contact once it has taken off, since nothing in
  // the stack lands on purpose).
  const std::optional<GroundBelow> ground = groundBelow(p, gear + 0.05);
  if (!ground || p.z() - gear > ground->height) return;
  if (airborne_) {
    contacts_.push_back({now(), p, Vec3(p.x(), p.y(), ground->height), ground->kind, ground->object_id});
    if (config_.settings.stop_on_collision) finished_ = true;
  }
  quadrotor_.land(ground->height);
}

void Simulator::checkContacts() {
  const TimeNs t = now();
  checkGround();
  next_contact_check_ = t + contact_period_;
  const auto& body = config_.vehicle.vehicle.quadrotor;
  body.bodySpheres(quadrotor_.pose(), body_spheres_);
  const double radius = config_.settings.obstacle_search_radius_m;
  const world::BodyContact contact = scene_->bodyClearance(body_spheres_, t, radius);
  const world::NearestObstacle nearest = scene_->nearest(quadrotor_.state().position, radius, t);
  proximity_ = {t, contact.clearance, nearest.distance, nearest.kind};

  const bool touching = contact.clearance <= 0.0;
  if (touching && (!in_contact_ || contacts_.back().object_id != contact.object_id)) {
    contacts_.push_back({t, quadrotor_.state().position, contact.point, contact.kind, contact.object_id});
    if (config_.settings.stop_on_collision) finished_ = true;
  }
  in_contact_ = touching;
}

}  // namespace slopenav::sim
