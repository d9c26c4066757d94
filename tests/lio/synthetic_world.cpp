#include "synthetic_world.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace slopenav::lio::synthetic {

namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

double castPlane(const Scene::BoundedPlane& p, const Vec3& o, const Vec3& d) {
  const double denom = p.normal.dot(d);
  if (std::fabs(denom) < 1e-12) return kNoHit;
  const double t = (p.offset - p.normal.dot(o)) / denom;
  if (t <= 0.0 || !p.bounds.contains(o + t * d)) return kNoHit;
  return t;
}

double castBox(const Eigen::AlignedBox3d& b, const Vec3& o, const Vec3& d) {
  double t_near = -kNoHit, t_far = kNoHit;
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-15) {
      if (o[a] < b.min()[a] || o[a] > b.max()[a]) return kNoHit;
      continue;
    }
    double t0 = (b.min()[a] - o[a]) / d[a];
    double t1 = (b.max()[a] - o[a]) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  if (t_near > t_far || t_far <= 0.0) return kNoHit;
  return t_near > 0.0 ? t_near : kNoHit;  // from inside a box nothing is seen
}

double castCylinder(const Scene::Cylinder& c, const Vec3& o, const Vec3& d) {
  const Vec2 oc = o.head<2>() - c.centre;
  const Vec2 dh = d.head<2>();
  const double a = dh.squaredNorm();
  if (a < 1e-15) return kNoHit;
  const double b = oc.dot(dh);
  const double cc = oc.squaredNorm() - c.radius * c.radius;
  const double disc = b * b - a * cc;
  if (disc < 0.0) return kNoHit;
  const double t = (-b - std::sqrt(disc)) / a;
  if (t <= 0.0) return kNoHit;
  const double z = o.z() + t * d.z();
  return z >= c.z_min && z <= c.z_max ? t : kNoHit;
}

Eigen::AlignedBox3d box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return Eigen::AlignedBox3d(Vec3(x0, y0, z0), Vec3(x1, y1, z1));
}

struct AxisValue {
  double value, first, second;  // f, df/dtau, d2f/dtau2
};

AxisValue evaluate(const Axis& axis, double tau) {
  AxisValue v{axis.base + axis.rate * tau, axis.rate, 0.0};
  for (const auto& s : axis.sines) {
    const double arg = s.frequency * tau + s.phase;
    v.value += s.amplitude * std::sin(arg);
    v.first += s.amplitude * s.frequency * std::cos(arg);
    v.second -= s.amplitude * s.frequency * s.frequency * std::sin(arg);
  }
  return v;
}

Quat eulerZyx(double yaw, double pitch, double roll) {
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

}  // namespace

std::optional<double> Scene::cast(const Vec3& origin, const Vec3& direction) const {
  double best = kNoHit;
  for (const auto& p : planes) best = std::min(best, castPlane(p, origin, direction));
  for (const auto& b : boxes) best = std::min(best, castBox(b, origin, direction));
  for (const auto& c : cylinders) best = std::min(best, castCylinder(c, origin, direction));
  if (best > max_range) return std::nullopt;
  return best;
}

Scene makeCourtyard() {
  Scene s;
  s.planes.push_back({Vec3::UnitZ(), 0.0, box(-30, -30, -0.01, 70, 30, 0.01)});
  const double slope = degToRad(25.0);
  const Vec3 n(-std::sin(slope), 0.0, std::cos(slope));
  s.planes.push_back({n, n.dot(Vec3(35, 0, 0)), box(35, -12, -0.01, 60, 12, 12)});
  // Walls.
  s.boxes.push_back(box(-20, 12, 0, 60, 12.5, 6));
  s.boxes.push_back(box(-20, -12.5, 0, 25, -12, 6));
  s.boxes.push_back(box(32, -12.5, 0, 60, -12, 6));
  s.boxes.push_back(box(-20.5, -12.5, 0, -20, 12.5, 6));
  // Boxes, and a canopy overhead.
  s.boxes.push_back(box(4, 5, 0, 6, 7.5, 2.2));
  s.boxes.push_back(box(10, -5, 0, 13, -3, 3));
  s.boxes.push_back(box(17, 2.5, 0, 18, 8, 1.5));
  s.boxes.push_back(box(24, -7, 0, 27, -4.5, 3.5));
  s.boxes.push_back(box(2, -4, 0, 3, -3, 1.2));
  s.boxes.push_back(box(14, 4, 0, 15.5, 5, 2.5));
  s.boxes.push_back(box(30, 3, 0, 33, 6, 2));
  s.boxes.push_back(box(7, -3, 4.0, 16, 3, 4.4));
  // Trees.
  for (const auto& [x, y, r] : std::vector<std::tuple<double, double, double>>{{3, 3, 0.25},
                                                                               {8, -2.8, 0.3},
                                                                               {11, 2.8, 0.2},
                                                                               {19, -2.6, 0.35},
                                                                               {22, 3.5, 0.25},
                                                                               {-3, 4, 0.3},
                                                                               {-5, -5, 0.4},
                                                                               {26, 2.6, 0.25}}) {
    s.cylinders.push_back({Vec2(x, y), r, 0.0, 5.0});
  }
  return s;
}

Scene makeFlatGround() {
  Scene s;
  s.planes.push_back({Vec3::UnitZ(), 0.0, box(-200, -200, -0.01, 200, 200, 0.01)});
  return s;
}

MotionSample Trajectory::at(TimeNs t_ns) const {
  const double t = toSeconds(t_ns);
  double tau = 0.0, tau_d = 0.0, tau_dd = 0.0;
  if (t >= static_duration + ramp_duration) {
    tau = 0.5 * ramp_duration + (t - static_duration - ramp_duration);
    tau_d = 1.0;
  } else if (t > static_duration) {
    const double u = (t - static_duration) / ramp_duration;
    tau = ramp_duration * (u * u * u - 0.5 * u * u * u * u);
    tau_d = 3.0 * u * u - 2.0 * u * u * u;
    tau_dd = (6.0 * u - 6.0 * u * u) / ramp_duration;
  }
  const auto chain = [&](const Axis& a) {
    const AxisValue v = evaluate(a, tau);
    return AxisValue{v.value, v.first * tau_d, v.second * tau_d * tau_d + v.first * tau_dd};
  };
  const AxisValue px = chain(x), py = chain(y), pz = chain(z);
  const AxisValue psi = chain(yaw), theta = chain(pitch), phi = chain(roll);

  MotionSample m;
  m.pose = {Vec3(px.value, py.value, pz.value), eulerZyx(psi.value, theta.value, phi.value)};
  m.velocity = Vec3(px.first, py.first, pz.first);
  m.acceleration = Vec3(px.second, py.second, pz.second);
  const double sf = std::sin(phi.value), cf = std::cos(phi.value);
  const double st = std::sin(theta.value), ct = std::cos(theta.value);
  m.angular_velocity = Vec3(phi.first - psi.first * st, theta.first * cf + psi.first * sf * ct,
                            -theta.first * sf + psi.first * cf * ct);
  return m;
}

Trajectory makeCourtyardFlight() {
  Trajectory t;
  t.x = {0.0, 1.4, {{0.3, 0.6, 0.0}}};
  t.y = {0.0, 0.0, {{1.5, 0.5, 0.0}}};
  t.z = {1.5, 0.0, {{0.4, 0.7, 0.0}}};
  t.yaw = {0.0, 0.0, {{0.6, 0.35, 0.0}, {0.3, 1.1, 0.5}}};
  t.pitch = {-0.05, 0.0, {{0.08, 0.9, 0.3}}};
  t.roll = {0.0, 0.0, {{0.1, 0.8, 1.0}}};
  t.static_duration = 1.0;
  t.ramp_duration = 1.5;
  return t;
}

msgs::ImuSample imuSampleAt(const Trajectory& trajectory, TimeNs t, const ImuErrors& e, Rng& rng) {
  const MotionSample m = trajectory.at(t);
  msgs::ImuSample s;
  s.stamp = t;
  const Vec3 noise_g(rng.normal(), rng.normal(), rng.normal());
  const Vec3 noise_a(rng.normal(), rng.normal(), rng.normal());
  s.angular_velocity = m.angular_velocity + e.gyro_bias + e.gyro_std * noise_g;
  const Vec3 specific_force = m.pose.orientation.conjugate() * (m.acceleration + Vec3(0.0, 0.0, kGravity));
  s.linear_acceleration = specific_force + e.accel_bias + e.accel_std * noise_a;
  if (e.report_in_g) s.linear_acceleration /= kGravity;
  return s;
}

std::optional<Vec3> worldHit(const Scene& scene, const Trajectory& trajectory, const Rig& rig,
                             const msgs::Mid360Pattern& pattern, std::uint64_t k) {
  const TimeNs t = pattern.firingTime(k);
  const Pose lidar = trajectory.at(t).pose.compose(rig.lidarInImu());
  const Vec3 direction = lidar.rotate(pattern.direction(t, pattern.firingLine(k)));
  const auto range = scene.cast(lidar.position, direction);
  if (!range) return std::nullopt;
  return lidar.position + *range * direction;
}

msgs::LidarFrame lidarFrame(const Scene& scene, const Trajectory& trajectory, const Rig& rig,
                            const msgs::Mid360Pattern& pattern, int k, double frame_rate_hz, double range_std,
                            Rng& rng) {
  const TimeNs period = periodOf(frame_rate_hz);
  const std::uint64_t first = pattern.firstFiringAtOrAfter(k * period);
  const std::uint64_t last = pattern.firstFiringAtOrAfter((k + 1) * period);
  msgs::LidarFrame frame;
  frame.timebase_ns = pattern.firingTime(first);
  frame.points.reserve(last - first);
  for (std::uint64_t i = first; i < last; ++i) {
    const TimeNs t = pattern.firingTime(i);
    const int line = pattern.firingLine(i);
    const Vec3 beam = pattern.direction(t, line);
    const Pose lidar = trajectory.at(t).pose.compose(rig.lidarInImu());
    msgs::LidarPoint p;
    p.offset_time_ns = static_cast<std::uint32_t>(t - frame.timebase_ns);
    p.line = static_cast<std::uint8_t>(line);
    p.reflectivity = 50;
    if (const auto range = scene.cast(lidar.position, lidar.rotate(beam))) {
      const Vec3 q = (*range + range_std * rng.normal()) * beam;
      p.x = static_cast<float>(q.x());
      p.y = static_cast<float>(q.y());
      p.z = static_cast<float>(q.z());
    }
    frame.points.push_back(p);
  }
  return frame;
}

std::vector<Vec3f> scanFromPose(const Scene& scene, const Pose& lidar, const msgs::Mid360Pattern& pattern,
                                int frames, double frame_rate_hz) {
  std::vector<Vec3f> out;
  const std::uint64_t last = pattern.firstFiringAtOrAfter(frames * periodOf(frame_rate_hz));
  for (std::uint64_t i = 0; i < last; ++i) {
    const TimeNs t = pattern.firingTime(i);
    const Vec3 d = lidar.rotate(pattern.direction(t, pattern.firingLine(i)));
    if (const auto range = scene.cast(lidar.position, d))
      out.push_back((lidar.position + *range * d).cast<float>());
  }
  return out;
}

FlightResult fly(LidarInertialOdometry& lio, const Scene& scene, const Trajectory& trajectory, const Rig& rig,
                 const FlightOptions& o) {
  FlightResult result;
  const msgs::Mid360Pattern pattern;
  Rng imu_rng = Rng(o.seed).fork(1);
  Rng lidar_rng = Rng(o.seed).fork(2);
  const TimeNs imu_period = periodOf(o.imu_rate_hz);
  const TimeNs frame_period = periodOf(o.frame_rate_hz);
  const TimeNs duration = fromSeconds(o.duration_s);

  int next_frame = 0;
  std::optional<msgs::LidarFrame> frame;  // the next frame, generated when it is due
  for (TimeNs t = 0; t <= duration; t += imu_period) {
    // Deliver every frame whose last firing is not after this IMU sample.
    while (true) {
      if (!frame) {
        if ((next_frame + 1) * frame_period > duration) break;
        frame =
            lidarFrame(scene, trajectory, rig, pattern, next_frame, o.frame_rate_hz, o.range_std, lidar_rng);
      }
      if (frameEndTime(*frame) > t) break;
      const bool dropped =
          std::find(o.dropped_frames.begin(), o.dropped_frames.end(), next_frame) != o.dropped_frames.end();
      if (!dropped) {
        const std::size_t n = frame->points.size();
        for (int j = 0; j < o.nan_points_per_frame; ++j) {
          frame->points[static_cast<std::size_t>(j) * n / static_cast<std::size_t>(o.nan_points_per_frame)]
              .x = std::numeric_limits<float>::quiet_NaN();
        }
        lio.addLidar(std::move(*frame));
      }
      frame.reset();
      ++next_frame;
    }
    const msgs::ImuSample sample = imuSampleAt(trajectory, t, o.imu, imu_rng);
    if (o.imu_gap && toSeconds(t) >= o.imu_gap->first && toSeconds(t) < o.imu_gap->second) continue;
    ++result.imu_samples_fed;
    if (auto odom = lio.addImu(sample)) result.odometry.push_back(*odom);
    lio.process();
    while (auto registered = lio.takeRegisteredFrame()) {
      if (o.keep_registered_frames) result.registered.push_back(std::move(*registered));
    }
  }
  return result;
}

Pose trueBodyPose(const Trajectory& trajectory, const Rig& rig, TimeNs t) {
  return trajectory.at(t).pose.compose(rig.bodyInImu());
}

double alignedAte(const std::vector<StampedPose>& estimate, const Trajectory& trajectory, const Rig& rig) {
  Eigen::Matrix3Xd est(3, static_cast<Eigen::Index>(estimate.size()));
  Eigen::Matrix3Xd truth(3, static_cast<Eigen::Index>(estimate.size()));
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    est.col(static_cast<Eigen::Index>(i)) = estimate[i].pose.position;
    truth.col(static_cast<Eigen::Index>(i)) = trueBodyPose(trajectory, rig, estimate[i].stamp).position;
  }
  const Eigen::Matrix4d align = Eigen::umeyama(est, truth, false);
  const Eigen::Matrix3Xd aligned =
      (align.topLeftCorner<3, 3>() * est).colwise() + align.topRightCorner<3, 1>();
  return std::sqrt((aligned - truth).colwise().squaredNorm().mean());
}

LioConfig configMatchingTruth(const Trajectory& trajectory, const Rig& rig, LioConfig config) {
  const Pose body = trueBodyPose(trajectory, rig, 0);
  config.initial_state.body_position = body.position;
  config.initial_state.body_yaw = yawOf(body.orientation);
  return config;
}

}  // namespace slopenav::lio::synthetic
