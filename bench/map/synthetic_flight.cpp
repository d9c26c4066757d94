#include "synthetic_flight.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "slopenav/common/rng.hpp"
#include "slopenav/common/voxel_traversal.hpp"

namespace slopenav::bench {

namespace {

struct Trunk {
  Vec2 center;
  double radius;
  double base_z;
  double top_z;
};

// Trunks bucketed on a 2-D grid, so that a beam tests only the trunks near its path.
class Stand {
 public:
  Stand(const SyntheticFlightConfig& c, double x_min, double x_max)
      : slope_(std::tan(degToRad(c.slope_deg))) {
    Rng rng(c.seed);
    x0_ = x_min - c.stand_margin;
    y0_ = -c.stand_margin;
    nx_ = static_cast<int>(std::ceil((x_max - x_min + 2.0 * c.stand_margin) / kBucket));
    ny_ = static_cast<int>(std::ceil(2.0 * c.stand_margin / kBucket));
    buckets_.resize(static_cast<std::size_t>(nx_ * ny_));
    for (double x = x0_; x < x0_ + nx_ * kBucket; x += c.trunk_spacing) {
      for (double y = y0_; y < y0_ + ny_ * kBucket; y += c.trunk_spacing) {
        Trunk t;
        t.center = Vec2(x + rng.uniform(0.0, c.trunk_spacing), y + rng.uniform(0.0, c.trunk_spacing));
        // Thin stems are more common than thick trunks.
        const double u = rng.uniform();
        t.radius = c.trunk_radius_min + (c.trunk_radius_max - c.trunk_radius_min) * u * u;
        t.base_z = groundZ(t.center.y());
        t.top_z = t.base_z + rng.uniform(c.trunk_height_min, c.trunk_height_max);
        if (std::fabs(t.center.y()) < c.lane_half_width + t.radius) continue;
        add(t);
      }
    }
  }

  double groundZ(double y) const { return slope_ * y; }

  /// Distance along the unit direction to the first surface, if any within max_range.
  std::optional<double> cast(const Vec3& o, const Vec3& d, double max_range) const {
    double best = max_range;
    // The ground: z = slope * y.
    const double denom = d.z() - slope_ * d.y();
    if (denom < 0.0) {
      const double t = -(o.z() - groundZ(o.y())) / denom;
      if (t > 0.0 && t < best) best = t;
    }
    const double horizontal = std::hypot(d.x(), d.y());
    if (horizontal > 1e-9) {
      const Vec3 a((o.x() - x0_) / kBucket, (o.y() - y0_) / kBucket, 0.0);
      const Vec3 b = a + Vec3(d.x(), d.y(), 0.0) * (best / kBucket);
      traverseSegment(a, b, 1.0, [&](const Vec3i& cell) {
        if (cell.x() < 0 || cell.y() < 0 || cell.x() >= nx_ || cell.y() >= ny_) return true;
        for (const Trunk& trunk : buckets_[static_cast<std::size_t>(cell.y() * nx_ + cell.x())]) {
          if (auto t = hitTrunk(trunk, o, d); t && *t < best) best = *t;
        }
        // Buckets farther than the best hit cannot hold a nearer one.
        const Vec2 bucket_center(x0_ + (cell.x() + 0.5) * kBucket, y0_ + (cell.y() + 0.5) * kBucket);
        return (bucket_center - o.head<2>()).norm() - 2.0 * kBucket < best * horizontal;
      });
    }
    if (best >= max_range) return std::nullopt;
    return best;
  }

 private:
  static constexpr double kBucket = 1.0;

  void add(const Trunk& t) {
    const int i0 = static_cast<int>(std::floor((t.center.x() - t.radius - x0_) / kBucket));
    const int i1 = static_cast<int>(std::floor((t.center.x() + t.radius - x0_) / kBucket));
    const int j0 = static_cast<int>(std::floor((t.center.y() - t.radius - y0_) / kBucket));
    const int j1 = static_cast<int>(std::floor((t.center.y() + t.radius - y0_) / kBucket));
    for (int j = std::max(j0, 0); j <= std::min(j1, ny_ - 1); ++j)
      for (int i = std::max(i0, 0); i <= std::min(i1, nx_ - 1); ++i)
        buckets_[static_cast<std::size_t>(j * nx_ + i)].push_back(t);
  }

  static std::optional<double> hitTrunk(const Trunk& t, const Vec3& o, const Vec3& d) {
    const Vec2 m = o.head<2>() - t.center;
    const Vec2 dh = d.head<2>();
    const double a = dh.squaredNorm();
    const double b = m.dot(dh);
    const double c = m.squaredNorm() - t.radius * t.radius;
    const double disc = b * b - a * c;
    if (a < 1e-12 || disc < 0.0) return std::nullopt;
    const double s = (-b - std::sqrt(disc)) / a;
    if (s <= 0.0) return std::nullopt;
    const double z = o.z() + s * d.z();
    if (z < t.base_z || z > t.top_z) return std::nullopt;
    return s;
  }

  double slope_;
  double x0_ = 0.0, y0_ = 0.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<Trunk>> buckets_;
};

// The drone's path: along x at constant height above the slope, with a gentle sway in y.
Pose sensorPoseAt(const SyntheticFlightConfig& c, const Stand& stand, TimeNs t) {
  const double s = toSeconds(t);
  const double y = 0.3 * std::sin(0.7 * s);
  Pose p;
  p.position = Vec3(c.speed * s, y, stand.groundZ(0.0) + c.flight_height);
  p.orientation = yawRotation(0.1 * std::sin(0.5 * s));
  return p;
}

// Share of the returns of an object at `range` that the Mid-360 loses (the paper's figure).
double blindLossAt(double range) { return range >= 1.0 ? 0.0 : 0.8 - 0.7 * std::max(range - 0.1, 0.0) / 0.9; }

}  // namespace

std::vector<msgs::RegisteredFrame> makeSyntheticFlight(const SyntheticFlightConfig& c,
                                                       const msgs::Mid360Pattern& pattern) {
  const Stand stand(c, 0.0, c.speed * c.duration);
  Rng noise(c.seed ^ 0x5eedULL);
  const TimeNs period = periodOf(c.frame_rate);
  const TimeNs trajectory_step = periodOf(200.0);
  const int frames = static_cast<int>(std::floor(c.duration * c.frame_rate));
  std::vector<msgs::RegisteredFrame> out;
  out.reserve(static_cast<std::size_t>(frames));
  for (int k = 0; k < frames; ++k) {
    msgs::RegisteredFrame f;
    f.timebase_ns = k * period;
    f.stamp = f.timebase_ns + period;
    for (TimeNs t = f.timebase_ns; t < f.stamp; t += trajectory_step)
      f.sensor_trajectory.push_back({t, sensorPoseAt(c, stand, t)});
    f.sensor_trajectory.push_back({f.stamp, sensorPoseAt(c, stand, f.stamp)});
    for (std::uint64_t j = pattern.firstFiringAtOrAfter(f.timebase_ns); pattern.firingTime(j) < f.stamp;
         ++j) {
      const TimeNs t = pattern.firingTime(j);
      const int line = pattern.firingLine(j);
      const Pose pose = sensorPoseAt(c, stand, t);
      const Vec3 d = pose.orientation * pattern.direction(t, line);
      const auto offset = static_cast<std::uint32_t>(t - f.timebase_ns);
      const auto range = stand.cast(pose.position, d, c.sensor_range);
      const bool lost = range && unitFromHash(hashOf(c.seed, j, 7)) < blindLossAt(*range);
      if (!range || lost) {
        f.invalid.push_back({offset, static_cast<std::uint8_t>(line)});
        continue;
      }
      const double measured = *range + noise.normal(0.0, c.range_noise);
      f.points.push_back({(pose.position + d * measured).cast<float>(), offset});
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace slopenav::bench
