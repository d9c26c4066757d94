#include "slopenav/world/mid360_sensor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "slopenav/common/rng.hpp"
#include "slopenav/common/trajectory_cursor.hpp"

namespace slopenav::world {

namespace {

// Sub-streams of the sensor seed.
constexpr std::uint64_t kRayStream = 0x5241590000000001ull;     // pass-through of partial occluders
constexpr std::uint64_t kReturnStream = 0x5245540000000002ull;  // blind decision and range noise

// Firings cast per Embree batch (sensor-frame directions and rays live on the stack).
constexpr std::size_t kBatch = 256;

// Below this angle (rad) between two samples' orientations, sin x for x in [0, theta] is its
// Taylor series to x^7: the first omitted term, x^9 / 9!, is below 6e-18.
constexpr double kSeriesSinLimit = 0.05;

double sinOfSmall(double x) {
  const double x2 = x * x;
  return x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0)));
}

// The sensor's pose along a body trajectory for non-decreasing query times: poseAt()'s
// interpolation (linear position, Eigen's slerp of the orientation, clamped at the ends) composed
// with the extrinsic. The slerp's angle and sign are set up once per sample interval, and its two
// sines come from a short series when the angle is small (always, between 1 kHz samples), so a
// beam costs no acos/sin and no search through the samples.
class SensorPoseAlongTrajectory {
 public:
  SensorPoseAlongTrajectory(const std::vector<StampedPose>& trajectory, const Pose& body_from_sensor)
      : samples_(nonEmpty(trajectory)), cursor_(samples_), body_from_sensor_(body_from_sensor) {}

  Pose operator()(TimeNs t) {
    const long segment = cursor_.seek(t);
    if (segment < 0) return samples_.front().pose.compose(body_from_sensor_);
    if (segment >= static_cast<long>(samples_.size()) - 1)
      return samples_.back().pose.compose(body_from_sensor_);
    const StampedPose& a = samples_[static_cast<std::size_t>(segment)];
    const StampedPose& b = samples_[static_cast<std::size_t>(segment) + 1];
    if (segment != arc_segment_) {
      arc_ = SlerpArc::between(a.pose.orientation, b.pose.orientation);
      inv_sin_theta_ = arc_.theta > 0.0 ? 1.0 / arc_.sin_theta : 1.0;
      arc_segment_ = segment;
    }
    const double s = cursor_.fractionOf(t);
    const double theta = arc_.theta;
    double scale_a = 1.0 - s, scale_b = s;
    if (theta > 0.0) {
      const double x_a = (1.0 - s) * theta, x_b = s * theta;
      scale_a = (theta < kSeriesSinLimit ? sinOfSmall(x_a) : std::sin(x_a)) * inv_sin_theta_;
      scale_b = (theta < kSeriesSinLimit ? sinOfSmall(x_b) : std::sin(x_b)) * inv_sin_theta_;
    }
    const Quat q(scale_a * a.pose.orientation.coeffs() + arc_.sign_b * scale_b * b.pose.orientation.coeffs());
    const Pose body{a.pose.position + s * (b.pose.position - a.pose.position), q};
    return body.compose(body_from_sensor_);
  }

 private:
  static const std::vector<StampedPose>& nonEmpty(const std::vector<StampedPose>& trajectory) {
    if (trajectory.empty())
      throw std::invalid_argument("Mid360Sensor::capture: the body trajectory is empty");
    return trajectory;
  }

  const std::vector<StampedPose>& samples_;
  TrajectoryCursor cursor_;
  Pose body_from_sensor_;
  long arc_segment_ = -1;  // the segment the arc belongs to (-1: none yet)
  SlerpArc arc_;
  double inv_sin_theta_ = 1.0;
};

}  // namespace

Mid360SensorConfig Mid360SensorConfig::fromYaml(const ConfigNode& root) {
  Mid360SensorConfig c;
  if (auto pattern = root.optionalChild("pattern")) c.pattern = msgs::Mid360PatternConfig::fromYaml(*pattern);
  if (auto s = root.optionalChild("sensor")) {
    s->read("lidar_id", c.lidar_id, 0, 255);
    s->read("frame_rate_hz", c.frame_rate_hz, Range::closed(1.0, 100.0));
    s->read("range_noise_sigma_m", c.range_noise_sigma_m, Range::closed(0.0, 0.5));
    s->read("min_range_m", c.min_range_m, Range::closed(0.0, 5.0));
    s->read("max_range_at_10pct_m", c.max_range_at_10pct_m, Range::closed(1.0, 500.0));
    s->read("max_range_at_80pct_m", c.max_range_at_80pct_m, Range::closed(1.0, 500.0));
    if (c.max_range_at_80pct_m < c.max_range_at_10pct_m) {
      s->fail("max_range_at_80pct_m", "must be at least max_range_at_10pct_m");
    }
    if (auto blind = s->optionalChild("blind_zone")) {
      blind->read("distance_m", c.blind_distance_m, Range::closed(0.0, 10.0));
      blind->read("invalid_ratio", c.blind_invalid_ratio, Range::closed(0.0, 1.0));
      if (c.blind_distance_m.size() < 2 || c.blind_distance_m.size() != c.blind_invalid_ratio.size()) {
        blind->fail("invalid_ratio", "expected as many values as distance_m (at least two)");
      }
      for (std::size_t i = 1; i < c.blind_distance_m.size(); ++i) {
        if (!(c.blind_distance_m[i] > c.blind_distance_m[i - 1])) {
          blind->fail("distance_m", "distances must be strictly increasing");
        }
      }
    }
  }
  if (auto e = root.optionalChild("extrinsic")) {
    e->readPose(c.body_from_lidar, Range::closed(-2.0, 2.0));
    e->read("imu_offset_m", c.imu_offset_m, Range::closed(-0.5, 0.5));
  }
  return c;
}

Mid360SensorConfig Mid360SensorConfig::loadFile(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::loadFile(file);
  Mid360SensorConfig c = fromYaml(root);
  root.finish();
  return c;
}

double Mid360SensorConfig::maxRangeFor(double reflectivity) const {
  if (!(reflectivity > 0.0)) return 0.0;
  const double exponent = std::log(max_range_at_80pct_m / max_range_at_10pct_m) / std::log(8.0);
  return max_range_at_10pct_m * std::pow(reflectivity / 0.1, exponent);
}

double Mid360SensorConfig::blindInvalidRatio(double distance) const {
  const auto& d = blind_distance_m;
  const auto& r = blind_invalid_ratio;
  if (d.empty()) return 0.0;
  if (distance <= d.front()) return r.front();
  if (distance >= d.back()) return r.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(d.begin(), d.end(), distance) - d.begin());
  const double u = (distance - d[i - 1]) / (d[i] - d[i - 1]);
  return r[i - 1] + u * (r[i] - r[i - 1]);
}

Mid360Sensor::Mid360Sensor(const Mid360SensorConfig& config, const Scene& scene, std::uint64_t seed)
    : config_(config),
      pattern_(config.pattern),
      scene_(scene),
      seed_(seed),
      cast_range_(config.maxRangeFor(std::max(0.1f, scene.maxReflectivity()))) {
  max_range_by_object_.reserve(scene.objectCount());
  for (std::uint32_t id = 0; id < scene.objectCount(); ++id) {
    max_range_by_object_.push_back(config_.maxRangeFor(scene.object(id).reflectivity));
  }
}

msgs::LidarFrame Mid360Sensor::capture(TimeNs t_begin, TimeNs t_end,
                                       const std::function<Pose(TimeNs)>& sensor_pose_at, TimeNs t_scene,
                                       CaptureStats* stats) const {
  return captureWith(t_begin, t_end, sensor_pose_at, t_scene, stats);
}

msgs::LidarFrame Mid360Sensor::capture(TimeNs t_begin, TimeNs t_end,
                                       const std::vector<StampedPose>& body_trajectory, TimeNs t_scene,
                                       CaptureStats* stats) const {
  SensorPoseAlongTrajectory sensor_pose_at(body_trajectory, config_.body_from_lidar);
  return captureWith(t_begin, t_end, sensor_pose_at, t_scene, stats);
}

template <class SensorPoseAt>
msgs::LidarFrame Mid360Sensor::captureWith(TimeNs t_begin, TimeNs t_end, SensorPoseAt& sensor_pose_at,
                                           TimeNs t_scene, CaptureStats* stats) const {
  if (t_begin < 0 || t_end < t_begin)
    throw std::invalid_argument("Mid360Sensor::capture: need 0 <= t_begin <= t_end");
  if (t_end - t_begin > 4 * kNsPerSecond) {
    throw std::invalid_argument("Mid360Sensor::capture: a frame may span at most 4 s (32-bit time offsets)");
  }
  const std::uint64_t k_begin = pattern_.firstFiringAtOrAfter(t_begin);
  const std::uint64_t k_end = pattern_.firstFiringAtOrAfter(t_end);
  msgs::LidarFrame frame;
  frame.lidar_id = static_cast<std::uint32_t>(config_.lidar_id);
  frame.timebase_ns = k_end > k_begin ? pattern_.firingTime(k_begin) : t_begin;
  frame.points.resize(static_cast<std::size_t>(k_end - k_begin));

  std::vector<ActorShape> actors;
  scene_.actorShapesAt(t_scene, actors);
  CaptureStats counts;
  std::array<RayQuery, kBatch> rays;
  std::array<Vec3, kBatch> sensor_dirs;
  std::array<std::optional<RayHit>, kBatch> hits;

  for (std::uint64_t k0 = k_begin; k0 < k_end; k0 += kBatch) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(kBatch, k_end - k0));
    for (std::size_t j = 0; j < n; ++j) {
      const std::uint64_t k = k0 + j;
      const TimeNs t = pattern_.firingTime(k);
      const Pose pose = sensor_pose_at(t);
      if (!pose.position.allFinite() || !pose.orientation.coeffs().allFinite()) {
        throw std::invalid_argument("Mid360Sensor::capture: sensor pose at t = " + std::to_string(t) +
                                    " ns is not finite");
      }
      sensor_dirs[j] = pattern_.direction(t, pattern_.firingLine(k));
      rays[j] = RayQuery{pose.position, pose.orientation * sensor_dirs[j], cast_range_,
                         hashOf(seed_, k, kRayStream)};
    }
    scene_.intersect(std::span<const RayQuery>(rays.data(), n), actors,
                     std::span<std::optional<RayHit>>(hits.data(), n));
    for (std::size_t j = 0; j < n; ++j) {
      const std::uint64_t k = k0 + j;
      msgs::LidarPoint& out = frame.points[static_cast<std::size_t>(k - k_begin)];
      out.offset_time_ns = static_cast<std::uint32_t>(pattern_.firingTime(k) - frame.timebase_ns);
      out.line = static_cast<std::uint8_t>(pattern_.firingLine(k));
      out.tag = msgs::kTagNormal;
      const std::optional<RayHit>& hit = hits[j];
      if (!hit) {
        ++counts.no_echo;
        continue;
      }
      if (hit->distance > max_range_by_object_[hit->object_id]) {
        ++counts.too_weak;
        continue;
      }
      Rng rng(hashOf(seed_, k, kReturnStream));
      if (hit->distance < config_.min_range_m || rng.uniform() < config_.blindInvalidRatio(hit->distance)) {
        ++counts.blind;
        continue;
      }
      const double range = hit->distance + config_.range_noise_sigma_m * rng.normal();
      if (!(range > 0.0)) {
        ++counts.blind;
        continue;
      }
      const Vec3 p = sensor_dirs[j] * range;
      out.x = static_cast<float>(p.x());
      out.y = static_cast<float>(p.y());
      out.z = static_cast<float>(p.z());
      out.reflectivity =
          static_cast<std::uint8_t>(std::lround(100.0 * std::clamp(hit->reflectivity, 0.0f, 1.0f)));
      ++counts.valid;
    }
  }
  counts.firings = frame.points.size();
  if (stats) *stats = counts;
  return frame;
}

}  // namespace slopenav::world
