#include "slopenav/lio/local_map.hpp"

#include <algorithm>

namespace slopenav::lio {

LocalMapConfig LocalMapConfig::fromYaml(const ConfigNode& node) {
  LocalMapConfig c;
  node.read("insert_voxel", c.insert_voxel, Range::closed(0.01, 10.0));
  node.read("cube_side", c.cube_side, Range::closed(1.0, 100000.0));
  node.read("detection_range", c.detection_range, Range::closed(0.1, 10000.0));
  node.read("move_threshold", c.move_threshold, Range{1.0, 100.0, true, false});
  if (c.cube_side <= 2.0 * c.move_threshold * c.detection_range) {
    node.fail("cube_side",
              "must exceed 2 * move_threshold * detection_range, or the cube would move "
              "on every frame");
  }
  return c;
}

LocalMap::LocalMap(const LocalMapConfig& config, const kdtree::KdTreeConfig& tree_config)
    : config_(config), tree_(tree_config) {}

namespace {

// The tree's downsampling voxel of a point and the distance to the voxel's centre, computed as
// the tree computes them (in double), so that skipping a point is exactly what it would decide.
Eigen::Vector3d voxelOf(const Vec3f& p, double side) {
  return (p.cast<double>() / side).array().floor().matrix();
}

double squaredDistanceToCentre(const Vec3f& p, const Eigen::Vector3d& centre) {
  return (p.cast<double>() - centre).squaredNorm();
}

// The tree keeps a voxel's existing point unless the new one is strictly nearer the centre, or
// equally near and lexicographically smaller.
bool keepsExisting(const Vec3f& existing, double existing_distance, const Vec3f& candidate,
                   double candidate_distance) {
  if (candidate_distance != existing_distance) return existing_distance < candidate_distance;
  if (candidate.x() != existing.x()) return existing.x() < candidate.x();
  if (candidate.y() != existing.y()) return existing.y() < candidate.y();
  return !(candidate.z() < existing.z());
}

}  // namespace

void LocalMap::insert(const std::vector<Vec3f>& world_points, const ScanNeighbours* known) {
  if (world_points.empty()) return;
  if (cube_.isEmpty()) followSensor(world_points.front().cast<double>());
  inside_.clear();
  const Eigen::AlignedBox3f cube = cube_.cast<float>();
  const double voxel = static_cast<double>(static_cast<float>(config_.insert_voxel));
  for (std::size_t i = 0; i < world_points.size(); ++i) {
    const Vec3f& p = world_points[i];
    if (!cube.contains(p)) continue;
    if (known != nullptr && i < known->counts.size()) {
      const Eigen::Vector3d cell = voxelOf(p, voxel);
      const Eigen::Vector3d centre = (cell.array() + 0.5).matrix() * voxel;
      const double own = squaredDistanceToCentre(p, centre);
      const Vec3f* neighbours = known->points.data() + i * static_cast<std::size_t>(known->stride);
      bool covered = false;
      for (int j = 0; j < known->counts[i] && !covered; ++j) {
        covered = voxelOf(neighbours[j], voxel) == cell &&
                  keepsExisting(neighbours[j], squaredDistanceToCentre(neighbours[j], centre), p, own);
      }
      if (covered) continue;
    }
    inside_.push_back(p);
  }
  tree_.insertDownsampled(inside_, static_cast<float>(config_.insert_voxel));
}

std::size_t LocalMap::followSensor(const Vec3& sensor_position) {
  if (!allFinite(sensor_position)) return 0;
  const double half = 0.5 * config_.cube_side;
  const Eigen::AlignedBox3d centred(sensor_position - Vec3::Constant(half),
                                    sensor_position + Vec3::Constant(half));
  if (cube_.isEmpty()) {
    cube_ = centred;
    return 0;
  }
  if (!cube_.contains(sensor_position)) {
    const std::size_t deleted = tree_.deleteBox(cube_.cast<float>());
    cube_ = centred;
    ++moves_;
    return deleted;
  }
  const double margin = config_.move_threshold * config_.detection_range;
  // FAST-LIO2's step, capped so that a move away from one face never brings the other one
  // within the margin (which would make the cube oscillate).
  const double step = std::min(std::max((config_.cube_side - 2.0 * margin) * 0.5 * 0.9,
                                        (config_.move_threshold - 1.0) * config_.detection_range),
                               config_.cube_side - 2.0 * margin);
  std::size_t deleted = 0;
  for (int axis = 0; axis < 3; ++axis) {
    // Slide until the sensor is clear of both faces (a jump of the estimate may need several
    // steps; inside the cube that is at most side / step of them).
    while (sensor_position[axis] - cube_.min()[axis] < margin ||
           cube_.max()[axis] - sensor_position[axis] < margin) {
      Eigen::AlignedBox3d vacated = cube_;
      const double direction = sensor_position[axis] - cube_.min()[axis] < margin ? -1.0 : 1.0;
      cube_.min()[axis] += direction * step;
      cube_.max()[axis] += direction * step;
      if (direction < 0.0) {
        vacated.min()[axis] = cube_.max()[axis];
      } else {
        vacated.max()[axis] = cube_.min()[axis];
      }
      deleted += tree_.deleteBox(vacated.cast<float>());
      ++moves_;
    }
  }
  return deleted;
}

}  // namespace slopenav::lio
